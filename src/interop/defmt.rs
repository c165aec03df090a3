//! `defmt::Format` impls, for logging attitudes from firmware.

use defmt::{Format, Formatter};

use crate::dcm::Dcm;
use crate::error::AttitudeError;
use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real + Format> Format for Quaternion<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "Quaternion({}, {}, {}, {})",
            self.q0,
            self.q1,
            self.q2,
            self.q3
        );
    }
}

impl<F: Real + Format> Format for UnitQuaternion<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "UnitQuaternion({}, {}, {}, {})",
            self.q0,
            self.q1,
            self.q2,
            self.q3
        );
    }
}

impl Format for AttitudeError {
    fn format(&self, f: Formatter<'_>) {
        // Through its `Display`, so the words are written once.
        defmt::write!(f, "{}", defmt::Display2Format(self));
    }
}

impl<F: Real + Format> Format for Dcm<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "Dcm({}, {}, {})",
            self.rows[0],
            self.rows[1],
            self.rows[2]
        );
    }
}

impl<F: Real + Format> Format for TextbookEuler<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "TextbookEuler {{ heading_rad: {}, pitch_rad: {}, roll_rad: {} }}",
            self.heading_rad,
            self.pitch_rad,
            self.roll_rad
        );
    }
}

impl<F: Real + Format> Format for ZyxEuler<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "ZyxEuler {{ roll_rad: {}, pitch_rad: {}, yaw_rad: {} }}",
            self.roll_rad,
            self.pitch_rad,
            self.yaw_rad
        );
    }
}

impl<F: Real + Format> Format for AnoEuler<F> {
    fn format(&self, f: Formatter<'_>) {
        defmt::write!(
            f,
            "AnoEuler {{ roll_rad: {}, pitch_rad: {}, yaw_rad: {} }}",
            self.roll_rad,
            self.pitch_rad,
            self.yaw_rad
        );
    }
}
