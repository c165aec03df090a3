//! The whole state of a [`DecoupledFilter`] as plain data, so that firmware can keep what the
//! filter learned (gyro bias, magnetic reference, sensor-fixed offset, attitude) in flash
//! across a reboot, and a restored filter continues bit for bit as if it had never stopped.

use super::kernels::nan;
use super::mag_gate::{NormDip, Reference, Slot};
use super::motion_bias::MotionBias;
use super::start::StartPhase;
use super::trust::AccTrust;
use super::{DecoupledFilter, Flags};
use crate::ahrs::elapsed::{Elapsed, ShortTimer};
use crate::ahrs::phase::Phase;
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// Everything a [`DecoupledFilter`] has learned and integrated, as `#[repr(C)]` plain data of
/// one scalar type (with the `serde` and `bytemuck` features: serializable, and castable to
/// bytes for flash). Read it with [`DecoupledFilter::state`] and restore it with
/// [`DecoupledFilter::set_state`] into a filter built with the same parameters (which are not
/// part of the state: they are the firmware's).
///
/// The fields are public so that the value is plain data; their meaning is the filter's
/// internals and may change between versions, which [`format`](Self::format) says. Flags are
/// 0 or 1, counters whole numbers, and each timer is `[total_s, carry_s]` (a compensated sum,
/// see the filter's timers; the carry is 0 for the timers capped at seconds, which keep none,
/// and added to their total when read back).
///
/// ```
/// use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
/// let params = DecoupledParams::<f32>::default();
/// let mut f = DecoupledFilter::<f32>::new(params).unwrap();
/// for _ in 0..300 {
///     f.update([0.0, 0.0, 0.01], [0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]), 0.01);
/// }
/// let saved = f.state(); // to flash (with `bytemuck`: `bytes_of(&saved)`)
///
/// // After the reboot: the same parameters, the saved state.
/// let mut g = DecoupledFilter::<f32>::new(params).unwrap();
/// g.set_state(&saved).unwrap();
/// let a = f.update([0.0; 3], [0.0, 0.0, 9.81], None, 0.01);
/// let b = g.update([0.0; 3], [0.0, 0.0, 9.81], None, 0.01);
/// assert_eq!((a, f.quaternion()), (b, g.quaternion()));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct DecoupledState<F: Real> {
    /// [`DecoupledState::FORMAT`] of the version that wrote it.
    pub format: F,
    /// The integrated gyro frame (q0, q1, q2, q3; unit).
    pub gyro_frame: [F; 4],
    /// The inclination correction (q0, q1, q2; q3 = 0; unit).
    pub inclination: [F; 3],
    /// The heading correction as (cos δ/2, sin δ/2) (unit).
    pub heading_half: [F; 2],
    /// The estimate (q0, q1, q2, q3; unit).
    pub estimate: [F; 4],
    /// The two accelerometer low-pass stages, gyro frame, m/s².
    pub acc_lp_m_s2: [[F; 3]; 2],
    /// The start's mean field, inclination-corrected frame.
    pub mag_mean_nav: [F; 3],
    /// The gyro bias estimate, sensor frame, rad/s.
    pub gyro_bias_rad_s: [F; 3],
    /// The rest detector's gyro (rad/s) and accelerometer (m/s²) low-passes.
    pub rest_lp: [[F; 3]; 2],
    /// The sensor-fixed magnetic offset, sensor frame.
    pub mag_offset: [F; 3],
    /// The offset's sphere fit: the running mean direction of the readings from the centre
    /// (sensor frame), the sphere's radius, the raw readings' mean strength (0 before the
    /// fit's second step) and the offset's fitness (how much more of the raw strength's
    /// variation it explains than it leaves), or all 0 before the first reading.
    pub mag_offset_fit: [F; 6],
    /// The magnetic gate's smoothed field, reference, candidate and provisional reference
    /// (present only while no reference is confirmed), each (norm, horizontal, vertical,
    /// present).
    pub mag_fields: [[F; 4]; 4],
    /// Timers: rest, gate undisturbed, candidate rotation, candidate age, rejection budget,
    /// provisional rotation, offset learned, saturation recovery left, time refused as
    /// disturbed; each (total, carry), except the offset's: (rotation learned, turning time
    /// since the fit's last step).
    pub timers_s: [[F; 2]; 9],
    /// The inclination's and the heading's start: samples seen (saturated at 2²⁴, beyond
    /// which only "many" matters), or −1 for a value set from outside (`set_quaternion`,
    /// `set_heading`).
    pub samples: [F; 2],
    /// Flags: accelerometer start running, heading set by a steady field, rest detector
    /// seeded, gate disturbed, filter started.
    pub flags: [F; 5],
    /// The bias learner in motion: time since its last step, the two low-pass stages of the
    /// sensor's two horizontal rotation rows, HᵀH (a, b, c, d, e, f of the symmetric matrix),
    /// 1 when the rows are seeded, and the accelerometer integrated over the current block
    /// (gyro frame, m/s).
    pub motion_bias: [F; 23],
    /// The accelerometer trust: its three low-pass stages (gyro frame, m/s²), the mean square
    /// lag of the third behind the second (m²/s⁴) and the time constant in use (s).
    pub acc_trust: [F; 11],
}

