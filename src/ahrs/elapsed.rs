//! A time accumulator that loses no step: every filter timer (recovery, rest, magnetic gate,
//! disturbance duration) counts with it.
//!
//! A plain `t += dt` in f32 stops counting once dt falls below half an ulp of t: at 3 s for
//! dt < 1.2e-7 s, at 32768 s (9 h) for dt < 2 ms. The rounding error of each addition is
//! kept instead and added back with the next step (compensated summation), so the sum is
//! exact to about one ulp of the total for any number of steps of any size.
//!
//! The error is taken with Fast2Sum (Dekker: 3 operations), not the 6 of the two-sum: it is
//! exact whenever the total is at least as large as the step, which is the only case in which
//! a step can be lost. A step larger than the total (the first steps, a jump of dt) adds at
//! most half an ulp of the new total; such a step at least doubles the total, so all of them
//! together stay within one ulp of it. A timer at its cap does not add at all.

use crate::real::Real;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Elapsed<F: Real> {
    /// The total, rounded.
    s: F,
    /// What rounding has not yet added to `s` (|carry| ≤ ulp(s)/2).
    carry: F,
}

impl<F: Real> Elapsed<F> {
    /// Zero.
    pub(crate) const fn zero() -> Self {
        Self {
            s: F::ZERO,
            carry: F::ZERO,
        }
    }

    /// The elapsed time, seconds.
    #[inline]
    pub(crate) fn s(&self) -> F {
        self.s
    }

    /// Adds `y` (the step plus the carry) and keeps the new carry: Fast2Sum, exact when
    /// |s| ≥ |y| (see the module docs for the other case).
    #[inline(always)]
    fn add_carried(&mut self, y: F) {
        let t = self.s + y;
        self.carry = y - (t - self.s);
        self.s = t;
    }

    /// Adds `dt_s` (finite, ≥ 0) exactly.
    #[inline]
    pub(crate) fn add(&mut self, dt_s: F) {
        self.add_carried(dt_s + self.carry);
    }

    /// Subtracts `dt_s` (finite, ≥ 0), never below zero.
    #[inline]
    pub(crate) fn sub_down_to_zero(&mut self, dt_s: F) {
        let y = self.carry - dt_s;
        // Above zero after the step means s > |y|: Fast2Sum is exact.
        if self.s + y > F::ZERO {
            self.add_carried(y);
        } else {
            *self = Self::zero();
        }
    }

    /// The total and the carry, for a saved state.
    #[inline]
    pub(crate) fn parts(&self) -> [F; 2] {
        [self.s, self.carry]
    }

    /// From `parts` (checked by the caller: finite, s ≥ 0).
    #[inline]
    pub(crate) fn from_parts([s, carry]: [F; 2]) -> Self {
        Self { s, carry }
    }

    /// Set to `s` exactly.
    #[inline]
    pub(crate) fn set(&mut self, s: F) {
        *self = Self { s, carry: F::ZERO };
    }
}

/// A timer that only runs up to a short cap (a few seconds), without the carry of [`Elapsed`]:
/// half the state. A plain f32 sum loses a step only when dt is below half an ulp of the
/// total, at most cap·2⁻²⁴: for a cap of 3 s that is 1.8·10⁻⁷ s (a 5.6 MHz sample rate), for
/// 0.5 s 3·10⁻⁸ s, far beyond any IMU (≤ 32 kHz). Below that the rounding of each step is at
/// most cap·2⁻²⁴/dt of it (0.56 % for 3 s at 32 kHz, 0.02 % at 1 kHz), so the cap is reached
/// within that fraction of the exact time. A timer that grows with the run, or whose cap is
/// minutes, keeps [`Elapsed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ShortTimer<F: Real> {
    s: F,
}

impl<F: Real> ShortTimer<F> {
    /// Zero.
    pub(crate) const fn zero() -> Self {
        Self { s: F::ZERO }
    }

    /// The elapsed time, seconds.
    #[inline]
    pub(crate) fn s(&self) -> F {
        self.s
    }

    /// Adds `dt_s` (finite, ≥ 0), but never beyond `cap_s`; at the cap it costs a
    /// comparison. Every caller passes the same cap at every call.
    #[inline]
    pub(crate) fn add_up_to(&mut self, dt_s: F, cap_s: F) {
        if self.s >= cap_s {
            return;
        }
        let t = self.s + dt_s;
        self.s = if t >= cap_s { cap_s } else { t };
    }

    /// Set to `s` exactly.
    #[inline]
    pub(crate) fn set(&mut self, s: F) {
        self.s = s;
    }

