//! How the sensor sits on the board: the rotation from sensor axes to body axes.

use super::axis_map::AxisMap;
use super::board_rotation::BoardRotation;
use crate::error::AttitudeError;
use crate::euler::{PitchDeg, RollDeg, YawDeg};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;
use crate::ZyxEuler;

/// The board rotation R from the sensor's axes to the body's: v_body = R·v_sensor, both in
/// the axes of the chosen [`Convention`](super::Convention) (PX4's `SENS_BOARD_ROT` semantics:
/// R = Rz(yaw)·Ry(pitch)·Rx(roll) of the named angles about the body's own axes).
///
/// [`Framed`](crate::ahrs::Framed) applies it to every sample before the filter. An
/// axis-aligned R (every PX4 rotation whose angles are multiples of 90°, or any rotation
/// within 1e-6 of one) is applied by permuting and negating components only: exact, so the
/// filter sees bit for bit the samples an unmounted sensor would give. Any other R costs one
/// rotation per vector.
///
/// ```
/// use attitude::frames::{BoardRotation, Mounting};
/// // Sensor turned 90° clockwise (seen from above, z down) on an FRD board: its x axis
/// // points along the body's right wing (y).
/// let m = Mounting::<f64>::named(BoardRotation::Yaw90);
/// let body = m.sensor_to_body([1.0, 0.0, 0.0]);
/// assert!(body[0].abs() < 1e-15 && (body[1] - 1.0).abs() < 1e-15 && body[2].abs() < 1e-15);
/// assert!(Mounting::<f64>::NONE.is_identity());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mounting<F: Real> {
    body_from_sensor: UnitQuaternion<F>,
    /// The rows of R: exactly 0 and ±1 when R is axis-aligned.
    rows: [[F; 3]; 3],
    /// An axis-aligned R (the identity included) as a renaming with signs, applied as such;
    /// [`AxisMap::NOT_A_RENAMING`] for any other R, applied as `rows`.
    axes: AxisMap,
}

impl<F: Real> Default for Mounting<F> {
    /// [`Mounting::NONE`].
    fn default() -> Self {
        Self::NONE
    }
}

impl<F: Real> Mounting<F> {
    /// The sensor axes are the body axes.
    pub const NONE: Self = Self {
        body_from_sensor: UnitQuaternion::IDENTITY,
        rows: [
            [F::ONE, F::ZERO, F::ZERO],
            [F::ZERO, F::ONE, F::ZERO],
            [F::ZERO, F::ZERO, F::ONE],
        ],
        axes: AxisMap::IDENTITY,
    };

    /// One of PX4's named rotations. Multiples of 45° use exact half-angle constants (no
    /// trigonometry at run time), so the axis-aligned ones have components in {0, ±½, ±√½, ±1}.
    #[must_use]
    pub fn named(rotation: BoardRotation) -> Self {
        let (roll, pitch, yaw) = rotation.angles_deg();
        let (cr, sr) = half_angle_cos_sin::<F>(roll);
        let (cp, sp) = half_angle_cos_sin::<F>(pitch);
        let (cy, sy) = half_angle_cos_sin::<F>(yaw);
        let z = UnitQuaternion::new_unchecked(Quaternion::new(cy, F::ZERO, F::ZERO, sy));
        let y = UnitQuaternion::new_unchecked(Quaternion::new(cp, F::ZERO, sp, F::ZERO));
        let x = UnitQuaternion::new_unchecked(Quaternion::new(cr, sr, F::ZERO, F::ZERO));
        Self::from_quaternion(z * y * x)
    }

    /// An arbitrary rotation R = Rz(yaw)·Ry(pitch)·Rx(roll) (ArduPilot's custom orientation),
    /// or `Err(NonFinite)` for a NaN or ±∞ angle.
    pub fn from_angles(
        roll: RollDeg<F>,
        pitch: PitchDeg<F>,
        yaw: YawDeg<F>,
    ) -> Result<Self, AttitudeError> {
        let q = ZyxEuler::from_degrees(roll, pitch, yaw).try_to_quaternion()?;
        Ok(Self::from_quaternion(q))
    }

