//! f32-only four-quadrant arctangent for [`Fast`](super::Fast): a select-free reduction to
//! atan on [−1, 1] and a [5/4] minimax rational approximation.
//!
//! The first-quadrant angle of (|y|, |x|) is φ = π/4 + atan(u) with u = (|y| − |x|)/(|y| + |x|),
//! which always lies in [−1, 1], so no comparison or swap is needed before the one division.
//! atan(u) ≈ u·(a0 + a1·u² + a2·u⁴)/(1 + b1·u² + b2·u⁴), coefficients from
//! `tools/fit_fast_poly.py` (linear-programming minimax, 1.8e-7 rad before rounding to f32,
//! 3.4e-7 rad as evaluated in f32; atan(±1) is pinned to exactly ±π/4 in f32 so that atan2(0, x)
//! is exactly 0). The quadrant is then π − φ for x < 0 and the sign of y. The error is
//! absolute (a few 1e-7 rad also for tiny angles, which lose their relative accuracy); its
//! maximum against the f64 atan2 of the same inputs, 5.5e-7 rad over every f32 ratio, is
//! measured in `tests/backend_fast.rs`.

/// Numerator coefficients a0, a1, a2.
const ATAN_P: [f32; 3] = [0.999_996_7, 0.652_736_3, 0.039_997_2];
/// Denominator coefficients b1, b2 (b0 = 1).
const ATAN_Q: [f32; 2] = [0.985_989_03, 0.169_261_9];
const FRAC_PI_4: f32 = core::f32::consts::FRAC_PI_4;
const PI: f32 = core::f32::consts::PI;

/// atan(u) for u ∈ [−1, 1] (odd in u).
#[inline(always)]
pub(crate) fn atan_unit(u: f32) -> f32 {
    let s = u * u;
    let [a0, a1, a2] = ATAN_P;
    let [b1, b2] = ATAN_Q;
    let p = (a2 * s + a1) * s + a0;
    let q = (b2 * s + b1) * s + 1.0;
    u * p / q
}

#[inline(always)]
fn abs(v: f32) -> f32 {
    f32::from_bits(v.to_bits() & 0x7fff_ffff)
}

/// (u, |y| + |x|): the reduced argument and the denominator it was divided by.
#[inline(always)]
fn reduce(y: f32, x: f32) -> (f32, f32) {
    let (ay, ax) = (abs(y), abs(x));
    let den = ay + ax;
    ((ay - ax) / den, den)
}

/// From atan(u) back to atan2(y, x).
#[inline(always)]
fn finish(y: f32, x: f32, atan_u: f32) -> f32 {
    // φ ≥ 0 exactly; |·| removes a rounding excursion below 0 near u = −1, which would
    // otherwise take π − φ above π.
    let phi = abs(FRAC_PI_4 + atan_u);
    let phi = if x.to_bits() >> 31 != 0 {
        PI - phi
    } else {
        phi
    };
    f32::from_bits(phi.to_bits() | (y.to_bits() & 0x8000_0000))
}

/// `true` unless den is 0 (both inputs zero), ∞ (an infinite input or an overflowing sum) or
/// NaN: the cases the reduction cannot take. One integer compare.
#[inline(always)]
fn den_ok(den: f32) -> bool {
    den.to_bits().wrapping_sub(1) < f32::INFINITY.to_bits() - 1
}

/// atan2(y, x) in [−π, π], IEEE conventions for zeros, infinities and NaN.
#[inline]
pub(crate) fn atan2(y: f32, x: f32) -> f32 {
    let (u, den) = reduce(y, x);
    if !den_ok(den) {
        return atan2_special(y, x);
    }
    finish(y, x, atan_unit(u))
}

/// Three atan2 at once, as the Euler extractions need them: the same arithmetic as [`atan2`]
/// lane by lane (bit-identical results), with one test for all special cases.
#[inline(always)]
pub(crate) fn atan2_3(y: [f32; 3], x: [f32; 3]) -> [f32; 3] {
    let (u0, d0) = reduce(y[0], x[0]);
    let (u1, d1) = reduce(y[1], x[1]);
    let (u2, d2) = reduce(y[2], x[2]);
    // v·0 is NaN exactly when v is NaN or infinite: one test for 0/0 (NaN u), ∞ and NaN.
    // A false alarm (the three finite sums overflowing together) only takes the exact path.
    let probe = (u0 + u1 + u2 + (d0 + d1 + d2)) * 0.0;
    #[allow(clippy::eq_op)]
    if probe != probe {
        return [atan2(y[0], x[0]), atan2(y[1], x[1]), atan2(y[2], x[2])];
    }
    [
        finish(y[0], x[0], atan_unit(u0)),
        finish(y[1], x[1], atan_unit(u1)),
        finish(y[2], x[2], atan_unit(u2)),
    ]
}

/// The cold cases: NaN, both zero, an infinite input, or |y| + |x| overflowing.
#[cold]
fn atan2_special(y: f32, x: f32) -> f32 {
    #[allow(clippy::eq_op)]
    if y != y || x != x {
        return f32::NAN;
    }
    let (ay, ax) = (abs(y), abs(x));
    let phi = if ay == f32::INFINITY && ax == f32::INFINITY {
        FRAC_PI_4
    } else if ay == f32::INFINITY {
        2.0 * FRAC_PI_4
    } else if ax == f32::INFINITY || ay == 0.0 {
        0.0
    } else if ax == 0.0 {
        2.0 * FRAC_PI_4
    } else {
        // Finite but |y| + |x| overflowed: the angle does not change under exact scaling.
        let (u, _) = reduce(ay * 0.25, ax * 0.25);
        return finish(y, x, atan_unit(u));
    };
    finish(y, x, phi - FRAC_PI_4)
}
