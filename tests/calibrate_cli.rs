//! The `calibrate` example as a user runs it: a known hard- and soft-iron distortion of the
//! shipped BROAD cut is recovered; a recording at rest and one turned about a single axis are
//! refused with their reason (exit 1); a six-pose recording gives an `accel` line; an unreadable
//! or malformed file exits 1 with a message, a usage error 2.
//!
//! Uses the example binary that `cargo test` builds next to the test binaries
//! (`target/<profile>/examples/calibrate`); run the whole `cargo test` so that it exists.

mod common;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use attitude_eval::sample::Sample;
use attitude_eval::trial;

const SAMPLE: &str = "examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";

type M3 = [[f64; 3]; 3];

fn run(args: &[&str]) -> Output {
    Command::new(common::example_binary("calibrate"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("calibrate_cli_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes samples in the trial format (what the loader reads back), at `rate_hz`.
fn write_trial(path: &Path, rate_hz: f64, samples: &[Sample]) {
    let mut text = format!(
        "# test recording\n# sampling_rate_hz={rate_hz}\n{}\n",
        attitude_eval::sample::COLUMNS.join(",")
    );
    for s in samples {
        let v: Vec<String> = s
            .gyro_rad_s
            .iter()
            .chain(&s.acc_m_s2)
            .chain(&s.mag_ut)
            .map(|x| format!("{x}"))
            .collect();
        let opt = match s.opt {
            Some(q) => q.map(|x| format!("{x}")).join(","),
            None => ",,,".to_string(),
        };
        writeln!(text, "{},{opt},{}", v.join(","), u8::from(s.movement)).unwrap();
    }
    std::fs::write(path, text).unwrap();
}

/// (b, M, coverage %) from the `mag …` line of a successful run.
fn mag_fit(args: &[&str]) -> ([f64; 3], M3, f64) {
    let out = run(args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout
        .lines()
        .find(|l| l.starts_with("mag "))
        .expect("a mag line");
    let field = |key: &str| -> Vec<f64> {
        let v = line
            .split(' ')
            .find_map(|f| f.strip_prefix(key))
            .unwrap_or_else(|| panic!("{key} in {line}"));
        v.split(',').map(|x| x.parse().unwrap()).collect()
    };
    let (b, m, residual, coverage) = (
        field("offset_ut="),
        field("matrix="),
        field("residual_pct="),
        field("coverage_pct="),
    );
    assert_eq!((b.len(), m.len()), (3, 9), "{line}");
    assert!(residual[0] > 0.0 && residual[0] < 5.0, "{line}");
    (
        [b[0], b[1], b[2]],
        [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]],
        coverage[0],
    )
}

fn mul(a: &M3, b: &M3) -> M3 {
    let mut p = [[0.0; 3]; 3];
    for (i, row) in p.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    p
}

fn mul_vec(a: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

fn transpose(a: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
}

fn inverse(m: &M3) -> M3 {
    let c = |i: usize, j: usize| {
        m[(i + 1) % 3][(j + 1) % 3] * m[(i + 2) % 3][(j + 2) % 3]
            - m[(i + 1) % 3][(j + 2) % 3] * m[(i + 2) % 3][(j + 1) % 3]
    };
    let det: f64 = (0..3).map(|j| m[0][j] * c(0, j)).sum();
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| c(j, i) / det))
}

/// The largest element of P/c − I, c the mean of P's diagonal: how far P is from a multiple
/// of the identity.
fn off_identity(p: &M3) -> f64 {
    let c = (p[0][0] + p[1][1] + p[2][2]) / 3.0;
    let mut worst = 0.0f64;
    for (i, row) in p.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            worst = worst.max((v / c - f64::from(u8::from(i == j))).abs());
        }
    }
    worst
}

/// The rotation of unit quaternion `q` (scalar first, normalised here).
fn rotation(q: [f64; 4]) -> M3 {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|v| v / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn a_known_distortion_of_the_sample_is_recovered() {
    let original = trial::load(Path::new(SAMPLE)).unwrap();
    // The sensor's own field is not perfectly round: its own fit (b0, M0) is the truth the
    // distorted recording is measured against, M·A = c·M0 and b = A·b0 + b_applied.
    let (b0, m0, coverage0) = mag_fit(&[SAMPLE]);
    assert!(
        dist(b0, [0.0; 3]) < 2.0 && off_identity(&m0) < 0.02,
        "{b0:?} {m0:?}"
    );
    let dir = temp_dir("distorted");
    // A = R·diag(0.8, 1.25, e)·Rᵀ along three unrelated axes (0.8 and 1.25 the extremes asked for), |b| = 50 µT.
    let cases = [
        ([0.9, 0.2, -0.3, 0.25], 1.0, [30.0, -40.0, 0.0]),
        ([0.3, -0.7, 0.5, 0.4], 0.9, [-10.0, 20.0, 44.72136]),
        ([0.5, 0.5, 0.5, -0.5], 1.1, [0.0, -48.0, -14.0]),
    ];
    for (i, (q, e3, b)) in cases.into_iter().enumerate() {
        let r = rotation(q);
        let d = [[0.8, 0.0, 0.0], [0.0, 1.25, 0.0], [0.0, 0.0, e3]];
        let a = mul(&mul(&r, &d), &transpose(&r));
        assert!((dist(b, [0.0; 3]) - 50.0).abs() < 1e-3);
        let distorted: Vec<Sample> = original
            .samples
            .iter()
            .map(|s| {
                let am = mul_vec(&a, s.mag_ut);
                Sample {
                    mag_ut: [0, 1, 2].map(|k| am[k] + b[k]),
                    ..*s
                }
            })
            .collect();
        let path = dir.join(format!("distorted_{i}.csv"));
        write_trial(&path, original.rate_hz, &distorted);
        let (bf, mf, coverage) = mag_fit(&[path.to_str().unwrap()]);
        let ab0 = mul_vec(&a, b0);
        let expect = [0, 1, 2].map(|k| ab0[k] + b[k]);
        let ma = mul(&mf, &a);
        let (e_b, e_own, e_ma, e_ma_own) = (
            dist(bf, b),
            dist(bf, expect),
            off_identity(&ma),
            off_identity(&mul(&ma, &inverse(&m0))),
        );
        let what = format!(
            "case {i}: offset {bf:?} (applied {b:?}, with the own offset {expect:?}), M·A {ma:?}"
        );
        // The acceptance criterion: the applied offset within 1 µT (measured: 0.24–0.69 µT).
        assert!(e_b < 1.0, "{what}");
        // Against the truth with the sensor's own offset seen through A; b0 comes from the same
        // 34 s of rotation and is itself uncertain by a few tenths of a µT (0.13–0.97 µT).
        assert!(e_own < 1.5, "{what}");
        // 41 % of the sphere and a field noisy to 2 % pin M to about 1.5 % here (0.5–1.6 %
        // against M0; 0.5–1.5 % on the full trials, docs/calibration.md); 1 % holds on the
        // full trials for most distortions, not on this cut.
        assert!(e_ma_own < 0.02, "{what}");
        assert!(e_ma < 0.025, "{what}");
        // Counted on the calibrated directions, the coverage is the recording's, not A's (to
        // the few sections that the readings kept, which depend on distances in A's space).
        assert!(
            (coverage - coverage0).abs() <= 5.0,
            "case {i}: {coverage} vs {coverage0}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn assert_refused(args: &[&str], needle: &str, code: i32) -> Output {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert!(
        stderr.contains(needle),
        "{args:?}: stderr lacks `{needle}`: {stderr}"
    );
    assert!(!String::from_utf8_lossy(&out.stdout).contains("mag "));
    out
}

#[test]
fn a_recording_at_rest_is_refused_by_name() {
    // The shipped cut starts with about 26 s at rest.
    assert_refused(&["--seconds", "20", SAMPLE], "mag: at_rest", 1);
    assert_refused(
        &["--start", "2", "--seconds", "20", SAMPLE],
        "mag: at_rest",
        1,
    );
    // From 25 s on, the same rotation as the whole cut: the same fit, to the few readings
    // that the rest left in the buffer.
    let (b_all, _, _) = mag_fit(&[SAMPLE]);
    let (b_late, _, _) = mag_fit(&["--start", "25", SAMPLE]);
    assert!(dist(b_all, b_late) < 0.5, "{b_all:?} {b_late:?}");
    assert_refused(&["--start", "61", SAMPLE], "no samples from 61 s on", 1);
}

/// `seconds` at `rate_hz` of a 50 µT field, inclined 60°, turning about the sensor's z axis
/// only (a vehicle yawed on the ground), offset by (12, −7, 20) µT.
fn one_axis_rotation(rate_hz: f64, seconds: f64) -> Vec<Sample> {
    let (h, v) = (
        50.0 * 60f64.to_radians().cos(),
        -50.0 * 60f64.to_radians().sin(),
    );
    let rate_rad_s = 0.8;
    (0..(rate_hz * seconds) as usize)
        .map(|i| {
            let yaw = rate_rad_s * i as f64 / rate_hz;
            // A little deterministic noise, as a real sensor has.
            let noise = 0.05 * ((i * 7919 % 101) as f64 / 50.0 - 1.0);
            Sample {
                gyro_rad_s: [0.0, 0.0, rate_rad_s],
                acc_m_s2: [0.0, 0.0, 9.81],
                mag_ut: [
                    12.0 + h * yaw.cos() + noise,
                    -7.0 - h * yaw.sin() - noise,
                    20.0 + v + noise,
                ],
                opt: None,
                movement: true,
            }
        })
        .collect()
}

#[test]
fn a_rotation_about_one_axis_is_refused_by_name() {
    let dir = temp_dir("one_axis");
    let path = dir.join("yaw_only.csv");
    write_trial(&path, 100.0, &one_axis_rotation(100.0, 30.0));
    let out = assert_refused(&[path.to_str().unwrap()], "mag: too_little_rotation", 1);
    // One ring of sections: well below the 40 % a fit needs (15 % here).
    let stderr = String::from_utf8_lossy(&out.stderr);
    let pct: f64 = stderr
        .split("too_little_rotation: ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no coverage in {stderr}"));
    assert!(pct > 5.0 && pct < 20.0, "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn six_still_poses_give_an_accel_line() {
    // 3 s still in each pose, an accelerometer with offset (0.3, −0.2, 0.1) m/s² and scale
    // (1.02, 0.98, 1.01); the field turns with the poses, six readings: no mag fit.
    let (offset, scale, g) = ([0.3, -0.2, 0.1], [1.02, 0.98, 1.01], 9.80665);
    let rate_hz = 100.0;
    let mut samples = Vec::new();
    for (axis, sign) in [
        (0, 1.0),
        (0, -1.0),
        (1, 1.0),
        (1, -1.0),
        (2, 1.0),
        (2, -1.0),
    ] {
        let mut up = [0.0; 3];
        up[axis] = sign * g;
        let mut mag = [0.0, 0.0, 0.0];
        mag[(axis + 1) % 3] = sign * 40.0;
        for _ in 0..300 {
            samples.push(Sample {
                gyro_rad_s: [0.0; 3],
                acc_m_s2: [0, 1, 2].map(|k| scale[k] * up[k] + offset[k]),
                mag_ut: mag,
                opt: None,
                movement: false,
            });
        }
    }
    let dir = temp_dir("six_poses");
    let path = dir.join("six_poses.csv");
    write_trial(&path, rate_hz, &samples);
    let out = assert_refused(&[path.to_str().unwrap()], "mag: at_rest", 1);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find(|l| l.starts_with("accel "))
        .unwrap_or_else(|| panic!("no accel line: {stdout}"));
    let field = |key: &str| -> Vec<f64> {
        let v = line.split(' ').find_map(|f| f.strip_prefix(key)).unwrap();
        v.split(',').map(|x| x.parse().unwrap()).collect()
    };
    let (o, s, r) = (
        field("offset_m_s2="),
        field("matrix="),
        field("residual_m_s2="),
    );
    for k in 0..3 {
        assert!((o[k] - offset[k]).abs() < 1e-3, "{line}");
        assert!((s[4 * k] - 1.0 / scale[k]).abs() < 1e-4, "{line}");
    }
    assert!(r[0] < 1e-3, "{line}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_files_and_usage_fail_cleanly() {
    // Usage errors: 2.
    assert_refused(&[], "no recording", 2);
    assert_refused(&["--seconds", "x", SAMPLE], "--seconds", 2);
    assert_refused(&["--seconds", "-3", SAMPLE], "--seconds", 2);
    assert_refused(&["--seconds"], "needs a value", 2);
    assert_refused(&["--start", "-1", SAMPLE], "--start", 2);
    assert_refused(&["--bogus", SAMPLE], "unknown option", 2);
    assert_refused(&[SAMPLE, SAMPLE], "one recording", 2);
    // Unreadable or malformed: 1, the file (and line) named.
    assert_refused(&["/nonexistent/x.csv.gz"], "/nonexistent/x.csv.gz", 1);
    let dir = temp_dir("bad");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "gyr_x,gyr_y\n1,2\n").unwrap();
    assert_refused(&[bad.to_str().unwrap()], "column line", 1);
    let cell = dir.join("cell.csv");
    let mut text = format!("{}\n", attitude_eval::sample::COLUMNS.join(","));
    text.push_str("0,0,0,0,0,9.81,20,0,-40,,,,,0\n0,0,0,0,zero,9.81,20,0,-40,,,,,0\n");
    std::fs::write(&cell, text).unwrap();
    assert_refused(&[cell.to_str().unwrap()], "cell.csv:3: acc_y", 1);
    let gz = dir.join("bad.csv.gz");
    std::fs::write(&gz, [0x1f, 0x8b, 0x08, 0x00, 0xde, 0xad]).unwrap();
    assert_refused(&[gz.to_str().unwrap()], "bad.csv.gz", 1);
    std::fs::remove_dir_all(&dir).ok();
    // Help is not an error.
    let out = run(&["--help"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("usage: calibrate"));
}
