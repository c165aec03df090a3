//! Small 3-vector helpers shared by the estimators (crate-internal).

use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// a × b.
#[inline]
pub(crate) fn cross<F: Real>(a: [F; 3], b: [F; 3]) -> [F; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a · b.
#[inline]
pub(crate) fn dot<F: Real>(a: [F; 3], b: [F; 3]) -> F {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a + b.
#[inline]
pub(crate) fn add<F: Real>(a: [F; 3], b: [F; 3]) -> [F; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// s · a.
#[inline]
pub(crate) fn scale<F: Real>(a: [F; 3], s: F) -> [F; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `true` when all three components are finite.
#[inline]
pub(crate) fn is_finite<F: Real>(a: [F; 3]) -> bool {
    a[0].is_finite() && a[1].is_finite() && a[2].is_finite()
}

/// The unit vector along `v` and the norm of `v`, or `None` for a zero or non-finite vector.
/// Tiny and huge inputs are rescaled exactly first (through the quaternion normalization),
/// so |v|² never overflows or underflows on the way.
#[inline]
pub(crate) fn unit_and_norm<F: Real, M: Math<F>>(v: [F; 3]) -> Option<([F; 3], F)> {
    let as_q = Quaternion::new(F::ZERO, v[0], v[1], v[2]);
    let u = as_q.with_math::<M>().try_normalize().ok()?;
    Some(([u.q1, u.q2, u.q3], as_q.with_math::<M>().norm()))
}

/// The unit vector along `v`, or `None` for a zero or non-finite vector.
#[inline]
pub(crate) fn unit<F: Real, M: Math<F>>(v: [F; 3]) -> Option<[F; 3]> {
    let u = Quaternion::new(F::ZERO, v[0], v[1], v[2])
        .with_math::<M>()
        .try_normalize()
        .ok()?;
    Some([u.q1, u.q2, u.q3])
}