    /// Subtracts `dt_s` (finite, ≥ 0), never below zero.
    #[inline]
    pub(crate) fn sub_down_to_zero(&mut self, dt_s: F) {
        let t = self.s - dt_s;
        self.s = if t > F::ZERO { t } else { F::ZERO };
    }

    /// The total and a zero carry, the layout of [`Elapsed::parts`] for a saved state.
    #[inline]
    pub(crate) fn parts(&self) -> [F; 2] {
        [self.s, F::ZERO]
    }

    /// From `parts` of either timer (checked by the caller: finite, s ≥ 0): a carry is
    /// added to the total.
    #[inline]
    pub(crate) fn from_parts([s, carry]: [F; 2]) -> Self {
        Self { s: s + carry }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_steps_are_not_lost_in_f32() {
        // 1 ms steps at 9 h: half an ulp of 32768 s is 2 ms, a plain sum stopped there.
        let mut t = Elapsed::<f32>::zero();
        t.set(32768.0);
        for _ in 0..1000 {
            t.add(1e-3);
        }
        assert!((t.s() - 32769.0).abs() < 0.01, "{}", t.s());
        // 1e-7 s steps counted down from 3 s (half an ulp of 3 is 1.2e-7).
        let mut left = Elapsed::<f32>::zero();
        left.set(3.0);
        for _ in 0..1_000_000 {
            left.sub_down_to_zero(1e-7);
        }
        assert!((left.s() - 2.9).abs() < 1e-6, "{}", left.s());
    }

    #[test]
    fn steps_of_any_size_sum_to_within_an_ulp() {
        // Steps from 1e-9 s to 0.5 s in a fixed pseudo-random order, including steps far
        // larger than the total (where Fast2Sum is not exact): the sum stays within a few
        // ulp of the exact (f64) one.
        let mut t = Elapsed::<f32>::zero();
        let mut exact = 0.0f64;
        let mut x = 12345u32;
        for _ in 0..200_000 {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let dt =
                10f32.powi(-((x >> 28) as i32 % 10)) * 0.5 * ((x >> 8) & 0xFFFF) as f32 / 65536.0;
            t.add(dt);
            exact += f64::from(dt);
        }
        let ulp = f64::from(f32::EPSILON) * exact;
        let err = (f64::from(t.s()) + f64::from(t.carry) - exact).abs();
        assert!(
            err <= 2.0 * ulp,
            "error {err} s, ulp {ulp} s, total {exact} s"
        );
        assert!(
            (f64::from(t.s()) - exact).abs() <= ulp,
            "{} vs {exact}",
            t.s()
        );
    }

    #[test]
    fn a_capped_timer_stays_at_its_cap() {
        let mut t = ShortTimer::<f32>::zero();
        t.add_up_to(2.0, 1.5);
        assert_eq!(t.s(), 1.5);
        t.add_up_to(1e-3, 1.5);
        assert_eq!(t.s(), 1.5);
    }

    #[test]
    fn caps_and_floors_hold() {
        let mut t = ShortTimer::<f32>::zero();
        for _ in 0..100 {
            t.add_up_to(0.1, 1.5);
        }
        assert_eq!(t.s(), 1.5);
        for _ in 0..100 {
            t.sub_down_to_zero(0.1);
        }
        assert_eq!(t.s(), 0.0);
        let mut e = Elapsed::<f32>::zero();
        for _ in 0..15 {
            e.add(0.1);
        }
        for _ in 0..100 {
            e.sub_down_to_zero(0.1);
        }
        assert_eq!(e.s(), 0.0);
    }

    #[test]
    fn a_short_timer_reaches_its_cap_on_time_at_fast_sample_rates() {
        // 3 s at 32 kHz: 96000 steps of 1/32000 s, the cap reached within the bound of the
        // type's documentation (cap·2⁻²⁴/dt of the time: 0.56 %), and held there exactly.
        let dt = 1.0 / 32000.0f32;
        let mut t = ShortTimer::<f32>::zero();
        let mut steps = 0u32;
        while t.s() < 3.0 {
            t.add_up_to(dt, 3.0);
            steps += 1;
        }
        assert!((steps as f32 / 96000.0 - 1.0).abs() < 0.0056, "{steps}");
        t.add_up_to(dt, 3.0);
        assert_eq!(t.s(), 3.0);
        assert_eq!(
            ShortTimer::<f32>::from_parts([0.25, 0.125]).parts(),
            [0.375, 0.0]
        );
    }
}
