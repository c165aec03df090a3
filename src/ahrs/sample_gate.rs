//! Which samples an estimator trusts: the time step, the accelerometer norm band, finite values.
//!
//! Every filter in [`ahrs`](crate::ahrs) answers bad input the same way:
//!
//! | input | answer |
//! |---|---|
//! | dt NaN, ±∞, ≤ 0, or > [`SampleGate::max_dt_s`] | [`Rejected`](crate::ahrs::UpdateOutcome::Rejected): state unchanged |
//! | any gyro component NaN or ±∞, or above [`SampleGate::max_rate_rad_s`] | `Rejected`: state unchanged |
//! | a step whose result would not be finite (e.g. a finite gyro so large the quaternion overflows) | `Rejected`: state unchanged |
//! | accelerometer zero, NaN or ±∞, or its norm outside the band | [`GyroOnly`](crate::ahrs::UpdateOutcome::GyroOnly): gyro integrated, no correction (the magnetometer is not used either) |
//! | magnetometer `None`, zero, NaN or ±∞ | 6-axis correction (accelerometer only), `Corrected` |
//!
//! A long gap (dt above `max_dt_s`) is rejected rather than integrated, because one gyro
//! sample says nothing about the rotation over seconds; after such a gap the caller should
//! call `initialize` again.

use crate::ahrs::config_error::{check_positive, ConfigError};
use crate::ahrs::vec3;
use crate::math::Math;
use crate::real::Real;

/// Standard gravity, m/s² (the accelerometer norm of a sensor at rest).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// The acceptance rules for one sample (see the module docs for the table of answers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleGate<F: Real> {
    /// One g in the accelerometer's unit: 9.80665 for m/s² (the default), 1.0 for g.
    pub gravity: F,
    /// The accelerometer corrects the attitude only when | |a|/`gravity` − 1 | ≤ this value
    /// (e.g. 0.1: between 0.9 g and 1.1 g). `None`: every finite nonzero sample is used, as in
    /// the classic Mahony and Madgwick codes.
    pub accel_tolerance: Option<F>,
    /// The longest time step integrated, seconds (default 1 s).
    pub max_dt_s: F,
    /// The largest believable rate on any gyro axis, rad/s (default 200 rad/s ≈ 11 500°/s,
    /// far above any MEMS gyro's range): larger readings are garbage, not motion.
    pub max_rate_rad_s: F,
}

impl<F: Real> Default for SampleGate<F> {
    /// m/s², no accelerometer band (classic behaviour), steps up to 1 s.
    fn default() -> Self {
        Self {
            gravity: F::from_f64(STANDARD_GRAVITY_M_S2),
            accel_tolerance: None,
            max_dt_s: F::ONE,
            max_rate_rad_s: F::from_f64(200.0),
        }
    }
}

impl<F: Real> SampleGate<F> {
    /// `Ok` when every field can work: `gravity`, `max_dt_s`, `max_rate_rad_s` and the
    /// tolerance (if any) finite and > 0.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_positive("gravity", self.gravity)?;
        check_positive("max_dt_s", self.max_dt_s)?;
        check_positive("max_rate_rad_s", self.max_rate_rad_s)?;
        if let Some(t) = self.accel_tolerance {
            check_positive("accel_tolerance", t)?;
        }
        Ok(())
    }

    /// `true` for a time step the filters integrate: finite, > 0 and ≤ `max_dt_s`.
    #[inline]
    pub fn dt_ok(&self, dt_s: F) -> bool {
        // NaN fails both comparisons.
        dt_s > F::ZERO && dt_s <= self.max_dt_s
    }

    /// `true` for a gyro sample the filters integrate: every axis finite and within
    /// ±`max_rate_rad_s`.
    #[inline]
    pub fn gyro_ok(&self, gyro_rad_s: [F; 3]) -> bool {
        // NaN fails the comparison, ±∞ exceeds any finite limit.
        gyro_rad_s.iter().all(|w| w.abs() <= self.max_rate_rad_s)
    }

    /// The accelerometer direction (unit vector, sensor frame) when the sample may correct the
    /// attitude: finite, nonzero and inside the band; otherwise `None`.
    #[inline]
    pub fn accel_direction<M: Math<F>>(&self, accel: [F; 3]) -> Option<[F; 3]> {
        match self.accel_tolerance {
            None => vec3::unit::<F, M>(accel),
            Some(tol) => {
                let (u, norm) = vec3::unit_and_norm::<F, M>(accel)?;
                let deviation = (norm / self.gravity - F::ONE).abs();
                // A NaN deviation (cannot happen for a finite norm) would also reject.
                if deviation <= tol {
                    Some(u)
                } else {
                    None
                }
            }
        }
    }

    /// The magnetometer direction (unit vector, sensor frame), or `None` when absent, zero or
    /// not finite.
    #[inline]
    pub fn mag_direction<M: Math<F>>(&self, mag: Option<[F; 3]>) -> Option<[F; 3]> {
        vec3::unit::<F, M>(mag?)
    }
}
