//! Frame conventions, relabelling and board mounting: the same physical motion, fed in any
//! convention and through any mounting, gives the same physical attitude.

use attitude::ahrs::{
    AccelStatus, AttitudeFilter, DecoupledFilter, DecoupledParams, GyroStatus, Madgwick,
    MadgwickConfig, MagStatus, Mahony, MahonyConfig, SampleGate,
};
use attitude::euler::{PitchDeg, RollDeg, YawDeg};
use attitude::frames::{
    Attitude, BoardRotation, Convention, EnuRfu, Mounting, NedFrd, NwuFlu, UnknownBoardRotation,
};
use attitude::{Quaternion, UnitQuaternion, ZyxEuler};

const DT: f64 = 1.0 / 285.714;

fn q_of(axis: [f64; 3], angle: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(axis, angle)
}

#[test]
fn relabels_are_exact_permutations_and_compose() {
    let q = q_of([0.3, -0.2, 0.9], 0.7);
    let enu = Attitude::<f64, EnuRfu>::from_quaternion(q);
    let ned = enu.relabel::<NedFrd>().quaternion();
    assert_eq!(ned.to_array(), [q.q0, q.q2, q.q1, -q.q3]);
    let nwu = enu.relabel::<NwuFlu>().quaternion();
    assert_eq!(nwu.to_array(), [q.q0, q.q2, -q.q1, q.q3]);
    // NWU/FLU → NED/FRD is Rx(180°): (q0, q1, −q2, −q3).
    let via = Attitude::<f64, NwuFlu>::from_quaternion(nwu).relabel::<NedFrd>();
    assert_eq!(
        via.quaternion().to_array(),
        [nwu.q0, nwu.q1, -nwu.q2, -nwu.q3]
    );
    assert_eq!(via.quaternion(), ned);
    assert_eq!(enu.relabel::<NedFrd>().relabel::<EnuRfu>(), enu);
}

#[test]
fn the_nose_and_up_point_the_same_way_in_every_convention() {
    for k in 0..50 {
        let a = k as f64 * 0.37;
        let q = q_of([a.sin(), a.cos(), 0.3 * a], 0.1 + 0.06 * k as f64);
        let enu = Attitude::<f64, EnuRfu>::from_quaternion(q);
        // Nose: RFU y, FRD x, FLU x. In nav axes: ENU (e, n, u), NED (n, e, −u), NWU (n, −e, u).
        let [e, n, u] = enu.rotate_body_to_nav([0.0, 1.0, 0.0]);
        let ned = enu.relabel::<NedFrd>().rotate_body_to_nav([1.0, 0.0, 0.0]);
        let nwu = enu.relabel::<NwuFlu>().rotate_body_to_nav([1.0, 0.0, 0.0]);
        for (x, y) in [
            (ned[0], n),
            (ned[1], e),
            (ned[2], -u),
            (nwu[0], n),
            (nwu[1], -e),
            (nwu[2], u),
        ] {
            assert!((x - y).abs() < 1e-14, "{k}");
        }
        let h = enu.heading_rad();
        assert!((enu.relabel::<NedFrd>().heading_rad() - h).abs() < 1e-12);
        assert!((enu.relabel::<NwuFlu>().heading_rad() - h).abs() < 1e-12);
        // The heading is the nose's direction, clockwise from north.
        assert!((h - e.atan2(n)).abs() < 1e-12);
        // PX4's yaw is that heading.
        assert!((enu.relabel::<NedFrd>().to_euler().yaw_rad - h).abs() < 1e-12);
    }
}

