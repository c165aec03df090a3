//! `ahrs::DecoupledFilter` on synthetic motion: what each part is for (inclination through
//! linear acceleration, bias at rest, magnetic disturbance rejection), bad samples, and the
//! parameter check.

use attitude::ahrs::{AccelStatus, AttitudeFilter, DecoupledFilter, DecoupledParams, MagStatus};
use attitude::{Quaternion, Real, UnitQuaternion};

const G: f64 = 9.81;
/// Earth's field in ENU, µT: north and down (dip about 63°).
const MAG_ENU: [f64; 3] = [0.0, 20.0, -40.0];
const DT: f64 = 0.005;

fn q(axis: [f64; 3], deg: f64) -> Quaternion<f64> {
    UnitQuaternion::from_axis_angle(axis, deg.to_radians()).into_inner()
}

fn cast<F: Real>(v: [f64; 3]) -> [F; 3] {
    v.map(F::from_f64)
}

fn to_f64<F: Real>(q: Quaternion<F>) -> Quaternion<f64> {
    Quaternion::new(q.q0.to_f64(), q.q1.to_f64(), q.q2.to_f64(), q.q3.to_f64())
}

/// Accelerometer and magnetometer of a sensor at `att` (sensor relative to ENU) with the
/// linear acceleration `lin_enu` (m/s², ENU).
fn sense(att: Quaternion<f64>, lin_enu: [f64; 3], mag_enu: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let specific = [lin_enu[0], lin_enu[1], lin_enu[2] + G];
    (
        att.rotate_nav_to_body(specific),
        att.rotate_nav_to_body(mag_enu),
    )
}

fn filter<F: Real>() -> DecoupledFilter<F> {
    DecoupledFilter::new(DecoupledParams::default()).unwrap()
}

/// (heading error, inclination error) in degrees, BROAD's split in the Earth frame.
fn split_error(est: Quaternion<f64>, truth: Quaternion<f64>) -> (f64, f64) {
    let e = (est * truth.conjugate()).normalize_or_identity();
    let heading = 2.0 * (e.q3 / e.q0).abs().atan();
    let incl = 2.0 * (e.q0 * e.q0 + e.q3 * e.q3).sqrt().min(1.0).acos();
    (heading.to_degrees(), incl.to_degrees())
}

#[test]
fn starts_at_the_attitude_the_first_sample_shows_and_stays_there() {
    fn check<F: Real>() {
        for truth in [
            q([1.0, 0.0, 0.0], 0.0),
            q([0.3, -1.0, 0.2], 50.0),
            q([0.0, 0.0, 1.0], 170.0),
        ] {
            let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
            let mut f = filter::<F>();
            f.initialize(cast(acc), Some(cast(mag))).unwrap();
            assert!(
                to_f64(f.quaternion().into_inner()).angle_to(&truth) < 1e-3,
                "init {truth:?}"
            );
            for _ in 0..2000 {
                let out = f.update([F::ZERO; 3], cast(acc), Some(cast(mag)), F::from_f64(DT));
                assert_eq!((out.accel, out.mag), (AccelStatus::Used, MagStatus::Used));
            }
            assert!(
                to_f64(f.quaternion().into_inner()).angle_to(&truth) < 1e-3,
                "after {truth:?}"
            );
        }
    }
    check::<f32>();
    check::<f64>();
}

#[test]
fn update_without_initialize_starts_from_the_first_sample() {
    let truth = q([1.0, 1.0, 0.0], 30.0);
    let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
    let mut f = filter::<f64>();
    f.update([0.0; 3], acc, Some(mag), DT);
    assert!(f.quaternion().into_inner().angle_to(&truth) < 1e-6);
}

