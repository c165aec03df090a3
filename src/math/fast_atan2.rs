//! f32-only four-quadrant arctangent for [`Fast`](super::Fast): a select-free reduction to
//! atan on [−1, 1] and a [5/4] minimax rational approximation.
//!
//! The first-quadrant angle of (|y|, |x|) is φ = π/4 + atan(u) with u = (|y| − |x|)/(|y| + |x|),
//! which always lies in [−1, 1], so no comparison or swap is needed before the one division.
//! atan(u) ≈ u·(a0 + a1·u² + a2·u⁴)/(1 + b1·u² + b2·u⁴), coefficients from
//! `tools/fit_fast_poly.py` (linear-programming minimax, 1.8e-7 rad before rounding to f32),
//! stored divided by b2 so that the denominator is monic (one multiply fewer per arctangent)
//! and then moved by at most 2 ulps each, so that atan(±1) is exactly ±π/4 in f32 (atan2(0, x)
//! is then exactly 0) and π/4 + atan(u) is never negative as evaluated (the test below); 3.9e-7
//! rad as evaluated in f32. The quadrant is then π − φ for x < 0 and the sign of y. The error
//! is absolute (a few 1e-7 rad also for tiny angles, which lose their relative accuracy); its
//! maximum against the f64 atan2 of the same inputs over every f32 ratio is measured in
//! `tests/backend_fast.rs`.

/// Numerator coefficients a0/b2, a1/b2, a2/b2.
const ATAN_P: [f32; 3] = [5.907_983_3, 3.856_368_3, 0.236_303_6];
/// Denominator coefficients b1/b2, 1/b2 (the u⁴ coefficient is 1).
const ATAN_Q: [f32; 2] = [5.825_226_3, 5.908_003_3];
const FRAC_PI_4: f32 = core::f32::consts::FRAC_PI_4;
const PI: f32 = core::f32::consts::PI;

/// atan(u) for u ∈ [−1, 1] (odd in u).
#[inline(always)]
pub(crate) fn atan_unit(u: f32) -> f32 {
    let s = u * u;
    let [a0, a1, a2] = ATAN_P;
    let [b1, b0] = ATAN_Q;
    let p = (a2 * s + a1) * s + a0;
    let q = (s + b1) * s + b0;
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

/// The angle of (|y|, x) in [0, π] from atan(u).
#[inline(always)]
fn upper_half_angle(x: f32, atan_u: f32) -> f32 {
    // φ ≥ 0 as evaluated too (u ≥ −1 since rounding keeps |y| − |x| ≤ |y| + |x|, and the test
    // below checks every f32 near −1), so π − φ never exceeds π.
    let phi = FRAC_PI_4 + atan_u;
    if x.to_bits() >> 31 != 0 {
        PI - phi
    } else {
        phi
    }
}

/// From atan(u) back to atan2(y, x).
#[inline(always)]
pub(crate) fn finish(y: f32, x: f32, atan_u: f32) -> f32 {
    let phi = upper_half_angle(x, atan_u);
    f32::from_bits(phi.to_bits() | (y.to_bits() & 0x8000_0000))
}

/// [`finish`] with −π mapped to π, for the Euler lanes that must lie in (−π, π]: −π needs
/// the angle π before the sign of y, so that sign is dropped exactly then (an integer compare
/// instead of a float compare and its flag transfer).
#[inline(always)]
pub(crate) fn finish_half_open(y: f32, x: f32, atan_u: f32) -> f32 {
    let phi = upper_half_angle(x, atan_u);
    let sign = if phi.to_bits() == PI.to_bits() {
        0
    } else {
        y.to_bits() & 0x8000_0000
    };
    f32::from_bits(phi.to_bits() | sign)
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

/// `(atan(t_y/t_x), [atan2(y[0], x[0]), atan2(y[1], x[1])])` for the Euler extractions once
/// they have validated their input: |t_y| ≤ t_x (a half-angle tangent, so no reduction and no
/// quadrant), and each (y, x) pair finite and not both zero (so no special-value test). The
/// pairs are [`atan2`]'s arithmetic, bit for bit, when `finish_pair` is [`finish`]; a (0, 0)
/// pair gives NaN instead of ±0.
#[inline(always)]
pub(crate) fn atan_and_atan2_2(
    t_y: f32,
    t_x: f32,
    y: [f32; 2],
    x: [f32; 2],
    finish_pair: fn(f32, f32, f32) -> f32,
) -> (f32, [f32; 2]) {
    let (u0, _) = reduce(y[0], x[0]);
    let (u1, _) = reduce(y[1], x[1]);
    (
        atan_unit(t_y / t_x),
        [
            finish_pair(y[0], x[0], atan_unit(u0)),
            finish_pair(y[1], x[1], atan_unit(u1)),
        ],
    )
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

#[cfg(test)]
mod tests {
    use super::{atan_unit, FRAC_PI_4};

    #[test]
    fn first_quadrant_angle_is_never_negative() {
        // Near u = −1, π/4 + atan(u) is a difference of nearly equal values; from −0.99 on it
        // exceeds 5e-3, far above any rounding.
        let mut u = -1.0f32;
        while u < -0.99 {
            let phi = FRAC_PI_4 + atan_unit(u);
            assert!(phi >= 0.0, "π/4 + atan({u:e}) = {phi:e}");
            u = f32::from_bits(u.to_bits() - 1);
        }
        assert_eq!(FRAC_PI_4 + atan_unit(-1.0), 0.0);
    }
}