#[test]
fn the_issue_14_attitude_reads_right_for_a_px4_user() {
    // Roll 5°, pitch 10°, yaw 30° in NED/FRD; the same in ENU/RFU read back in NED.
    let e = ZyxEuler::<f64>::from_degrees(RollDeg(5.0), PitchDeg(10.0), YawDeg(30.0));
    let ned = Attitude::<f64, NedFrd>::from_quaternion(e.to_quaternion());
    let back = ned.relabel::<EnuRfu>().relabel::<NedFrd>().to_euler();
    assert!((back.roll_deg() - 5.0).abs() < 1e-9);
    assert!((back.pitch_deg() - 10.0).abs() < 1e-9);
    assert!((back.yaw_deg() - 30.0).abs() < 1e-9);
    // The textbook reads heading 30°, pitch 10° (nose up) and roll 5° (right wing down).
    let t = ned.relabel::<EnuRfu>().to_euler();
    assert!((t.heading_deg() - 30.0).abs() < 1e-9);
    assert!((t.pitch_deg() - 10.0).abs() < 1e-9);
    assert!((t.roll_deg() - 5.0).abs() < 1e-9);
}

#[test]
fn every_px4_name_parses_and_matches_its_angles() {
    assert_eq!(BoardRotation::ALL.len(), 48);
    for (i, r) in BoardRotation::ALL.iter().enumerate() {
        assert_eq!(*r as usize, i);
        assert_eq!(BoardRotation::from_name(r.name()), Ok(*r));
        assert_eq!(r.name().parse::<BoardRotation>(), Ok(*r));
        let (roll, pitch, yaw) = r.angles_deg();
        let general = Mounting::<f64>::from_angles(
            RollDeg(f64::from(roll)),
            PitchDeg(f64::from(pitch)),
            YawDeg(f64::from(yaw)),
        )
        .unwrap();
        let named = Mounting::<f64>::named(*r);
        let err = named.quaternion().angle_to(&general.quaternion());
        assert!(err < 1e-12, "{r}: {err}");
        if r.is_axis_aligned() {
            // Axis-aligned: R maps each axis onto ± another, exactly to rounding.
            for axis in 0..3 {
                let mut v = [0.0; 3];
                v[axis] = 1.0;
                let b = named.sensor_to_body(v);
                let ones = b.iter().filter(|x| (x.abs() - 1.0).abs() < 1e-15).count();
                let zeros = b.iter().filter(|x| x.abs() < 1e-15).count();
                assert_eq!((ones, zeros), (1, 2), "{r} axis {axis}: {b:?}");
            }
        }
    }
    for bad in [
        "",
        "ROTATION_YAW_90",
        "Yaw_90",
        "yaw_90 ",
        "yaw90",
        "yaw_91",
        "roll_90_yaw_315",
    ] {
        assert_eq!(
            bad.parse::<BoardRotation>(),
            Err(UnknownBoardRotation),
            "{bad:?}"
        );
    }
    assert!(Mounting::<f64>::from_angles(RollDeg(f64::NAN), PitchDeg(0.0), YawDeg(0.0)).is_err());
}

#[test]
fn px4_semantics_body_is_r_times_sensor() {
    // PX4: ROTATION_YAW_90 maps sensor x to body y (Rz(90°) in FRD), ROLL_180 flips y and z.
    let y90 = Mounting::<f64>::named(BoardRotation::Yaw90);
    let b = y90.sensor_to_body([1.0, 2.0, 3.0]);
    assert!((b[0] + 2.0).abs() < 1e-14 && (b[1] - 1.0).abs() < 1e-14 && (b[2] - 3.0).abs() < 1e-14);
    let r180 = Mounting::<f64>::named(BoardRotation::Roll180);
    let b = r180.sensor_to_body([1.0, 2.0, 3.0]);
    assert!((b[0] - 1.0).abs() < 1e-14 && (b[1] + 2.0).abs() < 1e-14 && (b[2] + 3.0).abs() < 1e-14);
    // ROLL_180_YAW_90 = Rz(90°)·Rx(180°): x → y, y → x, z → −z.
    let m = Mounting::<f64>::named(BoardRotation::Roll180Yaw90);
    let b = m.sensor_to_body([1.0, 2.0, 3.0]);
    assert!((b[0] - 2.0).abs() < 1e-14 && (b[1] - 1.0).abs() < 1e-14 && (b[2] + 3.0).abs() < 1e-14);
    let back = m.body_to_sensor(b);
    assert!((back[0] - 1.0).abs() < 1e-14 && (back[1] - 2.0).abs() < 1e-14);
}

