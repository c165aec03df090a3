//! `DecoupledParams`' stage switches: each turns off what it names, and only that.

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, MagStatus};
use attitude::UnitQuaternion;

const DT: f64 = 0.01;
const G: f64 = 9.81;
/// Earth's field in ENU, µT: north and down.
const MAG_ENU: [f64; 3] = [0.0, 20.0, -40.0];

/// The true attitude turning at `rate_rad_s` (body frame, constant) from `start`.
fn truth(start: UnitQuaternion<f64>, rate_rad_s: [f64; 3], t_s: f64) -> UnitQuaternion<f64> {
    let angle = rate_rad_s.iter().map(|w| w * w).sum::<f64>().sqrt() * t_s;
    if angle == 0.0 {
        return start;
    }
    let n = angle / t_s;
    let axis = rate_rad_s.map(|w| w / n);
    start * UnitQuaternion::from_axis_angle(axis, angle)
}

/// Runs `p` for `seconds` on a sensor turning at `rate_rad_s` with the gyro bias `bias_rad_s`,
/// the field `field_enu` and a magnet fixed to the sensor (`offset_ut`, sensor frame).
/// Returns the filter and the last update's magnetometer status.
fn run(
    p: DecoupledParams<f64>,
    rate_rad_s: [f64; 3],
    bias_rad_s: [f64; 3],
    field_enu: impl Fn(f64) -> [f64; 3],
    offset_ut: [f64; 3],
    seconds: f64,
) -> (DecoupledFilter<f64>, MagStatus) {
    let start = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.3);
    let mut f = DecoupledFilter::<f64>::new(p).unwrap();
    let mut status = MagStatus::Absent;
    let n = (seconds / DT) as usize;
    for k in 0..n {
        let t = k as f64 * DT;
        let q = truth(start, rate_rad_s, t);
        let acc = q.rotate_nav_to_body([0.0, 0.0, G]);
        let m = q.rotate_nav_to_body(field_enu(t));
        let m = [0, 1, 2].map(|i| m[i] + offset_ut[i]);
        let gyro = [0, 1, 2].map(|i| rate_rad_s[i] + bias_rad_s[i]);
        status = f.update(gyro, acc, Some(m), DT).mag;
    }
    (f, status)
}

