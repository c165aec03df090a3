//! A decoupled orientation filter: gyro strapdown integration, an inclination correction from
//! the accelerometer low-pass filtered in an almost-inertial frame, a separate heading
//! correction from the magnetometer with disturbance rejection, and gyro bias estimation at
//! rest and in motion.
//!
//! The design follows the ideas that make VQF (Laidig & Seel, "VQF: Highly accurate IMU
//! orientation estimation with bias estimation and magnetic disturbance rejection",
//! Information Fusion 91, 2023) accurate; this is an independent, simpler implementation.
//!
//! The estimate is the product of three rotations, each owned by one sensor:
//!
//! q = Rz(δ) ⊗ q_inc ⊗ q_gyr
//!
//! - `q_gyr`: the gyro (minus the bias estimate) integrated with the exact exponential map. Its
//!   reference frame, the *gyro frame*, is almost inertial: it drifts only with the bias error.
//! - `q_inc`: the smallest rotation that turns the low-passed accelerometer, expressed in the
//!   gyro frame, straight up. In that frame gravity is constant and the linear acceleration
//!   is the derivative of a bounded velocity, so a low-pass (two first-order stages, together
//!   `tau_acc_s`) removes it, while the attitude changes themselves never pass through the
//!   filter: there is no lag from fast rotation, unlike a low-pass in the sensor frame.
//!   The time constant adapts to the motion (`inclination.adaptive`, `trust`): it grows from
//!   `tau_acc_s` up to `tau_acc_max_s` in proportion to the RMS lag of fixed 3 s low-pass stages
//!   of the accelerometer in the gyro frame (shaking filtered out) beyond 0.01·g, which slow
//!   accelerations leave persistently (a multicopter's manoeuvres, a car's turns), so that they
//!   average out; shaking and rotation keep the short one.
//! - `Rz(δ)`: a rotation about the vertical only. The magnetometer, rotated into the
//!   inclination-corrected frame, gives the heading error; δ follows it with the time constant
//!   `tau_mag_s`, so the magnetometer can never tilt the estimate.
//!
//! Around them:
//!
//! - *Gyro bias*: learned while the sensor rests (gyro and accelerometer steady for `rest_min_s`),
//!   where the gyro reads nothing but its bias, and while it moves, on all three axes. About the
//!   vertical: with a bias error ε the heading correction settles at the rate −ε, so its integral
//!   is the bias (a PI heading loop, integral time 4·`tau_mag_s`, which makes it critically damped:
//!   a double pole at 2·`tau_mag_s`, 18 s). On the horizontal axes: the bias makes gravity drift in
//!   the gyro frame, and the accelerometer low-pass's second stage lags the first by (τ/2)·L(P·R·ε)
//!   (τ = `tau_acc_s`, L the two stages, P·R the horizontal rows of the sensor's rotation), a
//!   measurement linear in ε whose regressor P·L(R) is kept too; a least-squares step normalized by
//!   how long each axis has been shown, over a memory as long as the accelerometer is distrusted
//!   (from T_b = 27τ/8 with no linear acceleration up to T_b·`tau_acc_max_s`/`tau_acc_s`, which a
//!   rest also gives, and back to T_b after a lag no bias explains), every 40 ms, skipped while the
//!   accelerometer's mean over those 40 ms (which takes rotor vibration out) differs from the
//!   estimated gravity by more than a bias can explain (τ·`bias_max_rad_s`·g). Convergence from a
//!   start: critically damped with a double pole at 1.5·`tau_acc_s` (4.5 s) on an axis seen all the
//!   time, about 20 s on the axes a steady turn shows a third of the time; a steady turn with
//!   0.5 °/s on each axis and no rest is within 0.4° after 50 s (0.5 °/s unlearned would leave
//!   2.6° of tilt). Subtracted before integration, clipped to `bias_max_rad_s`.
//! - *Magnetic gate* (`mag_gate`): the field's norm and dip angle are compared with a
//!   reference; the sample corrects the heading at full gain only after it has matched for
//!   `mag_min_undisturbed_s`, because a disturbance that turns with the sensor sweeps through
//!   Earth's norm and dip for moments at a time.
//! - *Where the reference comes from*: never from a single sample. A start on a car roof,
//!   beside a laptop or on a steel bench sees a disturbed field, and taking it as Earth's
//!   would keep the heading wrong for as long as the sensor stays away from it. A field
//!   becomes the reference only after it stayed consistent during `mag_new_first_s` (later
//!   `mag_new_s`) of rotation at `mag_new_gyro_rad_s` (slower rotation counts in
//!   proportion: the angle turned decides): Earth's field is the same
//!   from every attitude, a local one changes as the sensor turns and moves. Until then a
//!   steady field is used at `mag_fallback_gain` (and the first steady one stays the
//!   provisional reference: a different one, at rest, is a magnet coming close as likely as
//!   Earth's field coming back, until it has stayed consistent at rest for `mag_new_s`, so
//!   that a wrong field from the start cannot lock the true one out); a field that changes
//!   within `mag_min_undisturbed_s` is not used at all. A field above the gate's
//!   `max_mag_ut` never reaches any of this. After `mag_max_rejection_s` of refusal the reduced gain resumes, so the
//!   heading cannot drift on the gyro alone forever.
//! - *A magnet that turns with the sensor* (`mag_offset`): in the sensor frame it is a
//!   constant offset, the centre of the sphere the readings stay on as the sensor turns,
//!   fitted from the readings alone (and, while the gate refuses the field, from their
//!   difference from the confirmed reference, which places what the rotation has not shown:
//!   the vertical part, for a yaw alone). Once the readings stay on the sphere and the offset
//!   is one the gate would notice, or proven (it explains how the raw strength swings as the
//!   sensor turns), the gate judges the reading without it, so that a reference can be
//!   confirmed from that field; a proven offset also replaces a reference confirmed with it
//!   inside. At rest, and once the raw field disproves it, the raw field is judged again. A
//!   smaller unproven offset is tried on a refused field. A reading off the sphere moves the
//!   fit by a bounded step, and the offset is bounded per axis by `max_mag_ut`. A step of the
//!   field's strength on a sensor that does not turn, right after an accepted sample (a
//!   drone's motors starting), is taken as the offset at once, learned, for the fit to test
//!   as soon as the sensor turns (`seed_offset_from_step`).
//! - *Start*: the accelerometer low-pass starts as one running mean (gain 1/(n+1)) until its
//!   own gain is larger, so inclination is right within about `tau_acc_s`/2 from any start,
//!   moving or tilted. The heading starts from the running mean of the field in the gyro
//!   frame, projected with the current inclination: a mean of heading *errors* would keep
//!   the ones measured while the inclination was still wrong, and average ±179° to 0.
//!   While the accelerometer is still a running mean, each heading step is weighted by
//!   cos²(dip) of the projected field: a direction error φ turns the bearing by up to
//!   φ/cos(dip), so a field that the start's wrong inclination shows almost vertical has no
//!   bearing worth taking. Until a steady field is seen, even doubtful samples feed that
//!   mean (an arbitrary heading is worse). The mean lasts as long as the full gain's
//!   `tau_mag_s` even while the field is used at `mag_fallback_gain`: in a mean every sample
//!   weighs the same, so the reduced gain would only stretch it, over a gyro frame that
//!   drifts until the bias is learned; it slows the low-pass after it instead. Calling
//!   [`update`](crate::ahrs::AttitudeFilter::update) without
//!   [`initialize`](crate::ahrs::AttitudeFilter::initialize) starts from the first sample.
//!
//! Firmware use: build once with [`DecoupledFilter::new`] (parameters are checked there), call
//! `update(gyro_rad_s, accel_m_s2, Some(mag) or None, dt_s)` every sample and read
//! `quaternion()` (sensor relative to ENU; see the [`ahrs`](super) module for NED/NWU). The
//! struct is `Copy`, holds no pointers and allocates nothing: 512 bytes in `f32`, parameters
//! included.
//!
//! Bad samples are judged by the [`SampleGate`](crate::ahrs::SampleGate) in
//! [`DecoupledParams::gate`], as in every filter of this crate (the table of answers is in
//! [`sample_gate`](crate::ahrs::sample_gate)); a magnetometer sample the disturbance gate
//! refuses is reported as [`MagStatus::Disturbed`](crate::ahrs::MagStatus::Disturbed). The
//! state can never become NaN.

