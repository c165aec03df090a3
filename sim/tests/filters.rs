//! A judged run of the crate's recommended filter (`DecoupledFilter`) and of Mahony on short
//! simulated cases, against a bound that tells a working filter from a broken one.
//!
//! The bound is not today's figure. A steady gyro bias b that a filter does not learn leaves a
//! tilt error of about b·τ, τ its accelerometer time constant (Mahony: 1/Kp = 1.35 s;
//! `DecoupledFilter`: `tau_acc_s` = 3 s); with |b| = 0.87 °/s (0.5 °/s per axis) that is 1.2°
//! and 2.6°. The inclination bound is twice the larger figure. A filter whose accelerometer
//! correction is missing or of the wrong sign integrates the bias and fails it: the gyro-only
//! run (Mahony with zero gains) is checked to fail it too, so the bound does discriminate.

mod common;

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, Mahony, MahonyConfig};
use attitude_sim::profile::{Profile, Scenario};

const TURNING_INCLINATION_BOUND_DEG: f64 = 5.2;

fn decoupled() -> DecoupledFilter<f32> {
    DecoupledFilter::new(DecoupledParams::default()).unwrap()
}

fn mahony(kp: f32, ki: f32) -> Mahony<f32> {
    Mahony::new(MahonyConfig::classic(kp, ki)).unwrap()
}

fn inclination(filter: &mut dyn AttitudeFilter<f32>, s: &Scenario) -> f64 {
    let rec = s.simulate();
    common::rmse_deg(&common::run(filter, &rec), &rec).1
}

#[test]
fn working_filters_hold_the_inclination_of_a_biased_steady_turn() {
    for seed in [1, 2] {
        let s = Scenario {
            seconds: 120.0,
            rate_hz: 100.0,
            ..Scenario::new(Profile::Turning, seed)
        };
        let d = inclination(&mut decoupled(), &s);
        let m = inclination(&mut mahony(0.74, 0.0012), &s);
        let broken = inclination(&mut mahony(0.0, 0.0), &s);
        assert!(
            d < TURNING_INCLINATION_BOUND_DEG,
            "decoupled seed {seed}: {d}°"
        );
        assert!(
            m < TURNING_INCLINATION_BOUND_DEG,
            "mahony seed {seed}: {m}°"
        );
        assert!(
            broken > TURNING_INCLINATION_BOUND_DEG,
            "gyro only seed {seed}: {broken}°"
        );
    }
}
