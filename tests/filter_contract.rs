//! One contract for every filter: the same bad sample gets the same `UpdateReport` from Mahony,
//! Madgwick and the decoupled filter, the same start errors, the same setters and outputs,
//! and no input turns any state into NaN.

use attitude::ahrs::Madgwick;
use attitude::ahrs::{
    initial_attitude, AccelStatus, AttitudeFilter, DecoupledFilter, DecoupledParams, DtStatus,
    GyroStatus, InitError, MadgwickConfig, MagStatus, Mahony, MahonyConfig, SampleGate,
    UpdateReport,
};
use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
use attitude::{AttitudeError, Quaternion, Real, TextbookEuler, UnitQuaternion};

const G: f64 = 9.80665;
/// Berlin-like field in ENU, µT: north and down (dip ≈ 68°).
const MAG_ENU: [f64; 3] = [0.0, 18.0, -45.0];
const DT: f64 = 1.0 / 285.714;
/// The gyro range the table configures (every filter the same): 30 rad/s.
const RANGE_RAD_S: f64 = 30.0;

/// The gate every filter of the table runs with: a known gyro range and a ±20 % band.
fn gate<F: Real>() -> SampleGate<F> {
    SampleGate {
        gyro_range_rad_s: Some(F::from_f64(RANGE_RAD_S)),
        accel_tolerance: Some(F::from_f64(0.2)),
        ..SampleGate::default()
    }
}

type Make<F> = fn(SampleGate<F>) -> Box<dyn AttitudeFilter<F>>;

/// Every filter, by name, built with the given gate.
fn filters<F: Real>() -> Vec<(&'static str, Make<F>)> {
    vec![
        ("mahony classic", |g| {
            let mut c = MahonyConfig::classic(F::from_f64(0.74), F::from_f64(0.0012));
            c.gate = g;
            Box::new(Mahony::<F>::new(c).unwrap())
        }),
        ("mahony default", |gate| {
            let c = MahonyConfig {
                gate,
                ..MahonyConfig::default()
            };
            Box::new(Mahony::<F>::new(c).unwrap())
        }),
        ("madgwick", |gate| {
            let c = MadgwickConfig {
                gate,
                ..MadgwickConfig::default()
            };
            Box::new(Madgwick::<F>::new(c).unwrap())
        }),
        ("decoupled", |gate| {
            let p = DecoupledParams {
                gate,
                ..DecoupledParams::default()
            };
            Box::new(DecoupledFilter::<F>::new(p).unwrap())
        }),
        // Every stage switch off: what is left answers bad input the same way.
        ("decoupled, switches off", |gate| {
            let mut p = DecoupledParams {
                gate,
                ..DecoupledParams::default()
            };
            p.inclination.adaptive = false;
            p.bias.at_rest = false;
            p.bias.in_motion = false;
            p.heading.reject_disturbances = false;
            p.heading.learn_sensor_offset = false;
            Box::new(DecoupledFilter::<F>::new(p).unwrap())
        }),
    ]
}

fn truth() -> Quaternion<f64> {
    TextbookEuler::<f64>::from_degrees(HeadingDeg(30.0), PitchDeg(20.0), RollDeg(-10.0))
        .to_quaternion()
        .into_inner()
}

/// What a still sensor at attitude `q` (sensor relative to ENU) measures.
fn measure(q: &Quaternion<f64>) -> ([f64; 3], [f64; 3]) {
    (
        q.rotate_nav_to_body([0.0, 0.0, G]),
        q.rotate_nav_to_body(MAG_ENU),
    )
}

fn cast<F: Real>(v: [f64; 3]) -> [F; 3] {
    v.map(F::from_f64)
}

/// A filter started at `truth()` and run still for a moment.
fn started<F: Real>(make: Make<F>) -> Box<dyn AttitudeFilter<F>> {
    let (a, m) = measure(&truth());
    let mut f = make(gate());
    f.initialize(cast(a), Some(cast(m))).unwrap();
    for _ in 0..50 {
        f.update([F::ZERO; 3], cast(a), Some(cast(m)), F::from_f64(DT));
    }
    f
}

