//! `cargo bench --bench euler`: the crate's hot paths per backend and the peers on the same
//! inputs (benches/inputs: 1280 unit quaternions, uniform plus near gimbal lock).
//!
//! Each benchmark runs its function once over the whole input set per iteration; divide by
//! 1280 for ns per call (`python3 tools/bench_table.py` does, and prints the ratios).

use attitude_eval::bench_inputs as inputs;
use attitude_peers::zyx as peers;

use attitude::{Dcm, Fast, Libm, Math, Micromath, Quaternion, ZyxEuler};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn over<'a, T, R>(data: &'a [T], f: impl Fn(&T) -> R + 'a) -> impl FnMut() + 'a {
    move || {
        for x in data {
            black_box(f(black_box(x)));
        }
    }
}

fn backends<M: Math<f32>>(
    c: &mut Criterion,
    name: &str,
    qs: &[Quaternion<f32>],
    angles: &[ZyxEuler<f32>],
) {
    let mut g = c.benchmark_group(name);
    g.bench_function("to_zyx_euler", |b| {
        b.iter(over(qs, |q| q.with_math::<M>().to_zyx_euler()))
    });
    g.bench_function("to_textbook_euler", |b| {
        b.iter(over(qs, |q| q.with_math::<M>().to_textbook_euler()))
    });
    g.bench_function("to_ano_euler", |b| {
        b.iter(over(qs, |q| q.with_math::<M>().to_ano_euler()))
    });
    g.bench_function("from_zyx_euler", |b| {
        b.iter(over(angles, |e| e.with_math::<M>().to_quaternion()))
    });
    g.bench_function("normalize", |b| {
        b.iter(over(qs, |q| q.with_math::<M>().try_normalize()))
    });
    g.bench_function("normalize_or_identity", |b| {
        b.iter(over(qs, |q| q.with_math::<M>().normalize_or_identity()))
    });
    let dcms: Vec<Dcm<f32>> = qs.iter().map(Dcm::from_quaternion).collect();
    g.bench_function("dcm_to_quaternion", |b| {
        b.iter(over(&dcms, |d| d.with_math::<M>().try_to_quaternion()))
    });
    g.finish();
}

fn all(c: &mut Criterion) {
    let raw = inputs::quaternions();
    let qs: Vec<Quaternion<f32>> = raw.iter().map(|&q| Quaternion::from_array(q)).collect();
    let angles: Vec<ZyxEuler<f32>> = inputs::zyx_angles()
        .iter()
        .map(|&[r, p, y]| ZyxEuler {
            roll_rad: r,
            pitch_rad: p,
            yaw_rad: y,
        })
        .collect();
    backends::<Libm>(c, "libm", &qs, &angles);
    backends::<Fast>(c, "fast", &qs, &angles);
    backends::<Micromath>(c, "micromath", &qs, &angles);

    let mut g = c.benchmark_group("common");
    g.bench_function("to_dcm", |b| b.iter(over(&qs, Dcm::from_quaternion)));
    g.bench_function("empty_loop", |b| b.iter(over(&qs, |q| *q)));
    g.finish();

    let mut g = c.benchmark_group("peers");
    g.bench_function("glam_to_euler_zyx", |b| b.iter(over(&raw, peers::glam_zyx)));
    g.bench_function("nalgebra_euler_angles", |b| {
        b.iter(over(&raw, peers::nalgebra_zyx))
    });
    g.bench_function("quaternion_core_zyx", |b| {
        b.iter(over(&raw, peers::quaternion_core_zyx))
    });
    g.bench_function("micromath_to_euler", |b| {
        b.iter(over(&raw, peers::micromath_zyx))
    });
    g.bench_function("plain_libm_zyx", |b| {
        b.iter(over(&raw, peers::plain_libm_zyx))
    });
    let glam_qs: Vec<glam::Quat> = raw
        .iter()
        .map(|q| glam::Quat::from_xyzw(q[1], q[2], q[3], q[0]))
        .collect();
    g.bench_function("glam_normalize", |b| {
        b.iter(over(&glam_qs, |q| q.normalize()))
    });
    // The checked variant (None for zero or non-finite), closer to `try_normalize`.
    let glam_v4: Vec<glam::Vec4> = glam_qs.iter().map(|&q| glam::Vec4::from(q)).collect();
    g.bench_function("glam_vec4_try_normalize", |b| {
        b.iter(over(&glam_v4, |v| v.try_normalize()))
    });
    let na_qs: Vec<nalgebra::Quaternion<f32>> = raw
        .iter()
        .map(|q| nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
        .collect();
    g.bench_function("nalgebra_normalize", |b| {
        b.iter(over(&na_qs, |q| q.normalize()))
    });
    let glam_mats: Vec<glam::Mat3> = glam_qs.iter().map(|&q| glam::Mat3::from_quat(q)).collect();
    g.bench_function("glam_to_dcm", |b| {
        b.iter(over(&glam_qs, |&q| glam::Mat3::from_quat(q)))
    });
    g.bench_function("glam_dcm_to_quaternion", |b| {
        b.iter(over(&glam_mats, |&m| glam::Quat::from_mat3(&m)))
    });
    g.bench_function("glam_from_euler_zyx", |b| {
        b.iter(over(&angles, |e| {
            glam::Quat::from_euler(glam::EulerRot::ZYX, e.yaw_rad, e.pitch_rad, e.roll_rad)
        }))
    });
    g.finish();
}

fn config() -> Criterion {
    // Short runs: the whole `cargo bench` stays within a couple of minutes on 2 cores.
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1000))
        .without_plots()
}

criterion_group! { name = benches; config = config(); targets = all }
criterion_main!(benches);
