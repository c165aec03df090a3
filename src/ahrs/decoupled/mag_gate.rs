//! Magnetic disturbance detection: is this magnetometer sample Earth's field, and how much may
//! it correct the heading?
//!
//! Earth's field is the same vector everywhere in a room, so its norm and its dip angle (the
//! angle below the horizontal, seen in the inclination-corrected frame) are constant. A nearby
//! magnet or steel changes at least one of them. The gate compares both with a *reference*
//! and answers with a [`MagUse`].
//!
//! Where the reference comes from is the heart of a cold start: the first sample may well be
//! disturbed (a car roof, a laptop, a steel bench), so it is never trusted by itself. A
//! *candidate* field is followed instead, and becomes the reference only once it has stayed
//! consistent for `mag_new_first_s` (later: `mag_new_s`) of rotation at
//! `mag_new_gyro_rad_s`, slower rotation counting in proportion (the angle turned decides): a
//! homogeneous field looks the same from every attitude, a local disturbance does not stay
//! consistent while the sensor turns and moves.
//!
//! Before any confirmation the first steady field is the provisional reference; a different
//! one replaces it after more rotation, or, at rest, once it has stayed consistent for
//! `mag_new_s`: so a wrong field seen at the start (a stuck gyro, a tilted accelerometer, a
//! magnet since removed) delays the true one by at most that long.
//!
//! A sample that matches the reference is trusted only after the match has lasted
//! `mag_min_undisturbed_s`: a disturbance that turns with the sensor sweeps its norm and dip
//! through Earth's values by chance, for a moment at a time, and must not pass at full gain.
//!
//! While there is no reference, or while the field has been refused for longer than
//! `mag_max_rejection_s` in total (a budget that refills at twice the rate while undisturbed),
//! the magnetometer still corrects the heading at `mag_fallback_gain` times the normal gain:
//! then the gyro alone would let the heading drift without bound, and a field that is wrong
//! only part of the time still averages towards north.

use super::kernels::{at_least, lowpass_gain, nan};
use super::params::DecoupledParams;
use crate::ahrs::elapsed::{Elapsed, ShortTimer};
use crate::math::Math;
use crate::real::{positive_finite, Real};

/// 1/τ of the low-pass on the norm and dip that the gate compares (τ = 0.05 s). Not a tuning
/// knob: its only job is noise. A MEMS magnetometer reads Earth's ~50 µT with 0.1–0.5 µT of
/// noise (≤ 1 %), against a band of `mag_norm_rel` (10 %) and `mag_dip_rad` (10°); averaging
/// the 5–50 samples of 0.05 s (100 Hz–1 kHz) keeps that noise from toggling the decision at
/// the band's edge. It stays a tenth of `mag_min_undisturbed_s` and shorter than the
/// 0.1–0.3 s in which a magnet carried past at hand speed changes the field, and each sample
/// is judged too, so the smoothing never lets the start of a disturbance through. Longer
/// would blur one disturbance into the next; shorter would not average the noise.
const MAG_LOWPASS_PER_S: u32 = 20;

/// What the gate lets a magnetometer sample do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MagUse {
    /// Earth's field, undisturbed for long enough: the full heading gain.
    Used,
    /// No reference has been confirmed yet (start-up): the reduced gain.
    Unconfirmed,
    /// Disturbed, but refused for so long that the reduced gain is the lesser evil.
    Fallback,
    /// Disturbed (or a match too short to trust): the heading is left to the gyro.
    Disturbed,
    /// The field minus the learned sensor-fixed offset matches the reference (see
    /// `mag_offset`): the full gain.
    Offset,
    /// The field is (almost) vertical in the inclination-corrected frame: it has no bearing.
    NoHorizontal,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct NormDip<F: Real> {
    pub(super) norm: F,
    /// The horizontal (≥ 0) and vertical components: they give the dip angle without an
    /// atan2 (see [`NormDip::close_to`]) and the field vector of a reference without sin/cos.
    pub(super) horizontal: F,
    pub(super) vertical: F,
}

impl<F: Real> NormDip<F> {
    /// The field as a vector in ENU, pointing north (and down for a negative vertical).
    fn nav(self) -> [F; 3] {
        [F::ZERO, self.horizontal, self.vertical]
    }

