//! Which samples an estimator trusts: the time step, the gyro range, the accelerometer band,
//! finite values; and what each filter does with the rest.
//!
//! Every filter in [`ahrs`](crate::ahrs) judges its samples here, so the same sample gets the
//! same [`UpdateReport`] from each of them:
//!
//! | input | report | what the filter does |
//! |---|---|---|
//! | dt NaN or ±∞ / ≤ 0 / > [`max_dt_s`](SampleGate::max_dt_s) | `dt`: `NonFinite` / `NotPositive` / `TooLong`; gyro, accel, mag `Skipped` | rejects the sample: state unchanged |
//! | a gyro component NaN or ±∞ | `gyro: NonFinite`, accel and mag `Skipped` | rejects the sample: state unchanged |
//! | a gyro axis above [`max_rate_rad_s`](SampleGate::max_rate_rad_s) | `gyro: OverRange`, accel and mag `Skipped` | rejects the sample: state unchanged |
//! | a gyro axis at or above [`gyro_range_rad_s`](SampleGate::gyro_range_rad_s) | `gyro: Saturated`, `recovering: true` | integrates the clipped rate, then recovers (below) |
//! | accelerometer NaN or ±∞ / zero / above [`max_accel_g`](SampleGate::max_accel_g) / outside [`accel_tolerance`](SampleGate::accel_tolerance) | `accel`: `NonFinite` / `Zero` / `OverRange` / `OutsideBand` | gyro integrated, no inclination correction |
//! | magnetometer `None` | `mag: Absent` | 6-axis update |
//! | magnetometer NaN or ±∞ (or overflowing) / zero / norm above [`max_mag_ut`](SampleGate::max_mag_ut) | `mag`: `NonFinite` / `Zero` / `OverRange` | no heading correction |
//! | magnetometer within [`mag_min_horizontal`](SampleGate::mag_min_horizontal) of the vertical | `mag: ParallelToGravity` | no heading correction |
//! | magnetometer refused by a disturbance detector | `mag: Disturbed` | no heading correction ([`DecoupledFilter`](crate::ahrs::DecoupledFilter) only) |
//!
//! The accelerometer and the magnetometer are judged independently: a rejected accelerometer
//! does not stop a good magnetometer from correcting the heading. "Zero" means a squared norm
//! of zero (so also a vector so tiny that its square underflows); the gate compares squared
//! norms and takes no square root. "Vertical" for the magnetometer check is the filter's
//! estimate of up before the update (at `initialize`, the measured accelerometer direction).
//! Before the filter has started, the first update with a usable accelerometer starts it from
//! its sample (`initialising: true`); a magnetometer sample whose accelerometer cannot start
//! it is `Skipped` (no vertical yet). A step whose result would not be finite (reachable only
//! with absurd gains) is rejected too (`gyro: StepNotFinite`). No input turns the state into
//! NaN.
//!
//! A long gap is rejected rather than integrated, because one gyro sample says nothing about
//! the rotation over seconds; after such a gap the caller should call `initialize` again.
//!
//! Recovery after gyro saturation: for [`recovery_s`](SampleGate::recovery_s) after the last
//! saturated sample the report says `recovering` and the filters re-converge their
//! inclination fast: [`Mahony`](crate::ahrs::Mahony) and [`Madgwick`](crate::ahrs::Madgwick)
//! raise their gain (ramped from their recovery gain back down to their own over the period)
//! and Mahony freezes its integral (the error is then attitude error, not bias); the
//! [`DecoupledFilter`](crate::ahrs::DecoupledFilter) restarts its accelerometer and
//! magnetometer low-passes as running means, as at start-up.
//!
//! Initialisation: [`initialize`](crate::ahrs::AttitudeFilter::initialize) checks its sample
//! with [`SampleGate::judge_start`] (finite, nonzero, magnetometer not parallel to the
//! accelerometer; the band and range limits do not apply, a start may be in motion) and
//! answers with an [`InitError`].

use crate::ahrs::config_error::{check_positive, ConfigError};
use crate::ahrs::init_error::InitError;
use crate::ahrs::report::{AccelStatus, DtStatus, GyroStatus, MagStatus, UpdateReport};
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::{positive_finite, Real};
use crate::vec3;

/// Standard gravity, m/s² (the accelerometer norm of a sensor at rest).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// The default [`SampleGate::gyro_range_rad_s`]: 98 % of ±2000 °/s (34.2 rad/s), the full
/// scale flight-controller IMUs run at (MPU-6000, ICM-20602, ICM-42688-P, BMI088 all top out
/// there), a little short of it because a clipped axis reads a few counts below the nominal
/// scale (32767 / 16.4 LSB = 1998 °/s) and calibration moves it further.
pub const DEFAULT_GYRO_RANGE_RAD_S: f64 = 0.98 * 2000.0 * core::f64::consts::PI / 180.0;

