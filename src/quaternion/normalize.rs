//! The norm of a [`Quaternion`] and its normalization, the way from any quaternion to a
//! [`UnitQuaternion`] (with the exact power-of-two rescaling that tiny and huge inputs need).

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> Quaternion<F> {
    /// q0² + q1² + q2² + q3².
    #[must_use]
    #[inline]
    pub fn norm_squared(&self) -> F {
        self.q0 * self.q0 + self.q1 * self.q1 + self.q2 * self.q2 + self.q3 * self.q3
    }

    /// The Euclidean norm |q|, without overflow or underflow for any finite input.
    ///
    /// ```
    /// let n = attitude::Quaternion::new(0.0f32, 3e30, 4e30, 0.0).norm();
    /// assert!((n / 5e30 - 1.0).abs() < 1e-6);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn norm(&self) -> F {
        self.with_math::<F::DefaultMath>().norm()
    }

    /// `Ok(self)` when every component is finite and at least one is nonzero, the inputs every
    /// Euler extraction and normalization accept; otherwise why not.
    ///
    /// ```
    /// use attitude::{AttitudeError, Quaternion};
    /// assert_eq!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).check(), Err(AttitudeError::Zero));
    /// assert_eq!(Quaternion::new(f32::NAN, 0.0, 0.0, 1.0).check(), Err(AttitudeError::NonFinite));
    /// ```
    #[must_use = "the check's answer is its only effect"]
    pub fn check(self) -> Result<Self, AttitudeError> {
        self.scaled_into_safe_range().map(|_| self)
    }

    /// A copy scaled by an exact power of two so that |q|² lies in [2^-40, 2^40], and the
    /// factor used. Angles and the normalized quaternion are unchanged by such a scaling.
    pub(crate) fn scaled_into_safe_range(&self) -> Result<(Self, F), AttitudeError> {
        let n2 = self.norm_squared();
        // NaN fails both comparisons, so non-finite input takes the slow path too.
        if n2 >= F::SAFE_NORM_SQUARED_MIN && n2 <= F::SAFE_NORM_SQUARED_MAX {
            return Ok((*self, F::ONE));
        }
        let [a, b, c, d] = self.to_array();
        if !(a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let m = a.abs().max(b.abs()).max(c.abs()).max(d.abs());
        if m == F::ZERO {
            return Err(AttitudeError::Zero);
        }
        let (lifted, lift) = match F::recip_pow2(m) {
            Some(_) => (*self, F::ONE),
            None => (self.scale(F::TWO_POW_64), F::TWO_POW_64),
        };
        let m = m * lift;
        match F::recip_pow2(m) {
            Some(s) => Ok((lifted.scale(s), lift * s)),
            // Unreachable for finite nonzero input (2^64 lifts every subnormal), but answer
            // the same as for zero rather than panic.
            None => Err(AttitudeError::Zero),
        }
    }

    #[inline]
    pub(crate) fn scale(&self, s: F) -> Self {
        Self::new(self.q0 * s, self.q1 * s, self.q2 * s, self.q3 * s)
    }

    /// q/|q|, or why it does not exist: [`AttitudeError::Zero`] for the zero quaternion,
    /// [`AttitudeError::NonFinite`] for NaN or ±∞ components. Tiny and huge (even subnormal)
    /// inputs normalize as accurately as unit ones, and with every backend the result is unit
    /// within [`UnitQuaternion::NORM_TOLERANCE`].
    ///
    /// This is the one firmware should call: on `Err`, keep the last good attitude (an
    /// estimator that loses its state should re-initialize, not carry on from identity).
    ///
    /// ```
    /// use attitude::{Quaternion, UnitQuaternion};
    /// let q = Quaternion::new(2.0f32, 0.0, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(q, UnitQuaternion::IDENTITY);
    /// assert!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).try_normalize().is_err());
    /// ```
    #[inline(always)]
    pub fn try_normalize(&self) -> Result<UnitQuaternion<F>, AttitudeError> {
        self.with_math::<F::DefaultMath>().try_normalize()
    }

    /// q/|q|, falling back to `fallback` (returned as given) when q is zero or not finite.
    ///
    /// ```
    /// use attitude::{Quaternion, UnitQuaternion};
    /// let last_good = UnitQuaternion::from_axis_angle([1.0f32, 0.0, 0.0], 1.0);
    /// let q = Quaternion::new(f32::NAN, 0.0, 0.0, 0.0).normalize_or(last_good);
    /// assert_eq!(q, last_good);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn normalize_or(&self, fallback: UnitQuaternion<F>) -> UnitQuaternion<F> {
        self.with_math::<F::DefaultMath>().normalize_or(fallback)
    }

    /// q/|q|, falling back to [`UnitQuaternion::IDENTITY`] when q is zero or not finite. Never
    /// fails, never returns NaN; prefer [`Quaternion::try_normalize`] or
    /// [`Quaternion::normalize_or`] where a better fallback (the last good attitude) exists.
    #[must_use]
    #[inline(always)]
    pub fn normalize_or_identity(&self) -> UnitQuaternion<F> {
        self.with_math::<F::DefaultMath>().normalize_or_identity()
    }
}

impl<F: Real, M: Math<F>> WithMath<Quaternion<F>, M> {
    /// As [`Quaternion::norm`], with the backend `M`.
    #[must_use]
    pub fn norm(self) -> F {
        let q = self.into_inner();
        match q.scaled_into_safe_range() {
            Ok((scaled, scale)) => M::sqrt(scaled.norm_squared()) / scale,
            Err(AttitudeError::Zero) => F::ZERO,
            // NaN stays NaN, ±∞ gives +∞ (the error enum has no other variant for a quaternion).
            Err(_) => {
                let [a, b, c, d] = q.to_array();
                if a.is_nan() || b.is_nan() || c.is_nan() || d.is_nan() {
                    a + b + c + d
                } else {
                    F::ONE / F::ZERO
                }
            }
        }
    }

    /// As [`Quaternion::try_normalize`], with the backend `M`.
    #[inline]
    pub fn try_normalize(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        let (q, _) = self.into_inner().scaled_into_safe_range()?;
        Ok(UnitQuaternion::new_unchecked(
            q.scale(M::inv_sqrt(q.norm_squared())),
        ))
    }

    /// As [`Quaternion::normalize_or`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn normalize_or(self, fallback: UnitQuaternion<F>) -> UnitQuaternion<F> {
        self.try_normalize().unwrap_or(fallback)
    }

    /// As [`Quaternion::normalize_or_identity`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn normalize_or_identity(self) -> UnitQuaternion<F> {
        self.normalize_or(UnitQuaternion::IDENTITY)
    }
}
