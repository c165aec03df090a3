//! The crate against an independent oracle: scipy's Rotation (textbook = 'ZXY', Z-Y-X = 'ZYX')
//! and numpy's evaluation of ANO's formulas, on tests/data/reference_vectors.csv.
//!
//! `cargo test --test reference_vectors -- --nocapture` prints the worst errors per order,
//! precision and region.

mod common;

use attitude::{Quaternion, Real};
use common::{angle_diff, reference_vectors, rotation_error, Reference, Worst};

const LEVEL_LIMIT_RAD: f64 = 85.0 * std::f64::consts::PI / 180.0;

struct Bounds {
    pitch: f64,
    roll_yaw: f64,
    rebuilt: f64,
}

const F32: Bounds = Bounds {
    pitch: 2e-6,
    roll_yaw: 3e-6,
    rebuilt: 3e-6,
};
const F64: Bounds = Bounds {
    pitch: 1e-9,
    roll_yaw: 1e-9,
    rebuilt: 1e-9,
};

#[derive(Default)]
struct Report {
    pitch: Worst,
    pitch_near_lock: Worst,
    roll_yaw_level: Worst,
    rebuilt: Worst,
}

impl Report {
    fn print(&self, name: &str) {
        println!(
            "{name:<14} pitch {:.2e} (|pitch|>85°: {:.2e})  roll/yaw |pitch|≤85° {:.2e}  rebuilt {:.2e}",
            self.pitch.err, self.pitch_near_lock.err, self.roll_yaw_level.err, self.rebuilt.err
        );
    }

    fn check(&self, name: &str, b: &Bounds) {
        assert!(self.pitch.err <= b.pitch, "{name} pitch {:?}", self.pitch);
        assert!(
            self.roll_yaw_level.err <= b.roll_yaw,
            "{name} roll/yaw {:?}",
            self.roll_yaw_level
        );
        assert!(
            self.rebuilt.err <= b.rebuilt,
            "{name} rebuilt {:?}",
            self.rebuilt
        );
    }
}

/// One Tait–Bryan order: angles as [first, pitch, third] against the reference, plus the
/// rotation rebuilt from the computed angles.
fn measure<F: Real>(
    rows: &[Reference],
    got: impl Fn(&Quaternion<F>) -> ([F; 3], Quaternion<F>),
    want: impl Fn(&Reference) -> [f64; 3],
) -> Report {
    let mut r = Report::default();
    for row in rows {
        let q = Quaternion::new(
            F::from_f64(row.q[0] as f64),
            F::from_f64(row.q[1] as f64),
            F::from_f64(row.q[2] as f64),
            F::from_f64(row.q[3] as f64),
        );
        let (angles, rebuilt) = got(&q);
        let [a0, a1, a2] = angles.map(|a| a.to_f64());
        let [w0, w1, w2] = want(row);
        let at = || format!("{} {:?}", row.kind, row.q);
        let pitch_err = (a1 - w1).abs();
        r.pitch.add(pitch_err, at);
        if w1.abs() > LEVEL_LIMIT_RAD {
            r.pitch_near_lock.add(pitch_err, at);
        } else {
            r.roll_yaw_level.add(angle_diff(a0, w0), at);
            r.roll_yaw_level.add(angle_diff(a2, w2), at);
        }
        let unit = q.try_normalize().unwrap();
        r.rebuilt.add(rotation_error(&rebuilt, &unit), at);
    }
    r
}

fn textbook<F: Real>(rows: &[Reference]) -> Report {
    measure::<F>(
        rows,
        |q| {
            let e = q.to_textbook_euler();
            (
                [e.heading_rad, e.pitch_rad, e.roll_rad],
                e.to_quaternion().into_inner(),
            )
        },
        |r| r.textbook,
    )
}

fn zyx<F: Real>(rows: &[Reference]) -> Report {
    measure::<F>(
        rows,
        |q| {
            let e = q.to_zyx_euler();
            (
                [e.yaw_rad, e.pitch_rad, e.roll_rad],
                e.to_quaternion().into_inner(),
            )
        },
        |r| [r.zyx[2], r.zyx[1], r.zyx[0]],
    )
}

#[test]
fn textbook_order_meets_the_accuracy_bounds() {
    let rows = reference_vectors();
    let r32 = textbook::<f32>(&rows);
    let r64 = textbook::<f64>(&rows);
    r32.print("textbook f32");
    r64.print("textbook f64");
    r32.check("textbook f32", &F32);
    r64.check("textbook f64", &F64);
}

#[test]
fn zyx_order_meets_the_accuracy_bounds() {
    let rows = reference_vectors();
    let r32 = zyx::<f32>(&rows);
    let r64 = zyx::<f64>(&rows);
    r32.print("zyx f32");
    r64.print("zyx f64");
    r32.check("zyx f32", &F32);
    r64.check("zyx f64", &F64);
}

/// ANO's formulas: against numpy's f64 evaluation of the same formulas on the same input.
/// Its pitch is asin of a rounded value, so the bound holds away from ±90° only.
#[test]
fn ano_order_matches_numpy_evaluation_of_its_formulas() {
    fn run<F: Real>(rows: &[Reference], bound: f64) -> (Worst, Worst) {
        let mut level = Worst::default();
        let mut near_lock_pitch = Worst::default();
        for row in rows {
            let q = Quaternion::<F>::new(
                F::from_f64(row.q[0] as f64),
                F::from_f64(row.q[1] as f64),
                F::from_f64(row.q[2] as f64),
                F::from_f64(row.q[3] as f64),
            );
            let e = q.to_ano_euler();
            let got = [e.roll_rad, e.pitch_rad, e.yaw_rad].map(|a| a.to_f64());
            let at = || format!("{} {:?}", row.kind, row.q);
            if row.ano[1].abs() <= LEVEL_LIMIT_RAD {
                for (g, w) in got.iter().zip(row.ano) {
                    level.add(angle_diff(*g, w), at);
                }
            } else {
                near_lock_pitch.add((got[1] - row.ano[1]).abs(), at);
            }
        }
        assert!(level.err <= bound, "ANO {level:?}");
        (level, near_lock_pitch)
    }
    let rows = reference_vectors();
    let (l32, n32) = run::<f32>(&rows, 3e-6);
    let (l64, n64) = run::<f64>(&rows, 1e-9);
    println!(
        "ano f32        |pitch|≤85°: {:.2e}  pitch beyond 85°: {:.2e}",
        l32.err, n32.err
    );
    println!(
        "ano f64        |pitch|≤85°: {:.2e}  pitch beyond 85°: {:.2e}",
        l64.err, n64.err
    );
}

#[test]
fn reference_file_covers_the_hard_cases() {
    let rows = reference_vectors();
    let count = |k: &str| rows.iter().filter(|r| r.kind == k).count();
    assert!(count("lock_textbook") >= 100 && count("lock_zyx") >= 100);
    assert!(count("scaled") >= 20 && count("axis") >= 30);
    let exact_lock = rows
        .iter()
        .filter(|r| (r.zyx[1].abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-7)
        .count();
    assert!(
        exact_lock >= 10,
        "{exact_lock} rows within 1e-7 rad of ±90°"
    );
}