/// The default [`SampleGate::max_mag_ut`], µT: no Earth field (22–67 µT) comes near it, and
/// it is above the full scale of the magnetometers of IMUs and flight controllers (HMC5883L
/// 810 µT, LIS3MDL 1600 µT, BMM150 2500 µT, AK8963 and AK09916 4912 µT per axis), so a larger
/// norm is garbage (a corrupted read, a wrong register) rather than a field.
pub const DEFAULT_MAX_MAG_UT: f64 = 5000.0;

/// The acceptance rules for one sample (see the module docs for the table of answers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleGate<F: Real> {
    /// One g in the accelerometer's unit: 9.80665 for m/s² (the default), 1.0 for g.
    pub gravity: F,
    /// The accelerometer corrects the attitude only when | |a|/`gravity` − 1 | ≤ this value
    /// (e.g. 0.1: between 0.9 g and 1.1 g). `None` (the default): every finite nonzero sample
    /// up to `max_accel_g` is used, as in the classic Mahony and Madgwick codes.
    pub accel_tolerance: Option<F>,
    /// The largest believable accelerometer norm, in g (default 100 g, beyond the range of
    /// MEMS accelerometers): a reading of exactly this norm is used (rounding of the squared
    /// norm included), larger ones are garbage and `OverRange`.
    pub max_accel_g: F,
    /// The longest time step integrated, seconds (default 0.5 s).
    pub max_dt_s: F,
    /// The largest believable rate on any gyro axis, rad/s (default 100 rad/s ≈ 5700 °/s,
    /// above any MEMS gyro's range): larger readings are garbage, and the sample is rejected.
    pub max_rate_rad_s: F,
    /// The gyro's measurement range, rad/s: a sample with any axis at or above it is
    /// `Saturated` (the sensor clipped). **Default [`DEFAULT_GYRO_RANGE_RAD_S`] (34.2 rad/s,
    /// for a ±2000 °/s gyro). Set it for any other full scale**: a ±250/500/1000 °/s gyro clips
    /// unseen below the default (use 0.98 × its range), a ±4000 °/s gyro turning faster than
    /// 1960 °/s would be flagged wrongly (use 68.4). `None`: saturation is not detected.
    /// `max_rate_rad_s` is checked first: a reading above that is `OverRange` (rejected), not
    /// `Saturated`.
    pub gyro_range_rad_s: Option<F>,
    /// How long the filter recovers after a saturated gyro sample, seconds (default 3 s:
    /// several inclination time constants of the fast gains).
    pub recovery_s: F,
    /// The smallest horizontal part |m̂ × up| of the unit magnetometer direction that still
    /// gives a heading (default 0.01: a field within 0.57° of the vertical is
    /// `ParallelToGravity`).
    pub mag_min_horizontal: F,
    /// The largest believable magnetometer norm, in the magnetometer's unit (default
    /// [`DEFAULT_MAX_MAG_UT`], 5000 µT; for a magnetometer read in gauss, 50): a larger field
    /// is `OverRange` and never reaches a filter's state, since no learned quantity (a
    /// magnetic reference, a sensor-fixed offset) may grow beyond what a sensor can measure.
    /// A reading of exactly this norm is used.
    pub max_mag_ut: F,
}

impl<F: Real> Default for SampleGate<F> {
    /// m/s², no accelerometer band (classic behaviour), at most 100 g, steps up to 0.5 s,
    /// rates up to 100 rad/s, gyro range ±2000 °/s (saturation at 34.2 rad/s), 3 s recovery, fields within 0.57° of the
    /// vertical refused, magnetometer norms up to 5000 µT.
    fn default() -> Self {
        Self {
            gravity: F::from_f64(STANDARD_GRAVITY_M_S2),
            accel_tolerance: None,
            max_accel_g: F::from_f64(100.0),
            max_dt_s: F::HALF,
            max_rate_rad_s: F::from_f64(100.0),
            gyro_range_rad_s: Some(F::from_f64(DEFAULT_GYRO_RANGE_RAD_S)),
            recovery_s: F::from_f64(3.0),
            mag_min_horizontal: F::from_f64(0.01),
            max_mag_ut: F::from_f64(DEFAULT_MAX_MAG_UT),
        }
    }
}

