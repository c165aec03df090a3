//! `DecoupledFilter` on the cases of the adversarial probe of 0.2: starts near
//! upside down, finite magnetometer garbage, very high sample rates and tiny time steps.
//! Each case is its own small simulation with sensor noise from a fixed seed.

mod common;

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
use attitude::{Quaternion, Real, UnitQuaternion};
use common::SplitMix;

const G: f64 = 9.81;
/// Earth's field in ENU, µT: north and down (dip about 63°).
const MAG_ENU: [f64; 3] = [0.0, 20.0, -40.0];

fn q(axis: [f64; 3], deg: f64) -> Quaternion<f64> {
    UnitQuaternion::from_axis_angle(axis, deg.to_radians()).into_inner()
}

/// (heading error, inclination error) in degrees, BROAD's split in the Earth frame.
fn split_error(est: Quaternion<f64>, truth: Quaternion<f64>) -> (f64, f64) {
    let e = (est * truth.conjugate()).normalize_or_identity();
    let heading = 2.0 * (e.q3 / e.q0).abs().atan();
    let incl = 2.0 * (e.q0 * e.q0 + e.q3 * e.q3).sqrt().min(1.0).acos();
    (heading.to_degrees(), incl.to_degrees())
}

/// A noisy sensor following `truth` (sensor relative to ENU), still in space.
struct Sensor {
    rng: SplitMix,
    gyro_noise_rad_s: f64,
    acc_noise_m_s2: f64,
    mag_noise_ut: f64,
    gyro_bias_rad_s: [f64; 3],
}

impl Sensor {
    fn new(seed: u64) -> Self {
        Self {
            rng: SplitMix(seed),
            gyro_noise_rad_s: 0.003,
            acc_noise_m_s2: 0.03,
            mag_noise_ut: 0.2,
            gyro_bias_rad_s: [0.0; 3],
        }
    }

    /// Roughly Gaussian (sum of four uniforms), unit variance.
    fn noise(&mut self) -> f64 {
        let s: f64 = (0..4).map(|_| self.rng.next_f64()).sum();
        s * (3.0f64 / 4.0).sqrt()
    }

    fn noisy(&mut self, v: [f64; 3], sigma: f64) -> [f64; 3] {
        v.map(|x| x + sigma * self.noise())
    }

    /// Gyro, accelerometer and magnetometer at `truth`, turning at `w_body_rad_s`.
    fn sample(
        &mut self,
        truth: Quaternion<f64>,
        w_body_rad_s: [f64; 3],
    ) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let b = self.gyro_bias_rad_s;
        let w = [
            w_body_rad_s[0] + b[0],
            w_body_rad_s[1] + b[1],
            w_body_rad_s[2] + b[2],
        ];
        let gyro = self.noisy(w, self.gyro_noise_rad_s);
        let acc = self.noisy(truth.rotate_nav_to_body([0.0, 0.0, G]), self.acc_noise_m_s2);
        let mag = self.noisy(truth.rotate_nav_to_body(MAG_ENU), self.mag_noise_ut);
        (gyro, acc, mag)
    }
}

fn cast<F: Real>(v: [f64; 3]) -> [F; 3] {
    v.map(F::from_f64)
}

fn to_f64<F: Real>(q: Quaternion<F>) -> Quaternion<f64> {
    common::to_f64(&q)
}

