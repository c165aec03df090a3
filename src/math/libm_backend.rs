//! The reference backend: the `libm` crate (a port of musl), correctly rounded or within 1 ulp.

use super::hooks::Hooks;
use super::Math;

/// The `libm` crate: reference accuracy.
///
/// One deviation, for the Cortex-M4F: `libm::asinf` evaluates |x| ≥ 0.5 in `f64`, which that
/// core can only emulate in software, so `Math<f32>::asin` is computed as
/// `atan2f(x, sqrtf((1 − x)(1 + x)))` instead. `1 − x` is exact near ±1 (Sterbenz), so this form
/// is as accurate there as `asinf` itself (checked by a dense sweep in the tests).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Libm;

impl Math<f32> for Libm {
    #[inline]
    fn sqrt(x: f32) -> f32 {
        libm::sqrtf(x)
    }
    #[inline]
    fn atan2(y: f32, x: f32) -> f32 {
        libm::atan2f(y, x)
    }
    #[inline]
    fn asin(x: f32) -> f32 {
        libm::atan2f(x, libm::sqrtf((1.0 - x) * (1.0 + x)))
    }
    #[inline]
    fn sin_cos(x: f32) -> (f32, f32) {
        libm::sincosf(x)
    }
}

// libm is correctly rounded already: the defaults (1/sqrt, three atan2) are its best.
impl Hooks<f32> for Libm {}
impl Hooks<f64> for Libm {}

impl Math<f64> for Libm {
    #[inline]
    fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline]
    fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    #[inline]
    fn asin(x: f64) -> f64 {
        libm::asin(x)
    }
    #[inline]
    fn sin_cos(x: f64) -> (f64, f64) {
        libm::sincos(x)
    }
}

#[cfg(test)]
mod tests {
    use super::{Libm, Math};

    #[test]
    fn asin_f32_via_atan2_matches_f64_asin_densely() {
        // Every 97th f32 in [0, 1] plus every f32 in the last 2^16 below 1: the ill-conditioned end.
        let one = 1.0f32.to_bits();
        // Worst error in units of f32 epsilon relative to the result's magnitude.
        let mut worst = 0.0f64;
        let mut check = |x: f32| {
            for x in [x, -x] {
                let got = <Libm as Math<f32>>::asin(x) as f64;
                let want = libm::asin(x as f64);
                let scale = f32::EPSILON as f64 * want.abs().max(f32::MIN_POSITIVE as f64);
                worst = worst.max((got - want).abs() / scale);
            }
        };
        let mut b = 0u32;
        while b <= one {
            check(f32::from_bits(b));
            b += 97;
        }
        for b in one - (1 << 16)..=one {
            check(f32::from_bits(b));
        }
        assert!(worst <= 2.0, "worst asin error {worst} epsilons");
        assert!(<Libm as Math<f32>>::asin(1.5).is_nan());
    }
}
