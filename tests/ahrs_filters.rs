//! Mahony and Madgwick: ENU frames, initialization, convergence, bias learning. The answers to
//! bad samples, shared with the decoupled filter, are in `filter_contract.rs`.

use attitude::ahrs::{
    initial_attitude, AccelStatus, AttitudeFilter, ConfigError, Madgwick, MadgwickConfig,
    MagStatus, Mahony, MahonyConfig, SampleGate,
};
use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
use attitude::UnitQuaternion;
use attitude::{Quaternion, TextbookEuler};

const G: f64 = 9.80665;
/// Berlin-like field in ENU, µT: north and down (dip ≈ 68°).
const MAG_ENU: [f64; 3] = [0.0, 18.0, -45.0];
const DT: f64 = 1.0 / 285.714;

/// What a still sensor at attitude `q` (sensor relative to ENU) measures.
fn measure(q: &Quaternion<f64>) -> ([f64; 3], [f64; 3]) {
    (
        q.rotate_nav_to_body([0.0, 0.0, G]),
        q.rotate_nav_to_body(MAG_ENU),
    )
}

fn mahony() -> Mahony<f64> {
    Mahony::new(MahonyConfig::classic(0.74, 0.0012)).unwrap()
}

fn madgwick() -> Madgwick<f64> {
    Madgwick::new(MadgwickConfig::new(0.12)).unwrap()
}

fn attitudes() -> Vec<Quaternion<f64>> {
    let mut v = vec![Quaternion::IDENTITY];
    for (h, p, r) in [
        (90.0, 0.0, 0.0),
        (-135.0, 0.0, 0.0),
        (30.0, 20.0, -10.0),
        (200.0, -45.0, 60.0),
        (10.0, 80.0, 5.0),
        (-60.0, 10.0, 170.0),
    ] {
        v.push(
            TextbookEuler::from_degrees(HeadingDeg(h), PitchDeg(p), RollDeg(r))
                .to_quaternion()
                .into_inner(),
        );
    }
    v
}

#[test]
fn flat_sensor_with_field_along_y_is_identity_and_rotated_90_is_heading_90() {
    // Flat, magnetometer's horizontal part along sensor +y: sensor axes = ENU axes.
    let q = initial_attitude::<f64>([0.0, 0.0, G], Some([0.0, 20.0, -40.0])).unwrap();
    assert!(q.into_inner().angle_to(&Quaternion::IDENTITY) < 1e-12);
    // Turned 90° clockwise (nose east): the field arrives along sensor −x... measured, not
    // assumed: rotate the ENU field into the turned sensor.
    let turned = TextbookEuler::<f64>::from_degrees(HeadingDeg(90.0), PitchDeg(0.0), RollDeg(0.0))
        .to_quaternion();
    let (a, m) = measure(&turned);
    assert!(m[0] < -10.0 && m[1].abs() < 1e-9); // north is to the sensor's left
    let q = initial_attitude(a, Some(m)).unwrap();
    assert!((q.to_textbook_euler().heading_deg() - 90.0).abs() < 1e-9);
    // The filters hold those attitudes (no drift from a consistent, still sample).
    for truth in [Quaternion::IDENTITY, turned.into_inner()] {
        let (a, m) = measure(&truth);
        let mut f1 = mahony();
        let mut f2 = madgwick();
        f1.initialize(a, Some(m)).unwrap();
        f2.initialize(a, Some(m)).unwrap();
        for _ in 0..2000 {
            for r in [
                f1.update([0.0; 3], a, Some(m), DT),
                f2.update([0.0; 3], a, Some(m), DT),
            ] {
                assert_eq!((r.accel, r.mag), (AccelStatus::Used, MagStatus::Used));
                assert!(r.is_reliable());
            }
        }
        assert!(f1.quaternion().into_inner().angle_to(&truth) < 1e-9);
        // Madgwick's normalized step chatters at the β·dt level around the optimum.
        assert!(f2.quaternion().into_inner().angle_to(&truth) < 2.0 * 0.12 * DT);
    }
}

