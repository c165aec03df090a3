//! The one error type: why a quaternion or matrix cannot stand for a rotation.

use core::fmt;

/// Why an input cannot be turned into a rotation.
///
/// Returned by the checked APIs ([`Quaternion::try_normalize`](crate::Quaternion::try_normalize),
/// [`Quaternion::check`](crate::Quaternion::check),
/// [`Dcm::try_to_quaternion`](crate::Dcm::try_to_quaternion)). The infallible twins document
/// the fallback they return instead; none of them panics or returns NaN.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum AttitudeError {
    /// Every component is zero (or so small that it is zero after rescaling): no direction.
    Zero,
    /// A component is NaN or ±∞.
    NonFinite,
    /// A matrix further than [`Dcm::ROTATION_TOLERANCE`](crate::Dcm::ROTATION_TOLERANCE) from a
    /// rotation: not orthonormal, or a reflection (determinant −1).
    NotRotation,
    /// A value outside its physical range (a magnetic reference above the gate's largest
    /// believable field, for example).
    OutOfRange,
}

impl fmt::Display for AttitudeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            AttitudeError::Zero => "zero quaternion: no rotation",
            AttitudeError::NonFinite => "NaN or infinite component",
            AttitudeError::NotRotation => {
                "matrix is not a rotation (not orthonormal, or det != +1)"
            }
            AttitudeError::OutOfRange => "value outside its physical range",
        })
    }
}
