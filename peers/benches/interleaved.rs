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
use attitude_eval::interleave::{median, ratios, seconds_per_round};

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

fn main() {
    let smoke = std::env::args().any(|a| a == "--test");
    let (rounds, passes) = if smoke { (3, 1) } else { (201, 20) };
    let qs = inputs::quaternions();
    let functions = CONTENDERS.map(|(_, f)| f);
    let seconds = seconds_per_round(&functions, &qs, rounds, passes);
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
        println!(
            "  {name} / attitude: {:.2}x (median of the per-round ratios)",
            median(ratios(&seconds[i], &seconds[0]))
        );
    }
}
