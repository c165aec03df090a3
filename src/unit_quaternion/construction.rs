//! The shortest-arc rotation that turns one direction into another.

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3::{cross, try_unit};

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
