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

/// The filter `name` at its defaults on `t`, as the `broad` example runs it; every estimate
/// checked to be a unit quaternion.
fn rmse<F: attitude::Real>(t: &trial::Trial, name: &str) -> attitude_eval::metric::Rmse {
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
    r.rmse
}

fn total<F: attitude::Real>(t: &trial::Trial, name: &str) -> f64 {
    rmse::<F>(t, name).total_deg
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

#[test]
fn fast_rotation_at_a_low_rate_keeps_its_heading() {
    // At 71 and 57 Hz the estimate is up to half a sample's rotation (about 5° on this trial
    // at 71 Hz) from the reading's instant. Fields the gate refused for that were tried
    // without a sub-µT learned offset, and those the timing bent toward the reference
    // corrected the heading: 4.58° and 5.31° of heading RMSE, against 0.65° at 95 Hz.
    // Measured when written: 1.04° and 1.55°.
    let t = sample();
    for (n, bound_deg) in [(4, 1.6), (5, 2.2)] {
        let slow = run::keep_every(t.clone(), n);
        let heading = rmse::<f32>(&slow, "decoupled").heading_deg;
        eprintln!(
            "every {n}th sample ({:.1} Hz): heading {heading:.2}°",
            slow.rate_hz
        );
        assert!(
            heading <= bound_deg,
            "every {n}: heading {heading:.2}° > {bound_deg}°"
        );
    }
}

#[test]
fn keep_every_takes_every_nth_row_from_the_first() {
    let t = sample();
    let n = t.samples.len();
    let third = run::keep_every(t.clone(), 3);
    assert_eq!(third.samples.len(), n.div_ceil(3));
    assert_eq!(third.samples[0], t.samples[0]);
    assert_eq!(third.samples[1], t.samples[3]);
    assert!((third.rate_hz * 3.0 - t.rate_hz).abs() < 1e-9);
    // 0 and 1 keep the trial as it is.
    for k in [0, 1] {
        let same = run::keep_every(t.clone(), k);
        assert_eq!(same.samples, t.samples);
        assert_eq!(same.rate_hz, t.rate_hz);
    }
}

/// Each filter with each math backend: the backends differ in their last bits (Fast, Libm) or
/// in their approximations (Micromath: atan2 within 0.002 rad), so a result may differ by a few
/// hundredths of a degree, not more. With Micromath's own square root (up to 5 % off) the
/// decoupled filter's magnetic gate saw the norm and the horizontal part of one field disagree
/// and refused fields equal to its reference (heading 1.15° here against 0.96°), and the classic
/// filters' reference field took a wrong dip.
#[test]
fn every_backend_gives_each_filter_the_same_result() {
    let t = sample();
    for name in ["decoupled", "mahony", "madgwick"] {
        let spec = FilterSpec {
            name: name.into(),
            params: vec![],
        };
        let r = |r: Result<run::Run, String>| {
            let r = r.expect("runs").rmse;
            (r.heading_deg, r.inclination_deg)
        };
        let fast = r(run::run::<f32, attitude::Fast>(&spec, &t));
        let libm = r(run::run::<f32, attitude::Libm>(&spec, &t));
        let micromath = r(run::run::<f32, attitude::Micromath>(&spec, &t));
        eprintln!(
            "{name} (heading, inclination): fast {fast:.3?}, libm {libm:.3?}, micromath {micromath:.3?}"
        );
        for (backend, got, bound) in [("libm", libm, 0.05), ("micromath", micromath, 0.1)] {
            assert!(
                (got.0 - fast.0).abs() < bound && (got.1 - fast.1).abs() < bound,
                "{name} with {backend}: {got:?} against fast {fast:?}"
            );
        }
    }
}
