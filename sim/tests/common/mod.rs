//! Shared test helpers: running a filter over a recording and scoring it with BROAD's metric.
//! The metric is a stand-in until the workspace's `attitude-eval` crate (the repository's one
//! metric) is a dependency here.

#![allow(dead_code)]

use attitude::ahrs::AttitudeFilter;
use attitude::UnitQuaternion;
use attitude_sim::sensors::Recording;

/// Total and inclination RMSE in degrees over the movement samples (BROAD's definitions:
/// e = q_est ⊗ q_ref⁻¹, total 2·acos|e_w|, inclination 2·acos√(e_w² + e_z²)).
pub fn rmse_deg(est: &[[f64; 4]], rec: &Recording) -> (f64, f64) {
    let (mut tot, mut inc, mut n) = (0.0, 0.0, 0usize);
    for (q, r) in est.iter().zip(&rec.rows) {
        if !r.movement {
            continue;
        }
        let (a, b) = (q, r.truth);
        // e = a ⊗ conj(b)
        let (w1, x1, y1, z1) = (a[0], a[1], a[2], a[3]);
        let (w2, x2, y2, z2) = (b[0], -b[1], -b[2], -b[3]);
        let ew = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
        let ez = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
        let t = 2.0 * ew.abs().min(1.0).acos();
        let i = 2.0 * (ew * ew + ez * ez).sqrt().min(1.0).acos();
        tot += t * t;
        inc += i * i;
        n += 1;
    }
    assert!(n > 0, "no movement sample to score");
    let f = |s: f64| (s / n as f64).sqrt().to_degrees();
    (f(tot), f(inc))
}

/// Runs `filter` over `rec` in f32 the way the BROAD judge does (start from the first
/// sample's accelerometer and magnetometer, update with every sample) and returns the
/// estimates.
pub fn run(filter: &mut dyn AttitudeFilter<f32>, rec: &Recording) -> Vec<[f64; 4]> {
    let v = |a: [f64; 3]| a.map(|x| x as f32);
    let first = rec.rows[0];
    filter
        .initialize(v(first.acc_m_s2), Some(v(first.mag_ut)))
        .expect("the first sample starts the filter");
    let dt = (1.0 / rec.rate_hz) as f32;
    rec.rows
        .iter()
        .map(|r| {
            filter.update(v(r.gyro_rad_s), v(r.acc_m_s2), Some(v(r.mag_ut)), dt);
            let q: UnitQuaternion<f32> = filter.quaternion();
            [q.q0 as f64, q.q1 as f64, q.q2 as f64, q.q3 as f64]
        })
        .collect()
}
