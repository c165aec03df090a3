//! The magnetic field the sensor sees: Earth's field rotated into the sensor, plus an optional
//! interference vector fixed in the body that follows the motor current (throttle).

use crate::rng::Rng;
use crate::v3;

/// Earth's field strength, µT (mid-latitude Europe, as in the BROAD recordings: ~49 µT).
pub const EARTH_FIELD_UT: f64 = 49.0;
/// Inclination (dip) of Earth's field below the horizontal, rad (64°, Berlin).
pub const EARTH_DIP_RAD: f64 = 1.117_010_721_276_371;

/// Earth's field in ENU: due magnetic north (declination 0) and dipping down.
pub fn earth_enu_ut() -> [f64; 3] {
    let (s, c) = EARTH_DIP_RAD.sin_cos();
    [0.0, EARTH_FIELD_UT * c, -EARTH_FIELD_UT * s]
}

/// A field in the sensor frame proportional to the throttle: the motors' and power wires'
/// field grows with their current, which grows with thrust.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorInterference {
    /// The interference at hover throttle (thrust = m·g), sensor frame, µT.
    pub at_hover_sensor_ut: [f64; 3],
}

impl MotorInterference {
    /// A random direction with a strength uniform in `strength_ut` at hover. A compass on the
    /// arms or near the power leads sees 5–15 µT at hover (ArduPilot's compass-motor
    /// calibration reports such fractions, 10–30 % of Earth's field).
    pub fn random(rng: &mut Rng, strength_ut: (f64, f64)) -> Self {
        let dir = rng.unit_vector();
        MotorInterference {
            at_hover_sensor_ut: v3::scale(dir, rng.uniform(strength_ut.0, strength_ut.1)),
        }
    }

    /// The interference at `throttle` (thrust / (m·g)), sensor frame, µT.
    pub fn at(&self, throttle: f64) -> [f64; 3] {
        v3::scale(self.at_hover_sensor_ut, throttle)
    }
}