#[test]
fn initialization_recovers_any_attitude_and_tilt_only_keeps_heading_free() {
    for truth in attitudes() {
        let (a, m) = measure(&truth);
        let q = initial_attitude(a, Some(m)).unwrap();
        assert!(q.into_inner().angle_to(&truth) < 1e-9, "{truth:?} -> {q:?}");
        // Without magnetometer: same up direction, heading unconstrained.
        let q = initial_attitude::<f64>(a, None).unwrap();
        let up = q.rotate_body_to_nav([a[0] / G, a[1] / G, a[2] / G]);
        assert!((up[2] - 1.0).abs() < 1e-12, "{up:?}");
    }
    // Upside down, exactly: still a valid attitude.
    let q = initial_attitude::<f32>([0.0, 0.0, -9.81], None).unwrap();
    assert!((q.rotate_body_to_nav([0.0, 0.0, -1.0])[2] - 1.0).abs() < 1e-6);
    // f32 too.
    let q = initial_attitude::<f32>([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0])).unwrap();
    assert!(q.into_inner().angle_to(&Quaternion::IDENTITY) < 1e-6);
}

#[test]
fn both_filters_converge_from_a_wrong_start_in_9_and_6_axes() {
    for truth in attitudes() {
        let (a, m) = measure(&truth);
        let start = truth * UnitQuaternion::from_axis_angle([0.6, -0.8, 0.0], 0.5).into_inner();
        // No integral here: it would wind up during the transient and then decay with its own,
        // much slower time constant (ki/kp); this test is about the proportional correction.
        let mut f1 = Mahony::<f64>::new(MahonyConfig::classic(0.74, 0.0)).unwrap();
        let mut f2 = madgwick();
        f1.set_quaternion(start).unwrap();
        f2.set_quaternion(start).unwrap();
        for _ in 0..(120.0 / DT) as usize {
            f1.update_marg([0.0; 3], a, m, DT);
            f2.update_marg([0.0; 3], a, m, DT);
        }
        // Heading is pulled in only through the horizontal field: about a 19 s time constant
        // at kp = 0.74 and this dip (measured), so 120 s leave ~1e-4 rad of a 0.5 rad start.
        assert!(
            f1.quaternion().into_inner().angle_to(&truth) < 1e-3,
            "mahony {truth:?}"
        );
        assert!(
            f2.quaternion().into_inner().angle_to(&truth) < 1e-3,
            "madgwick {truth:?}"
        );
        // 6-axis: the tilt converges, the heading is whatever the start had.
        let mut f1 = mahony();
        let mut f2 = madgwick();
        f1.set_quaternion(start).unwrap();
        f2.set_quaternion(start).unwrap();
        for _ in 0..(60.0 / DT) as usize {
            f1.update_imu([0.0; 3], a, DT);
            f2.update_imu([0.0; 3], a, DT);
        }
        for q in [f1.quaternion(), f2.quaternion()] {
            let up = q.rotate_body_to_nav([a[0] / G, a[1] / G, a[2] / G]);
            assert!(up[2] > 1.0 - 1e-6, "{truth:?}: {up:?}");
        }
    }
}

#[test]
fn mahony_integral_learns_a_constant_gyro_bias() {
    let truth =
        TextbookEuler::<f64>::from_degrees(HeadingDeg(40.0), PitchDeg(10.0), RollDeg(-20.0))
            .to_quaternion();
    let (a, m) = measure(&truth);
    let bias = [0.01, -0.02, 0.015];
    // Heading is corrected only through the horizontal field (cos² of the dip ≈ 0.14 of the
    // gain), so the z bias is learnt slowest: gains chosen for a ≈ 7 s time constant there.
    let mut f = Mahony::<f64>::new(MahonyConfig::classic(2.0, 0.2)).unwrap();
    f.initialize(a, Some(m)).unwrap();
    for _ in 0..(200.0 / DT) as usize {
        f.update(bias, a, Some(m), DT);
    }
    let i = f.integral_rad_s();
    for k in 0..3 {
        assert!((i[k] + bias[k]).abs() < 1e-5, "{i:?} vs {bias:?}");
    }
    assert!(f.quaternion().into_inner().angle_to(&truth) < 1e-5);
    // Clamp: with a limit below the bias, the integral stops at the limit.
    let mut cfg = MahonyConfig::classic(1.0, 0.05);
    cfg.integral_limit_rad_s = Some(0.005);
    let mut f = Mahony::<f64>::new(cfg).unwrap();
    f.initialize(a, Some(m)).unwrap();
    for _ in 0..(100.0 / DT) as usize {
        f.update(bias, a, Some(m), DT);
        assert!(f.integral_rad_s().iter().all(|v| v.abs() <= 0.005));
    }
    // Spin limit: while rotating faster than the limit, the integral does not move.
    let mut cfg = MahonyConfig::classic(1.0, 0.05);
    cfg.integral_spin_limit_rad_s = Some(0.5);
    let mut f = Mahony::<f64>::new(cfg).unwrap();
    f.initialize(a, Some(m)).unwrap();
    for _ in 0..100 {
        f.update([0.0, 0.0, 1.0], a, Some(m), DT);
    }
    assert_eq!(f.integral_rad_s(), [0.0; 3]);
}

