//! f32-only sine and cosine for [`Fast`](super::Fast) (used by `from_euler`): Cody–Waite
//! reduction by π/2 and minimax polynomials on [−π/4, π/4].
//!
//! k = round(x·2/π) and r = x − k·π/2, with π/2 split into three f32 parts P1 + P2 + P3
//! (P1 and P2 with at most 12 significant bits, so k·P1 and k·P2 are exact for |k| ≤ 4096 and
//! r carries no reduction error beyond rounding). sin r ≈ r·S(r²) (degree 7) and
//! cos r ≈ C(r²) (degree 8), coefficients from `tools/fit_fast_poly.py` (9.0e-9 and 2.7e-9
//! after rounding to f32). Accuracy is measured in `tests/backend_fast.rs`.

/// The three parts of π/2: P1 = 1.5703125 (8 bits), P2 (12 bits), P3 the f32 nearest the rest.
const P1: f32 = 1.570_312_5;
const P2: f32 = 4.837_513e-4;
const P3: f32 = 7.549_79e-8;
const FRAC_2_PI: f32 = core::f32::consts::FRAC_2_PI;
/// |x| up to which the reduction is as accurate as r's rounding: |k| ≤ 4096.
const REDUCTION_LIMIT: f32 = 6_433.0;

const SIN_C: [f32; 4] = [1.0, -0.166_666_37, 0.008_331_585, -0.000_194_621_17];
const COS_C: [f32; 5] = [1.0, -0.5, 0.041_666_616, -0.001_388_661_9, 2.437_993e-5];

#[inline(always)]
fn sin_cos_reduced(r: f32) -> (f32, f32) {
    let s = r * r;
    let [_, s1, s2, s3] = SIN_C;
    let sin = r + r * s * ((s3 * s + s2) * s + s1);
    let [_, c1, c2, c3, c4] = COS_C;
    let cos = 1.0 + s * (((c4 * s + c3) * s + c2) * s + c1);
    (sin, cos)
}

/// (sin x, cos x). Within a few 1e-8 of the exact values for |x| ≤ 6433 rad; beyond that
/// the reduction error grows with |x| (see `tests/backend_fast.rs`), and for |x| ≥ 2^20 the
/// argument is first reduced modulo the f32 value of 2π, which keeps the result on the unit
/// circle but not meaningful (an f32 that large does not resolve a turn anyway). NaN for NaN
/// and ±∞.
#[inline]
pub(crate) fn sin_cos(x: f32) -> (f32, f32) {
    let ax = f32::from_bits(x.to_bits() & 0x7fff_ffff);
    // Written as a range test so NaN also takes the cold path.
    if !(0.0..=REDUCTION_LIMIT).contains(&ax) {
        return sin_cos_wide(x);
    }
    sin_cos_core(x)
}

#[inline(always)]
fn sin_cos_core(x: f32) -> (f32, f32) {
    let half = f32::from_bits(0.5f32.to_bits() | (x.to_bits() & 0x8000_0000));
    // Truncation of x·2/π ± 0.5: round half away from zero. |x| bounded, so the cast is exact.
    let k = (x * FRAC_2_PI + half) as i32;
    let kf = k as f32;
    let r = ((x - kf * P1) - kf * P2) - kf * P3;
    let (s, c) = sin_cos_reduced(r);
    match k & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cold]
fn sin_cos_wide(x: f32) -> (f32, f32) {
    #[allow(clippy::eq_op)]
    if x != x || x == f32::INFINITY || x == f32::NEG_INFINITY {
        return (f32::NAN, f32::NAN);
    }
    let x = if f32::from_bits(x.to_bits() & 0x7fff_ffff) >= 1_048_576.0 {
        // Exact remainder (integer arithmetic in libm, no f64) by the f32 nearest 2π.
        libm::fmodf(x, core::f32::consts::TAU)
    } else {
        x
    };
    sin_cos_core(x)
}
