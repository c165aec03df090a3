//! Frame conventions, relabelling between them, and the board mounting.
//!
//! - [`Convention`]: [`EnuRfu`] (the textbook's, VQF's; the crate's default), [`NedFrd`]
//!   (PX4's, ArduPilot's), [`NwuFlu`] (ANO's, Fusion's). Each names a navigation frame and
//!   the body frame that goes with it; the nose is RFU y, FRD x, FLU x.
//! - [`Attitude<F, C>`](Attitude): a unit quaternion of one convention. [`Attitude::relabel`]
//!   is the only conversion: it renames both frames (same physical attitude, exact
//!   permutation). There is no conversion that renames the navigation frame alone: a filter
//!   whose samples are in FRD axes is built for [`NedFrd`] ([`AttitudeFilter::framed`](crate::ahrs::AttitudeFilter::framed)).
//! - [`Mounting`] and [`BoardRotation`]: how the sensor sits on the board (PX4's named
//!   rotations, or any rotation).
//!
//! ```
//! use attitude::frames::{Attitude, EnuRfu, NedFrd, NwuFlu};
//! use attitude::UnitQuaternion;
//! let q = UnitQuaternion::<f64>::from_axis_angle([0.3, -0.2, 0.9], 0.7);
//! let enu = Attitude::<f64, EnuRfu>::from_quaternion(q);
//! let ned: Attitude<f64, NedFrd> = enu.relabel();
//! // The nose (RFU y = FRD x) points the same way, seen in each navigation frame.
//! let nose_enu = enu.rotate_body_to_nav([0.0, 1.0, 0.0]);
//! let nose_ned = ned.rotate_body_to_nav([1.0, 0.0, 0.0]);
//! assert!((nose_ned[0] - nose_enu[1]).abs() < 1e-15); // north
//! assert!((nose_ned[1] - nose_enu[0]).abs() < 1e-15); // east
//! assert!((nose_ned[2] + nose_enu[2]).abs() < 1e-15); // down
//! let back = ned.relabel::<NwuFlu>().relabel::<EnuRfu>();
//! assert_eq!(back, enu); // exact
//! ```

mod attitude;
mod axis_map;
mod board_rotation;
mod convention;
mod mounting;
pub(crate) mod nav_turn;
pub(crate) mod sensor_map;

pub use attitude::Attitude;
pub use board_rotation::{BoardRotation, UnknownBoardRotation};
pub use convention::{Convention, EnuRfu, NedFrd, NwuFlu};
pub use mounting::Mounting;
