//! `DecoupledFilter`'s accelerometer trust (`inclination.adaptive`): on a multicopter flight, whose
//! manoeuvres accelerate for seconds to a minute, the inclination's time constant grows beyond
//! `tau_acc_s` and the tilt is better than with the fixed one; on a steady turn without
//! translation it stays at `tau_acc_s`, so the motion carries the choice, not the profile.

mod common;

use attitude::ahrs::{DecoupledFilter, DecoupledParams};
use attitude_sim::profile::{Profile, Scenario};

fn decoupled(adaptive: bool) -> DecoupledFilter<f32> {
    let mut p = DecoupledParams::default();
    p.inclination.adaptive = adaptive;
    DecoupledFilter::new(p).unwrap()
}

/// The inclination RMSE (°) and the time constant in use at the end.
fn run(adaptive: bool, s: &Scenario) -> (f64, f32) {
    let rec = s.simulate();
    let mut f = decoupled(adaptive);
    let est = common::run(&mut f, &rec);
    (common::rmse_deg(&est, &rec).1, f.tau_acc_in_use_s())
}

#[test]
fn a_flight_tilts_less_with_the_adaptation_than_without() {
    // Not a tuning seed (1–6) nor a checking one (101–106).
    let s = Scenario {
        seconds: 120.0,
        rate_hz: 200.0,
        ..Scenario::new(Profile::Flight { in_air: false }, 21)
    };
    let (on, tau_on) = run(true, &s);
    let (off, tau_off) = run(false, &s);
    eprintln!("flight seed 21: inclination {on:.2}° adaptive (tau {tau_on:.1} s), {off:.2}° fixed");
    assert_eq!(
        tau_off,
        DecoupledParams::<f32>::default().inclination.tau_acc_s
    );
    assert!(tau_on > 2.0 * tau_off, "tau in use {tau_on} s");
    assert!(on < 0.9 * off, "adaptive {on:.2}° against fixed {off:.2}°");
}

#[test]
fn a_turn_without_translation_keeps_the_short_time_constant() {
    let s = Scenario {
        seconds: 60.0,
        rate_hz: 100.0,
        ..Scenario::new(Profile::Turning, 21)
    };
    let (on, tau_on) = run(true, &s);
    let (off, _) = run(false, &s);
    let tau_acc_s = DecoupledParams::<f32>::default().inclination.tau_acc_s;
    assert!(tau_on < 1.1 * tau_acc_s, "tau in use {tau_on} s");
    assert!(
        (on - off).abs() < 0.05,
        "adaptive {on:.3}° against fixed {off:.3}°"
    );
}
