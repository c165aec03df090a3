//! The exponential and logarithm maps between unit quaternions and rotation vectors.
//!
//! A rotation vector φ has the rotation axis as its direction and the angle in radians as its
//! length: q = exp(φ/2) = (cos(|φ|/2), φ/|φ|·sin(|φ|/2)). The forward map is the gyro
//! integrator's kernel (in `ahrs::integrate`, shared with [`exponential`](crate::ahrs::integrate::exponential));
//! this file adds its inverse and puts both on [`UnitQuaternion`].

use crate::axis_angle::axis_angle;
use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> UnitQuaternion<F> {
    /// exp: the rotation by the rotation vector `phi_rad` (axis φ/|φ|, angle |φ| radians, any
    /// length), [`from_axis_angle`](UnitQuaternion::from_axis_angle)`(φ, |φ|)`. The axis has the
    /// same coordinates in both frames, as the rotation leaves it fixed. Exact at φ = 0 and
    /// accurate to rounding for small angles (a series replaces sin/cos there).
    ///
    /// Errors: [`AttitudeError::NonFinite`] when a component is NaN or infinite, or |φ|²
    /// overflows. With another backend:
    /// [`WithMath::<UnitQuaternion<F>, M>::from_rotation_vector_rad`](WithMath::from_rotation_vector_rad).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_rotation_vector_rad([0.0, 0.0, 0.5]).unwrap();
    /// let same = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.5);
    /// assert!(q.angle_to(&same) < 1e-15);
    /// ```
    #[inline(always)]
    pub fn from_rotation_vector_rad(phi_rad: [F; 3]) -> Result<Self, AttitudeError> {
        WithMath::<Self, F::DefaultMath>::from_rotation_vector_rad(phi_rad)
    }

    /// log: the rotation vector φ of this rotation, the shorter way round (|φ| ∈ [0, π]), so
    /// `q` and `-q` give the same φ; a half turn (q0 = 0) gives the φ along +(q1, q2, q3).
    /// `from_rotation_vector_rad(q.to_rotation_vector_rad())` is `q` (or `-q`) to rounding.
    ///
    /// It is [`to_axis_angle`](UnitQuaternion::to_axis_angle)'s axis times its angle, an atan2
    /// of the vector part's norm and |q0| that is accurate for every angle (an `acos(q0)` loses
    /// half its digits near 0 and π). With another backend:
    /// [`WithMath::to_rotation_vector_rad`].
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], -0.75);
    /// let phi = q.to_rotation_vector_rad();
    /// assert!(phi[0].abs() < 1e-15 && (phi[1] + 0.75).abs() < 1e-15 && phi[2].abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn to_rotation_vector_rad(&self) -> [F; 3] {
        self.with_math::<F::DefaultMath>().to_rotation_vector_rad()
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::from_rotation_vector_rad`], with the backend `M`.
    #[inline]
    pub fn from_rotation_vector_rad(phi_rad: [F; 3]) -> Result<UnitQuaternion<F>, AttitudeError> {
        Self::rotation_vector_to_quaternion(phi_rad)
    }

    /// As [`UnitQuaternion::to_rotation_vector_rad`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn to_rotation_vector_rad(self) -> [F; 3] {
        let (axis, angle_rad) = axis_angle::<F, M>(self.get());
        axis.map(|c| c * angle_rad)
    }
}
