//! Accelerometer six-position calibration: still periods are found in the stream, each is
//! classified by the axis that points up, and the six means give offsets and scale (and the
//! cross-axis terms when asked).

use super::error::{CalibrationError, Pose};
use super::linalg::sqrt;
use crate::ahrs::config_error::check_positive;
use crate::ahrs::sample_gate::STANDARD_GRAVITY_M_S2;
use crate::real::Real;
use crate::vec3::{dot, is_finite, scale, sub};

/// How still periods are found and what a calibration must meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AccelCalibratorConfig<F: Real> {
    /// One g, m/s² (default 9.80665, standard gravity; local gravity differs by < 0.3 %).
    pub gravity_m_s2: F,
    /// Still means |a − low-pass(a)| below this, m/s² (default 0.3 m/s²: above the noise
    /// and tremor of a sensor held on a table, below the jerk of turning it over).
    pub still_m_s2: F,
    /// How long a still period must last to count, s (default 1 s).
    pub still_min_s: F,
    /// A still period is a pose when its mean lies within this angle of a sensor axis, as the
    /// cosine (default 0.9, 26°: a pose held by hand against a box is within a few degrees).
    pub min_axis_cosine: F,
    /// Two still periods in the same pose must agree to within this, m/s² (default 0.5 m/s²,
    /// 3° of tilt): a larger difference means the pose was held two different ways.
    pub repeat_m_s2: F,
    /// Estimate the cross-axis (misalignment) terms as well (default `false`: poses held by
    /// hand are tilted by degrees, which would be read as misalignment; set it when the poses
    /// come from a jig).
    pub misalignment: bool,
    /// Largest offset accepted on any axis, m/s² (default 3.5 m/s², ArduPilot's limit).
    pub max_offset_m_s2: F,
    /// Largest deviation of a scale factor from 1 (default 0.2, ArduPilot's 0.8–1.2).
    pub max_scale_error: F,
    /// Largest mean-square residual of |a_cal| − g over the poses, (m/s²)² (default 0.1,
    /// ArduPilot's acceptance).
    pub max_mean_square_m2_s4: F,
}

impl<F: Real> Default for AccelCalibratorConfig<F> {
    fn default() -> Self {
        Self {
            gravity_m_s2: F::from_f64(STANDARD_GRAVITY_M_S2),
            still_m_s2: F::from_f64(0.3),
            still_min_s: F::ONE,
            min_axis_cosine: F::from_f64(0.9),
            repeat_m_s2: F::HALF,
            misalignment: false,
            max_offset_m_s2: F::from_f64(3.5),
            max_scale_error: F::from_f64(0.2),
            max_mean_square_m2_s4: F::from_f64(0.1),
        }
    }
}

impl<F: Real> AccelCalibratorConfig<F> {
    /// `Ok` when every numeric field is finite and > 0.
    pub fn validate(&self) -> Result<(), CalibrationError<F>> {
        check_positive("gravity_m_s2", self.gravity_m_s2)?;
        check_positive("still_m_s2", self.still_m_s2)?;
        check_positive("still_min_s", self.still_min_s)?;
        check_positive("min_axis_cosine", self.min_axis_cosine)?;
        check_positive("repeat_m_s2", self.repeat_m_s2)?;
        check_positive("max_offset_m_s2", self.max_offset_m_s2)?;
        check_positive("max_scale_error", self.max_scale_error)?;
        check_positive("max_mean_square_m2_s4", self.max_mean_square_m2_s4)?;
        Ok(())
    }
}

/// An accelerometer calibration: a_cal = M·(a_raw − o), sensor frame, m/s².
///
/// Plain `Copy` data (`#[repr(C)]`, 13 scalars) to keep in flash.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct AccelCalibration<F: Real> {
    /// o, m/s²: the reading at zero specific force, subtracted from the raw reading.
    pub offset_m_s2: [F; 3],
    /// M, rows: the inverse of the sensitivity matrix (diagonal without misalignment).
    pub matrix: [[F; 3]; 3],
    /// RMS of |a_cal| − g over the six poses, m/s².
    pub residual_m_s2: F,
}

impl<F: Real> AccelCalibration<F> {
    /// M·(a_raw − o), or `None` for a non-finite reading or result (which the filters' gates
    /// take as an unusable accelerometer sample).
    #[inline]
    pub fn apply(&self, acc_raw_m_s2: [F; 3]) -> Option<[F; 3]> {
        let d = sub(acc_raw_m_s2, self.offset_m_s2);
        let m = &self.matrix;
        let out = [dot(m[0], d), dot(m[1], d), dot(m[2], d)];
        is_finite(out).then_some(out)
    }
}