#[test]
fn accelerometer_outside_the_band_is_not_used() {
    let gate = SampleGate {
        accel_tolerance: Some(0.1),
        ..SampleGate::default()
    };
    let mut cfg = MahonyConfig::classic(0.74, 0.0);
    cfg.gate = gate;
    let mut m1 = Mahony::<f32>::new(cfg).unwrap();
    let mut cfg = MadgwickConfig::new(0.12f32);
    cfg.gate = gate;
    let mut m2 = Madgwick::<f32>::new(cfg).unwrap();
    for (acc, expected) in [
        ([0.0, 0.0, 9.80665], AccelStatus::Used),
        ([0.0, 0.0, 10.7], AccelStatus::Used),
        ([0.0, 0.0, 10.9], AccelStatus::OutsideBand), // 1.11 g
        ([0.0, 5.0, 6.0], AccelStatus::OutsideBand),  // 0.80 g
        ([0.0, 0.0, 0.0], AccelStatus::Zero),
    ] {
        assert_eq!(
            m1.update([0.0; 3], acc, None, 0.01).accel,
            expected,
            "{acc:?}"
        );
        assert_eq!(
            m2.update([0.0; 3], acc, None, 0.01).accel,
            expected,
            "{acc:?}"
        );
    }
}

#[test]
fn invalid_gains_are_rejected_when_configuring() {
    for (kp, ki, name) in [
        (-0.1, 0.0, "kp"),
        (f64::NAN, 0.0, "kp"),
        (0.5, -1e-9, "ki"),
        (0.5, f64::INFINITY, "ki"),
    ] {
        let e = Mahony::<f64>::new(MahonyConfig::classic(kp, ki)).unwrap_err();
        assert_eq!(e.parameter(), name);
    }
    let c = MahonyConfig::<f32> {
        integral_limit_rad_s: Some(0.0),
        ..MahonyConfig::default()
    };
    assert_eq!(
        Mahony::<f32>::new(c).unwrap_err(),
        ConfigError::NotPositive("integral_limit_rad_s")
    );
    let mut c = MahonyConfig::<f32>::default();
    c.gate.max_dt_s = f32::NAN;
    assert_eq!(
        Mahony::<f32>::new(c).unwrap_err(),
        ConfigError::NonFinite("max_dt_s")
    );
    for beta in [-0.01, f64::NAN, f64::NEG_INFINITY] {
        assert!(Madgwick::<f64>::new(MadgwickConfig::new(beta)).is_err());
    }
    let mut c = MadgwickConfig::new(0.1f64);
    c.gate.gravity = 0.0;
    assert_eq!(
        Madgwick::<f64>::new(c).unwrap_err(),
        ConfigError::NotPositive("gravity")
    );
    // Zero gains are valid (pure gyro integration).
    assert!(Madgwick::<f64>::new(MadgwickConfig::new(0.0)).is_ok());
    assert!(Mahony::<f64>::new(MahonyConfig::classic(0.0, 0.0)).is_ok());
}