/// One row of the table: a sample and the report every filter must give.
struct Row {
    what: &'static str,
    gyro: [f64; 3],
    accel: [f64; 3],
    mag: Option<[f64; 3]>,
    dt: f64,
    expect: (DtStatus, GyroStatus, AccelStatus, MagStatus),
}

fn rows() -> Vec<Row> {
    use AccelStatus as A;
    use DtStatus as D;
    use GyroStatus as Gy;
    use MagStatus as M;
    let (a, m) = measure(&truth());
    let up_b = truth().rotate_nav_to_body([0.0, 0.0, 1.0]);
    let gyro = [0.1, -0.2, 0.3];
    let (nan, inf) = (f64::NAN, f64::INFINITY);
    let row = |what, gyro, accel, mag, dt, expect| Row {
        what,
        gyro,
        accel,
        mag,
        dt,
        expect,
    };
    let rejected = |what, g: [f64; 3], dt, d, gy| {
        row(what, g, a, Some(m), dt, (d, gy, A::Skipped, M::Skipped))
    };
    vec![
        row(
            "good",
            gyro,
            a,
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::Used),
        ),
        row(
            "6-axis",
            gyro,
            a,
            None,
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::Absent),
        ),
        rejected("NaN gyro", [nan, 0.0, 0.0], DT, D::Ok, Gy::NonFinite),
        rejected("+inf gyro", [0.0, inf, 0.0], DT, D::Ok, Gy::NonFinite),
        rejected("-inf gyro", [0.0, 0.0, -inf], DT, D::Ok, Gy::NonFinite),
        rejected(
            "150 rad/s gyro",
            [0.0, 150.0, 0.0],
            DT,
            D::Ok,
            Gy::OverRange,
        ),
        rejected(
            "-101 rad/s gyro",
            [-101.0, 0.0, 0.0],
            DT,
            D::Ok,
            Gy::OverRange,
        ),
        row(
            "gyro at the range",
            [0.0, 0.0, -RANGE_RAD_S],
            a,
            Some(m),
            DT,
            (D::Ok, Gy::Saturated, A::Used, M::Used),
        ),
        rejected("dt 0", gyro, 0.0, D::NotPositive, Gy::Skipped),
        rejected("dt negative", gyro, -DT, D::NotPositive, Gy::Skipped),
        rejected("dt NaN", gyro, nan, D::NonFinite, Gy::Skipped),
        rejected("dt inf", gyro, inf, D::NonFinite, Gy::Skipped),
        rejected("dt 0.7 s", gyro, 0.7, D::TooLong, Gy::Skipped),
        rejected(
            "dt NaN and gyro NaN",
            [nan; 3],
            nan,
            D::NonFinite,
            Gy::Skipped,
        ),
        row(
            "zero accel",
            gyro,
            [0.0; 3],
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::Zero, M::Used),
        ),
        row(
            "NaN accel",
            gyro,
            [nan, 0.0, 9.8],
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::NonFinite, M::Used),
        ),
        row(
            "inf accel",
            gyro,
            [0.0, -inf, 9.8],
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::NonFinite, M::Used),
        ),
        row(
            "accel 2 g",
            gyro,
            a.map(|x| 2.0 * x),
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::OutsideBand, M::Used),
        ),
        row(
            "accel 0.5 g",
            gyro,
            a.map(|x| 0.5 * x),
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::OutsideBand, M::Used),
        ),
        row(
            "accel 1e6 g",
            gyro,
            a.map(|x| 1e6 * x),
            Some(m),
            DT,
            (D::Ok, Gy::Integrated, A::OverRange, M::Used),
        ),
        row(
            "zero mag",
            gyro,
            a,
            Some([0.0; 3]),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::Zero),
        ),
        row(
            // Finite, but 300 times the strongest Earth field and beyond any sensor's range.
            "mag 15000 µT",
            gyro,
            a,
            Some([12000.0, 9000.0, 0.0]),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::OverRange),
        ),
        row(
            "NaN mag",
            gyro,
            a,
            Some([nan, 1.0, 1.0]),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::NonFinite),
        ),
        row(
            "inf mag",
            gyro,
            a,
            Some([inf, 0.0, 0.0]),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::NonFinite),
        ),
        row(
            "mag parallel to gravity",
            gyro,
            a,
            Some(a.map(|x| -4.0 * x)),
            DT,
            (D::Ok, Gy::Integrated, A::Used, M::ParallelToGravity),
        ),
        row(
            "mag parallel to the estimated up, accel zero",
            gyro,
            [0.0; 3],
            Some(up_b.map(|x| 40.0 * x)),
            DT,
            (D::Ok, Gy::Integrated, A::Zero, M::ParallelToGravity),
        ),
        row(
            "all bad but gyro",
            gyro,
            [nan; 3],
            Some([0.0; 3]),
            DT,
            (D::Ok, Gy::Integrated, A::NonFinite, M::Zero),
        ),
    ]
}