/// One pose's accumulated still readings.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PoseMean<F: Real> {
    sum: [F; 3],
    count: u32,
}

/// Six-position accelerometer calibration, fed one reading at a time; 1/4 KB in `f32`.
///
/// A still period (every reading within `still_m_s2` of a 0.5 s low-pass, restarted at each
/// reading that moves, for `still_min_s`) ends at the first reading that moves; its mean is assigned to the pose whose axis it lies
/// along. [`fit`](Self::fit) needs all six poses.
///
/// ```
/// use attitude::calibration::{AccelCalibrator, Pose};
/// let mut cal = AccelCalibrator::<f32>::new(Default::default()).unwrap();
/// let g = 9.80665f32;
/// for pose in Pose::ALL {
///     let mut a = [0.1f32, -0.2, 0.05]; // offsets
///     a[pose.axis()] += g * 1.02 * f32::from(pose.sign()); // scale 1.02
///     for _ in 0..400 { let _ = cal.update(a, 0.005); } // 2 s still
///     let _ = cal.update([30.0, 0.0, 0.0], 0.005); // turning it over ends the period
/// }
/// let c = cal.fit().unwrap();
/// assert!((c.offset_m_s2[1] + 0.2).abs() < 1e-3 && (c.matrix[0][0] - 1.0 / 1.02).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct AccelCalibrator<F: Real> {
    config: AccelCalibratorConfig<F>,
    lowpass_m_s2: [F; 3],
    seeded: bool,
    still_s: F,
    current: PoseMean<F>,
    poses: [PoseMean<F>; 6],
    repeated: Option<Pose>,
}

impl<F: Real> AccelCalibrator<F> {
    /// No pose yet, or the configuration field that cannot work.
    pub fn new(config: AccelCalibratorConfig<F>) -> Result<Self, CalibrationError<F>> {
        config.validate()?;
        let empty = PoseMean {
            sum: [F::ZERO; 3],
            count: 0,
        };
        Ok(Self {
            config,
            lowpass_m_s2: [F::ZERO; 3],
            seeded: false,
            still_s: F::ZERO,
            current: empty,
            poses: [empty; 6],
            repeated: None,
        })
    }

    /// The poses recorded so far.
    pub fn poses_seen(&self) -> [bool; 6] {
        let mut seen = [false; 6];
        for (s, p) in seen.iter_mut().zip(self.poses.iter()) {
            *s = p.count > 0;
        }
        seen
    }

    /// One raw reading (m/s², sensor frame) over `dt_s`; returns the pose whose still period
    /// this reading ended, if any. A non-finite reading or `dt_s` ends the period without it.
    pub fn update(&mut self, acc_raw_m_s2: [F; 3], dt_s: F) -> Option<Pose> {
        if !is_finite(acc_raw_m_s2) || !(dt_s > F::ZERO) || !dt_s.is_finite() {
            return self.end_period();
        }
        if !self.seeded {
            self.lowpass_m_s2 = acc_raw_m_s2;
            self.seeded = true;
        }
        // 0.5 s low-pass: dt/(τ + dt) as 2·dt/(1 + 2·dt).
        let x = dt_s * F::TWO;
        let k = x / (F::ONE + x);
        for (l, a) in self.lowpass_m_s2.iter_mut().zip(acc_raw_m_s2) {
            *l += (a - *l) * k;
        }
        let d = sub(acc_raw_m_s2, self.lowpass_m_s2);
        let th = self.config.still_m_s2;
        if dot(d, d) >= th * th {
            // Restart the low-pass at a moving reading, so that a new pose is measured from
            // its own readings and not after the old pose's value has decayed.
            self.lowpass_m_s2 = acc_raw_m_s2;
            return self.end_period();
        }
        self.still_s = (self.still_s + dt_s).min(self.config.still_min_s + self.config.still_min_s);
        // The first half of the minimum settles the low-pass; the mean starts after it.
        if self.still_s >= self.config.still_min_s * F::HALF {
            for (s, a) in self.current.sum.iter_mut().zip(acc_raw_m_s2) {
                *s += a;
            }
            self.current.count = self.current.count.saturating_add(1);
        }
        None
    }

    /// Closes the running still period: assigns its mean to a pose if it lasted and lies along
    /// an axis.
    fn end_period(&mut self) -> Option<Pose> {
        let lasted = self.still_s >= self.config.still_min_s && self.current.count > 0;
        let period = self.current;
        self.still_s = F::ZERO;
        self.current = PoseMean {
            sum: [F::ZERO; 3],
            count: 0,
        };
        if !lasted {
            return None;
        }
        let mean = scale(period.sum, F::ONE / F::from_u32(period.count));
        let pose = classify(mean, self.config.min_axis_cosine)?;
        let slot = &mut self.poses[pose.index()];
        if slot.count == 0 {
            *slot = period;
        } else {
            let first = scale(slot.sum, F::ONE / F::from_u32(slot.count));
            let d = sub(mean, first);
            if dot(d, d) > self.config.repeat_m_s2 * self.config.repeat_m_s2 {
                self.repeated = Some(pose);
            }
        }
        Some(pose)
    }

