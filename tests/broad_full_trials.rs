//! The judge on the four BROAD development trials in `../shared/data/broad/` (next to the
//! repository, as in CI; absent, the test fails when `CI` is set and says loudly that it
//! checked nothing otherwise):
//!
//! - Mahony (kp 0.74, ki 0.0012) and Madgwick as BROAD's C copy ran it (β 0.12, halved
//!   reference field) reproduce the data README's reference figures within 10 % per trial;
//! - the decoupled filter with its defaults beats BROAD's Madgwick on every trial and has a
//!   mean total RMSE of at most 2°.

use attitude_eval::{filters, run, trial};
use std::path::PathBuf;

use filters::FilterSpec;

/// (trial, Madgwick total, Madgwick inclination, Mahony total, Mahony inclination): the
/// reference figures of `../shared/data/broad/README.md`, degrees.
const REFERENCE: [(&str, f64, f64, f64, f64); 4] = [
    ("02_undisturbed_slow_rotation_B", 1.50, 0.80, 2.97, 0.66),
    ("07_undisturbed_fast_rotation_B", 5.00, 2.50, 5.23, 1.84),
    (
        "16_undisturbed_fast_translation_B",
        4.82,
        3.09,
        20.28,
        10.01,
    ),
    ("29_disturbed_stationary_magnet_B", 9.16, 3.65, 8.56, 5.64),
];

fn data_dir() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/broad");
    if d.is_dir() {
        Some(d)
    } else {
        // CI always has ../shared beside the clone: there, missing data is a failure.
        assert!(
            std::env::var_os("CI").is_none(),
            "{} missing in CI",
            d.display()
        );
        eprintln!("{} not found: BROAD trials NOT checked", d.display());
        None
    }
}

fn spec(name: &str, params: &[(&str, f64)]) -> FilterSpec {
    FilterSpec {
        name: name.into(),
        params: params.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    }
}

fn within(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want
}

#[test]
fn reference_figures_and_decoupled_targets() {
    let Some(dir) = data_dir() else { return };
    let mahony = spec("mahony", &[]);
    let madgwick_broad = spec("madgwick", &[("halve_mag_reference", 1.0)]);
    let decoupled = spec("decoupled", &[]);
    let mut decoupled_totals = Vec::new();
    for (name, mg_total, mg_incl, mh_total, mh_incl) in REFERENCE {
        let t = trial::load(&dir.join(format!("{name}.csv.gz"))).expect("trial loads");
        let mh = run::run::<f32, attitude::Libm>(&mahony, &t).unwrap().rmse;
        let mg = run::run::<f32, attitude::Libm>(&madgwick_broad, &t)
            .unwrap()
            .rmse;
        let dc = run::run::<f32, attitude::Libm>(&decoupled, &t)
            .unwrap()
            .rmse;
        eprintln!(
            "{name}: mahony {:.2}/{:.2} (ref {mh_total}/{mh_incl}), madgwick-broad {:.2}/{:.2} \
             (ref {mg_total}/{mg_incl}), decoupled {:.2}/{:.2}",
            mh.total_deg,
            mh.inclination_deg,
            mg.total_deg,
            mg.inclination_deg,
            dc.total_deg,
            dc.inclination_deg
        );
        assert!(within(mh.total_deg, mh_total, 0.10), "{name} mahony total");
        assert!(
            within(mh.inclination_deg, mh_incl, 0.10),
            "{name} mahony inclination"
        );
        assert!(
            within(mg.total_deg, mg_total, 0.10),
            "{name} madgwick total"
        );
        assert!(
            within(mg.inclination_deg, mg_incl, 0.10),
            "{name} madgwick inclination"
        );
        assert!(
            dc.total_deg < mg_total,
            "{name}: decoupled {:.2}° ≥ BROAD's Madgwick",
            dc.total_deg
        );
        decoupled_totals.push(dc.total_deg);
    }
    let mean = decoupled_totals.iter().sum::<f64>() / decoupled_totals.len() as f64;
    assert!(mean <= 2.0, "decoupled mean total {mean:.2}°");
}
