//! The filters on the committed BROAD sample (60 s of trial 07, fast rotation), run exactly as
//! the `broad` example runs them. The bounds sit between the decoupled filter's result and
//! the classic filters', so a regression of the decoupled filter — or a change that silently
//! makes the classic filters as good — fails here.

use attitude_eval::{filters, run, trial};
use std::path::Path;

use filters::FilterSpec;

fn sample() -> trial::Trial {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz");
    trial::load(&path).expect("committed sample loads")
}

fn total<F: attitude::Real>(t: &trial::Trial, name: &str) -> f64 {
    let spec = FilterSpec {
        name: name.into(),
        params: vec![],
    };
    let r = run::run::<F, F::DefaultMath>(&spec, t).expect("runs");
    assert_eq!(r.quaternions.len(), t.samples.len());
    for q in &r.quaternions {
        let n2: f64 = q.iter().map(|x| x * x).sum();
        assert!((n2 - 1.0).abs() < 1e-5, "non-unit estimate {q:?}");
    }
    r.rmse.total_deg
}

#[test]
fn decoupled_beats_the_classic_filters_on_the_sample() {
    let t = sample();
    let decoupled = total::<f32>(&t, "decoupled");
    let madgwick = total::<f32>(&t, "madgwick");
    let mahony = total::<f32>(&t, "mahony");
    eprintln!(
        "sample total RMSE: decoupled {decoupled:.2}, madgwick {madgwick:.2}, mahony {mahony:.2}"
    );
    // Measured when written: decoupled 2.61°, madgwick 3.83°, mahony 3.76°.
    assert!(decoupled < 3.3, "decoupled {decoupled:.2}° ≥ 3.3°");
    assert!(
        decoupled < 0.85 * madgwick,
        "decoupled {decoupled:.2}° vs madgwick {madgwick:.2}°"
    );
    assert!(
        decoupled < 0.85 * mahony,
        "decoupled {decoupled:.2}° vs mahony {mahony:.2}°"
    );
}

#[test]
fn f32_and_f64_agree() {
    let t = sample();
    let a = total::<f32>(&t, "decoupled");
    let b = total::<f64>(&t, "decoupled");
    assert!((a - b).abs() < 0.05, "f32 {a:.3}° vs f64 {b:.3}°");
}
