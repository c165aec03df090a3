//! The parameters of [`DecoupledFilter`](super::DecoupledFilter), their physical meaning and the
//! check that rejects values the filter cannot run with.

use crate::ahrs::config_error::{check_positive, ConfigError};
use crate::ahrs::sample_gate::SampleGate;
use crate::real::Real;

/// Tuning of [`DecoupledFilter`](super::DecoupledFilter), one group per stage of the filter:
/// the inclination from the accelerometer, the gyro bias, the heading from the magnetometer,
/// and the sample gate all filters share. Every time is in seconds, every rate in rad/s. The
/// defaults are chosen from the physics of a hand-held or vehicle-mounted MEMS IMU, not fitted
/// to any data set: see each field. Each stage's switches turn a part of it off (all on by
/// default); what is left runs as before.
///
/// ```
/// use attitude::ahrs::{DecoupledFilter, DecoupledParams};
/// let mut p = DecoupledParams::<f32>::default();
/// p.heading.tau_mag_s = 20.0; // a heading slower than the default 9 s
/// p.bias.in_motion = false; // the bias learned at rest only
/// assert!(DecoupledFilter::<f32>::new(p).is_ok());
/// // Or built whole, group by group:
/// use attitude::ahrs::HeadingParams;
/// let q = DecoupledParams::<f32> {
///     heading: HeadingParams { tau_mag_s: 20.0, ..HeadingParams::default() },
///     ..DecoupledParams::default()
/// };
/// assert_eq!(q.heading.tau_mag_s, p.heading.tau_mag_s);
/// p.inclination.tau_acc_s = -1.0;
/// assert_eq!(DecoupledFilter::<f32>::new(p).unwrap_err().parameter(), "inclination.tau_acc_s");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecoupledParams<F: Real> {
    /// The inclination: how the accelerometer corrects the tilt.
    pub inclination: InclinationParams<F>,
    /// The gyro bias: learned at rest and in motion.
    pub bias: BiasParams<F>,
    /// The heading: how the magnetometer corrects it, and which fields are trusted.
    pub heading: HeadingParams<F>,
    /// Which samples are used, shared with the other filters (the longest dt, the gyro range
    /// and saturation limit, the accelerometer band): see [`SampleGate`].
    pub gate: SampleGate<F>,
}

/// The inclination stage of [`DecoupledParams`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InclinationParams<F: Real> {
    /// Time constant of the inclination correction (default 3 s). The accelerometer is
    /// low-pass filtered in an almost-inertial frame, where gravity is constant and the linear
    /// acceleration is the derivative of a bounded velocity, so its filtered value shrinks like
    /// Δv/τ: with τ = 3 s a 1 m/s swing leaves ≈ 2° before the second filter stage removes most
    /// of that too, while gyro drift of 0.1 °/s costs only ≈ 0.3°.
    pub tau_acc_s: F,
    /// Whether the inclination's time constant adapts to the motion (default on): between
    /// `tau_acc_s` and `tau_acc_max_s`, in proportion to the RMS lag of fixed `tau_acc_s`
    /// low-pass stages of the accelerometer (shaking filtered out) beyond 0.01·g, a lag that
    /// slow linear accelerations leave (see `docs/estimation.md`). Off, the time constant
    /// is `tau_acc_s` always.
    pub adaptive: bool,
    /// The longest time constant of the inclination correction (default 20 s): the gyro frame
    /// is left to the gyro for that long, so a residual bias of 0.05 °/s after learning (a
    /// MEMS gyro's random walk over minutes) costs up to 1° of tilt, while a multicopter's or a
    /// car's accelerations, which last seconds to a minute, average out. Values below
    /// `tau_acc_s` act as `tau_acc_s`.
    pub tau_acc_max_s: F,
}