fn check_table<F: Real>() {
    let huge_mag = F::from_f64(f64::MAX.sqrt() * 2.0).is_finite();
    for (name, make) in filters::<F>() {
        let mut table = rows();
        if huge_mag {
            // Finite, but its squared norm overflows (only representable in f64).
            table.push(Row {
                what: "mag 1e200",
                gyro: [0.1, -0.2, 0.3],
                accel: measure(&truth()).0,
                mag: Some([1e200, 0.0, 0.0]),
                dt: DT,
                expect: (
                    DtStatus::Ok,
                    GyroStatus::Integrated,
                    AccelStatus::Used,
                    MagStatus::NonFinite,
                ),
            });
        }
        for r in table {
            let mut f = started(make);
            let before = f.quaternion();
            let got = f.update(
                cast(r.gyro),
                cast(r.accel),
                r.mag.map(cast),
                F::from_f64(r.dt),
            );
            let (dt, gyro, accel, mag) = r.expect;
            let want = UpdateReport {
                dt,
                gyro,
                accel,
                mag,
                initialising: false,
                recovering: gyro == GyroStatus::Saturated,
            };
            assert_eq!(got, want, "{name}: {}", r.what);
            let q = f.quaternion();
            assert!(
                q.to_array().iter().all(|c| c.is_finite()),
                "{name}: {}",
                r.what
            );
            if got.is_rejected() {
                assert_eq!(q, before, "{name}: {} changed the state", r.what);
            } else {
                assert_ne!(q, before, "{name}: {} did not integrate", r.what);
            }
            // A sensor that read garbage (NaN, zero, over range) makes the step unreliable
            // even when the gyro carried it.
            let garbage = matches!(
                accel,
                AccelStatus::NonFinite | AccelStatus::Zero | AccelStatus::OverRange
            ) || matches!(
                mag,
                MagStatus::NonFinite | MagStatus::Zero | MagStatus::OverRange
            );
            assert_eq!(
                got.is_reliable(),
                !got.is_rejected() && gyro != GyroStatus::Saturated && !garbage,
                "{name}: {}",
                r.what
            );
        }
    }
}

#[test]
fn every_filter_gives_the_same_report_for_the_same_sample() {
    check_table::<f64>();
    check_table::<f32>();
}

#[test]
fn every_filter_uses_the_same_default_gate() {
    let g = SampleGate::<f32>::default();
    assert_eq!(MahonyConfig::<f32>::default().gate, g);
    assert_eq!(MahonyConfig::<f32>::classic(0.5, 0.0).gate, g);
    assert_eq!(MadgwickConfig::<f32>::default().gate, g);
    assert_eq!(DecoupledParams::<f32>::default().gate, g);
    // And so the same answer to the samples the issue found answered differently.
    let (a, m) = measure(&truth());
    for (name, make) in filters::<f64>() {
        let mut f = make(SampleGate::default());
        f.initialize(a, Some(m)).unwrap();
        for (gyro, dt, expect) in [
            ([150.0, 0.0, 0.0], DT, (DtStatus::Ok, GyroStatus::OverRange)),
            ([0.0; 3], 0.7, (DtStatus::TooLong, GyroStatus::Skipped)),
        ] {
            let r = f.update(gyro, a, Some(m), dt);
            assert_eq!((r.dt, r.gyro), expect, "{name}");
        }
        assert_eq!(
            f.update([0.0; 3], a, Some([0.0; 3]), DT).mag,
            MagStatus::Zero,
            "{name}"
        );
        assert_eq!(
            f.initialize(a, Some(a)),
            Err(InitError::MagParallelToGravity),
            "{name}"
        );
    }
}

