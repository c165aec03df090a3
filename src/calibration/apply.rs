//! A magnetometer calibration as plain data (to keep in flash) and the one call that applies it.

use crate::real::Real;
use crate::vec3::{dot, is_finite, sub};

/// A magnetometer calibration: m_cal = M·(m_raw − b), sensor frame, in µT.
///
/// `b` ([`offset_ut`](Self::offset_ut)) is the hard-iron offset, the value *subtracted* from
/// the raw reading — the same sign and frame as the online offset of
/// [`DecoupledFilter`](crate::ahrs::DecoupledFilter), which is learned on the calibrated
/// reading and then holds only what changed since. `M` ([`matrix`](Self::matrix)) is
/// symmetric: it undoes the soft-iron distortion and scales the field to
/// [`field_ut`](Self::field_ut), without rotating it (a symmetric matrix has no rotation part
/// to guess). The quality figures are those of the fit that produced it.
///
/// Plain `Copy` data, `#[repr(C)]` of 16 scalars (64 bytes in `f32`); with the features
/// `serde` and `bytemuck` it serializes and casts to bytes like the crate's other value types.
///
/// ```
/// use attitude::calibration::MagCalibration;
/// let cal = MagCalibration::<f32>::identity();
/// assert_eq!(cal.apply([20.0, 0.0, -40.0]), Some([20.0, 0.0, -40.0]));
/// assert_eq!(cal.apply([f32::NAN, 0.0, 0.0]), None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct MagCalibration<F: Real> {
    /// b, µT, sensor frame: the hard-iron offset, subtracted from the raw reading.
    pub offset_ut: [F; 3],
    /// M, symmetric, rows: the soft-iron correction and scale.
    pub matrix: [[F; 3]; 3],
    /// The field strength the calibrated readings have, µT (the measured one, or the one the
    /// calibrator was given).
    pub field_ut: F,
    /// RMS of the field-strength residual of the fit, percent of the field.
    pub residual_pct: F,
    /// Sphere sections the calibrated readings M·(m − b) cover, percent of 80 (the field's own
    /// directions, whatever the soft iron).
    pub coverage_pct: F,
    /// λmax/λmin of the fit's normal matrix scaled to unit diagonal.
    pub condition: F,
}

impl<F: Real> MagCalibration<F> {
    /// No correction: offset 0, M = I (field, residual, coverage and condition 0).
    pub fn identity() -> Self {
        let (o, i) = (F::ZERO, F::ONE);
        Self {
            offset_ut: [o; 3],
            matrix: [[i, o, o], [o, i, o], [o, o, i]],
            field_ut: o,
            residual_pct: o,
            coverage_pct: o,
            condition: o,
        }
    }

    /// M·(m_raw − b), or `None` when the reading (or, from a corrupted calibration read back
    /// from flash, the result) is NaN or infinite — which every filter's `update` takes as
    /// an absent magnetometer, so `ahrs.update(gyro, acc, cal.apply(mag), dt)` is the whole
    /// use.
    #[inline]
    pub fn apply(&self, mag_raw_ut: [F; 3]) -> Option<[F; 3]> {
        let d = sub(mag_raw_ut, self.offset_ut);
        let m = &self.matrix;
        let out = [dot(m[0], d), dot(m[1], d), dot(m[2], d)];
        is_finite(out).then_some(out)
    }
}
