//! Building a [`UnitQuaternion`] from a rotation: an axis and an angle, a rotation vector (the
//! exponential map, whose kernel the gyro integrators of `ahrs::integrate` and the filters
//! apply), and the shortest arc that turns one direction into another (with `arc_to_up`, the
//! tilt kernel of the filters and of a tilt-only start).
//!
//! A rotation vector φ has the rotation axis as its direction and the angle in radians as its
//! length: q = exp(φ/2) = (cos(|φ|/2), φ/|φ|·sin(|φ|/2)); its inverse, the logarithm, is in
//! `conversion.rs`.

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::{unit_from_sin_cos, UnitQuaternion};
use crate::vec3::{self, cross, try_unit};

impl<F: Real> UnitQuaternion<F> {
    /// The rotation by `angle_rad` about `axis` (eq. 9.2.31), the axis given in the navigation
    /// frame. The axis need not be unit length.
    ///
    /// A zero or non-finite axis, or a non-finite angle, gives [`UnitQuaternion::IDENTITY`].
    /// With another backend: [`WithMath::<UnitQuaternion<F>, M>::from_axis_angle`](WithMath::from_axis_angle).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, 2.0], core::f64::consts::PI);
    /// assert!((q.q0).abs() < 1e-15 && (q.q3 - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn from_axis_angle(axis: [F; 3], angle_rad: F) -> Self {
        WithMath::<Self, F::DefaultMath>::from_axis_angle(axis, angle_rad)
    }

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
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::from_axis_angle`], with the backend `M`.
    #[must_use]
    pub fn from_axis_angle(axis: [F; 3], angle_rad: F) -> UnitQuaternion<F> {
        let Ok(u) = Quaternion::new(F::ZERO, axis[0], axis[1], axis[2])
            .with_math::<M>()
            .try_normalize()
        else {
            return UnitQuaternion::IDENTITY;
        };
        if !angle_rad.is_finite() {
            return UnitQuaternion::IDENTITY;
        }
        let (s, c) = M::sin_cos(angle_rad * F::HALF);
        unit_from_sin_cos::<F, M>(Quaternion::new(c, u.q1 * s, u.q2 * s, u.q3 * s))
    }

    /// As [`UnitQuaternion::from_rotation_vector_rad`], with the backend `M`.
    #[inline]
    pub fn from_rotation_vector_rad(phi_rad: [F; 3]) -> Result<UnitQuaternion<F>, AttitudeError> {
        Self::rotation_vector_to_quaternion(phi_rad)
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

impl<F: Real> UnitQuaternion<F> {
    /// The smallest rotation that turns the direction `from` into the direction `to` (any
    /// nonzero lengths): q with `q * unit(from) = unit(to)`. Read with this crate's
    /// convention, q is the body-to-navigation attitude that makes the body vector `from` point
    /// along the navigation vector `to`.
    ///
    /// - Parallel directions give the identity (to rounding).
    /// - Opposite directions (`to` = −k·`from`): every axis perpendicular to `from` gives a
    ///   shortest arc; the one taken is a half turn about unit(from × e), e the coordinate axis
    ///   along `from`'s smallest component (the first of equals). Nearly opposite directions
    ///   are handled without that choice and stay accurate.
    /// - Errors: [`AttitudeError::Zero`] when either vector is zero, [`AttitudeError::NonFinite`]
    ///   when a component is NaN or infinite.
    ///
    /// With another backend: [`WithMath::<UnitQuaternion<F>, M>::from_rotation_arc`](WithMath::from_rotation_arc).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// // The accelerometer's "up" in the body frame, turned onto the navigation frame's up.
    /// let q = UnitQuaternion::<f64>::from_rotation_arc([0.0, 3.0, 4.0], [0.0, 0.0, 1.0]).unwrap();
    /// let up = q * [0.0, 0.6, 0.8];
    /// assert!(up[0].abs() < 1e-15 && up[1].abs() < 1e-15 && (up[2] - 1.0).abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn from_rotation_arc(from: [F; 3], to: [F; 3]) -> Result<Self, AttitudeError> {
        WithMath::<Self, F::DefaultMath>::from_rotation_arc(from, to)
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::from_rotation_arc`], with the backend `M`.
    #[inline]
    pub fn from_rotation_arc(from: [F; 3], to: [F; 3]) -> Result<UnitQuaternion<F>, AttitudeError> {
        rotation_arc::<F, M>(from, to)
    }
}

