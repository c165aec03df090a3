//! The gyro's offset from its still periods, as a component of its own that any filter's user
//! can run in front of the filter.

use super::error::CalibrationError;
use crate::ahrs::config_error::check_positive;
use crate::real::Real;
use crate::vec3::{is_finite, sub};

/// When the gyro counts as still, and how fast the offset follows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GyroOffsetConfig<F: Real> {
    /// Still means every axis of the corrected rate below this, rad/s (default 3 °/s =
    /// 0.0524 rad/s, x-io Fusion's threshold: above a MEMS gyro's noise and its drift after
    /// start-up, below any deliberate motion).
    pub still_rad_s: F,
    /// How long the rate must stay still before the offset learns, s (default 3 s, Fusion's:
    /// long enough that a slow steady turn is not taken for an offset).
    pub still_min_s: F,
    /// Time constant of the offset's low-pass while still, s (default 5 s: the noise of a
    /// 0.01 °/s/√Hz gyro averages to below 0.01 °/s in a few τ, and the offset's thermal drift
    /// over minutes is followed).
    pub tau_s: F,
    /// The largest offset accepted, rad/s on any axis (default 0.35 rad/s = 20 °/s, beyond
    /// the zero-rate specification of MEMS gyros): larger is motion, not offset.
    pub max_offset_rad_s: F,
}

impl<F: Real> Default for GyroOffsetConfig<F> {
    fn default() -> Self {
        Self {
            still_rad_s: F::from_f64(3.0) * F::RAD_PER_DEG,
            still_min_s: F::from_u32(3),
            tau_s: F::from_u32(5),
            max_offset_rad_s: F::from_f64(0.35),
        }
    }
}

impl<F: Real> GyroOffsetConfig<F> {
    /// `Ok` when every field is finite and > 0.
    pub fn validate(&self) -> Result<(), CalibrationError<F>> {
        check_positive("still_rad_s", self.still_rad_s)?;
        check_positive("still_min_s", self.still_min_s)?;
        check_positive("tau_s", self.tau_s)?;
        check_positive("max_offset_rad_s", self.max_offset_rad_s)?;
        Ok(())
    }
}

/// The gyro offset learned from still periods: subtract it from every raw rate.
///
/// While every axis of the corrected rate stays below `still_rad_s` for `still_min_s`, the
/// offset low-passes the raw rate (at rest a gyro reads its offset plus noise; Earth's rotation,
/// 0.004 °/s, is far below a MEMS offset). Get and set the offset for flash with
/// [`offset_rad_s`](Self::offset_rad_s) / [`set_offset_rad_s`](Self::set_offset_rad_s), so the
/// next start begins from it.
///
/// It relates to [`DecoupledFilter`](crate::ahrs::DecoupledFilter)'s own bias estimate (its
/// rest detector also asks the accelerometer to be still, and it keeps learning in motion): both
/// are the value subtracted from the raw rate, sensor frame, rad/s. Fed rates corrected here,
/// the filter learns only the remainder; either alone is enough for that filter. Mahony's
/// integral and Madgwick (which has none) gain most from this component.
///
/// ```
/// use attitude::calibration::GyroOffset;
/// let mut off = GyroOffset::<f32>::new(Default::default()).unwrap();
/// for _ in 0..6000 {
///     let _ = off.update([0.01, -0.02, 0.005], 0.005); // 30 s still: 3 s to qualify, then τ = 5 s
/// }
/// assert!((off.offset_rad_s()[1] + 0.02).abs() < 0.002);
/// assert_eq!(off.update([f32::NAN, 0.0, 0.0], 0.005), None); // refused, state kept
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GyroOffset<F: Real> {
    config: GyroOffsetConfig<F>,
    offset_rad_s: [F; 3],
    still_s: F,
}

impl<F: Real> GyroOffset<F> {
    /// Offset zero, or the configuration field that cannot work.
    pub fn new(config: GyroOffsetConfig<F>) -> Result<Self, CalibrationError<F>> {
        config.validate()?;
        Ok(Self {
            config,
            offset_rad_s: [F::ZERO; 3],
            still_s: F::ZERO,
        })
    }

    /// The offset, rad/s, sensor frame (to keep in flash).
    pub fn offset_rad_s(&self) -> [F; 3] {
        self.offset_rad_s
    }

    /// Sets the offset (read back from flash); refused, and the offset kept, when a component
    /// is not finite or above `max_offset_rad_s` in magnitude.
    pub fn set_offset_rad_s(&mut self, offset_rad_s: [F; 3]) -> Result<(), CalibrationError<F>> {
        let max = self.config.max_offset_rad_s;
        if !is_finite(offset_rad_s) || offset_rad_s.iter().any(|v| v.abs() > max) {
            return Err(CalibrationError::InvalidStoredValue);
        }
        self.offset_rad_s = offset_rad_s;
        Ok(())
    }

    /// Whether the last sample completed a still period of `still_min_s`.
    pub fn is_still(&self) -> bool {
        self.still_s >= self.config.still_min_s
    }

    /// One raw rate (rad/s, sensor frame) over `dt_s`: learns while still, and returns the
    /// corrected rate raw − offset; `None` (state unchanged but the still timer, which
    /// restarts) for a non-finite rate or a `dt_s` that is not finite and > 0.
    pub fn update(&mut self, gyro_raw_rad_s: [F; 3], dt_s: F) -> Option<[F; 3]> {
        if !is_finite(gyro_raw_rad_s) || !(dt_s > F::ZERO) || !dt_s.is_finite() {
            self.still_s = F::ZERO;
            return None;
        }
        let c = &self.config;
        let corrected = sub(gyro_raw_rad_s, self.offset_rad_s);
        if corrected.iter().all(|v| v.abs() < c.still_rad_s) {
            // Saturate, so the timer cannot grow without bound (f32 would stop counting).
            self.still_s = (self.still_s + dt_s).min(c.still_min_s + c.still_min_s);
        } else {
            self.still_s = F::ZERO;
        }
        if self.is_still() {
            let k = dt_s / (c.tau_s + dt_s);
            let max = c.max_offset_rad_s;
            for (o, g) in self.offset_rad_s.iter_mut().zip(gyro_raw_rad_s) {
                *o = (*o + (g - *o) * k).max(-max).min(max);
            }
        }
        Some(sub(gyro_raw_rad_s, self.offset_rad_s))
    }
}
