//! `safe_asin`, as ArduPilot's AP_Math defines it and ANO copied it.

use crate::math::{Math, WithMath};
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
///
/// With another backend: `WithMath::<F, M>::new(x).safe_asin()`.
#[must_use]
#[inline(always)]
pub fn safe_asin<F: Real>(x: F) -> F {
    WithMath::<F, F::DefaultMath>::new(x).safe_asin()
}

impl<F: Real, M: Math<F>> WithMath<F, M> {
    /// As [`safe_asin`], with the backend `M`.
    ///
    /// ```
    /// use attitude::{Libm, WithMath};
    /// assert_eq!(WithMath::<f32, Libm>::new(2.0).safe_asin(), core::f32::consts::FRAC_PI_2);
    /// ```
    #[must_use]
    #[inline]
    pub fn safe_asin(self) -> F {
        match safe_asin_domain(self.into_inner()) {
            Ok(inside) => M::asin(inside),
            Err(constant) => constant,
        }
    }
}

/// The part of `safe_asin` that needs no arcsine: `Ok(x)` when x ∈ (−1, 1), where the result is
/// asin(x), else `Err` with the result itself (NaN → 0, x ≥ 1 → π/2, x ≤ −1 → −π/2). Lets a
/// caller batch the arcsine with other calls into the backend.
#[inline]
pub(crate) fn safe_asin_domain<F: Real>(x: F) -> Result<F, F> {
    if x > -F::ONE && x < F::ONE {
        Ok(x)
    } else if x >= F::ONE {
        Err(F::FRAC_PI_2)
    } else if x <= -F::ONE {
        Err(-F::FRAC_PI_2)
    } else {
        Err(F::ZERO)
    }
}
