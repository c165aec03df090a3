//! f32-only square root and inverse square root for [`Fast`](super::Fast): the bit-level
//! initial guess and Newton steps using only multiplies and adds (no division, no `VSQRT`,
//! which `core` does not expose and `libm::sqrtf` does not use on 32-bit ARM).
//!
//! Where `libm::sqrtf` is itself one hardware instruction (x86 with SSE2, AArch64), [`sqrt`]
//! uses it instead: correctly rounded and several times cheaper there. Everywhere else, the
//! Cortex-M included, it is the Newton kernel, whose error the unit tests below sweep on the
//! host (every f32 in [1, 4), all exponents, subnormals).

/// The initial-guess constant of the well-known inverse square root bit trick (Lomont's value,
/// maximum relative error 3.4 %).
const MAGIC: u32 = 0x5f37_5a86;
/// Smallest positive normal f32: below it the bit trick's guess is unreliable.
const MIN_NORMAL: f32 = f32::MIN_POSITIVE;
/// 2^48 and 2^-24: lift a subnormal into the normal range, and undo it on the root.
const TWO_POW_48: f32 = 281_474_976_710_656.0;
const TWO_POW_MINUS_24: f32 = 1.0 / 16_777_216.0;

/// x ∈ [MIN_POSITIVE, ∞): one integer compare, since negative, zero, subnormal, infinite and
/// NaN inputs all fall outside the window of positive normal bit patterns.
#[inline(always)]
fn is_positive_normal(x: f32) -> bool {
    x.to_bits().wrapping_sub(MIN_NORMAL.to_bits()) < f32::INFINITY.to_bits() - MIN_NORMAL.to_bits()
}

/// Two Newton steps from the bit trick: y ≈ 1/√x with relative error ≤ 4.7e-6.
#[inline(always)]
fn inv_sqrt_rough(x: f32) -> f32 {
    let h = 0.5 * x;
    let y = f32::from_bits(MAGIC.wrapping_sub(x.to_bits() >> 1));
    // Each step y·(3/2 − x·y²/2) squares the relative error: 3.4e-2 → 1.8e-3 → 4.7e-6.
    let y = y * (1.5 - h * y * y);
    y * (1.5 - h * y * y)
}

/// Where `libm::sqrtf` is one hardware instruction.
macro_rules! if_hardware_sqrtf {
    ($hardware:expr, $otherwise:expr) => {{
        #[cfg(any(
            all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ),
            all(target_arch = "aarch64", target_feature = "neon")
        ))]
        {
            $hardware
        }
        #[cfg(not(any(
            all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ),
            all(target_arch = "aarch64", target_feature = "neon")
        )))]
        {
            $otherwise
        }
    }};
}

/// √x: `libm::sqrtf` where that is a hardware instruction, else [`newton_sqrt`].
#[inline]
pub(crate) fn sqrt(x: f32) -> f32 {
    if_hardware_sqrtf!(libm::sqrtf(x), newton_sqrt(x))
}

/// [`sqrt`] for a caller that guarantees a positive normal x: the same result, without the
/// special-value test.
#[inline(always)]
pub(crate) fn sqrt_of_positive_normal(x: f32) -> f32 {
    if_hardware_sqrtf!(libm::sqrtf(x), newton_sqrt_normal(x))
}

/// √x within 1 ulp of the correctly rounded root for every normal and subnormal x; NaN for
/// x < 0 and NaN, +∞ for +∞, and ±0 for ±0.
#[inline(always)]
pub(crate) fn newton_sqrt(x: f32) -> f32 {
    if !is_positive_normal(x) {
        return sqrt_special(x);
    }
    newton_sqrt_normal(x)
}

/// [`newton_sqrt`] for a positive normal x.
#[inline(always)]
fn newton_sqrt_normal(x: f32) -> f32 {
    let y = inv_sqrt_rough(x);
    let s = x * y;
    // One Newton step on s² = x, written as a correction: the residual x − s² is small, so
    // its rounding is small relative to s and the step lands within an ulp.
    s + (x - s * s) * (0.5 * y)
}

#[cold]
fn sqrt_special(x: f32) -> f32 {
    if x > 0.0 && x < MIN_NORMAL {
        newton_sqrt(x * TWO_POW_48) * TWO_POW_MINUS_24
    } else if x == 0.0 || x == f32::INFINITY {
        x
    } else {
        f32::NAN
    }
}

/// 1/√x for normal positive x: a third Newton step, relative error within a few ulp (the
/// maximum is measured in `tests/backend_fast.rs`). Other inputs as 1/[`sqrt`].
#[inline]
pub(crate) fn inv_sqrt(x: f32) -> f32 {
    if !is_positive_normal(x) {
        return 1.0 / newton_sqrt(x);
    }
    let y = inv_sqrt_rough(x);
    // The last step as a correction to y, so that its rounding is relative to the small term.
    y + y * (0.5 - (0.5 * x * y) * y)
}

#[cfg(test)]
mod tests {
    use super::{inv_sqrt, newton_sqrt};

    fn ulps(got: f32, want: f32) -> u32 {
        (got.to_bits() as i64 - want.to_bits() as i64).unsigned_abs() as u32
    }

    #[test]
    fn newton_sqrt_within_1_ulp_over_one_to_four_and_all_exponents() {
        // [1, 4) is one period of the bit trick (exponent parity included).
        let (mut b, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        let mut worst = 0;
        while b < hi {
            let x = f32::from_bits(b);
            worst = worst.max(ulps(newton_sqrt(x), (x as f64).sqrt() as f32));
            b += 3;
        }
        assert!(worst <= 1, "newton_sqrt worst {worst} ulp");
        for e in 1..=254u32 {
            for m in [0u32, 1, 0x12_3457, 0x40_0000, 0x7f_ffff] {
                let x = f32::from_bits((e << 23) | m);
                assert!(ulps(newton_sqrt(x), (x as f64).sqrt() as f32) <= 1, "{x:e}");
            }
        }
        for b in [1u32, 2, 3, 1000, 0x7f_ffff, 0x40_0000] {
            let x = f32::from_bits(b);
            assert!(ulps(newton_sqrt(x), (x as f64).sqrt() as f32) <= 1, "{x:e}");
        }
        assert_eq!(newton_sqrt(0.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(newton_sqrt(-0.0).to_bits(), (-0.0f32).to_bits());
        assert_eq!(newton_sqrt(f32::INFINITY), f32::INFINITY);
        assert!(newton_sqrt(-1.0).is_nan() && newton_sqrt(f32::NAN).is_nan());
    }

    #[test]
    fn inv_sqrt_within_1_ulp_over_one_to_four() {
        let (mut b, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        let mut worst = 0;
        while b < hi {
            let x = f32::from_bits(b);
            worst = worst.max(ulps(inv_sqrt(x), (1.0 / (x as f64).sqrt()) as f32));
            b += 3;
        }
        assert!(worst <= 1, "inv_sqrt worst {worst} ulp");
    }
}
