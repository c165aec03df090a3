//! `euler`: quaternions in, Euler angles out, one line each.
//!
//! ```text
//! cargo run --release --example euler -- --order textbook|ano|zyx [--precision f32|f64] \
//!     [--backend libm|micromath|fast] < quaternions.csv
//! ```
//!
//! `--backend` picks the math backend (`attitude::Libm`, `Micromath` or `Fast`; default: the
//! scalar type's `Real::DefaultMath`, `Fast` for f32 and `Libm` for f64). `Micromath` and
//! `Fast` are f32 backends: with `--precision f64` they delegate to libm.
//!
//! Reads `q0,q1,q2,q3` (scalar first) per line from standard input and writes `roll,pitch,yaw` in
//! degrees per quaternion; for the textbook order the third column is the heading Ψ. Blank lines
//! and `#` comments are skipped. A malformed line — not four numbers, or a zero, NaN or infinite
//! quaternion, which stands for no rotation — gets a message on standard error with its line number
//! and content and no output line; after converting every valid line the command then exits with
//! status 1. Usage errors exit with status 2.

use std::io::{self, BufRead, BufWriter, Write};
use std::process::ExitCode;
use std::str::FromStr;

use attitude::{Math, Quaternion, Real};
use attitude_eval::euler_line::{parse_line, Line};

#[derive(Clone, Copy)]
enum Order {
    Textbook,
    Ano,
    Zyx,
}

#[derive(Clone, Copy)]
enum Backend {
    Default,
    Libm,
    Micromath,
    Fast,
}

#[derive(Clone, Copy)]
enum Precision {
    F32,
    F64,
}

const USAGE: &str = "usage: euler --order textbook|ano|zyx [--precision f32|f64] [--backend libm|micromath|fast] < quaternions.csv
  reads q0,q1,q2,q3 (scalar first) per line, writes roll,pitch,yaw in degrees
  (textbook order: roll γ, pitch θ, heading Ψ)";

struct Options {
    order: Order,
    precision: Precision,
    backend: Backend,
}

fn parse_args(args: &[String]) -> Result<Options, String> {
    let mut order = None;
    let mut precision = Precision::F32;
    let mut backend = Backend::Default;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let (key, inline) = match arg.split_once('=') {
            Some((k, v)) => (k, Some(v.to_string())),
            None => (arg.as_str(), None),
        };
        let mut value = || inline.clone().or_else(|| it.next().cloned());
        match key {
            "--order" => {
                order = Some(match value().as_deref() {
                    Some("textbook") => Order::Textbook,
                    Some("ano") => Order::Ano,
                    Some("zyx") => Order::Zyx,
                    other => {
                        return Err(format!("--order takes textbook, ano or zyx, not {other:?}"))
                    }
                })
            }
            "--precision" => {
                precision = match value().as_deref() {
                    Some("f32") => Precision::F32,
                    Some("f64") => Precision::F64,
                    other => return Err(format!("--precision takes f32 or f64, not {other:?}")),
                }
            }
            "--backend" => {
                backend = match value().as_deref() {
                    Some("libm") => Backend::Libm,
                    Some("micromath") => Backend::Micromath,
                    Some("fast") => Backend::Fast,
                    other => {
                        return Err(format!(
                            "--backend takes libm, micromath or fast, not {other:?}"
                        ))
                    }
                }
            }
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    let order = order.ok_or("--order is required")?;
    Ok(Options {
        order,
        precision,
        backend,
    })
}

/// (roll, pitch, yaw) in radians for the chosen order, yaw being the heading Ψ for the textbook.
fn angles<F: Real, M: Math<F>>(q: &Quaternion<F>, order: Order) -> [F; 3] {
    match order {
        Order::Textbook => {
            let e = q.with_math::<M>().to_textbook_euler();
            [e.roll_rad, e.pitch_rad, e.heading_rad]
        }
        Order::Ano => {
            let e = q.with_math::<M>().to_ano_euler();
            [e.roll_rad, e.pitch_rad, e.yaw_rad]
        }
        Order::Zyx => {
            let e = q.with_math::<M>().to_zyx_euler();
            [e.roll_rad, e.pitch_rad, e.yaw_rad]
        }
    }
}

/// Degrees with at least 10 significant digits; the conversion is done in f64 so an f32 angle
/// is printed without a second rounding.
fn format_deg(rad: f64) -> String {
    // Adding 0.0 turns −0 into +0, which nobody wants to read in a table of angles.
    let deg = rad.to_degrees() + 0.0;
    if deg == 0.0 || deg.abs() >= 0.01 {
        format!("{deg:.12}")
    } else {
        format!("{deg:.12e}")
    }
}

/// Converts every line; returns how many lines were malformed.
fn run<F, M>(order: Order, input: impl BufRead, out: &mut impl Write) -> io::Result<usize>
where
    F: Real + FromStr,
    M: Math<F>,
{
    let mut bad = 0usize;
    for (index, raw) in input.split(b'\n').enumerate() {
        let raw = raw?;
        let text = String::from_utf8_lossy(&raw);
        let number = index + 1;
        let parsed = match parse_line::<F>(&text) {
            Line::Skip => continue,
            Line::Malformed(why) => Err(why),
            Line::Quaternion(c) => Quaternion::from_array(c)
                .check()
                .map_err(|_| "zero, NaN or infinite quaternion: no rotation"),
        };
        match parsed {
            Ok(q) => {
                let [r, p, y] = angles::<F, M>(&q, order);
                writeln!(
                    out,
                    "{},{},{}",
                    format_deg(r.to_f64()),
                    format_deg(p.to_f64()),
                    format_deg(y.to_f64())
                )?;
            }
            Err(why) => {
                bad += 1;
                eprintln!(
                    "line {number}: {why}: {}",
                    text.trim_end_matches(['\r', '\n'])
                );
            }
        }
    }
    out.flush()?;
    Ok(bad)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let opts = match parse_args(&args) {
        Ok(o) => o,
        Err(msg) => {
            if !msg.is_empty() {
                eprintln!("euler: {msg}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let stdin = io::stdin().lock();
    let mut stdout = BufWriter::new(io::stdout().lock());
    let (o, out) = (opts.order, &mut stdout);
    use attitude::{Fast, Libm, Micromath, Real};
    let result = match (opts.precision, opts.backend) {
        (Precision::F32, Backend::Default) => run::<f32, <f32 as Real>::DefaultMath>(o, stdin, out),
        (Precision::F32, Backend::Libm) => run::<f32, Libm>(o, stdin, out),
        (Precision::F32, Backend::Micromath) => run::<f32, Micromath>(o, stdin, out),
        (Precision::F32, Backend::Fast) => run::<f32, Fast>(o, stdin, out),
        (Precision::F64, Backend::Default) => run::<f64, <f64 as Real>::DefaultMath>(o, stdin, out),
        (Precision::F64, Backend::Libm) => run::<f64, Libm>(o, stdin, out),
        (Precision::F64, Backend::Micromath) => run::<f64, Micromath>(o, stdin, out),
        (Precision::F64, Backend::Fast) => run::<f64, Fast>(o, stdin, out),
    };
    match result {
        Ok(0) => ExitCode::SUCCESS,
        Ok(_) => ExitCode::from(1),
        // A closed pipe downstream (e.g. `| head`) is not an error of ours.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("euler: {e}");
            ExitCode::from(1)
        }
    }
}
