//! A time accumulator that loses no step: every filter timer (recovery, rest, magnetic gate,
//! disturbance duration) counts with it.
//!
//! A plain `t += dt` in f32 stops counting once dt falls below half an ulp of t: at 3 s for
//! dt < 1.2e-7 s, at 32768 s (9 h) for dt < 2 ms. The rounding error of each addition is
//! kept instead (the two-sum of Møller and Knuth) and added back with the next step, so the
//! sum is exact to one ulp of the total for any number of steps of any size.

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

    /// Adds `dt_s` (finite, ≥ 0) exactly.
    #[inline]
    pub(crate) fn add(&mut self, dt_s: F) {
        let y = dt_s + self.carry;
        let t = self.s + y;
        // Two-sum: the exact rounding error of s + y, whichever is larger.
        let z = t - self.s;
        self.carry = (self.s - (t - z)) + (y - z);
        self.s = t;
    }

    /// Adds `dt_s`, but never beyond `cap_s` (a timer that only needs to reach a threshold
    /// need not grow without bound).
    #[inline]
    pub(crate) fn add_up_to(&mut self, dt_s: F, cap_s: F) {
        self.add(dt_s);
        if self.s >= cap_s {
            *self = Self {
                s: cap_s,
                carry: F::ZERO,
            };
        }
    }

    /// Subtracts `dt_s` (finite, ≥ 0), never below zero.
    #[inline]
    pub(crate) fn sub_down_to_zero(&mut self, dt_s: F) {
        self.add(F::ZERO - dt_s);
        if self.s <= F::ZERO {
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
    fn caps_and_floors_hold() {
        let mut t = Elapsed::<f32>::zero();
        for _ in 0..100 {
            t.add_up_to(0.1, 1.5);
        }
        assert_eq!(t.s(), 1.5);
        for _ in 0..100 {
            t.sub_down_to_zero(0.1);
        }
        assert_eq!(t.s(), 0.0);
    }
}