#[test]
fn tracks_a_fast_rotation() {
    // 90 °/s about a tilted body axis for 8 s, all sensors consistent.
    let rate = [0.6, -0.3, 1.2];
    let omega = 90f64.to_radians();
    let n: f64 = rate.iter().map(|x| x * x).sum::<f64>().sqrt();
    let w_body = rate.map(|x| x / n * omega);
    let mut truth = q([1.0, 0.0, 0.0], 20.0);
    let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
    let mut f = filter::<f32>();
    f.initialize(cast(acc), Some(cast(mag))).unwrap();
    let step = UnitQuaternion::from_axis_angle(w_body, omega * DT);
    let mut worst = 0.0f64;
    for _ in 0..1600 {
        truth = (truth * step.into_inner())
            .normalize_or_identity()
            .into_inner();
        let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
        f.update(cast(w_body), cast(acc), Some(cast(mag)), DT as f32);
        worst = worst.max(
            to_f64(f.quaternion().into_inner())
                .angle_to(&truth)
                .to_degrees(),
        );
    }
    assert!(worst < 0.1, "worst error {worst:.3}°");
}

#[test]
fn horizontal_acceleration_barely_tilts_the_estimate() {
    // A sensor shaken sideways, ±3 m/s² at 1 Hz (a hand or a vehicle), attitude constant.
    let truth = q([0.2, 1.0, 0.0], 25.0);
    let mut f = filter::<f32>();
    let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
    f.initialize(cast(acc), Some(cast(mag))).unwrap();
    let mut worst_incl = 0.0f64;
    let mut naive_worst = 0.0f64;
    for i in 0..6000 {
        let t = i as f64 * DT;
        let a = 3.0 * (std::f64::consts::TAU * t).sin();
        let lin = [a, 0.5 * a, 0.0];
        let (acc, mag) = sense(truth, lin, MAG_ENU);
        f.update([0.0f32; 3], cast(acc), Some(cast(mag)), DT as f32);
        if t > 10.0 {
            worst_incl = worst_incl.max(split_error(to_f64(f.quaternion().into_inner()), truth).1);
            // What trusting each accelerometer sample would give: the tilt of the specific force.
            let up = truth.rotate_body_to_nav(acc);
            let n = (up[0] * up[0] + up[1] * up[1] + up[2] * up[2]).sqrt();
            naive_worst = naive_worst.max((up[2] / n).acos().to_degrees());
        }
    }
    assert!(
        naive_worst > 15.0,
        "the disturbance is real: {naive_worst:.1}°"
    );
    assert!(worst_incl < 0.5, "inclination error {worst_incl:.3}°");
}

/// The gyro bias of the rest tests, rad/s.
const REST_BIAS: [f64; 3] = [0.01, -0.02, 0.015];

/// A filter started at `truth` and held still there for `seconds`, its gyro reading
/// `REST_BIAS` plus a small deterministic noise (so that rest is judged on realistic data); no
/// magnetometer.
fn at_rest_for(truth: Quaternion<f64>, seconds: f64, seed: u32) -> DecoupledFilter<f32> {
    at_rest_from([0.0; 3], truth, seconds, seed)
}

/// `at_rest_for` with the bias estimate set to `start_bias` after `initialize`.
fn at_rest_from(
    start_bias: [f64; 3],
    truth: Quaternion<f64>,
    seconds: f64,
    seed: u32,
) -> DecoupledFilter<f32> {
    let (acc, _) = sense(truth, [0.0; 3], MAG_ENU);
    let mut f = filter::<f32>();
    f.initialize(cast(acc), None).unwrap();
    f.set_gyro_bias_rad_s(cast(start_bias)).unwrap();
    let mut noise = seed;
    for _ in 0..(seconds / DT).round() as usize {
        noise = noise.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        let n = (f64::from(noise >> 8) / f64::from(1u32 << 24) - 0.5) * 0.003;
        let b = REST_BIAS;
        let g = [b[0] + n, b[1] - n, b[2] + 0.5 * n];
        f.update(cast(g), cast(acc), None, DT as f32);
    }
    f
}

