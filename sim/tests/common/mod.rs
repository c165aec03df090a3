//! Shared test helpers: running a filter over a recording and scoring it with BROAD's metric
//! (attitude-eval's, the repository's one metric).

#![allow(dead_code)]

use attitude::ahrs::AttitudeFilter;
use attitude::UnitQuaternion;
use attitude_sim::sensors::Recording;

/// Total and inclination RMSE in degrees over the movement samples (BROAD's metric).
pub fn rmse_deg(est: &[[f64; 4]], rec: &Recording) -> (f64, f64) {
    let pairs = est
        .iter()
        .zip(&rec.rows)
        .filter(|(_, r)| r.movement)
        .map(|(q, r)| (*q, r.truth));
    let r = attitude_eval::metric::rmse(pairs).expect("movement samples with valid estimates");
    (r.total_deg, r.inclination_deg)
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
