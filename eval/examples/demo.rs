//! The crate's main job in one run: estimate the attitude from recorded gyroscope,
//! accelerometer and magnetometer samples (the shipped 60 s BROAD sample), and print it in the
//! three Euler orders next to the optical reference.
//!
//! ```text
//! cargo run --release --example demo [-- FILE.csv.gz]
//! ```
//!
//! It is an example of `attitude-eval` (whose loader and metric it uses), not of the crate: an
//! example builds every dev-dependency of its package, and the crate's (proptest and the rest
//! of the test tooling) would double the first build. `cargo run --example demo` finds it from
//! the repository's root as well, since `eval/` is a default member of the workspace.

use std::path::PathBuf;
use std::process::ExitCode;

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
use attitude::frames::{Attitude, EnuRfu, NedFrd, NwuFlu};
use attitude::Quaternion;
use attitude_eval::{metric, trial};

const SAMPLE: &str = "../examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";

fn main() -> ExitCode {
    let path = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(SAMPLE));
    let trial = match trial::load(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("demo: {e}");
            return ExitCode::from(1);
        }
    };
    let mut filter = match DecoupledFilter::<f32>::new(DecoupledParams::default()) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("demo: {e:?}");
            return ExitCode::from(1);
        }
    };
    let f32x3 = |v: [f64; 3]| v.map(|x| x as f32);
    let first = trial.samples[0];
    if let Err(e) = filter.initialize(f32x3(first.acc_m_s2), Some(f32x3(first.mag_ut))) {
        eprintln!("demo: first sample cannot start the filter: {e}");
        return ExitCode::from(1);
    }
    let dt_s = (1.0 / trial.rate_hz) as f32;
    println!(
        "{}: {} samples at {:.1} Hz, filter `decoupled` in f32; the sensor taken as right-forward-up \
         (nose = sensor y) relative to ENU, each order in its own frames, degrees",
        trial.name,
        trial.samples.len(),
        trial.rate_hz
    );
    println!(
        "{:>6} | {:>25} | {:>25} | {:>25} | {:>25}",
        "t/s",
        "ENU/RFU textbook Ψ, θ, γ",
        "NWU/FLU ANO roll, pitch, yaw",
        "NED/FRD Z-Y-X φ, θ, ψ",
        "reference ENU/RFU textbook"
    );
    let every = (trial.rate_hz * 5.0).round() as usize;
    let mut scored = Vec::new();
    let mut unreliable = 0usize;
    for (i, s) in trial.samples.iter().enumerate() {
        let report = filter.update(
            f32x3(s.gyro_rad_s),
            f32x3(s.acc_m_s2),
            Some(f32x3(s.mag_ut)),
            dt_s,
        );
        // Firmware would hold its last trusted attitude here (rejected, saturated, recovering).
        if !report.is_reliable() {
            unreliable += 1;
        }
        let q = filter.quaternion();
        let est = [q.q0, q.q1, q.q2, q.q3].map(f64::from);
        if let (true, Some(r)) = (s.movement, s.opt) {
            scored.push((est, r));
        }
        if i % every == 0 {
            // One physical attitude, read by each user group in its own frames.
            let enu = Attitude::<f32, EnuRfu>::from_quaternion(q);
            let t = enu.to_euler();
            let a = enu.relabel::<NwuFlu>().to_euler();
            let z = enu.relabel::<NedFrd>().to_euler();
            let reference = s.opt.map_or("(markers lost)".to_string(), |r| {
                let e = Quaternion::from_array(r).to_textbook_euler();
                triple(e.heading_deg(), e.pitch_deg(), e.roll_deg())
            });
            println!(
                "{:>6.1} | {} | {} | {} | {:>25}",
                i as f64 / trial.rate_hz,
                triple(
                    t.heading_deg() as f64,
                    t.pitch_deg() as f64,
                    t.roll_deg() as f64
                ),
                triple(
                    a.roll_deg() as f64,
                    a.pitch_deg() as f64,
                    a.yaw_deg() as f64
                ),
                triple(
                    z.roll_deg() as f64,
                    z.pitch_deg() as f64,
                    z.yaw_deg() as f64
                ),
                reference
            );
        }
    }
    match metric::rmse(scored) {
        Some(r) => println!(
            "BROAD RMSE over the movement phase: total {:.2}°, heading {:.2}°, inclination {:.2}°",
            r.total_deg, r.heading_deg, r.inclination_deg
        ),
        None => println!("no movement samples with a reference: nothing to score"),
    }
    println!(
        "{unreliable} of {} updates reported unreliable (rejected, saturated, initialising, recovering or a faulty sample)",
        trial.samples.len()
    );
    ExitCode::SUCCESS
}

fn triple(a: f64, b: f64, c: f64) -> String {
    format!("{a:>8.2} {b:>8.2} {c:>7.2}")
}
