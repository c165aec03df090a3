//! How much the inclination trusts the accelerometer: the time constant of its low-pass,
//! set from the motion between `tau_acc_s` and `tau_acc_max_s`.
//!
//! The inclination is the accelerometer low-passed in the gyro frame, where gravity is
//! constant and a linear acceleration a(t) passes as much as its spectrum lets through the two
//! stages. A short time constant lets the gyro drift less (the tilt error of a drift rate ε is
//! about τ·ε) but lets slow accelerations through: a multicopter's orbit and speed changes
//! (periods of 10–60 s), a car's turns and braking (seconds at 1.5–4 m/s²) tilt a 3 s low-pass
//! by a/g, several degrees. A hand-held sensor's shaking (1.5–4 Hz) is removed by any of these
//! time constants, and its fast rotations need the short one against gyro scale errors.
//!
//! The statistic: stage 1 − stage 2 of the accelerometer low-pass, the part of the measured
//! gravity that the estimate has not yet followed, low-passed once more with `tau_acc_s`/2 (at
//! the block cadence) in the gyro frame. The lag alone passes shaking attenuated only as
//! 2/(ω·τ) (0.4 m/s² of a 6 m/s² shake at 1.5 Hz, as much as a flight's manoeuvres leave); the
//! extra stage takes another 1/(ω·τ/2) off what oscillates faster than the inclination filter,
//! which that filter removes anyway and so needs no longer time constant, and keeps the slow
//! accelerations that pass it. A gyro bias ε leaves (τ/2)·ε·g there (0.06 m/s² for 0.5 °/s at
//! 3 s, before the bias is learned). Its mean square over `tau_acc_max_s` (the longest time the
//! inclination is left to the gyro, so the statistic forgets no faster than the filter it
//! sets) gives the RMS lag r, and the time constant is τ = `tau_acc_s`·r/r₀, clipped to
//! [`tau_acc_s`, `tau_acc_max_s`], r₀ = 0.01·g (see [`ACCEPTED_LAG_INV`]): the lag, and with it
//! the tilt slow accelerations leave, shrinks about as τ_min/τ, so a persistent lag beyond r₀
//! buys the time constant that brings it back towards r₀, until the gyro drift over
//! `tau_acc_max_s` bounds it.
//!
//! It runs once per motion-bias block (40 ms): r moves with `tau_acc_max_s`, so one Newton step
//! of the square root per block follows it, and the per-sample cost is unchanged (the low-pass
//! gain already divides by τ every sample).

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, V3};
use super::params::DecoupledParams;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::vec3::{dot, is_finite};

/// 1/θ₀ of the lag angle θ₀ = 0.01 rad (0.6°) accepted at the short time constant: the
/// reference r₀ = g·θ₀ = 0.098 m/s² the RMS lag is compared with. It is the size of the
/// inclination error this filter reaches on hand-held motion (0.2–0.7° RMS), so that an
/// acceleration that would spoil that accuracy buys a longer time constant, and it sits between
/// what the two kinds of motion leave after the second low-pass of the lag: hand-held rotation
/// and shaking at most 0.05 m/s² (simulated) to 0.14 m/s² (BROAD), a multicopter's manoeuvres
/// and a car's turns 0.3–0.6 m/s². Among 0.07, 0.1 and 0.15 m/s² the tuning seeds favoured 0.1
/// (7.80°, 7.74°, 7.82° mean total), a flat optimum.
const ACCEPTED_LAG_INV: u32 = 100;

/// State of the accelerometer trust (see the module documentation).
#[derive(Clone, Copy, Debug)]
pub(super) struct AccTrust<F: Real> {
    /// Stage 1 − stage 2, low-passed again with `tau_acc_s`/2, gyro frame, m/s².
    lag_lp_m_s2: V3<F>,
    /// The mean square of `lag_lp_m_s2`, m²/s⁴, over `tau_acc_max_s`.
    lag2_m2_s4: F,
    /// The time constant in use, s (`tau_acc_s` until the first block, and always when the
    /// adaptation is off).
    tau_acc_s: F,
}

impl<F: Real> AccTrust<F> {
    pub(super) fn new(p: &DecoupledParams<F>) -> Self {
        Self {
            lag_lp_m_s2: [F::ZERO; 3],
            lag2_m2_s4: F::ZERO,
            tau_acc_s: p.tau_acc_s,
        }
    }

    /// The gyro frame was re-anchored by `q_inc` (`fold_inclination`): the low-passed lag turns
    /// with it.
    pub(super) fn turn(&mut self, q_inc: &Quaternion<F>) {
        self.lag_lp_m_s2 = q_inc.rotate_body_to_nav(self.lag_lp_m_s2);
    }

    /// The time constant of the accelerometer low-pass in use, s.
    #[inline]
    pub(super) fn tau_acc_s(&self) -> F {
        self.tau_acc_s
    }

    /// The state as plain numbers (for `DecoupledState`): the mean square lag and the time
    /// constant.
    pub(super) fn parts(&self) -> [F; 5] {
        let [x, y, z] = self.lag_lp_m_s2;
        [x, y, z, self.lag2_m2_s4, self.tau_acc_s]
    }

    /// The inverse of [`parts`](Self::parts) (the caller has checked the values).
    pub(super) fn from_parts(p: [F; 5]) -> Self {
        Self {
            lag_lp_m_s2: [p[0], p[1], p[2]],
            lag2_m2_s4: p[3],
            tau_acc_s: p[4],
        }
    }

    /// One block of `dt_block_s`: `lag_m_s2` is stage 1 − stage 2 of the accelerometer
    /// low-pass (gyro frame), not yet meaningful while `acc_starting`.
    pub(super) fn update(
        &mut self,
        lag_m_s2: V3<F>,
        acc_starting: bool,
        dt_block_s: F,
        p: &DecoupledParams<F>,
    ) {
        let tau_min = p.tau_acc_s;
        let tau_max = at_least(p.tau_acc_max_s, tau_min);
        if !p.adaptive_acc || acc_starting {
            if !p.adaptive_acc {
                self.tau_acc_s = tau_min;
            }
            return;
        }
        if !is_finite(lag_m_s2) {
            return;
        }
        lowpass(
            &mut self.lag_lp_m_s2,
            lag_m_s2,
            lowpass_gain(tau_min * F::HALF, dt_block_s),
        );
        let lag2 = dot(self.lag_lp_m_s2, self.lag_lp_m_s2);
        self.lag2_m2_s4 += lowpass_gain(tau_max, dt_block_s) * (lag2 - self.lag2_m2_s4);
        // r₀ = (τ/2)·bias_max·g: the largest lag a gyro bias explains.
        // r₀ = g/ACCEPTED_LAG_INV: the lag (a tilt of 0.01 rad) accepted at the short time
        // constant.
        let r0 = p.gate.gravity / F::from_u32(ACCEPTED_LAG_INV);
        // (τ/τ_min)² = r²/r₀², bounded before the root so that the Newton step stays in range.
        let ratio_max = tau_max / tau_min;
        let target2 = at_most(
            at_least(self.lag2_m2_s4 / (r0 * r0), F::ONE),
            ratio_max * ratio_max,
        );
        // One Newton step of √target2 from the previous ratio (≥ 1, so no division by zero):
        // the statistic moves by a fraction dt/τ_max per block, which the step follows.
        let x = at_least(self.tau_acc_s / tau_min, F::ONE);
        let x = (x + target2 / x) * F::HALF;
        self.tau_acc_s = at_most(at_least(x * tau_min, tau_min), tau_max);
    }
}
