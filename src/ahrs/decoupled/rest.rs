//! Rest detection and the gyro bias estimate it feeds.
//!
//! At rest the gyro reads its bias plus noise (Earth's rotation, 0.004 °/s, is far below the
//! bias of a MEMS gyro), so the mean of the gyro during rest *is* the bias. Rest is declared
//! when, for `rest_min_s` without a break, the gyro and the accelerometer both stay close to
//! their own 0.5 s low-pass values and the gyro's low-pass is itself small (a slow steady turn
//! is not rest).

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, V3};
use super::params::DecoupledParams;
use crate::ahrs::elapsed::ShortTimer;
use crate::real::Real;
use crate::vec3::{dot, is_finite, sub};

/// 1/τ of the low-pass values the deviations are measured from (τ = 0.5 s). Not a tuning
/// knob: the deviation from a low-pass of τ sees motion faster than about 1/(2πτ) = 0.3 Hz,
/// which covers what a resting sensor must not do (hand tremor 4–12 Hz, walking 1–2 Hz, a
/// vehicle's vibration far above); a slow sway below it is caught by the low-pass of the gyro
/// itself exceeding `rest_gyro_rad_s`. And `rest_min_s` (1.5 s) is three time constants: the
/// low-pass has settled (e⁻³ = 5 %) before rest is declared and its gyro value, the bias
/// estimate's input, is trusted.
const REST_LOWPASS_PER_S: u32 = 2;

/// From 0.5 s into a rest on, a rest sample is learned from only while the 0.5 s gyro low-pass
/// stays within `rest_gyro_rad_s`/8 of the bias estimate (0.25 °/s at the default). Why: the
/// detector declares motion only once the low-pass passes `rest_gyro_rad_s`, so the first
/// second or two of a turn that starts slowly from rest still count as rest; averaged in, they
/// moved the bias by up to 0.17 °/s on a simulated hand-held sensor, and that error stood
/// through the whole motion. At rest the low-pass keeps far closer to its mean (its
/// 99th-percentile deviation on BROAD and on the simulated hand-held sensor is in
/// `docs/estimation.md`, from `tools/rest_noise.py`): the bound is over 3× the largest of
/// them, so it loses no true rest sample; and a bias walks
/// far less than 0.25 °/s within one rest. The same bound tells, at a rest's first sample,
/// whether the estimate agrees with the rest (then it is kept as a prior) or not (then the
/// rest's low-pass replaces it once the rest has lasted 0.5 s, not at that first sample, which
/// may already hold the onset of a turn).
const REST_DRIFT_DIVISOR: u32 = 8;

#[derive(Clone, Copy, Debug)]
pub(super) struct RestBias<F: Real> {
    pub(super) gyro_lp_rad_s: V3<F>,
    pub(super) acc_lp_m_s2: V3<F>,
    /// Time the rest conditions have held without a break; moved on by one low-pass time
    /// constant at a rest's first sample when the estimate agrees with it (see `update`).
    pub(super) still_s: ShortTimer<F>,
    /// The gyro bias estimate, sensor frame.
    pub(super) bias_rad_s: V3<F>,
}

impl<F: Real> RestBias<F> {
    pub(super) fn new() -> Self {
        Self {
            gyro_lp_rad_s: [F::ZERO; 3],
            acc_lp_m_s2: [F::ZERO; 3],
            still_s: ShortTimer::zero(),
            bias_rad_s: [F::ZERO; 3],
        }
    }

    /// The gyro low-passed with 0.5 s, sensor frame: how fast the sensor keeps turning.
    pub(super) fn gyro_lp_rad_s(&self) -> V3<F> {
        self.gyro_lp_rad_s
    }

    /// `true` while the sensor is considered at rest.
    pub(super) fn at_rest(&self, p: &DecoupledParams<F>) -> bool {
        self.still_s.s() >= p.bias.rest_min_s
    }

    /// Starts the low-passes from a first sample (the filter calls it once, before the first
    /// `update` with an accelerometer sample).
    pub(super) fn seed(&mut self, gyro_rad_s: V3<F>, acc_m_s2: V3<F>) {
        self.gyro_lp_rad_s = gyro_rad_s;
        self.acc_lp_m_s2 = acc_m_s2;
    }

