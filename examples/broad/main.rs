//! Judges the crate's orientation filters on recorded data: the BROAD benchmark (Laidig,
//! Weygers, Bachhuber, Seel 2021, CC-BY-4.0).
//!
//! ```text
//! cargo run --release --example broad -- [--filter NAME] [--param KEY=VALUE]... FILE.csv.gz...
//! cargo run --release --example broad -- examples/data/broad_sample.csv.gz
//! ```
//!
//! Prints one line per file, `NAME FILTER total=X heading=Y inclination=Z` (RMSE in degrees,
//! BROAD's metric, movement samples with a reference only), then the mean over the files.
//! `--write-quaternions DIR` writes `DIR/NAME.csv` (`q0,q1,q2,q3` per sample, relative to ENU,
//! or to the navigation frame of `--frame`), `--write-bias DIR` the gyro bias estimate
//! (`bx,by,bz`, rad/s), `--plot FILE.svg` the heading, pitch, roll and
//! error over time. `--frame enu-rfu|ned-frd|nwu-flu` says which convention the file's sensor
//! columns and reference quaternions are in, `--mounting NAME` (PX4's rotation names: `yaw_90`,
//! `roll_180_yaw_90`, ...) how its sensor sits on the body; see `--help`.
//!
//! Bad data: a NaN or infinite sensor value is a bad *sample*, answered by the filter's gate;
//! a file with such samples, or one the filter rejected samples of, gets a line
//! `samples NAME FILTER count=N non_finite=K rejected=R`. A file that cannot be read or parsed
//! (wrong column count, a cell that is not a number, truncated gzip), or whose first sample
//! cannot start the filter, is reported on stderr and skipped; the others are still scored and
//! the mean is over them. A warning goes to stderr when the filter rejected more than 10 % of
//! a file's samples. Exit status: 0 when every file was scored without such a warning, 1 for
//! bad data (a skipped file or a warning), 2 for a usage error (unknown option or filter, a
//! parameter the filter refuses).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use args::{Args, Backend, Command, Precision};
use attitude::{Fast, Libm, Micromath};
use attitude_eval::frame::Frame;
use attitude_eval::{args, filters, metric, plot, run, tally, trial};
use metric::Rmse;

