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
    // Seeds whose bias has a large component along the turn axis: that component is what an
    // uncorrected filter integrates (the rest turns with the body and averages out), so on
    // these a broken filter cannot pass by luck.
    for seed in [2, 3] {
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

/// In flight the accelerometer reads thrust plus rotor drag, never gravity: a filter that takes
/// it for gravity tilts by atan(k·v/g) (k = 0.15 1/s: 5° at 6 m/s, 9° at 10 m/s), and a bias of
/// up to 1 °/s per axis that it has not learnt adds b·τ ≈ 3° (τ = 3 s). The bound is the sum at
/// a typical speed, 10°. The gyro alone drifts past it within two minutes on these seeds.
const FLIGHT_INCLINATION_BOUND_DEG: f64 = 10.0;

#[test]
fn working_filters_hold_the_inclination_of_a_multicopter_flight() {
    for (in_air, seed) in [(false, 1), (true, 2), (true, 4)] {
        let s = Scenario {
            seconds: 120.0,
            rate_hz: 200.0,
            ..Scenario::new(Profile::Flight { in_air }, seed)
        };
        let d = inclination(&mut decoupled(), &s);
        let m = inclination(&mut mahony(0.74, 0.0012), &s);
        let broken = inclination(&mut mahony(0.0, 0.0), &s);
        let name = s.profile.name();
        assert!(
            d < FLIGHT_INCLINATION_BOUND_DEG,
            "decoupled {name} {seed}: {d}°"
        );
        assert!(
            m < FLIGHT_INCLINATION_BOUND_DEG,
            "mahony {name} {seed}: {m}°"
        );
        assert!(
            broken > FLIGHT_INCLINATION_BOUND_DEG,
            "gyro only {name} {seed}: {broken}°"
        );
    }
}
