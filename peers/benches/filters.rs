//! `cargo bench --bench filters`: one filter update (f32, default math backend) and one gyro
//! integration step, over a fixed stream of 1024 synthetic samples per iteration; divide the
//! time by 1024 for ns per update.

use attitude::ahrs::{integrate, AttitudeFilter, Madgwick, MadgwickConfig, Mahony, MahonyConfig};
use attitude::Quaternion;
use attitude::UnitQuaternion;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

const N: usize = 1024;
const DT: f32 = 1.0 / 285.714;

struct Sample {
    gyro: [f32; 3],
    accel: [f32; 3],
    mag: [f32; 3],
}

/// A slowly tumbling sensor with a little noise-like wiggle: every branch of the filters runs.
fn stream() -> Vec<Sample> {
    (0..N)
        .map(|k| {
            let t = k as f32 * DT;
            let q = UnitQuaternion::<f32>::from_axis_angle([0.3, -0.5, 0.8], 0.7 * t);
            Sample {
                gyro: [0.2 + 0.01 * (40.0 * t).sin(), -0.35, 0.56],
                accel: q.rotate_nav_to_body([0.05 * (13.0 * t).sin(), 0.0, 9.81]),
                mag: q.rotate_nav_to_body([0.0, 18.0, -45.0]),
            }
        })
        .collect()
}

fn run<F: AttitudeFilter<f32>>(f: &mut F, s: &[Sample], with_mag: bool) {
    for x in s {
        let mag = if with_mag { Some(x.mag) } else { None };
        black_box(f.update(black_box(x.gyro), black_box(x.accel), mag, DT));
    }
}

fn filters(c: &mut Criterion) {
    let s = stream();
    let mut g = c.benchmark_group("filter_update_x1024");
    let mut mahony = Mahony::<f32>::new(MahonyConfig::classic(0.74, 0.0012)).unwrap();
    let mut madgwick = Madgwick::<f32>::new(MadgwickConfig::new(0.12)).unwrap();
    g.bench_function("mahony_9axis", |b| b.iter(|| run(&mut mahony, &s, true)));
    g.bench_function("mahony_6axis", |b| b.iter(|| run(&mut mahony, &s, false)));
    g.bench_function("madgwick_marg", |b| b.iter(|| run(&mut madgwick, &s, true)));
    g.bench_function("madgwick_imu", |b| b.iter(|| run(&mut madgwick, &s, false)));
    g.finish();

    let mut g = c.benchmark_group("integrate_x1024");
    let step = |name: &str,
                g: &mut criterion::BenchmarkGroup<'_, _>,
                f: fn(&Quaternion<f32>, [f32; 3]) -> Quaternion<f32>| {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut q = Quaternion::IDENTITY;
                for x in &s {
                    q = f(&q, black_box(x.gyro));
                }
                black_box(q)
            })
        });
    };
    step("first_order", &mut g, |q, w| {
        integrate::first_order(q, w, DT).map_or(*q, UnitQuaternion::into_inner)
    });
    step("rk2", &mut g, |q, w| {
        integrate::rk2(q, w, w, DT).map_or(*q, UnitQuaternion::into_inner)
    });
    step("rk4", &mut g, |q, w| {
        integrate::rk4(q, w, w, w, DT).map_or(*q, UnitQuaternion::into_inner)
    });
    step("exponential", &mut g, |q, w| {
        integrate::exponential(q, w, DT).map_or(*q, UnitQuaternion::into_inner)
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20);
    targets = filters
}
criterion_main!(benches);
