//! The error of the `Fast` backend, proven by sweeps against `f64` evaluations of the same
//! `f32` inputs: its kernels (atan2, sqrt, inverse sqrt, sin/cos) and every Euler order.
//!
//! The exhaustive variants (every f32 in the range) are `#[ignore]`d because they take about a
//! minute in release: `cargo test --release --test backend_fast -- --include-ignored`.

mod common;

use attitude::{Fast, Libm, Math, Quaternion};
use attitude_eval::sweep;
use common::SplitMix;
use sweep::{ano_singularity_deg, measure_f32, sweep_quaternions, Order};

type F = Fast;

fn atan2_err(y: f32, x: f32) -> f64 {
    let got = <F as Math<f32>>::atan2(y, x) as f64;
    let want = libm::atan2(y as f64, x as f64);
    (got - want).abs()
}

/// Every `stride`-th f32 bit pattern in [0, 1], both as y/1 (the polynomial itself) and as
/// 1/x (the steep octant), in all four quadrants.
fn atan2_core_sweep(stride: u32) -> f64 {
    let one = 1.0f32.to_bits();
    let mut worst = 0.0f64;
    let mut b = 0u32;
    while b <= one {
        let t = f32::from_bits(b);
        for (sy, sx) in [(1.0f32, 1.0f32), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
            worst = worst.max(atan2_err(sy * t, sx));
            worst = worst.max(atan2_err(sy, sx * t));
        }
        b += stride;
    }
    worst
}

#[test]
fn atan2_within_1e6_rad_on_a_dense_sweep_of_ratios() {
    let worst = atan2_core_sweep(251);
    assert!(worst < 1e-6, "atan2 worst {worst:e} rad");
}

#[test]
#[ignore = "exhaustive: every f32 ratio in [0, 1]; run in release"]
fn atan2_within_1e6_rad_for_every_f32_ratio() {
    let worst = atan2_core_sweep(1);
    println!("atan2 worst over every f32 t in [0, 1], 4 quadrants, both octants: {worst:e} rad");
    assert!(worst < 1e-6, "atan2 worst {worst:e} rad");
}

#[test]
fn atan2_within_1e6_rad_for_random_pairs_of_all_magnitudes() {
    let mut rng = SplitMix(0x5eed_a77e);
    let mut worst = 0.0f64;
    for _ in 0..2_000_000 {
        let (y, x) = (rng.wide_f32(), rng.wide_f32());
        worst = worst.max(atan2_err(y, x));
    }
    assert!(worst < 1e-6, "atan2 worst {worst:e} rad");
}

#[test]
fn atan2_special_values_follow_ieee() {
    let a = |y: f32, x: f32| <F as Math<f32>>::atan2(y, x);
    let pi = core::f32::consts::PI;
    assert_eq!(a(0.0, 0.0).to_bits(), 0.0f32.to_bits());
    assert_eq!(a(-0.0, 0.0).to_bits(), (-0.0f32).to_bits());
    assert_eq!(a(0.0, -0.0), pi);
    assert_eq!(a(-0.0, -0.0), -pi);
    assert_eq!(a(0.0, -1.0), pi);
    assert_eq!(a(-0.0, -1.0), -pi);
    assert_eq!(a(1.0, 0.0), core::f32::consts::FRAC_PI_2);
    assert_eq!(
        a(f32::INFINITY, f32::INFINITY),
        core::f32::consts::FRAC_PI_4
    );
    assert_eq!(
        a(-f32::INFINITY, -f32::INFINITY),
        -3.0 * core::f32::consts::FRAC_PI_4
    );
    assert_eq!(a(1.0, f32::INFINITY), 0.0);
    assert_eq!(a(f32::INFINITY, 1.0), core::f32::consts::FRAC_PI_2);
    assert!(a(f32::NAN, 1.0).is_nan() && a(1.0, f32::NAN).is_nan());
}

fn ulps(got: f32, want: f32) -> u32 {
    (got.to_bits() as i64 - want.to_bits() as i64).unsigned_abs() as u32
}

// The [1, 4) sweeps of sqrt and inv_sqrt are unit tests in src/math/fast.rs: inv_sqrt is an
// internal kernel, not part of the public `Math` trait.

