//! The shortest-arc rotation that turns one direction into another.

use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::{cross, Quaternion};
use crate::real::Real;

/// The unit vector along `v`: the quaternion normalization, which rescales exactly first so
/// that tiny and huge vectors lose nothing.
#[inline]
fn unit<F: Real, M: Math<F>>(v: [F; 3]) -> Result<[F; 3], AttitudeError> {
    let u = Quaternion::new(F::ZERO, v[0], v[1], v[2]).try_normalize_with::<M>()?;
    Ok([u.q1, u.q2, u.q3])
}

/// The unit quaternion q of the smallest rotation with q ⊗ from ⊗ q* ∥ to (both directions,
/// any nonzero length). `Err` when either vector is zero or not finite.
///
/// q = (a·h, a × h) with a, b the unit vectors and h the unit half-vector a + b: this stays
/// accurate up to the antiparallel case (a + b is exact by Sterbenz's lemma as b → −a), where
/// cos θ-based forms lose half the digits. For exactly opposite directions (a + b = 0) every
/// axis perpendicular to a is a shortest arc: the rotation is π about unit(a × e), e the
/// coordinate axis along a's smallest component.
#[inline]
pub(crate) fn rotation_arc<F: Real, M: Math<F>>(
    from: [F; 3],
    to: [F; 3],
) -> Result<Quaternion<F>, AttitudeError> {
    let a = unit::<F, M>(from)?;
    let b = unit::<F, M>(to)?;
    let sum = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let Ok(h) = unit::<F, M>(sum) else {
        return Ok(half_turn_perpendicular_to::<F, M>(a));
    };
    let v = cross(a, h);
    Ok(Quaternion::new(
        a[0] * h[0] + a[1] * h[1] + a[2] * h[2],
        v[0],
        v[1],
        v[2],
    ))
}

/// The rotation by π about a unit axis perpendicular to the unit vector `a`.
fn half_turn_perpendicular_to<F: Real, M: Math<F>>(a: [F; 3]) -> Quaternion<F> {
    let (x, y, z) = (a[0].abs(), a[1].abs(), a[2].abs());
    let e = if x <= y && x <= z {
        [F::ONE, F::ZERO, F::ZERO]
    } else if y <= z {
        [F::ZERO, F::ONE, F::ZERO]
    } else {
        [F::ZERO, F::ZERO, F::ONE]
    };
    // |a × e| ≥ √(2/3) for the least-aligned axis, so this normalization cannot fail.
    let axis = unit::<F, M>(cross(a, e)).unwrap_or([e[1], e[2], e[0]]);
    Quaternion::new(F::ZERO, axis[0], axis[1], axis[2])
}