#[test]
fn every_filter_refuses_the_same_start_samples_and_keeps_its_state() {
    let (a, m) = measure(&truth());
    let nan = f64::NAN;
    let cases = [
        ([nan, 0.0, 9.8], Some(m), InitError::NonFiniteAccel),
        ([0.0, f64::INFINITY, 9.8], None, InitError::NonFiniteAccel),
        ([0.0; 3], Some(m), InitError::ZeroAccel),
        ([0.0; 3], None, InitError::ZeroAccel),
        (a, Some([nan, 0.0, 0.0]), InitError::NonFiniteMag),
        (a, Some([1e200, 0.0, 0.0]), InitError::NonFiniteMag),
        (a, Some([0.0; 3]), InitError::ZeroMag),
        (a, Some([1e4, -1e4, 0.0]), InitError::MagOverRange),
        (
            a,
            Some(a.map(|x| -3.0 * x)),
            InitError::MagParallelToGravity,
        ),
        // 0.3° off the vertical: below the default 0.57°.
        (
            a,
            Some(truth().rotate_nav_to_body([0.0, 0.2, -40.0])),
            InitError::MagParallelToGravity,
        ),
    ];
    for (accel, mag, err) in cases {
        assert_eq!(initial_attitude(accel, mag), Err(err), "{accel:?} {mag:?}");
        for (name, make) in filters::<f64>() {
            let mut f = started(make);
            let before = f.quaternion();
            assert_eq!(f.initialize(accel, mag), Err(err), "{name}");
            assert_eq!(f.quaternion(), before, "{name}");
        }
    }
    // 1° off the vertical still gives a heading.
    let m1 = truth().rotate_nav_to_body([0.0, 0.7, -40.0]);
    assert!(initial_attitude(a, Some(m1)).is_ok());
    // The messages say what happened.
    assert!(InitError::ZeroAccel.to_string().contains("accelerometer"));
    assert!(InitError::ZeroAccel.to_string().contains("zero"));
    assert!(InitError::MagParallelToGravity
        .to_string()
        .contains("parallel"));
}

#[test]
fn an_update_before_any_start_starts_the_filter_from_its_sample() {
    let q = truth();
    let (a, m) = measure(&q);
    for (name, make) in filters::<f64>() {
        let mut f = make(SampleGate::default());
        // No usable accelerometer: still initialising, nothing to start from.
        let r = f.update([0.0; 3], [0.0; 3], Some(m), DT);
        assert!(
            r.initialising && r.accel == AccelStatus::Zero,
            "{name}: {r:?}"
        );
        // Nor a heading: there is no vertical to read it against.
        assert_eq!(r.mag, MagStatus::Skipped, "{name}");
        let r = f.update([0.0; 3], a, Some(m), DT);
        assert!(
            r.initialising && r.accel == AccelStatus::Used,
            "{name}: {r:?}"
        );
        assert!(
            f.quaternion().into_inner().angle_to(&q) < 1e-3,
            "{name}: {}",
            f.quaternion().into_inner().angle_to(&q)
        );
        let r = f.update([0.0; 3], a, Some(m), DT);
        assert!(!r.initialising && r.is_reliable(), "{name}: {r:?}");
        // reset: back to the state of new().
        f.reset();
        assert!(
            f.quaternion().into_inner().angle_to(&Quaternion::IDENTITY) < 1e-12,
            "{name}"
        );
        assert_eq!(f.gyro_bias_rad_s(), [0.0; 3], "{name}");
        assert!(
            f.update([0.0; 3], [0.0; 3], None, DT).initialising,
            "{name}"
        );
        // set_quaternion counts as a start.
        f.set_quaternion(q).unwrap();
        assert!(!f.update([0.0; 3], a, Some(m), DT).initialising, "{name}");
    }
}