/// The gyro-bias stage of [`DecoupledParams`]: rest detection, the bias learned at rest, and
/// the bias learned in motion (from the inclination and heading corrections, see
/// `docs/estimation.md`), which has no parameter of its own beyond its switch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BiasParams<F: Real> {
    /// Learn the bias while at rest (default on). Rest is detected either way
    /// ([`DecoupledFilter::at_rest`](super::DecoupledFilter::at_rest)).
    pub at_rest: bool,
    /// Learn the bias in motion, on every axis a turn shows (default on). Off: a sensor that
    /// never rests keeps the bias it started with (see
    /// [`DecoupledFilter::set_gyro_bias_rad_s`](super::DecoupledFilter::set_gyro_bias_rad_s)).
    pub in_motion: bool,
    /// Rest detection: largest deviation of the gyro from its 0.5 s low-pass value, and largest
    /// low-pass value itself, for the sensor to count as resting (default 2 °/s). A real MEMS
    /// bias is well below this; a hand holding still is not.
    pub rest_gyro_rad_s: F,
    /// Rest detection: largest deviation of the accelerometer from its low-pass value
    /// (default 0.5 m/s²).
    pub rest_acc_m_s2: F,
    /// Rest detection: how long both conditions must hold (default 1.5 s).
    pub rest_min_s: F,
    /// Time constant of the gyro bias estimate while at rest (default 3 s): long against the
    /// 0.1 °/s per-sample noise, short against a rest phase of a few seconds. For the first
    /// `tau_bias_s` of each rest the estimate is the running mean of the rest's gyro instead
    /// (its best estimate: the gyro reads nothing but the bias there), so a short rest is not
    /// wasted on a low-pass starting from the estimate before it. An estimate that the rest's
    /// first 0.5 s low-pass value agrees with (within `rest_gyro_rad_s`/8) enters that mean as
    /// 0.5 s of samples; one it disagrees with is replaced by that low-pass once the rest has
    /// lasted 0.5 s (a turn starting as the rest is declared ends it sooner); from 0.5 s into
    /// the rest, samples farther than that from the estimate are not learned from (the onset
    /// of motion).
    pub tau_bias_s: F,
    /// Largest credible gyro bias per axis (default 2 °/s): the estimate is clipped to it,
    /// and the heading loop learns the vertical bias from no heading error larger than this
    /// times `heading.tau_mag_s` (the steady error such a bias holds up there).
    pub bias_max_rad_s: F,
}

/// The heading stage of [`DecoupledParams`]: the magnetometer correction, the disturbance
/// gate that decides which fields are Earth's, and the sensor-fixed offset it learns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeadingParams<F: Real> {
    /// Refuse fields whose norm or dip differ from the learned reference (default on). Off:
    /// every usable field corrects the heading at full gain, as in a plain complementary
    /// filter, and no reference is learned.
    pub reject_disturbances: bool,
    /// Learn a magnet fixed to the sensor (a constant offset in the sensor frame) while the
    /// sensor turns, and judge the field without it once it is learned and either larger than
    /// `mag_norm_rel` of the field or explaining more than half of how the raw field's
    /// strength varies (the raw field is judged at rest); a smaller unproven one is taken from
    /// a refused field that then matches the reference, unless half the sample's rotation
    /// moves the field by four times the offset or more (default on).
    pub learn_sensor_offset: bool,
    /// Time constant of the heading correction (default 9 s): slower than inclination because
    /// indoor magnetic fields are less trustworthy than gravity.
    pub tau_mag_s: F,
    /// Magnetic disturbance: largest relative deviation of the field norm from the reference
    /// (default 0.1, i.e. 10 %; Earth's field varies far less than that within a room).
    pub mag_norm_rel: F,
    /// Magnetic disturbance: largest deviation of the dip angle from the reference
    /// (default 10°).
    pub mag_dip_rad: F,
    /// Time a new, different but steady field must be seen during rotation before it replaces
    /// the reference (default 20 s): a homogeneous field looks the same from every attitude, a
    /// local disturbance does not stay consistent while the sensor turns and moves. Before a
    /// first reference is confirmed, it is also how long a different steady field must stay
    /// consistent at rest to replace the provisional one (at rest rotation cannot decide, and
    /// a wrong field seen at the start must not lock the true one out): the bound on that
    /// delay.
    pub mag_new_s: F,
    /// The same for the first reference after a start (default 5 s): there is nothing better
    /// to keep meanwhile, so a shorter confirmation (a few turns of a hand-held sensor) is
    /// worth the risk.
    pub mag_new_first_s: F,
    /// How long a field must match the reference without a break before it corrects the
    /// heading at full gain again (default 0.5 s): a disturbance turning with the sensor
    /// crosses Earth's norm and dip only for moments (a few tens of ms at 100 °/s through a
    /// 10° band), a return to the undisturbed field lasts.
    pub mag_min_undisturbed_s: F,
    /// Total time the field may be refused before the heading falls back to the reduced gain
    /// (default 60 s; the budget refills at twice the rate while undisturbed). A MEMS gyro
    /// drifts ≈ 0.1–1 °/s before bias correction, so after a minute on the gyro alone a field
    /// that is right part of the time is the better heading source.
    pub mag_max_rejection_s: F,
    /// The heading gain, as a fraction of the normal one, while no reference is confirmed
    /// (start-up) or after `mag_max_rejection_s` (default 0.5); values above 1 act as 1.
    pub mag_fallback_gain: F,
    /// Rotation rate at which a new field's consistency counts in full toward its confirmation
    /// time (default 20 °/s); slower, down to the rest detector's `rest_gyro_rad_s`, it counts
    /// in proportion to the rate (within 1 % down to a third of this rate, up to 1.5 times
    /// that at a tenth), so what confirms a field is the angle turned (100° by default for
    /// the first reference).
    pub mag_new_gyro_rad_s: F,
    /// Time constant with which the reference norm and dip follow an undisturbed field
    /// (default 30 s).
    pub tau_mag_ref_s: F,
}

