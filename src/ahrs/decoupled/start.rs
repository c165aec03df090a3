//! Where the inclination and the heading are in their start: a running mean of what was seen,
//! or the normal low-pass.

use crate::real::Real;

/// The start phase of one correction (inclination or heading).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum StartPhase {
    /// Started from measurements: `n` samples seen. While 1/(n+1) is larger than the
    /// low-pass gain, the estimate is their running mean (the best one from what was seen);
    /// after that the low-pass takes over by itself.
    Counting(u32),
    /// Set from outside (`set_quaternion`, `set_heading`): the value is trusted, and the
    /// low-pass continues from it at its normal gain, never as a running mean that the next
    /// sample would replace.
    Set,
}

impl StartPhase {
    /// No sample seen yet (the state of `new`, `reset`, and after gyro saturation).
    pub(super) const FRESH: Self = StartPhase::Counting(0);

    /// The running-mean count n + 1 of this sample, if the mean still weighs more than the
    /// low-pass gain `k_lp` (k_lp·(n+1) < 1, without a division).
    #[inline]
    pub(super) fn mean_count<F: Real>(self, k_lp: F) -> Option<F> {
        match self {
            StartPhase::Counting(n) => {
                let count = F::from_u32(n) + F::ONE;
                (k_lp * count < F::ONE).then_some(count)
            }
            StartPhase::Set => None,
        }
    }

    /// One more sample seen.
    #[inline]
    pub(super) fn advance(&mut self) {
        if let StartPhase::Counting(n) = self {
            *n = n.saturating_add(1);
        }
    }
}
