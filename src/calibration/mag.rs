//! The magnetometer calibrator: readings in one at a time while the vehicle is turned, a fit
//! out, in a fixed buffer of `N` readings.

use super::apply::MagCalibration;
use super::error::CalibrationError;
use super::linalg::{min_max, sqrt, symmetric_eigenvalues};
use super::mag_fit::{fit_ellipsoid, sphere_coverage, FitFailure};
use crate::ahrs::config_error::check_positive;
use crate::real::Real;
use crate::vec3::{dot, is_finite, sub};

/// The readings kept by default: 200 × 12 bytes = 2.4 KB in `f32` (ArduPilot keeps 300 as
/// 16-bit integers, PX4 240 floats).
pub const DEFAULT_MAG_SAMPLES: usize = 200;

/// Distinct readings below which a recording counts as taken at rest: no turn moved the field
/// by the minimum separation more than a few times.
const MIN_DISTINCT: usize = 12;

/// The acceptance rules of a [`MagCalibrator`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MagCalibratorConfig<F: Real> {
    /// The smallest distance between two stored readings at the start, µT (default 5 µT: 6°
    /// of a 50 µT field, ArduPilot's spacing). Closer readings add nothing but noise; the
    /// buffer grows it by 3/2 each time it fills.
    pub min_separation_ut: F,
    /// The magnetometer's range, µT (`None`, the default: not known). A reading with any axis
    /// at or above it has clipped and is refused.
    pub saturation_ut: Option<F>,
    /// The field strength to scale the calibration to, µT (e.g. the World Magnetic Model's
    /// value at the site); `None` (the default): the strength the recording measured, the
    /// geometric mean of the ellipsoid's semi-axes (M of determinant 1: the calibration
    /// keeps the volume of the measured ellipsoid).
    pub field_ut: Option<F>,
    /// The sphere coverage a fit needs, percent (default 40 %, 32 of the 80 sections: turns
    /// about more than one axis, well beyond the one band that turns about a single axis
    /// sweep; docs/calibration.md gives what the BROAD trials reach and fit).
    pub min_coverage_pct: F,
    /// The largest RMS residual accepted, percent of the field (default 5 %: ArduPilot's
    /// 16 mG is 3–6 % of Earth's field; a field that stays put fits to 1–2 %).
    pub max_residual_pct: F,
    /// The largest condition of the fit accepted (default 1e4: the readings must pin each
    /// parameter apart from the others to about 1 % of the noise-free case).
    pub max_condition: F,
    /// The largest offset accepted, in units of the field (default 4: ArduPilot's 1800 mG
    /// limit on a 450 mG field; beyond it the sensor is close to its range).
    pub max_offset_fields: F,
    /// The largest ratio of the matrix's largest to smallest eigenvalue (default 2: soft iron
    /// of 10–30 % gives 1.2–1.7; one axis read at half the others is a fault, not iron).
    pub max_axis_ratio: F,
}

impl<F: Real> Default for MagCalibratorConfig<F> {
    fn default() -> Self {
        Self {
            min_separation_ut: F::from_u32(5),
            saturation_ut: None,
            field_ut: None,
            min_coverage_pct: F::from_u32(40),
            max_residual_pct: F::from_u32(5),
            max_condition: F::from_u32(10_000),
            max_offset_fields: F::from_u32(4),
            max_axis_ratio: F::TWO,
        }
    }
}

impl<F: Real> MagCalibratorConfig<F> {
    /// `Ok` when every field is finite and > 0 (the optional ones when given).
    pub fn validate(&self) -> Result<(), CalibrationError<F>> {
        check_positive("min_separation_ut", self.min_separation_ut)?;
        if let Some(s) = self.saturation_ut {
            check_positive("saturation_ut", s)?;
        }
        if let Some(b) = self.field_ut {
            check_positive("field_ut", b)?;
        }
        check_positive("min_coverage_pct", self.min_coverage_pct)?;
        check_positive("max_residual_pct", self.max_residual_pct)?;
        check_positive("max_condition", self.max_condition)?;
        check_positive("max_offset_fields", self.max_offset_fields)?;
        check_positive("max_axis_ratio", self.max_axis_ratio)?;
        Ok(())
    }
}

