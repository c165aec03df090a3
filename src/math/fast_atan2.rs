//! f32-only four-quadrant arctangent for [`Fast`](super::Fast): octant reduction and a degree-15
//! odd minimax polynomial.
//!
//! |y| and |x| are ordered so that t = min/max lies in [0, 1] (one division), atan(t) is the
//! polynomial t·P(t²) (coefficients from `tools/fit_fast_poly.py`, Remez on the absolute error,
//! 3.7e-8 rad before and 6.7e-8 rad after rounding the coefficients to f32), and the octant is
//! restored with π/2 − r, π − r and the sign of y. The measured maximum error against the f64
//! atan2 of the same f32 inputs is in `tests/backend_fast.rs` (every f32 t in [0, 1] plus
//! random (y, x) pairs over all quadrants and magnitudes).

/// Coefficients c0..c7 of atan(t) ≈ t·(c0 + c1·t² + … + c7·t¹⁴) on t ∈ [0, 1].
const ATAN_C: [f32; 8] = [
    0.999_999_34,
    -0.333_298_6,
    0.199_465_66,
    -0.139_086_29,
    0.096_421_97,
    -0.055_912_327,
    0.021_862_958,
    -0.004_054_567,
];

/// π/2 and π split into a head (the f32 nearest) and the rounding error of that head, so that
/// π/2 − r and π − r round once instead of carrying the constant's own error (4.4e-8 and 8.7e-8).
const FRAC_PI_2_HI: f32 = core::f32::consts::FRAC_PI_2;
const FRAC_PI_2_LO: f32 = -4.371_139e-8;
const PI_HI: f32 = core::f32::consts::PI;
const PI_LO: f32 = -8.742_278e-8;

/// atan(t) for t ∈ [0, 1].
#[inline(always)]
pub(crate) fn atan_unit(t: f32) -> f32 {
    let s = t * t;
    let [c0, c1, c2, c3, c4, c5, c6, c7] = ATAN_C;
    // Horner in s; seven multiply-adds.
    let p = c7;
    let p = p * s + c6;
    let p = p * s + c5;
    let p = p * s + c4;
    let p = p * s + c3;
    let p = p * s + c2;
    let p = p * s + c1;
    let p = p * s + c0;
    t * p
}

/// atan2(y, x) in [−π, π], IEEE conventions for zeros, infinities and NaN.
#[inline]
pub(crate) fn atan2(y: f32, x: f32) -> f32 {
    let ax = f32::from_bits(x.to_bits() & 0x7fff_ffff);
    let ay = f32::from_bits(y.to_bits() & 0x7fff_ffff);
    let steep = ay > ax;
    let (num, den) = if steep { (ax, ay) } else { (ay, ax) };
    let t = num / den;
    // 0/0 and ∞/∞ (and NaN input) are the only ways to get a NaN quotient.
    #[allow(clippy::eq_op)]
    if t != t {
        return atan2_special(y, x);
    }
    let mut r = atan_unit(t);
    if steep {
        r = (FRAC_PI_2_HI - r) + FRAC_PI_2_LO;
    }
    if x.to_bits() >> 31 != 0 {
        r = (PI_HI - r) + PI_LO;
    }
    f32::from_bits(r.to_bits() | (y.to_bits() & 0x8000_0000))
}

/// The cold cases: NaN input, both zero, both infinite.
#[cold]
fn atan2_special(y: f32, x: f32) -> f32 {
    #[allow(clippy::eq_op)]
    if y != y || x != x {
        return f32::NAN;
    }
    let negative_x = x.to_bits() >> 31 != 0;
    let r = if ax_is_zero(x) {
        // atan2(±0, +0) = ±0, atan2(±0, −0) = ±π.
        if negative_x {
            core::f32::consts::PI
        } else {
            0.0
        }
    } else if negative_x {
        // Both infinite: ±3π/4 or ±π/4.
        3.0 * core::f32::consts::FRAC_PI_4
    } else {
        core::f32::consts::FRAC_PI_4
    };
    f32::from_bits(r.to_bits() | (y.to_bits() & 0x8000_0000))
}

#[inline]
fn ax_is_zero(x: f32) -> bool {
    x.to_bits() & 0x7fff_ffff == 0
}