fn main() -> ExitCode {
    match args::parse(std::env::args().skip(1)) {
        Ok(Command::Help) => {
            let mut out = std::io::stdout().lock();
            // A closed pipe (`| head`) is not worth a message; nothing is lost.
            let _ = writeln!(out, "{}\n\nfilters:\n{}", args::USAGE, filters::HELP);
            ExitCode::SUCCESS
        }
        Ok(Command::Run(a)) => {
            // Build once up front so a bad name or parameter fails before any file is read.
            if let Err(e) = filters::build::<f64, Libm>(&a.filter) {
                eprintln!("broad: {e}\n\n{}", args::USAGE);
                return ExitCode::from(2);
            }
            match run_all(&a) {
                Ok(Verdict::Clean) => ExitCode::SUCCESS,
                Ok(Verdict::BadData) => ExitCode::FAILURE,
                Err(e) if e == BROKEN_PIPE => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("broad: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(e) => {
            eprintln!("broad: {e}\n\n{}", args::USAGE);
            ExitCode::from(2)
        }
    }
}

/// The error `say` reports when stdout was closed by the reader: the run stops quietly.
const BROKEN_PIPE: &str = "stdout closed";

/// Writes one line to stdout; a closed pipe ends the run without a panic.
fn say(line: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    writeln!(out, "{line}").map_err(|e| match e.kind() {
        std::io::ErrorKind::BrokenPipe => BROKEN_PIPE.to_string(),
        _ => format!("writing to stdout: {e}"),
    })
}

/// How a run over the files ended (I/O errors on the outputs aside).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    /// Every file scored, no warning.
    Clean,
    /// A file was skipped or the filter rejected too many samples of one.
    BadData,
}

/// One file: loaded, run in the requested precision and backend.
fn score(a: &Args, path: &Path) -> Result<(trial::Trial, run::Run), String> {
    let trial = trial::load(path).map_err(|e| e.to_string())?;
    let trial = run::skip_start(trial, a.start_fraction);
    let r = match (a.precision, a.math) {
        (Precision::F32, Backend::Libm) => {
            run::run_framed::<f32, Libm>(&a.filter, a.frame, a.mounting, &trial)?
        }
        (Precision::F32, Backend::Micromath) => {
            run::run_framed::<f32, Micromath>(&a.filter, a.frame, a.mounting, &trial)?
        }
        (Precision::F32, Backend::Fast) => {
            run::run_framed::<f32, Fast>(&a.filter, a.frame, a.mounting, &trial)?
        }
        (Precision::F64, Backend::Libm) => {
            run::run_framed::<f64, Libm>(&a.filter, a.frame, a.mounting, &trial)?
        }
        (Precision::F64, Backend::Micromath) => {
            run::run_framed::<f64, Micromath>(&a.filter, a.frame, a.mounting, &trial)?
        }
        (Precision::F64, Backend::Fast) => {
            run::run_framed::<f64, Fast>(&a.filter, a.frame, a.mounting, &trial)?
        }
    };
    Ok((trial, r))
}

fn run_all(a: &Args) -> Result<Verdict, String> {
    let name = &a.filter.name;
    let mut results = Vec::new();
    let mut ns = Vec::new();
    let mut verdict = Verdict::Clean;
    let mut skipped = 0usize;
    for (i, path) in a.files.iter().enumerate() {
        let (trial, r) = match score(a, path) {
            Ok(scored) => scored,
            Err(e) => {
                eprintln!("broad: {e} (file skipped)");
                skipped += 1;
                verdict = Verdict::BadData;
                continue;
            }
        };
        say(&format!("{} {name} {}", trial.name, fmt_rmse(&r.rmse)))?;
        let t = r.tally;
        if t.non_finite > 0 || t.rejected > 0 {
            say(&format!(
                "samples {} {name} count={} non_finite={} rejected={}",
                trial.name, t.samples, t.non_finite, t.rejected
            ))?;
        }
        if t.too_many_rejected() {
            eprintln!(
                "broad: warning: {}: the filter rejected {} of {} samples ({:.1} %, more than {:.0} %): \
                 its score means little",
                trial.name,
                t.rejected,
                t.samples,
                100.0 * t.rejected_fraction(),
                100.0 * tally::MAX_REJECTED_FRACTION
            );
            verdict = Verdict::BadData;
        }
        if a.stats {
            say(&format!(
                "stats {} {name} corrected={} gyro_only={} rejected={} saturated={}",
                trial.name, t.corrected, t.gyro_only, t.rejected, t.saturated
            ))?;
        }
        if let Some(dir) = &a.quaternion_dir {
            write_rows(dir, &trial.name, &r.quaternions)?;
        }
        if let Some(dir) = &a.bias_dir {
            write_rows(dir, &trial.name, &r.gyro_bias_rad_s)?;
        }
        if let Some(svg) = &a.plot {
            let target = plot_path(svg, &trial.name, a.files.len(), i);
            let title = format!("{} — {name}: {}", trial.name, fmt_rmse(&r.rmse));
            // The plot's angles are the textbook ones: the estimate and the reference
            // relabelled to ENU/RFU first (the same physical attitudes).
            let (trial, est) = in_enu_rfu(a.frame, &trial, &r.quaternions);
            fs::write(&target, plot::svg(&trial, &est, &title))
                .map_err(|e| format!("{}: {e}", target.display()))?;
        }
        results.push(r.rmse);
        ns.push(r.ns_per_update);
    }
    if skipped > 0 {
        eprintln!(
            "broad: {skipped} of {} files skipped; the mean is over the other {}",
            a.files.len(),
            results.len()
        );
    }
    if results.is_empty() {
        return Err("no file could be scored".into());
    }
    let n = results.len() as f64;
    let mean = Rmse {
        total_deg: results.iter().map(|r| r.total_deg).sum::<f64>() / n,
        heading_deg: results.iter().map(|r| r.heading_deg).sum::<f64>() / n,
        inclination_deg: results.iter().map(|r| r.inclination_deg).sum::<f64>() / n,
    };
    say(&format!("mean {name} {}", fmt_rmse(&mean)))?;
    if a.time {
        let precision = match a.precision {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        };
        let math = match a.math {
            Backend::Libm => "libm",
            Backend::Micromath => "micromath",
            Backend::Fast => "fast",
        };
        let best = ns.iter().cloned().fold(f64::INFINITY, f64::min);
        say(&format!(
            "cost {name} {precision} {math} ns_per_update={best:.1} (host, fastest trial, loop included)"
        ))?;
    }
    Ok(verdict)
}

/// The trial's references and the estimates relabelled from `frame` to ENU/RFU.
fn in_enu_rfu(
    frame: Frame,
    trial: &trial::Trial,
    est: &[[f64; 4]],
) -> (trial::Trial, Vec<[f64; 4]>) {
    let mut t = trial.clone();
    for s in &mut t.samples {
        s.opt = s.opt.map(|q| frame.to_enu_rfu(q));
    }
    (t, est.iter().map(|q| frame.to_enu_rfu(*q)).collect())
}

fn fmt_rmse(r: &Rmse) -> String {
    format!(
        "total={:.2} heading={:.2} inclination={:.2}",
        r.total_deg, r.heading_deg, r.inclination_deg
    )
}

/// With one trial the plot goes to `svg` itself; with several, to `STEM_NAME.svg` beside it.
fn plot_path(svg: &Path, trial: &str, count: usize, _index: usize) -> PathBuf {
    if count == 1 {
        return svg.to_path_buf();
    }
    let stem = svg
        .file_stem()
        .map(|s| s.to_string_lossy())
        .unwrap_or_default();
    svg.with_file_name(format!("{stem}_{trial}.svg"))
}

/// `DIR/NAME.csv`, one row of comma-separated values per sample (quaternions, biases).
fn write_rows<const N: usize>(dir: &Path, name: &str, rows: &[[f64; N]]) -> Result<(), String> {
    fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{name}.csv"));
    let mut text = String::with_capacity(rows.len() * 12 * N);
    for row in rows {
        let cells: Vec<String> = row.iter().map(|x| format!("{x:.9}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
}