#[test]
fn set_quaternion_and_set_heading_take_good_input_and_refuse_bad() {
    let q = truth();
    let (a, m) = measure(&q);
    for (name, make) in filters::<f64>() {
        let mut f = started(make);
        let before = f.quaternion();
        for bad in [
            Quaternion::new(0.0, 0.0, 0.0, 0.0),
            Quaternion::new(f64::NAN, 0.0, 0.0, 1.0),
            Quaternion::new(1.0, f64::INFINITY, 0.0, 0.0),
        ] {
            assert!(f.set_quaternion(bad).is_err(), "{name}");
            assert_eq!(f.quaternion(), before, "{name}");
        }
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(f.set_heading(bad), Err(AttitudeError::NonFinite), "{name}");
            assert_eq!(f.quaternion(), before, "{name}");
        }
        // A non-unit quaternion is normalized.
        let other =
            TextbookEuler::<f64>::from_degrees(HeadingDeg(-120.0), PitchDeg(5.0), RollDeg(15.0))
                .to_quaternion()
                .into_inner();
        let scaled = Quaternion::from_array(other.to_array().map(|x| 3.0 * x));
        f.set_quaternion(scaled).unwrap();
        assert!(
            f.quaternion().into_inner().angle_to(&other) < 1e-12,
            "{name}"
        );
        assert!((f.quaternion().norm() - 1.0).abs() < 1e-12, "{name}");

        // set_heading turns about the vertical only: pitch and roll stay.
        let mut f = started(make);
        let e0 = f.quaternion().to_textbook_euler();
        for heading_deg in [75.0f64, -170.0, 0.0, 181.0] {
            f.set_heading(heading_deg.to_radians()).unwrap();
            let e = f.quaternion().to_textbook_euler();
            let dh = (e.heading_deg() - heading_deg + 540.0).rem_euclid(360.0) - 180.0;
            assert!(
                dh.abs() < 1e-9,
                "{name}: {heading_deg} -> {}",
                e.heading_deg()
            );
            assert!((e.pitch_deg() - e0.pitch_deg()).abs() < 1e-9, "{name}");
            assert!((e.roll_deg() - e0.roll_deg()).abs() < 1e-9, "{name}");
        }
        // The magnetometer then pulls the heading back to magnetic north, without a jump.
        f.set_heading(0.0).unwrap();
        let right_after = f.quaternion();
        f.update([0.0; 3], a, Some(m), DT);
        assert!(
            f.quaternion().into_inner().angle_to(&right_after) < 0.01,
            "{name}"
        );
        let off = f.quaternion().into_inner().angle_to(&q);
        for _ in 0..30_000 {
            f.update([0.0; 3], a, Some(m), DT);
        }
        let back = f.quaternion().into_inner().angle_to(&q);
        assert!(back < off / 10.0 && back < 0.05, "{name}: {off} -> {back}");
    }
}

#[test]
fn linear_acceleration_is_the_measurement_minus_gravity() {
    let q = truth();
    let (a, m) = measure(&q);
    let lin_enu = [1.5, -0.5, 2.0];
    let lin_b = q.rotate_nav_to_body(lin_enu);
    let moving = [a[0] + lin_b[0], a[1] + lin_b[1], a[2] + lin_b[2]];
    for (name, make) in filters::<f64>() {
        let mut f = make(SampleGate::default());
        f.initialize(a, Some(m)).unwrap();
        let s = f.linear_accel_sensor_m_s2(moving).unwrap();
        let n = f.linear_accel_enu_m_s2(moving).unwrap();
        for k in 0..3 {
            assert!((s[k] - lin_b[k]).abs() < 1e-9, "{name}: {s:?} {lin_b:?}");
            assert!((n[k] - lin_enu[k]).abs() < 1e-9, "{name}: {n:?}");
        }
        assert_eq!(
            f.linear_accel_sensor_m_s2([f64::NAN, 0.0, 0.0]),
            None,
            "{name}"
        );
        assert_eq!(
            f.linear_accel_enu_m_s2([0.0, f64::INFINITY, 0.0]),
            None,
            "{name}"
        );
    }
}

