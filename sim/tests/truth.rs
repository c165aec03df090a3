//! The truth is self-consistent: the ideal gyro integrates to the truth quaternion, the ideal
//! accelerometer is the rotated specific force, and the acceleration is the derivative of the
//! velocity.

use attitude::{Dcm, UnitQuaternion};
use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::rng::Rng;
use attitude_sim::sensors::{record, SensorSpec};
use attitude_sim::truth::G_M_S2;
use attitude_sim::v3;

const PROFILES: [Profile; 5] = [
    Profile::Flight { in_air: false },
    Profile::Flight { in_air: true },
    Profile::Car,
    Profile::Handheld { lab: false },
    Profile::Turning,
];

fn ideal(
    profile: Profile,
    seed: u64,
    rate_hz: f64,
    seconds: f64,
) -> attitude_sim::sensors::Recording {
    let motion = profile.motion(seed, seconds);
    record(
        motion.as_ref(),
        &SensorSpec::ideal(rate_hz),
        seconds,
        &mut Rng::new(seed, 9),
    )
}

fn q(a: [f64; 4]) -> UnitQuaternion<f64> {
    attitude::Quaternion::new(a[0], a[1], a[2], a[3]).normalize_or_identity()
}

#[test]
fn integrating_the_ideal_gyro_reproduces_the_truth() {
    for p in PROFILES {
        for rate in [50.0, 1000.0] {
            let rec = ideal(p, 7, rate, 40.0);
            let dt = 1.0 / rate;
            let mut est = q(rec.rows[0].truth);
            let mut worst = 0.0f64;
            for r in &rec.rows[1..] {
                let step = UnitQuaternion::from_rotation_vector_rad(v3::scale(r.gyro_rad_s, dt))
                    .expect("finite gyro");
                est *= step;
                worst = worst.max(est.angle_to(&q(r.truth)));
            }
            assert!(worst < 1e-8, "{} at {rate} Hz drifts {worst} rad", p.name());
        }
    }
}

#[test]
fn the_ideal_accelerometer_is_the_rotated_specific_force() {
    for p in PROFILES {
        let seconds = 60.0;
        let rate = 200.0;
        let motion = p.motion(3, seconds);
        let rec = record(
            motion.as_ref(),
            &SensorSpec::ideal(rate),
            seconds,
            &mut Rng::new(3, 9),
        );
        let h = 1e-4;
        let mut worst_f = 0.0f64;
        let mut worst_a = 0.0f64;
        for (k, r) in rec.rows.iter().enumerate().step_by(7) {
            let t = k as f64 / rate;
            // The acceleration against a central difference of the velocity.
            let (vp, vm) = (motion.at(t + h).vel_enu_m_s, motion.at(t - h).vel_enu_m_s);
            let num = v3::scale(v3::sub(vp, vm), 0.5 / h);
            let kin = motion.at(t);
            worst_a = worst_a.max(v3::norm(v3::sub(num, kin.acc_enu_m_s2)));
            // C_n^b = (C_b^n)ᵀ from the written truth quaternion, via the DCM (not the
            // rotation the model used).
            let c = Dcm::from_quaternion(&q(r.truth)).rows();
            let f_n = [
                kin.acc_enu_m_s2[0],
                kin.acc_enu_m_s2[1],
                kin.acc_enu_m_s2[2] + G_M_S2,
            ];
            let f_b = [0, 1, 2].map(|j| (0..3).map(|i| c[i][j] * f_n[i]).sum::<f64>());
            worst_f = worst_f.max(v3::norm(v3::sub(f_b, r.acc_m_s2)));
        }
        assert!(
            worst_a < 2e-3,
            "{}: a differs from dv/dt by {worst_a} m/s²",
            p.name()
        );
        assert!(
            worst_f < 1e-9,
            "{}: accelerometer off by {worst_f} m/s²",
            p.name()
        );
    }
}

#[test]
fn level_and_still_reads_plus_g_on_z_and_earths_field() {
    // Before take-off the multicopter sits level on the ground.
    let rec = ideal(Profile::Flight { in_air: false }, 5, 100.0, 2.0);
    let r = rec.rows[10];
    assert!((r.acc_m_s2[2] - G_M_S2).abs() < 1e-12);
    assert!(r.acc_m_s2[0].abs() < 1e-12 && r.acc_m_s2[1].abs() < 1e-12);
    let m = v3::norm(r.mag_ut);
    assert!((m - attitude_sim::magnetic::EARTH_FIELD_UT).abs() < 1e-9);
    let dip = (-r.mag_ut[2] / m).asin();
    assert!((dip - attitude_sim::magnetic::EARTH_DIP_RAD).abs() < 1e-9);
    assert!(!r.movement);
}

#[test]
fn a_multicopter_feels_thrust_along_body_z_and_drag_only() {
    use attitude_sim::motion::flight::DRAG_PER_S;
    let s = Scenario::new(Profile::Flight { in_air: true }, 2);
    let motion = s.profile.motion(s.seed, 60.0);
    for k in 0..600 {
        let kin = motion.at(k as f64 * 0.1);
        let f_b = kin.specific_force_sensor_m_s2();
        let drag_b = kin
            .q_enu
            .rotate_nav_to_body(v3::scale(kin.vel_enu_m_s, -DRAG_PER_S));
        assert!((f_b[0] - drag_b[0]).abs() < 1e-9 && (f_b[1] - drag_b[1]).abs() < 1e-9);
        assert!(f_b[2] - drag_b[2] > 0.0, "thrust pushes up the body");
    }
}
