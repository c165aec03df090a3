//! The crate's one 3-vector vocabulary (`[F; 3]`, crate-internal): products, sums, finiteness,
//! unit vectors. Every module that works on 3-vectors takes them from here.

use crate::error::AttitudeError;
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

/// The unit vector along `v`, or why there is none (`Zero`, `NonFinite`). The quaternion
/// normalization does it, which rescales exactly first so that tiny and huge vectors lose nothing.
#[inline]
pub(crate) fn try_unit<F: Real, M: Math<F>>(v: [F; 3]) -> Result<[F; 3], AttitudeError> {
    let u = Quaternion::new(F::ZERO, v[0], v[1], v[2])
        .with_math::<M>()
        .try_normalize()?;
    Ok([u.q1, u.q2, u.q3])
}

/// The unit vector along `v`, or `None` for a zero or non-finite vector.
#[inline]
pub(crate) fn unit<F: Real, M: Math<F>>(v: [F; 3]) -> Option<[F; 3]> {
    try_unit::<F, M>(v).ok()
}

/// a − b.
#[inline]
pub(crate) fn sub<F: Real>(a: [F; 3], b: [F; 3]) -> [F; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Navigation up (0, 0, 1) seen from the sensor: the third row of C_b^n of the unit `q`.
#[inline]
pub(crate) fn up_in_sensor<F: Real>(q: &Quaternion<F>) -> [F; 3] {
    let (q0, q1, q2, q3) = (q.q0, q.q1, q.q2, q.q3);
    [
        F::TWO * (q1 * q3 - q0 * q2),
        F::TWO * (q2 * q3 + q0 * q1),
        q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
    ]
}
