//! Attitude estimation: computing the quaternion from gyroscope, accelerometer and magnetometer.
//!
//! Every estimator here implements [`AttitudeFilter`]. Used as it is, the estimate is the
//! sensor frame relative to ENU (x east, y north, z up), and a flat sensor's accelerometer
//! reads +g on z (it measures the specific force, the reaction to gravity: "up").
//! [`AttitudeFilter::framed`] picks the convention once — [`EnuRfu`](crate::frames::EnuRfu),
//! [`NedFrd`](crate::frames::NedFrd) (PX4, ArduPilot: FRD samples, a flat accelerometer reads
//! −g on z, raw samples go in unchanged), [`NwuFlu`](crate::frames::NwuFlu) (ANO, Fusion) —
//! and the board rotation ([`Mounting`]); everything then goes in and comes out in it
//! ([`Framed`]).
//!
//! - [`integrate`]: the gyro step q ← q ⊗ Δq (first order, RK2, RK4, exponential map, delta
//!   angles with coning correction), with each method's error order and cost.
//! - [`Mahony`] (the ANO / Betaflight / x-io complementary filter) and [`Madgwick`] (gradient
//!   descent, from the report, with the factor 2 on the reference field).
//! - [`initial_attitude`]: tilt and heading from one accelerometer and magnetometer sample.
//! - [`sample_gate`]: the one policy for bad samples (NaN, zero vectors, bad dt, gyro
//!   saturation) shared by the filters, and the [`UpdateReport`] each update returns; no
//!   input turns the state into NaN.
//! - [`Framed`]: any of them in a frame convention with a board mounting.
//!
//! Frames. Madgwick's and Mahony's papers (and the x-io codes) use an "earth" frame with
//! magnetic north on x and up on z (north-west-up). [`Mahony`] and [`DecoupledFilter`] put
//! the reference field along +y instead, so their state is relative to ENU with no
//! relabelling step; for Mahony the correction is the same (its errors are sensor-frame cross
//! products, unchanged by turning the navigation frame about the vertical). [`Madgwick`] keeps
//! its state in the report's north-west-up frame and turns it on every way out:
//! `quaternion()` is q_ENU = Rz(+90°) ⊗ q_NWU, sums and differences of components times √½
//! (rounded, not a permutation), and `initialize` and `set_quaternion` turn the other way.
//! Its gradient, written in the report's unit form, is not invariant under that turn off the
//! unit sphere, so only the NWU form is the report's filter (see [`madgwick`]). Magnetic
//! north, no declination. The sensor frame is whatever the IMU's axes are; when those axes
//! are right-forward-up the textbook Euler angles ([`Quaternion::to_textbook_euler`]) apply
//! directly; for any other convention build the filter [`framed`](AttitudeFilter::framed)
//! for it.
//!
//! Firmware use (f32, no allocation, no panic):
//!
//! ```
//! use attitude::ahrs::{AttitudeFilter, Mahony, MahonyConfig};
//! // Once, at start-up (configuration errors are caught here, not in flight).
//! let mut config = MahonyConfig::default();
//! config.gate.gyro_range_rad_s = Some(17.1); // a ±1000 °/s gyro (the default is ±2000 °/s)
//! let mut ahrs = Mahony::<f32>::new(config).unwrap();
//! let (acc, mag) = ([0.1f32, -0.2, 9.8], [0.0f32, 20.0, -40.0]);
//! ahrs.initialize(acc, Some(mag)).unwrap();
//! // Every IMU sample:
//! let gyro = [0.01f32, 0.0, -0.02];
//! let report = ahrs.update(gyro, acc, Some(mag), 0.001);
//! if report.is_rejected() {
//!     // count it; re-initialize after a long gap
//! } else if !report.is_reliable() {
//!     // saturated, recovering or a faulty sensor: e.g. hold the last trusted attitude
//! } else if !report.tilt_corrected() {
//!     // gyro only this step (accelerating, or the accelerometer refused)
//! }
//! let heading_deg = ahrs.quaternion().to_textbook_euler().heading_deg();
//! assert!(heading_deg.is_finite());
//! let linear = ahrs.linear_accel_enu_m_s2(acc).unwrap(); // gravity removed, ENU, m/s²
//! assert!(linear[2].abs() < 0.5);
//! ```

use crate::error::AttitudeError;
use crate::frames::{Convention, Mounting};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