/// A synthetic flight: truth (body RFU relative to ENU), and the ideal samples in RFU.
struct Motion {
    truth: Vec<UnitQuaternion<f64>>,
    gyro: Vec<[f64; 3]>,
    acc: Vec<[f64; 3]>,
    mag: Vec<[f64; 3]>,
}

fn motion(n: usize) -> Motion {
    let start = q_of([0.2, -0.4, 1.0], 1.1);
    let field_enu = [0.0, 20.0, -40.0];
    let mut m = Motion {
        truth: vec![],
        gyro: vec![],
        acc: vec![],
        mag: vec![],
    };
    let mut q = start;
    for k in 0..n {
        let t = k as f64 * DT;
        let w = [
            0.9 * (0.7 * t).sin() + 0.01,
            0.6 * (1.3 * t).cos(),
            0.8 * (0.4 * t).sin() - 0.02,
        ];
        m.truth.push(q);
        m.gyro.push(w);
        m.acc.push(q.rotate_nav_to_body([0.0, 0.0, 9.80665]));
        m.mag.push(q.rotate_nav_to_body(field_enu));
        let dq = q_of(w, DT * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt());
        q *= dq;
    }
    m
}

/// Runs `filter` framed in `C` with `mounting` on the motion's samples rewritten into that
/// convention and mounted sensor; returns the body attitudes relabelled to ENU/RFU.
fn run<Fi: AttitudeFilter<f64>, C: Convention>(
    filter: Fi,
    rotation: BoardRotation,
    m: &Motion,
    with_mag: bool,
) -> Vec<UnitQuaternion<f64>> {
    let mounting = Mounting::<f64>::named(rotation);
    let mut f = filter.framed::<C>(mounting);
    // Body RFU → body C → sensor C (v_sensor = Rᵀ·v_body).
    let sensor = |v: [f64; 3]| mounting.body_to_sensor(C::vec_from_enu_rfu(v));
    let mut out = vec![];
    for k in 0..m.truth.len() {
        let mag = with_mag.then(|| sensor(m.mag[k]));
        let r = f.update(sensor(m.gyro[k]), sensor(m.acc[k]), mag, DT);
        assert!(!r.is_rejected());
        out.push(f.attitude().relabel::<EnuRfu>().quaternion());
    }
    out
}

fn worst_difference(a: &[UnitQuaternion<f64>], b: &[UnitQuaternion<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.angle_to(y).to_degrees())
        .fold(0.0, f64::max)
}

fn check_all<Fi: AttitudeFilter<f64> + Copy>(filter: Fi, m: &Motion, with_mag: bool) {
    let reference = run::<_, EnuRfu>(filter, BoardRotation::None, m, with_mag);
    let cases = [
        BoardRotation::None,
        BoardRotation::Yaw90,
        BoardRotation::Roll180,
        BoardRotation::Roll180Yaw90,
        BoardRotation::Pitch270,
        BoardRotation::Yaw45,
        BoardRotation::Roll90Pitch68Yaw293,
    ];
    for r in cases {
        let ned = worst_difference(&reference, &run::<_, NedFrd>(filter, r, m, with_mag));
        let nwu = worst_difference(&reference, &run::<_, NwuFlu>(filter, r, m, with_mag));
        let enu = worst_difference(&reference, &run::<_, EnuRfu>(filter, r, m, with_mag));
        // Axis-aligned: the filter sees exactly the unmounted samples. Otherwise the samples
        // are rounded once; Madgwick's normalized gradient step (β·dt, in a direction set by
        // the residual) turns that rounding into steps of its full size on noise-free data.
        // (angle_to of two equal quaternions is itself ~1e-14°, acos's rounding.)
        let tolerance = if Mounting::<f64>::named(r).is_axis_aligned() {
            1e-12
        } else if core::any::type_name::<Fi>().contains("Madgwick") {
            0.2
        } else {
            1e-9
        };
        let worst = ned.max(nwu).max(enu);
        assert!(
            worst <= tolerance,
            "{}: {r}: {ned} {nwu} {enu}",
            core::any::type_name::<Fi>()
        );
    }
}

