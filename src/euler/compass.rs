//! Angles as a compass reads them, in [0°, 360°): the Z-Y-X yaw here, and the one conversion
//! that the textbook heading shares.

use super::zyx::ZyxEuler;
use crate::real::Real;

/// A degree value in (−180°, 180°] (a getter's range) moved into [0°, 360°); NaN stays NaN.
#[inline]
pub(crate) fn deg_0_360<F: Real>(deg: F) -> F {
    let full = F::FULL_TURN_DEG;
    let d = if deg < F::ZERO { deg + full } else { deg };
    // A tiny negative angle plus 360 can round up to 360 itself, which is 0 on a compass.
    if d >= full {
        F::ZERO
    } else {
        d
    }
}

impl<F: Real> ZyxEuler<F> {
    /// Yaw ψ in degrees as a compass reads it, in [0°, 360°) (with NED frames: clockwise from
    /// north). A yaw so slightly negative that 360° plus it rounds to 360° gives 0°.
    ///
    /// ```
    /// use attitude::euler::{PitchDeg, RollDeg, YawDeg};
    /// let e = attitude::ZyxEuler::<f64>::from_degrees(RollDeg(0.0), PitchDeg(0.0), YawDeg(-90.0));
    /// assert!((e.yaw_0_360_deg() - 270.0).abs() < 1e-12);
    /// ```
    #[must_use]
    #[inline]
    pub fn yaw_0_360_deg(&self) -> F {
        deg_0_360(self.yaw_deg())
    }
}
