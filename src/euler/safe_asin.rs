//! `safe_asin`, as ArduPilot's AP_Math defines it and ANO copied it.

use crate::math::Math;
use crate::real::Real;

/// Arcsine that never returns NaN: NaN → 0, x ≥ 1 → π/2, x ≤ −1 → −π/2, else asin(x).
///
/// A rounded or slightly non-unit quaternion gives |2(q0q2 − q1q3)| > 1 near ±90° pitch, where
/// a plain `asin` returns NaN. Note that it keeps pitch finite, not accurate: near ±1 asin
/// amplifies the input's rounding error (3e-4 rad in `f32` at 89.99°), which is why the
/// textbook and Z-Y-X extractions of this crate do not use it.
///
/// ```
/// use attitude::safe_asin;
/// assert_eq!(safe_asin(1.0000001f32), core::f32::consts::FRAC_PI_2);
/// assert_eq!(safe_asin(f32::NAN), 0.0);
/// assert_eq!(safe_asin(-2.0f64), -core::f64::consts::FRAC_PI_2);
/// ```
pub fn safe_asin<F: Real>(x: F) -> F {
    safe_asin_with::<F, F::DefaultMath>(x)
}

/// [`safe_asin`] with the math backend `M`.
#[inline]
pub fn safe_asin_with<F: Real, M: Math<F>>(x: F) -> F {
    if x.is_nan() {
        F::ZERO
    } else if x >= F::ONE {
        F::FRAC_PI_2
    } else if x <= -F::ONE {
        -F::FRAC_PI_2
    } else {
        M::asin(x)
    }
}