/// Counters above this are saved as it: exact in f32, and every decision that reads a counter
/// (is the running-mean start over?) is already taken long before (tau/dt < 2²⁴).
const COUNT_MAX: u32 = 1 << 24;

impl<F: Real> DecoupledState<F> {
    /// The layout version this crate writes and reads.
    pub const FORMAT: u32 = 7;
}

fn flag<F: Real>(b: bool) -> F {
    if b {
        F::ONE
    } else {
        F::ZERO
    }
}

fn field<F: Real>(f: Option<NormDip<F>>) -> [F; 4] {
    match f {
        Some(n) => [n.norm, n.horizontal, n.vertical, F::ONE],
        None => [F::ZERO; 4],
    }
}

fn unfield<F: Real>(f: [F; 4]) -> Option<NormDip<F>> {
    (f[3] == F::ONE).then_some(NormDip {
        norm: f[0],
        horizontal: f[1],
        vertical: f[2],
    })
}

fn slot<F: Real>(f: [F; 4]) -> Slot<F> {
    unfield(f).map_or(Slot::none(), Slot::some)
}

fn quaternion<F: Real>(q: Quaternion<F>) -> [F; 4] {
    [q.q0, q.q1, q.q2, q.q3]
}

/// |x|² within the tolerance of a stored unit value of 1.
fn unit<F: Real>(x: &[F]) -> bool {
    let n2 = x.iter().fold(F::ZERO, |a, &c| a + c * c);
    (n2 - F::ONE).abs() <= F::STORED_UNIT_NORM_SQUARED_TOLERANCE
}

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// The whole state as plain data (see [`DecoupledState`]), e.g. to keep in flash.
    pub fn state(&self) -> DecoupledState<F> {
        let count = |s: StartPhase| match s.count() {
            Some(n) => F::from_u32(n.min(COUNT_MAX)),
            None => -F::ONE,
        };
        let (started, recovery) = self.phase.parts();
        let g = &self.mag_gate;
        let o = &self.mag_offset;
        // The gate's undisturbed timer holds the provisional field's time until a reference
        // is confirmed.
        let confirmed = g.reference.get().is_some();
        DecoupledState {
            format: F::from_u32(DecoupledState::<F>::FORMAT),
            gyro_frame: quaternion(self.q_gyr),
            inclination: self.q_inc,
            heading_half: self.heading_half,
            estimate: quaternion(self.estimate),
            acc_lp_m_s2: [self.acc_lp1_m_s2, self.acc_lp2_m_s2],
            mag_mean_nav: self.mag_mean_nav,
            gyro_bias_rad_s: self.rest.bias_rad_s,
            rest_lp: [self.rest.gyro_lp_rad_s, self.rest.acc_lp_m_s2],
            mag_offset: o.offset,
            mag_offset_fit: if o.radius.is_nan() {
                [F::ZERO; 6]
            } else {
                let [x, y, z] = o.mean_dir;
                let raw = if o.raw_norm.is_nan() {
                    F::ZERO
                } else {
                    o.raw_norm
                };
                [x, y, z, o.radius, raw, o.fitness]
            },
            mag_fields: [
                field(g.current.get()),
                field(g.reference.get()),
                field(g.candidate.get()),
                field(g.reference.get_provisional()),
            ],
            timers_s: [
                self.rest.still_s.parts(),
                if confirmed {
                    g.undisturbed_s.parts()
                } else {
                    [F::ZERO; 2]
                },
                g.candidate_s.parts(),
                g.candidate_age_s.parts(),
                g.rejected_s.parts(),
                if confirmed {
                    [F::ZERO; 2]
                } else {
                    [g.provisional_s(), F::ZERO]
                },
                // The fit's two timers share a slot: neither has a carry.
                [o.learned_s.s(), o.pending_s],
                recovery.parts(),
                self.mag_disturbed_s.parts(),
            ],
            samples: [count(self.acc_start), count(self.mag_start)],
            flags: [
                flag(self.phase.flags.acc_starting),
                flag(self.phase.flags.heading_steady),
                flag(self.phase.flags.rest_seeded),
                flag(g.disturbed(&self.params)),
                flag(started),
            ],
            motion_bias: self.motion_bias.parts(),
            acc_trust: self.acc_trust.parts(),
        }
    }

    /// Restores a state read with [`state`](Self::state) (from this filter or another built
    /// with the same parameters): the filter then continues exactly as the one that wrote it.
    /// Refused, state unchanged: `AttitudeError::NonFinite` for a NaN or ±∞ value,
    /// `AttitudeError::Zero` for a rotation that is not unit (or zero), and
    /// `AttitudeError::OutOfRange` for anything else outside what the filter can hold: another
    /// [`format`](DecoupledState::format), a flag not 0 or 1, a fractional counter or one below −1,
    /// a negative timer, a bias beyond `bias_max_rad_s`, a magnetic value beyond the gate's
    /// `max_mag_ut`, a magnetic field whose norm is not positive.
    pub fn set_state(&mut self, s: &DecoupledState<F>) -> Result<(), AttitudeError> {
        self.check_state(s)?;
        let b = |x: F| x == F::ONE;
        let t = |i: usize| Elapsed::from_parts(s.timers_s[i]);
        let short = |i: usize| ShortTimer::from_parts(s.timers_s[i]);
        let n = |x: F| {
            if x < F::ZERO {
                StartPhase::SET
            } else {
                StartPhase::counting(x.to_f64() as u32)
            }
        };
        let [g0, g1, g2, g3] = s.gyro_frame;
        let [e0, e1, e2, e3] = s.estimate;
        self.q_gyr = Quaternion::new(g0, g1, g2, g3);
        self.q_inc = s.inclination;
        self.heading_half = s.heading_half;
        self.estimate = Quaternion::new(e0, e1, e2, e3);
        [self.acc_lp1_m_s2, self.acc_lp2_m_s2] = s.acc_lp_m_s2;
        self.mag_mean_nav = s.mag_mean_nav;
        self.rest.bias_rad_s = s.gyro_bias_rad_s;
        [self.rest.gyro_lp_rad_s, self.rest.acc_lp_m_s2] = s.rest_lp;
        self.rest.still_s = short(0);
        let o = &mut self.mag_offset;
        o.offset = s.mag_offset;
        let [x, y, z, radius, raw_norm, fitness] = s.mag_offset_fit;
        o.mean_dir = [x, y, z];
        o.radius = if radius > F::ZERO { radius } else { nan() };
        o.raw_norm = if raw_norm > F::ZERO { raw_norm } else { nan() };
        o.fitness = fitness;
        let [learned_s, pending_s] = s.timers_s[6];
        o.learned_s = ShortTimer::from_parts([learned_s, F::ZERO]);
        o.pending_s = pending_s;
        let g = &mut self.mag_gate;
        g.current = slot(s.mag_fields[0]);
        // A provisional field matters only while no reference is confirmed (and is not kept
        // beside one).
        g.reference = match unfield(s.mag_fields[1]) {
            Some(r) => Reference::confirmed(r),
            None => Reference::provisional(slot(s.mag_fields[3])),
        };
        g.candidate = slot(s.mag_fields[2]);
        // Until a reference is confirmed the undisturbed timer (then always 0) holds the
        // provisional field's rotation time (its total: its carry was never read).
        g.undisturbed_s = if s.mag_fields[1][3] == F::ONE {
            short(1)
        } else {
            ShortTimer::from_parts([s.timers_s[5][0], F::ZERO])
        };
        g.candidate_s = short(2);
        g.candidate_age_s = t(3);
        g.rejected_s = short(4);
        let flags = Flags {
            acc_starting: b(s.flags[0]),
            heading_steady: b(s.flags[1]),
            rest_seeded: b(s.flags[2]),
        };
        self.phase = Phase::from_parts(b(s.flags[4]), t(7), flags);
        self.mag_disturbed_s = t(8);
        self.acc_start = n(s.samples[0]);
        self.mag_start = n(s.samples[1]);
        self.motion_bias = MotionBias::from_parts(&s.motion_bias);
        self.acc_trust = AccTrust::from_parts(&s.acc_trust);
        Ok(())
    }

    fn check_state(&self, s: &DecoupledState<F>) -> Result<(), AttitudeError> {
        let scalars = core::iter::once(s.format)
            .chain(s.gyro_frame)
            .chain(s.inclination)
            .chain(s.heading_half)
            .chain(s.estimate)
            .chain(s.acc_lp_m_s2.into_iter().flatten())
            .chain(s.mag_mean_nav)
            .chain(s.gyro_bias_rad_s)
            .chain(s.rest_lp.into_iter().flatten())
            .chain(s.mag_offset)
            .chain(s.mag_offset_fit)
            .chain(s.mag_fields.into_iter().flatten())
            .chain(s.timers_s.into_iter().flatten())
            .chain(s.samples)
            .chain(s.flags)
            .chain(s.motion_bias)
            .chain(s.acc_trust);
        let mut all_finite = true;
        for x in scalars {
            all_finite &= x.is_finite();
        }
        if !all_finite {
            return Err(AttitudeError::NonFinite);
        }
        let units = [
            &s.gyro_frame[..],
            &s.inclination,
            &s.heading_half,
            &s.estimate,
        ];
        if !units.iter().all(|x| unit(x)) {
            return Err(AttitudeError::Zero);
        }
        let p = &self.params;
        let max_mag = p.gate.max_mag_ut;
        let whole = |x: F| {
            let v = x.to_f64();
            v == -1.0 || (v >= 0.0 && v <= f64::from(COUNT_MAX) && v == f64::from(v as u32))
        };
        let in_range = s.format == F::from_u32(DecoupledState::<F>::FORMAT)
            && s.flags
                .iter()
                .chain(s.mag_fields.iter().map(|f| &f[3]))
                .chain(core::iter::once(&s.motion_bias[19]))
                .all(|&f| f == F::ZERO || f == F::ONE)
            && s.samples.iter().all(|&c| whole(c))
            && s.timers_s.iter().all(|t| t[0] >= F::ZERO)
            && s.timers_s[6][1] >= F::ZERO
            // The gate's flag is its timer against the threshold (`MagGate::disturbed`).
            && (s.flags[3] == F::ONE) == (s.timers_s[1][0] < p.heading.mag_min_undisturbed_s)
            && s.motion_bias[0] >= F::ZERO
            && s.acc_trust[9] >= F::ZERO
            && s.acc_trust[10] >= p.inclination.tau_acc_s
            && s.acc_trust[10] <= p.inclination.tau_acc_max_s.max(p.inclination.tau_acc_s)
            && s.gyro_bias_rad_s
                .iter()
                .all(|b| b.abs() <= p.bias.bias_max_rad_s)
            && s.mag_offset.iter().all(|b| b.abs() <= max_mag)
            // The fit's radius and the raw strength, 0 for none, are bounded like the gate's
            // fields, and its mean direction is a mean of unit vectors.
            && s.mag_offset_fit[3..5]
                .iter()
                .all(|&r| r >= F::ZERO && r <= max_mag * F::TWO)
            && s.mag_offset_fit[..3].iter().all(|x| x.abs() <= F::ONE)
            && s.mag_fields.iter().all(|f| f[0].abs() <= max_mag * F::TWO)
            // Every field the gate holds has a positive norm (its provisional reference is
            // kept as the norm negated).
            && s.mag_fields.iter().all(|f| f[3] == F::ZERO || f[0] > F::ZERO);
        if in_range {
            Ok(())
        } else {
            Err(AttitudeError::OutOfRange)
        }
    }
}
