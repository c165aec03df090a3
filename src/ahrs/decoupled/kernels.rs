//! The filter's own numerical kernels: low-pass steps and gains, clamps, near-unit
//! renormalization and small-angle trigonometry, written for values near unit size (sensor
//! readings, unit quaternions), so no overflow rescaling is done here. 3-vector algebra is the
//! crate's (`crate::vec3`).

use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

pub(super) type V3<F> = [F; 3];

/// `state += k·(x − state)`: one step of a first-order low-pass filter with gain `k` in (0, 1].
/// Returns the new state, so that a caller that goes on with it keeps it in registers
/// (read back from `state`, it is stored and loaded again: the compiler copies a `[f32; 3]`
/// through integer registers and does not see that it just wrote it).
#[inline]
pub(super) fn lowpass<F: Real>(state: &mut V3<F>, x: V3<F>, k: F) -> V3<F> {
    state[0] += k * (x[0] - state[0]);
    state[1] += k * (x[1] - state[1]);
    state[2] += k * (x[2] - state[2]);
    *state
}

/// The smaller of `x` and `limit`, by a comparison: `f32::min` is a library call (`fminf`) on
/// a Cortex-M4F, and per-sample timers and clamps need no NaN rule (their inputs are finite).
#[inline]
pub(super) fn at_most<F: Real>(x: F, limit: F) -> F {
    if x > limit {
        limit
    } else {
        x
    }
}

/// The larger of `x` and `limit`, by a comparison (see [`at_most`]).
#[inline]
pub(super) fn at_least<F: Real>(x: F, limit: F) -> F {
    if x < limit {
        limit
    } else {
        x
    }
}

/// Gain of a first-order low-pass with time constant `tau_s` sampled every `dt_s`:
/// dt/(τ + dt), the backward-Euler discretisation. It needs no `exp`, lies in (0, 1) for any
/// positive dt (so a long gap cannot make the filter overshoot), and approaches dt/τ for dt ≪ τ.
#[inline]
pub(super) fn lowpass_gain<F: Real>(tau_s: F, dt_s: F) -> F {
    dt_s / (tau_s + dt_s)
}

/// 1/√n2 by one Newton step from 1 when |n2 − 1| < 2⁻¹⁰ (error below 3(n2 − 1)²/8 < 4e-7,
/// and the next call corrects it again), else `None` (also for NaN, which fails the
/// comparison). Three flops instead of a square root and a division.
#[inline]
fn newton_near_one<F: Real>(n2: F) -> Option<F> {
    let d = n2 - F::ONE;
    // 2⁻¹⁰, built exactly without an f64 constant (no conversion at run time in debug).
    let near = F::ONE / F::from_u32(1024);
    (d.abs() < near).then(|| F::ONE - F::HALF * d)
}

/// 1/|v| for a squared norm `n2` known to be close to 1: [`newton_near_one`], else the
/// backend's root; `None` for a degenerate norm (zero, tiny or non-finite). Per-sample
/// renormalisations almost always take the first branch, which needs no other test: a NaN
/// or a degenerate norm falls through to the checks.
#[inline]
pub(super) fn inv_norm_near_one<F: Real, M: Math<F>>(n2: F) -> Option<F> {
    match newton_near_one(n2) {
        Some(r) => Some(r),
        None if !n2.is_finite() || n2 <= F::EPSILON => None,
        None => Some(M::inv_sqrt(n2)),
    }
}

/// Normalises a quaternion that is known to be close to unit length; a degenerate result
/// (zero or non-finite) gives `fallback`, so the state can never become NaN.
#[inline]
pub(super) fn renormalize<F: Real, M: Math<F>>(
    q: Quaternion<F>,
    fallback: Quaternion<F>,
) -> Quaternion<F> {
    let Some(r) = inv_norm_near_one::<F, M>(q.norm_squared()) else {
        return fallback;
    };
    Quaternion::new(q.q0 * r, q.q1 * r, q.q2 * r, q.q3 * r)
}

/// atan2(y, x) for the small angles of steady tracking (x > 0, |y| < x/10) as the series
/// t − t³/3 + t⁵/5 − t⁷/7 in t = y/x (error below t⁹/9 < 1.2e-10), the backend's atan2 otherwise.
pub(super) fn small_atan2<F: Real, M: Math<F>>(y: F, x: F) -> F {
    if x > F::ZERO && y.abs() * F::from_u32(10) < x {
        let t = y / x;
        let t2 = t * t;
        let (c3, c5, c7) = (F::from_u32(3), F::from_u32(5), F::from_u32(7));
        t * (F::ONE - t2 * (F::ONE / c3 - t2 * (F::ONE / c5 - t2 / c7)))
    } else {
        M::atan2(y, x)
    }
}

/// (sin x, cos x): a short series for |x| < 0.1 (the heading corrections of steady state,
/// where the error of x⁷/5040 < 2e-11 only changes a feedback gain by that fraction), the
/// backend's sin_cos above (the first samples, when the heading jumps to its start value).
pub(super) fn small_sin_cos<F: Real, M: Math<F>>(x: F) -> (F, F) {
    // Integer constants convert exactly with a single instruction, unlike an f64 constant.
    if x.abs() * F::from_u32(10) < F::ONE {
        let x2 = x * x;
        let s = x * (F::ONE - x2 / F::from_u32(6) * (F::ONE - x2 / F::from_u32(20)));
        let c = F::ONE - x2 * F::HALF * (F::ONE - x2 / F::from_u32(12));
        (s, c)
    } else {
        M::sin_cos(x)
    }
}

/// NaN: the mark of an absent value in state that would otherwise need an `Option` (4 bytes
/// more); the scalar trait has no NaN constant.
pub(super) fn nan<F: Real>() -> F {
    F::from_f64(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Libm;

    #[test]
    fn small_atan2_matches_atan2_on_both_branches() {
        for i in -200..=200 {
            for x in [1e-3, 0.5, 1.0, 40.0, -1.0] {
                let y = f64::from(i) * 0.002 * f64::abs(x) + 0.3 * f64::from(i % 7);
                let got = small_atan2::<f64, Libm>(y, x);
                assert!((got - y.atan2(x)).abs() < 1e-9, "{y} {x}: {got}");
            }
        }
    }

    #[test]
    fn inv_norm_near_one_is_close_on_both_branches() {
        for n2 in [0.999, 0.9995, 1.0, 1.0004, 1.002, 4.0, 1e-3] {
            let got = inv_norm_near_one::<f64, Libm>(n2).unwrap_or(f64::NAN);
            let want = 1.0 / f64::sqrt(n2);
            assert!((got - want).abs() <= 4e-7 * want, "{n2}: {got} vs {want}");
        }
        for n2 in [0.0, 1e-20, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(inv_norm_near_one::<f64, Libm>(n2), None, "{n2}");
        }
    }
}