#[test]
fn learns_the_gyro_bias_at_rest() {
    // No magnetometer: without a bias estimate the heading would drift 0.86 rad in 60 s.
    let truth = q([1.0, 0.0, 0.0], 10.0);
    let f = at_rest_for(truth, 60.0, 12345);
    assert!(f.at_rest());
    let b = f.gyro_bias_rad_s();
    for k in 0..3 {
        assert!((f64::from(b[k]) - REST_BIAS[k]).abs() < 5e-4, "bias {b:?}");
    }
    let (heading, incl) = split_error(to_f64(f.quaternion().into_inner()), truth);
    assert!(
        heading < 6.0,
        "heading drifted {heading:.2}° (49° without the bias estimate)"
    );
    assert!(incl < 0.2, "{incl}");
}

#[test]
fn a_short_rest_learns_the_whole_bias() {
    // At rest the gyro reads its bias, to a noise far below it: a rest of `rest_min_s` + 1 s
    // (one second past its detection) gives the bias as its mean. A low-pass of `tau_bias_s`
    // (3 s) from the previous estimate, as before, kept 72 % of the error then (e^(−1/3)).
    let rest_min_s = DecoupledParams::<f32>::default().bias.rest_min_s;
    let f = at_rest_for(q([1.0, 0.0, 0.0], 10.0), f64::from(rest_min_s) + 1.0, 777);
    assert!(f.at_rest());
    let b = f.gyro_bias_rad_s();
    for k in 0..3 {
        let left = (f64::from(b[k]) - REST_BIAS[k]).abs() / REST_BIAS[k].abs();
        assert!(
            left < 0.05,
            "axis {k}: {:.0} % of the bias left ({b:?})",
            left * 100.0
        );
    }
}

#[test]
fn a_bias_far_from_the_estimate_is_learned_in_one_rest() {
    // The estimate starts at minus the true bias (1.1–2.3 °/s away on each axis): the rest's
    // running mean must replace it, and the gate that guards the estimate against the onset
    // of motion (samples farther than 0.25 °/s from it) must not hold the old value.
    let start = REST_BIAS.map(|b| -b);
    let f = at_rest_from(start, q([1.0, 0.0, 0.0], 10.0), 4.0, 99);
    assert!(f.at_rest());
    let b = f.gyro_bias_rad_s();
    for k in 0..3 {
        let off = (f64::from(b[k]) - REST_BIAS[k]).abs().to_degrees();
        assert!(off < 0.02, "axis {k}: {off:.3} °/s off ({b:?})");
    }
}

#[test]
fn brief_rests_do_not_replace_the_bias_with_their_noise() {
    // A hand that holds a sensor still for 1.7 s at a time, between short tremors (three
    // periods of 6 Hz, 15 °/s about x and y): each rest is declared 0.2 s before it ends, and
    // its first 0.2 s of the 0.5 s gyro low-pass are one noisy measurement of the bias. The
    // gyro has a small bias (under the 0.25 °/s drift bound) and white noise of 0.3 °/s.
    let bias = [0.1f64, -0.15, 0.12].map(f64::to_radians);
    let truth = q([1.0, 0.0, 0.0], 10.0);
    let (acc, _) = sense(truth, [0.0; 3], MAG_ENU);
    let mut f = filter::<f32>();
    f.initialize(cast(acc), None).unwrap();
    let mut seed = 2024u32;
    let mut noise = || {
        // The sum of four uniforms: close to a normal of σ = 0.3 °/s.
        let mut sum = 0.0;
        for _ in 0..4 {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            sum += f64::from(seed >> 8) / f64::from(1u32 << 24) - 0.5;
        }
        sum * 0.3f64.to_radians() * 3f64.sqrt()
    };
    let error_deg = |f: &DecoupledFilter<f32>| {
        let b = f.gyro_bias_rad_s();
        (0..3)
            .map(|k| (f64::from(b[k]) - bias[k]).powi(2))
            .sum::<f64>()
            .sqrt()
            .to_degrees()
    };
    let mut att = truth;
    let mut step =
        |f: &mut DecoupledFilter<f32>, rate: [f64; 3], noise: &mut dyn FnMut() -> f64| {
            let angle = (rate[0] * rate[0] + rate[1] * rate[1]).sqrt() * DT;
            if angle > 0.0 {
                let axis = [rate[0], rate[1], 0.0];
                att = att * q(axis, angle.to_degrees());
            }
            let (acc, _) = sense(att, [0.0; 3], MAG_ENU);
            let g = [0, 1, 2].map(|k| rate[k] + bias[k] + noise());
            f.update(cast(g), cast(acc), None, DT as f32);
        };
    // A first rest of 5 s learns the bias from the estimate of zero at once.
    for _ in 0..(5.0 / DT) as usize {
        step(&mut f, [0.0; 3], &mut noise);
    }
    let first = error_deg(&f);
    assert!(first < 0.03, "first rest: {first:.3} °/s off");
    let (mut sum2, mut n) = (0.0, 0);
    for _ in 0..40 {
        let tremor = 15f64.to_radians();
        let burst = (0.5 / DT) as usize;
        for k in 0..burst {
            let s = (core::f64::consts::TAU * 6.0 * k as f64 * DT).sin() * tremor;
            step(&mut f, [s, -s, 0.0], &mut noise);
        }
        for _ in 0..(1.7 / DT) as usize {
            step(&mut f, [0.0; 3], &mut noise);
        }
        assert!(f.at_rest(), "each still phase ends at rest");
        sum2 += error_deg(&f).powi(2);
        n += 1;
    }
    let rms = (sum2 / f64::from(n)).sqrt();
    eprintln!(
        "bias error after the first rest {first:.3} °/s, RMS over 40 brief rests {rms:.3} °/s"
    );
    assert!(rms < 0.033, "{rms:.3} °/s RMS over the brief rests");
}

