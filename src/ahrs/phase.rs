//! Where a filter is in its life: started from a measurement or not, and recovering from gyro
//! saturation or not. One copy shared by every filter, so the report's flags mean the same.

use crate::ahrs::report::{AccelStatus, GyroStatus, MagStatus, UpdateReport};
use crate::ahrs::sample_gate::SampleGate;
use crate::real::Real;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Phase<F: Real> {
    started: bool,
    recovery_left_s: F,
}

impl<F: Real> Phase<F> {
    /// Not started, not recovering (the state of `new` and `reset`).
    pub(crate) fn new() -> Self {
        Self {
            started: false,
            recovery_left_s: F::ZERO,
        }
    }

    /// The attitude was set from a measurement (`initialize`, `set_quaternion`): started,
    /// and any recovery is over.
    pub(crate) fn start(&mut self) {
        self.started = true;
        self.recovery_left_s = F::ZERO;
    }

    /// Sets the report's phase flags for an accepted step of length `dt_s` and advances the
    /// recovery timer. Returns `true` when the filter must start from this sample (not
    /// started yet and its accelerometer is usable); it then counts as started. Not started
    /// and without a usable accelerometer, the magnetometer is not used either (there is no
    /// vertical yet to read a heading against): it becomes `Skipped`.
    #[inline]
    pub(crate) fn step(
        &mut self,
        report: &mut UpdateReport,
        dt_s: F,
        gate: &SampleGate<F>,
    ) -> bool {
        report.initialising = !self.started;
        if !self.started && report.accel != AccelStatus::Used && report.mag == MagStatus::Used {
            report.mag = MagStatus::Skipped;
        }
        let start_now = !self.started && report.accel == AccelStatus::Used;
        if start_now {
            self.started = true;
        }
        // Branches rather than max()/min(): on a Cortex-M4F `fmaxf` is a library call.
        self.recovery_left_s = if report.gyro == GyroStatus::Saturated {
            gate.recovery_s
        } else if self.recovery_left_s > dt_s {
            self.recovery_left_s - dt_s
        } else {
            F::ZERO
        };
        report.recovering = self.recovery_left_s > F::ZERO;
        start_now
    }

    /// The recovery gain weight: 1 right after a saturated sample, falling linearly to 0 at
    /// the end of the recovery period (the filters blend from their fast gain to their own).
    pub(crate) fn recovery_weight(&self, gate: &SampleGate<F>) -> F {
        if self.recovery_left_s > F::ZERO {
            // recovery_left_s ≤ recovery_s by construction, so the weight is at most 1.
            self.recovery_left_s / gate.recovery_s
        } else {
            F::ZERO
        }
    }
}
