//! Cold starts on the six shipped BROAD trials (`../shared/data/broad/`): the decoupled filter
//! (f32, defaults) started a third and half of the way into each trial, from the sample found
//! there (moving, tilted, possibly inside a magnetic disturbance), scored with BROAD's metric
//! on the rest. The bounds are far below what a filter that takes its first sample's field as
//! Earth's reaches there, with margin above what one that waits for a confirmed field reaches
//! (both figures: docs/estimation.md, "From any start").
//!
//! Without the data this test fails: it must not pass having checked nothing.

use attitude_eval::{filters, run, trial};
use std::path::PathBuf;

use filters::FilterSpec;

const TRIALS: [&str; 6] = [
    "02_undisturbed_slow_rotation_B",
    "07_undisturbed_fast_rotation_B",
    "16_undisturbed_fast_translation_B",
    "29_disturbed_stationary_magnet_B",
    "33_disturbed_attached_magnet_2cm",
    "35_disturbed_attached_magnet_4cm",
];

/// (start fraction, largest mean total RMSE, largest total RMSE of any trial), degrees.
const BOUNDS: [(f64, f64, f64); 2] = [(1.0 / 3.0, 9.0, 15.0), (0.5, 8.0, 15.0)];

fn trials() -> Vec<trial::Trial> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/broad");
    assert!(
        dir.is_dir(),
        "{} is missing: the cold-start check needs the BROAD trials beside the repository",
        dir.display()
    );
    TRIALS
        .iter()
        .map(|name| {
            let path = dir.join(format!("{name}.csv.gz"));
            trial::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        })
        .collect()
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
fn converges_from_a_start_in_the_middle_of_the_motion() {
    let spec = FilterSpec {
        name: "decoupled".into(),
        params: Vec::new(),
    };
    let trials = trials();
    for (fraction, mean_max, trial_max) in BOUNDS {
        let mut totals = Vec::new();
        for t in &trials {
            let cold = run::skip_start(t.clone(), fraction);
            let r = run::run::<f32, attitude::Libm>(&spec, &cold)
                .unwrap_or_else(|e| panic!("{}: {e}", t.name))
                .rmse;
            eprintln!(
                "start {fraction:.3} {}: total {:.2} heading {:.2} inclination {:.2}",
                t.name, r.total_deg, r.heading_deg, r.inclination_deg
            );
            assert!(
                r.total_deg <= trial_max,
                "start {fraction:.3}, {}: {:.2}° > {trial_max}°",
                t.name,
                r.total_deg
            );
            totals.push(r.total_deg);
        }
        let mean = totals.iter().sum::<f64>() / totals.len() as f64;
        assert!(
            mean <= mean_max,
            "start {fraction:.3}: mean {mean:.2}° > {mean_max}°"
        );
    }
}
