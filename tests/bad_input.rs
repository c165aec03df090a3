//! Zero, NaN, infinite, tiny and huge input: every public function gives its documented answer,
//! never a panic and never NaN.

use attitude::UnitQuaternion;
use attitude::{AttitudeError, Dcm, Libm, Quaternion, TextbookEuler, ZyxEuler};

fn bad_quaternions() -> Vec<(Quaternion<f32>, AttitudeError)> {
    let (n, i) = (f32::NAN, f32::INFINITY);
    vec![
        (Quaternion::new(0.0, 0.0, 0.0, 0.0), AttitudeError::Zero),
        (Quaternion::new(-0.0, 0.0, -0.0, 0.0), AttitudeError::Zero),
        (Quaternion::new(n, 0.0, 0.0, 0.0), AttitudeError::NonFinite),
        (Quaternion::new(1.0, n, 0.0, 0.0), AttitudeError::NonFinite),
        (Quaternion::new(1.0, 0.0, 0.0, i), AttitudeError::NonFinite),
        (Quaternion::new(-i, 0.0, 0.0, 0.0), AttitudeError::NonFinite),
        (Quaternion::new(i, -i, n, 1.0), AttitudeError::NonFinite),
    ]
}

#[test]
fn checked_apis_report_why() {
    for (q, why) in bad_quaternions() {
        assert_eq!(q.check(), Err(why), "{q:?}");
        assert_eq!(q.try_normalize(), Err(why), "{q:?}");
        let q64 = Quaternion::new(q.q0 as f64, q.q1 as f64, q.q2 as f64, q.q3 as f64);
        assert_eq!(q64.try_normalize(), Err(why), "{q64:?}");
    }
}

#[test]
fn infallible_apis_fall_back_as_documented() {
    let last_good = UnitQuaternion::new_unchecked(Quaternion::new(0.0f32, 0.0, 1.0, 0.0));
    for (q, _) in bad_quaternions() {
        assert_eq!(q.normalize_or_identity(), UnitQuaternion::IDENTITY);
        assert_eq!(q.normalize_or(last_good), last_good);
        assert_eq!(q.to_textbook_euler(), TextbookEuler::default(), "{q:?}");
        assert_eq!(q.to_zyx_euler(), ZyxEuler::default(), "{q:?}");
        let a = q.to_ano_euler();
        assert_eq!(
            (a.roll_rad, a.pitch_rad, a.yaw_rad),
            (0.0, 0.0, 0.0),
            "{q:?}"
        );
        assert_eq!(q.angle_to(&Quaternion::IDENTITY), core::f32::consts::PI);
    }
}

#[test]
fn tiny_and_huge_quaternions_normalize_exactly_like_unit_ones() {
    let unit = Quaternion::new(0.5f32, -0.5, 0.5, 0.5);
    for s in [
        f32::from_bits(2),
        1e-40,
        1e-30,
        1e-20,
        1e20,
        1e30,
        f32::MAX / 2.0,
    ] {
        let q = Quaternion::new(unit.q0 * s, unit.q1 * s, unit.q2 * s, unit.q3 * s);
        // Libm named: exactness is a property of the rescaling plus correctly rounded sqrt.
        let n = q.with_math::<Libm>().try_normalize().unwrap();
        assert_eq!(n.into_inner(), unit, "scale {s:e}");
        let e = q.with_math::<Libm>().to_zyx_euler();
        assert_eq!(e, unit.with_math::<Libm>().to_zyx_euler(), "scale {s:e}");
        assert_eq!(
            q.with_math::<Libm>().to_textbook_euler(),
            unit.with_math::<Libm>().to_textbook_euler(),
            "scale {s:e}"
        );
    }
    // A single subnormal component is still a direction.
    let q = Quaternion::new(0.0f32, f32::from_bits(3), 0.0, 0.0);
    assert_eq!(
        q.with_math::<Libm>().try_normalize().unwrap().into_inner(),
        Quaternion::new(0.0, 1.0, 0.0, 0.0)
    );
}

#[test]
fn norm_never_overflows_for_finite_input() {
    let q = Quaternion::new(f32::MAX, f32::MAX, 0.0, 0.0);
    let n = q.norm();
    assert!(n.is_infinite(), "|q| = √2·MAX is not representable: {n}");
    let q = Quaternion::new(3e38f32, 0.0, 0.0, 0.0);
    assert_eq!(q.norm(), 3e38);
    assert_eq!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).norm(), 0.0);
    assert!(Quaternion::new(f32::NAN, 0.0, 0.0, 0.0).norm().is_nan());
}

#[test]
fn ano_on_huge_input_is_finite() {
    // ANO's formulas overflow past |q| ≈ 1e19 in f32: no NaN comes out.
    for s in [1e19f32, 1e25, 3e38] {
        let q = Quaternion::new(s, -s, s * 0.5, s);
        let a = q.to_ano_euler();
        assert!(
            a.roll_rad.is_finite() && a.pitch_rad.is_finite() && a.yaw_rad.is_finite(),
            "{a:?}"
        );
    }
}