impl<F: Real> Default for DecoupledParams<F> {
    fn default() -> Self {
        Self {
            inclination: InclinationParams::default(),
            bias: BiasParams::default(),
            heading: HeadingParams::default(),
            gate: SampleGate::default(),
        }
    }
}

impl<F: Real> Default for InclinationParams<F> {
    fn default() -> Self {
        Self {
            tau_acc_s: F::from_f64(3.0),
            adaptive: true,
            tau_acc_max_s: F::from_f64(20.0),
        }
    }
}

impl<F: Real> Default for BiasParams<F> {
    fn default() -> Self {
        let deg = F::RAD_PER_DEG;
        Self {
            at_rest: true,
            in_motion: true,
            rest_gyro_rad_s: F::from_f64(2.0) * deg,
            rest_acc_m_s2: F::from_f64(0.5),
            rest_min_s: F::from_f64(1.5),
            tau_bias_s: F::from_f64(3.0),
            bias_max_rad_s: F::from_f64(2.0) * deg,
        }
    }
}

impl<F: Real> Default for HeadingParams<F> {
    fn default() -> Self {
        let deg = F::RAD_PER_DEG;
        Self {
            reject_disturbances: true,
            learn_sensor_offset: true,
            tau_mag_s: F::from_f64(9.0),
            mag_norm_rel: F::from_f64(0.1),
            mag_dip_rad: F::from_f64(10.0) * deg,
            mag_new_s: F::from_f64(20.0),
            mag_new_first_s: F::from_f64(5.0),
            mag_min_undisturbed_s: F::HALF,
            mag_max_rejection_s: F::from_f64(60.0),
            mag_fallback_gain: F::HALF,
            mag_new_gyro_rad_s: F::from_f64(20.0) * deg,
            tau_mag_ref_s: F::from_f64(30.0),
        }
    }
}

impl<F: Real> DecoupledParams<F> {
    /// Checks every field: finite and strictly positive (and the gate valid), else the first
    /// offending field, named with its group (`"heading.tau_mag_s"`).
    pub fn validate(&self) -> Result<(), ConfigError> {
        let (i, b, h) = (&self.inclination, &self.bias, &self.heading);
        let fields = [
            ("inclination.tau_acc_s", i.tau_acc_s),
            ("inclination.tau_acc_max_s", i.tau_acc_max_s),
            ("bias.rest_gyro_rad_s", b.rest_gyro_rad_s),
            ("bias.rest_acc_m_s2", b.rest_acc_m_s2),
            ("bias.rest_min_s", b.rest_min_s),
            ("bias.tau_bias_s", b.tau_bias_s),
            ("bias.bias_max_rad_s", b.bias_max_rad_s),
            ("heading.tau_mag_s", h.tau_mag_s),
            ("heading.mag_norm_rel", h.mag_norm_rel),
            ("heading.mag_dip_rad", h.mag_dip_rad),
            ("heading.mag_new_s", h.mag_new_s),
            ("heading.mag_new_first_s", h.mag_new_first_s),
            ("heading.mag_min_undisturbed_s", h.mag_min_undisturbed_s),
            ("heading.mag_max_rejection_s", h.mag_max_rejection_s),
            ("heading.mag_fallback_gain", h.mag_fallback_gain),
            ("heading.mag_new_gyro_rad_s", h.mag_new_gyro_rad_s),
            ("heading.tau_mag_ref_s", h.tau_mag_ref_s),
        ];
        for (field, v) in fields {
            check_positive(field, v)?;
        }
        self.gate.validate()
    }
}