/// An orientation estimator. The estimate is the sensor (body) frame relative to ENU
/// (x east, y north, z up); sensor convention: the accelerometer reads +g on z when flat.
///
/// Every filter judges its samples through its [`SampleGate`], so they answer bad input
/// alike (the table is in [`sample_gate`]); none of these methods panics, and no input turns
/// the state into NaN.
pub trait AttitudeFilter<F: Real> {
    /// Starts the estimate from one sample: tilt from the accelerometer, heading from the
    /// magnetometer (if `Some`); clears the learned state (bias estimate, integral, magnetic
    /// reference). On error ([`InitError`]: NaN or ±∞, a zero vector, a magnetometer parallel to
    /// the accelerometer) the filter is left as it was.
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError>;
    /// One step: gyro in rad/s (sensor frame), accelerometer in m/s², magnetometer in any unit
    /// (µT), dt in seconds. The report says what was used and why (see [`UpdateReport`]).
    /// Before any start ([`UpdateReport::initialising`]), the first update with a usable
    /// accelerometer starts the filter from its sample, as `initialize` would.
    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport;
    /// [`Self::update`] with the magnetometer sample as its components and a flag: `mag` is
    /// used when `mag_given` and ignored otherwise. [`Framed`] calls it after relabelling the
    /// samples, so that a filter taking its samples as scalars need not rebuild an `Option`
    /// to take it apart again. The default calls `update`.
    #[inline]
    fn update_mag_flagged(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: [F; 3],
        mag_given: bool,
        dt_s: F,
    ) -> UpdateReport {
        self.update(gyro_rad_s, accel_m_s2, mag_given.then_some(mag), dt_s)
    }
    /// The current estimate (unit quaternion, sensor relative to ENU).
    fn quaternion(&self) -> UnitQuaternion<F>;
    /// Back to the state of `new`: identity attitude, nothing learned, not started
    /// (configuration kept).
    fn reset(&mut self);
    /// Sets the attitude (normalized first) and counts the filter as started (any recovery
    /// ends); the bias estimate and the magnetic reference are kept. A zero or non-finite `q`
    /// is refused (`AttitudeError`) and the state left unchanged.
    fn set_quaternion(&mut self, q: Quaternion<F>) -> Result<(), AttitudeError>;
    /// Turns the estimate about the vertical to the ENU heading `heading_rad` (the textbook
    /// order's Ψ, positive north-by-east: see `docs/frames.md`), tilt unchanged. With a
    /// magnetometer the filter keeps pulling the heading to magnetic north afterwards. A NaN
    /// or ±∞ heading is refused (`AttitudeError::NonFinite`), state unchanged. At pitch ±90°
    /// the heading is not observable and the split between heading and roll is arbitrary.
    fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError>;
    /// The gyro bias estimate, rad/s, sensor frame (what the filter subtracts from the gyro).
    /// Mahony: minus its integral term; the decoupled filter: its estimate learned at rest;
    /// Madgwick's filter estimates no bias and returns zeros.
    fn gyro_bias_rad_s(&self) -> [F; 3];
    /// The sample acceptance rules in use (gravity, ranges, bands).
    fn sample_gate(&self) -> &SampleGate<F>;

    /// The linear acceleration (gravity removed) in the sensor frame, in the accelerometer's
    /// unit (m/s² with the default gate): `accel − gravity·up`, with up from the current
    /// estimate. Pass the accelerometer sample of the last `update`. `None` when a component
    /// of `accel_m_s2` is NaN or ±∞.
    fn linear_accel_sensor_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        if !vec3::is_finite(accel_m_s2) {
            return None;
        }
        let g = self.sample_gate().gravity;
        let up_b = self
            .quaternion()
            .rotate_nav_to_body([F::ZERO, F::ZERO, F::ONE]);
        Some(vec3::sub(accel_m_s2, vec3::scale(up_b, g)))
    }

    /// The linear acceleration (gravity removed) in ENU, in the accelerometer's unit:
    /// `C_b^n·accel − (0, 0, gravity)`. `None` when a component of `accel_m_s2` is NaN or ±∞.
    fn linear_accel_enu_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        if !vec3::is_finite(accel_m_s2) {
            return None;
        }
        let a_n = self.quaternion().rotate_body_to_nav(accel_m_s2);
        Some([a_n[0], a_n[1], a_n[2] - self.sample_gate().gravity])
    }

    /// This filter in the frame convention `C` with the board rotation `mounting`: samples in
    /// `C`'s sensor axes, attitude and outputs in `C` (see [`Framed`]). Choose once, at
    /// construction: `DecoupledFilter::new(p)?.framed::<NedFrd>(Mounting::NONE)`.
    fn framed<C: Convention>(self, mounting: Mounting<F>) -> Framed<F, Self, C>
    where
        Self: Sized,
    {
        Framed::new(self, mounting)
    }
}

pub mod decoupled;
pub use decoupled::{
    BiasParams, DecoupledFilter, DecoupledParams, DecoupledState, HeadingParams, InclinationParams,
};

pub(crate) mod config_error;
mod elapsed;
mod framed;
mod heading;
pub mod init;
mod init_error;
pub mod integrate;
pub mod madgwick;
pub mod mahony;
mod phase;
pub mod report;
pub mod sample_gate;

pub use config_error::ConfigError;
pub use framed::Framed;
pub use init::initial_attitude;
pub use init_error::InitError;
pub use madgwick::{Madgwick, MadgwickConfig};
pub use mahony::{Mahony, MahonyConfig};
pub use report::{AccelStatus, DtStatus, GyroStatus, MagStatus, UpdateReport};
pub use sample_gate::SampleGate;
