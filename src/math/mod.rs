//! Math backends: every transcendental the crate evaluates goes through [`Math`].
//!
//! All backends are compiled into every build, so one test run or one benchmark can compare
//! them on the same inputs. The plain methods (such as
//! [`Quaternion::to_zyx_euler`](crate::Quaternion::to_zyx_euler)) use the scalar type's
//! [`Real::DefaultMath`](crate::Real::DefaultMath): [`Fast`] for `f32`, [`Libm`] for `f64`. No
//! cargo feature changes that, so one crate's choice never changes another's results.
//!
//! Any other backend is picked per call through the one view [`WithMath`]: `value.with_math::<M>()`
//! offers every backend-dependent operation of `value` under the same name.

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
        impl $crate::math::hooks::Hooks<f64> for $backend {}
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
mod with_math;

pub use fast::Fast;
pub use libm_backend::Libm;
pub use micromath_backend::Micromath;
pub use with_math::WithMath;

/// The crate-internal kernels a backend may specialize: kept off the public [`Math`] surface
/// (a sealed supertrait), so they can change without a breaking release.
pub(crate) mod hooks {
    use crate::real::Real;

    /// Batched and reciprocal kernels with defaults built on [`super::Math`]'s functions.
    pub trait Hooks<F> {
        /// Whether sin² + cos² of [`super::Math::sin_cos`] is 1 to within a few ulp, so that a
        /// quaternion built from its values is unit without normalizing.
        const SIN_COS_ON_UNIT_CIRCLE: bool = true;
        /// `[atan2(y[0], x[0]), atan2(y[1], x[1]), atan2(y[2], x[2])]`, the three arctangents
        /// of an Euler extraction, which guarantees `|y[0]| ≤ x[0]` (lane 0 is atan of a
        /// half-angle tangent) and finite lanes 1 and 2, not both zero; lanes 1 and 2 come back
        /// in (−π, π] (−π, from a −0 or tiny negative y, as π). A backend may share work across
        /// the three and skip the reduction and special cases that the guarantees make dead
        /// (within its atan2 error).
        #[inline]
        fn atan2_3(y: [F; 3], x: [F; 3]) -> [F; 3]
        where
            Self: super::Math<F>,
            F: Real,
        {
            [
                Self::atan2(y[0], x[0]),
                super::half_open(Self::atan2(y[1], x[1])),
                super::half_open(Self::atan2(y[2], x[2])),
            ]
        }
        /// `[atan2(y[0], x[0]), atan2(y[1], x[1]), asin(s)]` for finite y, x and s ∈ (−1, 1):
        /// the three transcendentals of ANO's `to_euler`. A backend may share work between them
        /// (within its atan2 error), and may return NaN for a lane whose y and x are both zero,
        /// which the caller maps to 0.
        #[inline]
        fn atan2_2_asin(y: [F; 2], x: [F; 2], s: F) -> [F; 3]
        where
            Self: super::Math<F>,
            F: Copy,
        {
            [
                Self::atan2(y[0], x[0]),
                Self::atan2(y[1], x[1]),
                Self::asin(s),
            ]
        }
        /// 1/√x within 1e-7 relative for x in [2^-40, 2^40], the range normalization feeds it:
        /// the unit-norm invariant of every backend rests on this bound.
        #[inline]
        fn inv_sqrt(x: F) -> F
        where
            Self: super::Math<F>,
            F: Real,
        {
            F::ONE / Self::sqrt(x)
        }
    }
}

/// The transcendental functions the crate needs, for one scalar type `F`.
///
/// A backend is a zero-sized marker type implementing `Math<f32>` and `Math<f64>`: [`Fast`],
/// [`Libm`] or [`Micromath`]. The trait is sealed (its internal kernels are not public), so the
/// set of backends is this crate's; pick one per call with [`WithMath`].
///
/// ```
/// use attitude::{Libm, Math};
/// let (s, c) = <Libm as Math<f32>>::sin_cos(0.5);
/// assert!((s * s + c * c - 1.0).abs() < 1e-6);
/// ```
pub trait Math<F>: hooks::Hooks<F> {
    /// Square root; NaN for negative input.
    fn sqrt(x: F) -> F;
    /// Four-quadrant arctangent of `y/x` in [−π, π].
    fn atan2(y: F, x: F) -> F;
    /// Arcsine in [−π/2, π/2]; NaN outside [−1, 1].
    fn asin(x: F) -> F;
    /// `(sin x, cos x)`.
    fn sin_cos(x: F) -> (F, F);
}

/// √`x2` through the backend's inverse square root, which every backend refines to 1e-7
/// relative (the normalization's bound), where `M::sqrt` is the backend's own: Micromath's is
/// up to 5 % off. For the lengths that are compared with each other (a field's norm and its
/// horizontal part, whose ratio is the dip): computed apart with Micromath's square root they
/// disagreed by more than the magnetic gate's dip tolerance. `x2` is a sum of squares: 0 gives
/// 0 and NaN gives NaN (a negative `x2` gives −0, not `sqrt`'s NaN).
#[inline(always)]
pub(crate) fn refined_sqrt<F: crate::real::Real, M: Math<F>>(x2: F) -> F {
    if x2 > F::ZERO {
        x2 * M::inv_sqrt(x2)
    } else {
        x2 * F::ZERO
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
