//! Interpolation between two attitudes: slerp (constant angular rate) and nlerp (cheaper,
//! same path, non-uniform rate).

use crate::ahrs::integrate::rotation_vector_to_quaternion_with;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::rotation_vector::log_rad;

/// a ⊗ exp(t·log(a* ⊗ b)) for unit a and b; `a` for a non-finite t or one so large that t·φ
/// overflows.
///
/// Going through the rotation vector of the relative rotation, instead of the textbook
/// sin((1−t)θ)/sin θ weights, needs no near-parallel special case: the exponential's series
/// takes over for small angles, and log already takes the shorter way round.
#[inline]
pub(crate) fn slerp<F: Real, M: Math<F>>(
    a: &Quaternion<F>,
    b: &Quaternion<F>,
    t: F,
) -> Quaternion<F> {
    if !t.is_finite() {
        return *a;
    }
    let phi = log_rad::<F, M>(&(a.conjugate() * *b));
    match rotation_vector_to_quaternion_with::<F, M>([phi[0] * t, phi[1] * t, phi[2] * t]) {
        Ok(step) => *a * step,
        Err(_) => *a,
    }
}

/// (1 − t)·a + t·b', normalized, with b' = ±b on a's side (a·b' ≥ 0); `a` when t is not finite
/// or the blend overflows. For unit a and b the blend's norm is at least 1/√2 for every finite
/// t, so it never meets the zero quaternion.
#[inline]
pub(crate) fn nlerp<F: Real, M: Math<F>>(
    a: &Quaternion<F>,
    b: &Quaternion<F>,
    t: F,
) -> Quaternion<F> {
    if !t.is_finite() {
        return *a;
    }
    let tb = if a.dot(b) < F::ZERO { -t } else { t };
    let ta = F::ONE - t;
    Quaternion::new(
        a.q0 * ta + b.q0 * tb,
        a.q1 * ta + b.q1 * tb,
        a.q2 * ta + b.q2 * tb,
        a.q3 * ta + b.q3 * tb,
    )
    .try_normalize_with::<M>()
    .unwrap_or(*a)
}
