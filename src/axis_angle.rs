//! A unit quaternion as a rotation axis and angle (the inverse of `from_axis_angle`).

use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// (unit axis, angle in [0, π] rad) of the unit quaternion `q`, the shorter way round, so
/// `q` and `-q` give the same pair; the x axis and 0 for the identity.
#[inline]
pub(crate) fn to_axis_angle<F: Real, M: Math<F>>(q: &Quaternion<F>) -> ([F; 3], F) {
    let sign = if q.q0 < F::ZERO { -F::ONE } else { F::ONE };
    let v = Quaternion::new(F::ZERO, q.q1 * sign, q.q2 * sign, q.q3 * sign);
    // The rescaling normalization keeps the axis exact even when |v|² underflows.
    match v.try_normalize_with::<M>() {
        Ok(u) => {
            let angle_rad = F::TWO * M::atan2(v.norm_with::<M>(), q.q0 * sign);
            ([u.q1, u.q2, u.q3], angle_rad)
        }
        Err(_) => ([F::ONE, F::ZERO, F::ZERO], F::ZERO),
    }
}
