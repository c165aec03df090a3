//! The invariants the 0.2 API puts in types: every backend normalizes to a unit quaternion,
//! `Dcm::try_to_quaternion` accepts only rotations, the degree getters keep their ranges, and
//! the view `with_math` computes what the plain method computes.

mod common;

use attitude::ahrs::integrate;
use attitude::euler::{HeadingDeg, PitchDeg, RollDeg, YawDeg};
use attitude::{
    AnoEuler, AttitudeError, Dcm, Fast, Libm, Math, Micromath, Quaternion, Real, TextbookEuler,
    UnitQuaternion, WithMath, ZyxEuler,
};
use common::SplitMix;

/// Four components uniform in [−scale, scale).
fn random_quaternion<F: Real>(rng: &mut SplitMix, scale: f64) -> Quaternion<F> {
    Quaternion::from_array([0; 4].map(|_: i32| F::from_f64(rng.next_f64() * scale)))
}

fn unit_error<F: Real>(q: &Quaternion<F>) -> f64 {
    (q.norm_squared().to_f64() - 1.0).abs()
}

/// ||q|² − 1| of `with_math::<M>().try_normalize()` over random quaternions of every scale, and
/// the quaternion the issue measured 6.9 % off with micromath.
fn worst_normalization<F: Real, M: Math<F>>() -> f64 {
    let mut rng = SplitMix(7);
    let mut worst = 0.0f64;
    let issue = Quaternion::new(
        F::from_f64(0.5002),
        F::from_f64(-0.2757),
        F::from_f64(-0.4828),
        F::from_f64(-0.2913),
    );
    let mut check = |q: Quaternion<F>| {
        if let Ok(u) = q.with_math::<M>().try_normalize() {
            worst = worst.max(unit_error(&u));
        }
    };
    check(issue);
    for &scale in &[1e-30, 1e-6, 0.5, 1.0, 3.0, 1e6, 1e30] {
        for _ in 0..20_000 {
            check(random_quaternion::<F>(&mut rng, scale));
        }
    }
    worst
}

#[test]
fn every_backend_normalizes_to_within_1e6() {
    let tol = UnitQuaternion::<f32>::NORM_TOLERANCE;
    let results = [
        ("f32 Fast", worst_normalization::<f32, Fast>()),
        ("f32 Libm", worst_normalization::<f32, Libm>()),
        ("f32 Micromath", worst_normalization::<f32, Micromath>()),
        ("f64 Fast", worst_normalization::<f64, Fast>()),
        ("f64 Libm", worst_normalization::<f64, Libm>()),
        ("f64 Micromath", worst_normalization::<f64, Micromath>()),
    ];
    for (name, worst) in results {
        println!("{name}: worst ||q|² − 1| = {worst:e}");
        assert!(worst <= tol, "{name}: ||q|² − 1| up to {worst:e}");
    }
}

/// 1000 first-order steps (the issue measured |q|² = 0.932 with micromath), per backend.
fn norm_after_steps<M: Math<f32>>() -> f64 {
    let mut q = UnitQuaternion::<f32>::IDENTITY;
    for _ in 0..1000 {
        q = q
            .into_inner()
            .with_math::<M>()
            .first_order([0.3, -1.1, 0.7], 0.001)
            .unwrap();
    }
    unit_error(&q)
}

#[test]
fn integration_keeps_the_norm_with_every_backend() {
    for (name, err) in [
        ("Fast", norm_after_steps::<Fast>()),
        ("Libm", norm_after_steps::<Libm>()),
        ("Micromath", norm_after_steps::<Micromath>()),
    ] {
        println!("{name}: ||q|² − 1| after 1000 first_order steps = {err:e}");
        assert!(err <= 1e-6, "{name}: {err:e}");
    }
}

/// Worst angle (rad) between q and q → DCM → q, in f64 against the f64 truth.
fn worst_dcm_round_trip<M: Math<f32>>() -> f64 {
    let mut rng = SplitMix(3);
    let mut worst = 0.0f64;
    for _ in 0..20_000 {
        let Ok(u) = random_quaternion::<f32>(&mut rng, 1.0).try_normalize() else {
            continue;
        };
        let back = u.to_dcm().with_math::<M>().try_to_quaternion().unwrap();
        let w = |q: &Quaternion<f32>| Quaternion::<f64>::from_array(q.to_array().map(f64::from));
        worst = worst.max(w(&back).with_math::<Libm>().angle_to(&w(&u)));
    }
    worst
}

