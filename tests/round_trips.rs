//! Euler → quaternion → Euler and quaternion → Euler → quaternion, both sequence orders,
//! including exactly at and next to ±90° pitch.

mod common;

use attitude::{AnoEuler, Quaternion, TextbookEuler, ZyxEuler};
use common::strategies::{angle_deg, unit_quaternion};
use common::{angle_diff, rotation_error, to_f32};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn textbook_euler_quaternion_euler(h in angle_deg(180.0), p in angle_deg(89.0), r in angle_deg(180.0)) {
        let e = TextbookEuler::<f64> { heading_rad: h, pitch_rad: p, roll_rad: r };
        let back = e.to_quaternion().to_textbook_euler();
        prop_assert!(angle_diff(back.heading_rad, h) < 1e-12, "{back:?}");
        prop_assert!((back.pitch_rad - p).abs() < 1e-12);
        prop_assert!(angle_diff(back.roll_rad, r) < 1e-12);
    }

    #[test]
    fn zyx_euler_quaternion_euler(r in angle_deg(180.0), p in angle_deg(89.0), y in angle_deg(180.0)) {
        let e = ZyxEuler::<f64> { roll_rad: r, pitch_rad: p, yaw_rad: y };
        let back = e.to_quaternion().to_zyx_euler();
        prop_assert!(angle_diff(back.roll_rad, r) < 1e-12, "{back:?}");
        prop_assert!((back.pitch_rad - p).abs() < 1e-12);
        prop_assert!(angle_diff(back.yaw_rad, y) < 1e-12);
    }

    /// ANO's angles are no rotation sequence, but they still determine the attitude away from
    /// roll or pitch ±90°, and `AnoEuler::to_quaternion` finds it.
    #[test]
    fn ano_euler_quaternion_euler(r in angle_deg(80.0), p in angle_deg(80.0), y in angle_deg(180.0)) {
        let e = AnoEuler::<f64> { roll_rad: r, pitch_rad: p, yaw_rad: y };
        let back = e.to_quaternion().to_ano_euler();
        prop_assert!(angle_diff(back.roll_rad, r) < 1e-9, "{back:?}");
        prop_assert!((back.pitch_rad - p).abs() < 1e-9);
        prop_assert!(angle_diff(back.yaw_rad, y) < 1e-9);
    }

    #[test]
    fn quaternion_euler_quaternion_both_orders(q in unit_quaternion()) {
        prop_assert!(rotation_error(&q.to_textbook_euler().to_quaternion(), &q) < 1e-14);
        prop_assert!(rotation_error(&q.to_zyx_euler().to_quaternion(), &q) < 1e-14);
        prop_assert!(rotation_error(&q.to_ano_euler().to_quaternion(), &q) < 1e-6
            || q.to_ano_euler().roll_rad.cos().abs() < 1e-3 || q.to_ano_euler().pitch_rad.cos() < 1e-3);
        // f32 with the default backend, Fast: its atan2 is off by up to 5.5e-7 rad (absolute),
        // pitch is twice an arctangent, and the rotation error is at most the sum of the three
        // angles' errors plus the sin/cos of the way back (≈2e-7): 2.4e-6 at worst. 1.17e-6 is
        // the worst of 10⁷ random quaternions (`worst_f32_round_trip` below); 1e-6 here failed
        // one case in about 10⁶.
        let q32 = to_f32(&q);
        prop_assert!(rotation_error(&q32.to_textbook_euler().to_quaternion(), &q32) < 2.5e-6);
        prop_assert!(rotation_error(&q32.to_zyx_euler().to_quaternion(), &q32) < 2.5e-6);
    }

    /// At ±90° and within 1e-9 rad of it: the quaternion survives the round trip in both orders,
    /// and pitch is exact to rounding.
    #[test]
    fn round_trips_at_gimbal_lock(first in angle_deg(180.0), third in angle_deg(180.0),
                                  up in any::<bool>(), off in prop::sample::select(vec![0.0, 1e-12, 1e-9, 1e-7])) {
        let pitch = if up { std::f64::consts::FRAC_PI_2 - off } else { off - std::f64::consts::FRAC_PI_2 };
        let t = TextbookEuler::<f64> { heading_rad: first, pitch_rad: pitch, roll_rad: third }.to_quaternion();
        let z = ZyxEuler::<f64> { roll_rad: third, pitch_rad: pitch, yaw_rad: first }.to_quaternion();
        let (te, ze) = (t.to_textbook_euler(), z.to_zyx_euler());
        prop_assert!((te.pitch_rad - pitch).abs() < 1e-9 && (ze.pitch_rad - pitch).abs() < 1e-9);
        prop_assert!(rotation_error(&te.to_quaternion(), &t) < 1e-9);
        prop_assert!(rotation_error(&ze.to_quaternion(), &z) < 1e-9);
        for q in [to_f32(&t), to_f32(&z)] {
            let (a, b) = (q.to_textbook_euler(), q.to_zyx_euler());
            prop_assert!(rotation_error(&a.to_quaternion(), &q) < 3e-6);
            prop_assert!(rotation_error(&b.to_quaternion(), &q) < 3e-6);
        }
    }
}

