//! The `broad` example as a user runs it: output format, the files it writes, and that every
//! wrong input ends with a message on stderr and a non-zero status, never a panic: 2 for a
//! usage error, 1 for bad data (a skipped file, too many rejected samples). Bad samples (NaN
//! or infinite sensor values) are counted, not fatal.
//!
//! Uses the example binary that `cargo test` builds next to the test binaries
//! (`target/<profile>/examples/broad`); run the whole `cargo test` so that it exists.

mod common;

use std::path::PathBuf;
use std::process::{Command, Output};

const SAMPLE: &str = "examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";

fn binary() -> PathBuf {
    common::example_binary("broad")
}

fn run(args: &[&str]) -> Output {
    Command::new(binary())
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn assert_clean_failure(args: &[&str], needle: &str, code: i32) {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert!(
        stderr.contains(needle),
        "{args:?}: stderr lacks `{needle}`: {stderr}"
    );
    assert!(out.stdout.is_empty() || !String::from_utf8_lossy(&out.stdout).contains("mean"));
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("broad_cli_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn wrong_inputs_fail_cleanly() {
    // Usage errors: 2.
    assert_clean_failure(&[], "no trial file", 2);
    assert_clean_failure(&["--filter", "kalman", SAMPLE], "unknown filter", 2);
    assert_clean_failure(&["--param", "beta", SAMPLE], "KEY=VALUE", 2);
    assert_clean_failure(&["--filter", "mahony", "--param", "kp=-1", SAMPLE], "kp", 2);
    assert_clean_failure(
        &["--filter", "madgwick", "--param", "kp=1", SAMPLE],
        "no parameter",
        2,
    );
    assert_clean_failure(&["--bogus", SAMPLE], "unknown option", 2);
    // Bad data: 1.
    assert_clean_failure(&["/nonexistent/x.csv.gz"], "/nonexistent/x.csv.gz", 1);
    let dir = temp_dir("bad");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "gyr_x,gyr_y\n1,2\n").unwrap();
    assert_clean_failure(&[bad.to_str().unwrap()], "column line", 1);
    let gz = dir.join("bad.csv.gz");
    std::fs::write(&gz, [0x1f, 0x8b, 0x08, 0x00, 0xde, 0xad]).unwrap();
    assert_clean_failure(&[gz.to_str().unwrap()], "bad.csv.gz", 1);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn scores_the_sample_and_writes_quaternions_and_plot() {
    let dir = temp_dir("ok");
    let qdir = dir.join("q");
    let svg = dir.join("plot.svg");
    let out = run(&[
        "--write-quaternions",
        qdir.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        SAMPLE,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    let name = "07_undisturbed_fast_rotation_B_first60s";
    for (line, first) in lines.iter().zip([name, "mean"]) {
        let f: Vec<&str> = line.split(' ').collect();
        assert_eq!(f.len(), 5, "{line}");
        assert_eq!(f[0], first);
        assert_eq!(f[1], "decoupled");
        for (cell, key) in f[2..].iter().zip(["total=", "heading=", "inclination="]) {
            let v: f64 = cell.strip_prefix(key).expect(key).parse().unwrap();
            assert!(v.is_finite() && v > 0.0 && v < 10.0, "{line}");
        }
    }
    // One unit quaternion per sample.
    let q = std::fs::read_to_string(qdir.join(format!("{name}.csv"))).unwrap();
    assert_eq!(q.lines().count(), 17_143);
    for line in q.lines().step_by(997) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v.len(), 4);
        let n2: f64 = v.iter().map(|x| x * x).sum();
        assert!((n2 - 1.0).abs() < 1e-6, "{line}");
    }
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.trim_end().ends_with("</svg>"));
    assert!(plot.matches("<polyline").count() >= 9);
    std::fs::remove_dir_all(&dir).ok();
}

const HEADER: &str =
    "gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,opt_w,opt_x,opt_y,opt_z,movement";

/// A still, flat sensor facing north for 6 s at 100 Hz, every row scored; `row(i)` may
/// replace a row's sensor cells.
fn synthetic(row: impl Fn(usize) -> Option<String>) -> String {
    let mut text = format!("# synthetic; sampling_rate_hz=100\n{HEADER}\n");
    for i in 0..600 {
        let sensors = row(i).unwrap_or_else(|| "0,0,0,0,0,9.81,0,20,-40".to_string());
        text.push_str(&format!("{sensors},1,0,0,0,1\n"));
    }
    text
}

fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

fn gzip(text: &str) -> Vec<u8> {
    use std::io::Write;
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    enc.write_all(text.as_bytes()).unwrap();
    enc.finish().unwrap()
}

fn stdout_of(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn stderr_of(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn nan_and_inf_sensor_values_are_bad_samples_answered_by_the_filter() {
    let dir = temp_dir("nan");
    // 5 NaN gyro rows (rejected), 5 rows with an infinite accelerometer (gyro still
    // integrated), 3 with a NaN magnetometer: 13 non-finite rows, 5 rejected.
    let text = synthetic(|i| match i {
        100..=104 => Some("NaN,0,0,0,0,9.81,0,20,-40".into()),
        200..=204 => Some("0,0,0,inf,0,9.81,0,20,-40".into()),
        300..=302 => Some("0,0,0,0,0,9.81,-inf,20,NaN".into()),
        _ => None,
    });
    let path = write(&dir, "nan_rows.csv", &text);
    for filter in ["decoupled", "mahony", "madgwick"] {
        let out = run(&["--filter", filter, "--stats", &path]);
        let stdout = stdout_of(&out);
        assert_eq!(out.status.code(), Some(0), "{filter}: {}", stderr_of(&out));
        assert!(
            stdout.starts_with(&format!("nan_rows {filter} total=")),
            "{stdout}"
        );
        assert!(
            stdout.contains(&format!(
                "samples nan_rows {filter} count=600 non_finite=13 rejected=5\n"
            )),
            "{filter}: {stdout}"
        );
        assert!(stdout.contains("rejected=5 saturated=0"), "{stdout}");
        assert!(
            stdout.contains(&format!("mean {filter} total=")),
            "{stdout}"
        );
        // Still at the reference: the bad samples did not throw the estimate off.
        let total: f64 = stdout
            .split_whitespace()
            .find_map(|w| w.strip_prefix("total="))
            .unwrap()
            .parse()
            .unwrap();
        assert!(total < 0.5, "{filter}: {stdout}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_bad_file_is_skipped_and_the_good_ones_still_scored() {
    let dir = temp_dir("skip");
    let good = write(&dir, "good.csv", &synthetic(|_| None));
    let columns = write(
        &dir,
        "columns.csv",
        &synthetic(|i| (i == 7).then(|| "0,0,0,0,0,9.81,0,20".to_string())),
    );
    let word = write(
        &dir,
        "word.csv",
        &synthetic(|i| (i == 9).then(|| "0,0,zero,0,0,9.81,0,20,-40".to_string())),
    );
    let full = gzip(&synthetic(|_| None));
    let truncated = dir.join("truncated.csv.gz");
    std::fs::write(&truncated, &full[..full.len() / 2]).unwrap();
    let truncated = truncated.to_str().unwrap().to_string();
    let out = run(&[&columns, &good, &word, &truncated]);
    let (stdout, stderr) = (stdout_of(&out), stderr_of(&out));
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    // The good file and the mean over it alone.
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    assert!(lines[0].starts_with("good decoupled total="), "{stdout}");
    let mean = lines[1].strip_prefix("mean").unwrap();
    assert_eq!(mean, lines[0].strip_prefix("good").unwrap());
    // Each bad file named, with its line where there is one.
    assert!(stderr.contains("columns.csv:10:"), "{stderr}"); // 2 header lines + row 7
    assert!(
        stderr.contains("word.csv:12:") && stderr.contains("not a number"),
        "{stderr}"
    );
    assert!(stderr.contains("truncated.csv.gz"), "{stderr}");
    assert_eq!(stderr.matches("(file skipped)").count(), 3, "{stderr}");
    assert!(stderr.contains("3 of 4 files skipped"), "{stderr}");
    // Nothing good at all: no mean, still 1.
    let out = run(&[&columns, &truncated]);
    assert_eq!(out.status.code(), Some(1));
    assert!(!stdout_of(&out).contains("mean"));
    assert!(stderr_of(&out).contains("no file could be scored"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_zero_accelerometer_at_the_start_is_named() {
    let dir = temp_dir("zero");
    let path = write(
        &dir,
        "zero_start.csv",
        &synthetic(|i| (i == 0).then(|| "0,0,0,0,0,0,0,20,-40".to_string())),
    );
    let out = run(&[&path]);
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot start from the first sample"),
        "{stderr}"
    );
    assert!(stderr.contains("accelerometer sample is zero"), "{stderr}");
    assert!(!stderr.contains("quaternion"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rejecting_more_than_a_tenth_of_a_file_warns_and_fails() {
    let out = run(&["--param", "max_dt_s=1e-9", SAMPLE]);
    let (stdout, stderr) = (stdout_of(&out), stderr_of(&out));
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("warning"), "{stderr}");
    assert!(
        stderr.contains("rejected 17143 of 17143 samples"),
        "{stderr}"
    );
    assert!(stdout.contains("rejected=17143"), "{stdout}");
    // 60 of 600 rejected (10 %) is no warning; 61 of 600 is.
    let dir = temp_dir("tenth");
    for (bad, code) in [(60usize, 0), (61, 1)] {
        let path = write(
            &dir,
            "some_nan.csv",
            &synthetic(|i| (i >= 300 && i < 300 + bad).then(|| "NaN,0,0,0,0,9.81,0,20,-40".into())),
        );
        let out = run(&[&path]);
        assert_eq!(out.status.code(), Some(code), "{bad}: {}", stderr_of(&out));
        assert_eq!(stderr_of(&out).contains("warning"), code == 1, "{bad}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
