//! `cargo bench --bench interleaved`: this crate's Z-Y-X extraction (default f32 backend) and
//! glam's and nalgebra's on the same 1280 quaternions (benches/inputs), in one interleaved run.
//!
//! Criterion measures one function after another, so a load change on a shared machine between
//! two groups moves their ratio. Here every round times each contender once over the whole set,
//! in an order that rotates from round to round, and the ratio of each round is taken between
//! timings that were seconds apart at most. The report is the median over the rounds of each
//! ratio (peer time / this crate's time; > 1 means this crate is faster) and each contender's
//! median ns per call. `-- --test` runs three rounds only (CI: it compiles and runs, nothing is
//! judged).

use attitude_eval::bench_inputs as inputs;
use attitude_peers::zyx as peers;

use attitude::Quaternion;
use std::hint::black_box;
use std::time::Instant;

type Contender = (&'static str, fn(&[f32; 4]) -> [f32; 3]);

fn attitude_zyx(q: &[f32; 4]) -> [f32; 3] {
    let e = Quaternion::from_array(*q).to_zyx_euler();
    [e.roll_rad, e.pitch_rad, e.yaw_rad]
}

const CONTENDERS: [Contender; 3] = [
    ("attitude (Fast)", attitude_zyx),
    ("glam", peers::glam_zyx),
    ("nalgebra", peers::nalgebra_zyx),
];

/// Seconds for `passes` passes of `f` over `qs`.
fn time(f: fn(&[f32; 4]) -> [f32; 3], qs: &[[f32; 4]], passes: u32) -> f64 {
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
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let smoke = std::env::args().any(|a| a == "--test");
    let (rounds, passes) = if smoke { (3, 1) } else { (201, 20) };
    let qs = inputs::quaternions();
    // Warm the caches and the branch predictors once for every contender.
    for (_, f) in CONTENDERS {
        time(f, &qs, passes);
    }
    let mut seconds: Vec<Vec<f64>> = vec![Vec::new(); CONTENDERS.len()];
    for round in 0..rounds {
        for k in 0..CONTENDERS.len() {
            let i = (round + k) % CONTENDERS.len();
            seconds[i].push(time(CONTENDERS[i].1, &qs, passes));
        }
    }
    let calls = f64::from(passes) * qs.len() as f64;
    println!(
        "Z-Y-X to_euler, {rounds} interleaved rounds of {passes} passes over {} quaternions",
        qs.len()
    );
    for (i, (name, _)) in CONTENDERS.iter().enumerate() {
        println!(
            "  {name:<16} {:7.2} ns/call (median)",
            median(seconds[i].clone()) / calls * 1e9
        );
    }
    for (i, (name, _)) in CONTENDERS.iter().enumerate().skip(1) {
        let ratios = seconds[i]
            .iter()
            .zip(&seconds[0])
            .map(|(p, a)| p / a)
            .collect();
        println!(
            "  {name} / attitude: {:.2}x (median of the per-round ratios)",
            median(ratios)
        );
    }
}
