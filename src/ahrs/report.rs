//! What one filter update did with its sample, and why (in the spirit of x-io Fusion's flags).
//!
//! Every filter in [`ahrs`](crate::ahrs) fills the same [`UpdateReport`] through the same
//! [`SampleGate`](crate::ahrs::SampleGate), so a given bad sample gets the same report from
//! each of them; the table of answers is in [`sample_gate`](crate::ahrs::sample_gate).

use crate::math::Math;
use crate::real::Real;
use crate::vec3;

/// The time step of one update.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DtStatus {
    /// Finite, > 0 and ≤ [`SampleGate::max_dt_s`](crate::ahrs::SampleGate::max_dt_s).
    Ok,
    /// NaN or ±∞: the sample is rejected.
    NonFinite,
    /// Zero or negative: the sample is rejected.
    NotPositive,
    /// Longer than `max_dt_s` (a gap one gyro sample cannot bridge): the sample is rejected.
    TooLong,
}

/// What happened to the gyro sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GyroStatus {
    /// Integrated.
    Integrated,
    /// Integrated, but an axis read at or above
    /// [`SampleGate::gyro_range_rad_s`](crate::ahrs::SampleGate::gyro_range_rad_s): the sensor
    /// clipped, the true rate was higher, so this step's rotation is too small. The filter
    /// enters its recovery period ([`UpdateReport::recovering`]).
    Saturated,
    /// Not integrated (sample rejected): a component is NaN or ±∞.
    NonFinite,
    /// Not integrated (sample rejected): an axis is above
    /// [`SampleGate::max_rate_rad_s`](crate::ahrs::SampleGate::max_rate_rad_s), which no gyro
    /// measures: the reading is garbage, not motion.
    OverRange,
    /// Not integrated (sample rejected): the step's result would not have been finite (only
    /// reachable with absurd gains); the state is kept.
    StepNotFinite,
    /// Not looked at: the time step was rejected.
    Skipped,
}

/// What happened to the accelerometer sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccelStatus {
    /// Used to correct the inclination.
    Used,
    /// Not used: a component is NaN or ±∞.
    NonFinite,
    /// Not used: the vector is zero (no direction).
    Zero,
    /// Not used: its norm is above [`SampleGate::max_accel_g`](crate::ahrs::SampleGate::max_accel_g)
    /// (beyond any accelerometer's range: garbage).
    OverRange,
    /// Not used: its norm is outside the band
    /// [`SampleGate::accel_tolerance`](crate::ahrs::SampleGate::accel_tolerance) around 1 g
    /// (the sensor is accelerating).
    OutsideBand,
    /// Not looked at: the sample was rejected as a whole (dt or gyro).
    Skipped,
}

/// What happened to the magnetometer sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MagStatus {
    /// Used to correct the heading.
    Used,
    /// No magnetometer sample was given (`None`): 6-axis update.
    Absent,
    /// Not used: a component is NaN or ±∞, or the vector is so large that its squared norm
    /// overflows.
    NonFinite,
    /// Not used: the vector is zero (no direction).
    Zero,
    /// Not used: its norm is above [`SampleGate::max_mag_ut`](crate::ahrs::SampleGate::max_mag_ut)
    /// (beyond any magnetometer's range: garbage).
    OverRange,
    /// Not used: within [`SampleGate::mag_min_horizontal`](crate::ahrs::SampleGate::mag_min_horizontal)
    /// of the vertical, so it has no horizontal part to give a heading.
    ParallelToGravity,
    /// Not used: the filter's disturbance detection judged it not to be Earth's field (only
    /// filters that detect disturbances report this: [`DecoupledFilter`](crate::ahrs::DecoupledFilter)).
    Disturbed,
    /// Not looked at: the sample was rejected as a whole (dt or gyro), or the filter has not
    /// started and this sample's accelerometer cannot start it (no vertical yet to read a
    /// heading against).
    Skipped,
}