mod contract;
mod kernels;
mod mag_gate;
mod mag_offset;
mod motion_bias;
mod params;
mod rest;
mod start;
mod state;
mod trust;

pub use params::{BiasParams, DecoupledParams, HeadingParams, InclinationParams};
pub use state::DecoupledState;

/// 1/sin²(α/2) of the tilt α of `q_inc` above which the gyro frame is re-anchored (α > 29°,
/// see `fold_inclination`): far from the arc's singularity at 180°, and rare, since `q_inc`
/// only grows with the start's tilt and the bias error's drift.
const INC_FOLD_INV2: u32 = 16;

/// 1/c of the heading error c (rad, 5.7°) up to which the vertical-bias integral counts an
/// error in full (see `learn_vertical_bias`): the heading error a settled loop holds on
/// BROAD and on simulated flights is a few degrees, tilt errors turned into heading included,
/// so larger errors are mostly transients; c/`tau_mag_s` (0.64 °/s) is the bias the loop
/// learns at its linear rate.
const STEADY_ERROR_INV: u32 = 10;

use super::elapsed::Elapsed;
use super::phase::Phase;
use super::ConfigError;
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::rotation_arc::arc_to_up;
use crate::vec3::up_in_sensor;
use crate::vec3::{dot, sub};
use kernels::{
    at_least, at_most, inv_norm_near_one, lowpass, lowpass_gain, renormalize, small_atan2,
    small_sin_cos, V3,
};
use mag_gate::{MagGate, MagUse};
use mag_offset::MagOffset;
use motion_bias::MotionBias;
use rest::RestBias;
use start::StartPhase;
use trust::AccTrust;

