//! The benchmark peers compute the same task as `attitude::ZyxEuler` on the benchmark inputs
//! (so `cargo bench` compares like with like), and the input set is the documented one.

use attitude_eval::bench_inputs as inputs;
use attitude_peers::zyx as peers;

use attitude::{Fast, Quaternion};

fn angle_diff(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(core::f32::consts::TAU);
    d.min(core::f32::consts::TAU - d)
}

/// Worst difference to the crate's Z-Y-X angles over the uniform part of the set, where all
/// formulas are well conditioned (|pitch| ≤ 80°).
fn worst_vs_attitude(f: fn(&[f32; 4]) -> [f32; 3]) -> f32 {
    let mut worst = 0.0f32;
    for q in inputs::quaternions().iter().take(1024) {
        let e = Quaternion::from_array(*q).to_zyx_euler();
        if e.pitch_deg().abs() > 80.0 {
            continue;
        }
        let [r, p, y] = f(q);
        worst = worst
            .max(angle_diff(r, e.roll_rad))
            .max((p - e.pitch_rad).abs())
            .max(angle_diff(y, e.yaw_rad));
    }
    worst
}

#[test]
fn exact_peers_agree_with_zyx_euler() {
    for (name, f) in [
        ("glam", peers::glam_zyx as fn(&[f32; 4]) -> [f32; 3]),
        ("nalgebra", peers::nalgebra_zyx),
        ("quaternion-core", peers::quaternion_core_zyx),
        ("plain libm", peers::plain_libm_zyx),
    ] {
        let w = worst_vs_attitude(f);
        assert!(w < 1e-4, "{name}: worst {w:e} rad");
    }
}

#[test]
fn micromath_peer_is_the_same_task_within_its_accuracy() {
    // micromath's atan2 is documented within 0.002 rad and its asin is about 1° off.
    let w = worst_vs_attitude(peers::micromath_zyx);
    assert!(w < 0.03, "micromath worst {w:e} rad");
}

#[test]
fn fast_matches_libm_on_the_whole_bench_set() {
    for q in inputs::quaternions() {
        let q = Quaternion::from_array(q);
        let (f, l) = (q.with_math::<Fast>().to_zyx_euler(), q.to_zyx_euler());
        assert!((f.pitch_rad - l.pitch_rad).abs() < 2e-6, "{q:?}");
        assert!(angle_diff(f.roll_rad, l.roll_rad) < 2e-6 || l.pitch_deg().abs() > 89.99);
    }
}

#[test]
fn inputs_are_the_documented_set() {
    let qs = inputs::quaternions();
    assert_eq!(qs.len(), inputs::N);
    for q in &qs {
        let n: f32 = q.iter().map(|c| c * c).sum();
        assert!((n - 1.0).abs() < 1e-6, "{q:?} not unit");
    }
    // 256 near gimbal lock: Z-Y-X pitch within 1° of ±90°.
    let near = qs
        .iter()
        .filter(|q| Quaternion::from_array(**q).to_zyx_euler().pitch_deg().abs() > 88.9)
        .count();
    assert!(near >= 256, "{near} near-lock inputs");
    // The generator is deterministic: the same set every run.
    assert_eq!(inputs::quaternions(), qs);
    println!("first quaternion {:?}", qs[0]);
}