#[test]
fn every_filter_gives_the_same_attitude_in_every_convention_and_mounting() {
    let m = motion(3000);
    for with_mag in [true, false] {
        check_all(
            DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap(),
            &m,
            with_mag,
        );
        check_all(
            Mahony::<f64>::new(MahonyConfig::default()).unwrap(),
            &m,
            with_mag,
        );
        check_all(
            Madgwick::<f64>::new(MadgwickConfig::default()).unwrap(),
            &m,
            with_mag,
        );
    }
}

/// Every Euler triple in multiples of 90° (64 of them, spelling the 24 axis-aligned rotations).
fn quarter_turn_angles() -> Vec<[f64; 3]> {
    let quarter = [0.0, 90.0, 180.0, 270.0];
    let mut out = vec![];
    for roll in quarter {
        for pitch in quarter {
            for yaw in quarter {
                out.push([roll, pitch, yaw]);
            }
        }
    }
    out
}

fn mounting_of<F: attitude::Real>(angles: [f64; 3]) -> Mounting<F> {
    let [r, p, y] = angles.map(F::from_f64);
    Mounting::from_angles(RollDeg(r), PitchDeg(p), YawDeg(y)).unwrap()
}

/// Runs `filter` framed in `C` with the mounting of `angles` on the samples of `m` as that
/// mounted sensor gives them (Rᵀ·v by the f64 quaternion, then rounded to f32); returns the
/// attitudes' raw components and the reports.
fn run_f32<Fi: AttitudeFilter<f32>, C: Convention>(
    filter: Fi,
    angles: [f64; 3],
    m: &Motion,
    with_mag: bool,
) -> Vec<([f32; 4], attitude::ahrs::UpdateReport)> {
    let mounting = mounting_of::<f32>(angles);
    assert!(mounting.is_axis_aligned(), "{angles:?}");
    let r = mounting_of::<f64>(angles).quaternion();
    let sensor = |v: [f64; 3]| {
        r.rotate_nav_to_body(C::vec_from_enu_rfu(v))
            .map(|x| x as f32)
    };
    let mut f = filter.framed::<C>(mounting);
    (0..m.truth.len())
        .map(|k| {
            let mag = with_mag.then(|| sensor(m.mag[k]));
            let r = f.update(sensor(m.gyro[k]), sensor(m.acc[k]), mag, DT as f32);
            (f.attitude().quaternion().to_array(), r)
        })
        .collect()
}

#[test]
fn every_axis_aligned_mounting_gives_the_unmounted_run_bit_for_bit() {
    // Each of the 24 takes its own compiled path into the filter; every one must hand over
    // exactly the unmounted samples, the magnetometer's absence included.
    let m = motion(400);
    let angles = quarter_turn_angles();
    let mut images: Vec<[[f64; 3]; 2]> = vec![];
    for a in &angles {
        let q = mounting_of::<f64>(*a).quaternion();
        let image =
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]].map(|e| q.rotate_body_to_nav(e).map(f64::round));
        if !images.contains(&image) {
            images.push(image);
        }
    }
    assert_eq!(images.len(), 24);
    for with_mag in [true, false] {
        let decoupled = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
        let mahony = Mahony::<f32>::new(MahonyConfig::default()).unwrap();
        let none = [0.0; 3];
        let reference_ned = run_f32::<_, NedFrd>(decoupled, none, &m, with_mag);
        let reference_enu = run_f32::<_, EnuRfu>(mahony, none, &m, with_mag);
        let reference_nwu = run_f32::<_, NwuFlu>(mahony, none, &m, with_mag);
        for a in &angles {
            let nwu = run_f32::<_, NwuFlu>(mahony, *a, &m, with_mag);
            assert!(nwu == reference_nwu, "{a:?} {with_mag}");
            let ned = run_f32::<_, NedFrd>(decoupled, *a, &m, with_mag);
            assert!(ned == reference_ned, "{a:?} {with_mag}");
            let enu = run_f32::<_, EnuRfu>(mahony, *a, &m, with_mag);
            assert!(enu == reference_enu, "{a:?} {with_mag}");
        }
    }
}