impl<F: Real> SampleGate<F> {
    /// `Ok` when every field can work: `gravity`, `max_accel_g`, `max_dt_s`,
    /// `max_rate_rad_s`, `recovery_s`, `mag_min_horizontal`, `max_mag_ut` and the optional
    /// tolerance and range finite and > 0.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_positive("gravity", self.gravity)?;
        check_positive("max_accel_g", self.max_accel_g)?;
        check_positive("max_dt_s", self.max_dt_s)?;
        check_positive("max_rate_rad_s", self.max_rate_rad_s)?;
        check_positive("recovery_s", self.recovery_s)?;
        check_positive("mag_min_horizontal", self.mag_min_horizontal)?;
        check_positive("max_mag_ut", self.max_mag_ut)?;
        if let Some(t) = self.accel_tolerance {
            check_positive("accel_tolerance", t)?;
        }
        if let Some(r) = self.gyro_range_rad_s {
            check_positive("gyro_range_rad_s", r)?;
        }
        Ok(())
    }

    /// The time step's status.
    #[inline]
    pub fn judge_dt(&self, dt_s: F) -> DtStatus {
        // The common case first, in two comparisons (NaN fails both); the reason only if not.
        if dt_s > F::ZERO && dt_s <= self.max_dt_s {
            DtStatus::Ok
        } else if !dt_s.is_finite() {
            DtStatus::NonFinite
        } else if dt_s <= F::ZERO {
            DtStatus::NotPositive
        } else {
            DtStatus::TooLong
        }
    }

    /// The gyro sample's status (`Integrated` or `Saturated` when it may be integrated).
    #[inline]
    pub fn judge_gyro(&self, gyro_rad_s: [F; 3]) -> GyroStatus {
        // Comparisons per axis rather than a max(): on a Cortex-M4F `fmaxf` is a library call.
        // NaN and ±∞ fail `≤ max`, so the finite check is only needed to name the reason.
        let [x, y, z] = gyro_rad_s.map(|w| w.abs());
        let max = self.max_rate_rad_s;
        // Nearly every sample is below both limits: one comparison per axis against the
        // lower of the two decides it, the reason is looked for only otherwise. Selected as
        // "the range unless above max" (two instructions fewer on a Cortex-M4F than "the
        // range if below max"); a NaN range, which only an unvalidated gate can hold, fails
        // the shortcut and is judged by the full tests below as before.
        let below = match self.gyro_range_rad_s {
            Some(r) if r > max => max,
            Some(r) => r,
            None => max,
        };
        if x < below && y < below && z < below {
            return GyroStatus::Integrated;
        }
        if !(x <= max && y <= max && z <= max) {
            return if vec3::is_finite(gyro_rad_s) {
                GyroStatus::OverRange
            } else {
                GyroStatus::NonFinite
            };
        }
        match self.gyro_range_rad_s {
            Some(r) if x >= r || y >= r || z >= r => GyroStatus::Saturated,
            _ => GyroStatus::Integrated,
        }
    }

    /// The accelerometer's status. Decided on squared norms: no square root, and a vector
    /// whose squared norm underflows to zero counts as zero.
    #[inline]
    pub fn judge_accel(&self, accel: [F; 3]) -> AccelStatus {
        let n2 = vec3::dot(accel, accel);
        let g2 = self.gravity * self.gravity;
        let limit = self.max_accel_g * self.gravity;
        // Rounding of the squares must not refuse a reading of exactly `max_accel_g`: the
        // limit allows 4 ulp, far below any accelerometer's resolution.
        let rounding = F::ONE + F::from_u32(4) * F::EPSILON;
        // NaN, ±∞ and an overflowing n2 all fail this; the reason is named only then.
        if !(n2 > F::ZERO && n2 <= limit * limit * rounding) {
            return if !vec3::is_finite(accel) {
                AccelStatus::NonFinite
            } else if n2 <= F::ZERO {
                AccelStatus::Zero
            } else {
                AccelStatus::OverRange
            };
        }
        match self.accel_tolerance {
            Some(tol) => {
                let low = F::ONE - tol;
                let high = F::ONE + tol;
                // A band wider than 1 g has no lower edge (a negative `low` squared would make one).
                let below = low > F::ZERO && n2 < low * low * g2;
                if below || n2 > high * high * g2 {
                    AccelStatus::OutsideBand
                } else {
                    AccelStatus::Used
                }
            }
            None => AccelStatus::Used,
        }
    }

    /// The magnetometer's status; `up_b` is the vertical (sensor frame, any nonzero length)
    /// it must not be parallel to. Decided on squared norms, no square root.
    #[inline]
    pub fn judge_mag(&self, mag: Option<[F; 3]>, up_b: impl FnOnce() -> [F; 3]) -> MagStatus {
        let Some(m) = mag else {
            return MagStatus::Absent;
        };
        let m2 = vec3::dot(m, m);
        // A NaN or ±∞ component makes m2 NaN or ∞; so does a finite field whose square
        // overflows, which would turn a disturbance detector's state infinite: NonFinite too.
        if !positive_finite(m2) {
            return if m2 <= F::ZERO {
                MagStatus::Zero
            } else {
                MagStatus::NonFinite
            };
        }
        // The same 4 ulp of rounding as for `max_accel_g`: exactly the limit is used.
        let max = self.max_mag_ut;
        if m2 > max * max * (F::ONE + F::from_u32(4) * F::EPSILON) {
            return MagStatus::OverRange;
        }
        // |m × up|² < h²·|m|²·|up|²: the sine of the angle to the vertical below h.
        let up = up_b();
        let h = vec3::cross(m, up);
        let limit = self.mag_min_horizontal;
        if vec3::dot(h, h) < limit * limit * m2 * vec3::dot(up, up) {
            return MagStatus::ParallelToGravity;
        }
        MagStatus::Used
    }

    /// Judges one update's sample; `estimate` is the filter's attitude (relative to any
    /// navigation frame with z up), whose up is the vertical for the magnetometer check.
    #[inline(always)]
    pub(crate) fn judge(
        &self,
        gyro_rad_s: [F; 3],
        accel: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
        estimate: &Quaternion<F>,
    ) -> UpdateReport {
        let dt = self.judge_dt(dt_s);
        let gyro = if dt == DtStatus::Ok {
            self.judge_gyro(gyro_rad_s)
        } else {
            GyroStatus::Skipped
        };
        let mut report = UpdateReport::rejected(dt, gyro);
        if !report.is_rejected() {
            report.accel = self.judge_accel(accel);
            report.mag = self.judge_mag(mag, || vec3::up_in_sensor(estimate));
        }
        report
    }

    /// Checks a start sample (see the module docs): the unit up direction and, if a
    /// magnetometer is given, its unit direction, both in the sensor frame.
    pub fn judge_start<M: Math<F>>(
        &self,
        accel: [F; 3],
        mag: Option<[F; 3]>,
    ) -> Result<([F; 3], Option<[F; 3]>), InitError> {
        if !vec3::is_finite(accel) {
            return Err(InitError::NonFiniteAccel);
        }
        if vec3::dot(accel, accel) <= F::ZERO {
            return Err(InitError::ZeroAccel);
        }
        let up_b = vec3::unit::<F, M>(accel).ok_or(InitError::ZeroAccel)?;
        match self.judge_mag(mag, || accel) {
            MagStatus::Absent => Ok((up_b, None)),
            MagStatus::Used => Ok((up_b, mag.and_then(vec3::unit::<F, M>))),
            MagStatus::Zero => Err(InitError::ZeroMag),
            MagStatus::OverRange => Err(InitError::MagOverRange),
            MagStatus::ParallelToGravity => Err(InitError::MagParallelToGravity),
            _ => Err(InitError::NonFiniteMag),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at_norm<F: Real>(norm: F) -> [[F; 3]; 4] {
        let d = F::from_f64(norm.to_f64() / 3f64.sqrt());
        [
            [norm, F::ZERO, F::ZERO],
            [F::ZERO, -norm, F::ZERO],
            [F::ZERO, F::ZERO, norm],
            [d, -d, d],
        ]
    }

    fn exactly_the_limit_is_used<F: Real>() {
        let gate = SampleGate::<F>::default();
        let g = gate.gravity;
        for a in at_norm(gate.max_accel_g * g) {
            assert_eq!(gate.judge_accel(a), AccelStatus::Used, "{a:?}");
        }
        let above = (gate.max_accel_g + F::from_f64(1e-3)) * g;
        for a in at_norm(above) {
            assert_eq!(gate.judge_accel(a), AccelStatus::OverRange, "{a:?}");
        }
        // In g as the unit, too.
        let in_g = SampleGate::<F> {
            gravity: F::ONE,
            ..gate
        };
        for a in at_norm(in_g.max_accel_g) {
            assert_eq!(in_g.judge_accel(a), AccelStatus::Used, "{a:?}");
        }
    }

    #[test]
    fn an_acceleration_of_exactly_max_accel_g_is_used() {
        exactly_the_limit_is_used::<f32>();
        exactly_the_limit_is_used::<f64>();
    }
}
