//! Operations on unit quaternions: composing rotations, the inverse, the canonical sign,
//! rotating a vector and the angle between two attitudes.

use core::ops::{Mul, MulAssign};

use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::conversion::axis_angle;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> UnitQuaternion<F> {
    /// The inverse rotation, q* (for a unit quaternion the conjugate is the inverse); its DCM
    /// is C_n^b.
    #[must_use]
    #[inline]
    pub fn inverse(&self) -> Self {
        Self::new_unchecked(self.q.conjugate())
    }

    /// The same rotation with q0 ≥ 0; see [`Quaternion::canonical`].
    #[must_use]
    #[inline]
    pub fn canonical(&self) -> Self {
        Self::new_unchecked(self.q.canonical())
    }

    /// Rotates a body-frame vector into the navigation frame: v_n = C_b^n · v_b = q ⊗ v_b ⊗ q*.
    #[must_use]
    #[inline]
    pub fn rotate_body_to_nav(&self, v_b: [F; 3]) -> [F; 3] {
        self.q.rotate_body_to_nav(v_b)
    }

    /// Rotates a navigation-frame vector into the body frame: v_b = C_n^b · v_n.
    #[must_use]
    #[inline]
    pub fn rotate_nav_to_body(&self, v_n: [F; 3]) -> [F; 3] {
        self.q.rotate_nav_to_body(v_n)
    }

    /// The angle in [0, π] radians of the rotation that takes `self` to `other`; 0 for q and −q.
    /// It is the angle of [`to_axis_angle`](UnitQuaternion::to_axis_angle) of `self* ⊗ other`,
    /// so small angles are accurate relative to their size with every backend (against the
    /// identity down to 1e-10 rad and below; between two arbitrary attitudes the product's
    /// rounding, about ε, is the floor).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let tiny = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 1e-10);
    /// assert!((tiny.angle_to(&UnitQuaternion::IDENTITY) / 1e-10 - 1.0).abs() < 1e-6);
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], 0.25);
    /// assert!((q.angle_to(&UnitQuaternion::IDENTITY) - 0.25).abs() < 1e-15);
    /// assert_eq!(q.angle_to(&-q), 0.0);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn angle_to(&self, other: &Self) -> F {
        self.with_math::<F::DefaultMath>().angle_to(other)
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::angle_to`], with the backend `M`.
    #[must_use]
    pub fn angle_to(self, other: &UnitQuaternion<F>) -> F {
        // The angle of the log map: a normalization, not a square root (an approximate
        // backend's sqrt is off by its full error for tiny vector parts), and a small-angle
        // series that keeps tiny angles relatively accurate with every backend.
        axis_angle::<F, M>(&(self.into_inner().conjugate() * **other)).1
    }
}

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
