//! The few 3-vector and quaternion operations the filter needs, written for values near unit
//! size (sensor readings, unit quaternions), so no overflow rescaling is done here.

use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

pub(super) type V3<F> = [F; 3];

#[inline]
pub(super) fn dot<F: Real>(a: V3<F>, b: V3<F>) -> F {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(super) fn sub<F: Real>(a: V3<F>, b: V3<F>) -> V3<F> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `state += k·(x − state)`: one step of a first-order low-pass filter with gain `k` in (0, 1].
#[inline]
pub(super) fn lowpass<F: Real>(state: &mut V3<F>, x: V3<F>, k: F) {
    state[0] += k * (x[0] - state[0]);
    state[1] += k * (x[1] - state[1]);
    state[2] += k * (x[2] - state[2]);
}

#[inline]
pub(super) fn norm<F: Real, M: Math<F>>(v: V3<F>) -> F {
    M::sqrt(dot(v, v))
}

/// Gain of a first-order low-pass with time constant `tau_s` sampled every `dt_s`:
/// dt/(τ + dt), the backward-Euler discretisation. It needs no `exp`, lies in (0, 1) for any
/// positive dt (so a long gap cannot make the filter overshoot), and approaches dt/τ for dt ≪ τ.
#[inline]
pub(super) fn lowpass_gain<F: Real>(tau_s: F, dt_s: F) -> F {
    dt_s / (tau_s + dt_s)
}

/// Normalises a quaternion that is known to be close to unit length; a degenerate result
/// (zero or non-finite) gives `fallback`, so the state can never become NaN.
#[inline]
pub(super) fn renormalize<F: Real, M: Math<F>>(
    q: Quaternion<F>,
    fallback: Quaternion<F>,
) -> Quaternion<F> {
    let n2 = q.norm_squared();
    if !n2.is_finite() || n2 <= F::EPSILON {
        return fallback;
    }
    let r = F::ONE / M::sqrt(n2);
    Quaternion::new(q.q0 * r, q.q1 * r, q.q2 * r, q.q3 * r)
}

/// (sin x, cos x): a short series for |x| < 0.1 (the heading corrections of steady state,
/// where the error of x⁷/5040 < 2e-11 only changes a feedback gain by that fraction), the
/// backend's sin_cos above (the first samples, when the heading jumps to its start value).
pub(super) fn small_sin_cos<F: Real, M: Math<F>>(x: F) -> (F, F) {
    if x.abs() < F::from_f64(0.1) {
        let x2 = x * x;
        let s = x * (F::ONE - x2 / F::from_f64(6.0) * (F::ONE - x2 / F::from_f64(20.0)));
        let c = F::ONE - x2 * F::HALF * (F::ONE - x2 / F::from_f64(12.0));
        (s, c)
    } else {
        M::sin_cos(x)
    }
}

/// The smallest rotation that turns the unit vector `v` (navigation frame) into straight up
/// (0, 0, 1): axis v × z, angle acos(v_z). Exactly opposite (v_z = −1) has no unique axis;
/// the half turn about x is taken.
pub(super) fn tilt_to_up<F: Real, M: Math<F>>(v: V3<F>) -> Quaternion<F> {
    let one_plus_z = F::ONE + v[2];
    if !one_plus_z.is_finite() || one_plus_z <= F::from_f64(1e-6) {
        return Quaternion::new(F::ZERO, F::ONE, F::ZERO, F::ZERO);
    }
    // q = (cos(α/2), sin(α/2)·axis) with cos α = v_z: cos(α/2) = sqrt((1+v_z)/2) and
    // sin(α/2)·(v_y, −v_x, 0)/|v_h| = (v_y, −v_x, 0)/(2·cos(α/2)).
    let w = M::sqrt(one_plus_z * F::HALF);
    let k = F::HALF / w;
    Quaternion::new(w, v[1] * k, -v[0] * k, F::ZERO)
}
