//! The shipped BROAD cut, rewritten into NED/FRD and NWU/FLU and into mounted sensors, gives
//! the recommended filter's run of the original, relabelled: the same BROAD RMSE within 0.01°
//! and every quaternion within 0.02°. Once through `attitude_eval`'s run (what the `broad`
//! example calls) and once through the example itself, with `--frame` and `--mounting`.
//!
//! The rewrite is written out here with explicit matrices, independent of the crate's
//! relabelling and mounting code (the same one as `tools/broad_relabel.py`): a wrong sign or
//! axis in either side shows as a different run. The loader and the metric are
//! `attitude_eval`'s, the ones every BROAD figure of the repository comes from.
//!
//! The command-line test uses the example binary that `cargo test` builds next to the test
//! binaries; run the whole `cargo test`, or `cargo build --example broad` first, so that it
//! exists.

mod common;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use attitude::frames::BoardRotation;
use attitude::Libm;
use attitude_eval::filters::{FilterSpec, RECOMMENDED};
use attitude_eval::frame::Frame;
use attitude_eval::metric::errors_rad;
use attitude_eval::run::{run_framed, Run};
use attitude_eval::trial::{self, Trial};

const TRIAL: &str = "examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";
/// The tolerances: RMSE (degrees, each of total, heading, inclination) and the
/// largest angle between a quaternion and the default run's (degrees).
const RMSE_TOL_DEG: f64 = 0.01;
const QUATERNION_TOL_DEG: f64 = 0.02;

type M3 = [[f64; 3]; 3];

