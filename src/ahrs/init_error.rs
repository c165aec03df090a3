//! Why a filter could not start from a sample.

use core::fmt;

/// Why [`initialize`](crate::ahrs::AttitudeFilter::initialize) or
/// [`initial_attitude`](crate::ahrs::initial_attitude) refused a sample. The filter is then
/// left as it was.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum InitError {
    /// An accelerometer component is NaN or ±∞.
    NonFiniteAccel,
    /// The accelerometer is zero: no up direction.
    ZeroAccel,
    /// A magnetometer component is NaN or ±∞ (or its squared norm overflows).
    NonFiniteMag,
    /// The magnetometer is zero: no north direction.
    ZeroMag,
    /// The magnetometer is (within
    /// [`SampleGate::mag_min_horizontal`](crate::ahrs::SampleGate::mag_min_horizontal)) parallel to
    /// the accelerometer: the field has no horizontal part, so it gives no heading.
    MagParallelToGravity,
    /// The magnetometer's norm is above
    /// [`SampleGate::max_mag_ut`](crate::ahrs::SampleGate::max_mag_ut): garbage, not a field.
    MagOverRange,
}

impl fmt::Display for InitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            InitError::NonFiniteAccel => "accelerometer sample is NaN or infinite",
            InitError::ZeroAccel => "accelerometer sample is zero: no up direction",
            InitError::NonFiniteMag => "magnetometer sample is NaN or infinite",
            InitError::ZeroMag => "magnetometer sample is zero: no north direction",
            InitError::MagOverRange => "magnetometer norm above the largest believable field",
            InitError::MagParallelToGravity => {
                "magnetometer parallel to the accelerometer: the field has no horizontal part, no heading"
            }
        })
    }
}
