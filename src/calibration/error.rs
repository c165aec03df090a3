//! Why a calibration was refused: one named reason for each way a recording cannot give a
//! calibration, so no bad calibration is ever returned silently.

use core::fmt;

use crate::ahrs::ConfigError;
use crate::real::Real;

/// One of the six still poses of an accelerometer calibration: the sensor axis that points up
/// (reads +g).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pose {
    /// Sensor +x up.
    XUp,
    /// Sensor −x up.
    XDown,
    /// Sensor +y up.
    YUp,
    /// Sensor −y up.
    YDown,
    /// Sensor +z up (lying flat).
    ZUp,
    /// Sensor −z up (upside down).
    ZDown,
}

impl Pose {
    /// The six poses, in the order of their index.
    pub const ALL: [Pose; 6] = [
        Pose::XUp,
        Pose::XDown,
        Pose::YUp,
        Pose::YDown,
        Pose::ZUp,
        Pose::ZDown,
    ];

    /// 0..6, the position in [`Pose::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The sensor axis (0 = x, 1 = y, 2 = z) that points up.
    pub fn axis(self) -> usize {
        self.index() / 2
    }

    /// +1 when the axis points up, −1 when it points down.
    pub fn sign(self) -> i8 {
        if self.index() % 2 == 0 {
            1
        } else {
            -1
        }
    }

    fn name(self) -> &'static str {
        ["+x up", "-x up", "+y up", "-y up", "+z up", "-z up"][self.index()]
    }
}

/// Why a recording gave no calibration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CalibrationError<F: Real> {
    /// A configuration field that cannot work (NaN, negative or zero where a positive value is
    /// needed).
    Config(ConfigError),
    /// The readings hardly changed: fewer distinct readings were stored than the fit needs
    /// (the vehicle was not turned).
    AtRest {
        /// Readings stored, each at least the minimum separation from the others.
        distinct_samples: u32,
    },
    /// The readings cover too little of the sphere of directions (rotation about one axis, or
    /// too few orientations) to pin the offset and the soft-iron matrix.
    TooLittleRotation {
        /// Sphere sections covered, percent of 80.
        coverage_pct: F,
    },
    /// The readings cover the sphere but do not determine all nine parameters apart.
    IllConditioned {
        /// λmax/λmin of the fit's normal matrix scaled to unit diagonal.
        condition: F,
    },
    /// More than 1 in 100 of the readings offered were NaN or infinite: a sensor or bus fault.
    NonFiniteSamples {
        /// Readings refused as non-finite.
        count: u32,
    },
    /// More than 1 in 100 of the readings offered were at the sensor's range: the field there
    /// is not measured, and the fit would rest on the directions that did not clip.
    SaturatedSamples {
        /// Readings refused as saturated.
        count: u32,
    },
    /// The readings lie too far from any ellipsoid: the field changed during the recording
    /// (a magnet or a motor current came and went, steel nearby) or the sensor is noisy.
    ResidualTooLarge {
        /// RMS of the field-strength residual, percent of the field.
        residual_pct: F,
    },
    /// The offset is larger than any hard iron that leaves the sensor in range.
    OffsetNotPhysical {
        /// |b| in units of the measured field strength.
        offset_over_field: F,
    },
    /// The soft-iron matrix is not positive definite, or scales one axis far more than
    /// another.
    ScaleNotPhysical {
        /// Largest over smallest eigenvalue of the matrix (infinite for an eigenvalue ≤ 0).
        axis_ratio: F,
    },
    /// The fit did not reach a finite minimum.
    NoConvergence,
    /// A stored value read back (e.g. from flash) is NaN, infinite, or beyond its limit.
    InvalidStoredValue,
    /// An accelerometer pose was never held still.
    MissingPose(Pose),
    /// Two still periods were in the same pose, and the later one disagrees with the first by
    /// more than the noise (the sensor was held at a different tilt).
    RepeatedPose(Pose),
}

impl<F: Real> fmt::Display for CalibrationError<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CalibrationError::Config(e) => write!(f, "config: {e}"),
            CalibrationError::AtRest { distinct_samples } => write!(
                f,
                "at_rest: only {distinct_samples} distinct readings, turn the vehicle"
            ),
            CalibrationError::TooLittleRotation { coverage_pct } => write!(
                f,
                "too_little_rotation: {coverage_pct:.1} % of the sphere covered, turn about every axis"
            ),
            CalibrationError::IllConditioned { condition } => {
                write!(f, "ill_conditioned: condition {condition:.0}")
            }
            CalibrationError::NonFiniteSamples { count } => {
                write!(f, "non_finite_samples: {count} NaN or infinite readings")
            }
            CalibrationError::SaturatedSamples { count } => {
                write!(f, "saturated_samples: {count} readings at the sensor's range")
            }
            CalibrationError::ResidualTooLarge { residual_pct } => write!(
                f,
                "residual_too_large: {residual_pct:.2} % of the field, the field changed during the recording"
            ),
            CalibrationError::OffsetNotPhysical { offset_over_field } => write!(
                f,
                "offset_not_physical: offset {offset_over_field:.2} times the field"
            ),
            CalibrationError::ScaleNotPhysical { axis_ratio } => {
                write!(f, "scale_not_physical: axis ratio {axis_ratio:.3}")
            }
            CalibrationError::NoConvergence => f.write_str("no_convergence"),
            CalibrationError::InvalidStoredValue => {
                f.write_str("invalid_stored_value: NaN, infinite or beyond its limit")
            }
            CalibrationError::MissingPose(p) => {
                write!(f, "missing_pose: no still period with {}", p.name())
            }
            CalibrationError::RepeatedPose(p) => write!(
                f,
                "repeated_pose: two still periods with {} that disagree",
                p.name()
            ),
        }
    }
}

impl<F: Real> From<ConfigError> for CalibrationError<F> {
    fn from(e: ConfigError) -> Self {
        CalibrationError::Config(e)
    }
}
