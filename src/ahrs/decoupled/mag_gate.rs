//! Magnetic disturbance detection: is this magnetometer sample Earth's field?
//!
//! Earth's field is the same vector everywhere in a room, so its norm and its dip angle (the
//! angle below the horizontal, seen in the inclination-corrected frame) are constant. A nearby
//! magnet or steel changes at least one of them. The gate keeps a reference norm and dip and
//! passes a sample only when both are close to it. A different field that stays consistent
//! while the sensor keeps turning for `mag_new_s` is adopted as the new reference (the start
//! may have been disturbed, or the sensor was carried to another place).

use super::params::DecoupledParams;
use super::vec3::{dot, lowpass_gain};
use crate::math::Math;
use crate::real::Real;

/// Time constant of the low-pass on the norm and dip that the gate compares: just enough to
/// keep magnetometer noise from toggling the decision.
const MAG_LOWPASS_TAU_S: f64 = 0.05;
/// Time constant with which a candidate reference follows the field it is watching.
const CANDIDATE_TAU_S: f64 = 1.0;

#[derive(Clone, Copy, Debug)]
struct NormDip<F: Real> {
    norm: F,
    dip_rad: F,
}

impl<F: Real> NormDip<F> {
    fn follow(&mut self, x: NormDip<F>, k: F) {
        self.norm += k * (x.norm - self.norm);
        self.dip_rad += k * (x.dip_rad - self.dip_rad);
    }

    fn close_to(&self, r: &NormDip<F>, p: &DecoupledParams<F>) -> bool {
        (self.norm - r.norm).abs() <= p.mag_norm_rel * r.norm
            && (self.dip_rad - r.dip_rad).abs() <= p.mag_dip_rad
    }
}

#[derive(Clone, Copy, Debug)]
pub(super) struct MagGate<F: Real> {
    current: Option<NormDip<F>>,
    reference: Option<NormDip<F>>,
    /// Samples that have updated the reference (for the running-mean start).
    reference_samples: u32,
    candidate: NormDip<F>,
    candidate_s: F,
}

impl<F: Real> MagGate<F> {
    pub(super) fn new() -> Self {
        let zero = NormDip {
            norm: F::ZERO,
            dip_rad: F::ZERO,
        };
        Self {
            current: None,
            reference: None,
            reference_samples: 0,
            candidate: zero,
            candidate_s: F::ZERO,
        }
    }

    /// Judges one sample `mag_nav` (already rotated into the inclination-corrected frame,
    /// finite, nonzero). Returns `true` when it may correct the heading.
    pub(super) fn accept<M: Math<F>>(
        &mut self,
        mag_nav: [F; 3],
        rate_rad_s: F,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) -> bool {
        let horizontal = M::sqrt(mag_nav[0] * mag_nav[0] + mag_nav[1] * mag_nav[1]);
        let sample = NormDip {
            norm: M::sqrt(dot(mag_nav, mag_nav)),
            dip_rad: M::atan2(mag_nav[2], horizontal),
        };
        let current = match self.current.as_mut() {
            Some(c) => {
                c.follow(sample, lowpass_gain(F::from_f64(MAG_LOWPASS_TAU_S), dt_s));
                *c
            }
            None => {
                self.current = Some(sample);
                sample
            }
        };
        let Some(reference) = self.reference.as_mut() else {
            self.reference = Some(current);
            self.reference_samples = 1;
            return true;
        };

        // Both the smoothed value and the sample itself must agree with the reference: the
        // low-pass alone would let the first samples of a sudden disturbance through.
        if current.close_to(reference, p) && sample.close_to(reference, p) {
            // Undisturbed: refine the reference, as a running mean at first, then with the
            // slow time constant so that a gradual change of the place is followed.
            let n = F::from_u32(self.reference_samples) + F::ONE;
            let k = lowpass_gain(p.tau_mag_ref_s, dt_s).max(F::ONE / n);
            reference.follow(current, k);
            self.reference_samples = self.reference_samples.saturating_add(1);
            self.candidate_s = F::ZERO;
            return true;
        }

        if current.close_to(&self.candidate, p) {
            self.candidate
                .follow(current, lowpass_gain(F::from_f64(CANDIDATE_TAU_S), dt_s));
            if rate_rad_s > p.mag_new_gyro_rad_s {
                self.candidate_s += dt_s;
            }
        } else {
            self.candidate = current;
            self.candidate_s = F::ZERO;
        }
        if self.candidate_s >= p.mag_new_s {
            *reference = self.candidate;
            self.reference_samples = 1;
            self.candidate_s = F::ZERO;
            return true;
        }
        false
    }
}
