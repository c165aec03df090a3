//! `cargo bench --bench orders`: the `to_euler` hot path of the three orders (textbook, ANO,
//! Z-Y-X) in f32 with each math backend, on the same 1280 quaternions
//! (`attitude_eval::bench_inputs`), in one interleaved run. No peer and no criterion: the
//! comparisons with glam and nalgebra are `peers/benches/`.
//!
//! Every round times each contender once over the whole set, in an order that rotates from
//! round to round, so a load change on a shared machine moves all contenders alike. The report
//! is each contender's median ns per call and the median over the rounds of its per-round ratio
//! to the default backend (`Fast`) of the same order (> 1: slower than `Fast`). `-- --test` runs
//! three rounds only (CI: it compiles and runs, nothing is judged).

use attitude::{Fast, Libm, Math, Micromath, Quaternion};
use attitude_eval::bench_inputs;
use std::hint::black_box;
use std::time::Instant;

type Contender = (&'static str, &'static str, fn(&Quaternion<f32>) -> [f32; 3]);

fn textbook<M: Math<f32>>(q: &Quaternion<f32>) -> [f32; 3] {
    let e = q.with_math::<M>().to_textbook_euler();
    [e.heading_rad, e.pitch_rad, e.roll_rad]
}

fn ano<M: Math<f32>>(q: &Quaternion<f32>) -> [f32; 3] {
    let e = q.with_math::<M>().to_ano_euler();
    [e.roll_rad, e.pitch_rad, e.yaw_rad]
}

fn zyx<M: Math<f32>>(q: &Quaternion<f32>) -> [f32; 3] {
    let e = q.with_math::<M>().to_zyx_euler();
    [e.roll_rad, e.pitch_rad, e.yaw_rad]
}

/// (order, backend, function); the first of each order is the reference of its ratios.
const CONTENDERS: [Contender; 9] = [
    ("textbook", "fast", textbook::<Fast>),
    ("textbook", "libm", textbook::<Libm>),
    ("textbook", "micromath", textbook::<Micromath>),
    ("ano", "fast", ano::<Fast>),
    ("ano", "libm", ano::<Libm>),
    ("ano", "micromath", ano::<Micromath>),
    ("zyx", "fast", zyx::<Fast>),
    ("zyx", "libm", zyx::<Libm>),
    ("zyx", "micromath", zyx::<Micromath>),
];

/// Seconds for `passes` passes of `f` over `qs`.
fn time(f: fn(&Quaternion<f32>) -> [f32; 3], qs: &[Quaternion<f32>], passes: u32) -> f64 {
    let start = Instant::now();
    for _ in 0..passes {
        for q in qs {
            black_box(f(black_box(q)));
        }
    }
    start.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let smoke = std::env::args().any(|a| a == "--test");
    let (rounds, passes) = if smoke { (3, 1) } else { (101, 20) };
    let qs: Vec<Quaternion<f32>> = bench_inputs::quaternions()
        .into_iter()
        .map(Quaternion::from_array)
        .collect();
    // Warm the caches and the branch predictors once for every contender.
    for (_, _, f) in CONTENDERS {
        time(f, &qs, passes);
    }
    let mut seconds: Vec<Vec<f64>> = vec![Vec::new(); CONTENDERS.len()];
    for round in 0..rounds {
        for k in 0..CONTENDERS.len() {
            let i = (round + k) % CONTENDERS.len();
            seconds[i].push(time(CONTENDERS[i].2, &qs, passes));
        }
    }
    let calls = f64::from(passes) * qs.len() as f64;
    println!(
        "to_euler (f32), {rounds} interleaved rounds of {passes} passes over {} quaternions",
        qs.len()
    );
    for (i, (order, backend, _)) in CONTENDERS.iter().enumerate() {
        let reference = CONTENDERS
            .iter()
            .position(|(o, _, _)| o == order)
            .unwrap_or(i);
        let ratios = seconds[i]
            .iter()
            .zip(&seconds[reference])
            .map(|(t, r)| t / r)
            .collect();
        println!(
            "  {order:<9} {backend:<10} {:7.2} ns/call (median)  {:.2}x fast (median ratio)",
            median(seconds[i].clone()) / calls * 1e9,
            median(ratios)
        );
    }
}
