//! Operations on a [`Quaternion`]: products, conjugate and inverse, the canonical sign,
//! rotating vectors and the angle between two attitudes.

use core::ops::{Mul, Neg};

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::vec3::cross;

impl<F: Real> Quaternion<F> {
    /// The dot product of the components; |dot| = 1 for the same unit rotation, whatever the sign.
    #[must_use]
    #[inline]
    pub fn dot(&self, other: &Self) -> F {
        self.q0 * other.q0 + self.q1 * other.q1 + self.q2 * other.q2 + self.q3 * other.q3
    }

    /// The conjugate (q0, −q1, −q2, −q3): for a unit quaternion, the inverse rotation, whose
    /// DCM is C_n^b.
    #[must_use]
    #[inline]
    pub fn conjugate(&self) -> Self {
        Self::new(self.q0, -self.q1, -self.q2, -self.q3)
    }

    /// The same rotation with q0 ≥ 0 (and, when q0 = 0, the first nonzero of q1, q2, q3
    /// positive), so that equal rotations compare equal.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// assert_eq!(Quaternion::new(-1.0f32, 0.0, 0.0, 0.0).canonical(), Quaternion::IDENTITY);
    /// ```
    #[must_use]
    pub fn canonical(&self) -> Self {
        let lead = if self.q0 != F::ZERO {
            self.q0
        } else if self.q1 != F::ZERO {
            self.q1
        } else if self.q2 != F::ZERO {
            self.q2
        } else {
            self.q3
        };
        if lead < F::ZERO {
            -*self
        } else {
            *self
        }
    }

    /// Rotates a body-frame vector into the navigation frame: v_n = C_b^n · v_b.
    ///
    /// For a unit q this is q ⊗ v_b ⊗ q*. For any q it is exactly
    /// [`to_dcm_unit_form`](Quaternion::to_dcm_unit_form)`().mul_vec(v_b)` (eq. 9.2.33); it is
    /// *not* [`to_dcm`](Quaternion::to_dcm)`().mul_vec(v_b)` (eq. 9.2.34, which scales with
    /// |q|²) unless |q| = 1. For a rotation whatever q's drift, normalize first
    /// ([`UnitQuaternion::rotate_body_to_nav`](crate::UnitQuaternion::rotate_body_to_nav)).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// // Pitched up 90° (textbook: about the body x axis, right wing): the nose (body y) points up.
    /// let q = UnitQuaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], core::f64::consts::FRAC_PI_2).into_inner();
    /// let up = q.rotate_body_to_nav([0.0, 1.0, 0.0]);
    /// assert!((up[2] - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline]
    pub fn rotate_body_to_nav(&self, v_b: [F; 3]) -> [F; 3] {
        // v' = v + 2·q0·(u × v) + 2·u × (u × v), u the vector part.
        let u = [self.q1, self.q2, self.q3];
        let t = cross(u, v_b);
        let t = [t[0] * F::TWO, t[1] * F::TWO, t[2] * F::TWO];
        let ut = cross(u, t);
        [
            v_b[0] + self.q0 * t[0] + ut[0],
            v_b[1] + self.q0 * t[1] + ut[1],
            v_b[2] + self.q0 * t[2] + ut[2],
        ]
    }

    /// Rotates a navigation-frame vector into the body frame: v_b = C_n^b · v_n (the same
    /// non-unit convention as [`Quaternion::rotate_body_to_nav`], with the conjugate).
    #[must_use]
    #[inline]
    pub fn rotate_nav_to_body(&self, v_n: [F; 3]) -> [F; 3] {
        self.conjugate().rotate_body_to_nav(v_n)
    }

    /// The angle in [0, π] radians of the rotation that takes `self` to `other`; 0 for q and −q.
    /// Both are normalized first; a zero or non-finite input gives π (as far apart as it gets).
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = attitude::UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], 0.25).into_inner();
    /// assert!((q.angle_to(&Quaternion::IDENTITY) - 0.25).abs() < 1e-15);
    /// assert_eq!(q.angle_to(&-q), 0.0);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn angle_to(&self, other: &Self) -> F {
        self.with_math::<F::DefaultMath>().angle_to(other)
    }

    /// The multiplicative inverse q*/|q|², so that q ⊗ q⁻¹ = q⁻¹ ⊗ q = 1; for a unit quaternion
    /// it is the conjugate ([`UnitQuaternion::inverse`](crate::UnitQuaternion::inverse)).
    ///
    /// Errors: [`AttitudeError::Zero`] for the zero quaternion, [`AttitudeError::NonFinite`]
    /// for a NaN or infinite component or when the inverse itself overflows (|q| below about
    /// 3e-39 in `f32`, 6e-309 in `f64`, where 1/|q| passes the largest finite value). Tiny and
    /// huge inputs are rescaled exactly first, so |q|² never overflows on the way.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = Quaternion::new(0.0f64, 2.0, 0.0, 0.0);
    /// assert_eq!(q.try_inverse(), Ok(Quaternion::new(0.0, -0.5, 0.0, 0.0)));
    /// assert!(Quaternion::new(0.0f64, 0.0, 0.0, 0.0).try_inverse().is_err());
    /// ```
    pub fn try_inverse(&self) -> Result<Self, AttitudeError> {
        // q = self·s with |q|² in a safe range, so self⁻¹ = s·q*/|q|².
        let (q, s) = self.scaled_into_safe_range()?;
        let k = s / q.norm_squared();
        let inv = Self::new(q.q0 * k, -q.q1 * k, -q.q2 * k, -q.q3 * k);
        if inv.to_array().iter().all(|x| x.is_finite()) {
            Ok(inv)
        } else {
            Err(AttitudeError::NonFinite)
        }
    }
}

impl<F: Real, M: Math<F>> WithMath<Quaternion<F>, M> {
    /// As [`Quaternion::angle_to`], with the backend `M`.
    #[must_use]
    pub fn angle_to(self, other: &Quaternion<F>) -> F {
        match (self.try_normalize(), other.with_math::<M>().try_normalize()) {
            (Ok(a), Ok(b)) => a.with_math::<M>().angle_to(&b),
            _ => F::PI,
        }
    }
}

impl<F: Real> Mul for Quaternion<F> {
    type Output = Self;

    /// The Hamilton product `self ⊗ rhs`: the rotation `rhs` applied in the frame `self` leads to
    /// (C(self ⊗ rhs) = C(self)·C(rhs)).
    #[inline]
    fn mul(self, r: Self) -> Self {
        let l = self;
        Self::new(
            l.q0 * r.q0 - l.q1 * r.q1 - l.q2 * r.q2 - l.q3 * r.q3,
            l.q0 * r.q1 + l.q1 * r.q0 + l.q2 * r.q3 - l.q3 * r.q2,
            l.q0 * r.q2 - l.q1 * r.q3 + l.q2 * r.q0 + l.q3 * r.q1,
            l.q0 * r.q3 + l.q1 * r.q2 - l.q2 * r.q1 + l.q3 * r.q0,
        )
    }
}

impl<F: Real> Neg for Quaternion<F> {
    type Output = Self;

    /// All four components negated: the same rotation.
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.q0, -self.q1, -self.q2, -self.q3)
    }
}