/// What [`MagCalibrator::push`] did with a reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MagSample {
    /// Stored: far enough from every stored reading.
    Stored,
    /// Not stored: within the separation of a stored reading (it adds nothing).
    TooClose,
    /// Refused: a component is NaN or infinite (counted; see
    /// [`CalibrationError::NonFiniteSamples`]).
    NonFinite,
    /// Refused: an axis at or above the sensor's range (counted; see
    /// [`CalibrationError::SaturatedSamples`]).
    Saturated,
}

/// How far a recording has got, for a progress display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MagProgress<F: Real> {
    /// Readings stored.
    pub stored: u32,
    /// Sphere sections covered, percent of 80, seen from the centre of a sphere fit (0 before
    /// there are 4 readings).
    pub coverage_pct: F,
}

/// Magnetometer calibration on the target: hard-iron offset and symmetric soft-iron matrix
/// from readings taken while the vehicle is turned through every orientation.
///
/// Fixed memory: `N` readings (default [`DEFAULT_MAG_SAMPLES`]; 12·`N` bytes in `f32` plus
/// 64), no allocation. [`push`](Self::push) keeps a reading only if it lies at least the
/// separation from every stored one (cost: one distance per stored reading); when the buffer
/// fills, the separation grows by 3/2 and the readings closer than that are dropped, so the
/// buffer always holds readings spread over what was seen. [`fit`](Self::fit) returns the
/// calibration or the named reason there is none.
///
/// ```
/// use attitude::calibration::{MagCalibrator, CalibrationError};
/// let mut cal = MagCalibrator::<f32>::new(Default::default()).unwrap();
/// // A field of 50 µT seen from every direction, offset by (30, -20, 10) µT.
/// for i in 0..40 {
///     for j in 0..20 {
///         let (lon, z) = (i as f32 * 0.157, -0.95 + j as f32 * 0.1);
///         let r = (1.0 - z * z).sqrt();
///         let _ = cal.push([30.0 + 50.0 * r * lon.cos(), -20.0 + 50.0 * r * lon.sin(), 10.0 + 50.0 * z]);
///     }
/// }
/// let fit = cal.fit().unwrap();
/// assert!((fit.offset_ut[0] - 30.0).abs() < 0.1 && (fit.field_ut - 50.0).abs() < 0.1);
/// let m = fit.apply([80.0, -20.0, 10.0]).unwrap(); // +x of the field
/// assert!((m[0] - 50.0).abs() < 0.1 && m[1].abs() < 0.1);
///
/// // At rest nothing can be fitted, and the calibrator says so.
/// let mut still = MagCalibrator::<f32>::new(Default::default()).unwrap();
/// for _ in 0..1000 { let _ = still.push([20.0, 5.0, -40.0]); }
/// assert!(matches!(still.fit(), Err(CalibrationError::AtRest { .. })));
/// ```
#[derive(Clone, Debug)]
pub struct MagCalibrator<F: Real, const N: usize = DEFAULT_MAG_SAMPLES> {
    config: MagCalibratorConfig<F>,
    samples: [[F; 3]; N],
    len: usize,
    separation_ut: F,
    offered: u32,
    non_finite: u32,
    saturated: u32,
}

impl<F: Real, const N: usize> MagCalibrator<F, N> {
    /// An empty calibrator, or the configuration field that cannot work.
    pub fn new(config: MagCalibratorConfig<F>) -> Result<Self, CalibrationError<F>> {
        config.validate()?;
        Ok(Self {
            config,
            samples: [[F::ZERO; 3]; N],
            len: 0,
            separation_ut: config.min_separation_ut,
            offered: 0,
            non_finite: 0,
            saturated: 0,
        })
    }

