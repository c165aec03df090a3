//! Cold starts on four committed BROAD cuts (`tests/data/broad/`, 30 s each, taken part-way
//! into the movement phase of a trial): the decoupled filter (f32, defaults, libm) starts from
//! the cut's first sample — turning at 118-322 °/s, tilted 18-172°, in the two trials with a
//! magnet for 29 and 33 (33 starts reading 31 µT against Earth's 45 µT) — and is scored with BROAD's metric over the whole cut.
//!
//! Each bound sits between the decoupled filter's figure and what the classic filters
//! (Mahony, Madgwick at BROAD's parameters) reach on the same cut, so a regression towards
//! trusting the first sample's field or tilt fails here. Measured when written (total RMSE,
//! degrees; `cargo run --release --example broad -- --filter NAME --math libm
//! tests/data/broad/*.csv.gz`):
//!
//! | cut | decoupled | Mahony | Madgwick | bound |
//! |---|---|---|---|---|
//! | 02 slow rotation, from 93 s | 1.39 | 2.78 | 1.59 | 2.5 |
//! | 16 fast translation, from 62 s | 14.25 | 162.12 | 154.29 | 20 |
//! | 29 stationary magnet, from 92 s | 5.35 | 6.77 | 6.98 | 6.5 |
//! | 33 attached magnet, from 56 s | 9.72 | 15.63 | 15.25 | 13 |
//! | mean | 7.68 | 46.82 | 44.53 | 10 |
//!
//! and the mean inclination: decoupled 3.42, Mahony 9.97, Madgwick 12.20, bound 5.
//! The bounds leave 20-40 % above the decoupled figure for a change of the filter's tuning that
//! is not a regression; the per-cut bounds of 02 and 29 are below both classic filters' figures
//! only by a small margin, the mean bounds by a wide one.

use attitude_eval::{filters, run, trial};
use std::path::PathBuf;

use filters::FilterSpec;

/// (cut, largest total RMSE), degrees: see the table above.
const CUTS: [(&str, f64); 4] = [
    ("02_undisturbed_slow_rotation_B_from93s", 2.5),
    ("16_undisturbed_fast_translation_B_from62s", 20.0),
    ("29_disturbed_stationary_magnet_B_from92s", 6.5),
    ("33_disturbed_attached_magnet_2cm_from56s", 13.0),
];
/// Largest mean total RMSE over the cuts, degrees.
const MEAN_TOTAL_MAX_DEG: f64 = 10.0;
/// Largest mean inclination RMSE over the cuts, degrees.
const MEAN_INCLINATION_MAX_DEG: f64 = 5.0;

fn cut(name: &str) -> trial::Trial {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/broad")
        .join(format!("{name}.csv.gz"));
    trial::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn skip_start_drops_the_leading_share_of_rows() {
    let t = trial::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz"),
    )
    .expect("the shipped sample loads");
    let n = t.samples.len();
    assert_eq!(run::skip_start(t.clone(), 0.0).samples, t.samples);
    let half = run::skip_start(t.clone(), 0.5);
    assert_eq!(half.samples.len(), n - n / 2);
    assert_eq!(half.samples[0], t.samples[n / 2]);
    // Never empty, whatever the fraction (the parser refuses 1 and above; this is the floor).
    assert_eq!(run::skip_start(t.clone(), 0.999_999_9).samples.len(), 1);
    assert_eq!(run::skip_start(t, 5.0).samples.len(), 1);
}

#[test]
fn the_cuts_start_moving_and_tilted() {
    for (name, _) in CUTS {
        let first = cut(name).samples[0];
        let gyro_deg_s = first
            .gyro_rad_s
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt()
            .to_degrees();
        let acc = first.acc_m_s2;
        let norm = acc.iter().map(|x| x * x).sum::<f64>().sqrt();
        let tilt_deg = (acc[2] / norm).acos().to_degrees();
        assert!(
            first.movement,
            "{name}: the cut starts outside the movement phase"
        );
        assert!(gyro_deg_s > 100.0, "{name}: starts at {gyro_deg_s:.0} °/s");
        assert!(tilt_deg > 15.0, "{name}: starts tilted {tilt_deg:.0}°");
    }
}

#[test]
fn converges_from_a_start_in_the_middle_of_the_motion() {
    let spec = FilterSpec {
        name: "decoupled".into(),
        params: Vec::new(),
    };
    let (mut total, mut inclination) = (0.0, 0.0);
    for (name, total_max) in CUTS {
        let r = run::run::<f32, attitude::Libm>(&spec, &cut(name))
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .rmse;
        eprintln!(
            "{name}: total {:.2} heading {:.2} inclination {:.2}",
            r.total_deg, r.heading_deg, r.inclination_deg
        );
        assert!(
            r.total_deg <= total_max,
            "{name}: {:.2}° > {total_max}°",
            r.total_deg
        );
        total += r.total_deg / CUTS.len() as f64;
        inclination += r.inclination_deg / CUTS.len() as f64;
    }
    assert!(
        total <= MEAN_TOTAL_MAX_DEG,
        "mean total {total:.2}° > {MEAN_TOTAL_MAX_DEG}°"
    );
    assert!(
        inclination <= MEAN_INCLINATION_MAX_DEG,
        "mean inclination {inclination:.2}° > {MEAN_INCLINATION_MAX_DEG}°"
    );
}