#[test]
fn gyro_bias_estimates() {
    let q = TextbookEuler::<f64>::from_degrees(HeadingDeg(10.0), PitchDeg(0.0), RollDeg(0.0))
        .to_quaternion()
        .into_inner();
    let (a, m) = measure(&q);
    let bias = [0.01, -0.015, 0.008];
    // Mahony's bias is its integral: a faster integral gain than BROAD's (whose time
    // constant kp/ki is ten minutes) lets the test see it converge.
    let fast_integral = |ki| MahonyConfig {
        ki,
        ..MahonyConfig::default()
    };
    let filters: [(&str, Box<dyn AttitudeFilter<f64>>); 3] = [
        (
            "mahony",
            Box::new(Mahony::<f64>::new(fast_integral(0.05)).unwrap()),
        ),
        (
            "decoupled",
            Box::new(DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap()),
        ),
        (
            "madgwick",
            Box::new(Madgwick::<f64>::new(MadgwickConfig::default()).unwrap()),
        ),
    ];
    for (name, mut f) in filters {
        f.initialize(a, Some(m)).unwrap();
        for _ in 0..(120.0 / DT) as usize {
            f.update(bias, a, Some(m), DT);
        }
        let b = f.gyro_bias_rad_s();
        if name == "madgwick" {
            assert_eq!(b, [0.0; 3], "Madgwick estimates no bias");
        } else {
            for k in 0..3 {
                assert!((b[k] - bias[k]).abs() < 0.001, "{name}: {b:?}");
            }
        }
    }
}

/// A spin about the sensor x axis at 35 rad/s for 0.2 s with a gyro that clips at 30 rad/s
/// leaves a 1 rad error; then the sensor rests. The total error 1 s after the spin.
fn error_after_clipped_spin(make: Make<f64>, range: Option<f64>) -> (f64, Vec<UpdateReport>) {
    let start = Quaternion::<f64>::IDENTITY;
    let (a0, m0) = measure(&start);
    let mut f = make(SampleGate {
        gyro_range_rad_s: range,
        ..SampleGate::default()
    });
    f.initialize(a0, Some(m0)).unwrap();
    for _ in 0..300 {
        f.update([0.0; 3], a0, Some(m0), DT);
    }
    let rate = 35.0;
    let mut reports = Vec::new();
    let mut t = 0.0;
    let mut truth = start;
    while t < 0.2 {
        t += DT;
        truth = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], rate * t).into_inner();
        let (a, m) = measure(&truth);
        reports.push(f.update([rate.min(RANGE_RAD_S), 0.0, 0.0], a, Some(m), DT));
    }
    let (a, m) = measure(&truth);
    let mut error_1s = 0.0;
    for i in 0..(5.0 / DT) as usize {
        reports.push(f.update([0.0; 3], a, Some(m), DT));
        if i == (1.0 / DT) as usize {
            error_1s = f.quaternion().into_inner().angle_to(&truth).to_degrees();
        }
    }
    (error_1s, reports)
}

#[test]
fn after_gyro_saturation_every_filter_recovers_fast() {
    for (name, make) in filters::<f64>() {
        let (with, reports) = error_after_clipped_spin(make, Some(RANGE_RAD_S));
        let (without, _) = error_after_clipped_spin(make, None);
        eprintln!(
            "{name}: 1 s after the clipped spin {with:.2}° with recovery, {without:.2}° without"
        );
        assert!(with < 2.0, "{name}: {with:.2}°");
        assert!(
            without > 5.0 && with < without / 3.0,
            "{name}: {with:.2}° vs {without:.2}°"
        );
        let saturated = reports
            .iter()
            .take_while(|r| r.gyro == GyroStatus::Saturated)
            .count();
        assert_eq!(saturated, (0.2 / DT).ceil() as usize, "{name}");
        assert!(reports[..saturated]
            .iter()
            .all(|r| r.recovering && !r.is_reliable()));
        // Recovering for recovery_s (3 s) after the last saturated sample, then reliable again.
        let recovering = reports[saturated..]
            .iter()
            .take_while(|r| r.recovering)
            .count() as f64;
        assert!(
            (recovering * DT - 3.0).abs() < 2.0 * DT,
            "{name}: {}",
            recovering * DT
        );
        assert!(reports.last().unwrap().is_reliable(), "{name}");
    }
}

