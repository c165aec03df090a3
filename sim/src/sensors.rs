//! The sensor model: samples a [`Motion`] at the output rate and adds what real MEMS sensors
//! add (white noise, a gyro bias with a random walk, motor vibration, saturation, magnetometer
//! noise and interference), all drawn from one seed.
//!
//! The ideal gyro of sample k is the rotation vector of q(t_{k−1})⁻¹ ⊗ q(t_k) divided by the
//! sample interval: the mean rate over the interval, so integrating the ideal gyro sample by
//! sample with the exponential map reproduces the truth exactly (no coning error). The ideal
//! accelerometer is C_n^b·(a + g·up) at t_k. Vibration, which is far faster than the motion, is
//! evaluated at an internal rate of at least [`INTERNAL_RATE_HZ`] and averaged over the
//! interval, as a sensor's decimation filter does (what survives aliases, as in a real log).

use attitude::UnitQuaternion;

use crate::magnetic::{earth_enu_ut, MotorInterference};
use crate::residuals::Residuals;
use crate::rng::Rng;
use crate::truth::Motion;
use crate::v3;

/// The lowest internal rate for vibration, Hz.
pub const INTERNAL_RATE_HZ: f64 = 8000.0;
/// The output rates the model supports, Hz.
pub const RATE_RANGE_HZ: (f64, f64) = (50.0, 2000.0);

/// Motor vibration: four rotors whose frequency follows √throttle, each shaking the sensor at
/// its rotation frequency and at twice it (two blades), with an amplitude that grows with
/// throttle.
#[derive(Clone, Debug, PartialEq)]
pub struct Vibration {
    /// Rotor frequency at hover, Hz (5-inch to 10-inch props: 80–200 Hz, 5000–12000 rpm).
    pub hover_hz: f64,
    /// Per rotor: relative frequency offset, accelerometer and gyro amplitude vectors at hover
    /// (sensor frame, m/s² and rad/s).
    pub rotors: Vec<(f64, [f64; 3], [f64; 3])>,
}

impl Vibration {
    /// Four rotors at `hover_hz` ±3 % with accelerometer amplitudes of `acc_m_s2` (vertical
    /// twice the horizontal, as a frame flexes most along the thrust) and gyro amplitudes of
    /// `gyro_rad_s` per rotor.
    pub fn random(rng: &mut Rng, hover_hz: f64, acc_m_s2: f64, gyro_rad_s: f64) -> Self {
        let rotors = (0..4)
            .map(|_| {
                let df = rng.uniform(-0.03, 0.03);
                let a = rng.normal3(acc_m_s2 * 0.5);
                let a = [a[0], a[1], 2.0 * a[2]];
                (df, a, rng.normal3(gyro_rad_s))
            })
            .collect();
        Vibration { hover_hz, rotors }
    }
}

/// Everything the sensors add, per profile.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorSpec {
    /// Output rate, Hz.
    pub rate_hz: f64,
    /// Gyro white-noise density, rad/s/√Hz.
    pub gyro_noise_rad_s_sqrt_hz: f64,
    /// Range of the constant gyro bias per axis, rad/s (drawn uniform in ±this).
    pub gyro_bias_rad_s: f64,
    /// `Some(b)`: the constant bias is exactly b (rad/s), not drawn.
    pub gyro_bias_fixed_rad_s: Option<[f64; 3]>,
    /// Gyro bias random walk, rad/s/√s.
    pub gyro_bias_walk_rad_s_sqrt_s: f64,
    /// Gyro full scale, rad/s (clipped beyond).
    pub gyro_range_rad_s: f64,
    /// Accelerometer white-noise density, m/s²/√Hz.
    pub acc_noise_m_s2_sqrt_hz: f64,
    /// Accelerometer full scale, m/s².
    pub acc_range_m_s2: f64,
    /// Magnetometer noise per sample, µT.
    pub mag_noise_ut: f64,
    /// Motor vibration.
    pub vibration: Option<Vibration>,
    /// Magnetic interference following the throttle.
    pub interference: Option<MotorInterference>,
    /// What calibration left of the sensors' scale, cross-axis and offset errors.
    pub residuals: Option<Residuals>,
}

impl SensorSpec {
    /// Perfect sensors at `rate_hz`: no noise, no bias, no vibration, no interference, no
    /// clipping. The truth tests use it.
    pub fn ideal(rate_hz: f64) -> Self {
        SensorSpec {
            rate_hz,
            gyro_noise_rad_s_sqrt_hz: 0.0,
            gyro_bias_rad_s: 0.0,
            gyro_bias_fixed_rad_s: None,
            gyro_bias_walk_rad_s_sqrt_s: 0.0,
            gyro_range_rad_s: f64::INFINITY,
            acc_noise_m_s2_sqrt_hz: 0.0,
            acc_range_m_s2: f64::INFINITY,
            mag_noise_ut: 0.0,
            vibration: None,
            interference: None,
            residuals: None,
        }
    }
}

