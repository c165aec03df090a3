//! The textbook, ANO and Z-Y-X orders against each other, as docs/frames.md states the relations.

mod common;

use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
use attitude::frames::{Attitude, EnuRfu, NwuFlu};
use attitude::AnoEuler;
use attitude::UnitQuaternion;
use attitude::{Quaternion, TextbookEuler, ZyxEuler};
use common::strategies::{angle_deg, unit_quaternion};
use common::{angle_diff, to_f32};
use proptest::prelude::*;

/// ANO's angles of the ENU/RFU attitude `q` relabelled to NWU/FLU (the same physical attitude).
fn ano_of(q: &UnitQuaternion<f64>) -> AnoEuler<f64> {
    Attitude::<f64, EnuRfu>::from_quaternion(*q)
        .relabel::<NwuFlu>()
        .to_euler()
}

fn about(axis: usize, angle: f64) -> Quaternion<f64> {
    let mut a = [0.0; 3];
    a[axis] = 1.0;
    UnitQuaternion::from_axis_angle(a, angle).into_inner()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// "Pitch and roll come out swapped": single-axis rotations by α.
    #[test]
    fn single_axis_rotations_swap_pitch_and_roll(alpha in angle_deg(89.0)) {
        for q in [about(0, alpha), to_f32(&about(0, alpha)).into_f64()] {
            let (t, a) = (q.to_textbook_euler(), q.to_ano_euler());
            prop_assert!((t.pitch_rad - alpha).abs() < 1e-6 && (a.roll_rad - alpha).abs() < 1e-6);
        }
        let q = about(1, alpha);
        let (t, a) = (q.to_textbook_euler(), q.to_ano_euler());
        prop_assert!((t.roll_rad - alpha).abs() < 1e-12, "{t:?}");
        prop_assert!((a.pitch_rad - alpha).abs() < 1e-12, "{a:?}");
        let q = about(2, alpha);
        let (t, a) = (q.to_textbook_euler(), q.to_ano_euler());
        prop_assert!((t.heading_rad + alpha).abs() < 1e-12 && (a.yaw_rad + alpha).abs() < 1e-12);
    }

    /// Relabelled RFU/ENU → FLU/NWU: ANO roll = γ and ANO pitch = −θ exactly (to rounding).
    #[test]
    fn relabelled_ano_roll_and_pitch_are_textbook_roll_and_minus_pitch(q in unit_quaternion()) {
        let t = q.to_textbook_euler();
        prop_assume!(t.pitch_rad.abs() < 89f64.to_radians());
        let a = ano_of(&UnitQuaternion::new_unchecked(q));
        prop_assert!(angle_diff(a.roll_rad, t.roll_rad) < 1e-9, "{a:?} {t:?}");
        prop_assert!((a.pitch_rad + t.pitch_rad).abs() < 1e-9, "{a:?} {t:?}");
    }

    /// ANO roll and pitch are the Z-Y-X roll and pitch; ANO yaw is the Z-Y-X yaw of q*.
    #[test]
    fn ano_is_zyx_with_the_conjugate_yaw(q in unit_quaternion()) {
        let (a, z) = (q.to_ano_euler(), q.to_zyx_euler());
        prop_assume!(z.pitch_rad.abs() < 89f64.to_radians());
        prop_assert!(angle_diff(a.roll_rad, z.roll_rad) < 1e-9);
        prop_assert!((a.pitch_rad - z.pitch_rad).abs() < 1e-9);
        prop_assert!(angle_diff(a.yaw_rad, q.conjugate().to_zyx_euler().yaw_rad) < 1e-9);
    }

    /// Level, ANO yaw is −ψ (the Z-Y-X yaw), and after relabelling it is the textbook heading.
    #[test]
    fn level_ano_yaw_is_minus_zyx_yaw_and_relabelled_heading(yaw in angle_deg(180.0)) {
        let q = ZyxEuler::<f64> { roll_rad: 0.0, pitch_rad: 0.0, yaw_rad: yaw }.to_quaternion();
        prop_assert!(angle_diff(q.to_ano_euler().yaw_rad, -yaw) < 1e-12);
        let heading = TextbookEuler::<f64> { heading_rad: yaw, pitch_rad: 0.0, roll_rad: 0.0 };
        let relabelled = ano_of(&heading.to_quaternion());
        prop_assert!(angle_diff(relabelled.yaw_rad, yaw) < 1e-12);
    }
}

/// ANO yaw against the textbook heading after relabelling, within docs/frames.md's tilt bounds
/// (both |roll| and |pitch| at most the tilt), and the bounds are nearly reached (they are the
/// real size of the discrepancy, not loose).
#[test]
fn relabelled_ano_yaw_follows_heading_within_the_tilt_bounds() {
    // (tilt, stated worst error), degrees.
    let table = [
        (1.0, 0.02),
        (5.0, 0.4),
        (10.0, 1.7),
        (20.0, 7.0),
        (30.0, 16.0),
        (45.0, 38.0),
    ];
    for (tilt, stated) in table {
        let mut worst = 0.0f64;
        let n = 24;
        for i in 0..=n {
            for j in 0..=n {
                for k in 0..72 {
                    let pitch = tilt * (2.0 * i as f64 / n as f64 - 1.0);
                    let roll = tilt * (2.0 * j as f64 / n as f64 - 1.0);
                    let heading = -180.0 + 5.0 * k as f64;
                    let t = TextbookEuler::<f64>::from_degrees(
                        HeadingDeg(heading),
                        PitchDeg(pitch),
                        RollDeg(roll),
                    );
                    let a = ano_of(&t.to_quaternion());
                    worst = worst.max(angle_diff(a.yaw_rad, t.heading_rad).to_degrees());
                }
            }
        }
        println!("tilt {tilt:>4}°: worst |ANO yaw − Ψ| = {worst:.3}° (stated ≈{stated}°)");
        assert!(worst <= stated * 1.15, "tilt {tilt}: {worst}° > {stated}°");
        assert!(
            worst >= stated * 0.8,
            "tilt {tilt}: {worst}° much below {stated}°"
        );
    }
}

trait IntoF64 {
    fn into_f64(self) -> Quaternion<f64>;
}

impl IntoF64 for Quaternion<f32> {
    fn into_f64(self) -> Quaternion<f64> {
        common::to_f64(&self)
    }
}