/// xorshift64: plain numbers mixed with NaN, ±∞, huge, tiny and subnormal values.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn pick(&mut self) -> f64 {
        const SPECIALS: [f64; 9] = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e-300,
            5e-324,
            3.0e38,
        ];
        let r = self.next();
        if r % 4 == 0 {
            SPECIALS[(r >> 8) as usize % SPECIALS.len()]
        } else {
            ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 40.0
        }
    }
}

fn storm<F: Real>() {
    for (name, make) in filters::<F>() {
        let mut f = started(make);
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for i in 0..20_000 {
            let g = [rng.pick() * 0.2, rng.pick() * 0.2, rng.pick() * 0.2];
            let acc = [rng.pick(), rng.pick(), rng.pick()];
            let mag = [rng.pick(), rng.pick(), rng.pick()];
            let dt = match rng.next() % 5 {
                0 => rng.pick(),
                _ => DT,
            };
            let r = f.update(cast(g), cast(acc), Some(cast(mag)), F::from_f64(dt));
            if r.is_rejected() {
                assert_eq!(r.accel, AccelStatus::Skipped);
            }
            if i % 1000 == 0 {
                let _ = f.initialize(cast(acc), Some(cast(mag)));
                let _ = f.set_heading(F::from_f64(rng.pick()));
            }
            let q = f.quaternion();
            assert!(q.to_array().iter().all(|c| c.is_finite()), "{name}");
            assert!((q.norm().to_f64() - 1.0).abs() < 1e-5, "{name}");
            assert!(f.gyro_bias_rad_s().iter().all(|b| b.is_finite()), "{name}");
        }
    }
}

#[test]
fn no_sample_turns_any_state_into_nan() {
    storm::<f64>();
    storm::<f32>();
}

#[test]
fn the_decoupled_filter_reports_its_magnetic_disturbance_state() {
    let q = truth();
    let (a, m) = measure(&q);
    let mut f = DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap();
    f.initialize(a, Some(m)).unwrap();
    for _ in 0..3000 {
        assert_eq!(f.update([0.0; 3], a, Some(m), DT).mag, MagStatus::Used);
    }
    assert!(!f.mag_disturbed());
    assert_eq!(f.mag_disturbed_s(), 0.0);
    // A magnet nearby for 2 s: the field 60 % stronger.
    let disturbed = m.map(|x| 1.6 * x);
    let n = (2.0 / DT) as usize;
    for _ in 0..n {
        assert_eq!(
            f.update([0.0; 3], a, Some(disturbed), DT).mag,
            MagStatus::Disturbed
        );
    }
    assert!(f.mag_disturbed());
    assert!(
        (f.mag_disturbed_s() - n as f64 * DT).abs() < 1e-9,
        "{}",
        f.mag_disturbed_s()
    );
    // Absent or unusable samples say nothing about the field: the state is kept.
    assert_eq!(f.update([0.0; 3], a, None, DT).mag, MagStatus::Absent);
    assert_eq!(
        f.update([0.0; 3], a, Some([0.0; 3]), DT).mag,
        MagStatus::Zero
    );
    assert!(f.mag_disturbed());
    // Earth's field again: used once it has matched the reference for the decoupled filter's
    // `mag_min_undisturbed_s` (0.5 s; a moment's match may be a turning magnet's chance).
    let back: Vec<MagStatus> = (0..200)
        .map(|_| f.update([0.0; 3], a, Some(m), DT).mag)
        .collect();
    assert_eq!(back.last(), Some(&MagStatus::Used), "{back:?}");
    assert!(!f.mag_disturbed());
    assert_eq!(f.mag_disturbed_s(), 0.0);
    // reset forgets it.
    for _ in 0..10 {
        f.update([0.0; 3], a, Some(disturbed), DT);
    }
    f.reset();
    assert!(!f.mag_disturbed());
}