#[test]
fn the_slow_start_of_a_turn_is_not_learned_as_bias() {
    // After a rest, a yaw turn that starts slowly (a raised cosine to 0.6 rad/s over 30 s, as
    // a hand turns a sensor): the rest detector, which waits for 2 °/s, declares motion only
    // 1.8 s in. Averaged into the bias, those 1.8 s moved it by 0.10 °/s, which then stood
    // through the whole turn; learning only from samples within `rest_gyro_rad_s`/8 of the
    // estimate keeps it within 0.05 °/s (0.03 measured).
    let truth0 = q([1.0, 0.0, 0.0], 10.0);
    let mut f = at_rest_for(truth0, 10.0, 4242);
    assert!(f.at_rest());
    let before = f.gyro_bias_rad_s().map(f64::from);
    let (peak, period) = (0.6, 30.0);
    let mut truth = truth0;
    let mut left_rest = None;
    for k in 0..(period / DT) as usize {
        let t = (k as f64 + 0.5) * DT;
        let rate = peak * 0.5 * (1.0 - (core::f64::consts::TAU * t / period).cos());
        truth = truth * q([0.0, 0.0, 1.0], (rate * DT).to_degrees());
        let (acc, _) = sense(truth, [0.0; 3], MAG_ENU);
        let g = [0, 1, 2].map(|i| REST_BIAS[i] + if i == 2 { rate } else { 0.0 });
        f.update(cast(g), cast(acc), None, DT as f32);
        if left_rest.is_none() && !f.at_rest() {
            left_rest = Some((t, f.gyro_bias_rad_s().map(f64::from)));
        }
    }
    let (t, after) = left_rest.expect("the turn ends the rest");
    eprintln!("rest ended at {t:.2} s; bias {before:?} before the turn, {after:?} then");
    for k in 0..3 {
        let moved = (after[k] - REST_BIAS[k]).abs().to_degrees();
        assert!(moved < 0.05, "axis {k}: {moved:.3} °/s off ({after:?})");
    }
}

