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
//! (trial 02: 2.97° against 2.86°; from BROAD's start this filter gives 2.966°, BROAD's value):
//! Mahony needs tens of seconds to remove the initial heading error.

use crate::ahrs::vec3;
use crate::dcm::Dcm;
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// The sensor attitude relative to ENU from one accelerometer sample (any unit; only its
/// direction is used) and optionally one magnetometer sample (any unit).
///
/// - With a magnetometer: tilt from the accelerometer, heading from the horizontal part of the
///   field (magnetic north, no declination applied).
/// - Without: the smallest rotation that takes the measured up direction to ENU up, so the
///   heading is arbitrary but no rotation about the vertical is invented.
///
/// Errors: [`AttitudeError::NonFinite`] for NaN or ±∞ in either input;
/// [`AttitudeError::Zero`] for a zero accelerometer, a zero magnetometer, or a magnetometer
/// parallel to the accelerometer (no horizontal field, no heading).
///
/// ```
/// use attitude::ahrs::initial_attitude;
/// // Flat, the field (dip 60° down) along the sensor's +x axis: sensor x points north, so
/// // the sensor y axis (the nose, right-forward-up) points west: heading −90°.
/// let q = initial_attitude::<f64>([0.0, 0.0, 9.81], Some([20.0, 0.0, -34.6])).unwrap();
/// let nose_enu = q.rotate_body_to_nav([0.0, 1.0, 0.0]);
/// assert!((nose_enu[0] + 1.0).abs() < 1e-12); // west
/// assert!((q.to_textbook_euler().heading_deg() + 90.0).abs() < 1e-9);
/// ```
pub fn initial_attitude<F: Real>(
    accel: [F; 3],
    mag: Option<[F; 3]>,
) -> Result<Quaternion<F>, AttitudeError> {
    initial_attitude_with::<F, F::DefaultMath>(accel, mag)
}

/// [`initial_attitude`] with the math backend `M`.
pub fn initial_attitude_with<F: Real, M: Math<F>>(
    accel: [F; 3],
    mag: Option<[F; 3]>,
) -> Result<Quaternion<F>, AttitudeError> {
    let up_b = direction::<F, M>(accel)?;
    match mag {
        None => Ok(tilt_only::<F, M>(up_b)),
        Some(m) => {
            let m_b = direction::<F, M>(m)?;
            let east_b = direction::<F, M>(vec3::cross(m_b, up_b))?;
            let north_b = vec3::cross(up_b, east_b);
            Dcm {
                rows: [east_b, north_b, up_b],
            }
            .with_math::<M>()
            .try_to_quaternion()
            .map(crate::UnitQuaternion::into_inner)
        }
    }
}

fn direction<F: Real, M: Math<F>>(v: [F; 3]) -> Result<[F; 3], AttitudeError> {
    if !vec3::is_finite(v) {
        return Err(AttitudeError::NonFinite);
    }
    vec3::unit::<F, M>(v).ok_or(AttitudeError::Zero)
}

/// The shortest-arc rotation taking the unit vector `up_b` (sensor frame) to (0, 0, 1).
fn tilt_only<F: Real, M: Math<F>>(up_b: [F; 3]) -> Quaternion<F> {
    // For unit vectors a, b, (1 + a·b, a × b) normalized is the rotation by the angle between
    // them about their common normal (the half-angle identity); here a × z = (a_y, −a_x, 0).
    let q = Quaternion::new(F::ONE + up_b[2], up_b[1], -up_b[0], F::ZERO);
    // Exactly upside down there is no unique shortest arc: turn 180° about the sensor x axis.
    q.with_math::<M>()
        .try_normalize()
        .map(crate::UnitQuaternion::into_inner)
        .unwrap_or(Quaternion::new(F::ZERO, F::ONE, F::ZERO, F::ZERO))
}
