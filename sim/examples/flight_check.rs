//! The simulated flights against VQF, a named step of CI:
//!
//! ```text
//! cargo run --release -p attitude-sim --example flight_check
//! ```
//!
//! Generates the eighteen flights of [`FLIGHTS`] in memory (the suites' six tuning and six
//! checking flights, and six fresh seeds; 600 s at 1 kHz each, half of them started in the
//! air), runs the decoupled filter at its defaults over each exactly as the `broad` example
//! runs a file (f32, the default backend, the samples rounded to f32 as the files hold them),
//! and checks, against VQF at its defaults on the same recordings:
//!
//! - no flight's total RMSE above VQF's (issue 17: "no flight worse than VQF at its defaults");
//! - the mean total RMSE at most VQF's, and at most [`MEAN_MAX_DEG`] (VQF's mean is three
//!   times the filter's here, so the bound that catches a regression is this one).
//!
//! It also prints the mean against the issue's target of 4.0° (the best of VQF hand-tuned
//! per flight), which is not met yet and is reported, not checked. Exit status 0 when every
//! check holds, 1 when one is missed.

use std::process::ExitCode;

use attitude_eval::filters::FilterSpec;
use attitude_eval::run;
use attitude_eval::sample::Sample;
use attitude_eval::trial::Trial;
use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::sensors::Recording;

/// (in the air, seed, VQF's total RMSE in degrees): the PyPI package `vqf` at its defaults,
/// 9D, f64, from `python3 tools/vqf_compare.py --vqf-only --starts 0 DIR/*.csv.gz` on the files
/// `cargo run --release -p attitude-sim -- --profile flight|flight-air --seed N --out DIR`
/// writes.
const FLIGHTS: [(bool, u64, f64); 18] = [
    (false, 1, 14.16),
    (true, 2, 12.97),
    (false, 3, 16.22),
    (true, 4, 20.73),
    (false, 5, 10.19),
    (true, 6, 22.62),
    (false, 101, 10.19),
    (true, 102, 15.54),
    (false, 103, 8.26),
    (true, 104, 11.44),
    (false, 105, 6.05),
    (true, 106, 18.78),
    (false, 201, 8.06),
    (false, 202, 15.42),
    (false, 203, 7.42),
    (true, 204, 37.25),
    (true, 205, 18.72),
    (true, 206, 9.63),
];

/// Largest mean total RMSE of the eighteen flights, degrees: 4.96° when written, with room
/// for a change that trades a little on the flights for much elsewhere, none for a regression
/// of the flights as a whole.
const MEAN_MAX_DEG: f64 = 5.5;

/// Issue 17's target for the mean total RMSE of the flights, degrees.
const TARGET_MEAN_DEG: f64 = 4.0;

/// The recording as the `broad` example would read its file: every value rounded to f32.
fn trial(name: String, rec: &Recording) -> Trial {
    let f = |v: [f64; 3]| v.map(|x| x as f32 as f64);
    Trial {
        name,
        rate_hz: rec.rate_hz,
        samples: rec
            .rows
            .iter()
            .map(|r| Sample {
                gyro_rad_s: f(r.gyro_rad_s),
                acc_m_s2: f(r.acc_m_s2),
                mag_ut: f(r.mag_ut),
                opt: Some(r.truth.map(|x| x as f32 as f64)),
                movement: r.movement,
            })
            .collect(),
    }
}

/// The decoupled filter's total RMSE on one flight, degrees.
fn score(in_air: bool, seed: u64) -> Result<f64, String> {
    let s = Scenario::new(Profile::Flight { in_air }, seed);
    let t = trial(s.file_name(), &s.simulate());
    let spec = FilterSpec {
        name: "decoupled".into(),
        params: vec![],
    };
    run::run::<f32, <f32 as attitude::Real>::DefaultMath>(&spec, &t).map(|r| r.rmse.total_deg)
}

fn main() -> ExitCode {
    // Two at a time: each flight is 600 000 samples, generated and then filtered.
    let mut scores = Vec::with_capacity(FLIGHTS.len());
    for pair in FLIGHTS.chunks(2) {
        let got: Vec<_> = std::thread::scope(|sc| {
            let handles: Vec<_> = pair
                .iter()
                .map(|&(in_air, seed, _)| sc.spawn(move || score(in_air, seed)))
                .collect();
            handles.into_iter().map(|h| h.join()).collect()
        });
        for g in got {
            match g {
                Ok(Ok(x)) => scores.push(x),
                Ok(Err(e)) => {
                    eprintln!("flight_check: {e}");
                    return ExitCode::FAILURE;
                }
                Err(_) => {
                    eprintln!("flight_check: a flight's thread panicked");
                    return ExitCode::FAILURE;
                }
            }
        }
    }
    let mut missed = 0;
    for (&(in_air, seed, vqf), &got) in FLIGHTS.iter().zip(&scores) {
        let file = Scenario::new(Profile::Flight { in_air }, seed).file_name();
        let name = file.trim_end_matches(".csv.gz");
        let ok = got <= vqf;
        missed += usize::from(!ok);
        println!(
            "{} {name}: total {got:.2}° <= VQF's {vqf:.2}°",
            if ok { "ok    " } else { "MISSED" }
        );
    }
    let n = FLIGHTS.len() as f64;
    let ours = scores.iter().sum::<f64>() / n;
    let theirs = FLIGHTS.iter().map(|f| f.2).sum::<f64>() / n;
    let ok = ours <= theirs && ours <= MEAN_MAX_DEG;
    missed += usize::from(!ok);
    println!(
        "{} mean total {ours:.2}° <= VQF's {theirs:.2}° and <= {MEAN_MAX_DEG}°",
        if ok { "ok    " } else { "MISSED" }
    );
    println!(
        "target (reported, not checked): mean total {ours:.2}° against issue 17's {TARGET_MEAN_DEG}°: {}",
        if ours <= TARGET_MEAN_DEG { "met" } else { "not met" }
    );
    println!("{} checks, {missed} missed", FLIGHTS.len() + 1);
    if missed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