/// What one [`update`](crate::ahrs::AttitudeFilter::update) did: each sensor's status, and
/// the filter's phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct UpdateReport {
    /// The time step.
    pub dt: DtStatus,
    /// The gyro sample.
    pub gyro: GyroStatus,
    /// The accelerometer sample.
    pub accel: AccelStatus,
    /// The magnetometer sample.
    pub mag: MagStatus,
    /// `true` while the filter has no attitude from a measurement yet: neither
    /// [`initialize`](crate::ahrs::AttitudeFilter::initialize) nor
    /// [`set_quaternion`](crate::ahrs::AttitudeFilter::set_quaternion) succeeded, nor an
    /// update with a usable accelerometer happened, since `new` or `reset`. Such an update
    /// with a usable accelerometer starts the filter from its sample (and reports `true`).
    pub initialising: bool,
    /// `true` within [`SampleGate::recovery_s`](crate::ahrs::SampleGate::recovery_s) after a
    /// saturated gyro sample (that sample included): the filter re-converges with a fast
    /// inclination gain, and its output is less trustworthy.
    pub recovering: bool,
}

impl UpdateReport {
    /// The report of a sample rejected as a whole (state unchanged).
    pub(crate) fn rejected(dt: DtStatus, gyro: GyroStatus) -> Self {
        Self {
            dt,
            gyro,
            accel: AccelStatus::Skipped,
            mag: MagStatus::Skipped,
            initialising: false,
            recovering: false,
        }
    }

    /// The unit accelerometer direction (sensor frame) when `accel` is `Used`.
    #[inline]
    pub(crate) fn used_accel<F: Real, M: Math<F>>(&self, accel: [F; 3]) -> Option<[F; 3]> {
        if self.accel == AccelStatus::Used {
            vec3::unit::<F, M>(accel)
        } else {
            None
        }
    }

    /// The unit magnetometer direction (sensor frame) when `mag` is `Used`.
    #[inline]
    pub(crate) fn used_mag<F: Real, M: Math<F>>(&self, mag: Option<[F; 3]>) -> Option<[F; 3]> {
        match (self.mag, mag) {
            (MagStatus::Used, Some(m)) => vec3::unit::<F, M>(m),
            _ => None,
        }
    }

    /// `true` when the sample was rejected as a whole (bad dt or gyro): the state is unchanged.
    pub fn is_rejected(&self) -> bool {
        self.dt != DtStatus::Ok
            || !matches!(self.gyro, GyroStatus::Integrated | GyroStatus::Saturated)
    }

    /// `true` when this sample's accelerometer corrected the inclination (tilt): `accel` is
    /// `Used`.
    pub fn tilt_corrected(&self) -> bool {
        self.accel == AccelStatus::Used
    }

    /// `true` when this sample's magnetometer corrected the heading: `mag` is `Used`.
    pub fn heading_corrected(&self) -> bool {
        self.mag == MagStatus::Used
    }

    /// `true` when every sensor given corrected the estimate: the tilt was corrected, and the
    /// heading too unless no magnetometer was given (`mag: Absent`). A sample whose
    /// accelerometer was refused is not corrected, whatever the magnetometer did.
    pub fn is_corrected(&self) -> bool {
        self.tilt_corrected() && (self.heading_corrected() || self.mag == MagStatus::Absent)
    }

    /// `true` when no sensor read garbage: the accelerometer is not `NonFinite`, `Zero` or
    /// `OverRange`, and the magnetometer (when given) not `NonFinite`, `Zero` or `OverRange`. Motion
    /// (`OutsideBand`) and a field the filter judged disturbed are not faults.
    pub fn sensors_sane(&self) -> bool {
        let accel_fault = matches!(
            self.accel,
            AccelStatus::NonFinite | AccelStatus::Zero | AccelStatus::OverRange
        );
        let mag_fault = matches!(
            self.mag,
            MagStatus::NonFinite | MagStatus::Zero | MagStatus::OverRange
        );
        !accel_fault && !mag_fault
    }

    /// `true` when this step's estimate can be trusted: not rejected, gyro not saturated,
    /// neither initialising nor recovering, and no sensor read garbage ([`Self::sensors_sane`]).
    pub fn is_reliable(&self) -> bool {
        !self.is_rejected()
            && self.gyro != GyroStatus::Saturated
            && !self.initialising
            && !self.recovering
            && self.sensors_sane()
    }
}
