//! Helpers shared by the integration tests: the scipy reference vectors and angle comparison.
#![allow(dead_code)]

use std::path::PathBuf;

use attitude::{Quaternion, Real};

/// The binary of example `name`: `cargo test` builds the examples next to the test binaries
/// (target/<profile>/examples). Run the whole `cargo test` so that it exists.
pub fn example_binary(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap();
    let path = profile_dir
        .join("examples")
        .join(format!("{name}{}", std::env::consts::EXE_SUFFIX));
    assert!(
        path.exists(),
        "{path:?} not built: run the whole `cargo test`"
    );
    path
}

/// One row of tests/data/reference_vectors.csv (angles in radians, f64 from the f32 quaternion).
#[derive(Clone, Debug)]
pub struct Reference {
    pub kind: String,
    pub q: [f32; 4],
    /// heading Ψ, pitch θ, roll γ
    pub textbook: [f64; 3],
    /// roll φ, pitch θ, yaw ψ
    pub zyx: [f64; 3],
    /// roll, pitch, yaw
    pub ano: [f64; 3],
}

pub fn reference_vectors() -> Vec<Reference> {
    let text = include_str!("../data/reference_vectors.csv");
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 14, "bad reference row {line}");
        let num = |i: usize| f[i].parse::<f64>().unwrap();
        let q32 = |i: usize| f[i].parse::<f32>().unwrap();
        rows.push(Reference {
            kind: f[0].to_string(),
            q: [q32(1), q32(2), q32(3), q32(4)],
            textbook: [num(5), num(6), num(7)],
            zyx: [num(8), num(9), num(10)],
            ano: [num(11), num(12), num(13)],
        });
    }
    assert!(rows.len() > 2000, "reference file truncated");
    rows
}

/// |a − b| for angles, taken modulo 2π (so π and −π are 0 apart).
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// The rotation angle between two quaternions, computed in f64.
pub fn rotation_error<F: Real>(a: &Quaternion<F>, b: &Quaternion<F>) -> f64 {
    let a = to_f64(a);
    let b = to_f64(b);
    a.angle_to(&b)
}

pub fn to_f64<F: Real>(q: &Quaternion<F>) -> Quaternion<f64> {
    Quaternion::new(q.q0.to_f64(), q.q1.to_f64(), q.q2.to_f64(), q.q3.to_f64())
}

pub fn to_f32(q: &Quaternion<f64>) -> Quaternion<f32> {
    Quaternion::new(q.q0 as f32, q.q1 as f32, q.q2 as f32, q.q3 as f32)
}

/// Tracks the worst error of a quantity and where it happened.
#[derive(Default, Debug)]
pub struct Worst {
    pub err: f64,
    pub at: String,
}

impl Worst {
    pub fn add(&mut self, err: f64, at: impl FnOnce() -> String) {
        assert!(!err.is_nan(), "NaN error at {}", at());
        if err > self.err {
            self.err = err;
            self.at = at();
        }
    }
}

pub mod strategies {
    use attitude::Quaternion;
    use proptest::prelude::*;

    /// A unit quaternion in f64, from a point in the 4-cube (rejected if too close to 0).
    pub fn unit_quaternion() -> impl Strategy<Value = Quaternion<f64>> {
        prop::array::uniform4(-1.0f64..1.0)
            .prop_filter("not near zero", |c| {
                c.iter().map(|x| x * x).sum::<f64>() > 0.01
            })
            .prop_map(|c| {
                Quaternion::from_array(c)
                    .try_normalize()
                    .unwrap()
                    .into_inner()
            })
    }

    /// Degrees in [−lim, lim] converted to radians.
    pub fn angle_deg(lim: f64) -> impl Strategy<Value = f64> {
        (-lim..=lim).prop_map(f64::to_radians)
    }
}

/// A small deterministic generator (SplitMix64), so the random inputs are the same every run.
pub struct SplitMix(pub u64);
impl SplitMix {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// A random finite f32 with a uniformly random exponent in [2^-60, 2^60] and sign.
    pub fn wide_f32(&mut self) -> f32 {
        let r = self.next();
        let mantissa = (r & 0x7f_ffff) as u32;
        let exp = 67 + ((r >> 23) % 121) as u32;
        let sign = ((r >> 40) & 1) as u32;
        f32::from_bits((sign << 31) | (exp << 23) | mantissa)
    }
    /// Uniform in [−1, 1) with 52 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}