/// The gimbal-lock policy: at exactly ±90°, roll is 0 and heading carries Ψ − γ (at +90°) or
/// Ψ + γ (at −90°), in both orders.
#[test]
fn gimbal_lock_folds_roll_into_heading() {
    let (h, r) = (0.7f64, 0.3f64);
    for sign in [1.0, -1.0] {
        let pitch = sign * std::f64::consts::FRAC_PI_2;
        let observable = h - sign * r;
        let t = TextbookEuler {
            heading_rad: h,
            pitch_rad: pitch,
            roll_rad: r,
        }
        .to_quaternion();
        let e = t.to_textbook_euler();
        assert_eq!(e.roll_rad, 0.0, "{e:?}");
        assert!((e.heading_rad - observable).abs() < 1e-12, "{e:?}");
        let z = ZyxEuler {
            roll_rad: r,
            pitch_rad: pitch,
            yaw_rad: h,
        }
        .to_quaternion();
        let e = z.to_zyx_euler();
        assert_eq!(e.roll_rad, 0.0, "{e:?}");
        assert!((e.yaw_rad - observable).abs() < 1e-12, "{e:?}");
        // f32 too, from the f32-rounded quaternion.
        let e32 = to_f32(&t).to_textbook_euler();
        assert_eq!(e32.roll_rad, 0.0);
        assert!(
            (e32.heading_rad as f64 - observable).abs() < 1e-6,
            "{e32:?}"
        );
    }
}

/// Outside the 2ε lock band no angle is folded: 1e-5 rad from +90° both angles come back.
#[test]
fn no_folding_outside_the_lock_band() {
    let pitch = std::f64::consts::FRAC_PI_2 - 1e-5;
    let e = TextbookEuler {
        heading_rad: 0.7,
        pitch_rad: pitch,
        roll_rad: 0.3,
    };
    let back = e.to_quaternion().to_textbook_euler();
    assert!((back.roll_rad - 0.3).abs() < 1e-9 && (back.heading_rad - 0.7).abs() < 1e-9);
}

#[test]
fn q_and_minus_q_give_the_same_angles() {
    let q = Quaternion::new(0.3f64, -0.5, 0.2, 0.78)
        .try_normalize()
        .unwrap();
    let (a, b) = (q.to_zyx_euler(), (-q).to_zyx_euler());
    assert!(angle_diff(a.yaw_rad, b.yaw_rad) < 1e-15 && (a.pitch_rad - b.pitch_rad).abs() < 1e-15);
    assert!(angle_diff(a.roll_rad, b.roll_rad) < 1e-15);
    let (a, b) = (q.to_textbook_euler(), (-q).to_textbook_euler());
    assert!(angle_diff(a.heading_rad, b.heading_rad) < 1e-15);
    assert!(angle_diff(a.roll_rad, b.roll_rad) < 1e-15);
    let (a, b) = (q.to_ano_euler(), (-q).to_ano_euler());
    assert_eq!(a, b);
}

/// The figure behind the f32 bound above: the worst round trip, textbook and Z-Y-X orders, of
/// 10⁷ random unit quaternions (uniform in the 4-ball, normalized) with the default backend.
/// `cargo test --release --test round_trips -- --ignored --nocapture`
#[test]
#[ignore = "10⁷ quaternions; run in release"]
fn worst_f32_round_trip() {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let (mut textbook, mut zyx) = (0.0f64, 0.0f64);
    let mut n = 0;
    while n < 10_000_000 {
        let q = Quaternion::<f64>::new(next(), next(), next(), next());
        let norm = q.norm();
        if !(0.1..=1.0).contains(&norm) {
            continue;
        }
        n += 1;
        let q32 = to_f32(&Quaternion::new(
            q.q0 / norm,
            q.q1 / norm,
            q.q2 / norm,
            q.q3 / norm,
        ));
        textbook = textbook.max(rotation_error(
            &q32.to_textbook_euler().to_quaternion(),
            &q32,
        ));
        zyx = zyx.max(rotation_error(&q32.to_zyx_euler().to_quaternion(), &q32));
    }
    println!("worst f32 round trip over {n} quaternions: textbook {textbook:.3e} rad, Z-Y-X {zyx:.3e} rad");
    assert!(textbook < 2.5e-6 && zyx < 2.5e-6);
}
