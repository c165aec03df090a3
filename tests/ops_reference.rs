//! The quaternion operations against scipy's Rotation (tests/data/ops_reference.csv, made
//! by tools/gen_ops_reference.py from f32 inputs): slerp (including extrapolation), log, the
//! shortest arc and the product, in f64 and in f32 with every backend.

use attitude::{Fast, Libm, Math, Micromath, Quaternion, UnitQuaternion, WithMath};

struct Row {
    kind: String,
    a: [f32; 4],
    b: [f32; 4],
    t: f32,
    u: [f32; 3],
    v: [f32; 3],
    r: [f64; 4],
}

fn rows() -> Vec<Row> {
    let text = include_str!("data/ops_reference.csv");
    let rows: Vec<Row> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 20, "bad row {line}");
            let x = |i: usize| f[i].parse::<f32>().unwrap();
            let r = |i: usize| f[i].parse::<f64>().unwrap();
            Row {
                kind: f[0].to_string(),
                a: [x(1), x(2), x(3), x(4)],
                b: [x(5), x(6), x(7), x(8)],
                t: x(9),
                u: [x(10), x(11), x(12)],
                v: [x(13), x(14), x(15)],
                r: [r(16), r(17), r(18), r(19)],
            }
        })
        .collect();
    assert!(rows.len() > 1000, "reference file truncated");
    rows
}

fn unit64(q: [f32; 4]) -> UnitQuaternion<f64> {
    Quaternion::from_array(q.map(f64::from))
        .try_normalize()
        .unwrap()
}

fn unit32(q: [f32; 4]) -> UnitQuaternion<f32> {
    Quaternion::from_array(q).try_normalize().unwrap()
}

/// The rotation angle between an f32 or f64 result and the f64 reference, in f64.
fn error_rad(q: [f64; 4], reference: [f64; 4]) -> f64 {
    let q = Quaternion::from_array(q).try_normalize().unwrap();
    q.angle_to(&Quaternion::from_array(reference).try_normalize().unwrap())
}

fn widen<const N: usize>(x: [f32; N]) -> [f64; N] {
    x.map(f64::from)
}

fn of_kind<'a>(rows: &'a [Row], kind: &'a str) -> impl Iterator<Item = &'a Row> + 'a {
    rows.iter().filter(move |r| r.kind == kind)
}

/// The worst f32 error of `op` with backend `M` over the rows of one kind.
fn worst_f32<M: Math<f32>>(rows: &[Row], kind: &str, op: impl Fn(&Row) -> f64) -> f64 {
    let worst = of_kind(rows, kind).map(&op).fold(0.0, f64::max);
    let backend = core::any::type_name::<M>();
    assert!(worst.is_finite(), "{kind}: NaN error with {backend}");
    eprintln!("{kind} with {backend}: worst error {worst:e}");
    worst
}

#[test]
fn slerp_matches_scipy_in_f64_including_extrapolation() {
    let rows = rows();
    let mut n = 0;
    for r in of_kind(&rows, "slerp") {
        let got = unit64(r.a).slerp(&unit64(r.b), f64::from(r.t));
        let err = error_rad(got.to_array(), r.r);
        assert!(
            err < 1e-12,
            "slerp {:?} {:?} t={}: {err:e} rad",
            r.a,
            r.b,
            r.t
        );
        n += 1;
    }
    assert!(n >= 300);
}

fn slerp_f32<M: Math<f32>>(r: &Row) -> f64 {
    let got = unit32(r.a).with_math::<M>().slerp(&unit32(r.b), r.t);
    error_rad(widen(got.to_array()), r.r) / f64::from(r.t.abs()).max(1.0)
}

#[test]
fn slerp_matches_scipy_in_f32_with_every_backend() {
    let rows = rows();
    // Per unit of |t| beyond 1: extrapolation multiplies the relative rotation's error.
    assert!(worst_f32::<Libm>(&rows, "slerp", slerp_f32::<Libm>) < 1e-6);
    assert!(worst_f32::<Fast>(&rows, "slerp", slerp_f32::<Fast>) < 2e-6);
    // Micromath: twice its atan2's 0.002 rad, plus its sin_cos.
    assert!(worst_f32::<Micromath>(&rows, "slerp", slerp_f32::<Micromath>) < 1e-2);
}

