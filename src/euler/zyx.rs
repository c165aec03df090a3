//! Order 3, aerospace Z-Y-X: yaw ψ, pitch θ, roll φ (ArduPilot, PX4, Fusion, scipy 'ZYX').

use super::degrees::{half_open_deg, pitch_deg, PitchDeg, RollDeg, YawDeg};
use super::half_angle::tait_bryan;
use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::{unit_from_sin_cos, UnitQuaternion};

/// Roll, pitch and yaw of C_b^n = Rz(ψ)·Ry(θ)·Rx(φ), in radians.
///
/// Yaw about the navigation z axis, then pitch about the new y, then roll about the newest x:
/// with NED/FRD frames (ArduPilot, PX4) yaw is clockwise from north and pitch nose up; with
/// NWU/FLU or ENU frames (Fusion, ANO's roll and pitch) yaw is counter-clockwise and pitch
/// nose down. Ranges: θ ∈ [−π/2, π/2], φ and ψ ∈ (−π, π]. scipy: `as_euler('ZYX')` = [ψ, θ, φ].
///
/// ```
/// use attitude::euler::{PitchDeg, RollDeg, YawDeg};
/// use attitude::ZyxEuler;
/// let e = ZyxEuler::<f64>::from_degrees(RollDeg(10.0), PitchDeg(-20.0), YawDeg(135.0));
/// let back = e.to_quaternion().to_zyx_euler();
/// assert!((back.roll_deg() - 10.0).abs() < 1e-12);
/// assert!((back.pitch_deg() + 20.0).abs() < 1e-12);
/// assert!((back.yaw_deg() - 135.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct ZyxEuler<F: Real = f32> {
    /// Roll φ about the body x axis, radians, in (−π, π].
    pub roll_rad: F,
    /// Pitch θ about the intermediate y axis, radians, in [−π/2, π/2].
    pub pitch_rad: F,
    /// Yaw ψ about the navigation z axis, radians, in (−π, π].
    pub yaw_rad: F,
}

impl<F: Real> ZyxEuler<F> {
    /// Builds the angles from degrees, each named by its type.
    #[must_use]
    pub fn from_degrees(roll: RollDeg<F>, pitch: PitchDeg<F>, yaw: YawDeg<F>) -> Self {
        Self {
            roll_rad: roll.to_rad(),
            pitch_rad: pitch.to_rad(),
            yaw_rad: yaw.to_rad(),
        }
    }

    /// Roll φ in degrees, (−180°, 180°].
    #[must_use]
    pub fn roll_deg(&self) -> F {
        half_open_deg(self.roll_rad)
    }

    /// Pitch θ in degrees, [−90°, 90°].
    #[must_use]
    pub fn pitch_deg(&self) -> F {
        pitch_deg(self.pitch_rad)
    }

    /// Yaw ψ in degrees, (−180°, 180°].
    #[must_use]
    pub fn yaw_deg(&self) -> F {
        half_open_deg(self.yaw_rad)
    }
}

impl<F: Real, M: Math<F>> WithMath<ZyxEuler<F>, M> {
    /// As [`ZyxEuler::try_to_quaternion`], with the backend `M`.
    #[inline(always)]
    pub fn try_to_quaternion(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        zyx_to_quaternion::<F, M>(self.get())
    }
}

fn zyx_to_quaternion<F: Real, M: Math<F>>(
    e: &ZyxEuler<F>,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    if !super::all_finite(e.roll_rad, e.pitch_rad, e.yaw_rad) {
        return Err(AttitudeError::NonFinite);
    }
    // qz(ψ) ⊗ qy(θ) ⊗ qx(φ), multiplied out.
    let (sr, cr) = M::sin_cos(e.roll_rad * F::HALF);
    let (sp, cp) = M::sin_cos(e.pitch_rad * F::HALF);
    let (sy, cy) = M::sin_cos(e.yaw_rad * F::HALF);
    Ok(unit_from_sin_cos::<F, M>(Quaternion::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )))
}

quaternion_conversions!(ZyxEuler);

euler_extraction! {
    /// Roll, pitch and yaw in the aerospace Z-Y-X order ([`ZyxEuler`]).
    ///
    /// Accurate through ±90° pitch; see the [module notes](crate::euler) for the gimbal-lock and
    /// bad-input policies.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // github.com/PX4/PX4-Autopilot/issues/19933: plain asin gives NaN pitch for this rounded quaternion.
    /// let q = Quaternion::new(0.405580f32, -0.579228, -0.405580, -0.579228);
    /// let e = q.to_zyx_euler();
    /// assert!((e.pitch_deg() + 90.0).abs() < 1e-3);
    /// assert!(e.roll_rad.is_finite() && e.yaw_rad.is_finite());
    /// ```
    to_zyx_euler -> ZyxEuler, super::as_is, zyx_angles
}

/// The Z-Y-X angles of any q: the kernel validates, and rescales or rejects, itself.
#[inline(always)]
fn zyx_angles<F: Real, M: Math<F>>(q: &Quaternion<F>) -> ZyxEuler<F> {
    // Extrinsic X-Y-Z in Bernardes & Viollet's notation (i = x, j = y, k = z, sign +1).
    tait_bryan::<F, M, _, _, _>(
        q,
        |q| [q.q0 - q.q2, q.q1 + q.q3, q.q2 + q.q0, q.q3 - q.q1],
        |yaw_rad, pitch_rad, roll_rad| ZyxEuler {
            roll_rad,
            pitch_rad,
            yaw_rad,
        },
    )
}
