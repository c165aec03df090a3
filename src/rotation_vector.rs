//! The exponential and logarithm maps between unit quaternions and rotation vectors.
//!
//! A rotation vector φ has the rotation axis as its direction and the angle in radians as its
//! length, so q = exp(φ/2) = (cos(|φ|/2), φ/|φ|·sin(|φ|/2)). The forward map is the gyro
//! integrator's kernel ([`rotation_vector_to_quaternion`](crate::ahrs::integrate::rotation_vector_to_quaternion));
//! this file adds its inverse.

use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// log: the rotation vector of the unit quaternion `q`, the shorter way round (|φ| ∈ [0, π]),
/// so `q` and `-q` give the same φ.
///
/// The angle comes from an atan2 of the vector part's norm and |q0|, which stays accurate for
/// every angle (an `acos(q0)` loses half its digits near 0 and π).
#[inline]
pub(crate) fn log_rad<F: Real, M: Math<F>>(q: &Quaternion<F>) -> [F; 3] {
    // The shorter way: the hemisphere q0 ≥ 0.
    let sign = if q.q0 < F::ZERO { -F::ONE } else { F::ONE };
    let v = [q.q1 * sign, q.q2 * sign, q.q3 * sign];
    let w = q.q0 * sign;
    let v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if v2 == F::ZERO {
        // Either exactly the identity or a vector part so small that its square underflows;
        // then w = 1 to rounding and 2·v is the angle to rounding.
        return [v[0] * F::TWO, v[1] * F::TWO, v[2] * F::TWO];
    }
    let v_norm = M::sqrt(v2);
    let k = F::TWO * M::atan2(v_norm, w) / v_norm;
    [v[0] * k, v[1] * k, v[2] * k]
}
