//! The timing loop of the interleaved benchmarks (`benches/orders.rs`,
//! `peers/benches/interleaved.rs`): every round times each contender once over the whole input
//! set, in an order that rotates from round to round, so a load change on a shared machine moves
//! all contenders alike and a ratio is taken between timings seconds apart at most.

use std::hint::black_box;
use std::time::Instant;

/// Seconds for `passes` passes of `f` over `inputs`.
fn time<T>(f: fn(&T) -> [f32; 3], inputs: &[T], passes: u32) -> f64 {
    let start = Instant::now();
    for _ in 0..passes {
        for x in inputs {
            black_box(f(black_box(x)));
        }
    }
    start.elapsed().as_secs_f64()
}

/// Each contender's seconds per round (`rounds` of `passes` passes over `inputs`), after one
/// warm-up pass of each (caches, branch predictors).
pub fn seconds_per_round<T>(
    contenders: &[fn(&T) -> [f32; 3]],
    inputs: &[T],
    rounds: usize,
    passes: u32,
) -> Vec<Vec<f64>> {
    for &f in contenders {
        time(f, inputs, passes);
    }
    let mut seconds = vec![Vec::with_capacity(rounds); contenders.len()];
    for round in 0..rounds {
        for k in 0..contenders.len() {
            let i = (round + k) % contenders.len();
            seconds[i].push(time(contenders[i], inputs, passes));
        }
    }
    seconds
}

/// The median (NaN for none).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The per-round ratios `a[r] / b[r]`.
pub fn ratios(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x / y).collect()
}