#[test]
fn madgwick_reference_field_factor_two_changes_the_estimate() {
    // Tilt and heading off at once, still sensor: with the report's 2·b the magnetometer's
    // gradient has the accelerometer's weight; halved (x-io C, BROAD copy) it weighs less, so
    // the two variants take different paths to the same optimum.
    let truth = TextbookEuler::<f64>::from_degrees(HeadingDeg(20.0), PitchDeg(5.0), RollDeg(0.0))
        .to_quaternion();
    let (a, m) = measure(&truth);
    let start =
        truth.into_inner() * UnitQuaternion::from_axis_angle([0.3, 0.2, 0.9], 0.4).into_inner();
    let mut paper = madgwick();
    let mut cfg = MadgwickConfig::new(0.12);
    cfg.halve_mag_reference = true;
    let mut halved = Madgwick::<f64>::new(cfg).unwrap();
    paper.set_quaternion(start).unwrap();
    halved.set_quaternion(start).unwrap();
    let mut max_gap = 0.0f64;
    for _ in 0..(30.0 / DT) as usize {
        paper.update_marg([0.0; 3], a, m, DT);
        halved.update_marg([0.0; 3], a, m, DT);
        max_gap = max_gap.max(
            paper
                .quaternion()
                .into_inner()
                .angle_to(&halved.quaternion()),
        );
    }
    assert!(max_gap > 0.01, "paths should differ: {max_gap}");
    assert!(paper.quaternion().into_inner().angle_to(&truth) < 1e-3);
    assert!(halved.quaternion().into_inner().angle_to(&truth) < 1e-3);
}

#[test]
fn f32_filters_run_and_match_f64_closely() {
    let truth =
        TextbookEuler::<f64>::from_degrees(HeadingDeg(-70.0), PitchDeg(15.0), RollDeg(25.0))
            .to_quaternion();
    let (a, m) = measure(&truth);
    let to32 = |v: [f64; 3]| v.map(|x| x as f32);
    let mut f64f = mahony();
    let mut f32f = Mahony::<f32>::new(MahonyConfig::classic(0.74, 0.0012)).unwrap();
    f64f.initialize(a, Some(m)).unwrap();
    f32f.initialize(to32(a), Some(to32(m))).unwrap();
    for k in 0..10_000 {
        let t = k as f64 * DT;
        let g = [0.5 * (3.0 * t).sin(), 0.3 * (2.0 * t).cos(), 0.2];
        f64f.update(g, a, Some(m), DT);
        f32f.update(to32(g), to32(a), Some(to32(m)), DT as f32);
    }
    let q = f32f.quaternion().to_array().map(|x| x as f64);
    assert!(Quaternion::from_array(q).angle_to(&f64f.quaternion()) < 1e-4);
}

/// Mahony's paper formulation in its own north-west-up earth frame (field in the x–z plane),
/// written independently with quaternion operations.
struct MahonyNwu {
    q: Quaternion<f64>,
    integral: [f64; 3],
    kp: f64,
    ki: f64,
}

impl MahonyNwu {
    fn update(&mut self, gyro: [f64; 3], accel: [f64; 3], mag: [f64; 3], dt: f64) {
        let unit = |v: [f64; 3]| {
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|x| x / n)
        };
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let (a, m) = (unit(accel), unit(mag));
        let v = self.q.rotate_nav_to_body([0.0, 0.0, 1.0]);
        let h = self.q.rotate_body_to_nav(m);
        let w = self
            .q
            .rotate_nav_to_body([(h[0] * h[0] + h[1] * h[1]).sqrt(), 0.0, h[2]]);
        // The crate's gate: a field within 0.57° of the estimated vertical gives no heading.
        let mv = cross(m, v);
        let e2 = if (mv[0] * mv[0] + mv[1] * mv[1] + mv[2] * mv[2]).sqrt() < 0.01 {
            [0.0; 3]
        } else {
            cross(m, w)
        };
        let e1 = cross(a, v);
        let mut omega = gyro;
        for k in 0..3 {
            let e = e1[k] + e2[k];
            self.integral[k] += self.ki * e * dt;
            omega[k] += self.kp * e + self.integral[k];
        }
        let dq = self.q * Quaternion::new(0.0, omega[0], omega[1], omega[2]);
        let s = 0.5 * dt;
        self.q = Quaternion::new(
            self.q.q0 + dq.q0 * s,
            self.q.q1 + dq.q1 * s,
            self.q.q2 + dq.q2 * s,
            self.q.q3 + dq.q3 * s,
        )
        .try_normalize()
        .unwrap()
        .into_inner();
    }
}