#[test]
fn log_matches_scipy_rotvec() {
    let rows = rows();
    for r in of_kind(&rows, "log") {
        let phi = unit64(r.a).to_rotation_vector_rad();
        for k in 0..3 {
            assert!(
                (phi[k] - r.r[k + 1]).abs() < 1e-12,
                "log {:?}: {phi:?} vs {:?}",
                r.a,
                r.r
            );
        }
    }
    fn log_f32<M: Math<f32>>(r: &Row) -> f64 {
        let phi = unit32(r.a).with_math::<M>().to_rotation_vector_rad();
        (0..3)
            .map(|k| (f64::from(phi[k]) - r.r[k + 1]).abs())
            .fold(0.0, f64::max)
    }
    assert!(worst_f32::<Libm>(&rows, "log", log_f32::<Libm>) < 1e-6);
    assert!(worst_f32::<Fast>(&rows, "log", log_f32::<Fast>) < 2e-6);
    // Micromath's atan2 is within 0.002 rad, and the angle is twice an atan2.
    assert!(worst_f32::<Micromath>(&rows, "log", log_f32::<Micromath>) < 1e-2);
}

#[test]
fn rotation_arc_matches_scipy_align_vectors() {
    let rows = rows();
    for r in of_kind(&rows, "arc") {
        let q = UnitQuaternion::from_rotation_arc(widen(r.u), widen(r.v)).unwrap();
        let err = error_rad(q.to_array(), r.r);
        assert!(err < 1e-9, "arc {:?} -> {:?}: {err:e} rad", r.u, r.v);
    }
}

/// In f32 the arc between nearly opposite directions is ill-conditioned as a rotation (its
/// axis moves by ε/δ for directions δ from opposite), but what it is for, turning `from`
/// onto `to`, stays accurate, and so does its angle.
#[test]
fn rotation_arc_in_f32_maps_from_onto_to_with_every_backend() {
    let rows = rows();
    fn map_error<M: Math<f32>>(r: &Row) -> f64 {
        let q = WithMath::<UnitQuaternion<f32>, M>::from_rotation_arc(r.u, r.v).unwrap();
        let unit = |x: [f32; 3]| {
            let x = widen(x);
            let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
            x.map(|c| c / n)
        };
        let (u, v) = (unit(r.u), unit(r.v));
        let mapped = Quaternion::from_array(widen(q.to_array())).rotate_body_to_nav(u);
        let map = (0..3).map(|k| (mapped[k] - v[k]).abs()).fold(0.0, f64::max);
        let angle = Quaternion::from_array(widen(q.to_array())).angle_to(&Quaternion::IDENTITY);
        let expected = Quaternion::from_array(r.r).angle_to(&Quaternion::IDENTITY);
        map.max((angle - expected).abs())
    }
    assert!(worst_f32::<Libm>(&rows, "arc", map_error::<Libm>) < 2e-6);
    assert!(worst_f32::<Fast>(&rows, "arc", map_error::<Fast>) < 4e-6);
    // No transcendental but the normalizations, which every backend gets right.
    assert!(worst_f32::<Micromath>(&rows, "arc", map_error::<Micromath>) < 4e-6);
}

#[test]
fn product_matches_scipy_composition() {
    let rows = rows();
    for r in of_kind(&rows, "mul") {
        let err = error_rad((unit64(r.a) * unit64(r.b)).to_array(), r.r);
        assert!(err < 1e-14, "product {:?} {:?}: {err:e}", r.a, r.b);
        let err32 = error_rad(widen((unit32(r.a) * unit32(r.b)).to_array()), r.r);
        assert!(err32 < 1e-6, "f32 product {:?} {:?}: {err32:e}", r.a, r.b);
    }
}
