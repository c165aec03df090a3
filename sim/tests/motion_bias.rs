//! `DecoupledFilter` learns a gyro bias on all three axes while the sensor never rests, and does
//! so at every sample rate: the steady turn (30 °/s about an axis tilted 30°–60°, a bias of
//! exactly ±0.5 °/s on each axis, no translation), judged after the bias loop has converged.
//!
//! Why 50 s suffice (see `docs/estimation.md`): on an axis the accelerometer shows all the time
//! the bias error decays as (1 + t/T)·e^(−t/T), T = 1.5·`tau_acc_s` = 4.5 s (a critically damped
//! loop); on an axis a turn shows a fraction a of the time, with about T_b·(a + λ)/((1 + λ)·a),
//! T_b = 27/8·`tau_acc_s` ≈ 10 s, λ = 1: ≈ 20 s for a = 1/3; the heading loop takes the vertical
//! with 2·`tau_mag_s` = 18 s. At 50 s that is about e^−2.5 ≈ 8 % of the start's 2.6° tilt and
//! 4° heading error: 0.2–0.3°, under the bound of 0.5°.

mod common;

use attitude::ahrs::{DecoupledFilter, DecoupledParams};
use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::rng::Rng;
use attitude_sim::sensors::{record, Recording, Vibration};
use attitude_sim::truth::{Kinematics, Motion};

fn decoupled() -> DecoupledFilter<f32> {
    DecoupledFilter::new(DecoupledParams::default()).unwrap()
}

/// The largest and the RMS angle (°) between estimate and truth over the samples at or after
/// `from_s`.
fn worst_and_rms_after(est: &[[f64; 4]], rec: &Recording, from_s: f64) -> (f64, f64) {
    let first = (from_s * rec.rate_hz).round() as usize;
    let (mut worst, mut sum2, mut n) = (0.0f64, 0.0f64, 0usize);
    for (q, r) in est.iter().zip(&rec.rows).skip(first) {
        let dot = q.iter().zip(r.truth).map(|(a, b)| a * b).sum::<f64>();
        let angle = 2.0 * dot.abs().min(1.0).acos().to_degrees();
        worst = worst.max(angle);
        sum2 += angle * angle;
        n += 1;
    }
    (worst, (sum2 / n as f64).sqrt())
}

fn turning(seed: u64, rate_hz: f64, seconds: f64) -> Recording {
    Scenario {
        seconds,
        rate_hz,
        ..Scenario::new(Profile::Turning, seed)
    }
    .simulate()
}

#[test]
fn a_bias_on_every_axis_is_learned_in_a_turn_that_never_rests() {
    // Two seeds per rate, none of them a tuning seed (1–6) or a checking one (101–106).
    for (rate_hz, seeds) in [(100.0, [11, 12]), (500.0, [13, 14]), (2000.0, [15, 16])] {
        for seed in seeds {
            let rec = turning(seed, rate_hz, 60.0);
            let est = common::run(&mut decoupled(), &rec);
            let (worst, rms) = worst_and_rms_after(&est, &rec, 50.0);
            eprintln!(
                "turning seed {seed} at {rate_hz} Hz, 50–60 s: worst {worst:.3}°, RMS {rms:.3}°"
            );
            assert!(
                worst <= 0.5,
                "seed {seed} at {rate_hz} Hz: worst {worst:.3}°"
            );
            // Without learning in motion the tilt alone stays at b·τ ≈ 2.6° (and more for the
            // heading): the bound is far below what an unlearned bias leaves.
            assert!(rms <= 0.5, "seed {seed} at {rate_hz} Hz: RMS {rms:.3}°");
        }
    }
}

/// The same recording's accuracy may differ between rates only by what the rate changes: the
/// sensor noise per sample (its density is the same, so the noise of the estimate is too), and
/// the 40 ms block of the motion bias estimate, which is two samples at 50 Hz. 0.15° is a third of
/// the turn's error budget and a tenth of the hand-held sensor's error at 100 Hz (BROAD's rate).
const SAME_ACCURACY_DEG: f64 = 0.15;

#[test]
fn the_same_motion_gives_the_same_accuracy_at_every_rate_from_50_hz_to_2_khz() {
    for profile in [Profile::Turning, Profile::Handheld { lab: false }] {
        let mut totals = Vec::new();
        for rate_hz in [50.0, 100.0, 500.0, 1000.0, 2000.0] {
            let rec = Scenario {
                seconds: 90.0,
                rate_hz,
                ..Scenario::new(profile, 21)
            }
            .simulate();
            let total = common::rmse_deg(&common::run(&mut decoupled(), &rec), &rec).0;
            eprintln!(
                "{} seed 21 at {rate_hz} Hz: total {total:.3}°",
                profile.name()
            );
            totals.push(total);
        }
        let lo = totals.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = totals.iter().copied().fold(0.0, f64::max);
        assert!(
            hi - lo <= SAME_ACCURACY_DEG,
            "{}: {totals:.3?}",
            profile.name()
        );
    }
}

/// The steady turn with its rotors running: a motion's vibration follows its throttle, which
/// the turn, a motion without thrust, leaves at zero.
struct WithRotors(Box<dyn Motion>);

impl Motion for WithRotors {
    fn at(&self, t_s: f64) -> Kinematics {
        Kinematics {
            throttle: 1.0,
            ..self.0.at(t_s)
        }
    }
}

/// Rotor vibration is no linear acceleration: the bias learner judges a block's mean
/// accelerometer, not one sample, so the steady turn with a multicopter's vibration (four rotors
/// near 150 Hz, 1.5 m/s² per rotor and axis as the flight profile has, twice that along z) learns
/// the bias as it does without. Judged on one sample, most blocks were refused, and seed 21 was
/// 1.54° off at worst over 50–60 s (0.19° now).
#[test]
fn rotor_vibration_does_not_keep_the_bias_from_being_learned() {
    for (rate_hz, seed) in [(1000.0, 21), (2000.0, 22)] {
        let profile = Profile::Turning;
        let motion = WithRotors(profile.motion(seed, 60.0));
        // Its own stream: the vibration's draws must not shift the profile's sensor draws.
        let mut rng = Rng::new(seed, 0x7669_6272);
        let mut spec = profile.sensors(rate_hz, &mut rng);
        spec.vibration = Some(Vibration::random(&mut rng, 150.0, 1.5, 0.02));
        let rec = record(&motion, &spec, 60.0, &mut rng);
        let est = common::run(&mut decoupled(), &rec);
        let (worst, rms) = worst_and_rms_after(&est, &rec, 50.0);
        eprintln!(
            "vibrating turn, seed {seed} at {rate_hz} Hz, 50–60 s: worst {worst:.3}°, RMS {rms:.3}°"
        );
        assert!(
            worst <= 0.5,
            "seed {seed} at {rate_hz} Hz: worst {worst:.3}°"
        );
    }
}
