//! The `micromath` crate's approximations, as they are.

use super::hooks::Hooks;
use super::Math;
use micromath::F32Ext;

/// The `micromath` crate's `F32Ext` approximations, unchanged: small and fast, but far from
/// `f32` accuracy (its documentation: atan2 within 0.002 rad, sqrt and inverse sqrt within
/// about 5 %; its asin has been measured 1° off). The accuracy table in the README shows what
/// that does to each Euler order.
///
/// One change: `sin_cos` of |x| > 4096 rad goes to the [`Fast`](crate::Fast) kernel (f32-only),
/// because micromath's own error grows with |x| (2.0e-3 within ±1024 rad, 2.4e-3 within
/// ±4096, 8e-3 within ±65536, sin² + cos² = 1.05 near 5e5 rad) and it returns (0, 0) or
/// (∞, ∞) beyond about 1e9 rad, which made `to_quaternion` of such finite angles a zero or NaN
/// quaternion.
///
/// Normalization keeps the unit-norm invariant anyway: micromath's inverse square root (about
/// 5 % off) is refined by three Newton steps, each squaring the relative error, so a quaternion
/// normalized with this backend is unit to within 1e-6 like with every other backend.
///
/// `Math<f64>` delegates to [`Libm`](crate::Libm): micromath has no `f64` functions.
///
/// ```
/// use attitude::{Micromath, UnitQuaternion};
/// let q = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 0.5);
/// let yaw = q.with_math::<Micromath>().to_zyx_euler().yaw_rad;
/// assert!((yaw - 0.5).abs() < 0.05);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Micromath;

impl Math<f32> for Micromath {
    #[inline]
    fn sqrt(x: f32) -> f32 {
        F32Ext::sqrt(x)
    }
    #[inline]
    fn atan2(y: f32, x: f32) -> f32 {
        F32Ext::atan2(y, x)
    }
    #[inline]
    fn asin(x: f32) -> f32 {
        F32Ext::asin(x)
    }
    #[inline]
    fn sin_cos(x: f32) -> (f32, f32) {
        // 4096 rad: far beyond any angle firmware passes, inside micromath's good range.
        if x.abs() <= 4096.0 {
            F32Ext::sin_cos(x)
        } else {
            <crate::Fast as Math<f32>>::sin_cos(x)
        }
    }
}

impl Hooks<f32> for Micromath {
    // sin² + cos² is up to 0.4 % off 1 within ±1024 rad.
    const SIN_COS_ON_UNIT_CIRCLE: bool = false;
    #[inline]
    fn inv_sqrt(x: f32) -> f32 {
        // Newton on 1/y² = x: y ← y·(3 − x·y²)/2 takes a relative error e to about 1.5·e², so
        // 5 % becomes 4e-3, 2e-5, then f32 rounding.
        let mut y = F32Ext::invsqrt(x);
        for _ in 0..3 {
            y = y * (1.5 - 0.5 * x * y * y);
        }
        y
    }
}

// The f32-only kernels have nothing to offer in f64: reference accuracy there.
f64_through_libm!(Micromath);