#[test]
fn a_rest_that_begins_as_a_turn_starts_does_not_replace_the_bias() {
    // A fast turn ends the rest, the sensor holds still for `still_s`, then a yaw turn starts
    // quickly (a raised cosine to 0.6 rad/s over 2 s). For some of these holds the rest
    // detector's 1.5 s are complete just as the turn begins, while its 0.5 s low-pass already
    // holds the turn's first 0.8 °/s and the detector still counts the sensor as resting: that
    // first rest sample disagrees with the estimate. Taken as the bias (a changed bias gives
    // way at once), it moved the estimate by up to 0.41 °/s for the whole turn after it (0.035
    // now): it is learned only once the rest's low-pass has held for its 0.5 s.
    let truth0 = q([1.0, 0.0, 0.0], 10.0);
    let mut worst = 0.0f64;
    for i in 0..24 {
        let still_s = 2.4 + 0.05 * f64::from(i);
        let mut f = at_rest_for(truth0, 10.0, 4242 + i);
        let mut truth = truth0;
        let step = |f: &mut DecoupledFilter<f32>, truth: &mut Quaternion<f64>, rate: f64| {
            *truth = *truth * q([0.0, 0.0, 1.0], (rate * DT).to_degrees());
            let (acc, _) = sense(*truth, [0.0; 3], MAG_ENU);
            let g = [0, 1, 2].map(|i| REST_BIAS[i] + if i == 2 { rate } else { 0.0 });
            f.update(cast(g), cast(acc), None, DT as f32);
        };
        for _ in 0..(1.0 / DT) as usize {
            step(&mut f, &mut truth, 0.5);
        }
        for _ in 0..(still_s / DT) as usize {
            step(&mut f, &mut truth, 0.0);
        }
        let (peak, period) = (0.6, 4.0);
        for k in 0..(period / (2.0 * DT)) as usize {
            let t = (k as f64 + 0.5) * DT;
            let rate = peak * 0.5 * (1.0 - (core::f64::consts::TAU * t / period).cos());
            step(&mut f, &mut truth, rate);
        }
        assert!(!f.at_rest());
        let after = f.gyro_bias_rad_s().map(f64::from);
        for k in 0..3 {
            worst = worst.max((after[k] - REST_BIAS[k]).abs().to_degrees());
        }
    }
    eprintln!("largest bias change over the holds: {worst:.3} °/s");
    assert!(worst < 0.05, "{worst:.3} °/s");
}

#[test]
fn rejects_a_magnetic_disturbance() {
    let truth = q([0.0, 1.0, 0.0], 15.0);
    let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
    let run = |params: DecoupledParams<f64>| {
        let mut f = DecoupledFilter::<f64>::new(params).unwrap();
        f.initialize(acc, Some(mag)).unwrap();
        for _ in 0..6000 {
            f.update([0.0; 3], acc, Some(mag), DT);
        }
        // A magnet nearby for 10 s: the field 60 % stronger and turned 40° about the vertical.
        let disturbed_enu = q([0.0, 0.0, 1.0], 40.0)
            .rotate_body_to_nav(MAG_ENU)
            .map(|x| 1.6 * x);
        let (_, disturbed) = sense(truth, [0.0; 3], disturbed_enu);
        let mut outcomes = Vec::new();
        for _ in 0..2000 {
            outcomes.push(f.update([0.0; 3], acc, Some(disturbed), DT));
        }
        (split_error(f.quaternion().into_inner(), truth).0, outcomes)
    };
    let (heading, outcomes) = run(DecoupledParams::default());
    assert!(heading < 0.5, "heading pulled {heading:.2}°");
    assert!(outcomes.iter().all(|o| o.mag == MagStatus::Disturbed));
    // The same field with the gate opened wide (thresholds far above the change) does pull:
    // the gate is what protects the heading.
    let mut open = DecoupledParams::default();
    open.heading.mag_norm_rel = 10.0;
    open.heading.mag_dip_rad = 3.0;
    let (heading_open, _) = run(open);
    assert!(heading_open > 10.0, "open gate: {heading_open:.2}°");
}