/// q = (|a + b|/2, a × h) with a, b the unit vectors and h = (a + b)/|a + b| the half-vector,
/// which is (a·h, a × h) written so that it stays accurate up to opposite directions: there
/// a + b loses its (second-order) component along a to rounding, which a·h would need but
/// neither |a + b| nor a × h does. Only a + b = 0 exactly needs the half-turn choice.
#[inline]
fn rotation_arc<F: Real, M: Math<F>>(
    from: [F; 3],
    to: [F; 3],
) -> Result<UnitQuaternion<F>, AttitudeError> {
    let a = try_unit::<F, M>(from)?;
    let b = try_unit::<F, M>(to)?;
    let sum = Quaternion::new(F::ZERO, a[0] + b[0], a[1] + b[1], a[2] + b[2]);
    let Ok(h) = sum.with_math::<M>().try_normalize() else {
        return Ok(half_turn_perpendicular_to::<F, M>(a));
    };
    let v = cross(a, [h.q1, h.q2, h.q3]);
    // |a + b| as (a + b)·h: exact to rounding with every backend's normalization.
    let cos_half = sum.dot(&h) * F::HALF;
    // Unit to rounding (cos²(θ/2) + sin²(θ/2)); normalizing once more keeps the type's
    // tolerance with an approximate backend's unit vectors too.
    Quaternion::new(cos_half, v[0], v[1], v[2])
        .with_math::<M>()
        .try_normalize()
}

/// The shortest arc from the unit vector `v` to straight up (0, 0, 1), the tilt correction of
/// the filters and of a tilt-only start: `from_rotation_arc(v, z)` for a vector already unit,
/// at the cost of one normalization (axis v × z, angle acos(v_z)). Exactly opposite (v_z = −1,
/// no horizontal part) has no unique axis; the half turn about x is taken. The result never has
/// a vertical part (q3 = 0), and it is unit within the type's tolerance for every input, also
/// when |v| is 1 only to the rounding of the caller's normalization.
pub(crate) fn arc_to_up<F: Real, M: Math<F>>(v: [F; 3]) -> UnitQuaternion<F> {
    // q ∝ (1 + v·z, v × z) = (1 + v_z, v_y, −v_x, 0), normalized. Near upside down 1 + v_z
    // cancels: a rounding δ of |v|² = 1 would become a relative error δ/(1 + v_z) of the
    // scalar part, so there it is taken as h²/(1 − v_z) (h² = v_x² + v_y², equal for |v| = 1),
    // which has no cancellation. Normalizing the result, rather than scaling by 1/√(2(1 + v_z)),
    // keeps |q| = 1 whatever |v| is.
    let h2 = v[0] * v[0] + v[1] * v[1];
    let scalar = if v[2] >= F::ZERO {
        F::ONE + v[2]
    } else {
        h2 / (F::ONE - v[2])
    };
    Quaternion::new(scalar, v[1], -v[0], F::ZERO)
        .with_math::<M>()
        .try_normalize()
        .unwrap_or(UnitQuaternion::new_unchecked(Quaternion::new(
            F::ZERO,
            F::ONE,
            F::ZERO,
            F::ZERO,
        )))
}

/// The rotation by π about a unit axis perpendicular to the unit vector `a`.
fn half_turn_perpendicular_to<F: Real, M: Math<F>>(a: [F; 3]) -> UnitQuaternion<F> {
    let (x, y, z) = (a[0].abs(), a[1].abs(), a[2].abs());
    let e = if x <= y && x <= z {
        [F::ONE, F::ZERO, F::ZERO]
    } else if y <= z {
        [F::ZERO, F::ONE, F::ZERO]
    } else {
        [F::ZERO, F::ZERO, F::ONE]
    };
    // |a × e| ≥ √(2/3) for the least-aligned axis, so this normalization cannot fail; the
    // fallback, exactly unit, only answers rather than panics.
    let axis = cross(a, e);
    Quaternion::new(F::ZERO, axis[0], axis[1], axis[2])
        .with_math::<M>()
        .try_normalize()
        .unwrap_or(UnitQuaternion::new_unchecked(Quaternion::new(
            F::ZERO,
            e[1],
            e[2],
            e[0],
        )))
}