#[test]
fn sqrt_across_all_exponents_subnormals_and_specials() {
    let mut rng = SplitMix(7);
    for e in 1..=254u32 {
        for _ in 0..64 {
            let x = f32::from_bits((e << 23) | (rng.next() as u32 & 0x7f_ffff));
            let exact = (x as f64).sqrt() as f32;
            assert!(ulps(<F as Math<f32>>::sqrt(x), exact) <= 1, "sqrt({x:e})");
        }
    }
    for b in [1u32, 2, 3, 1000, 0x7f_ffff, 0x40_0000] {
        let x = f32::from_bits(b);
        let exact = (x as f64).sqrt() as f32;
        assert!(
            ulps(<F as Math<f32>>::sqrt(x), exact) <= 1,
            "sqrt of subnormal {x:e}"
        );
    }
    let s = <F as Math<f32>>::sqrt;
    assert_eq!(s(0.0).to_bits(), 0.0f32.to_bits());
    assert_eq!(s(-0.0).to_bits(), (-0.0f32).to_bits());
    assert_eq!(s(f32::INFINITY), f32::INFINITY);
    assert!(s(-1.0).is_nan() && s(f32::NAN).is_nan() && s(-f32::INFINITY).is_nan());
}

fn sin_cos_err(x: f32) -> f64 {
    let (s, c) = <F as Math<f32>>::sin_cos(x);
    let (ws, wc) = libm::sincos(x as f64);
    (s as f64 - ws).abs().max((c as f64 - wc).abs())
}

#[test]
fn sin_cos_within_2e7_for_angles_up_to_6433_rad() {
    let mut worst = 0.0f64;
    // Every 61st f32 bit pattern in [0, 6433], both signs.
    let (mut b, hi) = (0u32, 6433.0f32.to_bits());
    while b <= hi {
        let x = f32::from_bits(b);
        worst = worst.max(sin_cos_err(x)).max(sin_cos_err(-x));
        b += 61;
    }
    assert!(worst < 2e-7, "sin_cos worst {worst:e}");
}

#[test]
fn sin_cos_stays_on_the_unit_circle_for_huge_and_nan_for_non_finite() {
    for x in [1e4f32, 1e5, 1e6, 3e7, 1e20, f32::MAX, -f32::MAX] {
        let (s, c) = <F as Math<f32>>::sin_cos(x);
        assert!(
            (s * s + c * c - 1.0).abs() < 1e-5,
            "sin_cos({x:e}) = ({s}, {c})"
        );
    }
    // Moderately beyond the Cody–Waite range the reduction error grows only slowly.
    assert!(sin_cos_err(1e5) < 1e-5);
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let (s, c) = <F as Math<f32>>::sin_cos(x);
        assert!(s.is_nan() && c.is_nan());
    }
}

/// The bounds of the issue, in radians, for every order (ANO within its conditioned region).
const EULER_BOUND_RAD: f64 = 2e-6;

#[test]
fn every_euler_order_within_2e6_rad_of_the_f64_reference() {
    let qs = sweep_quaternions(30.0);
    for order in [Order::Textbook, Order::Zyx] {
        let w = measure_f32::<Fast>(&qs, order);
        assert!(w.pitch < EULER_BOUND_RAD, "{order:?} pitch {:e}", w.pitch);
        assert!(
            w.outer_all < EULER_BOUND_RAD,
            "{order:?} outer {:e}",
            w.outer_all
        );
        assert!(
            w.rebuilt < EULER_BOUND_RAD,
            "{order:?} rebuilt {:e}",
            w.rebuilt
        );
    }
    // ANO's pitch is asin of a rounded value and its roll and yaw are atan2s of sums that
    // cancel near its singularities (|T31| → 1 for roll and pitch, |T13| → 1 for yaw): ill-
    // conditioned for any backend. Away from them (both within sin 85°) the bound holds.
    let near: Vec<Quaternion<f32>> = qs
        .iter()
        .copied()
        .filter(|q| ano_singularity_deg(q) <= 85.0)
        .collect();
    assert!(near.len() > qs.len() / 2);
    let w = measure_f32::<Fast>(&near, Order::Ano);
    assert!(w.pitch < EULER_BOUND_RAD, "ANO pitch {:e}", w.pitch);
    assert!(
        w.outer_85 < EULER_BOUND_RAD,
        "ANO roll/yaw {:e}",
        w.outer_85
    );
}

#[test]
fn fast_errors_stay_close_to_libm_errors() {
    // The fast kernels add at most 5e-7 rad to what f32 rounding already costs with libm
    // (their atan2 error is absolute, ≈ 3.4e-7 rad, where libm's is within an ulp).
    let qs = sweep_quaternions(30.0);
    for order in [Order::Textbook, Order::Zyx, Order::Ano] {
        let f = measure_f32::<Fast>(&qs, order);
        let l = measure_f32::<Libm>(&qs, order);
        assert!(f.pitch_85 <= l.pitch_85 + 5e-7, "{order:?}: {f:?} vs {l:?}");
        assert!(f.outer_85 <= l.outer_85 + 5e-7, "{order:?}: {f:?} vs {l:?}");
    }
}