fn mul(a: M3, b: M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

fn apply(m: M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

fn transpose(m: M3) -> M3 {
    [0, 1, 2].map(|i| [m[0][i], m[1][i], m[2][i]])
}

/// R = Rz(yaw)·Ry(pitch)·Rx(roll) from whole degrees; exact 0/±1 for multiples of 90°, so an
/// axis-aligned rewrite only moves and negates the file's values.
fn rotation(roll: u16, pitch: u16, yaw: u16) -> M3 {
    let cs = |d: u16| match d % 360 {
        0 => (1.0, 0.0),
        90 => (0.0, 1.0),
        180 => (-1.0, 0.0),
        270 => (0.0, -1.0),
        d => {
            let r = f64::from(d).to_radians();
            (r.cos(), r.sin())
        }
    };
    let ((cr, sr), (cp, sp), (cy, sy)) = (cs(roll), cs(pitch), cs(yaw));
    let rz = [[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]];
    let ry = [[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]];
    let rx = [[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]];
    mul(mul(rz, ry), rx)
}

/// S: ENU/RFU coordinates to the convention's, the same matrix for the navigation and the
/// body axes (NED/FRD: north = y_ENU, east = x_ENU, down = −z; NWU/FLU: north = y, west = −x).
fn relabel_matrix(frame: Frame) -> M3 {
    match frame {
        Frame::EnuRfu => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        Frame::NedFrd => [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
        Frame::NwuFlu => [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// A quaternion (scalar first) with both frames renamed by S: q0 kept, the vector part
/// turned like a vector (s ⊗ q ⊗ s⁻¹).
fn relabel_q(s: M3, q: [f64; 4]) -> [f64; 4] {
    let v = apply(s, [q[1], q[2], q[3]]);
    [q[0], v[0], v[1], v[2]]
}

/// The trial as a sensor mounted `mounting` on a body of convention `frame` would record it:
/// v_sensor = Rᵀ·S·v_RFU for every sensor vector; the reference (the body's attitude) is only
/// relabelled.
fn rewrite(t: &Trial, frame: Frame, mounting: BoardRotation) -> Trial {
    let s = relabel_matrix(frame);
    let (roll, pitch, yaw) = mounting.angles_deg();
    let to_sensor = mul(transpose(rotation(roll, pitch, yaw)), s);
    let mut out = t.clone();
    for smp in &mut out.samples {
        smp.gyro_rad_s = apply(to_sensor, smp.gyro_rad_s);
        smp.acc_m_s2 = apply(to_sensor, smp.acc_m_s2);
        smp.mag_ut = apply(to_sensor, smp.mag_ut);
        smp.opt = smp.opt.map(|q| relabel_q(s, q));
    }
    out
}

/// The largest angle, degrees, between `a[i]` (ENU/RFU) and `b[i]` (of `frame`) relabelled back.
fn worst_difference_deg(a: &[[f64; 4]], b: &[[f64; 4]], frame: Frame) -> f64 {
    assert_eq!(a.len(), b.len());
    let back = transpose(relabel_matrix(frame));
    a.iter()
        .zip(b)
        .map(|(p, q)| errors_rad(*p, relabel_q(back, *q)).expect("unit quaternions")[0])
        .fold(0.0, f64::max)
        .to_degrees()
}

fn shipped() -> Trial {
    trial::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(TRIAL)).expect("the cut loads")
}

fn spec() -> FilterSpec {
    FilterSpec {
        name: RECOMMENDED.into(),
        params: vec![],
    }
}

/// The `broad` example's default run (f32, libm) in `frame` with `mounting`.
fn run(t: &Trial, frame: Frame, mounting: BoardRotation) -> Run {
    run_framed::<f32, Libm>(&spec(), frame, mounting, t).expect("runs")
}

/// The (frame, mounting) pairs of the proof: each convention alone, each named mounting in at
/// least one convention, the non-axis-aligned yaw_45 in all three.
const CASES: [(Frame, &str); 12] = [
    (Frame::NedFrd, "none"),
    (Frame::NwuFlu, "none"),
    (Frame::EnuRfu, "yaw_90"),
    (Frame::NedFrd, "yaw_90"),
    (Frame::NedFrd, "roll_180"),
    (Frame::NedFrd, "roll_180_yaw_90"),
    (Frame::NwuFlu, "roll_180_yaw_90"),
    (Frame::NedFrd, "pitch_270"),
    (Frame::EnuRfu, "pitch_270"),
    (Frame::NedFrd, "yaw_45"),
    (Frame::NwuFlu, "yaw_45"),
    (Frame::EnuRfu, "yaw_45"),
];

#[test]
fn relabelled_and_mounted_trials_give_the_same_run() {
    let t = shipped();
    assert_eq!(t.samples.len(), 17_143);
    let default = run(&t, Frame::EnuRfu, BoardRotation::None);
    // Not a trivial pass: the filter works on this cut (measured 1.68°).
    assert!(
        default.rmse.total_deg > 0.5 && default.rmse.total_deg < 5.0,
        "{:?}",
        default.rmse
    );
    for (frame, name) in CASES {
        let mounting = BoardRotation::from_name(name).unwrap();
        let rewritten = rewrite(&t, frame, mounting);
        let r = run(&rewritten, frame, mounting);
        let worst = worst_difference_deg(&default.quaternions, &r.quaternions, frame);
        println!(
            "{} {name}: total {:.4}° heading {:.4}° inclination {:.4}° (default {:.4}° {:.4}° {:.4}°), \
             worst quaternion difference {worst:.2e}°",
            frame.name(),
            r.rmse.total_deg,
            r.rmse.heading_deg,
            r.rmse.inclination_deg,
            default.rmse.total_deg,
            default.rmse.heading_deg,
            default.rmse.inclination_deg,
        );
        let pairs = [
            (r.rmse.total_deg, default.rmse.total_deg),
            (r.rmse.heading_deg, default.rmse.heading_deg),
            (r.rmse.inclination_deg, default.rmse.inclination_deg),
        ];
        for (got, want) in pairs {
            assert!(
                (got - want).abs() < RMSE_TOL_DEG,
                "{} {name}: {:?} vs {:?}",
                frame.name(),
                r.rmse,
                default.rmse
            );
        }
        assert!(
            worst < QUATERNION_TOL_DEG,
            "{} {name}: {worst}°",
            frame.name()
        );
        // An axis-aligned rewrite only moves and negates values: the filter sees the same
        // f32 samples, so the run is the same bit for bit up to the relabelling.
        if mounting.is_axis_aligned() {
            assert_eq!(worst, 0.0, "{} {name}", frame.name());
        }
    }
}

#[test]
fn the_wrong_frame_or_mounting_is_not_the_same_run() {
    // The comparison above can fail: the same rewritten files read with the wrong option
    // score far worse.
    let t = shipped();
    let default = run(&t, Frame::EnuRfu, BoardRotation::None).rmse.total_deg;
    let ned = rewrite(&t, Frame::NedFrd, BoardRotation::None);
    let as_enu = run(&ned, Frame::EnuRfu, BoardRotation::None).rmse.total_deg;
    let mounted = rewrite(&t, Frame::NedFrd, BoardRotation::Yaw90);
    let unmounted = run(&mounted, Frame::NedFrd, BoardRotation::None)
        .rmse
        .total_deg;
    let wrong_way = run(&mounted, Frame::NedFrd, BoardRotation::Yaw270)
        .rmse
        .total_deg;
    for (what, rmse) in [
        ("NED/FRD read as ENU/RFU", as_enu),
        ("yaw_90 read as none", unmounted),
        ("yaw_90 read as yaw_270", wrong_way),
    ] {
        assert!(
            rmse > default + 20.0,
            "{what}: {rmse}° (default {default}°)"
        );
    }
}

/// The trial as the converter writes it (plain CSV; Rust's shortest round-trip `f64` text).
fn write_csv(t: &Trial, path: &Path) {
    let mut text = format!(
        "# {} rewritten for a test; sampling_rate_hz={}\n{}\n",
        t.name,
        t.rate_hz,
        attitude_eval::sample::COLUMNS.join(",")
    );
    for s in &t.samples {
        for v in s.gyro_rad_s.iter().chain(&s.acc_m_s2).chain(&s.mag_ut) {
            write!(text, "{v},").unwrap();
        }
        match s.opt {
            Some([w, x, y, z]) => write!(text, "{w},{x},{y},{z},").unwrap(),
            None => text.push_str(",,,,"),
        }
        text.push_str(if s.movement { "1\n" } else { "0\n" });
    }
    std::fs::write(path, text).unwrap();
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("frames_broad_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// What one run of the example gave: its first stdout line's three RMSE values, the
/// quaternions it wrote and its plot.
struct CliRun {
    rmse: [f64; 3],
    quaternions: Vec<[f64; 4]>,
    svg: String,
}

/// Runs the example with `options` on `file`, writing into `out_dir`.
fn cli(file: &Path, options: &[&str], out_dir: &Path) -> CliRun {
    let svg = out_dir.join("plot.svg");
    let out = Command::new(common::example_binary("broad"))
        .args(options)
        .arg("--write-quaternions")
        .arg(out_dir)
        .arg("--plot")
        .arg(&svg)
        .arg(file)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{options:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout.lines().next().expect("one line per file");
    let f: Vec<&str> = line.split(' ').collect();
    assert_eq!(f.len(), 5, "{line}");
    let mut rmse = [0.0; 3];
    for ((cell, key), slot) in f[2..]
        .iter()
        .zip(["total=", "heading=", "inclination="])
        .zip(&mut rmse)
    {
        *slot = cell.strip_prefix(key).expect(key).parse().unwrap();
    }
    let name = trial::trial_name(file);
    let text = std::fs::read_to_string(out_dir.join(format!("{name}.csv"))).unwrap();
    let quaternions = text
        .lines()
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    CliRun {
        rmse,
        quaternions,
        svg: std::fs::read_to_string(&svg).unwrap(),
    }
}

#[test]
fn the_command_line_reads_a_rewritten_file_with_frame_and_mounting() {
    let t = shipped();
    let dir = temp_dir("cli");
    let original = Path::new(env!("CARGO_MANIFEST_DIR")).join(TRIAL);
    let default = cli(&original, &[], &dir.join("default"));
    let want = default.rmse;
    assert!(want[0] > 0.5 && want[0] < 5.0, "{want:?}");
    for (frame, name) in [
        (Frame::NedFrd, "roll_180_yaw_90"),
        (Frame::NwuFlu, "yaw_45"),
    ] {
        let mounting = BoardRotation::from_name(name).unwrap();
        let file = dir.join(format!("{}_{name}.csv", frame.name()));
        write_csv(&rewrite(&t, frame, mounting), &file);
        let run = cli(
            &file,
            &["--frame", frame.name(), "--mounting", name],
            &dir.join(name),
        );
        let got = run.rmse;
        println!("{} {name}: {got:?} (default {want:?})", frame.name());
        for (g, w) in got.iter().zip(&want) {
            // Printed with two decimals, so a difference below the tolerance may show as one
            // step of the last digit.
            assert!(
                (g - w).abs() <= RMSE_TOL_DEG + 1e-9,
                "{} {name}: {got:?} vs {want:?}",
                frame.name()
            );
        }
        // The written quaternions are body relative to the file's navigation frame, and
        // written with 9 decimals (1e-9 is 1e-7 degrees).
        let worst = worst_difference_deg(&default.quaternions, &run.quaternions, frame);
        assert!(
            worst < QUATERNION_TOL_DEG,
            "{} {name}: {worst}°",
            frame.name()
        );
        // The plot shows textbook angles of the same attitudes relabelled to ENU/RFU: for an
        // axis-aligned mounting (the same run bit for bit) the same picture, title aside.
        if mounting.is_axis_aligned() {
            let title_free = run.svg.replace(&trial::trial_name(&file), &t.name);
            assert!(
                title_free == default.svg,
                "{} {name}: the plot differs",
                frame.name()
            );
        }
    }
    // A name outside PX4's list, or a frame not spelled as listed, is a usage error that lists
    // the valid ones.
    let usage_error_lists = |args: [&str; 2], valid: [&str; 2]| {
        let out = Command::new(common::example_binary("broad"))
            .args([args[0], args[1], TRIAL])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(
            stderr.contains(valid[0]) && stderr.contains(valid[1]),
            "{stderr}"
        );
    };
    usage_error_lists(["--mounting", "yaw_46"], ["roll_180_yaw_90", "pitch_270"]);
    usage_error_lists(["--frame", "ned"], ["ned-frd", "nwu-flu"]);
    std::fs::remove_dir_all(&dir).ok();
}
