//! Where the inclination and the heading are in their start: a running mean of what was seen,
//! or the normal low-pass.

use crate::real::Real;

/// The start phase of one correction (inclination or heading), in one `u16` (an enum of a
/// count and a unit variant takes two; the filter's two phases share a word):
///
/// - *counting*: started from measurements, `n` samples seen. While 1/(n+1) is larger than
///   the low-pass gain, the estimate is their running mean (the best one from what was seen);
///   after that the low-pass takes over by itself.
/// - *set* (`u16::MAX`): set from outside (`set_quaternion`, `set_heading`): the value is
///   trusted, and the low-pass continues from it at its normal gain, never as a running mean
///   that the next sample would replace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct StartPhase(u16);

/// The largest count, one below the mark of *set*: one sample more and the phase is *set*, so
/// the running mean ends there whatever the low-pass gain (with no compare of its own on the
/// path of every sample). By then it weighs a sample 1.5·10⁻⁵, and the low-pass that takes
/// over weighs one less than that (its gain was still below the mean's), so the hand-over is
/// as smooth as the one the gain makes. It comes first only where τ/2 exceeds 65 534 samples
/// (the inclination's 3 s beyond 44 kHz, the heading's 9 s beyond 7 kHz) and in a heading
/// start that sees no steady field for that long (gain 0: the mean of the doubtful fields
/// then stays the heading until one is seen, as a mean of ever more of them would).
const COUNT_MAX: u16 = u16::MAX - 1;

impl StartPhase {
    /// No sample seen yet (the state of `new`, `reset`, and after gyro saturation).
    pub(super) const FRESH: Self = StartPhase(0);

    /// Set from outside.
    pub(super) const SET: Self = StartPhase(u16::MAX);

    /// Counting, `n` samples seen (saturated at `COUNT_MAX`).
    pub(super) fn counting(n: u32) -> Self {
        StartPhase(n.min(u32::from(COUNT_MAX)) as u16)
    }

    /// The samples seen while counting; `None` once set from outside.
    pub(super) fn count(self) -> Option<u32> {
        (self != Self::SET).then_some(u32::from(self.0))
    }

    /// The running-mean count n + 1 of this sample, if the mean still weighs more than the
    /// low-pass gain `k_lp` (k_lp·(n+1) < 1, without a division).
    #[inline]
    pub(super) fn mean_count<F: Real>(self, k_lp: F) -> Option<F> {
        let n = self.count()?;
        let count = F::from_u32(n) + F::ONE;
        (k_lp * count < F::ONE).then_some(count)
    }

    /// One more sample seen: past `COUNT_MAX`, *set* (the mean is over).
    #[inline]
    pub(super) fn advance(&mut self) {
        if self != &Self::SET {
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
        assert_eq!(full.count(), Some(u32::from(COUNT_MAX)));
        assert_eq!(full.mean_count(0.0f32), Some(f32::from(u16::MAX)));
        // One more and the mean is over, even at a gain of 0.
        full.advance();
        assert_eq!(full, StartPhase::SET);
        assert_eq!(full.mean_count(0.0f32), None);
        let mut fresh = StartPhase::FRESH;
        assert_eq!(fresh.mean_count(0.5f32), Some(1.0));
        fresh.advance();
        // k·(n+1) = 0.5·2 is not below 1: the low-pass takes over.
        assert_eq!(fresh.mean_count(0.5f32), None);
    }
}