#[test]
fn dcm_round_trips_hold_with_every_backend() {
    for (name, worst) in [
        ("Fast", worst_dcm_round_trip::<Fast>()),
        ("Libm", worst_dcm_round_trip::<Libm>()),
        ("Micromath", worst_dcm_round_trip::<Micromath>()),
    ] {
        println!("{name}: worst DCM round trip {worst:e} rad");
        // The issue measured 6.7° (0.12 rad) with micromath before.
        assert!(worst < 2e-6, "{name}: {worst:e} rad");
    }
}

#[test]
fn from_euler_and_axis_angle_are_unit_with_every_backend() {
    let mut rng = SplitMix(5);
    for _ in 0..20_000 {
        let a = [0; 3].map(|_: i32| (rng.next_f64() * 4.0) as f32);
        let e = ZyxEuler {
            roll_rad: a[0],
            pitch_rad: a[1],
            yaw_rad: a[2],
        };
        for u in [
            e.with_math::<Fast>().to_quaternion(),
            e.with_math::<Libm>().to_quaternion(),
            e.with_math::<Micromath>().to_quaternion(),
            WithMath::<UnitQuaternion<f32>, Micromath>::from_axis_angle(a, a[0]),
            WithMath::<UnitQuaternion<f32>, Fast>::from_axis_angle(a, a[0]),
        ] {
            assert!(unit_error(&u) <= 1e-6, "{e:?} -> {u:?}");
        }
    }
}

