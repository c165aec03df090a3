//! Relabelling an attitude between frame conventions: ENU/RFU (the textbook's), NWU/FLU
//! (ANO's, Fusion's) and NED/FRD (ArduPilot's, PX4's).
//!
//! Each map renames the axes of the navigation and the body frame alike, C' = S·C·Sᵀ, for a
//! rotation S; the quaternion becomes s ⊗ q ⊗ s*, which only permutes and negates components,
//! so these are exact.

use crate::quaternion::Quaternion;
use crate::real::Real;

impl<F: Real> Quaternion<F> {
    /// From east-north-up / right-forward-up to north-west-up / forward-left-up:
    /// x' = y, y' = −x, z' = z (S = Rz(−90°)). Same physical attitude, new labels.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // Textbook pitch (about the right wing) becomes ANO's pitch, with the opposite sign.
    /// let q = attitude::UnitQuaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], 0.3);
    /// let ano = q.enu_rfu_to_nwu_flu().to_ano_euler();
    /// assert!((ano.pitch_rad + 0.3).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline]
    pub fn enu_rfu_to_nwu_flu(&self) -> Self {
        Self::new(self.q0, self.q2, -self.q1, self.q3)
    }

    /// From north-west-up / forward-left-up back to east-north-up / right-forward-up:
    /// the inverse of [`Quaternion::enu_rfu_to_nwu_flu`].
    #[must_use]
    #[inline]
    pub fn nwu_flu_to_enu_rfu(&self) -> Self {
        Self::new(self.q0, -self.q2, self.q1, self.q3)
    }

    /// From north-west-up / forward-left-up to north-east-down / forward-right-down:
    /// x' = x, y' = −y, z' = −z (S = Rx(180°)). Its own inverse.
    #[must_use]
    #[inline]
    pub fn nwu_flu_to_ned_frd(&self) -> Self {
        Self::new(self.q0, self.q1, -self.q2, -self.q3)
    }

    /// From east-north-up / right-forward-up to north-east-down / forward-right-down:
    /// x' = y, y' = x, z' = −z. Its own inverse.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // Heading 30° (north by east) in ENU is yaw 30° in NED.
    /// use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
    /// let q = attitude::TextbookEuler::<f64>::from_degrees(HeadingDeg(30.0), PitchDeg(0.0), RollDeg(0.0))
    ///     .to_quaternion();
    /// assert!((q.enu_rfu_to_ned_frd().to_zyx_euler().yaw_deg() - 30.0).abs() < 1e-12);
    /// ```
    #[must_use]
    #[inline]
    pub fn enu_rfu_to_ned_frd(&self) -> Self {
        Self::new(self.q0, self.q2, self.q1, -self.q3)
    }
}
