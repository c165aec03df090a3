//! # attitude
//!
//! Quaternion attitude for flight-controller firmware: normalization, the direction cosine
//! matrix C_b^n (秦永元《惯性导航》eq. 9.2.34), and Euler angles in three orders — the
//! textbook's ENU heading/pitch/roll (eq. 9.2.41), the 匿名 (ANO) flight controller's
//! `to_euler`, and aerospace Z-Y-X.
//!
//! `no_std`, no allocation, no `unsafe`, and no panic reachable from any public function.
//! Generic over `f32` (firmware) and `f64` (host reference) through [`Real`]; every
//! transcendental goes through a [`Math`] backend: by default [`Fast`] for `f32` (pure f32,
//! nothing a Cortex-M4F emulates in software) and [`Libm`] for `f64`; any other for one call
//! through the view [`WithMath`] (`q.with_math::<Libm>().to_zyx_euler()`).
//!
//! Invariants live in types: [`UnitQuaternion`] is a quaternion of norm 1 (what normalization,
//! the integrators and the Euler → quaternion conversions return), [`Dcm::try_to_quaternion`]
//! accepts only rotation matrices, and the Euler constructors take one newtype per angle.
//!
//! ```
//! use attitude::Quaternion;
//! let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2).normalize_or_identity();
//! let enu = q.to_textbook_euler(); // heading, pitch, roll: ENU / right-forward-up
//! let zyx = q.to_zyx_euler();      // roll, pitch, yaw: Rz·Ry·Rx
//! let ano = q.to_ano_euler();      // ANO's formulas as written
//! assert!(enu.pitch_rad.is_finite() && zyx.yaw_rad.is_finite() && ano.roll_rad.is_finite());
//! ```
//!
//! [`ahrs`] computes the quaternion itself from gyroscope, accelerometer and magnetometer
//! samples (gyro integration, Mahony, Madgwick, and the recommended
//! [`ahrs::DecoupledFilter`]).
//!
//! Frames, signs and the gimbal-lock and bad-input policies: see [`frames`] (one convention
//! chosen once: ENU/RFU, NED/FRD or NWU/FLU, and the board mounting), [`euler`],
//! `docs/frames.md` and `docs/accuracy.md`.
#![no_std]
// Two opt-in exceptions, each confined to one module that allows it: `math::hw_sqrt` (feature
// `hw-sqrt`, one FPU instruction) and `interop::bytemuck` (feature `bytemuck`, the Pod impls).
#![cfg_attr(
    not(any(feature = "hw-sqrt", feature = "bytemuck")),
    forbid(unsafe_code)
)]
#![cfg_attr(any(feature = "hw-sqrt", feature = "bytemuck"), deny(unsafe_code))]
#![deny(missing_docs)]

pub mod ahrs;
pub mod calibration;
mod dcm;
mod dcm_ops;
mod error;
pub mod euler;
pub mod frames;
pub mod interop;
mod math;
mod quaternion;
mod real;
mod unit_quaternion;
mod vec3;

/// The path the recommended filter (`ahrs/decoupled/`, being rewritten on another branch)
/// imports the arc kernel from; its home is `unit_quaternion/construction.rs`.
mod rotation_arc {
    pub(crate) use crate::unit_quaternion::construction::arc_to_up;
}

pub use dcm::Dcm;
pub use error::AttitudeError;
pub use euler::{safe_asin, AnoEuler, TextbookEuler, ZyxEuler};
pub use math::{Fast, Libm, Math, Micromath, WithMath};
pub use quaternion::Quaternion;
pub use real::Real;
pub use unit_quaternion::UnitQuaternion;

/// What the types forbid, checked as `compile_fail` doctests (the first block of each pair
/// compiles, so the failures are the ones described).
///
/// Swapped angles do not compile:
///
/// ```
/// use attitude::euler::{PitchDeg, RollDeg, YawDeg};
/// let _ = attitude::ZyxEuler::<f32>::from_degrees(RollDeg(10.0), PitchDeg(20.0), YawDeg(30.0));
/// ```
/// ```compile_fail
/// use attitude::euler::{PitchDeg, RollDeg, YawDeg};
/// let _ = attitude::ZyxEuler::<f32>::from_degrees(PitchDeg(20.0), RollDeg(10.0), YawDeg(30.0));
/// ```
///
/// A discarded result of a pure method is an error under `deny(unused_must_use)`:
///
/// ```
/// #![deny(unused_must_use)]
/// let q = attitude::Quaternion::new(1.0f32, 0.0, 0.0, 0.0);
/// let _ = q.to_zyx_euler();
/// ```
/// ```compile_fail
/// #![deny(unused_must_use)]
/// let q = attitude::Quaternion::new(1.0f32, 0.0, 0.0, 0.0);
/// q.to_zyx_euler();
/// ```
///
/// `AttitudeError` is `#[non_exhaustive]`: a match needs a wildcard arm.
///
/// ```
/// fn name(e: attitude::AttitudeError) -> &'static str {
///     match e {
///         attitude::AttitudeError::Zero => "zero",
///         _ => "other",
///     }
/// }
/// ```
/// ```compile_fail
/// fn name(e: attitude::AttitudeError) -> &'static str {
///     match e {
///         attitude::AttitudeError::Zero => "zero",
///         attitude::AttitudeError::NonFinite => "non-finite",
///         attitude::AttitudeError::NotRotation => "not a rotation",
///     }
/// }
/// ```
///
/// A `UnitQuaternion` cannot be built from its components without saying so:
///
/// ```compile_fail
/// let u = attitude::UnitQuaternion { q: attitude::Quaternion::new(2.0f32, 0.0, 0.0, 0.0) };
/// ```
///
/// An attitude of one convention is not one of another: the only way across is `relabel`,
/// which renames both frames (the removed `Quaternion::enu_rfu_to_ned_frd` lookalike is gone).
///
/// ```
/// use attitude::frames::{Attitude, EnuRfu, NedFrd};
/// let enu = Attitude::<f32, EnuRfu>::default();
/// let ned: Attitude<f32, NedFrd> = enu.relabel();
/// ```
/// ```compile_fail
/// use attitude::frames::{Attitude, EnuRfu, NedFrd};
/// let enu = Attitude::<f32, EnuRfu>::default();
/// let ned: Attitude<f32, NedFrd> = enu;
/// ```
/// ```compile_fail
/// let q = attitude::Quaternion::new(1.0f32, 0.0, 0.0, 0.0);
/// let _ = q.enu_rfu_to_ned_frd();
/// ```
///
/// The backend hooks are not public:
///
/// ```compile_fail
/// use attitude::Math;
/// let _ = <attitude::Fast as Math<f32>>::inv_sqrt(2.0);
/// ```
#[cfg(doctest)]
struct ApiCompileFail;

/// The README's Rust snippets, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

/// The Rust snippets of docs/, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/accuracy.md")]
#[doc = include_str!("../docs/calibration.md")]
#[doc = include_str!("../docs/estimation.md")]
#[doc = include_str!("../docs/frames.md")]
struct DocsDoctests;
