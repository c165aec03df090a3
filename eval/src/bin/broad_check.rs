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
//!   first sample's field as Earth's reaches tens of degrees there; docs/estimation.md);
//! - against VQF at its defaults, on the nine trials of [`VQF`]: from the first sample, from a
//!   quarter, a third and half of the way in, and from the first sample at every 2nd, 3rd, 4th
//!   and 5th sample (143–57 Hz), the decoupled filter's mean total RMSE is at most VQF's and no
//!   trial's exceeds twice VQF's plus 1°.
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

/// VQF's total RMSE in degrees (the PyPI package `vqf` at its defaults, 9D, f64), per trial:
/// from the start fractions of [`VQF_STARTS`] at the full rate, then from the first sample at
/// 1/n of the rate for each n of [`VQF_EVERY`]. From
/// `python3 tools/vqf_compare.py --vqf-only --starts 0,0.25,0.3333,0.5 DIR/*.csv.gz`, and for
/// the lower rates `python3 tools/decimate_trial.py DIR/T.csv.gz LOW/T.csv.gz --every n` per
/// trial, then `python3 tools/vqf_compare.py --vqf-only --starts 0 LOW/*.csv.gz`.
const VQF: [(&str, [f64; 8]); 9] = [
    (
        "02_undisturbed_slow_rotation_B",
        [1.38, 1.84, 1.78, 1.87, 1.33, 1.35, 1.36, 1.46],
    ),
    (
        "07_undisturbed_fast_rotation_B",
        [1.75, 2.90, 2.97, 3.54, 1.78, 2.31, 2.56, 4.35],
    ),
    (
        "12_undisturbed_slow_translation_C",
        [1.36, 5.10, 5.87, 4.60, 1.32, 1.36, 1.37, 1.44],
    ),
    (
        "16_undisturbed_fast_translation_B",
        [0.74, 6.56, 12.62, 6.39, 0.58, 0.54, 0.74, 1.00],
    ),
    (
        "24_disturbed_tapping_A",
        [1.55, 2.00, 1.79, 2.53, 1.59, 1.74, 1.75, 1.96],
    ),
    (
        "26_disturbed_phone_vibration_A",
        [1.75, 2.68, 1.93, 1.73, 1.78, 1.39, 1.93, 1.81],
    ),
    (
        "29_disturbed_stationary_magnet_B",
        [2.38, 13.46, 15.08, 4.01, 2.48, 2.60, 3.10, 3.82],
    ),
    (
        "33_disturbed_attached_magnet_2cm",
        [3.75, 7.58, 13.12, 7.48, 3.82, 3.86, 3.92, 3.77],
    ),
    (
        "35_disturbed_attached_magnet_4cm",
        [1.09, 1.06, 2.08, 4.09, 1.12, 1.21, 1.50, 1.57],
    ),
];
/// The start fractions of the first four columns of [`VQF`] (as `vqf_compare.py` cuts them).
const VQF_STARTS: [f64; 4] = [0.0, 0.25, 0.3333, 0.5];
/// The rate divisors of the last four columns of [`VQF`].
const VQF_EVERY: [usize; 4] = [2, 3, 4, 5];
/// No trial may exceed VQF's total RMSE times this, plus [`VQF_TRIAL_PLUS_DEG`].
const VQF_TRIAL_TIMES: f64 = 2.0;
/// See [`VQF_TRIAL_TIMES`], degrees.
const VQF_TRIAL_PLUS_DEG: f64 = 1.0;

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

/// The decoupled filter against [`VQF`] (see the module documentation).
fn against_vqf(dir: &Path, v: &mut Verdict) -> Result<(), String> {
    let decoupled = spec("decoupled", &[]);
    let trials = VQF
        .iter()
        .map(|(name, _)| load(dir, name))
        .collect::<Result<Vec<_>, _>>()?;
    let cases = VQF_STARTS
        .iter()
        .map(|&f| (format!("start {f}"), f, 1))
        .chain(
            VQF_EVERY
                .iter()
                .map(|&n| (format!("1/{n} of the rate"), 0.0, n)),
        );
    for (column, (case, fraction, every)) in cases.enumerate() {
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for (t, (_, vqf)) in trials.iter().zip(&VQF) {
            let cut = run::keep_every(run::skip_start(t.clone(), fraction), every);
            let got = score(&decoupled, &cut)?.total_deg;
            let want = vqf[column];
            let bound = VQF_TRIAL_TIMES * want + VQF_TRIAL_PLUS_DEG;
            v.check(
                got <= bound,
                format!(
                    "{case} {}: total {got:.2}° <= {bound:.2}° (VQF {want}°)",
                    t.name
                ),
            );
            ours.push(got);
            theirs.push(want);
        }
        let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
        let (got, want) = (mean(&ours), mean(&theirs));
        v.check(
            got <= want,
            format!("{case}: mean total {got:.2}° <= VQF's {want:.2}°"),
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
    let checked = reference_figures(&dir, &mut v)
        .and_then(|()| cold_starts(&dir, &mut v))
        .and_then(|()| against_vqf(&dir, &mut v));
    if let Err(e) = checked {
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
