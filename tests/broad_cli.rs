//! The `broad` example as a user runs it: output format, the files it writes, and that every
//! wrong input ends with a message on stderr and a non-zero status, never a panic.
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

fn assert_clean_failure(args: &[&str], needle: &str) {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} succeeded");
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
    assert_clean_failure(&["/nonexistent/x.csv.gz"], "/nonexistent/x.csv.gz");
    assert_clean_failure(&[], "no trial file");
    assert_clean_failure(&["--filter", "kalman", SAMPLE], "unknown filter");
    assert_clean_failure(&["--param", "beta", SAMPLE], "KEY=VALUE");
    assert_clean_failure(&["--filter", "mahony", "--param", "kp=-1", SAMPLE], "kp");
    assert_clean_failure(
        &["--filter", "madgwick", "--param", "kp=1", SAMPLE],
        "no parameter",
    );
    assert_clean_failure(&["--bogus", SAMPLE], "unknown option");
    let dir = temp_dir("bad");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "gyr_x,gyr_y\n1,2\n").unwrap();
    assert_clean_failure(&[bad.to_str().unwrap()], "column line");
    let gz = dir.join("bad.csv.gz");
    std::fs::write(&gz, [0x1f, 0x8b, 0x08, 0x00, 0xde, 0xad]).unwrap();
    assert_clean_failure(&[gz.to_str().unwrap()], "bad.csv.gz");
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