#[test]
fn mahony_in_enu_equals_the_nwu_formulation_turned_by_90_degrees() {
    // BROAD runs the x-io (NWU) filters and reports Rz(+90°) ⊗ q; this filter works in ENU
    // directly. Mahony's correction uses only sensor-frame vectors, so the two agree exactly.
    let mut enu = Mahony::<f64>::new(MahonyConfig::classic(0.74, 0.0012)).unwrap();
    let truth0 =
        TextbookEuler::<f64>::from_degrees(HeadingDeg(25.0), PitchDeg(-10.0), RollDeg(15.0))
            .to_quaternion();
    let (a0, m0) = measure(&truth0);
    enu.initialize(a0, Some(m0)).unwrap();
    let mut nwu = MahonyNwu {
        q: turn_z(-core::f64::consts::FRAC_PI_2) * enu.quaternion().into_inner(),
        integral: [0.0; 3],
        kp: 0.74,
        ki: 0.0012,
    };
    let mut worst = 0.0f64;
    for k in 0..20_000 {
        let t = k as f64 * DT;
        let truth = truth0.into_inner()
            * UnitQuaternion::from_axis_angle([0.3, 1.0, -0.4], 0.8 * (0.7 * t).sin()).into_inner();
        let (a, m) = measure(&truth);
        // A biased, wobbling gyro and a disturbed accelerometer so the correction works hard.
        let gyro = [0.02 + 0.5 * (1.1 * t).cos(), -0.01, 0.3 * (0.4 * t).sin()];
        let a = [a[0] + 2.0 * (3.0 * t).sin(), a[1], a[2] - 1.0];
        enu.update(gyro, a, Some(m), DT);
        nwu.update(gyro, a, m, DT);
        worst = worst.max(
            enu.quaternion()
                .into_inner()
                .angle_to(&(turn_z(core::f64::consts::FRAC_PI_2) * nwu.q)),
        );
    }
    assert!(worst < 1e-9, "{worst}");
}

#[test]
fn mahony_heading_only_magnetometer_never_tilts_the_estimate() {
    // Flat truth, the estimate 40° off in heading: the full cross product (classic) tips the
    // estimate while it turns it back; the heading-only projection turns it about the vertical.
    let truth = TextbookEuler::<f64>::from_degrees(HeadingDeg(10.0), PitchDeg(0.0), RollDeg(0.0))
        .to_quaternion();
    let (a, m) = measure(&truth);
    let start = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 40f64.to_radians()).into_inner()
        * truth.into_inner();
    let mut worst_tilt = [0.0f64; 2];
    for (k, heading_only) in [false, true].into_iter().enumerate() {
        let mut cfg = MahonyConfig::classic(0.74, 0.0);
        cfg.mag_heading_only = heading_only;
        let mut f = Mahony::<f64>::new(cfg).unwrap();
        f.set_quaternion(start).unwrap();
        for _ in 0..(60.0 / DT) as usize {
            f.update([0.0; 3], a, Some(m), DT);
            let up = f.quaternion().rotate_body_to_nav(a.map(|x| x / G));
            worst_tilt[k] = worst_tilt[k].max(up[2].min(1.0).acos());
        }
        assert!(
            f.quaternion().into_inner().angle_to(&truth) < 0.05,
            "{heading_only}"
        );
    }
    println!(
        "largest tilt error while converging: classic {:.3}°, heading only {:.2e}°",
        worst_tilt[0].to_degrees(),
        worst_tilt[1].to_degrees()
    );
    assert!(worst_tilt[0].to_degrees() > 1.0, "{worst_tilt:?}");
    assert!(worst_tilt[1].to_degrees() < 1e-4, "{worst_tilt:?}");
}

/// The navigation frame turned about its z axis by `angle` (the sensor frame kept).
fn turn_z(angle: f64) -> Quaternion<f64> {
    UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], angle).into_inner()
}