    /// The calibration from the six poses, or the pose missing or repeated, or the limit it
    /// breaks. A still period still running is closed first (so a recording may end at rest).
    pub fn fit(&self) -> Result<AccelCalibration<F>, CalibrationError<F>> {
        let mut this = *self;
        let _ = this.end_period();
        if let Some(p) = this.repeated {
            return Err(CalibrationError::RepeatedPose(p));
        }
        let mut mean = [[F::ZERO; 3]; 6];
        for pose in Pose::ALL {
            let m = this.poses[pose.index()];
            if m.count == 0 {
                return Err(CalibrationError::MissingPose(pose));
            }
            mean[pose.index()] = scale(m.sum, F::ONE / F::from_u32(m.count));
        }
        let c = &this.config;
        let g2 = c.gravity_m_s2 * F::TWO;
        // Sensitivity S (a_raw = S·a + o): column k is (up_k − down_k)/2g; o the mean of the
        // three pair midpoints.
        let mut s = [[F::ZERO; 3]; 3];
        let mut offset = [F::ZERO; 3];
        let third = F::ONE / F::from_u32(3);
        for k in 0..3 {
            let (up, down) = (mean[2 * k], mean[2 * k + 1]);
            for j in 0..3 {
                let col = (up[j] - down[j]) / g2;
                if j == k || c.misalignment {
                    s[j][k] = col;
                }
                offset[j] += (up[j] + down[j]) * F::HALF * third;
            }
        }
        // Without misalignment the offset is each axis's own pair midpoint (the other pairs
        // see that axis across, where a tilt of the pose would enter).
        if !c.misalignment {
            for (k, o) in offset.iter_mut().enumerate() {
                *o = (mean[2 * k][k] + mean[2 * k + 1][k]) * F::HALF;
            }
        }
        let matrix = invert(&s).ok_or(CalibrationError::ScaleNotPhysical {
            axis_ratio: F::ONE / F::EPSILON / F::EPSILON,
        })?;
        for (k, o) in offset.iter().enumerate() {
            if !(o.abs() <= c.max_offset_m_s2) {
                return Err(CalibrationError::OffsetNotPhysical {
                    offset_over_field: o.abs() / c.gravity_m_s2,
                });
            }
            if !((s[k][k] - F::ONE).abs() <= c.max_scale_error) {
                return Err(CalibrationError::ScaleNotPhysical {
                    axis_ratio: s[k][k],
                });
            }
        }
        let out = AccelCalibration {
            offset_m_s2: offset,
            matrix,
            residual_m_s2: F::ZERO,
        };
        let mut sq = F::ZERO;
        for m in mean {
            let a = out.apply(m).ok_or(CalibrationError::NoConvergence)?;
            let r = sqrt(dot(a, a)) - c.gravity_m_s2;
            sq += r * r;
        }
        let ms = sq / F::from_u32(6);
        if !(ms <= c.max_mean_square_m2_s4) {
            return Err(CalibrationError::ResidualTooLarge {
                residual_pct: sqrt(ms) / c.gravity_m_s2 * F::from_u32(100),
            });
        }
        Ok(AccelCalibration {
            residual_m_s2: sqrt(ms),
            ..out
        })
    }
}

/// The pose whose axis the mean lies along, within `min_cos`.
fn classify<F: Real>(mean: [F; 3], min_cos: F) -> Option<Pose> {
    let n = sqrt(dot(mean, mean));
    if !(n > F::ZERO) {
        return None;
    }
    let mut best = 0;
    for k in 1..3 {
        if mean[k].abs() > mean[best].abs() {
            best = k;
        }
    }
    if mean[best].abs() < min_cos * n {
        return None;
    }
    let down = usize::from(mean[best] < F::ZERO);
    Pose::ALL.get(2 * best + down).copied()
}

/// The inverse of a 3 × 3 matrix, `None` when singular or not finite.
fn invert<F: Real>(m: &[[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let c = |i: usize, j: usize| {
        let (i1, i2, j1, j2) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
        m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    if !(det.abs() > F::EPSILON) || !det.is_finite() {
        return None;
    }
    let mut inv = [[F::ZERO; 3]; 3];
    for (i, row) in inv.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = c(j, i) / det;
        }
    }
    Some(inv)
}