#[test]
fn the_estimate_tracks_the_truth_in_ned() {
    let m = motion(3000);
    let q = run::<_, NedFrd>(
        DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap(),
        BoardRotation::Roll180Yaw90,
        &m,
        true,
    );
    assert!(worst_difference(&q[100..], &m.truth[100..]) < 1.0);
}

#[test]
fn a_flat_frd_sensor_reads_minus_g_and_starts_level() {
    let mut f = Mahony::<f32>::new(MahonyConfig::default())
        .unwrap()
        .framed::<NedFrd>(Mounting::NONE);
    f.initialize([0.0, 0.0, -9.81], Some([20.0, 0.0, 40.0]))
        .unwrap();
    let e = f.euler();
    assert!(
        e.roll_deg().abs() < 1e-3 && e.pitch_deg().abs() < 1e-3 && e.yaw_deg().abs() < 1e-3,
        "{e:?}"
    );
    // Linear acceleration in NED is zero at rest; in the body too.
    let lin = f.linear_accel_nav_m_s2([0.0, 0.0, -9.81]).unwrap();
    assert!(lin.iter().all(|x| x.abs() < 0.01), "{lin:?}");
    let lin = f.linear_accel_body_m_s2([0.0, 0.0, -9.81]).unwrap();
    assert!(lin.iter().all(|x| x.abs() < 0.01), "{lin:?}");
    assert_eq!(f.linear_accel_nav_m_s2([f32::NAN, 0.0, 0.0]), None);
    // Nose pitched up 10°: the FRD accelerometer sees gravity's reaction tilted toward −x.
    let p = 10f32.to_radians();
    f.initialize([9.81 * p.sin(), 0.0, -9.81 * p.cos()], None)
        .unwrap();
    assert!(
        (f.euler().pitch_deg() - 10.0).abs() < 1e-3,
        "{:?}",
        f.euler()
    );
}

#[test]
fn set_heading_and_set_attitude_speak_the_convention() {
    let mounting = Mounting::<f64>::named(BoardRotation::Yaw135);
    let mut f = DecoupledFilter::<f64>::new(DecoupledParams::default())
        .unwrap()
        .framed::<NwuFlu>(mounting);
    let a = Attitude::<f64, NwuFlu>::from_quaternion(q_of([0.1, 0.2, 1.0], 0.9));
    f.set_attitude(a).unwrap();
    assert!(f.attitude().quaternion().angle_to(&a.quaternion()) < 1e-12);
    f.set_heading(0.5).unwrap();
    assert!((f.heading_rad() - 0.5).abs() < 1e-9);
    // Tilt kept: the body's up is unchanged.
    let up_before = a.rotate_nav_to_body([0.0, 0.0, 1.0]);
    let up_after = f.attitude().rotate_nav_to_body([0.0, 0.0, 1.0]);
    assert!((0..3).all(|i| (up_before[i] - up_after[i]).abs() < 1e-9));
    assert!(f.set_heading(f64::NAN).is_err());
    assert!((f.heading_rad() - 0.5).abs() < 1e-9);
    assert!(f.mounting().quaternion().angle_to(&mounting.quaternion()) < 1e-12);
}

#[test]
fn the_bias_comes_out_in_the_body_axes() {
    // A constant gyro bias on the sensor's x axis, at rest: the body sees it on R·x.
    let mounting = Mounting::<f64>::named(BoardRotation::Yaw90);
    let mut f = DecoupledFilter::<f64>::new(DecoupledParams::default())
        .unwrap()
        .framed::<NedFrd>(mounting);
    let (acc, mag) = ([0.0, 0.0, -9.81], [20.0, 0.0, 40.0]);
    f.initialize(acc, Some(mag)).unwrap();
    for _ in 0..20_000 {
        f.update([0.01, 0.0, 0.0], acc, Some(mag), DT);
    }
    let b = f.gyro_bias_body_rad_s();
    assert!(
        (b[1] - 0.01).abs() < 2e-3 && b[0].abs() < 2e-3 && b[2].abs() < 2e-3,
        "{b:?}"
    );
}

