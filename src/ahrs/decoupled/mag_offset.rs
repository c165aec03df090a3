//! A magnet that turns with the sensor (a battery, a motor, a speaker next to the IMU) adds a
//! constant vector to every reading in the *sensor* frame: m = Cᵀ·m_earth + b. Its norm and
//! dip sweep through Earth's values as the sensor turns, so the gate refuses it most of the
//! time and lets chance matches through. Instead, b is estimated like a hard-iron offset: the
//! difference between the reading and the field the reference predicts at the estimated
//! attitude. That difference is b plus a term from the attitude error, which turns with the
//! sensor and averages out while it rotates; at rest nothing is learned (there it would
//! absorb the heading error itself). So the average runs over the angle turned, not over
//! time: below `mag_new_gyro_rad_s` a step counts in proportion to the rate, and learning the
//! offset takes the same half turn (`tau_mag_s` at 20 °/s by default) at any speed. A drone
//! yawing at 3–8 °/s (whose motors add a field fixed to the sensor) learns it in one to two
//! minutes; a learner that counted time would average over too small an angle to separate
//! b from the heading error, and one that waited for 20 °/s would never learn. The corrected field m − b is used once it has matched
//! the reference for `mag_min_undisturbed_s`. A disturbance fixed in the room does not turn
//! with the sensor: its b keeps changing, the corrected field keeps failing the gate.

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, nan, V3};
use super::params::DecoupledParams;
use crate::ahrs::elapsed::ShortTimer;
use crate::real::Real;
use crate::vec3::{dot, is_finite, sub};

#[derive(Clone, Copy, Debug)]
pub(super) struct MagOffset<F: Real> {
    /// The estimate of b, sensor frame, in the magnetometer's unit.
    pub(super) offset: V3<F>,
    /// Learning done, as the time it takes at `mag_new_gyro_rad_s` (the angle turned over
    /// that rate; saturated at `tau_mag_s`, the heading's time constant, seconds: short enough
    /// for a timer without carry, see `ShortTimer`).
    pub(super) learned_s: ShortTimer<F>,
    /// How long the corrected field has matched the reference without a break.
    pub(super) matched_s: ShortTimer<F>,
    /// The previous reading `observe` saw, or NaN before the first (an `Option` would take
    /// 4 bytes more; a reading that reaches here passed the sample gate, so it is finite).
    last: V3<F>,
}

impl<F: Real> MagOffset<F> {
    pub(super) fn new() -> Self {
        Self {
            offset: [F::ZERO; 3],
            learned_s: ShortTimer::zero(),
            matched_s: ShortTimer::zero(),
            last: [nan(); 3],
        }
    }

    /// The previous reading `observe` saw (`None` before the first).
    pub(super) fn last(&self) -> Option<V3<F>> {
        (!self.last[0].is_nan()).then_some(self.last)
    }

    /// Sets what [`last`](Self::last) returns (a reading: finite).
    pub(super) fn set_last(&mut self, last: Option<V3<F>>) {
        self.last = last.unwrap_or([nan(); 3]);
    }

    /// One step of the estimate while the raw field is refused and the sensor turns at
    /// `rate_rad_s`; `predicted` is the reference field at the estimated attitude, sensor
    /// frame.
    pub(super) fn learn(
        &mut self,
        mag: V3<F>,
        predicted: V3<F>,
        rate_rad_s: F,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) {
        let d = sub(mag, predicted);
        if !is_finite(d) {
            return;
        }
        // The angle turned, as time at `mag_new_gyro_rad_s` (see the module's docs); a rate
        // below it implies that rate is positive, so the quotient is finite.
        let full = p.heading.mag_new_gyro_rad_s;
        let dt_s = if rate_rad_s < full {
            dt_s * (rate_rad_s / full)
        } else {
            dt_s
        };
        // Running mean first, so that a fresh disturbance is estimated within a few turns.
        let n = self.learned_s.s() / dt_s + F::ONE;
        let k = at_least(lowpass_gain(p.heading.tau_mag_s, dt_s), F::ONE / n);
        lowpass(&mut self.offset, d, k);
        // An offset beyond the range of a magnetometer axis could not have been measured:
        // each axis is bounded by the gate's largest field, whatever the samples were.
        let max = p.gate.max_mag_ut;
        for b in self.offset.iter_mut() {
            *b = at_most(at_least(*b, -max), max);
        }
        self.learned_s.add_up_to(dt_s, p.heading.tau_mag_s);
    }