fn norm(v: [f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[test]
fn the_bias_switches_stop_what_they_name() {
    let bias = [0.01, -0.008, 0.006];
    let still = [0.0; 3];
    let turning = [0.2, 0.3, 0.4];
    let learned = |p, rate| {
        run(p, rate, bias, |_| MAG_ENU, [0.0; 3], 60.0)
            .0
            .gyro_bias_rad_s()
    };

    // At rest: learned with the defaults, not at all with `at_rest` off (nothing moves, so the
    // learner in motion has nothing to learn from either).
    let on = learned(DecoupledParams::default(), still);
    assert!(norm([0, 1, 2].map(|i| on[i] - bias[i])) < 1e-3, "{on:?}");
    let mut p = DecoupledParams::default();
    p.bias.at_rest = false;
    p.bias.in_motion = false;
    assert_eq!(learned(p, still), [0.0; 3]);

    // Turning, never at rest: only the learner in motion can learn it.
    let on = learned(DecoupledParams::default(), turning);
    assert!(
        norm([0, 1, 2].map(|i| on[i] - bias[i])) < 0.3 * norm(bias),
        "{on:?}"
    );
    let mut p = DecoupledParams::default();
    p.bias.in_motion = false;
    assert_eq!(learned(p, turning), [0.0; 3]);
    // With `at_rest` off the learner in motion still works.
    let mut p = DecoupledParams::default();
    p.bias.at_rest = false;
    let motion_only = learned(p, turning);
    assert!(
        norm([0, 1, 2].map(|i| motion_only[i] - bias[i])) < 0.3 * norm(bias),
        "{motion_only:?}"
    );
}

/// The heading error, degrees, of the filter's estimate against the truth at `t_s`.
fn heading_error_deg(f: &DecoupledFilter<f64>, q: UnitQuaternion<f64>) -> f64 {
    let e = (f.quaternion().to_textbook_euler().heading_deg()
        - q.to_textbook_euler().heading_deg())
    .rem_euclid(360.0);
    if e > 180.0 {
        360.0 - e
    } else {
        e
    }
}

#[test]
fn without_disturbance_rejection_a_disturbed_field_is_used() {
    // 40 s of Earth's field, then one 60% stronger and turned 40° about the vertical.
    let disturbed = |t: f64| {
        if t < 40.0 {
            MAG_ENU
        } else {
            let (s, c) = 40f64.to_radians().sin_cos();
            let [x, y, z] = MAG_ENU;
            [1.6 * (c * x - s * y), 1.6 * (s * x + c * y), 1.6 * z]
        }
    };
    let turning = [0.0, 0.0, 0.05];
    let start = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.3);
    let q_end = truth(start, turning, 60.0 - DT);

    let (f, status) = run(
        DecoupledParams::default(),
        turning,
        [0.0; 3],
        disturbed,
        [0.0; 3],
        60.0,
    );
    assert_eq!(status, MagStatus::Disturbed);
    assert!(heading_error_deg(&f, q_end) < 2.0);

    let mut p = DecoupledParams::default();
    p.heading.reject_disturbances = false;
    let (f, status) = run(p, turning, [0.0; 3], disturbed, [0.0; 3], 60.0);
    assert_eq!(status, MagStatus::Used);
    // Pulled most of the way to the field's 40°.
    assert!(
        heading_error_deg(&f, q_end) > 25.0,
        "{}",
        heading_error_deg(&f, q_end)
    );
    assert_eq!(f.mag_reference_enu(), None);
}

#[test]
fn without_offset_learning_a_magnet_on_the_sensor_is_never_learned() {
    // A magnet fixed to the sensor, turning at 30 °/s about a tilted axis.
    let offset = [15.0, -10.0, 20.0];
    let turning = [0.2, 0.3, 0.4];
    let (f, _) = run(
        DecoupledParams::default(),
        turning,
        [0.0; 3],
        |_| MAG_ENU,
        offset,
        90.0,
    );
    // (How well it is learned is `decoupled_probe`'s business; here only that it is.)
    let learned = f.state().mag_offset;
    assert!(norm(learned) > 0.5 * norm(offset), "{learned:?}");
    let mut p = DecoupledParams::default();
    p.heading.learn_sensor_offset = false;
    let (f, _) = run(p, turning, [0.0; 3], |_| MAG_ENU, offset, 90.0);
    assert_eq!(f.state().mag_offset, [0.0; 3]);
}

#[test]
fn without_adaptation_the_inclination_keeps_its_time_constant() {
    // Still, but accelerated back and forth horizontally (3 m/s², 20 s period): slow linear
    // acceleration, which the adaptation answers with a longer time constant.
    let run_tau = |p: DecoupledParams<f64>| {
        let mut f = DecoupledFilter::<f64>::new(p).unwrap();
        for k in 0..(120.0 / DT) as usize {
            let t = k as f64 * DT;
            let a = 3.0 * (2.0 * core::f64::consts::PI * t / 20.0).sin();
            f.update([0.0; 3], [a, 0.0, G], Some([0.0, 20.0, -40.0]), DT);
        }
        f.tau_acc_in_use_s()
    };
    let p = DecoupledParams::default();
    assert!(p.inclination.adaptive && p.bias.at_rest && p.bias.in_motion);
    assert!(p.heading.reject_disturbances && p.heading.learn_sensor_offset);
    let adapted = run_tau(p);
    assert!(adapted > 2.0 * p.inclination.tau_acc_s, "{adapted}");
    let mut fixed = p;
    fixed.inclination.adaptive = false;
    assert_eq!(run_tau(fixed), p.inclination.tau_acc_s);
}
