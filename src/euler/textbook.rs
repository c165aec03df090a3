//! Order 1, the textbook's: heading Ψ, pitch θ, roll γ in ENU / right-forward-up (秦永元 §9.2.2).

use super::degrees::{half_open_deg, pitch_deg, HeadingDeg, PitchDeg, RollDeg};
use super::half_angle::tait_bryan;
use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::{unit_from_sin_cos, UnitQuaternion};

/// Heading, pitch and roll of 秦永元《惯性导航》eq. 9.2.41, in radians.
///
/// Navigation frame east-north-up; body frame right-forward-up (x right wing, y nose, z up).
/// C_b^n = Rz(−Ψ)·Rx(θ)·Ry(γ): heading about z (positive north-by-east, clockwise seen from
/// above), then pitch about the new x (nose up positive), then roll about the newest y.
/// Ranges: θ ∈ [−π/2, π/2], Ψ and γ ∈ (−π, π]. scipy: `as_euler('ZXY')` = [−Ψ, θ, γ].
///
/// ```
/// use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
/// use attitude::TextbookEuler;
/// let e = TextbookEuler::<f32>::from_degrees(HeadingDeg(30.0), PitchDeg(10.0), RollDeg(-5.0));
/// let back = e.to_quaternion().to_textbook_euler();
/// assert!((back.heading_deg() - 30.0).abs() < 1e-4);
/// assert!((back.pitch_deg() - 10.0).abs() < 1e-4);
/// assert!((back.roll_deg() + 5.0).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct TextbookEuler<F: Real = f32> {
    /// Heading Ψ, radians, north-by-east positive, in (−π, π].
    pub heading_rad: F,
    /// Pitch θ about the body x (right-wing) axis, radians, nose up positive, in [−π/2, π/2].
    pub pitch_rad: F,
    /// Roll γ about the body y (nose) axis, radians, in (−π, π].
    pub roll_rad: F,
}

impl<F: Real> TextbookEuler<F> {
    /// Builds the angles from degrees, each named by its type.
    #[must_use]
    pub fn from_degrees(heading: HeadingDeg<F>, pitch: PitchDeg<F>, roll: RollDeg<F>) -> Self {
        Self {
            heading_rad: heading.to_rad(),
            pitch_rad: pitch.to_rad(),
            roll_rad: roll.to_rad(),
        }
    }

    /// Heading Ψ in degrees, (−180°, 180°].
    #[must_use]
    pub fn heading_deg(&self) -> F {
        half_open_deg(self.heading_rad)
    }

    /// Heading Ψ in degrees as a compass reads it, in [0°, 360°).
    ///
    /// ```
    /// use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
    /// let e = attitude::TextbookEuler::<f64>::from_degrees(HeadingDeg(-90.0), PitchDeg(0.0), RollDeg(0.0));
    /// assert!((e.heading_0_360_deg() - 270.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn heading_0_360_deg(&self) -> F {
        super::compass::deg_0_360(self.heading_deg())
    }

    /// Pitch θ in degrees, [−90°, 90°].
    #[must_use]
    pub fn pitch_deg(&self) -> F {
        pitch_deg(self.pitch_rad)
    }

    /// Roll γ in degrees, (−180°, 180°].
    #[must_use]
    pub fn roll_deg(&self) -> F {
        half_open_deg(self.roll_rad)
    }
}

impl<F: Real, M: Math<F>> WithMath<TextbookEuler<F>, M> {
    /// As [`TextbookEuler::try_to_quaternion`], with the backend `M`.
    #[inline(always)]
    pub fn try_to_quaternion(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        textbook_to_quaternion::<F, M>(self.get())
    }
}

fn textbook_to_quaternion<F: Real, M: Math<F>>(
    e: &TextbookEuler<F>,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    if !super::all_finite(e.heading_rad, e.pitch_rad, e.roll_rad) {
        return Err(AttitudeError::NonFinite);
    }
    // qz(−Ψ) ⊗ qx(θ) ⊗ qy(γ), multiplied out.
    let (sz, cz) = M::sin_cos(-e.heading_rad * F::HALF);
    let (sx, cx) = M::sin_cos(e.pitch_rad * F::HALF);
    let (sy, cy) = M::sin_cos(e.roll_rad * F::HALF);
    Ok(unit_from_sin_cos::<F, M>(Quaternion::new(
        cz * cx * cy - sz * sx * sy,
        cz * sx * cy - sz * cx * sy,
        cz * cx * sy + sz * sx * cy,
        sz * cx * cy + cz * sx * sy,
    )))
}

quaternion_conversions!(TextbookEuler);

euler_extraction! {
    /// Heading, pitch and roll in the textbook's order and frames ([`TextbookEuler`]).
    ///
    /// Accurate through ±90° pitch; see the [module notes](crate::euler) for the gimbal-lock and
    /// bad-input policies.
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// // Nose up 90°: a rotation about the body x (right-wing) axis.
    /// let q = UnitQuaternion::<f32>::from_axis_angle([1.0, 0.0, 0.0], core::f32::consts::FRAC_PI_2);
    /// let e = q.into_inner().to_textbook_euler();
    /// assert!((e.pitch_deg() - 90.0).abs() < 1e-5);
    /// assert_eq!((e.heading_rad, e.roll_rad), (0.0, 0.0));
    /// ```
    to_textbook_euler -> TextbookEuler, super::as_is, textbook_angles
}

/// The textbook angles of any q: the kernel validates, and rescales or rejects, itself.
#[inline(always)]
fn textbook_angles<F: Real, M: Math<F>>(q: &Quaternion<F>) -> TextbookEuler<F> {
    // Extrinsic Y-X-Z in Bernardes & Viollet's notation (i = y, j = x, k = z, sign −1).
    tait_bryan::<F, M, _, _, _>(
        q,
        |q| [q.q0 - q.q1, q.q2 - q.q3, q.q1 + q.q0, -q.q3 - q.q2],
        |heading_rad, pitch_rad, roll_rad| TextbookEuler {
            heading_rad,
            pitch_rad,
            roll_rad,
        },
    )
}
