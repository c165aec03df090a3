//! `cargo bench --bench broad_decoupled`: one `DecoupledFilter` update (f32, default math
//! backend) over the same kind of synthetic stream as `benches/filters.rs` (1024 samples per
//! iteration; divide by 1024 for ns per update), with and without the magnetometer.

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};

use attitude::UnitQuaternion;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

const N: usize = 1024;
const DT: f32 = 1.0 / 285.714;

/// A slowly tumbling sensor with a small wiggle, so the rest detector, the low-pass stages and
/// the magnetic gate all run their usual branches.
fn stream() -> Vec<([f32; 3], [f32; 3], [f32; 3])> {
    (0..N)
        .map(|k| {
            let t = k as f32 * DT;
            let q = UnitQuaternion::<f32>::from_axis_angle([0.3, -0.5, 0.8], 0.7 * t);
            (
                [0.2 + 0.01 * (40.0 * t).sin(), -0.35, 0.56],
                q.rotate_nav_to_body([0.05 * (13.0 * t).sin(), 0.0, 9.81]),
                q.rotate_nav_to_body([0.0, 18.0, -45.0]),
            )
        })
        .collect()
}

fn decoupled(c: &mut Criterion) {
    let s = stream();
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    f.initialize(s[0].1, Some(s[0].2)).unwrap();
    let mut g = c.benchmark_group("filter_update_x1024");
    g.bench_function("decoupled_9axis", |b| {
        b.iter(|| {
            for (gyro, acc, mag) in &s {
                black_box(f.update(black_box(*gyro), black_box(*acc), Some(*mag), DT));
            }
        })
    });
    g.bench_function("decoupled_6axis", |b| {
        b.iter(|| {
            for (gyro, acc, _) in &s {
                black_box(f.update(black_box(*gyro), black_box(*acc), None, DT));
            }
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = decoupled
}
criterion_main!(benches);
