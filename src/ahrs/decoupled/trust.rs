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
//! The statistic: three equal low-pass stages of `tau_acc_s`/2 of the accelerometer in the
//! gyro frame, the first per sample, the other two per 40 ms block, and the lag of the third
//! behind the second. With the short time constant, fixed, they are the inclination's own two
//! stages followed by one more: the lag is the part of the measured gravity a 3 s filter has not
//! yet followed, with shaking taken down once more by the extra stage (the lag of two stages
//! passes it attenuated only as 2/(ω·τ): 0.4 m/s² of a 6 m/s² shake at 1.5 Hz, as much as a
//! flight leaves; the third takes another 1/(ω·τ/2) off what oscillates faster than the
//! inclination filter, which that filter removes anyway). Fixed, they do not depend on the time
//! constant they set: a statistic taken from the inclination's own stages also measured their
//! convergence after a start or a fault (the lag of a tilt error e converging is about g·e/2
//! whatever τ), and a longer τ then slowed the convergence that kept it long. A gyro bias ε
//! leaves (τ/2)·ε·g there (0.06 m/s² for 0.5 °/s, before the bias is learned). The mean square
//! over `tau_acc_max_s`/2 gives the RMS lag r, and the time constant is τ = `tau_acc_s`·r/r₀,
//! clipped to [`tau_acc_s`, `tau_acc_max_s`], r₀ = 0.01·g (see [`ACCEPTED_LAG_INV`]): slow
//! accelerations leave a tilt that shrinks about as `tau_acc_s`/τ, so a persistent lag beyond r₀
//! buys the time constant that brings the tilt back towards r₀/g, until the gyro drift over
//! `tau_acc_max_s` bounds it.
//!
//! It runs once per motion-bias block (40 ms): one Newton step of the square root per block
//! follows r; per sample it adds one low-pass stage.

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, V3};
use super::params::DecoupledParams;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::vec3::{dot, sub};

/// 1/θ₀ of the lag angle θ₀ = 0.01 rad (0.6°) accepted at the short time constant: the
/// reference r₀ = g·θ₀ = 0.098 m/s² the RMS lag is compared with. It is the size of the
/// inclination error this filter reaches on hand-held motion (0.2–0.7° RMS), so that an
/// acceleration that would spoil that accuracy buys a longer time constant, and it sits between
/// the lags of the two kinds of motion: hand-held rotation and shaking at most 0.06 m/s²
/// (simulated) to 0.145 m/s² (BROAD), a multicopter's manoeuvres and a car's turns 0.35–0.6 m/s².
/// On the tuning seeds r₀ = 0.07, 0.098 and 0.14 m/s² gave 7.75°, 7.78° and 8.04° mean total, a
/// flat optimum; 0.098 keeps a margin over BROAD's hand-held lags.
const ACCEPTED_LAG_INV: u32 = 100;

/// State of the accelerometer trust (see the module documentation).
#[derive(Clone, Copy, Debug)]
pub(super) struct AccTrust<F: Real> {
    /// Three equal low-pass stages of `tau_acc_s`/2 of the accelerometer in the gyro frame, m/s²:
    /// the first per sample, the other two per block.
    stages_m_s2: [V3<F>; 3],
    /// The mean square of stage 2 − stage 3, m²/s⁴, over `tau_acc_max_s`.
    lag2_m2_s4: F,
    /// The time constant in use, s (`tau_acc_s` until the first block, and always when the
    /// adaptation is off).
    tau_acc_s: F,
}

impl<F: Real> AccTrust<F> {
    pub(super) fn new(p: &DecoupledParams<F>) -> Self {
        Self {
            stages_m_s2: [[F::ZERO; 3]; 3],
            lag2_m2_s4: F::ZERO,
            tau_acc_s: p.inclination.tau_acc_s,
        }
    }

    /// Sets every stage to `acc_m_s2` (gyro frame): as the inclination's start ends, from its
    /// running mean, the best gravity there is, and after `set_quaternion`. (During the start
    /// the stages are not read.)
    pub(super) fn seed(&mut self, acc_m_s2: V3<F>) {
        self.stages_m_s2 = [acc_m_s2; 3];
    }

    /// One accelerometer sample in the gyro frame: the first stage.
    #[inline]
    pub(super) fn feed(&mut self, acc_gyr_m_s2: V3<F>, dt_s: F, p: &DecoupledParams<F>) {
        if p.inclination.adaptive {
            let k = lowpass_gain(p.inclination.tau_acc_s * F::HALF, dt_s);
            lowpass(&mut self.stages_m_s2[0], acc_gyr_m_s2, k);
        }
    }