    /// Starts over with the same configuration.
    pub fn reset(&mut self) {
        self.len = 0;
        self.separation_ut = self.config.min_separation_ut;
        self.offered = 0;
        self.non_finite = 0;
        self.saturated = 0;
    }

    /// The readings stored, oldest first.
    pub fn samples(&self) -> &[[F; 3]] {
        &self.samples[..self.len.min(N)]
    }

    /// The current separation of stored readings, µT.
    pub fn separation_ut(&self) -> F {
        self.separation_ut
    }

    /// Offers one raw reading, µT, sensor frame.
    pub fn push(&mut self, mag_raw_ut: [F; 3]) -> MagSample {
        self.offered = self.offered.saturating_add(1);
        if !is_finite(mag_raw_ut) {
            self.non_finite = self.non_finite.saturating_add(1);
            return MagSample::NonFinite;
        }
        if let Some(limit) = self.config.saturation_ut {
            if mag_raw_ut.iter().any(|v| v.abs() >= limit) {
                self.saturated = self.saturated.saturating_add(1);
                return MagSample::Saturated;
            }
        }
        if !self.far_from_all(mag_raw_ut, self.len) {
            return MagSample::TooClose;
        }
        if self.len >= N {
            self.thin();
            if self.len >= N || !self.far_from_all(mag_raw_ut, self.len) {
                return MagSample::TooClose;
            }
        }
        if let Some(slot) = self.samples.get_mut(self.len) {
            *slot = mag_raw_ut;
            self.len += 1;
            MagSample::Stored
        } else {
            // N = 0: nothing can be stored.
            MagSample::TooClose
        }
    }

    /// Whether `m` lies at least the separation from each of the first `upto` stored readings.
    fn far_from_all(&self, m: [F; 3], upto: usize) -> bool {
        let d2 = self.separation_ut * self.separation_ut;
        self.samples[..upto.min(N)].iter().all(|s| {
            let d = sub(*s, m);
            dot(d, d) >= d2
        })
    }

    /// Grows the separation by 3/2 and keeps, oldest first, the readings that respect it.
    fn thin(&mut self) {
        self.separation_ut = self.separation_ut * F::from_u32(3) * F::HALF;
        let mut kept = 0;
        for i in 0..self.len.min(N) {
            let s = self.samples[i];
            // kept ≤ i < N, but the optimizer does not see it: `get_mut` keeps the loop free
            // of a panic path (the firmware's link-time proof).
            if self.far_from_all(s, kept) {
                if let Some(slot) = self.samples.get_mut(kept) {
                    *slot = s;
                }
                kept += 1;
            }
        }
        self.len = kept;
    }

    /// Readings stored and sphere coverage so far: one pass over the stored readings and a
    /// 4 × 4 solve, cheap enough for a progress display at a few hertz.
    pub fn progress(&self) -> MagProgress<F> {
        MagProgress {
            stored: self.len as u32,
            coverage_pct: sphere_coverage(self.samples()).map_or(F::ZERO, |m| m.percent::<F>()),
        }
    }

