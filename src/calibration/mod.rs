//! Sensor calibration on the target: the magnetometer's hard- and soft-iron correction, the
//! accelerometer's offsets and scale from six still poses, and the gyro's offset at rest.
//!
//! No allocation, fixed memory, no panic; each fit either returns a calibration as plain
//! `Copy` data (to keep in flash) or a [`CalibrationError`] naming why the recording cannot
//! give one — never a silently bad calibration.
//!
//! The pipeline, per sample (docs/calibration.md has it with the measured figures):
//!
//! 1. raw sensor reading → calibration ([`MagCalibration::apply`]): offsets and scale in the
//!    sensor frame;
//! 2. → mounting: the board's rotation into the vehicle frame, if any (a rotation of the
//!    calibrated vectors; the offsets are the sensor's and stay in the sensor frame);
//! 3. → filter (e.g. [`DecoupledFilter`](crate::ahrs::DecoupledFilter)).
//!
//! Offsets here are, like the decoupled filter's online hard-iron estimate, the value
//! *subtracted* from the raw reading in the sensor frame.

// Every limit here is written `!(x <= limit)`: false for NaN, so a NaN fails the check instead
// of slipping through as `x > limit` would. That is the intent, not a readability slip.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// The fits are small dense linear algebra (Cholesky, Jacobi, normal equations): indices read
// as the formulas do; iterator chains over two arrays at once would not.
#![allow(clippy::needless_range_loop)]

mod accel;
mod apply;
mod coverage;
mod error;
mod gyro_offset;
mod linalg;
mod mag;
mod mag_fit;

pub use accel::{AccelCalibration, AccelCalibrator, AccelCalibratorConfig};
pub use apply::MagCalibration;
pub use coverage::SECTIONS as SPHERE_SECTIONS;
pub use error::{CalibrationError, Pose};
pub use gyro_offset::{GyroOffset, GyroOffsetConfig};
pub use mag::{MagCalibrator, MagCalibratorConfig, MagProgress, MagSample, DEFAULT_MAG_SAMPLES};