    /// One sample; `acc` is `None` when the accelerometer sample is unusable (then rest cannot
    /// be confirmed and the timer restarts). Returns |`gyro_lp_rad_s`|² after it (rad²/s²), which
    /// the rest test computes anyway and the magnetic gate needs too. Inlined: its one caller
    /// keeps the samples and the state in registers (a call would save and move them).
    #[inline(always)]
    pub(super) fn update(
        &mut self,
        gyro_rad_s: V3<F>,
        acc_m_s2: Option<V3<F>>,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) -> F {
        let Some(acc) = acc_m_s2 else {
            self.still_s = ShortTimer::zero();
            return dot(self.gyro_lp_rad_s, self.gyro_lp_rad_s);
        };
        // dt/(τ + dt) with τ = 1/2 s, as 2·dt/(1 + 2·dt): no f64 constant per sample.
        let x = dt_s * F::from_u32(REST_LOWPASS_PER_S);
        let k = x / (F::ONE + x);
        lowpass(&mut self.gyro_lp_rad_s, gyro_rad_s, k);
        lowpass(&mut self.acc_lp_m_s2, acc, k);

        let th_g2 = p.bias.rest_gyro_rad_s * p.bias.rest_gyro_rad_s;
        let th_a2 = p.bias.rest_acc_m_s2 * p.bias.rest_acc_m_s2;
        let rate2 = dot(self.gyro_lp_rad_s, self.gyro_lp_rad_s);
        let dg = sub(gyro_rad_s, self.gyro_lp_rad_s);
        let da = sub(acc, self.acc_lp_m_s2);
        // The turn rate first: it is needed anyway, and while the sensor turns (most of the
        // time outside rest) it decides alone.
        let still = rate2 < th_g2 && dot(dg, dg) < th_g2 && dot(da, da) < th_a2;
        if !still {
            // The timer restarts, and with it rest ends (`rest_min_s` > 0, checked by `new`):
            // nothing to learn.
            self.still_s = ShortTimer::zero();
            return rate2;
        }
        // Saturated: beyond `rest_min_s` only the first `tau_bias_s` of the rest matter.
        self.still_s
            .add_up_to(dt_s, p.bias.rest_min_s + p.bias.tau_bias_s);
        if p.bias.at_rest && self.at_rest(p) {
            // The running mean of the rest's gyro (from an estimate that agrees with it, else from
            // the rest's low-pass once the rest has lasted 0.5 s), then the low-pass: a rest of a
            // few seconds, a drone's 3 s on the ground before its motors start, gives the whole
            // bias, where a low-pass from the estimate before the rest kept e^(−t/τ) of its error
            // (72 % after 1 s). The target is clipped, not the estimate: a bias within bounds
            // (every setter checks it) stays there, and an axis at its bound does not hold the
            // others back at the drift gate.
            let max = p.bias.bias_max_rad_s;
            let target = self.gyro_lp_rad_s.map(|w| at_most(at_least(w, -max), max));
            let mut since = self.still_s.s() - p.bias.rest_min_s;
            let drift = sub(target, self.bias_rad_s);
            let d = F::from_u32(REST_DRIFT_DIVISOR);
            let far = dot(drift, drift) * (d * d) > th_g2;
            let one_lp_s = F::ONE / F::from_u32(REST_LOWPASS_PER_S);
            if since < dt_s && !far && self.bias_rad_s != [F::ZERO; 3] {
                // The rest's first sample, and an estimate it agrees with: the estimate is worth
                // one low-pass time constant of the rest's samples (within one, they are one
                // measurement), so the mean goes on from it, by moving the timer on, and a
                // brief rest no longer puts its first noisy second in place of the estimate.
                // The timer counts this sample too, so that the next is past the window below,
                // where a sample that disagrees would replace the estimate.
                since = one_lp_s;
                self.still_s.set(p.bias.rest_min_s + since + dt_s);
            }
            let mut kb = at_least(lowpass_gain(p.bias.tau_bias_s, dt_s), dt_s / (since + dt_s));
            if far {
                // A rest that disagrees with the estimate (or an estimate never learned,
                // exactly zero as `new`, `initialize` and `reset` leave it): the bias changed,
                // or the low-pass holds the onset of a turn that the detector, which waits for
                // `rest_gyro_rad_s`, still counts as rest. Only time tells them apart: a turn
                // ends the rest within a low-pass time constant, a changed bias stays. So
                // nothing is learned for one time constant, the rest's low-pass replaces the
                // estimate whole at its end (the window is 1.5 samples wide, so that rounding
                // of the timer cannot skip it; a second sample in it agrees), and after that a
                // sample that leaves the mean is the onset of motion (`REST_DRIFT_DIVISOR`).
                let at_end = since >= one_lp_s && since < one_lp_s + dt_s * F::from_f64(1.5);
                if !at_end {
                    return rate2;
                }
                kb = F::ONE;
            }
            lowpass(&mut self.bias_rad_s, target, kb);
        }
        rate2
    }

    /// Outside rest: subtracts `step_rad_s` (sensor frame), an integral step of a correction
    /// rate that in steady state equals minus the bias error, clipped to `bias_max_rad_s`.
    pub(super) fn learn_in_motion(&mut self, step_rad_s: V3<F>, p: &DecoupledParams<F>) {
        // The clamps below are comparisons, which would pass a NaN on: refuse it here.
        if !p.bias.in_motion || self.at_rest(p) || !is_finite(step_rad_s) {
            return;
        }
        let max = p.bias.bias_max_rad_s;
        for (b, d) in self.bias_rad_s.iter_mut().zip(step_rad_s) {
            *b = at_most(at_least(*b - d, -max), max);
        }
    }
}
