//! `attitude-sim`: writes simulated recordings in the BROAD CSV format.
//!
//! ```text
//! cargo run --release -p attitude-sim -- \
//!     --profile flight|flight-air|car|handheld|handheld-lab|turning \
//!     --seed N [--rate-hz R] [--seconds S] [--without PARTS] --out DIR
//! cargo run --release -p attitude-sim -- --suite tune|check|all|small [--without PARTS] --out DIR
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use attitude_sim::profile::{Profile, Scenario, Without};
use attitude_sim::suite;
use attitude_sim::write::write_gz;

const USAGE: &str =
    "usage: attitude-sim --profile flight|flight-air|car|handheld|handheld-lab|turning --seed N \
[--rate-hz R] [--seconds S] [--without PARTS] --out DIR
       attitude-sim --suite tune|check|all|small [--without PARTS] --out DIR
rates 50–2000 Hz; defaults: flight 1000 Hz 600 s, car 100 Hz 600 s, handheld 100 Hz 300 s,
turning 500 Hz 300 s. Seeds 1–6 are for tuning, 101–106 for checking (docs/simulation.md).
--without interference,bias-walk,vibration (any of them) leaves those parts of the sensors out
of otherwise the same recording.";

struct Args {
    scenarios: Vec<Scenario>,
    without: Without,
    out: PathBuf,
}

fn parse(mut it: impl Iterator<Item = String>) -> Result<Option<Args>, String> {
    let (mut profile, mut seed, mut rate, mut seconds, mut out, mut suite_name) =
        (None, None, None, None, None, None);
    let mut without = Without::NOTHING;
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--profile" => {
                let v = value()?;
                profile = Some(Profile::parse(&v).ok_or_else(|| format!("unknown profile `{v}`"))?);
            }
            "--seed" => {
                let v = value()?;
                seed = Some(v.parse::<u64>().map_err(|_| format!("bad seed `{v}`"))?);
            }
            "--rate-hz" => {
                let v = value()?;
                rate = Some(v.parse::<f64>().map_err(|_| format!("bad rate `{v}`"))?);
            }
            "--seconds" => {
                let v = value()?;
                seconds = Some(v.parse::<f64>().map_err(|_| format!("bad length `{v}`"))?);
            }
            "--out" => out = Some(PathBuf::from(value()?)),
            "--suite" => suite_name = Some(value()?),
            "--without" => without = Without::parse(&value()?)?,
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    let out = out.ok_or("--out DIR is required")?;
    let scenarios = match (suite_name, profile) {
        (Some(name), None) => {
            if seed.is_some() || rate.is_some() || seconds.is_some() {
                return Err("--suite takes no --seed, --rate-hz or --seconds".into());
            }
            suite::suite(&name).ok_or_else(|| {
                format!(
                    "unknown suite `{name}` (known: {})",
                    suite::NAMES.join(", ")
                )
            })?
        }
        (None, Some(p)) => {
            let mut s = Scenario::new(p, seed.ok_or("--seed N is required with --profile")?);
            if let Some(r) = rate {
                s.rate_hz = r;
            }
            if let Some(t) = seconds {
                s.seconds = t;
            }
            vec![s]
        }
        _ => return Err("give either --profile or --suite".into()),
    };
    for s in &scenarios {
        s.check()?;
    }
    Ok(Some(Args {
        scenarios,
        without,
        out,
    }))
}

fn main() -> ExitCode {
    let args = match parse(std::env::args().skip(1)) {
        Ok(Some(a)) => a,
        Ok(None) => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("attitude-sim: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("attitude-sim: {}: {e}", args.out.display());
        return ExitCode::FAILURE;
    }
    for s in &args.scenarios {
        let rec = s.simulate_without(args.without);
        let path = args.out.join(s.file_name());
        let mut title = format!(
            "attitude-sim profile={} seed={} role={}",
            s.profile.name(),
            s.seed,
            suite::role(s.seed)
        );
        if args.without != Without::NOTHING {
            title += &format!(" without={}", args.without.list());
        }
        if let Err(e) = write_gz(&path, &rec, &title) {
            eprintln!("attitude-sim: {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("{} {} samples", path.display(), rec.rows.len());
    }
    ExitCode::SUCCESS
}