    /// The dip test compares h·h_r + v·v_r with |m|·|m_r|, so the norm and the horizontal part
    /// must agree far better than `mag_dip_rad` tolerates: both are roots through the refined
    /// inverse square root, as `math::refined_sqrt` takes them. With Micromath's own square root
    /// a field equal to the reference failed the test (cos Δdip 0.964, as for 15°). Without
    /// `refined_sqrt`'s test for zero, which cost the update 42 instructions on the M4F here:
    /// every caller has `horizontal2` > 0 (`judge` and `set_reference` check it; for `matches`
    /// a zero gives NaN, which matches nothing).
    fn of<M: Math<F>>(mag_nav: [F; 3], horizontal2: F) -> Self {
        let norm2 = horizontal2 + mag_nav[2] * mag_nav[2];
        Self {
            norm: norm2 * M::inv_sqrt(norm2),
            horizontal: horizontal2 * M::inv_sqrt(horizontal2),
            vertical: mag_nav[2],
        }
    }

    fn follow(&mut self, x: NormDip<F>, k: F) {
        self.norm += k * (x.norm - self.norm);
        self.horizontal += k * (x.horizontal - self.horizontal);
        self.vertical += k * (x.vertical - self.vertical);
    }

    /// Norm within `mag_norm_rel` and dip within `mag_dip_rad` of `r`. Both dips lie in
    /// [−90°, 90°] (horizontal ≥ 0), so their difference is at most 180°, where the cosine
    /// falls monotonically: |Δdip| ≤ `mag_dip_rad` ⇔ cos Δdip = (h·h_r + v·v_r)/(|m|·|m_r|)
    /// ≥ `cos_dip_max`, with no atan2 per sample.
    fn close_to(&self, r: &NormDip<F>, p: &DecoupledParams<F>, cos_dip_max: F) -> bool {
        (self.norm - r.norm).abs() <= p.heading.mag_norm_rel * r.norm
            && self.horizontal * r.horizontal + self.vertical * r.vertical
                >= cos_dip_max * self.norm * r.norm
    }
}

/// A [`NormDip`] or none, in the 12 bytes of one (an `Option` takes 16): none is a NaN norm,
/// which no field the gate holds can have, since each is a sample (finite, from a finite
/// nonzero horizontal part), the set reference (checked finite), a restored one (checked
/// finite) or a low-pass of such values.
#[derive(Clone, Copy, Debug)]
pub(super) struct Slot<F: Real>(NormDip<F>);

impl<F: Real> Slot<F> {
    /// No field.
    pub(super) fn none() -> Self {
        Self(NormDip {
            norm: nan(),
            horizontal: F::ZERO,
            vertical: F::ZERO,
        })
    }

    /// The field `n` (finite).
    pub(super) fn some(n: NormDip<F>) -> Self {
        Self(n)
    }

    /// The field, if there is one.
    #[inline]
    pub(super) fn get(&self) -> Option<NormDip<F>> {
        (!self.0.norm.is_nan()).then_some(self.0)
    }

    /// The field, if there is one, to change in place.
    #[inline]
    fn get_mut(&mut self) -> Option<&mut NormDip<F>> {
        (!self.0.norm.is_nan()).then_some(&mut self.0)
    }
}

/// The reference: a confirmed field, else the provisional one (the last steady field the
/// heading used before any confirmation), else none, in the 12 bytes of one [`NormDip`]. The
/// provisional field matters only while nothing is confirmed, and a confirmed reference is
/// never taken back (only a restart clears it), so one slot holds both: a provisional field
/// as its norm negated (every norm the gate holds is positive, see [`Slot`]), none as a NaN
/// norm. Telling a confirmed reference apart is one comparison (`norm ≥ 0`, false for NaN), as
/// telling a field from none is.
#[derive(Clone, Copy, Debug)]
pub(super) struct Reference<F: Real>(NormDip<F>);

impl<F: Real> Reference<F> {
    /// No field.
    pub(super) fn none() -> Self {
        Self(Slot::none().0)
    }

    /// The confirmed reference `n` (finite, positive norm).
    pub(super) fn confirmed(n: NormDip<F>) -> Self {
        Self(n)
    }

    /// The field of `slot` as the provisional reference, or none (a NaN norm stays NaN when
    /// negated: no branch).
    #[inline]
    pub(super) fn provisional(slot: Slot<F>) -> Self {
        Self(NormDip {
            norm: -slot.0.norm,
            ..slot.0
        })
    }

    /// The confirmed reference, if there is one.
    #[inline]
    pub(super) fn get(&self) -> Option<NormDip<F>> {
        (self.0.norm >= F::ZERO).then_some(self.0)
    }

