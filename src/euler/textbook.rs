//! Order 1, the textbook's: heading Ψ, pitch θ, roll γ in ENU / right-forward-up (秦永元 §9.2.2).

use super::half_angle::tait_bryan;
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// Heading, pitch and roll of 秦永元《惯性导航》eq. 9.2.41, in radians.
///
/// Navigation frame east-north-up; body frame right-forward-up (x right wing, y nose, z up).
/// C_b^n = Rz(−Ψ)·Rx(θ)·Ry(γ): heading about z (positive north-by-east, clockwise seen from
/// above), then pitch about the new x (nose up positive), then roll about the newest y.
/// Ranges: θ ∈ [−π/2, π/2], Ψ and γ ∈ (−π, π]. scipy: `as_euler('ZXY')` = [−Ψ, θ, γ].
///
/// ```
/// use attitude::{Quaternion, TextbookEuler};
/// let e = TextbookEuler::<f32>::from_degrees(30.0, 10.0, -5.0);
/// let back = e.to_quaternion().to_textbook_euler();
/// assert!((back.heading_deg() - 30.0).abs() < 1e-4);
/// assert!((back.pitch_deg() - 10.0).abs() < 1e-4);
/// assert!((back.roll_deg() + 5.0).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TextbookEuler<F: Real = f32> {
    /// Heading Ψ, radians, north-by-east positive, in (−π, π].
    pub heading_rad: F,
    /// Pitch θ about the body x (right-wing) axis, radians, nose up positive, in [−π/2, π/2].
    pub pitch_rad: F,
    /// Roll γ about the body y (nose) axis, radians, in (−π, π].
    pub roll_rad: F,
}

impl<F: Real> TextbookEuler<F> {
    /// Builds the angles from degrees.
    pub fn from_degrees(heading_deg: F, pitch_deg: F, roll_deg: F) -> Self {
        Self {
            heading_rad: heading_deg * F::RAD_PER_DEG,
            pitch_rad: pitch_deg * F::RAD_PER_DEG,
            roll_rad: roll_deg * F::RAD_PER_DEG,
        }
    }

    /// Heading Ψ in degrees, (−180°, 180°].
    pub fn heading_deg(&self) -> F {
        self.heading_rad * F::DEG_PER_RAD
    }

    /// Heading Ψ in degrees as a compass reads it, in [0°, 360°).
    ///
    /// ```
    /// let e = attitude::TextbookEuler::<f64>::from_degrees(-90.0, 0.0, 0.0);
    /// assert!((e.heading_0_360_deg() - 270.0).abs() < 1e-12);
    /// ```
    pub fn heading_0_360_deg(&self) -> F {
        let full = F::from_f64(360.0);
        let h = self.heading_deg();
        let h = if h < F::ZERO { h + full } else { h };
        // A tiny negative heading plus 360 can round up to 360 itself.
        if h >= full {
            F::ZERO
        } else {
            h
        }
    }

    /// Pitch θ in degrees.
    pub fn pitch_deg(&self) -> F {
        self.pitch_rad * F::DEG_PER_RAD
    }

    /// Roll γ in degrees.
    pub fn roll_deg(&self) -> F {
        self.roll_rad * F::DEG_PER_RAD
    }

    /// [`TextbookEuler::try_to_quaternion`] with the math backend `M`.
    pub fn try_to_quaternion_with<M: Math<F>>(&self) -> Result<Quaternion<F>, AttitudeError> {
        if !(self.heading_rad.is_finite()
            && self.pitch_rad.is_finite()
            && self.roll_rad.is_finite())
        {
            return Err(AttitudeError::NonFinite);
        }
        // qz(−Ψ) ⊗ qx(θ) ⊗ qy(γ), multiplied out.
        let (sz, cz) = M::sin_cos(-self.heading_rad * F::HALF);
        let (sx, cx) = M::sin_cos(self.pitch_rad * F::HALF);
        let (sy, cy) = M::sin_cos(self.roll_rad * F::HALF);
        Ok(Quaternion::new(
            cz * cx * cy - sz * sx * sy,
            cz * sx * cy - sz * cx * sy,
            cz * cx * sy + sz * sx * cy,
            sz * cx * cy + cz * sx * sy,
        ))
    }
}

quaternion_conversions!(TextbookEuler);

impl<F: Real> Quaternion<F> {
    /// Heading, pitch and roll in the textbook's order and frames ([`TextbookEuler`]).
    ///
    /// Accurate through ±90° pitch; see the [module notes](crate::euler) for the gimbal-lock and
    /// bad-input policies.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // Nose up 90°: a rotation about the body x (right-wing) axis.
    /// let q = Quaternion::<f32>::from_axis_angle([1.0, 0.0, 0.0], core::f32::consts::FRAC_PI_2);
    /// let e = q.to_textbook_euler();
    /// assert!((e.pitch_deg() - 90.0).abs() < 1e-5);
    /// assert_eq!((e.heading_rad, e.roll_rad), (0.0, 0.0));
    /// ```
    pub fn to_textbook_euler(&self) -> TextbookEuler<F> {
        self.to_textbook_euler_with::<F::DefaultMath>()
    }

    /// [`Quaternion::to_textbook_euler`] with the math backend `M`.
    #[inline]
    pub fn to_textbook_euler_with<M: Math<F>>(&self) -> TextbookEuler<F> {
        // Extrinsic Y-X-Z in Bernardes & Viollet's notation (i = y, j = x, k = z, sign −1).
        tait_bryan::<F, M, _, _, _>(
            self,
            |q| [q.q0 - q.q1, q.q2 - q.q3, q.q1 + q.q0, -q.q3 - q.q2],
            |heading_rad, pitch_rad, roll_rad| TextbookEuler {
                heading_rad,
                pitch_rad,
                roll_rad,
            },
        )
    }
}
