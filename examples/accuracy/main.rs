//! Prints the accuracy table of `docs/accuracy.md`: the maximum error in degrees of each Euler order ×
//! math backend × precision over a dense sweep that includes ±90° pitch.
//!
//! Run: `cargo run --release --example accuracy` (about a minute; `-- --step 20` for a coarser,
//! faster grid). f32 rows compare against the Libm f64 evaluation of the same f32 quaternion;
//! f64 rows against the angles the grid was built from.

use attitude::{Fast, Libm, Math, Micromath};
use attitude_eval::sweep::{
    ano_singularity_deg, measure_f32, measure_f64, sweep_quaternions, Order, Worst,
};

fn row(order: Order, backend: &str, precision: &str, w: Worst) {
    let deg = |r: f64| format!("{:.2e}", r.to_degrees());
    let rebuilt = if order == Order::Ano {
        "n/a".to_string()
    } else {
        deg(w.rebuilt)
    };
    println!(
        "| {:?} | {backend} | {precision} | {} | {} | {} | {} | {} |",
        order,
        deg(w.pitch),
        deg(w.pitch_85),
        deg(w.outer_85),
        deg(w.outer_all),
        rebuilt
    );
}

fn f32_rows<M: Math<f32>>(qs: &[attitude::Quaternion<f32>], name: &str) {
    for order in [Order::Textbook, Order::Zyx, Order::Ano] {
        row(order, name, "f32", measure_f32::<M>(qs, order));
    }
}

fn f64_rows<M: Math<f64>>(step: f64, name: &str) {
    for order in [Order::Textbook, Order::Zyx, Order::Ano] {
        row(order, name, "f64", measure_f64::<M>(step, order));
    }
}

/// ANO's conditioning: the worst error of each angle (radians) as the attitude approaches
/// ANO's singularities, so `docs/accuracy.md` can state where 2e-6 rad holds.
fn ano_region(qs: &[attitude::Quaternion<f32>]) {
    println!(
        "\nANO f32, worst error in radians (any angle) where max(|asin T31|, |asin T13|) ≤ limit:\n"
    );
    println!("| limit | libm | fast |");
    println!("|---|---|---|");
    for limit in [45.0, 60.0, 70.0, 75.0, 80.0, 85.0, 89.0] {
        let near: Vec<_> = qs
            .iter()
            .copied()
            .filter(|q| ano_singularity_deg(q) <= limit)
            .collect();
        let worst = |w: Worst| w.pitch.max(w.outer_all);
        println!(
            "| {limit}° | {:.2e} | {:.2e} |",
            worst(measure_f32::<Libm>(&near, Order::Ano)),
            worst(measure_f32::<Fast>(&near, Order::Ano))
        );
    }
}

fn main() {
    let mut step = 10.0;
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--step") {
        step = args.get(i + 1).and_then(|s| s.parse().ok()).unwrap_or(step);
    }
    let qs = sweep_quaternions(step);
    println!(
        "Maximum error in degrees over {} quaternions (pitch every 0.25° in [-90°, 90°] plus \
         90° − 1e-1…1e-6°, first/third angles every {step}°, Z-Y-X and textbook grids).\n",
        qs.len()
    );
    println!(
        "| order | backend | precision | pitch | pitch, \\|pitch\\| ≤ 85° | heading/yaw & roll, \
         \\|pitch\\| ≤ 85° | heading/yaw & roll, \\|pitch\\| < 90° − 1e-4° | rebuilt rotation |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    f32_rows::<Libm>(&qs, "libm");
    f32_rows::<Fast>(&qs, "fast");
    f32_rows::<Micromath>(&qs, "micromath");
    f64_rows::<Libm>(step, "libm");
    ano_region(&qs);
    println!(
        "\nFor ANO, the heading/yaw & roll columns use max(|asin T31|, |asin T13|) in place of \
         |pitch|: ANO's yaw = atan2(T12, T11) has its own singularity where T13 → ±1."
    );
    println!(
        "\n`Fast` and `Micromath` delegate `f64` to libm, so their f64 rows equal libm's. \
         ANO has no rebuilt rotation (its three angles are not one rotation sequence)."
    );
}
