//! The shared kernel of the textbook and Z-Y-X extractions: Tait–Bryan angles from four
//! half-angle components (Bernardes & Viollet 2022, as scipy uses it).
//!
//! Each order permutes the quaternion into (a, b, c, d) with a + ib = r₁·e^{i·hs} and
//! c + id = r₂·e^{i·hd}; then pitch = 2·atan2(r₂, r₁) − π/2, the first angle hs + hd and the
//! third hs − hd. The sums are taken as the argument of a complex product, which needs no
//! wrapping into (−π, π].

use crate::math::Math;
use crate::real::Real;

/// (heading-like first angle, pitch, roll-like third angle), radians.
#[inline]
pub(crate) fn tait_bryan<F: Real, M: Math<F>>(a: F, b: F, c: F, d: F) -> (F, F, F) {
    let n_ab = a * a + b * b;
    let n_cd = c * c + d * d;
    // sin(pitch)·2|q|² = n_cd − n_ab and cos(pitch)·2|q|² = 2·r₁·r₂: the double-angle form of
    // 2·atan2(r₂, r₁) − π/2, with one square root instead of two.
    let root = M::sqrt(n_ab * n_cd);
    let lock = F::EPSILON * F::EPSILON;
    let locked_up = n_ab <= lock * n_cd;
    if locked_up || n_cd <= lock * n_ab {
        let (y, x) = if locked_up {
            // Pitch within 2ε of +90°: r₁ ≈ 0 leaves hs as rounding noise. With the third
            // angle set to 0, hs = hd and the first angle is 2·hd.
            (F::TWO * c * d, c * c - d * d)
        } else {
            // Pitch within 2ε of −90°: hd is noise, the observable angle is 2·hs.
            (F::TWO * a * b, a * a - b * b)
        };
        let pitch = M::atan2(n_cd - n_ab, F::TWO * root);
        return (half_open(M::atan2(y, x)), pitch, F::ZERO);
    }
    // One call for the three arctangents, so a backend can share work between them.
    let [pitch, first, third] = M::atan2_3(
        [n_cd - n_ab, b * c + a * d, b * c - a * d],
        [F::TWO * root, a * c - b * d, a * c + b * d],
    );
    (half_open(first), pitch, half_open(third))
}

/// Maps −π (what atan2 returns for a −0 numerator) to π, so results lie in (−π, π].
#[inline]
fn half_open<F: Real>(angle: F) -> F {
    if angle <= -F::PI {
        F::PI
    } else {
        angle
    }
}
