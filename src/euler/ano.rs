//! Order 2, the 匿名 (ANO) flight controller's `to_euler`, formula for formula.

use super::degrees::{closed_deg, pitch_deg, PitchDeg, RollDeg, YawDeg};
use super::safe_asin::safe_asin_domain;
use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::ZyxEuler;

/// Roll, pitch and yaw as ANO's `Quaternion::to_euler` computes them, in radians.
///
/// ANO's body frame is forward-left-up (x nose, y left, z up) and its navigation frame has z up.
/// With ANO's q1..q4 written q0..q3:
///
/// - roll  = atan2(2(q0q1 + q2q3), 1 − 2(q1² + q2²)), the Z-Y-X roll (atan2(T32, T33));
/// - pitch = safe_asin(2(q0q2 − q1q3)), the Z-Y-X pitch (asin(−T31));
/// - yaw   = atan2(2(q1q2 − q0q3), 2(q0² + q1²) − 1) = atan2(T12, T11).
///
/// The yaw reads T12 where Z-Y-X reads T21: it is exactly the Z-Y-X yaw of the conjugate
/// quaternion (of C_n^b), equal to −ψ only when level, and off by up to 1.7° at 10° of tilt,
/// 16° at 30°. So the three angles are not one rotation sequence: no product of three axis
/// rotations by these angles rebuilds the attitude. They do still determine it whenever
/// cos(roll)·cos(pitch) ≠ 0, which is what [`AnoEuler::to_quaternion`] inverts.
///
/// ```
/// use attitude::UnitQuaternion;
/// // A pure yaw of +30° about z reads as ANO yaw −30°, as in ANO's code.
/// let q = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 30f32.to_radians());
/// assert!((q.to_ano_euler().yaw_deg() + 30.0).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct AnoEuler<F: Real = f32> {
    /// Roll about the body x (nose) axis, radians, in [−π, π].
    pub roll_rad: F,
    /// Pitch, radians, in [−π/2, π/2] (positive nose down in ANO's z-up frames).
    pub pitch_rad: F,
    /// ANO's yaw, radians, in [−π, π].
    pub yaw_rad: F,
}

impl<F: Real> AnoEuler<F> {
    /// Builds the angles from degrees, each named by its type.
    #[must_use]
    pub fn from_degrees(roll: RollDeg<F>, pitch: PitchDeg<F>, yaw: YawDeg<F>) -> Self {
        Self {
            roll_rad: roll.to_rad(),
            pitch_rad: pitch.to_rad(),
            yaw_rad: yaw.to_rad(),
        }
    }

    /// Roll in degrees (what ANO's `to_euler` writes), [−180°, 180°].
    #[must_use]
    pub fn roll_deg(&self) -> F {
        closed_deg(self.roll_rad, F::PI, F::HALF_TURN_DEG)
    }

    /// Pitch in degrees, [−90°, 90°].
    #[must_use]
    pub fn pitch_deg(&self) -> F {
        pitch_deg(self.pitch_rad)
    }

    /// Yaw in degrees, [−180°, 180°].
    #[must_use]
    pub fn yaw_deg(&self) -> F {
        closed_deg(self.yaw_rad, F::PI, F::HALF_TURN_DEG)
    }
}

impl<F: Real, M: Math<F>> WithMath<AnoEuler<F>, M> {
    /// As [`AnoEuler::try_to_quaternion`], with the backend `M`.
    ///
    /// Roll and pitch fix the third row of C_b^n; the Z-Y-X yaw ψ is then the one solution of
    /// atan2(T12, T11) = ANO yaw, unique while cos(roll)·cos(pitch) ≠ 0 and increasingly
    /// ill-conditioned towards roll or pitch ±90° (where ANO's yaw stops depending on ψ).
    ///
    /// ```
    /// use attitude::euler::{PitchDeg, RollDeg, YawDeg};
    /// use attitude::{AnoEuler, Libm};
    /// let e = AnoEuler::<f64>::from_degrees(RollDeg(25.0), PitchDeg(-40.0), YawDeg(120.0));
    /// let back = e.with_math::<Libm>().to_quaternion().to_ano_euler();
    /// assert!((back.yaw_deg() - 120.0).abs() < 1e-10);
    /// assert!((back.roll_deg() - 25.0).abs() < 1e-10);
    /// ```
    #[inline(always)]
    pub fn try_to_quaternion(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        ano_to_quaternion::<F, M>(self.get())
    }
}

