//! Calibrates the magnetometer (and, for a six-pose recording, the accelerometer) from a
//! recording in the BROAD trial format, as the target would: readings fed one at a time to
//! `attitude::calibration`'s `MagCalibrator` and `AccelCalibrator` (in `f32`, what the target
//! runs).
//!
//! ```text
//! cargo run --release --example calibrate -- [--start T] [--seconds S] FILE.csv[.gz]
//! cargo run --release --example calibrate -- examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz
//! ```
//!
//! Uses the first `S` seconds of the recording (default: all of it), or the `S` seconds from
//! `T` s in (`--start`: a calibration started when the field is the one to calibrate, e.g.
//! after a magnet was attached), and prints the fit on one line,
//!
//! ```text
//! mag offset_ut=BX,BY,BZ matrix=M11,M12,M13,M21,M22,M23,M31,M32,M33 residual_pct=R coverage_pct=C
//! ```
//!
//! (m_cal = M·(m_raw − b), sensor frame, µT; the residual is the RMS field-strength error in %
//! of the field), then, when the recording holds a still period in each of the six poses,
//!
//! ```text
//! accel offset_m_s2=OX,OY,OZ matrix=S11,...,S33 residual_m_s2=R
//! ```
//!
//! (a_cal = S·(a_raw − o)). Exit status: 0 with the fit; 1 when a calibrator refuses (the
//! reason by name on stderr, e.g. `at_rest`, `too_little_rotation`) or the file cannot be
//! read or is not a trial; 2 for a usage error.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use attitude::calibration::{AccelCalibrator, MagCalibration, MagCalibrator};
use attitude_eval::trial;

const USAGE: &str = "\
usage: calibrate [--start T] [--seconds S] FILE.csv[.gz]

Calibrates the magnetometer (hard- and soft-iron) from a recording in the BROAD trial format,
using its first S seconds (default: all; with --start, the S seconds from T s in), and prints
`mag offset_ut=BX,BY,BZ matrix=M11,...,M33 residual_pct=R coverage_pct=C`; when the recording
holds six still poses, an `accel offset_m_s2=... matrix=... residual_m_s2=R` line follows.
Exit 1 with the reason when the recording gives no calibration, 2 for a usage error.";

/// What the command line asked for.
struct Args {
    /// `--start T`: the seconds skipped at the start.
    start_s: f64,
    /// `--seconds S`: only S seconds (from the start).
    seconds: Option<f64>,
    /// The recording.
    file: PathBuf,
}

/// `Ok(None)` for `--help`.
fn parse(args: impl IntoIterator<Item = String>) -> Result<Option<Args>, String> {
    let mut seconds = None;
    let mut start_s = 0.0;
    let mut file = None;
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "-h" | "--help" => return Ok(None),
            "--seconds" => {
                let v = it.next().ok_or("--seconds needs a value")?;
                match v.trim().parse::<f64>() {
                    Ok(s) if s.is_finite() && s > 0.0 => seconds = Some(s),
                    _ => return Err(format!("--seconds: `{v}` is not a positive number")),
                }
            }
            "--start" => {
                let v = it.next().ok_or("--start needs a value")?;
                match v.trim().parse::<f64>() {
                    Ok(s) if s.is_finite() && s >= 0.0 => start_s = s,
                    _ => return Err(format!("--start: `{v}` is not a number >= 0")),
                }
            }
            flag if flag.starts_with("--") => return Err(format!("unknown option `{flag}`")),
            path => {
                if file.replace(PathBuf::from(path)).is_some() {
                    return Err("one recording at a time".into());
                }
            }
        }
    }
    let file = file.ok_or("no recording given")?;
    Ok(Some(Args {
        start_s,
        seconds,
        file,
    }))
}

fn main() -> ExitCode {
    let args = match parse(std::env::args().skip(1)) {
        Ok(Some(a)) => a,
        Ok(None) => {
            // A closed pipe (`| head`) is not worth a message.
            let _ = writeln!(std::io::stdout().lock(), "{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("calibrate: {e}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("calibrate: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &Args) -> Result<(), String> {
    let trial = trial::load(&args.file).map_err(|e| e.to_string())?;
    let name = &trial.name;
    let total = trial.samples.len();
    let first = ((args.start_s * trial.rate_hz).round() as usize).min(total);
    let end = match args.seconds {
        // Rounded up, so `--seconds` of a whole recording keeps every row.
        Some(s) => first
            .saturating_add((s * trial.rate_hz).ceil() as usize)
            .min(total),
        None => total,
    };
    if first == end {
        return Err(format!(
            "{name}: no samples from {} s on (the recording lasts {:.1} s)",
            args.start_s,
            total as f64 / trial.rate_hz
        ));
    }
    let dt_s = (1.0 / trial.rate_hz) as f32;

    let mut mag =
        MagCalibrator::<f32>::new(Default::default()).map_err(|e| format!("{name}: mag: {e}"))?;
    let mut acc = AccelCalibrator::<f32>::new(Default::default())
        .map_err(|e| format!("{name}: accel: {e}"))?;
    for s in &trial.samples[first..end] {
        let s = s.to_f32();
        // What `push` did with a reading is in the fit's refusals (non-finite, saturated).
        let _ = mag.push(s.mag_ut);
        let _ = acc.update(s.acc_m_s2, dt_s);
    }

    let mut lines = Vec::new();
    let mut refusals = Vec::new();
    match mag.fit() {
        Ok(c) => lines.push(mag_line(&c)),
        Err(e) => refusals.push(format!("{name}: mag: {e}")),
    }
    // A recording that never held the six poses is not an accelerometer calibration, and
    // not a refusal either: most recordings are not one. A NaN reading closes the still
    // period the recording may end in (as `fit` does), so that its pose counts too.
    let mut closed = acc;
    let _ = closed.update([f32::NAN; 3], dt_s);
    if closed.poses_seen().iter().all(|&seen| seen) {
        match acc.fit() {
            Ok(c) => lines.push(format!(
                "accel offset_m_s2={} matrix={} residual_m_s2={:.4}",
                join(&c.offset_m_s2, 4),
                join(&c.matrix.concat(), 6),
                c.residual_m_s2
            )),
            Err(e) => refusals.push(format!("{name}: accel: {e}")),
        }
    }
    let mut out = std::io::stdout().lock();
    for line in &lines {
        if let Err(e) = writeln!(out, "{line}") {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                return Ok(());
            }
            return Err(format!("writing to stdout: {e}"));
        }
    }
    if refusals.is_empty() {
        Ok(())
    } else {
        Err(refusals.join("\ncalibrate: "))
    }
}

/// The `mag …` line; six decimals of the matrix keep it to 1e-6, far below what the fit
/// resolves, so the line can be applied as printed (`tools/distort_mag.py apply`).
fn mag_line(c: &MagCalibration<f32>) -> String {
    format!(
        "mag offset_ut={} matrix={} residual_pct={:.2} coverage_pct={:.1}",
        join(&c.offset_ut, 4),
        join(&c.matrix.concat(), 6),
        c.residual_pct,
        c.coverage_pct
    )
}

fn join(v: &[f32], decimals: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.decimals$}"))
        .collect::<Vec<_>>()
        .join(",")
}
