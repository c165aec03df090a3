//! The `handheld-lab` profile: the hand-held recording of the same seed, read through a
//! calibrated sensor's residuals, and a filter judged on it.

mod common;

use attitude::ahrs::{DecoupledFilter, DecoupledParams, Mahony, MahonyConfig};
use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::v3;

fn scenario(lab: bool, seed: u64) -> Scenario {
    Scenario {
        seconds: 120.0,
        ..Scenario::new(Profile::Handheld { lab }, seed)
    }
}

#[test]
fn a_lab_recording_is_the_plain_one_through_its_residuals() {
    let (lab, plain) = (scenario(true, 401), scenario(false, 401));
    assert!(plain.sensors().residuals.is_none());
    let r = lab.sensors().residuals.expect("handheld-lab has residuals");
    let (a, b) = (lab.simulate(), plain.simulate());
    assert_eq!(a.rows.len(), b.rows.len());
    assert_eq!(a.gyro_bias_rad_s, b.gyro_bias_rad_s);
    let (mut gyro_moved, mut mag_moved) = (0.0f64, 0.0f64);
    for ((x, y), bias) in a.rows.iter().zip(&b.rows).zip(&b.gyro_bias_rad_s) {
        assert_eq!((x.truth, x.movement), (y.truth, y.movement));
        // Same bias and noise: the difference is the residuals' (the noise through them is
        // below the bounds: 0.035 °/s and 0.3 µT, times 1–2%).
        let rate = v3::sub(y.gyro_rad_s, *bias);
        let gyro = v3::sub(x.gyro_rad_s, v3::add(*bias, r.gyro(rate)));
        assert!(v3::norm(gyro) < 1e-4, "{gyro:?}");
        let acc = v3::sub(x.acc_m_s2, r.acc(y.acc_m_s2));
        assert!(v3::norm(acc) < 1e-9, "{acc:?}");
        let mag = v3::sub(x.mag_ut, r.mag(y.mag_ut));
        assert!(v3::norm(mag) < 0.05, "{mag:?}");
        gyro_moved = gyro_moved.max(v3::norm(v3::sub(x.gyro_rad_s, y.gyro_rad_s)));
        mag_moved = mag_moved.max(v3::norm(v3::sub(x.mag_ut, y.mag_ut)));
    }
    // And the residuals are there: 1% of the fast turns, 2% of Earth's field.
    assert!(
        gyro_moved > 0.01 && mag_moved > 0.3,
        "{gyro_moved} {mag_moved}"
    );
}

/// The residuals turn the field by about a degree and the fast turns by a few: a working
/// filter stays within 3.5° (today about 2°), the gyro alone, whose 0.5 °/s bias nothing
/// corrects, does not.
#[test]
fn the_decoupled_filter_holds_a_lab_sensors_attitude() {
    for seed in [401, 402] {
        let rec = scenario(true, seed).simulate();
        let mut d = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
        let decoupled = common::rmse_deg(&common::run(&mut d, &rec), &rec).0;
        let mut g = Mahony::<f32>::new(MahonyConfig::classic(0.0, 0.0)).unwrap();
        let gyro_only = common::rmse_deg(&common::run(&mut g, &rec), &rec).0;
        eprintln!("handheld-lab seed {seed}: decoupled {decoupled:.2}°, gyro only {gyro_only:.2}°");
        assert!(decoupled < 3.5, "seed {seed}: {decoupled}°");
        assert!(gyro_only > 3.5, "seed {seed}: {gyro_only}°");
    }
}