#[test]
fn bad_samples_never_make_the_state_nan() {
    fn check<F: Real>() {
        let truth = q([1.0, 2.0, 3.0], 40.0);
        let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
        let (acc, mag): ([F; 3], [F; 3]) = (cast(acc), cast(mag));
        let dt = F::from_f64(DT);
        let nan = F::from_f64(f64::NAN);
        let inf = F::from_f64(f64::INFINITY);
        let mut f = filter::<F>();
        f.initialize(acc, Some(mag)).unwrap();
        f.update([F::ZERO; 3], acc, Some(mag), dt);
        let before = f.quaternion().into_inner();

        // Whole sample rejected, state unchanged.
        for (g, d) in [
            ([nan, F::ZERO, F::ZERO], dt),
            ([F::ZERO, inf, F::ZERO], dt),
            ([F::ZERO; 3], F::ZERO),
            ([F::ZERO; 3], -dt),
            ([F::ZERO; 3], nan),
            ([F::ZERO; 3], inf),
            ([F::ZERO; 3], F::from_f64(10.0)),
        ] {
            assert!(f.update(g, acc, Some(mag), d).is_rejected());
            assert_eq!(f.quaternion().into_inner(), before);
        }
        // Correction skipped, gyro integrated.
        for (a, m) in [
            ([nan; 3], Some(mag)),
            ([F::ZERO; 3], Some(mag)),
            ([inf, F::ZERO, F::ZERO], Some(mag)),
            (acc, Some([nan, F::ZERO, F::ZERO])),
            (acc, Some([F::ZERO; 3])),
            (acc, Some([inf; 3])),
        ] {
            let r = f.update([F::ZERO; 3], a, m, dt);
            assert!(!r.is_rejected() && (r.accel != AccelStatus::Used || r.mag != MagStatus::Used));
        }
        assert!(to_f64(f.quaternion().into_inner()).angle_to(&truth) < 1e-3);
        // Without a magnetometer the sample is still fully used.
        let r = f.update([F::ZERO; 3], acc, None, dt);
        assert_eq!((r.accel, r.mag), (AccelStatus::Used, MagStatus::Absent));

        // A storm of extreme values: the estimate stays a finite unit quaternion.
        let extremes = [
            0.0,
            -0.0,
            1e-40,
            1e-300,
            1e30,
            -1e30,
            3.0e38,
            f64::NAN,
            f64::INFINITY,
            -1.0,
            7.5,
        ];
        let mut s = 99u64;
        let mut pick = || {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            F::from_f64(extremes[(s >> 33) as usize % extremes.len()])
        };
        for _ in 0..5000 {
            let g = [pick(), pick(), pick()];
            let a = [pick(), pick(), pick()];
            let m = [pick(), pick(), pick()];
            let d = pick();
            f.update(g, a, Some(m), d);
            let e = f.quaternion().into_inner();
            let n2 = e.norm_squared().to_f64();
            assert!(n2.is_finite() && (n2 - 1.0).abs() < 1e-3, "{e:?}");
        }
        // And it recovers once the data is good again.
        for _ in 0..20_000 {
            f.update([F::ZERO; 3], acc, Some(mag), dt);
        }
        assert!(
            to_f64(f.quaternion().into_inner())
                .angle_to(&truth)
                .to_degrees()
                < 1.0
        );
    }
    check::<f32>();
    check::<f64>();
}

#[test]
fn initialize_refuses_unusable_vectors_and_keeps_the_state() {
    let mut f = filter::<f32>();
    let truth = q([0.0, 1.0, 0.0], 30.0);
    let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
    f.initialize(cast(acc), Some(cast(mag))).unwrap();
    let before = f.quaternion().into_inner();
    assert!(f.initialize([0.0; 3], None).is_err());
    assert!(f.initialize([f32::NAN, 0.0, 1.0], None).is_err());
    assert!(f.initialize(cast(acc), Some([0.0; 3])).is_err());
    assert!(f
        .initialize(cast(acc), Some([f32::INFINITY, 0.0, 0.0]))
        .is_err());
    assert_eq!(f.quaternion().into_inner(), before);
}

