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
    let axis = [0.5, -0.3, 1.0];
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]) as f64;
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