    /// The gyro frame was re-anchored by `q_inc` (`fold_inclination`): the stages turn with
    /// it.
    pub(super) fn turn(&mut self, q_inc: &Quaternion<F>) {
        for v in &mut self.stages_m_s2 {
            *v = q_inc.rotate_body_to_nav(*v);
        }
    }

    /// The time constant of the accelerometer low-pass in use, s.
    #[inline]
    pub(super) fn tau_acc_s(&self) -> F {
        self.tau_acc_s
    }

    /// The state as plain numbers (for `DecoupledState`): the three stages, the mean square
    /// lag and the time constant.
    pub(super) fn parts(&self) -> [F; 11] {
        let mut p = [F::ZERO; 11];
        for (d, &x) in p.iter_mut().zip(self.stages_m_s2.iter().flatten()) {
            *d = x;
        }
        p[9] = self.lag2_m2_s4;
        p[10] = self.tau_acc_s;
        p
    }

    /// The inverse of [`parts`](Self::parts) (the caller has checked the values).
    pub(super) fn from_parts(p: &[F; 11]) -> Self {
        let v = |i: usize| [p[i], p[i + 1], p[i + 2]];
        Self {
            stages_m_s2: [v(0), v(3), v(6)],
            lag2_m2_s4: p[9],
            tau_acc_s: p[10],
        }
    }

    /// One block of `dt_block_s` (nothing to learn while the inclination is `acc_starting`).
    pub(super) fn update(&mut self, acc_starting: bool, dt_block_s: F, p: &DecoupledParams<F>) {
        let tau_min = p.inclination.tau_acc_s;
        let tau_max = at_least(p.inclination.tau_acc_max_s, tau_min);
        if !p.inclination.adaptive || acc_starting {
            if !p.inclination.adaptive {
                self.tau_acc_s = tau_min;
            }
            return;
        }
        let k = lowpass_gain(tau_min * F::HALF, dt_block_s);
        let [s1, mut s2, mut s3] = self.stages_m_s2;
        lowpass(&mut s2, s1, k);
        lowpass(&mut s3, s2, k);
        let lag = sub(s2, s3);
        let lag2 = dot(lag, lag);
        // (A NaN would stay: refuse it, and the stages with it.)
        if !lag2.is_finite() {
            return;
        }
        self.stages_m_s2 = [s1, s2, s3];
        // r₀ = g/ACCEPTED_LAG_INV: the lag (a tilt of 0.01 rad) accepted at the short time
        // constant.
        let r0 = p.gate.gravity / F::from_u32(ACCEPTED_LAG_INV);
        let ratio_max = tau_max / tau_min;
        // A lag beyond the one that already asks for `tau_acc_max_s` says nothing more, and
        // would keep the time constant long for longer once it ends.
        let lag2 = at_most(lag2, ratio_max * ratio_max * r0 * r0);
        // Averaged over `tau_acc_max_s`/2: long against the manoeuvres (a flight's accelerations
        // persist over their 10–60 s periods, a car's turns recur), and short enough that an
        // accelerometer that disagreed for a while (a fault, a start) is forgotten before the
        // time constant it set has grown far: with 20 s it kept a 30° fault of 10 s for 48 s.
        let k = lowpass_gain(tau_max * F::HALF, dt_block_s);
        self.lag2_m2_s4 += k * (lag2 - self.lag2_m2_s4);
        // (τ/τ_min)² = r²/r₀², bounded before the root so that the Newton step stays in range.
        let target2 = at_most(
            at_least(self.lag2_m2_s4 / (r0 * r0), F::ONE),
            ratio_max * ratio_max,
        );
        // One Newton step of √target2 from the previous ratio (≥ 1, so no division by zero):
        // the statistic moves by a fraction 2·dt/τ_max per block, which the step follows.
        let x = at_least(self.tau_acc_s / tau_min, F::ONE);
        // It may grow by at most a factor 1 + dt/τ_max per block (e-fold in τ_max), so that a
        // single event (a start, a fault that ends: the measured gravity jumps once) moves it
        // little before the statistic forgets it; a sustained acceleration keeps the lag that
        // long. Falling back is not limited.
        let x = at_most((x + target2 / x) * F::HALF, x + x * dt_block_s / tau_max);
        self.tau_acc_s = at_most(at_least(x * tau_min, tau_min), tau_max);
    }
}
