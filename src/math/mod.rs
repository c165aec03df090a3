//! Math backends: every transcendental the crate evaluates goes through [`Math`].
//!
//! All backends are compiled into every build, so one test run or one benchmark can compare
//! them on the same inputs; the cargo feature `default-libm` only picks [`DefaultMath`], the
//! backend behind the plain methods such as
//! [`Quaternion::to_zyx_euler`](crate::Quaternion::to_zyx_euler). Each method that computes a
//! transcendental also has a `_with::<M>()` twin that takes the backend as a type parameter.

mod libm_backend;

pub use libm_backend::Libm;

/// The backend behind the plain methods, picked by cargo feature (`default-libm`, the default).
pub type DefaultMath = Libm;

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
}
