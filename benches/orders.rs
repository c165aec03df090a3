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
use attitude_eval::interleave::{median, ratios, seconds_per_round};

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

fn main() {
    let smoke = std::env::args().any(|a| a == "--test");
    let (rounds, passes) = if smoke { (3, 1) } else { (101, 20) };
    let qs: Vec<Quaternion<f32>> = bench_inputs::quaternions()
        .into_iter()
        .map(Quaternion::from_array)
        .collect();
    let functions = CONTENDERS.map(|(_, _, f)| f);
    let seconds = seconds_per_round(&functions, &qs, rounds, passes);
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
        println!(
            "  {order:<9} {backend:<10} {:7.2} ns/call (median)  {:.2}x fast (median ratio)",
            median(seconds[i].clone()) / calls * 1e9,
            median(ratios(&seconds[i], &seconds[reference]))
        );
    }
}
