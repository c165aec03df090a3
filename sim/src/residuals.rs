//! What a calibrated sensor still gets wrong: the residuals that another lab's recordings carry
//! and the other profiles leave out. A sensor calibrated once, on the bench, keeps errors of
//! about the calibration's own accuracy:
//!
//! - the gyro's sensitivity and cross-axis terms, [`GYRO_SCALE`] per entry of its 3×3 matrix
//!   (a MEMS gyro's sensitivity tolerance after factory trim, and the package soldered a
//!   fraction of a degree askew): 1% of a 7 rad/s turn of 6 rad is 3.4° of heading;
//! - the accelerometer's bias, [`ACC_BIAS_M_S2`] per axis (5 mg, what a six-position
//!   calibration leaves): 0.3° of tilt;
//! - the magnetometer's soft iron, [`MAG_SOFT`] per entry of its matrix, and hard iron,
//!   [`MAG_HARD_UT`] per axis (an ellipsoid fit in one place, used in another): the field's
//!   direction off by about 1°, turning with the sensor.
//!
//! Each is drawn uniform in ± its bound, once per recording, from a stream of its own: the
//! recording with residuals has the motion, bias and noise of the one without.

use crate::rng::Rng;
use crate::v3;

/// Bound of each entry of the gyro's error matrix (sensitivity on the diagonal, cross-axis
/// off it), relative.
pub const GYRO_SCALE: f64 = 0.01;
/// Bound of the accelerometer's bias per axis, m/s².
pub const ACC_BIAS_M_S2: f64 = 0.05;
/// Bound of each entry of the magnetometer's soft-iron error matrix, relative.
pub const MAG_SOFT: f64 = 0.02;
/// Bound of the magnetometer's hard-iron residual per axis, µT.
pub const MAG_HARD_UT: f64 = 1.0;

/// The residuals of one sensor: each reading is the true one through an error matrix, plus an
/// offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Residuals {
    /// The gyro's reading is (I + this)·ω.
    pub gyro: [[f64; 3]; 3],
    /// Added to the accelerometer's reading, m/s².
    pub acc_bias_m_s2: [f64; 3],
    /// The magnetometer's reading is (I + this)·m + `mag_hard_ut`.
    pub mag_soft: [[f64; 3]; 3],
    /// Added to the magnetometer's reading, µT.
    pub mag_hard_ut: [f64; 3],
}

fn matrix(rng: &mut Rng, bound: f64) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|_| [0, 1, 2].map(|_| rng.uniform(-bound, bound)))
}

fn vector(rng: &mut Rng, bound: f64) -> [f64; 3] {
    [0, 1, 2].map(|_| rng.uniform(-bound, bound))
}

/// (I + e)·v.
fn through(e: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    let ev = e.map(|row| v3::dot(row, v));
    v3::add(v, ev)
}

impl Residuals {
    /// Residuals drawn within the bounds above.
    pub fn random(rng: &mut Rng) -> Self {
        Residuals {
            gyro: matrix(rng, GYRO_SCALE),
            acc_bias_m_s2: vector(rng, ACC_BIAS_M_S2),
            mag_soft: matrix(rng, MAG_SOFT),
            mag_hard_ut: vector(rng, MAG_HARD_UT),
        }
    }

    /// The gyro's reading of the true rate `w_rad_s`.
    pub fn gyro(&self, w_rad_s: [f64; 3]) -> [f64; 3] {
        through(&self.gyro, w_rad_s)
    }

    /// The accelerometer's reading of the true specific force `f_m_s2`.
    pub fn acc(&self, f_m_s2: [f64; 3]) -> [f64; 3] {
        v3::add(f_m_s2, self.acc_bias_m_s2)
    }

    /// The magnetometer's reading of the true field `m_ut`.
    pub fn mag(&self, m_ut: [f64; 3]) -> [f64; 3] {
        v3::add(through(&self.mag_soft, m_ut), self.mag_hard_ut)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residuals_stay_within_their_bounds_and_apply_as_stated() {
        let mut rng = Rng::new(7, 3);
        for _ in 0..100 {
            let r = Residuals::random(&mut rng);
            assert!(r.gyro.iter().flatten().all(|e| e.abs() <= GYRO_SCALE));
            assert!(r.mag_soft.iter().flatten().all(|e| e.abs() <= MAG_SOFT));
            assert!(r.acc_bias_m_s2.iter().all(|b| b.abs() <= ACC_BIAS_M_S2));
            assert!(r.mag_hard_ut.iter().all(|b| b.abs() <= MAG_HARD_UT));
        }
        let r = Residuals {
            gyro: [[0.01, 0.0, 0.0], [0.0, 0.0, 0.0], [0.002, 0.0, 0.0]],
            acc_bias_m_s2: [0.0, 0.0, 0.05],
            mag_soft: [[0.0; 3]; 3],
            mag_hard_ut: [1.0, 0.0, 0.0],
        };
        let close = |a: [f64; 3], b: [f64; 3]| v3::norm(v3::sub(a, b)) < 1e-12;
        assert!(close(r.gyro([2.0, 3.0, 4.0]), [2.02, 3.0, 4.004]));
        assert!(close(r.acc([0.0, 0.0, 9.8]), [0.0, 0.0, 9.85]));
        assert!(close(r.mag([20.0, 0.0, -40.0]), [21.0, 0.0, -40.0]));
    }
}
