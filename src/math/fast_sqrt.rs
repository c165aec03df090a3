//! f32-only square root and inverse square root for [`Fast`](super::Fast): the bit-level
//! initial guess and Newton steps using only multiplies and adds (no division, no `VSQRT`,
//! which `core` does not expose and `libm::sqrtf` does not use on ARM).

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

/// √x; for every normal and subnormal x within 1 ulp of the correctly rounded root (checked
/// over every f32 in [1, 4) and a sweep of all exponents in `tests/backend_fast.rs`).
/// NaN for x < 0 and NaN, +∞ for +∞, and ±0 for ±0.
#[inline]
pub(crate) fn sqrt(x: f32) -> f32 {
    if !is_positive_normal(x) {
        return sqrt_special(x);
    }
    let y = inv_sqrt_rough(x);
    let s = x * y;
    // One Newton step on s² = x, written as a correction: the residual x − s² is small, so
    // its rounding is small relative to s and the step lands within an ulp.
    s + (x - s * s) * (0.5 * y)
}

#[cold]
fn sqrt_special(x: f32) -> f32 {
    if x > 0.0 && x < MIN_NORMAL {
        sqrt(x * TWO_POW_48) * TWO_POW_MINUS_24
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
        return 1.0 / sqrt(x);
    }
    let y = inv_sqrt_rough(x);
    // The last step as a correction to y, so that its rounding is relative to the small term.
    y + y * (0.5 - (0.5 * x * y) * y)
}