    /// Fits the calibration to the stored readings, or names why it cannot.
    ///
    /// The checks, in order: NaN / saturated readings above 1 in 100 of those offered
    /// ([`NonFiniteSamples`](CalibrationError::NonFiniteSamples),
    /// [`SaturatedSamples`](CalibrationError::SaturatedSamples)); fewer than 12 distinct
    /// readings ([`AtRest`](CalibrationError::AtRest)); coverage below `min_coverage_pct`
    /// ([`TooLittleRotation`](CalibrationError::TooLittleRotation)); the condition
    /// ([`IllConditioned`](CalibrationError::IllConditioned)); the residual
    /// ([`ResidualTooLarge`](CalibrationError::ResidualTooLarge)); a matrix not positive
    /// definite or too anisotropic ([`ScaleNotPhysical`](CalibrationError::ScaleNotPhysical));
    /// the offset ([`OffsetNotPhysical`](CalibrationError::OffsetNotPhysical)).
    ///
    /// Cost: at most 40 Levenberg–Marquardt iterations of two passes over the stored readings
    /// (measured figures in `docs/calibration.md`).
    pub fn fit(&self) -> Result<MagCalibration<F>, CalibrationError<F>> {
        let c = &self.config;
        let bad_limit = self.offered / 100;
        if self.non_finite > bad_limit {
            return Err(CalibrationError::NonFiniteSamples {
                count: self.non_finite,
            });
        }
        if self.saturated > bad_limit {
            return Err(CalibrationError::SaturatedSamples {
                count: self.saturated,
            });
        }
        let samples = self.samples();
        if samples.len() < MIN_DISTINCT {
            return Err(CalibrationError::AtRest {
                distinct_samples: samples.len() as u32,
            });
        }
        let sphere_pct = sphere_coverage(samples).map_or(F::ZERO, |m| m.percent::<F>());
        let e = match fit_ellipsoid(samples) {
            Ok(e) => e,
            Err(FitFailure::Singular) => {
                return Err(CalibrationError::TooLittleRotation {
                    coverage_pct: sphere_pct,
                })
            }
            Err(FitFailure::NoConvergence) => return Err(CalibrationError::NoConvergence),
        };
        let coverage_pct = sphere_pct;
        if !(coverage_pct >= c.min_coverage_pct) {
            return Err(CalibrationError::TooLittleRotation { coverage_pct });
        }
        if !(e.condition <= c.max_condition) {
            return Err(CalibrationError::IllConditioned {
                condition: e.condition,
            });
        }
        let residual_pct = e.residual * F::from_u32(100);
        if !(residual_pct <= c.max_residual_pct) {
            return Err(CalibrationError::ResidualTooLarge { residual_pct });
        }
        let eig = symmetric_eigenvalues(&e.matrix);
        let (lo, hi) = min_max(&eig);
        if !(lo > F::ZERO) {
            return Err(CalibrationError::ScaleNotPhysical {
                axis_ratio: F::ONE / F::EPSILON / F::EPSILON,
            });
        }
        let axis_ratio = hi / lo;
        if !(axis_ratio <= c.max_axis_ratio) {
            return Err(CalibrationError::ScaleNotPhysical { axis_ratio });
        }
        // The measured field: the geometric mean semi-axis, 1/∛(det M).
        let measured_ut = F::ONE / cube_root(eig[0] * eig[1] * eig[2], (lo + hi) * F::HALF);
        let offset_over_field = sqrt(dot(e.offset, e.offset)) / measured_ut;
        if !(offset_over_field <= c.max_offset_fields) {
            return Err(CalibrationError::OffsetNotPhysical { offset_over_field });
        }
        let field_ut = c.field_ut.unwrap_or(measured_ut);
        let mut matrix = e.matrix;
        for row in matrix.iter_mut() {
            for v in row.iter_mut() {
                *v *= field_ut;
            }
        }
        let out = MagCalibration {
            offset_ut: e.offset,
            matrix,
            field_ut,
            residual_pct,
            coverage_pct,
            condition: e.condition,
        };
        let finite = is_finite(out.offset_ut) && out.matrix.iter().all(|r| is_finite(*r));
        if finite && field_ut.is_finite() {
            Ok(out)
        } else {
            Err(CalibrationError::NoConvergence)
        }
    }
}

/// ∛a for a > 0 by Newton's method from `guess` (> 0, near the root): the eigenvalues are
/// within a factor 2 of each other here, so 8 steps reach full precision.
fn cube_root<F: Real>(a: F, guess: F) -> F {
    let three = F::from_u32(3);
    let mut x = guess;
    for _ in 0..8 {
        x = (F::TWO * x + a / (x * x)) / three;
    }
    x
}