/// The decoupled inclination/heading filter (see the [module documentation](self)).
///
/// ```
/// use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
/// let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
/// f.initialize([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0])).unwrap();
/// for _ in 0..100 {
///     f.update([0.0, 0.0, 0.0], [0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]), 0.01);
/// }
/// let q = f.quaternion(); // flat, facing north: the identity relative to ENU
/// assert!((q.q0.abs() - 1.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct DecoupledFilter<F: Real, M: Math<F> = <F as Real>::DefaultMath> {
    params: DecoupledParams<F>,
    q_gyr: Quaternion<F>,
    /// First and second low-pass stage of the accelerometer in the gyro frame.
    acc_lp1_m_s2: V3<F>,
    acc_lp2_m_s2: V3<F>,
    /// The inclination's start (running mean or low-pass).
    acc_start: StartPhase,
    /// q0, q1, q2 of `q_inc`: a tilt has no vertical part (q3 = 0, see `arc_to_up`).
    q_inc: [F; 3],
    /// Rz(δ) as (cos δ/2, sin δ/2): kept as a unit pair rather than an angle, so that neither
    /// applying nor correcting it needs a sin/cos call in steady state.
    heading_half: [F; 2],
    /// The heading's start (running mean or low-pass).
    mag_start: StartPhase,
    /// The running mean of the magnetometer in the gyro frame during the heading start,
    /// expressed in the inclination-corrected frame of the current `q_inc`.
    mag_mean_nav: V3<F>,
    rest: RestBias<F>,
    motion_bias: MotionBias<F>,
    acc_trust: AccTrust<F>,
    mag_gate: MagGate<F>,
    mag_offset: MagOffset<F>,
    estimate: Quaternion<F>,
    /// The start and recovery phase, with the filter's flags in what would be its padding.
    phase: Phase<F, Flags>,
    /// Time since the magnetometer last passed the disturbance gate, while it is refused.
    mag_disturbed_s: Elapsed<F>,
    _math: core::marker::PhantomData<M>,
}

/// The filter's flags, kept in [`Phase`] beside its own (three bytes of its padding; at the
/// filter's top level they took a word).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Flags {
    /// Whether the accelerometer low-pass is still a running mean (the inclination may be
    /// far off).
    acc_starting: bool,
    /// Whether a steady field (not only doubtful ones) has set the heading since the start.
    heading_steady: bool,
    /// Whether the rest detector's low-passes have been seeded by a first sample (`rest`'s,
    /// kept here where it packs with the other flags instead of padding `RestBias` by 3
    /// bytes).
    rest_seeded: bool,
}

