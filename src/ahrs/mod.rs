//! Attitude estimation: computing the quaternion from gyroscope, accelerometer and magnetometer.
//!
//! Every estimator here implements [`AttitudeFilter`]. The estimate is the sensor (body) frame
//! relative to ENU (x east, y north, z up); the sensor convention is that the accelerometer
//! reads +g on its z axis when the sensor lies flat (it measures the specific force, the
//! reaction to gravity, so "up" in the sensor frame).

use crate::error::AttitudeError;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// What one update did with the sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UpdateOutcome {
    /// Gyro integrated and the accelerometer (and magnetometer, if given) used for correction.
    Corrected,
    /// Gyro integrated; the correction was skipped (accelerometer/magnetometer invalid or rejected).
    GyroOnly,
    /// The sample was rejected as a whole (e.g. NaN gyro or invalid dt); the state is unchanged.
    Rejected,
}

/// An orientation estimator. The estimate is the sensor (body) frame relative to ENU
/// (x east, y north, z up); sensor convention: the accelerometer reads +g on z when flat.
pub trait AttitudeFilter<F: Real> {
    /// Starts the estimate from one sample: tilt from the accelerometer, heading from the
    /// magnetometer (if `Some`).
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), AttitudeError>;
    /// One step: gyro in rad/s (sensor frame), accelerometer in m/s², magnetometer in any unit
    /// (µT), dt in seconds.
    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateOutcome;
    /// The current estimate (unit quaternion, sensor relative to ENU).
    fn quaternion(&self) -> Quaternion<F>;
}

pub mod decoupled;
pub use decoupled::{DecoupledFilter, DecoupledParams};

mod config_error;
pub mod init;
pub mod integrate;
pub mod madgwick;
pub mod mahony;
pub mod nav_frame;
pub mod sample_gate;
mod vec3;

pub use config_error::ConfigError;
pub use init::{initial_attitude, initial_attitude_with};
pub use madgwick::{Madgwick, MadgwickConfig};
pub use mahony::{Mahony, MahonyConfig};
pub use sample_gate::SampleGate;