#[test]
fn every_invalid_parameter_is_refused_by_name() {
    type P = DecoupledParams<f64>;
    type Setter = fn(&mut P, f64);
    let setters: [(&str, Setter); 14] = [
        ("inclination.tau_acc_s", |p, v| p.inclination.tau_acc_s = v),
        ("inclination.tau_acc_max_s", |p, v| {
            p.inclination.tau_acc_max_s = v
        }),
        ("heading.tau_mag_s", |p, v| p.heading.tau_mag_s = v),
        ("bias.rest_gyro_rad_s", |p, v| p.bias.rest_gyro_rad_s = v),
        ("bias.rest_acc_m_s2", |p, v| p.bias.rest_acc_m_s2 = v),
        ("bias.rest_min_s", |p, v| p.bias.rest_min_s = v),
        ("bias.tau_bias_s", |p, v| p.bias.tau_bias_s = v),
        ("bias.bias_max_rad_s", |p, v| p.bias.bias_max_rad_s = v),
        ("heading.mag_norm_rel", |p, v| p.heading.mag_norm_rel = v),
        ("heading.mag_dip_rad", |p, v| p.heading.mag_dip_rad = v),
        ("heading.mag_new_s", |p, v| p.heading.mag_new_s = v),
        ("heading.mag_new_gyro_rad_s", |p, v| {
            p.heading.mag_new_gyro_rad_s = v
        }),
        ("heading.tau_mag_ref_s", |p, v| p.heading.tau_mag_ref_s = v),
        ("max_dt_s", |p, v| p.gate.max_dt_s = v),
    ];
    assert!(DecoupledFilter::<f64>::new(P::default()).is_ok());
    for (name, set) in setters {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut p = P::default();
            set(&mut p, bad);
            let err = DecoupledFilter::<f64>::new(p).expect_err("refused");
            assert_eq!(err.parameter(), name, "{bad}");
        }
    }
}

#[test]
fn state_is_small_enough_for_a_flight_controller() {
    // The whole filter, parameters included, is a plain Copy struct: 512 bytes in f32 (124 of
    // them parameters, 60 the magnetic gate, 44 the offset fit, 76 the bias learner in
    // motion, 44 the accelerometer trust), the budget set for it. The learner in motion, the accelerometer
    // trust and the stage switches took it to 596, and the state was then packed back (absent
    // fields as NaN rather than Option, derived flags and caps recomputed, the flags in the
    // padding of the start phase, the carry dropped from timers capped at seconds, the gate's
    // provisional reference and its rotation time in the words of the confirmed reference and
    // of its undisturbed timer, each dead while the other is used, the candidate's age
    // uncapped instead of a stored cap), with every result unchanged. The offset fit's
    // fitness took two words more, bought by start phases of a u16 each and a rejection
    // budget without a carry.
    let bytes = std::mem::size_of::<DecoupledFilter<f32>>();
    eprintln!("DecoupledFilter<f32>: {bytes} bytes");
    assert!(bytes <= 512, "{bytes} bytes");
}

/// A magnet's field beside the sensor: 1.5× Earth's and turned 120° about the vertical.
fn magnet_field_enu() -> [f64; 3] {
    q([0.0, 0.0, 1.0], 120.0)
        .rotate_body_to_nav(MAG_ENU)
        .map(|x| 1.5 * x)
}

#[test]
fn a_start_inside_a_disturbance_is_not_kept_as_earths_field() {
    // At rest for 3 s beside a magnet (the field 1.5× stronger and turned 120° about the
    // vertical), then carried away and turned at 60 °/s in Earth's field for 42 s. Taking the
    // first sample as the reference, the filter refused Earth's field until 20 s of rotation
    // had confirmed it; confirming a field only after 5 s of consistent turning (and never
    // trusting the resting one), it ends within 3°.
    let disturbed_enu = magnet_field_enu();
    let rate_rad_s = 60f64.to_radians();
    const TURN_S: f64 = 42.0;
    let mut f = filter::<f64>();
    let (acc, mag) = sense(Quaternion::IDENTITY, [0.0; 3], disturbed_enu);
    f.initialize(acc, Some(mag)).unwrap();
    for _ in 0..(3.0 / DT) as usize {
        f.update([0.0; 3], acc, Some(mag), DT);
    }
    let mut truth = Quaternion::IDENTITY;
    let turn = q([0.0, 0.0, 1.0], (rate_rad_s * DT).to_degrees());
    for _ in 0..(TURN_S / DT) as usize {
        truth = truth * turn;
        let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
        f.update([0.0, 0.0, rate_rad_s], acc, Some(mag), DT);
    }
    let (heading, incl) = split_error(f.quaternion().into_inner(), truth);
    assert!(heading < 3.0, "heading {heading:.2}° off");
    assert!(incl < 0.5, "inclination {incl:.2}°");
}

