//! Attitude estimation: computing the quaternion from gyroscope, accelerometer and magnetometer.
//!
//! Every estimator here implements [`AttitudeFilter`]. The estimate is the sensor (body) frame
//! relative to ENU (x east, y north, z up); the sensor convention is that the accelerometer
//! reads +g on its z axis when the sensor lies flat (it measures the specific force, the
//! reaction to gravity, so "up" in the sensor frame).
//!
//! - [`integrate`]: the gyro step q ← q ⊗ Δq (first order, RK2, RK4, exponential map, delta
//!   angles with coning correction), with each method's error order and cost.
//! - [`Mahony`] (the ANO / Betaflight / x-io complementary filter) and [`Madgwick`] (gradient
//!   descent, from the report, with the factor 2 on the reference field).
//! - [`initial_attitude`]: tilt and heading from one accelerometer and magnetometer sample.
//! - [`sample_gate`]: the one policy for bad samples (NaN, zero vectors, bad dt) shared by
//!   the filters; no input turns the state into NaN.
//! - [`nav_frame`]: the same estimate relative to NED or NWU (sensor frame unchanged).
//!
//! Frames. Madgwick's and Mahony's papers (and the x-io codes) use an "earth" frame with
//! magnetic north on x and up on z (north-west-up). These filters put the reference field
//! along +y instead, so the output is relative to ENU with no relabelling step; the
//! correction is the same (rotating the navigation frame about the vertical maps one
//! formulation onto the other). Magnetic north, no declination. The sensor frame is whatever
//! the IMU's axes are; when those axes are right-forward-up the textbook Euler angles
//! ([`Quaternion::to_textbook_euler`]) apply directly; for NED/FRD relabel both frames with
//! [`Quaternion::enu_rfu_to_ned_frd`].
//!
//! Firmware use (f32, no allocation, no panic):
//!
//! ```
//! use attitude::ahrs::{AttitudeFilter, Mahony, MahonyConfig, UpdateOutcome};
//! // Once, at start-up (configuration errors are caught here, not in flight).
//! let mut ahrs = Mahony::<f32>::new(MahonyConfig::default()).unwrap();
//! let (acc, mag) = ([0.1f32, -0.2, 9.8], [0.0f32, 20.0, -40.0]);
//! ahrs.initialize(acc, Some(mag)).unwrap();
//! // Every IMU sample:
//! let gyro = [0.01f32, 0.0, -0.02];
//! match ahrs.update(gyro, acc, Some(mag), 0.001) {
//!     UpdateOutcome::Corrected | UpdateOutcome::GyroOnly => {}
//!     UpdateOutcome::Rejected => { /* count it; re-initialize after a long gap */ }
//! }
//! let heading_deg = ahrs.quaternion().to_textbook_euler().heading_deg();
//! assert!(heading_deg.is_finite());
//! ```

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