    /// The confirmed reference, if there is one, to change in place.
    #[inline]
    fn get_mut(&mut self) -> Option<&mut NormDip<F>> {
        (self.0.norm >= F::ZERO).then_some(&mut self.0)
    }

    /// Whether no reference is confirmed (a provisional one may be held).
    #[inline]
    fn is_none(&self) -> bool {
        self.get().is_none()
    }

    /// The provisional reference, if one is held (none once a reference is confirmed).
    #[inline]
    pub(super) fn get_provisional(&self) -> Option<NormDip<F>> {
        (self.0.norm < F::ZERO).then_some(NormDip {
            norm: -self.0.norm,
            ..self.0
        })
    }

    /// The confirmed reference, else the provisional one.
    #[inline]
    fn best(&self) -> Option<NormDip<F>> {
        (!self.0.norm.is_nan()).then_some(NormDip {
            norm: self.0.norm.abs(),
            ..self.0
        })
    }
}

#[derive(Clone, Copy, Debug)]
pub(super) struct MagGate<F: Real> {
    pub(super) current: Slot<F>,
    /// The confirmed reference, or before it the provisional one.
    pub(super) reference: Reference<F>,
    /// While a reference is confirmed: how long the field has matched it without a break.
    /// The gate is *disturbed* (see [`MagGate::disturbed`]) until it reaches
    /// `mag_min_undisturbed_s`, where it saturates. Before that no field can match, the time
    /// would stay 0, and the provisional field's rotation time takes its place: the rotation
    /// time during which the provisional field stayed consistent (a new steady field replaces
    /// it once it has stayed consistent during more rotation), dead once a reference is
    /// confirmed, which is never taken back. Two timers in one word.
    pub(super) undisturbed_s: ShortTimer<F>,
    pub(super) candidate: Slot<F>,
    /// Rotation time during which the candidate has stayed consistent, saturated at
    /// `mag_new_s` or `mag_new_first_s` (20 s by default: without a carry a step at 2 kHz
    /// is rounded by at most 0.24 %, see `ShortTimer`; the word went to the offset fit).
    pub(super) candidate_s: ShortTimer<F>,
    /// Time (rotating or not) it has stayed consistent. Not saturated: it is only compared
    /// with `mag_min_undisturbed_s` and `settled_s`, which any value beyond them passes
    /// alike, and it keeps its carry, so it counts exactly for as long as a field stays; a cap
    /// would cost a stored `settled_s` (or 12 instructions an update to compute it).
    pub(super) candidate_age_s: Elapsed<F>,
    /// Rejection time spent from the budget `mag_max_rejection_s`, saturated there (60 s by
    /// default: without a carry a step at 2 kHz is rounded by at most 0.4 %, see
    /// `ShortTimer`, and the budget is a minute's scale, not a clock; the carry's word went
    /// to the offset fit).
    pub(super) rejected_s: ShortTimer<F>,
    /// cos(`mag_dip_rad`), −1 from 180° on: the dip test without a per-sample cosine.
    pub(super) cos_dip_max: F,
}

impl<F: Real> MagGate<F> {
    pub(super) fn new<M: Math<F>>(p: &DecoupledParams<F>) -> Self {
        let cos_dip_max = if p.heading.mag_dip_rad < F::PI {
            M::sin_cos(p.heading.mag_dip_rad).1
        } else {
            -F::ONE
        };
        Self {
            current: Slot::none(),
            reference: Reference::none(),
            undisturbed_s: ShortTimer::zero(),
            candidate: Slot::none(),
            candidate_s: ShortTimer::zero(),
            candidate_age_s: Elapsed::zero(),
            rejected_s: ShortTimer::zero(),
            cos_dip_max,
        }
    }

    /// `false` once the match with the confirmed reference has lasted
    /// `mag_min_undisturbed_s`: the timer saturates there exactly, and every writer that
    /// clears the state sets it to 0 (a refused field) or to the threshold (a reference set or
    /// adopted), so the flag it replaced is this comparison. (Before a confirmation the timer
    /// holds the provisional field's time.)
    #[inline]
    pub(super) fn disturbed(&self, p: &DecoupledParams<F>) -> bool {
        self.reference.is_none() || self.undisturbed_s.s() < p.heading.mag_min_undisturbed_s
    }

    /// The rotation time during which the provisional field stayed consistent (while no
    /// reference is confirmed; see `undisturbed_s`).
    #[inline]
    pub(super) fn provisional_s(&self) -> F {
        self.undisturbed_s.s()
    }

