//! Order 3, aerospace Z-Y-X: yaw ψ, pitch θ, roll φ (ArduPilot, PX4, Fusion, scipy 'ZYX').

use super::half_angle::tait_bryan;
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// Roll, pitch and yaw of C_b^n = Rz(ψ)·Ry(θ)·Rx(φ), in radians.
///
/// Yaw about the navigation z axis, then pitch about the new y, then roll about the newest x:
/// with NED/FRD frames (ArduPilot, PX4) yaw is clockwise from north and pitch nose up; with
/// NWU/FLU or ENU frames (Fusion, ANO's roll and pitch) yaw is counter-clockwise and pitch
/// nose down. Ranges: θ ∈ [−π/2, π/2], φ and ψ ∈ (−π, π]. scipy: `as_euler('ZYX')` = [ψ, θ, φ].
///
/// ```
/// use attitude::ZyxEuler;
/// let e = ZyxEuler::<f64>::from_degrees(10.0, -20.0, 135.0);
/// let back = e.to_quaternion().to_zyx_euler();
/// assert!((back.roll_deg() - 10.0).abs() < 1e-12);
/// assert!((back.pitch_deg() + 20.0).abs() < 1e-12);
/// assert!((back.yaw_deg() - 135.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZyxEuler<F: Real = f32> {
    /// Roll φ about the body x axis, radians, in (−π, π].
    pub roll_rad: F,
    /// Pitch θ about the intermediate y axis, radians, in [−π/2, π/2].
    pub pitch_rad: F,
    /// Yaw ψ about the navigation z axis, radians, in (−π, π].
    pub yaw_rad: F,
}

impl<F: Real> ZyxEuler<F> {
    /// Builds the angles from degrees.
    pub fn from_degrees(roll_deg: F, pitch_deg: F, yaw_deg: F) -> Self {
        Self {
            roll_rad: roll_deg * F::RAD_PER_DEG,
            pitch_rad: pitch_deg * F::RAD_PER_DEG,
            yaw_rad: yaw_deg * F::RAD_PER_DEG,
        }
    }

    /// Roll φ in degrees.
    pub fn roll_deg(&self) -> F {
        self.roll_rad * F::DEG_PER_RAD
    }

    /// Pitch θ in degrees.
    pub fn pitch_deg(&self) -> F {
        self.pitch_rad * F::DEG_PER_RAD
    }

    /// Yaw ψ in degrees.
    pub fn yaw_deg(&self) -> F {
        self.yaw_rad * F::DEG_PER_RAD
    }

    /// [`ZyxEuler::try_to_quaternion`] with the math backend `M`.
    pub fn try_to_quaternion_with<M: Math<F>>(&self) -> Result<Quaternion<F>, AttitudeError> {
        if !(self.roll_rad.is_finite() && self.pitch_rad.is_finite() && self.yaw_rad.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        // qz(ψ) ⊗ qy(θ) ⊗ qx(φ), multiplied out.
        let (sr, cr) = M::sin_cos(self.roll_rad * F::HALF);
        let (sp, cp) = M::sin_cos(self.pitch_rad * F::HALF);
        let (sy, cy) = M::sin_cos(self.yaw_rad * F::HALF);
        Ok(Quaternion::new(
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ))
    }
}

quaternion_conversions!(ZyxEuler);

impl<F: Real> Quaternion<F> {
    /// Roll, pitch and yaw in the aerospace Z-Y-X order ([`ZyxEuler`]).
    ///
    /// Accurate through ±90° pitch; see the [module notes](crate::euler) for the gimbal-lock and
    /// bad-input policies.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // PX4 issue #19933: plain asin gives NaN pitch for this rounded quaternion.
    /// let q = Quaternion::new(0.405580f32, -0.579228, -0.405580, -0.579228);
    /// let e = q.to_zyx_euler();
    /// assert!((e.pitch_deg() + 90.0).abs() < 1e-3);
    /// assert!(e.roll_rad.is_finite() && e.yaw_rad.is_finite());
    /// ```
    pub fn to_zyx_euler(&self) -> ZyxEuler<F> {
        self.to_zyx_euler_with::<F::DefaultMath>()
    }

    /// [`Quaternion::to_zyx_euler`] with the math backend `M`.
    #[inline]
    pub fn to_zyx_euler_with<M: Math<F>>(&self) -> ZyxEuler<F> {
        // Extrinsic X-Y-Z in Bernardes & Viollet's notation (i = x, j = y, k = z, sign +1).
        tait_bryan::<F, M, _, _, _>(
            self,
            |q| [q.q0 - q.q2, q.q1 + q.q3, q.q2 + q.q0, q.q3 - q.q1],
            |yaw_rad, pitch_rad, roll_rad| ZyxEuler {
                roll_rad,
                pitch_rad,
                yaw_rad,
            },
        )
    }
}
