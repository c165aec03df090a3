//! `serde` impls: each type as a struct with the Rust type's name and field names, so that a
//! self-describing format (JSON, YAML) reads `{"q0": 1.0, "q1": 0.0, ...}`.
//!
//! The impls go through private mirror structs, so the public types carry no serde attributes.
//! A [`UnitQuaternion`] is written as its four components, like a [`Quaternion`]. Read back, a
//! quaternion with ||q|² − 1| ≤ 1e-6 (every value the crate builds) is taken as it is, so a save
//! and load — or a hundred — keeps its bits; any other finite nonzero quaternion is normalized
//! ([`Quaternion::try_normalize`]: another writer's rounding, a scaled value), while the zero
//! quaternion and NaN or infinite components are a deserialization error.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::ahrs::DecoupledState;
use crate::calibration::{AccelCalibration, MagCalibration};
use crate::dcm::Dcm;
use crate::error::AttitudeError;
use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

/// Serialize and Deserialize for a type whose public fields are all scalars, through a mirror
/// struct with the same fields.
macro_rules! through_fields {
    ($ty:ident, $name:literal, $mirror:ident { $($field:ident),+ }) => {
        #[derive(Serialize, Deserialize)]
        #[serde(rename = $name)]
        struct $mirror<F> {
            $($field: F),+
        }

        impl<F: Real + Serialize> Serialize for $ty<F> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                $mirror { $($field: self.$field),+ }.serialize(serializer)
            }
        }

        impl<'de, F: Real + Deserialize<'de>> Deserialize<'de> for $ty<F> {
            fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                let m = $mirror::<F>::deserialize(deserializer)?;
                Ok($ty { $($field: m.$field),+ })
            }
        }
    };
}

through_fields!(
    Quaternion,
    "Quaternion",
    QuaternionFields { q0, q1, q2, q3 }
);
through_fields!(
    TextbookEuler,
    "TextbookEuler",
    TextbookEulerFields {
        heading_rad,
        pitch_rad,
        roll_rad
    }
);
through_fields!(
    ZyxEuler,
    "ZyxEuler",
    ZyxEulerFields {
        roll_rad,
        pitch_rad,
        yaw_rad
    }
);
through_fields!(
    AnoEuler,
    "AnoEuler",
    AnoEulerFields {
        roll_rad,
        pitch_rad,
        yaw_rad
    }
);

#[derive(Serialize, Deserialize)]
#[serde(rename = "Dcm")]
struct DcmFields<F> {
    rows: [[F; 3]; 3],
}

impl<F: Real + Serialize> Serialize for Dcm<F> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        DcmFields { rows: self.rows }.serialize(serializer)
    }
}

impl<'de, F: Real + Deserialize<'de>> Deserialize<'de> for Dcm<F> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Ok(Dcm::from_rows(
            DcmFields::<F>::deserialize(deserializer)?.rows,
        ))
    }
}

impl<F: Real + Serialize> Serialize for UnitQuaternion<F> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.into_inner().serialize(serializer)
    }
}

impl<'de, F: Real + Deserialize<'de>> Deserialize<'de> for UnitQuaternion<F> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        from_stored(Quaternion::<F>::deserialize(deserializer)?).map_err(serde::de::Error::custom)
    }
}

/// A stored unit quaternion read back: as it is when ||q|² − 1| ≤ 1e-6 (every value the crate
/// builds, so a save and load keeps its bits), normalized otherwise (another writer's
/// rounding); `Err` for zero or NaN/±∞ components, as [`Quaternion::try_normalize`].
fn from_stored<F: Real>(q: Quaternion<F>) -> Result<UnitQuaternion<F>, AttitudeError> {
    let q = q.check()?;
    if (q.norm_squared() - F::ONE).abs() <= F::STORED_UNIT_NORM_SQUARED_TOLERANCE {
        Ok(UnitQuaternion::new_unchecked(q))
    } else {
        q.try_normalize()
    }
}

/// Serialize and Deserialize through a mirror struct of the same fields (vectors and matrices
/// as nested arrays): the calibrations kept in flash or a file.
macro_rules! through_mirror {
    ($ty:ident, $name:literal, $mirror:ident { $($field:ident: $t:ty),+ }) => {
        #[derive(Serialize, Deserialize)]
        #[serde(rename = $name)]
        struct $mirror<F> {
            $($field: $t),+
        }

        impl<F: Real + Serialize> Serialize for $ty<F> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                $mirror { $($field: self.$field),+ }.serialize(serializer)
            }
        }

        impl<'de, F: Real + Deserialize<'de>> Deserialize<'de> for $ty<F> {
            fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                let m = $mirror::<F>::deserialize(deserializer)?;
                Ok($ty { $($field: m.$field),+ })
            }
        }
    };
}

through_mirror!(
    MagCalibration,
    "MagCalibration",
    MagCalibrationFields {
        offset_ut: [F; 3],
        matrix: [[F; 3]; 3],
        field_ut: F,
        residual_pct: F,
        coverage_pct: F,
        condition: F
    }
);
through_mirror!(
    AccelCalibration,
    "AccelCalibration",
    AccelCalibrationFields {
        offset_m_s2: [F; 3],
        matrix: [[F; 3]; 3],
        residual_m_s2: F
    }
);
through_mirror!(
    DecoupledState,
    "DecoupledState",
    DecoupledStateFields {
        format: F,
        gyro_frame: [F; 4],
        inclination: [F; 3],
        heading_half: [F; 2],
        estimate: [F; 4],
        acc_lp_m_s2: [[F; 3]; 2],
        mag_mean_nav: [F; 3],
        gyro_bias_rad_s: [F; 3],
        rest_lp: [[F; 3]; 2],
        mag_offset: [F; 3],
        mag_offset_fit: [F; 6],
        mag_fields: [[F; 4]; 4],
        timers_s: [[F; 2]; 9],
        samples: [F; 2],
        flags: [F; 5],
        motion_bias: [F; 23],
        acc_trust: [F; 11]
    }
);