#[test]
fn a_field_consistent_during_more_rotation_replaces_a_chance_steady_one() {
    // Turning at 60 °/s from the start: for 1 s in a field 1.5× Earth's and turned 120° about
    // the vertical (steady long enough to become the provisional reference), then in Earth's
    // field. Earth's field stays consistent during more rotation than the first one did, so
    // it replaces it at the reduced gain before its own confirmation (5 s of turning); kept
    // out until then, the heading stayed 120° off for those 5 s.
    let disturbed_enu = magnet_field_enu();
    let rate_rad_s = 60f64.to_radians();
    let turn = q([0.0, 0.0, 1.0], (rate_rad_s * DT).to_degrees());
    let mut f = filter::<f64>();
    let mut truth = Quaternion::IDENTITY;
    let mut heading_at = |f: &mut DecoupledFilter<f64>, seconds: f64, field: [f64; 3]| {
        for _ in 0..(seconds / DT) as usize {
            truth = truth * turn;
            let (acc, mag) = sense(truth, [0.0; 3], field);
            f.update([0.0, 0.0, rate_rad_s], acc, Some(mag), DT);
        }
        split_error(f.quaternion().into_inner(), truth).0
    };
    let first = heading_at(&mut f, 1.0, disturbed_enu);
    assert!(
        first > 90.0,
        "the first field sets the heading: {first:.1}° off"
    );
    let before_confirmation = heading_at(&mut f, 4.5, MAG_ENU);
    assert!(
        before_confirmation < 45.0,
        "heading {before_confirmation:.1}° off after 4.5 s in Earth's field"
    );
}

#[test]
fn a_large_vertical_bias_is_learned_without_a_rest() {
    // Level, yawing steadily at 20 °/s from the first sample (never at rest), in a clean
    // field, with a vertical gyro bias of 1.5 °/s: only the heading loop can see it. Its
    // proportional part alone leaves a steady heading error of bias × tau_mag_s (13.5°), so a
    // loop that integrated only errors under 0.1 rad (5.7°) never learned it and stayed that
    // far off for good. The tail that counts larger errors less takes it below 0.1 rad in
    // about 150 s; the last 100 s are judged.
    let bias_z = 1.5f64.to_radians();
    let rate = 20f64.to_radians();
    let mut f = filter::<f32>();
    let mut truth = Quaternion::IDENTITY;
    let turn = q([0.0, 0.0, 1.0], (rate * DT).to_degrees());
    let mut worst_late = 0.0f64;
    const SECONDS: f64 = 400.0;
    let n = (SECONDS / DT) as usize;
    for k in 0..n {
        truth = truth * turn;
        let (acc, mag) = sense(truth, [0.0; 3], MAG_ENU);
        f.update(
            cast([0.0, 0.0, rate + bias_z]),
            cast(acc),
            Some(cast(mag)),
            DT as f32,
        );
        if k * 4 >= n * 3 {
            let (heading, _) = split_error(to_f64(f.quaternion().into_inner()), truth);
            worst_late = worst_late.max(heading);
        }
    }
    let learned = f64::from(f.gyro_bias_rad_s()[2]);
    eprintln!(
        "vertical bias learned {:.3} of {:.3} °/s; worst heading over the last quarter {worst_late:.2}°",
        learned.to_degrees(),
        bias_z.to_degrees()
    );
    assert!((learned - bias_z).abs() < 0.05f64.to_radians());
    assert!(worst_late < 1.0, "heading {worst_late:.2}° off");
}