    /// Before any confirmation, the first steady field stays the provisional reference: a
    /// different steady field, at rest, is just as unproven, and a sudden change is more
    /// likely a magnet coming close than Earth's field coming back. Rotation decides: a
    /// field that stays consistent during more rotation than the provisional one (and at
    /// least `mag_min_undisturbed_s` of it) replaces it (see `judge`).
    fn like_provisional(
        &self,
        current: NormDip<F>,
        sample: NormDip<F>,
        p: &DecoupledParams<F>,
    ) -> bool {
        let cos = self.cos_dip_max;
        self.reference.get_provisional().map_or(true, |r| {
            current.close_to(&r, p, cos) && sample.close_to(&r, p, cos)
        })
    }

    /// The confirmed reference, else the provisional one.
    fn best_reference(&self) -> Option<NormDip<F>> {
        self.reference.best()
    }

    /// The best reference as a field vector in ENU (pointing north and down).
    pub(super) fn reference_nav(&self) -> Option<[F; 3]> {
        self.best_reference().map(NormDip::nav)
    }

    /// The confirmed reference as a field vector in ENU, if there is one.
    pub(super) fn confirmed_nav(&self) -> Option<[F; 3]> {
        self.reference.get().map(NormDip::nav)
    }

    /// Makes `field_nav` (finite, with a horizontal part) the confirmed reference, matched
    /// from now on: a reference saved before a reboot.
    pub(super) fn set_reference<M: Math<F>>(
        &mut self,
        field_nav: [F; 3],
        horizontal2: F,
        p: &DecoupledParams<F>,
    ) {
        self.confirm(NormDip::of::<M>(field_nav, horizontal2), p);
    }

    /// Makes the smoothed field the gate last judged the confirmed reference, matched from now
    /// on; `false` (nothing changed) before the first field.
    pub(super) fn adopt_current(&mut self, p: &DecoupledParams<F>) -> bool {
        let Some(c) = self.current.get() else {
            return false;
        };
        self.confirm(c, p);
        true
    }

    /// `r` as the confirmed reference, matched from now on, with no candidate beside it.
    fn confirm(&mut self, r: NormDip<F>, p: &DecoupledParams<F>) {
        self.reference = Reference::confirmed(r);
        self.candidate = Slot::none();
        self.undisturbed_s.set(p.heading.mag_min_undisturbed_s);
    }

    /// How long the field has been refused, less twice the time it was used since (the
    /// rejection budget spent).
    pub(super) fn refused_s(&self) -> F {
        self.rejected_s.s()
    }

    /// Whether one field vector (inclination-corrected frame) matches the best reference.
    pub(super) fn matches<M: Math<F>>(&self, mag_nav: [F; 3], p: &DecoupledParams<F>) -> bool {
        let Some(r) = self.best_reference() else {
            return false;
        };
        let horizontal2 = mag_nav[0] * mag_nav[0] + mag_nav[1] * mag_nav[1];
        NormDip::of::<M>(mag_nav, horizontal2).close_to(&r, p, self.cos_dip_max)
    }

