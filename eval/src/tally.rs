//! Counting what the filter did with a trial's samples, from the report of each update.

use attitude::ahrs::{GyroStatus, UpdateReport};

/// Above this fraction of rejected samples a file's score means little: the run warns.
pub const MAX_REJECTED_FRACTION: f64 = 0.1;

/// Per-trial counts of update reports and of rows with a non-finite sensor value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Updates run (one per sample).
    pub samples: usize,
    /// Updates whose accelerometer or magnetometer corrected the estimate.
    pub corrected: usize,
    /// Updates that integrated the gyro only.
    pub gyro_only: usize,
    /// Updates the filter rejected as a whole (state unchanged).
    pub rejected: usize,
    /// Updates whose gyro sample was saturated.
    pub saturated: usize,
    /// Rows with a NaN or infinite gyro, accelerometer or magnetometer value.
    pub non_finite: usize,
}

impl Tally {
    /// Counts one update; `non_finite` says whether its row held a NaN or infinite value.
    pub fn add(&mut self, report: &UpdateReport, non_finite: bool) {
        self.samples += 1;
        if report.is_rejected() {
            self.rejected += 1;
        } else if report.is_corrected() {
            self.corrected += 1;
        } else {
            self.gyro_only += 1;
        }
        if report.gyro == GyroStatus::Saturated {
            self.saturated += 1;
        }
        if non_finite {
            self.non_finite += 1;
        }
    }

    /// The fraction of updates rejected (0 for no updates).
    pub fn rejected_fraction(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.rejected as f64 / self.samples as f64
        }
    }

    /// `true` when the filter rejected more than [`MAX_REJECTED_FRACTION`] of the samples.
    pub fn too_many_rejected(&self) -> bool {
        self.rejected_fraction() > MAX_REJECTED_FRACTION
    }
}