fn ano_to_quaternion<F: Real, M: Math<F>>(
    e: &AnoEuler<F>,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    if !super::all_finite(e.roll_rad, e.pitch_rad, e.yaw_rad) {
        return Err(AttitudeError::NonFinite);
    }
    let (sr, cr) = M::sin_cos(e.roll_rad);
    let (sp, cp) = M::sin_cos(e.pitch_rad);
    let (sy, cy) = M::sin_cos(e.yaw_rad);
    // Of Rz(ψ)·Ry(θ)·Rx(φ): T11 = cθ·cψ and T12 = sθ·sφ·cψ − cφ·sψ, a linear map of
    // (cψ, sψ) with determinant −cθ·cφ. Invert it for the direction (cos yaw, sin yaw).
    let sign = if cr < F::ZERO { -F::ONE } else { F::ONE };
    let cos_psi = cr.abs() * cy;
    let sin_psi = -sign * (cp * sy - sp * sr * cy);
    let psi = M::atan2(sin_psi, cos_psi);
    ZyxEuler {
        roll_rad: e.roll_rad,
        pitch_rad: e.pitch_rad,
        yaw_rad: psi,
    }
    .with_math::<M>()
    .try_to_quaternion()
}

quaternion_conversions!(AnoEuler);

euler_extraction! {
    /// ANO's `to_euler`, formula for formula ([`AnoEuler`]), on q as it is (not normalized
    /// first: a port must give what ANO gives).
    ///
    /// Bad input: a zero, NaN or infinite q yields all angles 0; an angle that the formulas
    /// leave NaN (only when products overflow, |q| ≳ 1e19 in `f32`) is returned as 0, the
    /// policy `safe_asin` already applies to pitch.
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// // About the body x axis: ANO calls it roll (the textbook calls it pitch).
    /// let q = UnitQuaternion::<f32>::from_axis_angle([1.0, 0.0, 0.0], 0.2);
    /// assert!((q.into_inner().to_ano_euler().roll_rad - 0.2).abs() < 1e-6);
    /// ```
    to_ano_euler -> AnoEuler, super::finite_nonzero, ano_formulas
}

/// ANO's formulas on a finite, nonzero q.
#[inline]
fn ano_formulas<F: Real, M: Math<F>>(q: &Quaternion<F>) -> AnoEuler<F> {
    let Quaternion { q0, q1, q2, q3 } = *q;
    let (one, two) = (F::ONE, F::TWO);
    // safe_asin, split so that the backend's asin shares one call with the two atan2.
    let domain = safe_asin_domain(two * (q0 * q2 - q1 * q3));
    let [roll, yaw, asin] = M::atan2_2_asin(
        [two * (q0 * q1 + q2 * q3), two * (q1 * q2 - q0 * q3)],
        [
            one - two * (q1 * q1 + q2 * q2),
            two * (q0 * q0 + q1 * q1) - one,
        ],
        domain.unwrap_or(F::ZERO),
    );
    let pitch = match domain {
        Ok(_) => asin,
        Err(constant) => constant,
    };
    AnoEuler {
        roll_rad: zero_if_nan(roll),
        pitch_rad: pitch,
        yaw_rad: zero_if_nan(yaw),
    }
}

#[inline]
fn zero_if_nan<F: Real>(x: F) -> F {
    if x.is_nan() {
        F::ZERO
    } else {
        x
    }
}