    /// Judges one sample `mag_nav` (already rotated into the inclination-corrected frame,
    /// finite, nonzero). `rate2_rad2_s2` is the squared low-passed rotation rate.
    pub(super) fn judge<M: Math<F>>(
        &mut self,
        mag_nav: [F; 3],
        rate2_rad2_s2: F,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) -> MagUse {
        let horizontal2 = mag_nav[0] * mag_nav[0] + mag_nav[1] * mag_nav[1];
        if !positive_finite(horizontal2) {
            return MagUse::NoHorizontal;
        }
        let sample = NormDip::of::<M>(mag_nav, horizontal2);
        let current = match self.current.get_mut() {
            Some(c) => {
                // dt/(τ + dt) with τ = 1/20 s, as 20·dt/(1 + 20·dt): no f64 constant.
                let x = dt_s * F::from_u32(MAG_LOWPASS_PER_S);
                c.follow(sample, x / (F::ONE + x));
                *c
            }
            None => {
                self.current = Slot::some(sample);
                sample
            }
        };
        let k_ref = lowpass_gain(p.heading.tau_mag_ref_s, dt_s);

        // Both the smoothed value and the sample itself must agree with the reference: the
        // low-pass alone would let the first samples of a sudden disturbance through.
        let cos = self.cos_dip_max;
        let matches = match self.reference.get() {
            Some(r) => {
                let matches = current.close_to(&r, p, cos) && sample.close_to(&r, p, cos);
                if !matches {
                    self.undisturbed_s = ShortTimer::zero();
                }
                matches
            }
            // Nothing to match: the timer holds the provisional field's time.
            None => false,
        };
        // `disturbed(p)`, kept in a local: only this function and `watch_candidate` change
        // the timer it reads.
        let mut disturbed = true;
        if matches {
            self.undisturbed_s
                .add_up_to(dt_s, p.heading.mag_min_undisturbed_s);
            disturbed = self.undisturbed_s.s() < p.heading.mag_min_undisturbed_s;
            if !disturbed {
                if let Some(r) = self.reference.get_mut() {
                    // Follow a slow change of the place (walking to another room).
                    r.follow(current, k_ref);
                }
            }
        }

        // While the reference matches, a candidate would only follow the same field. It is
        // needed again once the field differs, and then starts from the field seen.
        if disturbed {
            disturbed = !self.watch_candidate(current, rate2_rad2_s2, dt_s, k_ref, p);
        } else {
            self.candidate = Slot::none();
        }

        // A field that has not even stayed the same for `mag_min_undisturbed_s` is certainly
        // not Earth's (that one changes only with the place): never used. A steady one is, at
        // the reduced gain, when nothing better exists.
        let steady = self.candidate_age_s.s() >= p.heading.mag_min_undisturbed_s;
        if !disturbed {
            // The budget refills at twice the rate it is spent: it runs out only when the
            // field is refused more than two thirds of the time. The fallback is for a field
            // that is wrong most of the time (else the heading would rest on the gyro for
            // minutes); one that is Earth's a third of the time or more corrects the heading
            // at full gain whenever it matches, and that is worth more than a reduced gain on
            // every sample. Not a tuning knob: `mag_max_rejection_s` sets the time scale.
            self.rejected_s.sub_down_to_zero(F::TWO * dt_s);
            return MagUse::Used;
        }
        if steady && self.reference.is_none() {
            // A different steady field replaces the provisional one after more rotation, or,
            // at rest (where rotation cannot decide), once it has stayed consistent for
            // `mag_new_s` (`settled_s`): the provisional field is itself unproven, and a wrong
            // one from the start (a stuck gyro, a tilted accelerometer, a magnet that went
            // away) must not lock the true one out until a rotation comes. A magnet brought
            // close at rest for less than that is refused; one that stays is used only at
            // the reduced gain until rotation decides. The candidate itself must differ: a
            // sample that does while the smoothed field has not caught up yet is not a new
            // field, only a doubtful sample.
            // Evaluated lazily: the start runs through here every sample.
            let replaces = || {
                let by_rotation = self.candidate_s.s()
                    > at_least(self.provisional_s(), p.heading.mag_min_undisturbed_s);
                let resting =
                    rate2_rad2_s2 < p.heading.mag_new_gyro_rad_s * p.heading.mag_new_gyro_rad_s;
                by_rotation
                    || (resting
                        && self.candidate_age_s.s() >= Self::settled_s(p)
                        && match (self.reference.get_provisional(), self.candidate.get()) {
                            (Some(old), Some(c)) => !c.close_to(&old, p, cos),
                            _ => false,
                        })
            };
            if self.like_provisional(current, sample, p) || replaces() {
                self.reference = Reference::provisional(self.candidate);
                self.undisturbed_s.set(self.candidate_s.s());
                return MagUse::Unconfirmed;
            }
        }
        if self.rejected_s.s() < p.heading.mag_max_rejection_s {
            self.rejected_s
                .add_up_to(dt_s, p.heading.mag_max_rejection_s);
            MagUse::Disturbed
        } else {
            MagUse::Fallback
        }
    }

    /// How long the candidate must stay consistent at rest to replace the provisional field:
    /// the longest confirmation time (`mag_new_s`, `mag_new_first_s` or
    /// `mag_min_undisturbed_s`). Computed where it is needed, at rest with a steady field
    /// before any confirmation, never per sample.
    fn settled_s(p: &DecoupledParams<F>) -> F {
        at_least(
            at_least(p.heading.mag_new_s, p.heading.mag_new_first_s),
            p.heading.mag_min_undisturbed_s,
        )
    }