    /// Whether a refused reading can teach the offset: it did not jump from the previous
    /// one `observe` saw by more than the rotation can turn it (|Δm| ≤ |ω|·dt·|m|) plus
    /// `mag_norm_rel` of its norm. A magnet fixed to the sensor is constant in this frame; a
    /// reading that jumps is garbage or a field changing in the room, and teaches nothing, so
    /// one bad sample cannot move the estimate by its own size. `rate2_rad2_s2` is the
    /// squared rotation rate.
    pub(super) fn observe(
        &mut self,
        mag: V3<F>,
        rate2_rad2_s2: F,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) -> bool {
        let last = core::mem::replace(&mut self.last, mag);
        if last[0].is_nan() {
            return false;
        }
        let jump = sub(mag, last);
        // (a + b)² ≤ 2a² + 2b²: a bound without a square root.
        let allowed2 = F::TWO
            * (rate2_rad2_s2 * dt_s * dt_s + p.heading.mag_norm_rel * p.heading.mag_norm_rel)
            * dot(last, last);
        dot(jump, jump) <= allowed2
    }

    /// The estimate of the sensor-fixed offset (sensor frame, the magnetometer's unit).
    #[cfg(test)]
    pub(super) fn offset(&self) -> V3<F> {
        self.offset
    }

    /// The reading without the estimated offset, once the estimate has seen `tau_mag_s` of
    /// rotation.
    pub(super) fn corrected(&self, mag: V3<F>, p: &DecoupledParams<F>) -> Option<V3<F>> {
        (self.learned_s.s() >= p.heading.tau_mag_s).then(|| sub(mag, self.offset))
    }

    /// Whether the corrected field may be used: it matched the reference (`matches`) for
    /// `mag_min_undisturbed_s` without a break.
    pub(super) fn confirm(&mut self, matches: bool, dt_s: F, p: &DecoupledParams<F>) -> bool {
        if matches {
            self.matched_s
                .add_up_to(dt_s, p.heading.mag_min_undisturbed_s);
        } else {
            self.matched_s = ShortTimer::zero();
        }
        self.matched_s.s() >= p.heading.mag_min_undisturbed_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offset_stays_within_the_range_of_a_magnetometer() {
        let p = DecoupledParams::<f32>::default();
        let mut b = MagOffset::<f32>::new();
        let predicted = [0.0, 20.0, -40.0];
        // Readings that pass the gate but jump: refused. Then a steady huge reading (what a
        // gate with its limit raised could pass): learned, but bounded per axis.
        for i in 0..1000 {
            let m = if i % 2 == 0 {
                [4000.0, -3000.0, 0.0]
            } else {
                [-10.0, 2.0, 3.0]
            };
            if b.observe(m, 1.0, 0.01, &p) {
                b.learn(m, predicted, 1.0, 0.01, &p);
            }
        }
        assert_eq!(b.offset(), [0.0; 3], "jumping readings taught the offset");
        for _ in 0..1000 {
            let m = [1e19, -1e19, 1e19];
            if b.observe(m, 1.0, 0.01, &p) {
                b.learn(m, predicted, 1.0, 0.01, &p);
            }
        }
        let max = p.gate.max_mag_ut;
        let o = b.offset();
        assert!(o.iter().all(|x| x.abs() <= max), "{o:?}");
        assert!(o[0] == max && o[1] == -max, "{o:?}");
    }
}