#[test]
fn the_default_gate_catches_a_clipped_2000_dps_gyro() {
    let gate = SampleGate::<f32>::default();
    assert_eq!(gate.judge_gyro([40.0, 0.0, 0.0]), GyroStatus::Saturated);
    assert_eq!(gate.judge_gyro([0.0, -34.87, 0.0]), GyroStatus::Saturated); // 1998 °/s
    assert_eq!(gate.judge_gyro([25.3, 0.0, 0.0]), GyroStatus::Integrated); // BROAD's fastest
    let mut f = Mahony::<f32>::new(MahonyConfig::default()).unwrap();
    f.initialize([0.0, 0.0, 9.81], None).unwrap();
    let r = f.update([40.0, 0.0, 0.0], [0.0, 0.0, 9.81], None, 0.001);
    assert_eq!(r.gyro, GyroStatus::Saturated);
    assert!(!r.is_reliable());
}

#[test]
fn the_report_says_what_was_corrected() {
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    let (acc, mag) = ([0.0f32, 0.0, 9.81], [0.0f32, 20.0, -40.0]);
    f.initialize(acc, Some(mag)).unwrap();
    for _ in 0..10 {
        f.update([0.0; 3], acc, Some(mag), 0.005);
    }
    for bad in [[0.0f32; 3], [f32::NAN, 0.0, 9.81]] {
        let r = f.update([0.0; 3], bad, Some(mag), 0.005);
        assert_ne!(r.accel, AccelStatus::Used);
        assert_eq!(r.mag, MagStatus::Used);
        assert!(!r.tilt_corrected() && r.heading_corrected());
        assert!(
            !r.is_corrected() && !r.is_reliable() && !r.sensors_sane(),
            "{r:?}"
        );
    }
    let r = f.update([0.0; 3], acc, None, 0.005);
    assert!(r.tilt_corrected() && !r.heading_corrected() && r.is_corrected() && r.is_reliable());
    let r = f.update([0.0; 3], acc, Some([f32::NAN; 3]), 0.005);
    assert!(r.tilt_corrected() && !r.is_corrected() && !r.is_reliable());
}

#[test]
fn raw_quaternion_components_keep_their_labels() {
    // The relabel of NED/FRD to ENU/RFU is its own inverse, component for component.
    let q = Quaternion::new(0.5f32, 0.5, -0.5, 0.5);
    let u = UnitQuaternion::new_unchecked(q);
    let ned = Attitude::<f32, NedFrd>::from_quaternion(u);
    assert_eq!(ned.relabel::<EnuRfu>().relabel::<NedFrd>(), ned);
}

#[test]
fn update_mag_flagged_is_update_with_the_option() {
    // The flag decides: an absent sample's components are never read, NaN or not.
    fn check<Fi: AttitudeFilter<f32> + Copy + core::fmt::Debug>(filter: Fi) {
        let (g, a, m) = (
            [0.01f32, -0.02, 0.03],
            [0.3f32, -0.2, 9.7],
            [20.0f32, 5.0, -40.0],
        );
        let (mut x, mut y) = (filter, filter);
        for k in 0..50 {
            let given = k % 3 != 0;
            let shown = if given { m } else { [f32::NAN; 3] };
            let rx = x.update_mag_flagged(g, a, shown, given, 0.005);
            let ry = y.update(g, a, given.then_some(m), 0.005);
            assert_eq!(rx, ry, "{k}");
            assert_eq!(x.quaternion().to_array(), y.quaternion().to_array(), "{k}");
        }
    }
    check(DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap());
    check(Mahony::<f32>::new(MahonyConfig::default()).unwrap());
}
