//! One BROAD sample, the one struct every side uses: the host loader fills `Sample<f64>` from
//! the file, and the firmware run and its host twin feed `Sample<f32>` to the filter.

/// The columns of a BROAD trial CSV, in the order the converter writes them.
pub const COLUMNS: [&str; 14] = [
    "gyr_x", "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z", "mag_x", "mag_y", "mag_z", "opt_w",
    "opt_x", "opt_y", "opt_z", "movement",
];

/// BROAD's sampling rate in Hz (2000 Hz / 7), used when a file does not state one.
pub const DEFAULT_RATE_HZ: f64 = 285.714_285_7;

/// One sample of a trial, in the scalar type `F` (`f64` as loaded, `f32` as firmware sees it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<F = f64> {
    /// Gyroscope, sensor frame, rad/s.
    pub gyro_rad_s: [F; 3],
    /// Accelerometer, sensor frame, m/s² (+g on z when flat).
    pub acc_m_s2: [F; 3],
    /// Magnetometer, sensor frame, µT.
    pub mag_ut: [F; 3],
    /// Optical reference, scalar first, sensor relative to ENU; `None` where markers were lost.
    pub opt: Option<[F; 4]>,
    /// Part of the movement phase (the only samples the metric scores).
    pub movement: bool,
}

impl Sample<f64> {
    /// `true` when every gyro, accelerometer and magnetometer value is finite.
    pub fn is_finite(&self) -> bool {
        self.gyro_rad_s
            .iter()
            .chain(&self.acc_m_s2)
            .chain(&self.mag_ut)
            .all(|x| x.is_finite())
    }

    /// Every value rounded to the nearest `f32`, as the host's f32 runs convert them.
    pub fn to_f32(&self) -> Sample<f32> {
        let f = |v: f64| v as f32;
        Sample {
            gyro_rad_s: self.gyro_rad_s.map(f),
            acc_m_s2: self.acc_m_s2.map(f),
            mag_ut: self.mag_ut.map(f),
            opt: self.opt.map(|q| q.map(f)),
            movement: self.movement,
        }
    }
}
