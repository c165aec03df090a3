//! The attitude from one accelerometer (and magnetometer) sample: tilt and heading, ENU.
//!
//! At rest the accelerometer measures the specific force, which points up: its direction in
//! the sensor frame is the navigation z axis (up) seen from the sensor. The magnetometer adds
//! north: the Earth's field points north and (in the northern hemisphere) down, so
//! east = m × up and north = up × east, whatever the dip angle. These three directions,
//! written in sensor coordinates, are the rows of C_b^n (ENU: x east, y north, z up).
//!
//! BROAD's example code (`quatFromAccMag`) stacks the same three directions as the *columns*
//! of its matrix, i.e. builds C_n^b and converts it as if it were C_b^n: after its Rz(90°)
//! its start is (q0, q2, −q1, −q3) for the correct (q0, q1, q2, q3) here, the heading mirrored.
//! That is why its Mahony figures are slightly higher than this filter's from this start
//! (docs/estimation.md): Mahony needs tens of seconds to remove the initial heading error.

use crate::ahrs::init_error::InitError;
use crate::ahrs::sample_gate::SampleGate;
use crate::dcm::Dcm;
use crate::math::{Math, WithMath};
use crate::real::Real;
use crate::unit_quaternion::construction::arc_to_up;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

/// The sensor attitude relative to ENU from one accelerometer sample (any unit; only its
/// direction is used) and optionally one magnetometer sample (any unit).
///
/// - With a magnetometer: tilt from the accelerometer, heading from the horizontal part of the
///   field (magnetic north, no declination applied).
/// - Without: the smallest rotation that takes the measured up direction to ENU up, so the
///   heading is arbitrary but no rotation about the vertical is invented.
///
/// Errors ([`InitError`]), judged as the filters' `initialize` does with the default
/// [`SampleGate`]: NaN or ±∞ in either input, a zero accelerometer or magnetometer, or a
/// magnetometer within [`SampleGate::mag_min_horizontal`] of the accelerometer's direction
/// (no horizontal field, no heading).
///
/// ```
/// use attitude::ahrs::{initial_attitude, InitError};
/// // Flat, the field (dip 60° down) along the sensor's +x axis: sensor x points north, so
/// // the sensor y axis (the nose, right-forward-up) points west: heading −90°.
/// let q = initial_attitude::<f64>([0.0, 0.0, 9.81], Some([20.0, 0.0, -34.6])).unwrap();
/// let nose_enu = q.rotate_body_to_nav([0.0, 1.0, 0.0]);
/// assert!((nose_enu[0] + 1.0).abs() < 1e-12); // west
/// assert!((q.to_textbook_euler().heading_deg() + 90.0).abs() < 1e-9);
/// let vertical_field = initial_attitude::<f64>([0.0, 0.0, 9.81], Some([0.0, 0.0, -40.0]));
/// assert_eq!(vertical_field, Err(InitError::MagParallelToGravity));
/// ```
pub fn initial_attitude<F: Real>(
    accel: [F; 3],
    mag: Option<[F; 3]>,
) -> Result<UnitQuaternion<F>, InitError> {
    WithMath::<UnitQuaternion<F>, F::DefaultMath>::initial_attitude(accel, mag)
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`initial_attitude`], with the backend `M`.
    pub fn initial_attitude(
        accel: [F; 3],
        mag: Option<[F; 3]>,
    ) -> Result<UnitQuaternion<F>, InitError> {
        let (up_b, mag_b) = SampleGate::default().judge_start::<M>(accel, mag)?;
        Ok(attitude_from_directions::<F, M>(up_b, mag_b))
    }
}

/// The attitude from the unit up direction and the unit field direction (sensor frame) that
/// [`SampleGate::judge_start`] or [`SampleGate::judge`] accepted (so not parallel).
pub(crate) fn attitude_from_directions<F: Real, M: Math<F>>(
    up_b: [F; 3],
    mag_b: Option<[F; 3]>,
) -> UnitQuaternion<F> {
    let with_heading = mag_b.and_then(|m_b| {
        let east_b = vec3::unit::<F, M>(vec3::cross(m_b, up_b))?;
        let north_b = vec3::cross(up_b, east_b);
        Dcm {
            rows: [east_b, north_b, up_b],
        }
        .with_math::<M>()
        .try_to_quaternion()
        .ok()
    });
    // Without a heading: the shortest arc that takes the sensor's up (a unit vector the gate
    // accepted) to ENU up, so no turn about the vertical is invented.
    with_heading.unwrap_or_else(|| arc_to_up::<F, M>(up_b))
}
