//! The host side of the firmware's filter run (`firmware/src/bin/broad.rs`): the same BROAD
//! slice (`attitude_eval::slice`), the same run and metric (`attitude_eval::slice_run`), in f32
//! on the host. Prints the RMSE; with
//! `ATTITUDE_BROAD_TARGET_LOG=<transcript of the target run>` (as firmware/run.sh sets it) it
//! also requires the target's figures to match within 0.01°.

use attitude_eval::metric::Rmse;
use attitude_eval::slice::{self, FIRST_SAMPLE, SAMPLES};
use attitude_eval::{slice_run, trial};
/// Host and target must agree this closely (degrees).
const TOLERANCE_DEG: f64 = 0.01;

fn host_rmse() -> Rmse {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(slice::TRIAL_FILE);
    let trial = trial::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let samples = &trial.samples[FIRST_SAMPLE..FIRST_SAMPLE + SAMPLES];
    let packed = samples.iter().map(|s| {
        // Through the packed form, as the target receives it.
        attitude_eval::sample::Sample::from_bytes(&s.to_f32().to_bytes())
    });
    slice_run::rmse(packed, slice::dt_s(trial.rate_hz)).expect("the slice has movement")
}

/// `(total, heading, inclination)` from the target's `broad slice rmse_deg …` line.
fn target_rmse(log: &str) -> [f64; 3] {
    let line = log
        .lines()
        .find(|l| l.starts_with("broad slice rmse_deg"))
        .unwrap_or_else(|| panic!("no `broad slice rmse_deg` line in the target log:\n{log}"));
    let value = |key: &str| -> f64 {
        let mut words = line.split_whitespace();
        words.find(|w| *w == key);
        let word = words
            .next()
            .unwrap_or_else(|| panic!("no {key} in `{line}`"));
        word.parse()
            .unwrap_or_else(|e| panic!("{key} `{word}`: {e}"))
    };
    [value("total"), value("heading"), value("inclination")]
}

#[test]
fn firmware_filter_run_matches_the_host() {
    let host = host_rmse();
    println!(
        "host f32 broad slice rmse_deg total {} heading {} inclination {}",
        host.total_deg, host.heading_deg, host.inclination_deg
    );
    // A run that went wrong scores tens of degrees; this slice scores a few.
    assert!(
        host.total_deg.is_finite() && host.total_deg < 10.0,
        "{host:?}"
    );
    let Ok(path) = std::env::var("ATTITUDE_BROAD_TARGET_LOG") else {
        println!("ATTITUDE_BROAD_TARGET_LOG not set: host side only (firmware/run.sh sets it)");
        return;
    };
    let log = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let target = target_rmse(&log);
    let host = [host.total_deg, host.heading_deg, host.inclination_deg];
    for (name, (t, h)) in ["total", "heading", "inclination"]
        .iter()
        .zip(target.iter().zip(host))
    {
        println!(
            "{name}: target {t} deg, host {h} deg, difference {:e} deg",
            (t - h).abs()
        );
        assert!(
            (t - h).abs() <= TOLERANCE_DEG,
            "{name}: target {t} vs host {h}"
        );
    }
    println!("target and host RMSE agree within {TOLERANCE_DEG} deg");
}
