//! Where the inclination and the heading are in their start: a running mean of what was seen,
//! or the normal low-pass.

use crate::real::Real;

/// The start phase of one correction (inclination or heading), in one `u32` (an enum of a
/// count and a unit variant takes two):
///
/// - *counting*: started from measurements, `n` samples seen. While 1/(n+1) is larger than
///   the low-pass gain, the estimate is their running mean (the best one from what was seen);
///   after that the low-pass takes over by itself.
/// - *set* (`u32::MAX`): set from outside (`set_quaternion`, `set_heading`): the value is
///   trusted, and the low-pass continues from it at its normal gain, never as a running mean
///   that the next sample would replace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct StartPhase(u32);

/// The largest count: it saturates one below the mark of *set*. In f32 both round to 2³², so
/// nothing changes; in f64 the count is 1 short after 4·10⁹ samples, 50 days at 1 kHz, where
/// the running mean weighs 2.3·10⁻¹⁰ either way.
const COUNT_MAX: u32 = u32::MAX - 1;

impl StartPhase {
    /// No sample seen yet (the state of `new`, `reset`, and after gyro saturation).
    pub(super) const FRESH: Self = StartPhase(0);

    /// Set from outside.
    pub(super) const SET: Self = StartPhase(u32::MAX);

    /// Counting, `n` samples seen (saturated at `COUNT_MAX`).
    pub(super) fn counting(n: u32) -> Self {
        StartPhase(n.min(COUNT_MAX))
    }

    /// The samples seen while counting; `None` once set from outside.
    pub(super) fn count(self) -> Option<u32> {
        (self != Self::SET).then_some(self.0)
    }

    /// The running-mean count n + 1 of this sample, if the mean still weighs more than the
    /// low-pass gain `k_lp` (k_lp·(n+1) < 1, without a division).
    #[inline]
    pub(super) fn mean_count<F: Real>(self, k_lp: F) -> Option<F> {
        let n = self.count()?;
        let count = F::from_u32(n) + F::ONE;
        (k_lp * count < F::ONE).then_some(count)
    }

    /// One more sample seen.
    #[inline]
    pub(super) fn advance(&mut self) {
        if self.0 < COUNT_MAX {
            self.0 += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_phase_stays_set_and_a_count_never_becomes_it() {
        let mut set = StartPhase::SET;
        set.advance();
        assert_eq!(set.count(), None);
        assert_eq!(set.mean_count(0.0f32), None);
        let mut full = StartPhase::counting(u32::MAX);
        assert_eq!(full.count(), Some(COUNT_MAX));
        full.advance();
        assert_eq!(full.count(), Some(COUNT_MAX));
        let mut fresh = StartPhase::FRESH;
        assert_eq!(fresh.mean_count(0.5f32), Some(1.0));
        fresh.advance();
        // k·(n+1) = 0.5·2 is not below 1: the low-pass takes over.
        assert_eq!(fresh.mean_count(0.5f32), None);
    }
}