/// Started `off_deg` from upside down (turned about north), held there 10 s, turned upright
/// in 2 s and held still for 110 s: the heading RMS (°) over the last 100 s.
fn heading_rms_after_an_inverted_start<F: Real>(off_deg: f64) -> f64 {
    const DT: f64 = 0.005;
    let mut sensor = Sensor::new(13);
    let mut f = DecoupledFilter::<F>::new(DecoupledParams::default()).unwrap();
    let start = q([0.0, 1.0, 0.0], 180.0 - off_deg);
    let (_, acc, mag) = sensor.sample(start, [0.0; 3]);
    f.initialize(cast(acc), Some(cast(mag))).unwrap();
    let mut truth = start;
    let mut run = |f: &mut DecoupledFilter<F>, truth: &mut Quaternion<f64>, s: f64, w: [f64; 3]| {
        let step = UnitQuaternion::from_axis_angle(
            w,
            (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt() * DT,
        );
        let mut sq = Vec::new();
        for _ in 0..(s / DT).round() as usize {
            if w != [0.0; 3] {
                *truth = (*truth * step.into_inner())
                    .normalize_or_identity()
                    .into_inner();
            }
            let (g, a, m) = sensor.sample(*truth, w);
            f.update(cast(g), cast(a), Some(cast(m)), F::from_f64(DT));
            sq.push(
                split_error(to_f64(f.quaternion().into_inner()), *truth)
                    .0
                    .powi(2),
            );
        }
        sq
    };
    run(&mut f, &mut truth, 10.0, [0.0; 3]);
    // Upright again: the start turned back about the same body axis.
    let rate = (180.0 - off_deg).to_radians() / 2.0;
    run(&mut f, &mut truth, 2.0, [0.0, -rate, 0.0]);
    let sq = run(&mut f, &mut truth, 110.0, [0.0; 3]);
    let last = &sq[sq.len() - (100.0 / DT) as usize..];
    (last.iter().sum::<f64>() / last.len() as f64).sqrt()
}

#[test]
fn a_start_near_upside_down_leaves_no_heading_noise() {
    // The gyro frame kept the start's inverted gravity for life, and the shortest arc from a
    // gravity almost at −z has an ill-conditioned axis: the heading jumped by ≈ 2Δ/ε with
    // every low-pass step Δ (10.5° RMS from 0.1° off, 0.63° from 1° off).
    for off_deg in [0.1, 1.0] {
        let rms32 = heading_rms_after_an_inverted_start::<f32>(off_deg);
        let rms64 = heading_rms_after_an_inverted_start::<f64>(off_deg);
        eprintln!("{off_deg}° from inverted: heading RMS f32 {rms32:.4}°, f64 {rms64:.4}°");
        assert!(
            rms32 <= 0.1 && rms64 <= 0.1,
            "{off_deg}°: {rms32:.3}° / {rms64:.3}°"
        );
    }
}

/// The worst attitude error (°) between 50 and 60 s of a steady turn at 30 °/s about a tilted
/// axis, at 500 Hz, with a gyro bias of 0.5 °/s on each axis and never a rest.
fn worst_error_turning_with_a_bias<F: Real>() -> f64 {
    const DT: f64 = 0.002;
    let mut sensor = Sensor::new(17);
    sensor.gyro_bias_rad_s = [0.5f64.to_radians(); 3];
    let axis: [f64; 3] = [0.5, -0.3, 1.0];
    let n = axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2];
    let w_body = axis.map(|x: f64| x / n.sqrt() * 30f64.to_radians());
    let step = UnitQuaternion::from_axis_angle(w_body, 30f64.to_radians() * DT).into_inner();
    let mut truth = q([1.0, 0.0, 0.0], 10.0);
    let mut f = DecoupledFilter::<F>::new(DecoupledParams::default()).unwrap();
    let (_, acc, mag) = sensor.sample(truth, w_body);
    f.initialize(cast(acc), Some(cast(mag))).unwrap();
    let mut worst = 0.0f64;
    for i in 1..=(60.0 / DT) as usize {
        truth = (truth * step).normalize_or_identity().into_inner();
        let (g, a, m) = sensor.sample(truth, w_body);
        f.update(cast(g), cast(a), Some(cast(m)), F::from_f64(DT));
        assert!(!f.at_rest());
        if i as f64 * DT >= 50.0 {
            let e = to_f64(f.quaternion().into_inner())
                .angle_to(&truth)
                .to_degrees();
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn the_gyro_bias_is_learned_in_motion_on_all_three_axes() {
    // Learned in motion only about the vertical, the bias left 1.94° after 50 s.
    let worst32 = worst_error_turning_with_a_bias::<f32>();
    let worst64 = worst_error_turning_with_a_bias::<f64>();
    eprintln!(
        "turning with a 0.5 °/s bias: worst error 50–60 s f32 {worst32:.3}°, f64 {worst64:.3}°"
    );
    assert!(
        worst32 <= 0.5 && worst64 <= 0.5,
        "{worst32:.3}° / {worst64:.3}°"
    );
}

/// Finite magnetometer garbage: each component a random sign times 10^u, u uniform in
/// [−3, 19] (µT): from far below Earth's field to 1e19, most of it far above any sensor's
/// range, some of it plausible.
fn garbage_field(rng: &mut SplitMix) -> [f64; 3] {
    [0; 3].map(|_| {
        let u = 11.0 * rng.next_f64() + 8.0; // u in [−3, 19]
        let sign = if rng.next() & 1 == 0 { 1.0 } else { -1.0 };
        sign * 10f64.powf(u)
    })
}

/// The truth of the garbage runs: turning about a tilted axis at 30 °/s, so that the
/// magnetic reference is confirmed by rotation and the offset learner runs.
const TURN_AXIS: [f64; 3] = [0.3, -0.2, 1.0];
const TURN_RATE_RAD_S: f64 = core::f64::consts::FRAC_PI_6; // 30 °/s

/// What happens to each sample in a scripted run.
#[derive(Clone, Copy, PartialEq)]
enum Fault {
    None,
    /// The magnetometer reads finite garbage.
    MagGarbage,
    /// Every sensor reads finite garbage.
    AllGarbage,
    /// The accelerometer reads 30° off (turned about the sensor's x axis).
    AccelOff30,
    /// The magnetometer has an extra sensor-fixed offset of 30 µT on x.
    MagOffset30,
    /// The gyro reads zero while the sensor turns.
    GyroStuck,
    /// A magnet fixed to the sensor adds 30 µT on x: not a fault but a condition the filter
    /// learns (an offset), so it does not count as a faulty segment.
    AttachedMagnet,
}

/// Runs `script` (segments of (seconds, turning, fault)) at 100 Hz from an `initialize` on the
/// first (possibly faulty) sample; returns the time (s, since the end of the last faulty
/// segment) after which the estimate stayed within 1° inclination and 2° heading until the
/// end, or `None` if it was outside at the end.
fn recovery_after<F: Real>(script: &[(f64, bool, Fault)], seed: u64) -> Option<f64> {
    const DT: f64 = 0.01;
    let mut sensor = Sensor::new(seed);
    let mut rng = SplitMix(seed ^ 0x5eed);
    let mut f = DecoupledFilter::<F>::new(DecoupledParams::default()).unwrap();
    let n = TURN_AXIS.iter().map(|x| x * x).sum::<f64>().sqrt();
    let axis = TURN_AXIS.map(|x| x / n);
    let w_turn = axis.map(|x| x * TURN_RATE_RAD_S);
    let step = q(axis, TURN_RATE_RAD_S.to_degrees() * DT);
    let off30 = q([1.0, 0.0, 0.0], 30.0);
    let mut truth = q([1.0, 0.0, 0.0], 10.0);
    let fault_end_s = {
        let mut t = 0.0;
        let mut end = 0.0;
        for &(s, _, fault) in script {
            t += s;
            if !matches!(fault, Fault::None | Fault::AttachedMagnet) {
                end = t;
            }
        }
        end
    };
    let mut t = 0.0;
    let mut last_bad_s = f64::NEG_INFINITY;
    let mut started = false;
    let mut within_at_end = false;
    for &(s, turning, fault) in script {
        for _ in 0..(s / DT).round() as usize {
            let w = if turning { w_turn } else { [0.0; 3] };
            if turning {
                truth = (truth * step).normalize_or_identity().into_inner();
            }
            let (mut g, mut a, mut m) = sensor.sample(truth, w);
            match fault {
                Fault::None => {}
                Fault::MagGarbage => m = garbage_field(&mut rng),
                Fault::AllGarbage => {
                    g = garbage_field(&mut rng);
                    a = garbage_field(&mut rng);
                    m = garbage_field(&mut rng);
                }
                Fault::AccelOff30 => a = off30.rotate_nav_to_body(a),
                Fault::MagOffset30 | Fault::AttachedMagnet => m[0] += 30.0,
                Fault::GyroStuck => g = [0.0; 3],
            }
            if !started {
                f.initialize(cast(a), Some(cast(m))).unwrap();
                started = true;
            } else {
                f.update(cast(g), cast(a), Some(cast(m)), F::from_f64(DT));
            }
            t += DT;
            let (heading, incl) = split_error(to_f64(f.quaternion().into_inner()), truth);
            within_at_end = heading <= 2.0 && incl <= 1.0;
            if !within_at_end {
                last_bad_s = t;
            }
        }
    }
    within_at_end.then(|| (last_bad_s - fault_end_s).max(0.0))
}

#[test]
fn a_burst_of_magnetometer_garbage_is_recovered_from_within_30_s() {
    // Turning, the reference confirmed; 10 s of finite garbage up to 1e19 µT; clean again.
    for fault in [Fault::MagGarbage, Fault::AllGarbage] {
        for turning_after in [true, false] {
            let script = [
                (40.0, true, Fault::None),
                (10.0, true, fault),
                (90.0, turning_after, Fault::None),
            ];
            for seed in [1, 2, 3] {
                let r32 = recovery_after::<f32>(&script, seed);
                let r64 = recovery_after::<f64>(&script, seed);
                let all = fault == Fault::AllGarbage;
                eprintln!("all sensors {all}, turning {turning_after}, seed {seed}: recovered after {r32:?} s (f32), {r64:?} s (f64)");
                assert!(r32.is_some_and(|s| s <= 30.0), "seed {seed}: f32 {r32:?}");
                assert!(r64.is_some_and(|s| s <= 30.0), "seed {seed}: f64 {r64:?}");
            }
        }
    }
}

#[test]
fn garbage_does_not_poison_the_learning_of_an_attached_magnet() {
    // After the garbage a magnet is attached to the sensor: its offset must be learned as
    // fast as without the garbage before (the offset estimate was driven to 1e17 µT).
    for seed in [1, 2] {
        let mut times = [0.0; 2];
        for (i, fault) in [Fault::None, Fault::MagGarbage].into_iter().enumerate() {
            let script = [
                (40.0, true, Fault::None),
                (10.0, true, fault),
                (120.0, true, Fault::AttachedMagnet),
            ];
            let r = recovery_after::<f32>(&script, seed);
            eprintln!(
                "seed {seed}, garbage before the magnet {}: recovered after {r:?} s",
                i == 1
            );
            times[i] = r.unwrap_or(f64::INFINITY);
        }
        assert!(times[1] <= times[0] + 5.0, "seed {seed}: {times:?}");
    }
}

#[test]
fn a_wrong_field_at_the_start_does_not_lock_the_true_one_out() {
    // A plausible wrong field becomes the provisional reference during the first 10 s; the
    // data is right from then on, the sensor at rest (no rotation to confirm anything) or
    // turning. Turning, rotation confirms the true field within `mag_new_first_s` (5 s). At
    // rest it replaces the wrong one once it has stayed consistent for `mag_new_s` (20 s),
    // and the heading then converges at the reduced gain (τ = tau_mag_s / mag_fallback_gain
    // = 18 s): bounded, where it was refused until the 60 s rejection budget ran out
    // (53 s with the accelerometer 30° off, 85 s with the magnetometer offset).
    for fault in [Fault::AccelOff30, Fault::MagOffset30, Fault::GyroStuck] {
        for turning_after in [false, true] {
            let script = [(10.0, true, fault), (120.0, turning_after, Fault::None)];
            let r32 = recovery_after::<f32>(&script, 7);
            let r64 = recovery_after::<f64>(&script, 7);
            let name = match fault {
                Fault::AccelOff30 => "accelerometer 30° off",
                Fault::MagOffset30 => "magnetometer offset 30 µT",
                _ => "gyro stuck",
            };
            eprintln!("{name}, turning after: {turning_after}: {r32:?} s (f32), {r64:?} s (f64)");
            let bound_s = if turning_after { 30.0 } else { 60.0 };
            assert!(
                r32.is_some_and(|s| s <= bound_s),
                "{name} {turning_after}: f32 {r32:?}"
            );
            assert!(
                r64.is_some_and(|s| s <= bound_s),
                "{name} {turning_after}: f64 {r64:?}"
            );
        }
    }
}

#[test]
fn the_offset_estimate_stays_bounded_through_garbage() {
    // Turning (so the offset learner runs) through 10 s of finite garbage up to 1e19 µT: no
    // magnet is attached, so whatever it learned came from the garbage (1e17 µT before).
    const DT: f64 = 0.01;
    let mut sensor = Sensor::new(5);
    let mut rng = SplitMix(55);
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    let axis = [0.0, 0.0, 1.0];
    let step = q(axis, TURN_RATE_RAD_S.to_degrees() * DT);
    let mut truth = q([1.0, 0.0, 0.0], 10.0);
    let mut largest = 0.0f64;
    for i in 0..6000 {
        truth = (truth * step).normalize_or_identity().into_inner();
        let (g, a, mut m) = sensor.sample(truth, axis.map(|x| x * TURN_RATE_RAD_S));
        if (3000..4000).contains(&i) {
            m = garbage_field(&mut rng);
        }
        if i == 0 {
            f.initialize(cast(a), Some(cast(m))).unwrap();
        } else {
            f.update(cast(g), cast(a), Some(cast(m)), DT as f32);
        }
        let o = f.state().mag_offset.map(f64::from);
        largest = largest.max(o.iter().fold(0.0, |a, x| a.max(x.abs())));
    }
    eprintln!("largest offset estimate: {largest:.3} µT");
    assert!(largest <= 10.0, "{largest} µT");
}

/// A drone's yaw: tilted by `tilt_deg`, turning about the vertical at 30 °/s for 40 s (the
/// reference confirmed), then at `slow_deg_s` for 360 s with `magnet_ut` more on the sensor's
/// axes (its motors) and, from then on, a gyro bias of `bias_z_deg_s` on its z axis (a
/// bias that changed at take-off). Returns the heading RMS (°) over the last 120 s and the z
/// bias estimate at the end (°/s).
fn magnet_turning_slowly(
    slow_deg_s: f64,
    learn: bool,
    bias_z_deg_s: f64,
    magnet_ut: [f64; 3],
    tilt_deg: f64,
    seed: u64,
) -> (f64, f64) {
    const DT: f64 = 0.01;
    let mut sensor = Sensor::new(seed);
    let mut p = DecoupledParams::<f32>::default();
    p.heading.learn_sensor_offset = learn;
    let mut f = DecoupledFilter::<f32>::new(p).unwrap();
    let mut truth = q([1.0, 0.3, 0.0], tilt_deg);
    let (_, a, m) = sensor.sample(truth, [0.0; 3]);
    f.initialize(cast(a), Some(cast(m))).unwrap();
    let mut sq = vec![];
    for (seconds, rate_deg_s, magnet) in [(40.0, 30.0, None), (360.0, slow_deg_s, Some(magnet_ut))]
    {
        if magnet.is_some() {
            sensor.gyro_bias_rad_s = [0.0, 0.0, bias_z_deg_s.to_radians()];
        }
        let step = q([0.0, 0.0, 1.0], rate_deg_s * DT);
        for _ in 0..(seconds / DT) as usize {
            truth = (step * truth).normalize_or_identity().into_inner();
            let w = truth.rotate_nav_to_body([0.0, 0.0, rate_deg_s.to_radians()]);
            let (g, a, mut m) = sensor.sample(truth, w);
            for (mi, bi) in m.iter_mut().zip(magnet.unwrap_or([0.0; 3])) {
                *mi += bi;
            }
            f.update(cast(g), cast(a), Some(cast(m)), DT as f32);
            sq.push(
                split_error(to_f64(f.quaternion().into_inner()), truth)
                    .0
                    .powi(2),
            );
        }
    }
    let last = &sq[sq.len() - (120.0 / DT) as usize..];
    let rms = (last.iter().sum::<f64>() / last.len() as f64).sqrt();
    (rms, f.gyro_bias_rad_s()[2].to_degrees() as f64)
}

fn heading_rms_with_a_magnet_turning_slowly(slow_deg_s: f64, learn: bool, seed: u64) -> f64 {
    magnet_turning_slowly(slow_deg_s, learn, 0.0, [7.0, -6.0, 7.0], 3.0, seed).0
}

#[test]
fn an_attached_magnet_is_learned_while_turning_slowly() {
    // The offset's average runs over the angle turned: at 5 °/s (a drone's yaw) it takes
    // four times as long as at 20 °/s, and is learned all the same (a learner that waited for
    // 20 °/s gives the heading without it). Turning about the vertical alone, the heading
    // error feeds back into what is learned: the offset removes a third of the error.
    for seed in [1, 2] {
        let learned = heading_rms_with_a_magnet_turning_slowly(5.0, true, seed);
        let unlearned = heading_rms_with_a_magnet_turning_slowly(5.0, false, seed);
        eprintln!(
            "seed {seed}: heading RMS {learned:.2}° learning the offset, {unlearned:.2}° without"
        );
        assert!(
            learned < 0.8 * unlearned,
            "seed {seed}: {learned} {unlearned}"
        );
    }
}

#[test]
fn the_vertical_bias_is_learned_from_the_field_without_the_offset() {
    // A drone never rests and its motors' field, here strong enough that the raw field never
    // passes, never goes: the heading loop that learns the bias about the vertical must run
    // on the offset-corrected field, or a bias on the yaw axis that appears in flight stays
    // (the tilt learner cannot see the axis that stays vertical). Learned only from an
    // undisturbed field: 0.001 of 0.8 °/s, heading RMS 8.2°.
    for seed in [1, 2] {
        let (rms, bias_z) = magnet_turning_slowly(5.0, true, 0.8, [3.0, -2.0, 25.0], 0.0, seed);
        eprintln!("seed {seed}: heading RMS {rms:.2}°, z bias learned {bias_z:.3} °/s of 0.8");
        assert!(
            (bias_z - 0.8).abs() < 0.2 && rms < 1.0,
            "seed {seed}: {bias_z} {rms}"
        );
    }
}

/// A drone restarted in the air: its motors' field (`magnet_ut`, sensor frame) is on the
/// sensor from the first sample, and the reference was confirmed from the raw field, the
/// motors' field inside (set here as a saved reference; a slow yaw lets the gate confirm such
/// a field). Yawing at 5 °/s for 300 s. Returns the confirmed reference's strength (µT) 60 s
/// in and the heading RMS (°) over the last 120 s.
fn air_start_with_a_wrong_reference(magnet_ut: [f64; 3], seed: u64) -> (f64, f64) {
    const DT: f64 = 0.01;
    const RATE_DEG_S: f64 = 5.0;
    let mut sensor = Sensor::new(seed);
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    let mut truth = q([1.0, 0.3, 0.0], 3.0);
    let with_magnet = |m: [f64; 3]| [0, 1, 2].map(|i| m[i] + magnet_ut[i]);
    let (_, a, m) = sensor.sample(truth, [0.0; 3]);
    let raw = with_magnet(m);
    f.initialize(cast(a), Some(cast(raw))).unwrap();
    f.set_mag_reference_enu(cast(truth.rotate_body_to_nav(raw)))
        .unwrap();
    let step = q([0.0, 0.0, 1.0], RATE_DEG_S * DT);
    let strength = |f: &DecoupledFilter<f32>| {
        f.mag_reference_enu().map_or(f64::NAN, |r| {
            r.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt()
        })
    };
    let (mut at_60_s, mut sq) = (f64::NAN, vec![]);
    for k in 1..=(300.0 / DT) as usize {
        truth = (step * truth).normalize_or_identity().into_inner();
        let w = truth.rotate_nav_to_body([0.0, 0.0, RATE_DEG_S.to_radians()]);
        let (g, a, m) = sensor.sample(truth, w);
        f.update(cast(g), cast(a), Some(cast(with_magnet(m))), DT as f32);
        sq.push(
            split_error(to_f64(f.quaternion().into_inner()), truth)
                .0
                .powi(2),
        );
        if k == (60.0 / DT) as usize {
            at_60_s = strength(&f);
        }
    }
    let last = &sq[sq.len() - (120.0 / DT) as usize..];
    (
        at_60_s,
        (last.iter().sum::<f64>() / last.len() as f64).sqrt(),
    )
}

#[test]
fn a_reference_confirmed_with_the_motors_field_in_it_is_replaced() {
    // While the sensor turns, a learned offset that explains how the raw strength varies is
    // real: once the field without it is refused and the raw one matches the reference, the
    // reference is what is wrong, and the field without the offset replaces it. (Disproving
    // the offset instead, the reference was still 6 % too strong at 60 s, and came back only
    // as it followed the field, over minutes.) The magnet points north at the start, so the
    // raw field is 14 % stronger than Earth's and dips 12° less. The heading bound is loose:
    // the field is adopted while the offset is still a few µT off, and the heading then
    // settles with the fit (0.2° RMS over the last 120 s; disproving the offset instead gave
    // 0.05° there, and the heading back within 5° about 10 s sooner).
    let earth = MAG_ENU.iter().map(|x| x * x).sum::<f64>().sqrt();
    for (seed, magnet) in [
        (1, [0.0, 12.0, 0.0]),
        (2, [0.0, 12.0, 0.0]),
        (3, [2.0, 12.0, -2.0]),
    ] {
        let (at_60_s, rms) = air_start_with_a_wrong_reference(magnet, seed);
        eprintln!("seed {seed}: reference {at_60_s:.1} µT at 60 s (Earth's {earth:.1}), heading RMS {rms:.2}° over the last 120 s");
        assert!(
            (at_60_s - earth).abs() < 0.03 * earth && rms < 1.0,
            "seed {seed}: reference {at_60_s} µT, heading RMS {rms}°"
        );
    }
}

/// A drone on the ground, still and at rest for 3 s; its motors start (their field, sensor-fixed,
/// and their vibration on the accelerometer) while it lifts off without turning for 1 s, then it
/// yaws at 5 °/s. Returns the worst heading error (°) after the take-off, and the RMS over the
/// last 60 s.
fn take_off_with_the_motors_field(motors_ut: [f64; 3], seed: u64) -> (f64, f64) {
    const DT: f64 = 0.01;
    const RATE_DEG_S: f64 = 5.0;
    let mut sensor = Sensor::new(seed);
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    let mut truth = q([1.0, 0.3, 0.0], 3.0);
    let (_, a, m) = sensor.sample(truth, [0.0; 3]);
    f.initialize(cast(a), Some(cast(m))).unwrap();
    let (mut worst, mut sq) = (0.0f64, vec![]);
    for k in 1..=(125.0 / DT) as usize {
        let t = k as f64 * DT;
        let flying = t > 3.0;
        let rate = if t > 4.0 { RATE_DEG_S } else { 0.0 };
        truth = (q([0.0, 0.0, 1.0], rate * DT) * truth)
            .normalize_or_identity()
            .into_inner();
        let w = truth.rotate_nav_to_body([0.0, 0.0, rate.to_radians()]);
        sensor.acc_noise_m_s2 = if flying { 1.5 } else { 0.03 };
        let (g, a, mut m) = sensor.sample(truth, w);
        if flying {
            for (mi, bi) in m.iter_mut().zip(motors_ut) {
                *mi += bi;
            }
        }
        f.update(cast(g), cast(a), Some(cast(m)), DT as f32);
        let (heading, _) = split_error(to_f64(f.quaternion().into_inner()), truth);
        if flying {
            worst = worst.max(heading);
        }
        sq.push(heading * heading);
    }
    let last = &sq[sq.len() - (60.0 / DT) as usize..];
    (worst, (last.iter().sum::<f64>() / last.len() as f64).sqrt())
}

#[test]
fn a_field_that_steps_at_take_off_is_held_as_the_motors_offset() {
    // The step of the field on a sensor that does not turn is taken as a sensor-fixed offset
    // (`seed_offset_from_step`): the heading holds through the take-off instead of following
    // the motors' field, which the gate took as Earth's once the drone turned (12.9°, 10.1°
    // and 13.7° at worst before). Fields of 11–14 µT, mostly along the thrust as on a frame's
    // power leads, each a step the gate refuses (a smaller one it accepts is learned as the
    // drone turns); Earth's field here is 44.7 µT, 20 µT of it horizontal.
    for (seed, motors) in [
        (1, [5.0, -3.0, 10.0]),
        (2, [-6.0, 4.0, 12.0]),
        (3, [2.0, 6.0, -12.0]),
    ] {
        let (worst, rms) = take_off_with_the_motors_field(motors, seed);
        eprintln!("seed {seed}: worst heading error {worst:.2}° after take-off, RMS {rms:.2}° over the last 60 s");
        assert!(
            worst < 4.0 && rms < 1.0,
            "seed {seed}: worst {worst}°, RMS {rms}°"
        );
    }
}