    /// Follows a field that differs from the reference and adopts it once it has stayed
    /// consistent during enough rotation: `true` when it did (the gate is no longer
    /// disturbed). Inlined: it runs on every disturbed sample (the whole start), and its one
    /// caller holds the fields it compares in registers.
    #[inline(always)]
    fn watch_candidate(
        &mut self,
        current: NormDip<F>,
        rate2_rad2_s2: F,
        dt_s: F,
        k_ref: F,
        p: &DecoupledParams<F>,
    ) -> bool {
        let cos = self.cos_dip_max;
        let Some(c) = self
            .candidate
            .get_mut()
            .filter(|c| current.close_to(c, p, cos))
        else {
            self.candidate = Slot::some(current);
            self.candidate_s = ShortTimer::zero();
            self.candidate_age_s = Elapsed::zero();
            return false;
        };
        self.candidate_age_s.add(dt_s);
        let full2 = p.heading.mag_new_gyro_rad_s * p.heading.mag_new_gyro_rad_s;
        let still2 = p.bias.rest_gyro_rad_s * p.bias.rest_gyro_rad_s;
        if rate2_rad2_s2 >= still2 && rate2_rad2_s2 > F::ZERO {
            let turned_s = if rate2_rad2_s2 >= full2 {
                dt_s
            } else {
                dt_s * rate_fraction(rate2_rad2_s2 / full2)
            };
            // The rotation counts as time at `mag_new_gyro_rad_s`: what confirms a field is
            // the angle it stayed consistent through, so a drone yawing at 5 °/s confirms one
            // in four times the time, not never. Saturated: a field seen for an hour is not
            // more confirmed than one seen for a minute.
            self.candidate_s.add_up_to(
                turned_s,
                at_least(p.heading.mag_new_s, p.heading.mag_new_first_s),
            );
        }
        c.follow(current, k_ref);
        let needed_s = if self.reference.is_none() {
            p.heading.mag_new_first_s
        } else {
            p.heading.mag_new_s
        };
        // Only called while disturbed (`judge`).
        if self.candidate_s.s() >= needed_s {
            self.reference = Reference::confirmed(*c);
            self.undisturbed_s.set(p.heading.mag_min_undisturbed_s);
            return true;
        }
        false
    }
}

/// √x for x = (|ω|/`mag_new_gyro_rad_s`)² in (0, 1): two of Heron's steps from (1 + x)/2,
/// divisions and adds only (a square-root kernel there spilled the gate's registers; the cost
/// of each is in `docs/estimation.md`). Exact at 1, within 1 % from x = 0.1 (6 °/s at the
/// defaults), 3 % at 1/16, and above the root below that: it counts rotation at the rest
/// threshold (x = 0.01) as 15 % of full instead of 10 %.
#[inline(always)]
fn rate_fraction<F: Real>(x: F) -> F {
    let g = (F::ONE + x) * F::HALF;
    let g = (g + x / g) * F::HALF;
    (g + x / g) * F::HALF
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_fraction_is_the_root_where_it_counts_and_never_below_it() {
        assert_eq!(rate_fraction(1.0f32), 1.0);
        let mut x = 0.01f32;
        while x < 1.0 {
            let (got, root) = (rate_fraction(x), x.sqrt());
            assert!(got >= root * 0.999_99 && got <= 1.0, "{x}: {got} vs {root}");
            if x >= 0.1 {
                assert!(got <= root * 1.011, "{x}: {got} vs {root}");
            }
            x *= 1.01;
        }
        assert!(rate_fraction(0.01f32) < 0.151);
    }

    #[test]
    fn one_reference_slot_tells_confirmed_provisional_and_none_apart() {
        let n = NormDip {
            norm: 44.7f32,
            horizontal: 20.0,
            vertical: -40.0,
        };
        let none = Reference::<f32>::none();
        assert!(none.get().is_none() && none.get_provisional().is_none());
        assert!(none.best().is_none() && none.is_none());
        let provisional = Reference::provisional(Slot::some(n));
        assert!(provisional.get().is_none() && provisional.is_none());
        let p = provisional.get_provisional().expect("provisional");
        assert_eq!((p.norm, p.horizontal, p.vertical), (44.7, 20.0, -40.0));
        assert_eq!(provisional.best().map(|b| b.norm), Some(44.7));
        // An absent candidate makes no provisional reference.
        assert!(Reference::<f32>::provisional(Slot::none()).best().is_none());
        let confirmed = Reference::confirmed(n);
        assert!(confirmed.get_provisional().is_none() && !confirmed.is_none());
        assert_eq!(confirmed.get().map(|c| c.norm), Some(44.7));
        assert_eq!(confirmed.best().map(|c| c.norm), Some(44.7));
    }
}
