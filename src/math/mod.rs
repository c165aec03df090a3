//! Math backends: every transcendental the crate evaluates goes through [`Math`].
//!
//! All backends are compiled into every build, so one test run or one benchmark can compare
//! them on the same inputs; the cargo feature `default-libm` only picks [`DefaultMath`], the
//! backend behind the plain methods such as
//! [`Quaternion::to_zyx_euler`](crate::Quaternion::to_zyx_euler). Each method that computes a
//! transcendental also has a `_with::<M>()` twin that takes the backend as a type parameter.

/// `Math<f64>` for a backend whose own kernels are f32-only: every call goes to [`Libm`].
macro_rules! f64_through_libm {
    ($backend:ty) => {
        impl $crate::math::Math<f64> for $backend {
            #[inline]
            fn sqrt(x: f64) -> f64 {
                <$crate::math::Libm as $crate::math::Math<f64>>::sqrt(x)
            }
            #[inline]
            fn atan2(y: f64, x: f64) -> f64 {
                <$crate::math::Libm as $crate::math::Math<f64>>::atan2(y, x)
            }
            #[inline]
            fn asin(x: f64) -> f64 {
                <$crate::math::Libm as $crate::math::Math<f64>>::asin(x)
            }
            #[inline]
            fn sin_cos(x: f64) -> (f64, f64) {
                <$crate::math::Libm as $crate::math::Math<f64>>::sin_cos(x)
            }
        }
    };
}

mod fast;
mod fast_atan2;
mod fast_sincos;
mod fast_sqrt;
// Behind the feature alone: `cfg(target_abi)` inside needs Rust 1.78, above the crate's MSRV,
// so it must not be evaluated in a build without the feature.
#[cfg(feature = "hw-sqrt")]
mod hw_sqrt;
mod libm_backend;
mod micromath_backend;

pub use fast::Fast;
pub use libm_backend::Libm;
pub use micromath_backend::Micromath;

#[cfg(all(feature = "default-micromath", feature = "default-fast"))]
compile_error!(
    "features `default-micromath` and `default-fast` are mutually exclusive: enable at most one"
);

/// The backend behind the plain methods, picked by cargo feature: [`Libm`] (`default-libm`, on
/// by default), [`Micromath`] (`default-micromath`) or [`Fast`] (`default-fast`). Either of the
/// last two takes priority over `default-libm`; both at once is a compile error.
#[cfg(not(any(feature = "default-micromath", feature = "default-fast")))]
pub type DefaultMath = Libm;
/// The backend behind the plain methods, picked by cargo feature: here `default-micromath`.
#[cfg(all(feature = "default-micromath", not(feature = "default-fast")))]
pub type DefaultMath = Micromath;
/// The backend behind the plain methods, picked by cargo feature: here `default-fast`.
#[cfg(all(feature = "default-fast", not(feature = "default-micromath")))]
pub type DefaultMath = Fast;

/// The transcendental functions the crate needs, for one scalar type `F`.
///
/// A backend is a zero-sized marker type implementing `Math<f32>` and `Math<f64>`.
///
/// ```
/// use attitude::{Libm, Math};
/// let (s, c) = <Libm as Math<f32>>::sin_cos(0.5);
/// assert!((s * s + c * c - 1.0).abs() < 1e-6);
/// ```
pub trait Math<F> {
    /// Square root; NaN for negative input.
    fn sqrt(x: F) -> F;
    /// Four-quadrant arctangent of `y/x` in [−π, π].
    fn atan2(y: F, x: F) -> F;
    /// Arcsine in [−π/2, π/2]; NaN outside [−1, 1].
    fn asin(x: F) -> F;
    /// `(sin x, cos x)`.
    fn sin_cos(x: F) -> (F, F);
    /// `[atan2(y[0], x[0]), atan2(y[1], x[1]), atan2(y[2], x[2])]`, the three arctangents of
    /// an Euler extraction, which guarantees `|y[0]| ≤ x[0]` (lane 0 is atan of a half-angle
    /// tangent) and finite lanes 1 and 2, not both zero; lanes 1 and 2 come back in (−π, π]
    /// (−π, from a −0 or tiny negative y, as π). The default calls [`Math::atan2`] three times;
    /// a backend may override it to share work across the three and to skip the reduction and
    /// special cases that the guarantees make dead (within its atan2 error).
    #[inline]
    fn atan2_3(y: [F; 3], x: [F; 3]) -> [F; 3]
    where
        F: crate::real::Real,
    {
        [
            Self::atan2(y[0], x[0]),
            half_open(Self::atan2(y[1], x[1])),
            half_open(Self::atan2(y[2], x[2])),
        ]
    }
    /// `[atan2(y[0], x[0]), atan2(y[1], x[1]), asin(s)]` for finite y, x and s ∈ (−1, 1): the
    /// three transcendentals of ANO's `to_euler`. The default calls the three functions; a
    /// backend may override it to share work between them (within its atan2 error), and may
    /// return NaN for a lane whose y and x are both zero, which the caller maps to 0.
    #[inline]
    fn atan2_2_asin(y: [F; 2], x: [F; 2], s: F) -> [F; 3]
    where
        F: Copy,
    {
        [
            Self::atan2(y[0], x[0]),
            Self::atan2(y[1], x[1]),
            Self::asin(s),
        ]
    }
    /// 1/√x, used by normalization. The default is `1 / sqrt(x)` (two roundings); a backend
    /// may override it with a cheaper approximation and must state its error.
    #[inline]
    fn inv_sqrt(x: F) -> F
    where
        F: crate::real::Real,
    {
        F::ONE / Self::sqrt(x)
    }
}

/// Maps −π (what atan2 returns for a −0 or tiny negative numerator and a negative
/// denominator) to π, so that angles lie in (−π, π].
#[inline(always)]
pub(crate) fn half_open<F: crate::real::Real>(angle: F) -> F {
    if angle <= -F::PI {
        F::PI
    } else {
        angle
    }
}

/// The correctly rounded f32 square root: `VSQRT.F32` with the feature `hw-sqrt` on a
/// hard-float ARM target (the same bits, see `hw_sqrt`), else `libm::sqrtf`.
#[inline(always)]
pub(crate) fn ieee_sqrtf(x: f32) -> f32 {
    #[cfg(feature = "hw-sqrt")]
    {
        hw_sqrt::sqrtf(x)
    }
    #[cfg(not(feature = "hw-sqrt"))]
    {
        libm::sqrtf(x)
    }
}