impl Flags {
    /// The flags of `new`: the accelerometer starts as a running mean, nothing seen yet.
    const FRESH: Self = Self {
        acc_starting: true,
        heading_steady: false,
        rest_seeded: false,
    };
}

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// A filter with the given parameters, or the first invalid one.
    pub fn new(params: DecoupledParams<F>) -> Result<Self, ConfigError> {
        params.validate()?;
        Ok(Self::fresh(params))
    }

    /// The state of `new` for parameters already validated.
    fn fresh(params: DecoupledParams<F>) -> Self {
        Self {
            params,
            q_gyr: Quaternion::IDENTITY,
            acc_lp1_m_s2: [F::ZERO; 3],
            acc_lp2_m_s2: [F::ZERO; 3],
            acc_start: StartPhase::FRESH,
            mag_mean_nav: [F::ZERO; 3],
            q_inc: [F::ONE, F::ZERO, F::ZERO],
            heading_half: [F::ONE, F::ZERO],
            mag_start: StartPhase::FRESH,
            rest: RestBias::new(),
            motion_bias: MotionBias::new(),
            acc_trust: AccTrust::new(&params),
            mag_gate: MagGate::new::<M>(&params),
            mag_offset: MagOffset::new(),
            estimate: Quaternion::IDENTITY,
            phase: Phase::with_flags(Flags::FRESH),
            mag_disturbed_s: Elapsed::zero(),
            _math: core::marker::PhantomData,
        }
    }

    /// The parameters in use.
    pub fn params(&self) -> &DecoupledParams<F> {
        &self.params
    }

    /// The time constant of the inclination correction in use (s): `tau_acc_s`, or up to
    /// `tau_acc_max_s` while the low-passed accelerometer persistently disagrees with the
    /// estimated gravity by more than 0.01·g (`inclination.adaptive`).
    pub fn tau_acc_in_use_s(&self) -> F {
        self.acc_trust.tau_acc_s()
    }

    /// `true` while the rest detector holds the sensor still (the bias is being learned).
    pub fn at_rest(&self) -> bool {
        self.rest.at_rest(&self.params)
    }

    /// `true` while the magnetometer is judged disturbed: its last sample was refused by the
    /// disturbance gate (norm or dip unlike the learned field). Absent, zero or non-finite
    /// samples do not change it.
    pub fn mag_disturbed(&self) -> bool {
        self.mag_disturbed_s.s() > F::ZERO
    }

    /// How long (s) the magnetometer has been refused as disturbed without a break; 0 while it
    /// is used. The heading meanwhile rests on the gyro alone.
    pub fn mag_disturbed_s(&self) -> F {
        self.mag_disturbed_s.s()
    }

    /// Sets the gyro bias estimate (rad/s, sensor frame), e.g. one saved in flash before a
    /// reboot, so that the filter need not learn it again at the next rest. Refused
    /// (`AttitudeError::NonFinite`, state unchanged) if a component is NaN or ±∞; each axis
    /// is clipped to `bias_max_rad_s`, as the learned estimate is.
    pub fn set_gyro_bias_rad_s(&mut self, bias_rad_s: [F; 3]) -> Result<(), AttitudeError> {
        if !bias_rad_s.iter().all(|b| b.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let max = self.params.bias.bias_max_rad_s;
        self.rest.bias_rad_s = bias_rad_s.map(|b| at_most(at_least(b, -max), max));
        Ok(())
    }

    /// The magnetic reference in use (ENU, x east, y north, z up; pointing north and down,
    /// the magnetometer's unit): the confirmed one, else the provisional one; `None` before
    /// any steady field was seen.
    pub fn mag_reference_enu(&self) -> Option<[F; 3]> {
        self.mag_gate.reference_nav()
    }

    /// Sets a confirmed magnetic reference (ENU; only its norm and dip matter, its bearing is
    /// north by definition), e.g. one saved before a reboot: the disturbance gate judges the
    /// next fields against it at once instead of waiting for a rotation to confirm one, and
    /// a field it refuses no longer feeds the start's heading. `initialize` and `reset`
    /// clear it, like everything learned: set it after them.
    /// Refused, state unchanged: `AttitudeError::NonFinite` if a component is NaN or ±∞,
    /// `Zero` if it has no horizontal part (no bearing), `OutOfRange` if its norm is above
    /// the gate's `max_mag_ut`.
    pub fn set_mag_reference_enu(&mut self, field_enu: [F; 3]) -> Result<(), AttitudeError> {
        if !field_enu.iter().all(|b| b.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let horizontal2 = field_enu[0] * field_enu[0] + field_enu[1] * field_enu[1];
        let n2 = horizontal2 + field_enu[2] * field_enu[2];
        let max = self.params.gate.max_mag_ut;
        if horizontal2 <= F::ZERO {
            return Err(AttitudeError::Zero);
        }
        if n2 > max * max {
            return Err(AttitudeError::OutOfRange);
        }
        self.mag_gate
            .set_reference::<M>(field_enu, horizontal2, &self.params);
        // With a known reference, a field it refuses is refused from the first sample on: it
        // no longer feeds the start's heading as a better-than-nothing guess.
        self.phase.flags.heading_steady = true;
        Ok(())
    }

    fn feed_accelerometer(&mut self, acc_m_s2: V3<F>, dt_s: F) {
        let acc_gyr = self.q_gyr.rotate_body_to_nav(acc_m_s2);
        self.motion_bias.accumulate(acc_gyr, dt_s);
        // Two equal stages of half the time constant: critically damped, no overshoot, and
        // -40 dB/decade against the oscillating accelerations of hand-held or vehicle motion.
        let k_lp = lowpass_gain(self.acc_trust.tau_acc_s() * F::HALF, dt_s);
        let mean_count = self.acc_start.mean_count(k_lp);
        let was_starting = self.phase.flags.acc_starting;
        self.phase.flags.acc_starting = mean_count.is_some();
        // `v`: the second stage's new value.
        let v = if let Some(count) = mean_count {
            let k_mean = F::ONE / count;
            // Start: one running mean, the best estimate of gravity from what was seen (a
            // second running-mean stage would weight the first, least averaged samples most).
            let mean = lowpass(&mut self.acc_lp1_m_s2, acc_gyr, k_mean);
            self.acc_lp2_m_s2 = mean;
            mean
        } else {
            if was_starting {
                // The start's running mean (both stages hold it) is the best gravity there
                // is: the trust's stages start from it, once, as the start ends.
                self.acc_trust.seed(self.acc_lp1_m_s2);
            }
            let stage1 = lowpass(&mut self.acc_lp1_m_s2, acc_gyr, k_lp);
            self.acc_trust.feed(acc_gyr, dt_s, &self.params);
            lowpass(&mut self.acc_lp2_m_s2, stage1, k_lp)
        };
        self.acc_start.advance();

        // q_inc (two roots) is rebuilt from the first sample and then once per motion-bias
        // block (40 ms): the low-pass moves by k·|deviation| per sample, so a linear
        // acceleration a moves it by 40 ms/(τ/2)·a/g rad in a block at most (0.03·a/g at the
        // shortest τ, against the tilt of a/g it leaves in the low-pass itself).
        let n2 = dot(v, v);
        let first = mean_count == Some(F::ONE);
        let rebuild = first || self.motion_bias.block_due(dt_s);
        if rebuild && n2 > F::EPSILON && n2.is_finite() {
            let r = M::inv_sqrt(n2);
            let q_inc = arc_to_up::<F, M>([v[0] * r, v[1] * r, v[2] * r]);
            // The heading start's mean field is kept in the inclination-corrected frame, so
            // that it follows the samples without a rotation each: it turns with q_inc.
            let mean_gyr = self
                .q_inc_quaternion()
                .rotate_nav_to_body(self.mag_mean_nav);
            self.mag_mean_nav = q_inc.rotate_body_to_nav(mean_gyr);
            self.q_inc = [q_inc.q0, q_inc.q1, q_inc.q2];
            if q_inc.q1 * q_inc.q1 + q_inc.q2 * q_inc.q2 > F::ONE / F::from_u32(INC_FOLD_INV2) {
                self.fold_inclination();
            }
        }
    }

    /// Re-anchors the gyro frame at the inclination-corrected one: `q_gyr ← q_inc ⊗ q_gyr`,
    /// the low-pass states turned by `q_inc`, `q_inc ← 1`. The estimate is unchanged, but
    /// gravity in the new gyro frame points up, where the shortest arc is well conditioned:
    /// kept near −z (a start upside down), the arc's axis azimuth, and with it the heading,
    /// jumped by about 2Δ/ε for every low-pass step Δ at a distance ε from −z.
    fn fold_inclination(&mut self) {
        let q_inc = self.q_inc_quaternion();
        self.q_gyr = renormalize::<F, M>(q_inc * self.q_gyr, self.q_gyr);
        self.acc_lp1_m_s2 = q_inc.rotate_body_to_nav(self.acc_lp1_m_s2);
        self.acc_lp2_m_s2 = q_inc.rotate_body_to_nav(self.acc_lp2_m_s2);
        self.acc_trust.turn(&q_inc);
        self.motion_bias.turn(&q_inc);
        // `mag_mean_nav` is in the inclination-corrected frame, which does not change.
        self.q_inc = [F::ONE, F::ZERO, F::ZERO];
    }

    /// The heading the magnetometer asks for: the angle by which the horizontal field, seen
    /// in the inclination-corrected frame, must turn about the vertical to point north (+y),
    /// applied with the gain the disturbance gate allows.
    /// `q_6d` is `q_inc ⊗ q_gyr`, shared with [`Self::refresh_estimate`]; `rate2` is
    /// |`rest.gyro_lp_rad_s()`|², which `RestBias::update` returns; `turn2_rad2` is the square
    /// of this sample's angle of rotation (0 for `initialize`'s field, which has none).
    fn feed_magnetometer(
        &mut self,
        mag: V3<F>,
        q_6d: &Quaternion<F>,
        rate2: F,
        turn2_rad2: F,
        dt_s: F,
    ) -> MagUse {
        let q_6d = *q_6d;
        let (judged, offset_used) = self.without_sensor_offset(mag, rate2, dt_s);
        let mut mag_nav = q_6d.rotate_body_to_nav(judged);
        let mut verdict = if self.params.heading.reject_disturbances {
            self.mag_gate.judge::<M>(mag_nav, rate2, dt_s, &self.params)
        } else {
            MagUse::Used
        };
        if offset_used {
            verdict = self.offset_verdict(verdict, mag, &q_6d, rate2);
        } else if matches!(verdict, MagUse::Disturbed | MagUse::Fallback) {
            // An offset the gate would not notice by itself (within `mag_norm_rel`), and not
            // proven, still decides the samples that noise takes just outside (a phone's
            // magnetised parts beside its vibration motor, `docs/estimation.md`): a refused
            // field is tried without it.
            if let Some(c) = self.mag_offset.learned_field(mag, turn2_rad2, &self.params) {
                let c_nav = q_6d.rotate_body_to_nav(c);
                if self.mag_gate.matches::<M>(c_nav, &self.params) {
                    mag_nav = c_nav;
                    verdict = MagUse::Offset;
                }
            }
        }
        let (verdict, gain) = match verdict {
            MagUse::Used | MagUse::Offset => (verdict, F::ONE),
            MagUse::Unconfirmed | MagUse::Fallback => (
                verdict,
                at_most(self.params.heading.mag_fallback_gain, F::ONE),
            ),
            // Until a steady field is seen, even doubtful ones are a better guess than an
            // arbitrary heading: they feed the start's running mean (never the low-pass).
            MagUse::Disturbed if !self.phase.flags.heading_steady => (MagUse::Unconfirmed, F::ZERO),
            MagUse::Disturbed | MagUse::NoHorizontal => return verdict,
        };
        if gain > F::ZERO {
            self.phase.flags.heading_steady = true;
        }
        let k_full = lowpass_gain(self.params.heading.tau_mag_s, dt_s);
        let k_lp = gain * k_full;
        // The start's mean weighs every sample alike, so a reduced gain cannot express doubt
        // in it: it would only stretch the mean to `tau_mag_s`/gain, over a gyro frame that
        // drifts until the bias is learned (simulated hand-held motion, never confirmed in
        // its first minute: 2° of heading error at 18 s, 0.3° with the mean ended at 9 s).
        // The mean ends where the full gain takes over; the reduced gain slows the low-pass.
        let mean_count = self
            .mag_start
            .mean_count(if gain > F::ZERO { k_full } else { F::ZERO });
        self.mag_start.advance();
        // Start: the heading is set from the running mean of the field in the gyro frame
        // (almost inertial, like the accelerometer's), projected with today's inclination. A
        // mean of heading *errors* would keep those measured while the inclination was still
        // wrong, and averages ±179° to 0; the mean vector has neither fault.
        let (field_nav, k) = if let Some(count) = mean_count {
            // The mean of the field in the gyro frame, seen with today's q_inc: linear in the
            // samples, so it follows mag_nav directly (feed_accelerometer turns it with q_inc).
            lowpass(&mut self.mag_mean_nav, mag_nav, F::ONE / count);
            let mean_nav = self.mag_mean_nav;
            // A direction error φ of the field (noise, or the inclination still wrong)
            // turns its bearing by up to φ/cos(dip): near a vertical field the bearing is
            // arbitrary. The step is weighted by cos²(dip) of the projected mean, so the
            // heading holds while the start's inclination makes the field look vertical.
            let h2 = mean_nav[0] * mean_nav[0] + mean_nav[1] * mean_nav[1];
            let n2 = h2 + mean_nav[2] * mean_nav[2];
            let w = if n2 > F::ZERO { h2 / n2 } else { F::ZERO };
            // count = 1: the first sample, taken whole.
            let k = if count == F::ONE || !self.phase.flags.acc_starting {
                F::ONE
            } else {
                at_least(w, k_lp)
            };
            (mean_nav, k)
        } else {
            (mag_nav, k_lp)
        };
        // The field as the full estimate sees it: turned by the current heading δ. Its
        // bearing (clockwise from north) is the heading error, already within ±π.
        let [c, s] = self.heading_half;
        let (cos_d, sin_d) = (c * c - s * s, F::TWO * c * s);
        let east = cos_d * field_nav[0] - sin_d * field_nav[1];
        let north = sin_d * field_nav[0] + cos_d * field_nav[1];
        let error_rad = small_atan2::<F, M>(east, north);
        // A field without the learned sensor offset tracks as steadily as an undisturbed one:
        // on a drone, whose motors' field is never gone, it is the only heading the vertical
        // bias can be learned from. Learned once a motion-bias block (40 ms), this sample's
        // gain and error standing for the block's: the integral's time (36 s) is a thousand
        // blocks, and at 1 kHz the heading loop pays for it once in 40 samples.
        let tracked = matches!(verdict, MagUse::Used | MagUse::Offset);
        if tracked && k < F::ONE {
            if let Some(block_s) = self.motion_bias.block_ending(dt_s) {
                self.learn_vertical_bias(k * block_s / dt_s, error_rad, &q_6d);
            }
        }
        // δ += k·error, as the half-angle pair: (c, s) ⊗ (cos φ, sin φ), φ = k·error/2.
        let (sp, cp) = small_sin_cos::<F, M>(k * error_rad * F::HALF);
        let (c, s) = (c * cp - s * sp, s * cp + c * sp);
        if let Some(r) = inv_norm_near_one::<F, M>(c * c + s * s) {
            self.heading_half = [c * r, s * r];
        }
        verdict
    }

    /// Learns the sensor-fixed offset while the sensor turns (see `mag_offset`) and gives the
    /// field the gate is to judge, and whether the offset was taken from it: once learned, the
    /// reading without it, so that a reference can be confirmed from that field. At rest the
    /// fit learns nothing and cannot tell a magnet that came or went (a drone that landed and
    /// stopped its motors): the raw field is judged then.
    fn without_sensor_offset(&mut self, mag: V3<F>, rate2: F, dt_s: F) -> (V3<F>, bool) {
        let p = &self.params;
        if !p.heading.learn_sensor_offset {
            return (mag, false);
        }
        // Learned from turning samples whatever the gate says (one per 1/`FIT_RATE_HZ`): a fit
        // fed only the samples some test lets through (those the gate refuses) would see a
        // part of the sphere that depends on the heading.
        let still = p.bias.rest_gyro_rad_s;
        if rate2 >= still * still {
            if let Some(fit_dt_s) = self.mag_offset.due(dt_s) {
                // The reference only while the gate refuses the field: an accepted one differs
                // from it by the estimate's own error (a car's long accelerations tilt it).
                let predicted = if self.mag_gate.disturbed(p) {
                    self.mag_gate
                        .confirmed_nav()
                        .map(|r| self.estimate.rotate_nav_to_body(r))
                } else {
                    None
                };
                self.mag_offset.learn::<M>(mag, predicted, fit_dt_s, p);
            }
        } else if self.mag_disturbed_s.s() == F::ZERO {
            self.seed_offset_from_step(mag, dt_s);
        }
        let p = &self.params;
        match self.mag_offset.corrected(mag, p) {
            Some(c) if !self.rest.at_rest(p) => (c, true),
            _ => (mag, false),
        }
    }

    /// A step of the field on a sensor that does not turn, the sample after one the gate
    /// accepted, is a sensor-fixed field switched on: the motors of a drone taking off (their
    /// field grows with the current), a relay, a current in a wire next to the magnetometer.
    /// Nothing in the world moved relative to a sensor that neither turns nor, in that instant,
    /// travels, so the step becomes the offset, as learned (`MagOffset::seed`): the field
    /// without it still matches the reference, and the heading holds instead of following the
    /// new field, which would otherwise replace the provisional reference once the sensor turned
    /// for `mag_new_first_s` (simulated ground starts: 5–18° RMS of heading error over the
    /// first minute). The fit tests the step as soon as the sensor turns: a field fixed in the world
    /// (a magnet brought to a still sensor) takes the readings off its sphere and unlearns it
    /// ten times faster than rotation on the sphere learned it. Only a step of the strength, by
    /// more than `mag_norm_rel` of the reference's, counts: a tilt error of the estimate (a
    /// car's long acceleration) turns the field in the inclination-corrected frame but cannot
    /// change its strength. Not at rest (where the offset is never used, `without_sensor_offset`),
    /// not over a learned offset, and not before the heading start has seen
    /// `mag_min_undisturbed_s` of samples (the first field may itself be the disturbed one, and
    /// the heading then has nothing to hold yet).
    fn seed_offset_from_step(&mut self, mag: V3<F>, dt_s: F) {
        let p = &self.params;
        let young = || {
            self.mag_start
                .count()
                .is_some_and(|n| F::from_u32(n) * dt_s < p.heading.mag_min_undisturbed_s)
        };
        if self.mag_offset.learned(p) || self.rest.at_rest(p) || young() {
            return;
        }
        let Some(reference) = self.mag_gate.reference_nav() else {
            return;
        };
        let (r2, m2) = (dot(reference, reference), dot(mag, mag));
        // |m| outside (1 ± mag_norm_rel)·|r|, without a root.
        let lo = at_least(F::ONE - p.heading.mag_norm_rel, F::ZERO);
        let hi = F::ONE + p.heading.mag_norm_rel;
        if m2 >= lo * lo * r2 && m2 <= hi * hi * r2 {
            return;
        }
        let predicted = self.estimate.rotate_nav_to_body(reference);
        self.mag_offset.seed::<M>(sub(mag, predicted), r2, m2, p);
    }

    /// The gate's verdict on a field without the sensor offset (`raw` is the reading with it,
    /// sensor frame): used, it is `Offset`. Refused for `mag_new_first_s` (the shortest
    /// confirmation) while the raw field matches the reference, one of the two is wrong, and
    /// which depends on whether the sensor turns (`rate2`, as `feed_magnetometer`'s):
    /// - Turning, with the readings still on the fit's sphere (a magnet that went would have
    ///   taken them off it, and the offset out of use within `tau_mag_s`/10) and the offset
    ///   [proven](MagOffset::proven) (it explains how the raw strength varies): the offset is
    ///   real, and the reference was confirmed from a field with it inside. A drone restarted
    ///   in the air has its motors' field from the first sample, and a slow yaw lets that
    ///   field pass for Earth's. The corrected field becomes the reference.
    /// - Otherwise the raw field is believed: not turning, the fit learns nothing and cannot
    ///   see a magnet go; unproven, the raw field's strength is as steady as the corrected
    ///   one's. The offset is disproved and the fit starts again.
    fn offset_verdict(
        &mut self,
        verdict: MagUse,
        raw: V3<F>,
        q_6d: &Quaternion<F>,
        rate2: F,
    ) -> MagUse {
        let p = &self.params;
        match verdict {
            MagUse::Used => MagUse::Offset,
            MagUse::Disturbed | MagUse::Fallback
                if self.mag_gate.refused_s() >= p.heading.mag_new_first_s
                    && self.mag_gate.matches::<M>(q_6d.rotate_body_to_nav(raw), p) =>
            {
                let still = p.bias.rest_gyro_rad_s;
                if rate2 >= still * still
                    && self.mag_offset.proven()
                    && self.mag_gate.adopt_current(p)
                {
                    return MagUse::Offset;
                }
                self.mag_offset = MagOffset::new();
                verdict
            }
            _ => verdict,
        }
    }

    /// With a gyro bias error ε about the vertical, the heading correction settles at a
    /// rate of −ε: its integral is the bias, and the heading loop becomes a PI loop. The
    /// integral time 4·`tau_mag_s` makes that loop critically damped (characteristic
    /// s² + s/τ + 1/(τ·T_i), ζ = ½·√(T_i/τ) = 1), so no new parameter is needed.
    ///
    /// `error_rad` is the heading error the correction of gain `k` steps by. The integral
    /// counts e of it up to c = 1/[`STEADY_ERROR_INV`] rad, c³/e² beyond (signed as e), and
    /// nothing from `bias_max_rad_s`·`tau_mag_s` on (0.31 rad), the largest steady error a bias
    /// within range holds up. A large error is mostly the transient of a start, a new reference
    /// or a fault, or a tilt error turned into heading (a car's long accelerations), and counted
    /// in full it winds the bias up for minutes. But a vertical bias ε not yet learned holds the
    /// heading ε·`tau_mag_s` off for as long as it lasts (13.5° for 1.5 °/s), and an integral
    /// that ignored errors above c never learned a bias above c/`tau_mag_s` (0.64 °/s): a drone
    /// started in the air, which never rests, kept it for good. The tail still counts that
    /// steady error (13.5° as 1.0°), so the loop walks out of it, faster as it shrinks, and is
    /// linear again below c; a transient counts for the few seconds it takes to decay, the
    /// less the larger it is.
    ///
    /// The heading is not the only witness of the bias along the vertical: once the sensor
    /// has tilted that axis into the horizontal, or rested, the accelerometer's fit
    /// (`motion_bias`) has measured it too, and remembers it for as long as it has seen it
    /// (`MotionBias::seen_s`). The integral time grows by that memory, so the heading moves a
    /// bias the fit already knows as little as the fit's own memory would, and a sensor whose
    /// vertical the fit never saw (a drone that only yaws, long after its rest) keeps the
    /// critically damped loop. Heading errors that are not a bias are then not learned as one
    /// where the fit knows better: the scale error of a fast turn (1% of a 6 rad yaw is 3.4°,
    /// which the loop would integrate into 0.1 °/s) or soft iron, which turns the field with
    /// the sensor.
    fn learn_vertical_bias(&mut self, k: F, error_rad: F, q_6d: &Quaternion<F>) {
        let magnitude = error_rad.abs();
        // (NaN fails the comparison: nothing is learned from it.)
        if magnitude < self.params.bias.bias_max_rad_s * self.params.heading.tau_mag_s {
            let c = F::ONE / F::from_u32(STEADY_ERROR_INV);
            let counted = if magnitude > c {
                c * c * c / (error_rad * magnitude)
            } else {
                error_rad
            };
            let up = up_in_sensor(q_6d);
            let tau_i =
                self.params.heading.tau_mag_s * F::TWO * F::TWO + self.motion_bias.seen_s(up);
            let z = k * counted / tau_i;
            self.rest
                .learn_in_motion([up[0] * z, up[1] * z, up[2] * z], &self.params);
        }
    }

    /// `q_inc` as a quaternion.
    fn q_inc_quaternion(&self) -> Quaternion<F> {
        let [w, x, y] = self.q_inc;
        Quaternion::new(w, x, y, F::ZERO)
    }

    /// The inclination-corrected gyro frame, `q_inc ⊗ q_gyr`; the tilt's zero q3 drops
    /// a quarter of the product's terms.
    fn q_6d(&self) -> Quaternion<F> {
        let ([a0, a1, a2], b) = (self.q_inc, self.q_gyr);
        Quaternion::new(
            a0 * b.q0 - a1 * b.q1 - a2 * b.q2,
            a0 * b.q1 + a1 * b.q0 + a2 * b.q3,
            a0 * b.q2 - a1 * b.q3 + a2 * b.q0,
            a0 * b.q3 + a1 * b.q2 - a2 * b.q1,
        )
    }

    /// The estimate from `q_6d` (= [`Self::q_6d`], computed once per sample by the caller).
    fn refresh_estimate(&mut self, q_6d: &Quaternion<F>) {
        let [c, s] = self.heading_half;
        let p = *q_6d;
        // (c, 0, 0, s) ⊗ p, written out: half the products of a full Hamilton product.
        let q = Quaternion::new(
            c * p.q0 - s * p.q3,
            c * p.q1 - s * p.q2,
            c * p.q2 + s * p.q1,
            c * p.q3 + s * p.q0,
        );
        self.estimate = renormalize::<F, M>(q, self.estimate);
    }
}