#[test]
fn dcm_that_is_not_a_rotation_is_rejected() {
    let zero = Dcm::from_rows([[0.0f32; 3]; 3]);
    let mirror = Dcm::from_rows([[1.0f32, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
    let scaled = Dcm::from_rows([[2.0f32, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]);
    let sheared = Dcm::from_rows([[1.0f32, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let huge = Dcm::from_rows([[1e30f32; 3]; 3]);
    for c in [zero, mirror, scaled, sheared, huge] {
        assert_eq!(
            c.try_to_quaternion(),
            Err(AttitudeError::NotRotation),
            "{c:?}"
        );
        assert_eq!(c.to_quaternion(), UnitQuaternion::IDENTITY);
    }
    let mut nan = Dcm::<f32>::IDENTITY;
    nan.rows[1][2] = f32::NAN;
    assert_eq!(nan.try_to_quaternion(), Err(AttitudeError::NonFinite));
    assert_eq!(
        AttitudeError::NotRotation.to_string(),
        "matrix is not a rotation (not orthonormal, or det != +1)"
    );
}

#[test]
fn dcm_within_the_tolerance_is_accepted_and_normalized() {
    let u = UnitQuaternion::<f64>::from_axis_angle([0.2, -0.5, 0.8], 1.3);
    let tol = Dcm::<f64>::ROTATION_TOLERANCE;
    // A rotation rounded to four digits: within 1e-3 of orthonormal.
    let mut rounded = u.to_dcm();
    for x in rounded.rows.iter_mut().flatten() {
        *x = (*x * 1e4).round() / 1e4;
    }
    assert!(rounded.orthonormality_error() <= tol);
    let back = rounded.try_to_quaternion().unwrap();
    assert!(unit_error(&back) < 1e-15);
    assert!(back.angle_to(&u) < 2e-4);
    // Just past the tolerance on the diagonal fails.
    let mut stretched = u.to_dcm();
    for row in stretched.rows.iter_mut() {
        for x in row.iter_mut() {
            *x *= 1.0 + 2.0 * tol;
        }
    }
    assert_eq!(
        stretched.try_to_quaternion(),
        Err(AttitudeError::NotRotation)
    );
}

#[test]
fn degree_getters_keep_their_documented_ranges() {
    // The issue's case: heading of a 180° turn in f32.
    let turn = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], core::f32::consts::PI);
    assert_eq!(turn.to_textbook_euler().heading_deg(), 180.0);
    let mut rng = SplitMix(9);
    let check = |q: Quaternion<f32>| {
        let t = q.to_textbook_euler();
        let z = q.to_zyx_euler();
        let a = q.to_ano_euler();
        for h in [t.heading_deg(), t.roll_deg(), z.roll_deg(), z.yaw_deg()] {
            assert!(h > -180.0 && h <= 180.0, "{q:?}: {h}");
        }
        for h in [a.roll_deg(), a.yaw_deg()] {
            assert!((-180.0..=180.0).contains(&h), "{q:?}: {h}");
        }
        for p in [t.pitch_deg(), z.pitch_deg(), a.pitch_deg()] {
            assert!((-90.0..=90.0).contains(&p), "{q:?}: {p}");
        }
        let h360 = t.heading_0_360_deg();
        assert!((0.0..360.0).contains(&h360), "{q:?}: {h360}");
    };
    // Angles at and next to ±180° and ±90°, where the degree conversion rounds outwards.
    for k in 0..4000 {
        let a = core::f32::consts::PI - k as f32 * 1e-7;
        for angle in [a, -a] {
            for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
                check(UnitQuaternion::from_axis_angle(axis, angle).into_inner());
                check(UnitQuaternion::from_axis_angle(axis, angle * 0.5).into_inner());
            }
        }
    }
    for _ in 0..20_000 {
        check(random_quaternion(&mut rng, 1.0));
    }
}

#[test]
fn degree_constructors_name_each_angle() {
    let close = |got: (f64, f64, f64), want: (f64, f64, f64)| {
        let d = (got.0 - want.0).abs() + (got.1 - want.1).abs() + (got.2 - want.2).abs();
        assert!(d < 1e-12, "{got:?} vs {want:?}");
    };
    let t = TextbookEuler::<f64>::from_degrees(HeadingDeg(10.0), PitchDeg(20.0), RollDeg(30.0));
    close(
        (t.heading_deg(), t.pitch_deg(), t.roll_deg()),
        (10.0, 20.0, 30.0),
    );
    let z = ZyxEuler::<f64>::from_degrees(RollDeg(10.0), PitchDeg(20.0), YawDeg(30.0));
    close(
        (z.roll_deg(), z.pitch_deg(), z.yaw_deg()),
        (10.0, 20.0, 30.0),
    );
    let a = AnoEuler::<f64>::from_degrees(RollDeg(10.0), PitchDeg(20.0), YawDeg(30.0));
    close(
        (a.roll_deg(), a.pitch_deg(), a.yaw_deg()),
        (10.0, 20.0, 30.0),
    );
}

#[test]
fn the_view_computes_what_the_plain_method_computes() {
    let mut rng = SplitMix(13);
    for _ in 0..5000 {
        let q = random_quaternion::<f32>(&mut rng, 2.0);
        assert_eq!(q.to_zyx_euler(), q.with_math::<Fast>().to_zyx_euler());
        assert_eq!(
            q.to_textbook_euler(),
            q.with_math::<Fast>().to_textbook_euler()
        );
        assert_eq!(q.to_ano_euler(), q.with_math::<Fast>().to_ano_euler());
        assert_eq!(q.try_normalize(), q.with_math::<Fast>().try_normalize());
        let q64 = random_quaternion::<f64>(&mut rng, 2.0);
        assert_eq!(q64.to_zyx_euler(), q64.with_math::<Libm>().to_zyx_euler());
        assert_eq!(q64.norm(), q64.with_math::<Libm>().norm());
        let dcm = q64.normalize_or_identity().to_dcm();
        assert_eq!(dcm.to_quaternion(), dcm.with_math::<Libm>().to_quaternion());
    }
}

#[test]
fn unit_quaternion_extractions_equal_the_checked_ones() {
    let mut rng = SplitMix(17);
    for _ in 0..20_000 {
        let Ok(u) = random_quaternion::<f32>(&mut rng, 1.0).try_normalize() else {
            continue;
        };
        let q = u.into_inner();
        assert_eq!(u.to_zyx_euler(), q.to_zyx_euler());
        assert_eq!(u.to_textbook_euler(), q.to_textbook_euler());
        assert_eq!(u.to_ano_euler(), q.to_ano_euler());
        assert_eq!(u.to_dcm(), q.to_dcm());
        assert_eq!(u.inverse().into_inner(), q.conjugate());
    }
}

#[test]
fn rotate_is_the_unit_form_matrix_for_any_quaternion() {
    let mut rng = SplitMix(19);
    for _ in 0..5000 {
        let q = random_quaternion::<f64>(&mut rng, 3.0);
        let v = [rng.next_f64(), rng.next_f64(), rng.next_f64()];
        let by_matrix = q.to_dcm_unit_form().mul_vec(v);
        let rotated = q.rotate_body_to_nav(v);
        for i in 0..3 {
            assert!(
                (by_matrix[i] - rotated[i]).abs() <= 1e-12 * (1.0 + q.norm_squared()),
                "{q:?}"
            );
        }
    }
}

#[test]
fn integrators_return_unit_quaternions_for_a_drifted_input() {
    let drifted = Quaternion::new(1.3f32, 0.2, -0.1, 0.4);
    for u in [
        integrate::first_order(&drifted, [0.1, 0.2, 0.3], 0.01).unwrap(),
        integrate::rk4(&drifted, [0.1; 3], [0.1; 3], [0.1; 3], 0.01).unwrap(),
        integrate::exponential(&drifted, [2.0, 0.0, 0.0], 0.5).unwrap(),
    ] {
        assert!(unit_error(&u) <= 1e-6);
    }
}
