//! The shared kernel of the textbook and Z-Y-X extractions: Tait–Bryan angles from four
//! half-angle components (Bernardes & Viollet 2022, as scipy uses it).
//!
//! Each order permutes the quaternion into (a, b, c, d) with a + ib = r₁·e^{i·hs} and
//! c + id = r₂·e^{i·hd}; then pitch = 2·atan2(r₂, r₁) − π/2, the first angle hs + hd and the
//! third hs − hd. The sums are taken as the argument of a complex product, which needs no
//! wrapping into (−π, π].

use crate::math::{half_open, Math};
use crate::quaternion::Quaternion;
use crate::real::Real;

/// The angles of q, radians, from the permutation (a, b, c, d) = `permute(q)` of its order,
/// handed to `build` as (heading-like first angle, pitch, roll-like third angle); all three 0
/// for a zero or non-finite q. Every path ends in `build`, so the result is written once,
/// straight into the caller's return slot.
///
/// The hot path validates with one range test, 2|q|² = a² + b² + c² + d² ∈ [ε, 1/ε] (NaN fails
/// it): there no product overflows and the smallest one compared, ε²·(2|q|²)², is a normal
/// number, so the angles are those of any power-of-two multiple of q. Anything else takes the
/// cold path, which rescales q by such a power of two or rejects it.
#[inline(always)]
pub(crate) fn tait_bryan<F, M, P, B, T>(q: &Quaternion<F>, permute: P, build: B) -> T
where
    F: Real,
    M: Math<F>,
    P: Fn(&Quaternion<F>) -> [F; 4] + Copy,
    B: Fn(F, F, F) -> T + Copy,
{
    let [a, b, c, d] = permute(q);
    let (n_ab, n_cd) = (a * a + b * b, c * c + d * d);
    let two_norm_sq = n_ab + n_cd;
    if two_norm_sq >= F::EPSILON && two_norm_sq * F::EPSILON <= F::ONE {
        in_range::<F, M, B, T>([a, b, c, d], n_ab, n_cd, build)
    } else {
        rescaled::<F, M, P, B, T>(q, permute, build)
    }
}

/// The cold path for a q outside the hot path's range: rescaled by a power of two so that
/// |q|² ∈ [2^-40, 2^40], where the kernel is as exact as in the hot range, or rejected.
#[cold]
#[inline(never)]
fn rescaled<F, M, P, B, T>(q: &Quaternion<F>, permute: P, build: B) -> T
where
    F: Real,
    M: Math<F>,
    P: Fn(&Quaternion<F>) -> [F; 4],
    B: Fn(F, F, F) -> T + Copy,
{
    let Ok((q, _)) = q.scaled_into_safe_range() else {
        return build(F::ZERO, F::ZERO, F::ZERO);
    };
    let [a, b, c, d] = permute(&q);
    in_range::<F, M, B, T>([a, b, c, d], a * a + b * b, c * c + d * d, build)
}

/// The angles for n_ab = a² + b² and n_cd = c² + d² whose products cannot over- or underflow.
#[inline(always)]
fn in_range<F, M, B, T>([a, b, c, d]: [F; 4], n_ab: F, n_cd: F, build: B) -> T
where
    F: Real,
    M: Math<F>,
    B: Fn(F, F, F) -> T,
{
    let two_norm_sq = n_ab + n_cd;
    // r₁·r₂ with one square root; cos(pitch) = 2·r₁·r₂ / 2|q|².
    let root = M::sqrt(n_ab * n_cd);
    if root <= F::EPSILON * two_norm_sq {
        return locked::<F, M, B, T>([a, b, c, d], n_ab, n_cd, root, build);
    }
    // pitch = 2·atan(tan(pitch/2)) with tan(pitch/2) = sin/(1 + cos) ∈ [−1, 1]: an arctangent
    // that needs no reduction and no quadrant. The other two lanes are not both zero here,
    // since (bc ± ad)² + (ac ∓ bd)² = r₁²·r₂² > 0, and every input is finite.
    let [half_pitch, first, third] = M::atan2_3(
        [n_cd - n_ab, b * c + a * d, b * c - a * d],
        [two_norm_sq + F::TWO * root, a * c - b * d, a * c + b * d],
    );
    build(first, F::TWO * half_pitch, third)
}

/// Pitch within 2ε of ±90° (cos(pitch) ≤ 2ε): the angle that is rounding noise is set to 0.
#[cold]
#[inline(never)]
fn locked<F, M, B, T>([a, b, c, d]: [F; 4], n_ab: F, n_cd: F, root: F, build: B) -> T
where
    F: Real,
    M: Math<F>,
    B: Fn(F, F, F) -> T,
{
    let (y, x) = if n_ab < n_cd {
        // Pitch near +90°: r₁ ≈ 0 leaves hs as rounding noise. With the third angle set to 0,
        // hs = hd and the first angle is 2·hd.
        (F::TWO * c * d, c * c - d * d)
    } else {
        // Pitch near −90°: hd is noise, the observable angle is 2·hs.
        (F::TWO * a * b, a * a - b * b)
    };
    let pitch = M::atan2(n_cd - n_ab, F::TWO * root);
    build(half_open(M::atan2(y, x)), pitch, F::ZERO)
}
