//! The checks on full BROAD trials, a named step of CI (the trials are not in the repository):
//!
//! ```text
//! cargo run --release -p attitude-eval --bin broad_check -- DIR
//! ```
//!
//! `DIR` holds the BROAD trials as `NAME.csv.gz`. Checked, each line printed with its figure:
//!
//! - Mahony (kp 0.74, ki 0.0012) and Madgwick as BROAD's C code ran it (β 0.12, halved
//!   reference field) reproduce BROAD's published reference figures within 10 % per trial, on
//!   the four development trials;
//! - the decoupled filter with its defaults beats BROAD's Madgwick on each of those and has a
//!   mean total RMSE of at most 2° over them;
//! - cold starts: the decoupled filter started a third and half of the way into six trials has
//!   a mean total RMSE within 9° and 8°, and at most 15° on any trial (a filter that takes its
//!   first sample's field as Earth's reaches tens of degrees there; docs/estimation.md).
//!
//! Exit status: 0 when every bound holds, 1 when one is missed, 2 for a usage error or a trial
//! that cannot be loaded (checking nothing is never a pass).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use attitude_eval::filters::FilterSpec;
use attitude_eval::metric::Rmse;
use attitude_eval::{run, trial};

/// (trial, Madgwick total, Madgwick inclination, Mahony total, Mahony inclination): BROAD's
/// reference figures (its own C code at these parameters), degrees.
const REFERENCE: [(&str, f64, f64, f64, f64); 4] = [
    ("02_undisturbed_slow_rotation_B", 1.50, 0.80, 2.97, 0.66),
    ("07_undisturbed_fast_rotation_B", 5.00, 2.50, 5.23, 1.84),
    (
        "16_undisturbed_fast_translation_B",
        4.82,
        3.09,
        20.28,
        10.01,
    ),
    ("29_disturbed_stationary_magnet_B", 9.16, 3.65, 8.56, 5.64),
];
/// How closely the classic filters must reproduce the reference figures (relative).
const REFERENCE_REL: f64 = 0.10;
/// Largest mean total RMSE of the decoupled filter over the development trials, degrees.
const DECOUPLED_MEAN_MAX_DEG: f64 = 2.0;

const COLD_TRIALS: [&str; 6] = [
    "02_undisturbed_slow_rotation_B",
    "07_undisturbed_fast_rotation_B",
    "16_undisturbed_fast_translation_B",
    "29_disturbed_stationary_magnet_B",
    "33_disturbed_attached_magnet_2cm",
    "35_disturbed_attached_magnet_4cm",
];
/// (start fraction, largest mean total RMSE, largest total RMSE of any trial), degrees.
const COLD_BOUNDS: [(f64, f64, f64); 2] = [(1.0 / 3.0, 9.0, 15.0), (0.5, 8.0, 15.0)];

/// Counts the checks and the misses, printing each.
#[derive(Default)]
struct Verdict {
    checks: usize,
    missed: usize,
}

impl Verdict {
    fn check(&mut self, ok: bool, what: String) {
        self.checks += 1;
        if !ok {
            self.missed += 1;
        }
        println!("{} {what}", if ok { "ok    " } else { "MISSED" });
    }
}

fn spec(name: &str, params: &[(&str, f64)]) -> FilterSpec {
    FilterSpec {
        name: name.into(),
        params: params.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    }
}

fn score(spec: &FilterSpec, t: &trial::Trial) -> Result<Rmse, String> {
    run::run::<f32, attitude::Libm>(spec, t).map(|r| r.rmse)
}

fn within(got: f64, want: f64) -> bool {
    (got - want).abs() <= REFERENCE_REL * want
}

fn reference_figures(dir: &Path, v: &mut Verdict) -> Result<(), String> {
    let mahony = spec("mahony", &[]);
    let madgwick_broad = spec("madgwick", &[("halve_mag_reference", 1.0)]);
    let decoupled = spec("decoupled", &[]);
    let mut totals = Vec::new();
    for (name, mg_total, mg_incl, mh_total, mh_incl) in REFERENCE {
        let t = load(dir, name)?;
        let mh = score(&mahony, &t)?;
        let mg = score(&madgwick_broad, &t)?;
        let dc = score(&decoupled, &t)?;
        let pairs = [
            ("mahony total", mh.total_deg, mh_total),
            ("mahony inclination", mh.inclination_deg, mh_incl),
            ("madgwick-broad total", mg.total_deg, mg_total),
            ("madgwick-broad inclination", mg.inclination_deg, mg_incl),
        ];
        for (what, got, want) in pairs {
            v.check(
                within(got, want),
                format!("{name} {what} {got:.2}° (reference {want}°, ±10 %)"),
            );
        }
        v.check(
            dc.total_deg < mg_total,
            format!(
                "{name} decoupled total {:.2}° < BROAD's Madgwick {mg_total}°",
                dc.total_deg
            ),
        );
        totals.push(dc.total_deg);
    }
    let mean = totals.iter().sum::<f64>() / totals.len() as f64;
    v.check(
        mean <= DECOUPLED_MEAN_MAX_DEG,
        format!("decoupled mean total {mean:.2}° <= {DECOUPLED_MEAN_MAX_DEG}°"),
    );
    Ok(())
}

fn cold_starts(dir: &Path, v: &mut Verdict) -> Result<(), String> {
    let decoupled = spec("decoupled", &[]);
    let trials = COLD_TRIALS
        .iter()
        .map(|name| load(dir, name))
        .collect::<Result<Vec<_>, _>>()?;
    for (fraction, mean_max, trial_max) in COLD_BOUNDS {
        let mut totals = Vec::new();
        for t in &trials {
            let r = score(&decoupled, &run::skip_start(t.clone(), fraction))?;
            v.check(
                r.total_deg <= trial_max,
                format!(
                    "start {fraction:.3} {}: total {:.2}° <= {trial_max}° (heading {:.2}°, inclination {:.2}°)",
                    t.name, r.total_deg, r.heading_deg, r.inclination_deg
                ),
            );
            totals.push(r.total_deg);
        }
        let mean = totals.iter().sum::<f64>() / totals.len() as f64;
        v.check(
            mean <= mean_max,
            format!("start {fraction:.3}: mean total {mean:.2}° <= {mean_max}°"),
        );
    }
    Ok(())
}

fn load(dir: &Path, name: &str) -> Result<trial::Trial, String> {
    trial::load(&dir.join(format!("{name}.csv.gz"))).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [dir] = args.as_slice() else {
        eprintln!("usage: broad_check DIR   (DIR holds the BROAD trials as NAME.csv.gz)");
        return ExitCode::from(2);
    };
    let dir = PathBuf::from(dir);
    let mut v = Verdict::default();
    if let Err(e) = reference_figures(&dir, &mut v).and_then(|()| cold_starts(&dir, &mut v)) {
        eprintln!("broad_check: {e}");
        return ExitCode::from(2);
    }
    println!("{} checks, {} missed", v.checks, v.missed);
    if v.missed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