/// One output sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Gyroscope, sensor frame, rad/s.
    pub gyro_rad_s: [f64; 3],
    /// Accelerometer, sensor frame, m/s².
    pub acc_m_s2: [f64; 3],
    /// Magnetometer, sensor frame, µT.
    pub mag_ut: [f64; 3],
    /// Truth, sensor relative to ENU, scalar first.
    pub truth: [f64; 4],
    /// Part of the movement phase.
    pub movement: bool,
}

/// A simulated recording.
#[derive(Clone, Debug)]
pub struct Recording {
    /// Output rate, Hz.
    pub rate_hz: f64,
    /// The samples.
    pub rows: Vec<Row>,
    /// The gyro bias at every sample (constant plus walk), rad/s: the truth a bias estimator
    /// is judged against.
    pub gyro_bias_rad_s: Vec<[f64; 3]>,
}

fn clip(v: [f64; 3], range: f64) -> [f64; 3] {
    v.map(|x| x.clamp(-range, range))
}

/// Samples `motion` for `seconds` with `spec`; `rng` draws the bias and every noise.
pub fn record(motion: &dyn Motion, spec: &SensorSpec, seconds: f64, rng: &mut Rng) -> Recording {
    let rate = spec.rate_hz;
    let dt = 1.0 / rate;
    let n = (seconds * rate).round() as usize;
    let sub = ((INTERNAL_RATE_HZ / rate).ceil() as usize).max(1);
    let h = dt / sub as f64;
    // White noise of density D over the Nyquist band: σ = D·√(rate/2).
    let band = (rate / 2.0).sqrt();
    let gyro_sigma = spec.gyro_noise_rad_s_sqrt_hz * band;
    let acc_sigma = spec.acc_noise_m_s2_sqrt_hz * band;
    let mut bias = spec.gyro_bias_fixed_rad_s.unwrap_or_else(|| {
        [0, 1, 2].map(|_| rng.uniform(-spec.gyro_bias_rad_s, spec.gyro_bias_rad_s))
    });
    let walk = spec.gyro_bias_walk_rad_s_sqrt_s * dt.sqrt();
    let mut phases = vec![0.0f64; spec.vibration.as_ref().map_or(0, |v| v.rotors.len())];
    for p in &mut phases {
        *p = rng.uniform(0.0, core::f64::consts::TAU);
    }
    let m_enu = earth_enu_ut();
    let before = motion.at(-dt);
    let mut q_prev: UnitQuaternion<f64> = before.q_enu;
    let mut throttle_prev = before.throttle;
    let mut rows = Vec::with_capacity(n);
    let mut biases = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * dt;
        let kin = motion.at(t);
        let mut vib_acc = [0.0; 3];
        let mut vib_gyro = [0.0; 3];
        if let Some(vib) = &spec.vibration {
            for j in 1..=sub {
                // The throttle changes at the motion's pace, far slower than the sample rate:
                // linear between samples is exact enough and spares a truth evaluation.
                let u = j as f64 / sub as f64;
                let throttle = throttle_prev + (kin.throttle - throttle_prev) * u;
                let f = vib.hover_hz * throttle.max(0.0).sqrt();
                for (r, (df, a, g)) in vib.rotors.iter().enumerate() {
                    phases[r] += core::f64::consts::TAU * f * (1.0 + df) * h;
                    let s1 = phases[r].sin();
                    let s2 = 0.5 * (2.0 * phases[r]).sin();
                    let amp = throttle * (s1 + s2) / sub as f64;
                    vib_acc = v3::add(vib_acc, v3::scale(*a, amp));
                    vib_gyro = v3::add(vib_gyro, v3::scale(*g, amp));
                }
            }
        }
        let ideal_gyro = v3::scale(
            (q_prev.inverse() * kin.q_enu).to_rotation_vector_rad(),
            rate,
        );
        if walk > 0.0 {
            bias = v3::add(bias, rng.normal3(walk));
        }
        let mut sensed_rate = v3::add(ideal_gyro, vib_gyro);
        let mut sensed_force = v3::add(kin.specific_force_sensor_m_s2(), vib_acc);
        if let Some(r) = &spec.residuals {
            sensed_rate = r.gyro(sensed_rate);
            sensed_force = r.acc(sensed_force);
        }
        let gyro = v3::add(sensed_rate, v3::add(bias, rng.normal3(gyro_sigma)));
        let acc = v3::add(sensed_force, rng.normal3(acc_sigma));
        let mut mag = kin.q_enu.rotate_nav_to_body(m_enu);
        if let Some(i) = &spec.interference {
            mag = v3::add(mag, i.at(kin.throttle));
        }
        if let Some(r) = &spec.residuals {
            mag = r.mag(mag);
        }
        mag = v3::add(mag, rng.normal3(spec.mag_noise_ut));
        let q = kin.q_enu.canonical();
        rows.push(Row {
            gyro_rad_s: clip(gyro, spec.gyro_range_rad_s),
            acc_m_s2: clip(acc, spec.acc_range_m_s2),
            mag_ut: mag,
            truth: [q.q0, q.q1, q.q2, q.q3],
            movement: kin.movement,
        });
        biases.push(bias);
        q_prev = kin.q_enu;
        throttle_prev = kin.throttle;
    }
    Recording {
        rate_hz: rate,
        rows,
        gyro_bias_rad_s: biases,
    }
}
