//! A [`UnitQuaternion`] as other forms of its rotation: an axis and an angle (the inverse of
//! [`UnitQuaternion::from_axis_angle`]), a rotation vector (the logarithm, the inverse of
//! [`UnitQuaternion::from_rotation_vector_rad`]) and C_b^n (the Euler extractions are generated
//! per order in `src/euler/mod.rs`).

use crate::dcm::Dcm;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> UnitQuaternion<F> {
    /// The unit rotation axis and the angle in [0, π] radians, the shorter way round, so `q`
    /// and `-q` give the same pair and `from_axis_angle(axis, angle)` rebuilds `q` (or `-q`).
    /// The axis has the same coordinates in both frames (the rotation leaves it fixed).
    ///
    /// The identity, where every axis is right, gives `([1, 0, 0], 0)`. A half turn (q0 = 0)
    /// gives the axis along +(q1, q2, q3). The axis stays exact for angles so small that the
    /// vector part's square underflows (it is normalized with an exact rescaling first).
    /// With another backend: [`WithMath::to_axis_angle`].
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, -2.0], 0.5);
    /// let (axis, angle_rad) = q.to_axis_angle();
    /// assert!((axis[2] + 1.0).abs() < 1e-15 && (angle_rad - 0.5).abs() < 1e-15);
    /// assert_eq!(UnitQuaternion::<f64>::IDENTITY.to_axis_angle(), ([1.0, 0.0, 0.0], 0.0));
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn to_axis_angle(&self) -> ([F; 3], F) {
        self.with_math::<F::DefaultMath>().to_axis_angle()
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

    /// C_b^n, a rotation matrix (eq. 9.2.34; for a unit q equal to eq. 9.2.33 up to rounding).
    #[must_use]
    #[inline]
    pub fn to_dcm(&self) -> Dcm<F> {
        Dcm::from_quaternion(self)
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::to_axis_angle`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn to_axis_angle(self) -> ([F; 3], F) {
        axis_angle::<F, M>(self.get())
    }

    /// As [`UnitQuaternion::to_rotation_vector_rad`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn to_rotation_vector_rad(self) -> [F; 3] {
        let (axis, angle_rad) = axis_angle::<F, M>(self.get());
        axis.map(|c| c * angle_rad)
    }
}

/// (unit axis, angle in [0, π]) of a unit quaternion, or of any finite nonzero one (the angle
/// is an atan2, so it is scale-free), the shorter way round; `([1, 0, 0], 0)` when the vector
/// part is zero.
#[inline]
pub(crate) fn axis_angle<F: Real, M: Math<F>>(q: &Quaternion<F>) -> ([F; 3], F) {
    let sign = if q.q0 < F::ZERO { -F::ONE } else { F::ONE };
    let v = Quaternion::new(F::ZERO, q.q1 * sign, q.q2 * sign, q.q3 * sign);
    match v.with_math::<M>().try_normalize() {
        Ok(u) => {
            // |v| as v·u: the normalization is accurate with every backend, an approximate
            // backend's sqrt need not be.
            let v_norm = v.dot(&u);
            (
                [u.q1, u.q2, u.q3],
                angle_of_half::<F, M>(v_norm, q.q0 * sign),
            )
        }
        Err(_) => ([F::ONE, F::ZERO, F::ZERO], F::ZERO),
    }
}

/// 2·atan2(y, x) for y > 0 and x ≥ 0 (the rotation angle from the vector part's norm and |q0|),
/// relatively accurate for small angles with every backend: the backends' atan2 errors are
/// absolute (a few 1e-7 rad for `Fast`, more for `Micromath`), which is all of a 1e-7 rad
/// angle, so below t = y/x ≈ 0.063 in f32 (angles below 0.126 rad; 2.8e-3 in f64) the series
/// t − t³/3 + t⁵/5 takes over, accurate to rounding there. A half turn (x = 0) makes t infinite
/// and goes to atan2.
#[inline]
fn angle_of_half<F: Real, M: Math<F>>(y: F, x: F) -> F {
    let t = y / x;
    let t2 = t * t;
    if t2 < F::ATAN_SERIES_MAX_SQUARED {
        let five = F::from_u32(5);
        let three = F::from_u32(3);
        F::TWO * t * (F::ONE - t2 / three + t2 * t2 / five)
    } else {
        F::TWO * M::atan2(y, x)
    }
}
