//! Where a filter is in its life: started from a measurement or not, and recovering from gyro
//! saturation or not. One copy shared by every filter, so the report's flags mean the same.

use crate::ahrs::elapsed::Elapsed;
use crate::ahrs::report::{AccelStatus, GyroStatus, MagStatus, UpdateReport};
use crate::ahrs::sample_gate::SampleGate;
use crate::real::Real;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Phase<F: Real, X = ()> {
    started: bool,
    /// The holding filter's own flags (a few `bool`s, `()` for none): beside `started` they
    /// fill bytes that would otherwise pad it to the timer's alignment, where at the
    /// filter's top level they would take a word of their own.
    pub(crate) flags: X,
    /// Counted down exactly (see `elapsed`): a plain f32 subtraction of dt < 1.2e-7 s from
    /// the default 3 s never counted down at all.
    recovery_left_s: Elapsed<F>,
}

impl<F: Real> Phase<F> {
    /// Not started, not recovering, no flags of the filter's own.
    pub(crate) fn new() -> Self {
        Self::with_flags(())
    }
}

impl<F: Real, X> Phase<F, X> {
    /// Not started, not recovering (the state of `new` and `reset`), with the filter's
    /// flags `flags`.
    pub(crate) fn with_flags(flags: X) -> Self {
        Self {
            started: false,
            flags,
            recovery_left_s: Elapsed::zero(),
        }
    }

    /// Started or not, and the recovery time left, for a saved state.
    pub(crate) fn parts(&self) -> (bool, Elapsed<F>) {
        (self.started, self.recovery_left_s)
    }

    /// From `parts`, with the filter's flags `flags`.
    pub(crate) fn from_parts(started: bool, recovery_left_s: Elapsed<F>, flags: X) -> Self {
        Self {
            started,
            flags,
            recovery_left_s,
        }
    }

    /// The attitude was set from a measurement (`initialize`, `set_quaternion`): started,
    /// and any recovery is over.
    pub(crate) fn start(&mut self) {
        self.started = true;
        self.recovery_left_s = Elapsed::zero();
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
        // Tested again only where the timer changed: outside a recovery (every sample but a
        // few) it stays at zero.
        report.recovering = if report.gyro == GyroStatus::Saturated {
            self.recovery_left_s.set(gate.recovery_s);
            self.recovery_left_s.s() > F::ZERO
        } else if self.recovery_left_s.s() > F::ZERO {
            self.recovery_left_s.sub_down_to_zero(dt_s);
            self.recovery_left_s.s() > F::ZERO
        } else {
            false
        };
        start_now
    }

    /// The recovery gain weight: 1 right after a saturated sample, falling linearly to 0 at
    /// the end of the recovery period (the filters blend from their fast gain to their own).
    pub(crate) fn recovery_weight(&self, gate: &SampleGate<F>) -> F {
        let left_s = self.recovery_left_s.s();
        if left_s > F::ZERO {
            // left_s ≤ recovery_s by construction, so the weight is at most 1.
            left_s / gate.recovery_s
        } else {
            F::ZERO
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ahrs::report::DtStatus;

    #[test]
    fn recovery_counts_down_with_tiny_steps_in_f32() {
        let gate = SampleGate::<f32>::default();
        let mut phase = Phase::<f32>::new();
        let used = |gyro| {
            let mut r = UpdateReport::rejected(DtStatus::Ok, gyro);
            r.accel = AccelStatus::Used;
            r
        };
        phase.step(&mut used(GyroStatus::Saturated), 1e-7, &gate);
        // 1e-7 s is below half an ulp of 3 s: a plain subtraction never counted down.
        for _ in 0..1_000_000 {
            phase.step(&mut used(GyroStatus::Integrated), 1e-7, &gate);
        }
        let w = phase.recovery_weight(&gate);
        assert!((w - 2.9 / 3.0).abs() < 1e-5, "weight {w} after 0.1 s");
    }
}
