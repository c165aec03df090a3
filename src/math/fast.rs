//! The crate's own fast backend: f32-only polynomial kernels with a proven (swept) error.

use super::hooks::Hooks;
use super::{fast_atan2, fast_sincos, fast_sqrt, Math};

/// Fast f32 kernels written for the Cortex-M4F: only f32 multiplies, adds, one division per
/// atan2 and integer bit operations, so nothing in them needs double precision (which the
/// M4F emulates in software).
///
/// Maximum errors, measured against `f64` evaluations of the same `f32` inputs by the sweeps
/// in `tests/backend_fast.rs` (every f32 in the stated ranges where feasible):
///
/// | function | method | max error |
/// |---|---|---|
/// | `atan2` | select-free reduction to atan on [−1, 1] + [5/4] minimax rational | < 1e-6 rad (absolute; 5.5e-7 measured) |
/// | `asin` | `atan2(x, sqrt((1 − x)(1 + x)))` as in [`Libm`](crate::Libm) | as atan2 + the input's conditioning |
/// | `sqrt` | bit-trick guess, two Newton steps, one correction (hardware `libm::sqrtf` on x86 SSE2 and AArch64) | ≤ 1 ulp |
/// | `inv_sqrt` | bit-trick guess, two Newton steps, one correction | ≤ 1 ulp over [1, 4) |
/// | `sin_cos` | Cody–Waite reduction by π/2 + minimax polynomials | ≈ 1e-7 for \|x\| ≤ 6433 rad |
///
/// The Euler extractions built on it stay within 2e-6 rad of the `f64` reference in every order
/// (the ANO pitch where |pitch| ≤ 85°), with the same gimbal-lock behaviour as [`Libm`](crate::Libm).
///
/// `Math<f64>` delegates to [`Libm`](crate::Libm): the f64 path is for host-side reference work, where
/// a fast approximation would only lose accuracy.
///
/// ```
/// use attitude::{Fast, Libm, Quaternion};
/// let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2).normalize_or_identity();
/// let fast = q.with_math::<Fast>().to_zyx_euler();
/// let libm = q.with_math::<Libm>().to_zyx_euler();
/// assert!((fast.yaw_rad - libm.yaw_rad).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fast;

impl Math<f32> for Fast {
    #[inline]
    fn sqrt(x: f32) -> f32 {
        fast_sqrt::sqrt(x)
    }
    #[inline]
    fn atan2(y: f32, x: f32) -> f32 {
        fast_atan2::atan2(y, x)
    }
    #[inline]
    fn asin(x: f32) -> f32 {
        // As in Libm: 1 − x is exact near ±1, so this is as well conditioned as asin itself.
        fast_atan2::atan2(x, fast_sqrt::sqrt((1.0 - x) * (1.0 + x)))
    }
    #[inline]
    fn sin_cos(x: f32) -> (f32, f32) {
        fast_sincos::sin_cos(x)
    }
}

impl Hooks<f32> for Fast {
    #[inline(always)]
    fn atan2_3(y: [f32; 3], x: [f32; 3]) -> [f32; 3] {
        // The hook's contract (lane 0 a half-angle tangent, lanes 1 and 2 validated) is exactly
        // what the shortcut kernel needs.
        let (t, [a1, a2]) = fast_atan2::atan_and_atan2_2(
            y[0],
            x[0],
            [y[1], y[2]],
            [x[1], x[2]],
            fast_atan2::finish_half_open,
        );
        [t, a1, a2]
    }
    #[inline(always)]
    fn atan2_2_asin(y: [f32; 2], x: [f32; 2], s: f32) -> [f32; 3] {
        // asin(s) = 2·atan(s / (1 + √(1 − s²))), a half-angle tangent in [−1, 1]; 1 − s is exact
        // near ±1, so this is as well conditioned as asin itself.
        // s ∈ (−1, 1) by the hook's contract, so (1 − s)(1 + s) ≥ 2^-24 is a positive normal.
        let c = fast_sqrt::sqrt_of_positive_normal((1.0 - s) * (1.0 + s));
        let (half, [a0, a1]) = fast_atan2::atan_and_atan2_2(s, 1.0 + c, y, x, fast_atan2::finish);
        [a0, a1, 2.0 * half]
    }
    #[inline]
    fn inv_sqrt(x: f32) -> f32 {
        fast_sqrt::inv_sqrt(x)
    }
}

// The f32-only kernels have nothing to offer in f64: reference accuracy there.
f64_through_libm!(Fast);

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{Fast, Hooks, Math};
    use std::println;

    fn ulps(got: f32, want: f32) -> u32 {
        (got.to_bits() as i64 - want.to_bits() as i64).unsigned_abs() as u32
    }

    /// Worst ulp error of sqrt and 1/sqrt over every `stride`-th f32 in [1, 4). (On x86 and
    /// AArch64 hosts `Fast::sqrt` is libm's hardware root; the Newton kernel the Cortex-M runs
    /// has its own unit tests in src/math/fast_sqrt.rs. `inv_sqrt` is the Newton kernel everywhere.) (one period of the
    /// bit trick, so it covers every mantissa pattern either exponent parity sees).
    fn sqrt_sweep(stride: u32) -> (u32, u32) {
        let (lo, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        let (mut ws, mut wi) = (0, 0);
        let mut b = lo;
        while b < hi {
            let x = f32::from_bits(b);
            let exact = (x as f64).sqrt();
            ws = ws.max(ulps(<Fast as Math<f32>>::sqrt(x), exact as f32));
            wi = wi.max(ulps(
                <Fast as Hooks<f32>>::inv_sqrt(x),
                (1.0 / exact) as f32,
            ));
            b += stride;
        }
        (ws, wi)
    }

    #[test]
    fn sqrt_within_1_ulp_and_inv_sqrt_within_2_ulp() {
        let (ws, wi) = sqrt_sweep(7);
        assert!(ws <= 1, "sqrt worst {ws} ulp");
        assert!(wi <= 2, "inv_sqrt worst {wi} ulp");
    }

    #[test]
    #[ignore = "exhaustive over [1, 4); run in release"]
    fn sqrt_and_inv_sqrt_for_every_f32_in_one_to_four() {
        let (ws, wi) = sqrt_sweep(1);
        println!("every f32 in [1, 4): sqrt worst {ws} ulp, inv_sqrt worst {wi} ulp");
        assert!(ws <= 1 && wi <= 2);
    }
}