#[test]
fn gimbal_lock_classification_matches_libm() {
    // The lock band test uses no backend function, so near ±90° Fast sets the third angle to
    // 0 exactly where Libm does (elsewhere a roll of exactly 0 is a matter of rounding).
    let mut locked = 0;
    for q in sweep_quaternions(30.0) {
        let l = q.with_math::<Libm>().to_zyx_euler();
        let f = q.with_math::<Fast>().to_zyx_euler();
        if l.pitch_deg().abs() > 90.0 - 1e-4 {
            assert_eq!(f.roll_rad == 0.0, l.roll_rad == 0.0, "{q:?}");
            locked += (l.roll_rad == 0.0) as usize;
        }
        let l = q.with_math::<Libm>().to_textbook_euler();
        let f = q.with_math::<Fast>().to_textbook_euler();
        if l.pitch_deg().abs() > 90.0 - 1e-4 {
            assert_eq!(f.roll_rad == 0.0, l.roll_rad == 0.0, "{q:?}");
        }
    }
    assert!(locked > 100, "only {locked} samples in the lock band");
}

#[test]
fn identity_and_axis_rotations_give_exact_zeros() {
    // atan(±1) is exactly ±π/4 in the kernel, so atan2(0, x) is exactly 0.
    let e = Quaternion::<f32>::IDENTITY
        .with_math::<Fast>()
        .to_zyx_euler();
    assert_eq!((e.roll_rad, e.pitch_rad, e.yaw_rad), (0.0, 0.0, 0.0));
    let e = Quaternion::<f32>::IDENTITY
        .with_math::<Fast>()
        .to_ano_euler();
    assert_eq!((e.roll_rad, e.pitch_rad, e.yaw_rad), (0.0, 0.0, 0.0));
    assert_eq!(<F as Math<f32>>::atan2(0.0, 3.0), 0.0);
    assert_eq!(
        <F as Math<f32>>::atan2(2.0, 0.0),
        core::f32::consts::FRAC_PI_2
    );
    assert_eq!(<F as Math<f32>>::atan2(0.0, -3.0), core::f32::consts::PI);
}

#[test]
fn atan2_results_stay_within_minus_pi_to_pi() {
    let mut rng = SplitMix(3);
    for _ in 0..1_000_000 {
        let (y, x) = (rng.wide_f32(), rng.wide_f32());
        let r = <F as Math<f32>>::atan2(y, x);
        assert!(
            (-core::f32::consts::PI..=core::f32::consts::PI).contains(&r),
            "{y} {x} {r}"
        );
    }
}

#[test]
fn normalize_with_fast_inv_sqrt_is_unit_within_a_few_ulp() {
    let mut rng = SplitMix(11);
    let mut worst = 0.0f64;
    for _ in 0..200_000 {
        let c = [0; 4].map(|_: i32| (rng.next() as i64 as f64 / 9.2e18) as f32);
        let q = Quaternion::new(c[0], c[1], c[2], c[3]);
        if let Ok(n) = q.with_math::<Fast>().try_normalize() {
            let [a, b, c, d] = n.to_array().map(f64::from);
            worst = worst.max(((a * a + b * b + c * c + d * d).sqrt() - 1.0).abs());
        }
    }
    assert!(worst < 4.0 * f32::EPSILON as f64, "|q| − 1 worst {worst:e}");
}

#[test]
fn ano_on_overflowing_input_agrees_with_libm() {
    // Past |q| ≈ 1e19 ANO's products overflow; the cold path takes each backend's own atan2,
    // which handles infinite arguments, so Fast reads the same limits as Libm.
    for s in [1e19f32, 1e25, 3e38] {
        for q in [
            Quaternion::new(s, -s, s * 0.5, s),
            Quaternion::new(s, 0.0, 0.0, s),
            Quaternion::new(0.5 * s, s, -s, 0.25 * s),
        ] {
            let (f, l) = (
                q.with_math::<Fast>().to_ano_euler(),
                q.with_math::<Libm>().to_ano_euler(),
            );
            for (what, a, b) in [
                ("roll", f.roll_rad, l.roll_rad),
                ("pitch", f.pitch_rad, l.pitch_rad),
                ("yaw", f.yaw_rad, l.yaw_rad),
            ] {
                assert!((a - b).abs() < 1e-6, "{what}: fast {a} libm {b} for {q:?}");
            }
        }
    }
}
