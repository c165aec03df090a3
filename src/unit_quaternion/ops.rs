//! Operators on unit quaternions (composing rotations, rotating a vector) and the inverse of
//! an arbitrary quaternion.

use core::ops::{Mul, MulAssign};

use crate::error::AttitudeError;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> Mul for UnitQuaternion<F> {
    type Output = Self;

    /// The composition `self ⊗ rhs`, C(self ⊗ rhs) = C(self)·C(rhs): `body_to_nav * sensor_to_body`
    /// is the sensor-to-navigation attitude.
    ///
    /// The product of two unit quaternions is unit up to rounding; one Newton step toward
    /// |q| = 1 (q·(3 − |q|²)/2, no square root) removes that rounding, so a long chain of
    /// products keeps the type's norm tolerance.
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let z = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, 1.0], 0.25);
    /// let both = z * z;
    /// assert!((both.angle_to(&UnitQuaternion::IDENTITY) - 0.5).abs() < 1e-15);
    /// ```
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        let p = self.into_inner() * rhs.into_inner();
        let k = (F::ONE + F::TWO - p.norm_squared()) * F::HALF;
        UnitQuaternion::new_unchecked(Quaternion::new(p.q0 * k, p.q1 * k, p.q2 * k, p.q3 * k))
    }
}

impl<F: Real> MulAssign for UnitQuaternion<F> {
    /// `*self = *self * rhs`: `attitude *= step` applies `step` in the body frame.
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = *self * rhs;
    }
}

impl<F: Real> Mul<[F; 3]> for UnitQuaternion<F> {
    type Output = [F; 3];

    /// Rotates a body-frame vector into the navigation frame: `q * v_b` is v_n = C_b^n · v_b,
    /// [`UnitQuaternion::rotate_body_to_nav`]. For the other direction use
    /// [`UnitQuaternion::rotate_nav_to_body`] or `q.inverse() * v_n`.
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, 1.0], core::f64::consts::FRAC_PI_2);
    /// let v_n = q * [1.0, 0.0, 0.0];
    /// assert!(v_n[0].abs() < 1e-15 && (v_n[1] - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    fn mul(self, v_b: [F; 3]) -> [F; 3] {
        self.rotate_body_to_nav(v_b)
    }
}

impl<F: Real> Quaternion<F> {
    /// The multiplicative inverse q*/|q|², so that q ⊗ q⁻¹ = q⁻¹ ⊗ q = 1; for a unit quaternion
    /// it is the conjugate ([`UnitQuaternion::inverse`]).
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
