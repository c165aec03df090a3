//! A magnet that turns with the sensor (a battery, a motor, a speaker next to the IMU) adds a
//! constant vector to every reading in the *sensor* frame: m = Cᵀ·m_earth + b. Its norm and
//! dip sweep through Earth's values as the sensor turns, so the gate refuses it most of the
//! time and lets chance matches through. Instead, b is estimated like a hard-iron offset: the
//! difference between the reading and the field the reference predicts at the estimated
//! attitude. That difference is b plus a term from the attitude error, which turns with the
//! sensor and averages out while it rotates; at rest nothing is learned (there it would
//! absorb the heading error itself). The corrected field m − b is used once it has matched
//! the reference for `mag_min_undisturbed_s`. A disturbance fixed in the room does not turn
//! with the sensor: its b keeps changing, the corrected field keeps failing the gate.

use super::kernels::{at_least, lowpass, lowpass_gain, V3};
use super::params::DecoupledParams;
use crate::ahrs::elapsed::Elapsed;
use crate::real::Real;
use crate::vec3::{is_finite, sub};

#[derive(Clone, Copy, Debug)]
pub(super) struct MagOffset<F: Real> {
    /// The estimate of b, sensor frame, in the magnetometer's unit.
    offset: V3<F>,
    /// Rotation time spent learning it (saturated at `tau_mag_s`).
    learned_s: Elapsed<F>,
    /// How long the corrected field has matched the reference without a break.
    matched_s: Elapsed<F>,
}

impl<F: Real> MagOffset<F> {
    pub(super) fn new() -> Self {
        Self {
            offset: [F::ZERO; 3],
            learned_s: Elapsed::zero(),
            matched_s: Elapsed::zero(),
        }
    }

    /// One step of the estimate while the raw field is refused and the sensor turns;
    /// `predicted` is the reference field at the estimated attitude, sensor frame.
    pub(super) fn learn(&mut self, mag: V3<F>, predicted: V3<F>, dt_s: F, p: &DecoupledParams<F>) {
        let d = sub(mag, predicted);
        if !is_finite(d) {
            return;
        }
        // Running mean first, so that a fresh disturbance is estimated within a few turns.
        let n = self.learned_s.s() / dt_s + F::ONE;
        let k = at_least(lowpass_gain(p.tau_mag_s, dt_s), F::ONE / n);
        lowpass(&mut self.offset, d, k);
        self.learned_s.add_up_to(dt_s, p.tau_mag_s);
    }

    /// The reading without the estimated offset, once the estimate has seen `tau_mag_s` of
    /// rotation.
    pub(super) fn corrected(&self, mag: V3<F>, p: &DecoupledParams<F>) -> Option<V3<F>> {
        (self.learned_s.s() >= p.tau_mag_s).then(|| sub(mag, self.offset))
    }

    /// Whether the corrected field may be used: it matched the reference (`matches`) for
    /// `mag_min_undisturbed_s` without a break.
    pub(super) fn confirm(&mut self, matches: bool, dt_s: F, p: &DecoupledParams<F>) -> bool {
        if matches {
            self.matched_s.add_up_to(dt_s, p.mag_min_undisturbed_s);
        } else {
            self.matched_s = Elapsed::zero();
        }
        self.matched_s.s() >= p.mag_min_undisturbed_s
    }
}