    /// The rotation of the unit quaternion `body_from_sensor` (v_body = q ⊗ v_sensor ⊗ q*).
    /// Within 1e-6 of an axis-aligned rotation it is taken as that one (see the type's docs).
    #[must_use]
    pub fn from_quaternion(body_from_sensor: UnitQuaternion<F>) -> Self {
        let q = body_from_sensor;
        let columns = [
            q.rotate_body_to_nav([F::ONE, F::ZERO, F::ZERO]),
            q.rotate_body_to_nav([F::ZERO, F::ONE, F::ZERO]),
            q.rotate_body_to_nav([F::ZERO, F::ZERO, F::ONE]),
        ];
        let rows = [0, 1, 2].map(|i| [columns[0][i], columns[1][i], columns[2][i]]);
        let snapped =
            snap_to_axes(rows).and_then(|exact| Some((exact, AxisMap::from_rows(exact)?)));
        let (rows, axes) = snapped.unwrap_or((rows, AxisMap::NOT_A_RENAMING));
        Self {
            body_from_sensor: q,
            rows,
            axes,
        }
    }

    /// R as a unit quaternion (body from sensor).
    #[must_use]
    pub const fn quaternion(&self) -> UnitQuaternion<F> {
        self.body_from_sensor
    }

    /// `true` for no rotation (then nothing is computed for it).
    #[must_use]
    pub const fn is_identity(&self) -> bool {
        self.axes.code() == AxisMap::IDENTITY.code()
    }

    /// `true` when R only permutes and negates axes (applied exactly).
    #[must_use]
    pub const fn is_axis_aligned(&self) -> bool {
        self.axes.code() != AxisMap::NOT_A_RENAMING.code()
    }

    /// R·v_sensor.
    #[must_use]
    #[inline]
    pub fn sensor_to_body(&self, v_sensor: [F; 3]) -> [F; 3] {
        if self.is_axis_aligned() {
            self.axes.apply(v_sensor)
        } else {
            self.rows.map(|r| vec3::dot(r, v_sensor))
        }
    }

    /// Rᵀ·v_body (exact too for an axis-aligned R).
    #[must_use]
    pub fn body_to_sensor(&self, v_body: [F; 3]) -> [F; 3] {
        if self.is_axis_aligned() {
            self.axes.apply_inverse(v_body)
        } else {
            let r = self.rows;
            let column = |j: usize| [r[0][j], r[1][j], r[2][j]];
            [0, 1, 2].map(|j| vec3::dot(column(j), v_body))
        }
    }
}

impl<F: Real> From<BoardRotation> for Mounting<F> {
    fn from(rotation: BoardRotation) -> Self {
        Self::named(rotation)
    }
}

/// The rows with every entry within 1e-6 of 0 or ±1 set to it exactly, or `None` if some
/// entry is near neither (a rotation matrix so snapped is a signed permutation).
fn snap_to_axes<F: Real>(rows: [[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let tolerance = F::from_f64(1e-6);
    let mut out = rows;
    for x in out.iter_mut().flatten() {
        *x = if x.abs() <= tolerance {
            F::ZERO
        } else if (*x - F::ONE).abs() <= tolerance {
            F::ONE
        } else if (*x + F::ONE).abs() <= tolerance {
            -F::ONE
        } else {
            return None;
        };
    }
    Some(out)
}

/// (cos, sin) of half of each angle in PX4's table, as constants: each arm folds to a literal
/// on the target (no conversion or trigonometry at run time).
fn half_angle_cos_sin<F: Real>(deg: u16) -> (F, F) {
    const C22: f64 = 0.923_879_532_511_286_7; // cos 22.5°
    const S22: f64 = 0.382_683_432_365_089_8; // sin 22.5°
    const R2: f64 = core::f64::consts::FRAC_1_SQRT_2;
    let (c, s) = match deg {
        45 => (F::from_f64(C22), F::from_f64(S22)),
        90 => (F::from_f64(R2), F::from_f64(R2)),
        135 => (F::from_f64(S22), F::from_f64(C22)),
        180 => (F::ZERO, F::ONE),
        225 => (F::from_f64(-S22), F::from_f64(C22)),
        270 => (F::from_f64(-R2), F::from_f64(R2)),
        315 => (F::from_f64(-C22), F::from_f64(S22)),
        9 => (
            F::from_f64(0.996_917_333_733_128),
            F::from_f64(0.078_459_095_727_844_94),
        ),
        68 => (
            F::from_f64(0.829_037_572_555_041_6),
            F::from_f64(0.559_192_903_470_746_9),
        ),
        293 => (
            F::from_f64(-0.833_885_822_067_168_1),
            F::from_f64(0.551_936_985_312_058_3),
        ),
        // 0° (and, unreachable, any angle not in the table: the test of every named rotation
        // against `from_angles` would catch a missing one).
        _ => (F::ONE, F::ZERO),
    };
    (c, s)
}
