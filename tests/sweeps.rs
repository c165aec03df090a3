//! Dense and exhaustive sweeps where they are cheap: safe_asin near ±1 over every f32, and
//! f32 pitch against the f64 reference through ±90° down to 1e-6° away.

mod common;

use attitude::euler::{HeadingDeg, PitchDeg, RollDeg, YawDeg};
use attitude::UnitQuaternion;
use attitude::{safe_asin, Libm, TextbookEuler, ZyxEuler};
use common::{rotation_error, to_f32, to_f64};

#[test]
fn safe_asin_every_f32_near_plus_minus_one() {
    let one = 1.0f32.to_bits();
    // All 2^20 floats below 1 (down to ≈0.94), 1 itself, and 2^16 above it, both signs.
    for bits in one - (1 << 20)..=one + (1 << 16) {
        for x in [f32::from_bits(bits), -f32::from_bits(bits)] {
            let got = attitude::WithMath::<f32, Libm>::new(x).safe_asin();
            assert!(got.is_finite());
            let want = (x as f64).clamp(-1.0, 1.0).asin();
            let ulp = f32::EPSILON as f64 * want.abs();
            assert!(
                (got as f64 - want).abs() <= 2.0 * ulp,
                "asin({x}) = {got}, want {want}"
            );
        }
    }
    assert_eq!(safe_asin(f32::NAN), 0.0);
    assert_eq!(safe_asin(f32::INFINITY), core::f32::consts::FRAC_PI_2);
    assert_eq!(safe_asin(f32::NEG_INFINITY), -core::f32::consts::FRAC_PI_2);
    assert_eq!(safe_asin(f64::NAN), 0.0);
}

/// Pitch from 90° − 10^-k degrees (k up to 6) to exactly 90°, at many headings and rolls, in
/// both orders: f32 within 2e-6 rad of the f64 value from the same f32 quaternion, and the
/// rebuilt rotation within 3e-6 rad. Prints the worst figures with --nocapture.
#[test]
fn f32_pitch_through_gimbal_lock() {
    let mut worst_pitch = 0.0f64;
    let mut worst_rebuilt = 0.0f64;
    let offsets_deg = [0.0, 1e-6, 1e-5, 1e-4, 1e-3, 0.01, 0.03, 0.1, 1.0];
    for sign in [1.0f64, -1.0] {
        for off in offsets_deg {
            for i in 0..36 {
                for j in 0..12 {
                    let first = -180.0 + 10.0 * i as f64 + 0.37;
                    let third = -180.0 + 30.0 * j as f64 + 0.11;
                    let pitch = sign * (90.0 - off);
                    let qs = [
                        TextbookEuler::<f64>::from_degrees(
                            HeadingDeg(first),
                            PitchDeg(pitch),
                            RollDeg(third),
                        )
                        .to_quaternion(),
                        ZyxEuler::<f64>::from_degrees(
                            RollDeg(third),
                            PitchDeg(pitch),
                            YawDeg(first),
                        )
                        .to_quaternion(),
                    ];
                    for (k, q64) in qs.iter().enumerate() {
                        let q = to_f32(q64);
                        let exact = to_f64(&q);
                        let (p32, p64, rebuilt) = if k == 0 {
                            let e = q.to_textbook_euler();
                            (
                                e.pitch_rad,
                                exact.to_textbook_euler().pitch_rad,
                                e.to_quaternion(),
                            )
                        } else {
                            let e = q.to_zyx_euler();
                            (
                                e.pitch_rad,
                                exact.to_zyx_euler().pitch_rad,
                                e.to_quaternion(),
                            )
                        };
                        worst_pitch = worst_pitch.max((p32 as f64 - p64).abs());
                        worst_rebuilt =
                            worst_rebuilt.max(rotation_error(&to_f64(&rebuilt), &exact));
                    }
                }
            }
        }
    }
    println!(
        "f32 near ±90°: worst pitch error {worst_pitch:.2e} rad, rebuilt {worst_rebuilt:.2e} rad"
    );
    assert!(worst_pitch <= 2e-6, "{worst_pitch}");
    assert!(worst_rebuilt <= 3e-6, "{worst_rebuilt}");
}

/// What the plain asin formula loses at the same points (documenting why the crate does not
/// use it): more than 1e-5 rad somewhere above 89.97°.
#[test]
fn plain_asin_is_worse_near_lock() {
    let mut worst = 0.0f64;
    for k in 0..2000 {
        let pitch = 89.97 + 0.03 * k as f64 / 2000.0;
        let q = to_f32(
            &ZyxEuler::<f64>::from_degrees(RollDeg(12.0), PitchDeg(pitch), YawDeg(40.0))
                .to_quaternion(),
        );
        let plain = safe_asin(2.0 * (q.q0 * q.q2 - q.q1 * q.q3)) as f64;
        let exact = to_f64(&q).to_zyx_euler().pitch_rad;
        worst = worst.max((plain - exact).abs());
    }
    println!("plain f32 asin pitch above 89.97°: worst {worst:.2e} rad");
    assert!(worst > 1e-5);
}

/// A dense grid over all attitudes: f32 roll and yaw within 3e-6 rad of f64 where |pitch| ≤ 85°.
#[test]
fn f32_angles_dense_grid() {
    let mut worst = 0.0f64;
    for i in 0..72 {
        for j in -17..=17 {
            for k in 0..72 {
                let q64 = UnitQuaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], 0.0).into_inner()
                    * ZyxEuler::<f64>::from_degrees(
                        RollDeg(5.0 * k as f64 - 180.0),
                        PitchDeg(5.0 * j as f64 + 0.3),
                        YawDeg(5.0 * i as f64 - 179.7),
                    )
                    .to_quaternion()
                    .into_inner();
                let q = to_f32(&q64);
                let exact = to_f64(&q);
                let (a, b) = (q.to_zyx_euler(), exact.to_zyx_euler());
                worst = worst.max(common::angle_diff(a.roll_rad as f64, b.roll_rad));
                worst = worst.max(common::angle_diff(a.yaw_rad as f64, b.yaw_rad));
                let (a, b) = (q.to_textbook_euler(), exact.to_textbook_euler());
                if b.pitch_rad.abs() <= 85f64.to_radians() {
                    worst = worst.max(common::angle_diff(a.roll_rad as f64, b.roll_rad));
                    worst = worst.max(common::angle_diff(a.heading_rad as f64, b.heading_rad));
                }
            }
        }
    }
    println!("f32 roll/yaw on the 5° grid (|pitch| ≤ 85°): worst {worst:.2e} rad");
    assert!(worst <= 3e-6, "{worst}");
}
