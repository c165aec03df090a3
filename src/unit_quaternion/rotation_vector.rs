//! The exponential and logarithm maps between unit quaternions and rotation vectors.
//!
//! A rotation vector φ has the rotation axis as its direction and the angle in radians as its
//! length: q = exp(φ/2) = (cos(|φ|/2), φ/|φ|·sin(|φ|/2)). Both maps live here; the gyro
//! integrators ([`exponential`](crate::ahrs::integrate::exponential) and the others in
//! `ahrs::integrate`) and the filters apply the forward one.

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::conversion::axis_angle;
use crate::unit_quaternion::{unit_from_sin_cos, UnitQuaternion};
use crate::vec3;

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
    /// of the vector part's norm and |q0| (an `acos(q0)` loses half its digits near 0 and π).
    /// Below 0.126 rad in f32 (5.6e-3 rad in f64) a series replaces the atan2, so small angles
    /// are accurate to rounding relative to their size with every backend (down to the
    /// smallest normal vector part); above, the angle carries the backend's absolute atan2
    /// error (docs/accuracy.md). With another backend: [`WithMath::to_rotation_vector_rad`].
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

    /// The kernel of [`UnitQuaternion::from_rotation_vector_rad`] (exp(φ/2)), which the
    /// integrators of `ahrs::integrate` and the filters apply: a series replaces sin/cos below
    /// 0.5 rad in f32 and 0.017 rad in f64 (accurate to rounding, exact identity at φ = 0, and
    /// no sin_cos call for ordinary gyro steps); `Err` when φ is not finite or |φ|² overflows.
    pub(crate) fn rotation_vector_to_quaternion(
        phi_rad: [F; 3],
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        let theta2 = vec3::dot(phi_rad, phi_rad);
        if !theta2.is_finite() {
            return Err(AttitudeError::NonFinite);
        }
        // cos(θ/2) and sin(θ/2)/θ by their series below a type-dependent angle: no division by
        // a tiny θ, exact at 0, and no sin_cos call for the small steps a fast loop takes.
        let (c, sinc_half, from_sin_cos) = if theta2 < F::ROTATION_VECTOR_SERIES_MAX_SQUARED {
            let t4 = theta2 * theta2;
            let c = F::ONE - theta2 / F::from_u32(8) + t4 / F::from_u32(384)
                - t4 * theta2 / F::from_u32(46080);
            let s = F::HALF - theta2 / F::from_u32(48) + t4 / F::from_u32(3840);
            (c, s, false)
        } else {
            let theta = M::sqrt(theta2);
            let (s, c) = M::sin_cos(theta * F::HALF);
            (c, s / theta, true)
        };
        let q = Quaternion::new(
            c,
            phi_rad[0] * sinc_half,
            phi_rad[1] * sinc_half,
            phi_rad[2] * sinc_half,
        );
        Ok(if from_sin_cos {
            unit_from_sin_cos::<F, M>(q)
        } else {
            // The series is unit to rounding by construction.
            UnitQuaternion::new_unchecked(q)
        })
    }
}