#[test]
fn ano_keeps_the_formulas_for_non_unit_input() {
    // ANO computes on q as it is: for 2q, "1 − 2(q1² + q2²)" no longer matches 2(q0q1 + q2q3).
    let q = Quaternion::new(0.9f64, 0.3, -0.2, 0.1)
        .try_normalize()
        .unwrap();
    let big = Quaternion::new(q.q0 * 1.1, q.q1 * 1.1, q.q2 * 1.1, q.q3 * 1.1);
    let (a, b) = (q.to_ano_euler(), big.to_ano_euler());
    // libm, the default backend, so the comparison can be exact (std's atan2 may round differently).
    let roll = libm::atan2(
        2.0 * (big.q0 * big.q1 + big.q2 * big.q3),
        1.0 - 2.0 * (big.q1 * big.q1 + big.q2 * big.q2),
    );
    assert_eq!(b.roll_rad, roll);
    assert!(
        (a.roll_rad - b.roll_rad).abs() > 1e-3,
        "non-unit input changes ANO's roll"
    );
    // … while the textbook and Z-Y-X angles are scale-free.
    assert!((q.to_zyx_euler().roll_rad - big.to_zyx_euler().roll_rad).abs() < 1e-15);
}

#[test]
fn px4_issue_19933_gives_finite_pitch_at_minus_90() {
    let q = Quaternion::new(0.405580f32, -0.579228, -0.405580, -0.579228);
    let s = 2.0 * (q.q0 * q.q2 - q.q1 * q.q3);
    assert!(
        s.abs() >= 1.0 || s.asin().is_nan() || s.abs() > 0.99999,
        "{s}"
    );
    let a = q.to_ano_euler();
    assert_eq!(a.pitch_rad, -core::f32::consts::FRAC_PI_2);
    let z = q.to_zyx_euler();
    assert!(
        (z.pitch_rad + core::f32::consts::FRAC_PI_2).abs() < 1e-3,
        "{z:?}"
    );
}

#[test]
fn euler_construction_with_bad_angles() {
    let bad = [f32::NAN, f32::INFINITY, -f32::INFINITY];
    for x in bad {
        let t = TextbookEuler {
            heading_rad: x,
            pitch_rad: 0.0,
            roll_rad: 0.0,
        };
        assert_eq!(t.try_to_quaternion(), Err(AttitudeError::NonFinite));
        assert_eq!(t.to_quaternion(), UnitQuaternion::IDENTITY);
        let z = ZyxEuler {
            roll_rad: 0.0,
            pitch_rad: x,
            yaw_rad: 0.0,
        };
        assert_eq!(z.to_quaternion(), UnitQuaternion::IDENTITY);
        let a = attitude::AnoEuler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            yaw_rad: x,
        };
        assert_eq!(a.try_to_quaternion(), Err(AttitudeError::NonFinite));
    }
    // Huge but finite angles are still rotations.
    let t = TextbookEuler {
        heading_rad: 1e30f32,
        pitch_rad: -1e30,
        roll_rad: 3e38,
    };
    let q = t.to_quaternion();
    assert!((q.norm() - 1.0).abs() < 1e-6, "{q:?}");
}

#[test]
fn dcm_to_quaternion_with_bad_matrices() {
    let mut m = Dcm::<f32>::IDENTITY;
    m.rows[1][2] = f32::NAN;
    assert_eq!(m.try_to_quaternion(), Err(AttitudeError::NonFinite));
    assert_eq!(m.to_quaternion(), UnitQuaternion::IDENTITY);
    m.rows[1][2] = f32::INFINITY;
    assert_eq!(m.try_to_quaternion(), Err(AttitudeError::NonFinite));
    // Finite garbage gives some unit quaternion, never NaN.
    for garbage in [
        [[0.0f32; 3]; 3],
        [[1e38; 3]; 3],
        [[-5.0, 3.0, 1.0], [2.0, -7.0, 0.5], [9.0, 1.0, -1.0]],
    ] {
        let q = Dcm::from_rows(garbage).to_quaternion();
        assert!((q.norm() - 1.0).abs() < 1e-6, "{garbage:?} -> {q:?}");
    }
}

#[test]
fn axis_angle_with_bad_axis_is_identity() {
    assert_eq!(
        UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 0.0], 1.0),
        UnitQuaternion::IDENTITY
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_axis_angle([f32::NAN, 0.0, 1.0], 1.0),
        UnitQuaternion::IDENTITY
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], f32::NAN),
        UnitQuaternion::IDENTITY
    );
    let q = UnitQuaternion::<f32>::from_axis_angle([1e-30, 0.0, 0.0], 1.0);
    assert!(
        (q.q1 - 0.5f32.sin()).abs() < 1e-7,
        "tiny axis still a direction: {q:?}"
    );
}

#[test]
fn dcm_elements_are_read_by_name_not_by_a_runtime_index() {
    // Nine distinct elements, so a swapped accessor cannot pass.
    let rows = [
        [11.0f32, 12.0, 13.0],
        [21.0, 22.0, 23.0],
        [31.0, 32.0, 33.0],
    ];
    let c = Dcm::from_rows(rows);
    let named = [
        [c.t11(), c.t12(), c.t13()],
        [c.t21(), c.t22(), c.t23()],
        [c.t31(), c.t32(), c.t33()],
    ];
    assert_eq!(named, rows);
    assert_eq!(c.rows(), rows);
}
