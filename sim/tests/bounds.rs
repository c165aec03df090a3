//! Every profile stays within its stated bounds, and a seed names one recording.

use attitude_sim::motion::{car, flight, handheld, turning};
use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::rng::Rng;
use attitude_sim::sensors::{record, SensorSpec};
use attitude_sim::v3;

fn rate_norms(profile: Profile, seed: u64, rate: f64, seconds: f64) -> (Vec<f64>, Vec<bool>) {
    let m = profile.motion(seed, seconds);
    let rec = record(
        m.as_ref(),
        &SensorSpec::ideal(rate),
        seconds,
        &mut Rng::new(seed, 9),
    );
    (
        rec.rows.iter().map(|r| v3::norm(r.gyro_rad_s)).collect(),
        rec.rows.iter().map(|r| r.movement).collect(),
    )
}

#[test]
fn flights_are_bounded_and_never_at_rest_after_take_off() {
    for seed in [1, 2, 3, 101] {
        for in_air in [false, true] {
            let p = Profile::Flight { in_air };
            let m = p.motion(seed, 200.0);
            let mut max_tilt = 0.0f64;
            for k in 0..20_000 {
                let t = k as f64 * 0.01;
                let kin = m.at(t);
                let v = kin.vel_enu_m_s;
                assert!(v[0].hypot(v[1]) <= flight::MAX_HORIZONTAL_SPEED_M_S);
                assert!(v[2].abs() <= flight::MAX_VERTICAL_SPEED_M_S);
                let up = kin.q_enu.rotate_body_to_nav([0.0, 0.0, 1.0]);
                max_tilt = max_tilt.max(up[2].acos());
            }
            assert!(max_tilt < 60f64.to_radians(), "tilt {max_tilt}");
            let (w, moving) = rate_norms(p, seed, 100.0, 200.0);
            let settled = if in_air {
                0
            } else {
                ((flight::GROUND_S + flight::FADE_IN_S) * 100.0) as usize
            };
            let slowest = w[settled..].iter().cloned().fold(f64::INFINITY, f64::min);
            // Never still: the body always turns faster than a rest detector's 2 °/s.
            assert!(slowest > 2f64.to_radians(), "seed {seed}: {slowest} rad/s");
            assert_eq!(moving.iter().all(|&m| m), in_air);
        }
    }
}

#[test]
fn cars_are_bounded() {
    for seed in [1, 2, 101] {
        let m = Profile::Car.motion(seed, 600.0);
        let mut stopped = 0usize;
        for k in 0..60_000 {
            let kin = m.at(k as f64 * 0.01);
            let v = kin.vel_enu_m_s;
            let speed = v[0].hypot(v[1]);
            assert!(speed <= car::MAX_SPEED_M_S + 0.5);
            let a_h = kin.acc_enu_m_s2[0].hypot(kin.acc_enu_m_s2[1]);
            assert!(a_h < 8.0, "horizontal acceleration {a_h}");
            if speed < 1e-9 {
                stopped += 1;
            }
        }
        assert!(stopped > 500, "a drive includes standing still");
    }
}

#[test]
fn handheld_turns_no_faster_than_7_rad_s_and_rests() {
    for seed in [1, 2, 3, 101] {
        let (w, moving) = rate_norms(Profile::Handheld { lab: false }, seed, 100.0, 300.0);
        let fastest = w.iter().cloned().fold(0.0, f64::max);
        assert!(fastest <= handheld::MAX_RATE_RAD_S + 1e-6);
        // At least one rest of ≥ 2 s inside the movement phase.
        let mut run = 0usize;
        let mut longest = 0usize;
        for (x, m) in w.iter().zip(&moving) {
            run = if *m && *x < 1e-12 { run + 1 } else { 0 };
            longest = longest.max(run);
        }
        assert!(
            longest >= 200,
            "seed {seed}: longest rest {longest} samples"
        );
    }
}

#[test]
fn handheld_shaking_is_4_to_8_m_s2_rms() {
    let m = Profile::Handheld { lab: false }.motion(4, 300.0);
    // Group contiguous samples with nonzero acceleration into bouts.
    let (mut sum, mut n, mut bouts) = (0.0, 0usize, Vec::new());
    for k in 0..300_000 {
        let a = v3::norm(m.at(k as f64 * 0.001).acc_enu_m_s2);
        if a > 0.0 {
            sum += a * a;
            n += 1;
        } else if n > 0 {
            bouts.push((sum / n as f64).sqrt());
            (sum, n) = (0.0, 0);
        }
    }
    assert!(!bouts.is_empty());
    for rms in bouts {
        // The 0.5 s fades lower a bout's RMS a little below the plateau's.
        assert!(
            rms > 0.8 * handheld::SHAKE_RMS_M_S2.0 && rms <= handheld::SHAKE_RMS_M_S2.1,
            "{rms}"
        );
    }
}

#[test]
fn turning_is_30_deg_s_about_a_tilted_axis() {
    let (w, _) = rate_norms(Profile::Turning, 1, 500.0, 20.0);
    for x in w {
        assert!((x - turning::RATE_RAD_S).abs() < 1e-9);
    }
}

#[test]
fn a_seed_names_one_recording() {
    for p in [
        Profile::Flight { in_air: true },
        Profile::Car,
        Profile::Handheld { lab: false },
        Profile::Turning,
    ] {
        let s = Scenario {
            seconds: 5.0,
            ..Scenario::new(p, 42)
        };
        let a = s.simulate();
        let b = s.simulate();
        assert_eq!(a.rows, b.rows);
        let c = Scenario { seed: 43, ..s }.simulate();
        assert_ne!(a.rows, c.rows);
    }
}

#[test]
fn turning_carries_the_stated_bias() {
    let rec = Scenario {
        seconds: 1.0,
        ..Scenario::new(Profile::Turning, 3)
    }
    .simulate();
    for b in &rec.gyro_bias_rad_s {
        for x in b {
            assert!((x.abs() - 0.5f64.to_radians()).abs() < 1e-15);
        }
    }
}

#[test]
fn rates_outside_50_to_2000_hz_are_refused() {
    let mut s = Scenario::new(Profile::Car, 1);
    for bad in [49.0, 2001.0, f64::NAN, f64::INFINITY, 0.0] {
        s.rate_hz = bad;
        assert!(s.check().is_err(), "{bad}");
    }
    s.rate_hz = 50.0;
    assert!(s.check().is_ok());
    s.seconds = f64::NAN;
    assert!(s.check().is_err());
}
