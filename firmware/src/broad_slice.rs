//! A few seconds of BROAD trial 07 (`examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz`)
//! for the filter run on the target: which samples, and their packed form. Shared verbatim with
//! build.rs (which packs them) and the host test `tests/broad_firmware_slice.rs` (which runs the
//! same samples), so the two sides cannot disagree on the data.

/// The trial file, relative to the repository root.
pub const TRIAL_FILE: &str = "examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";
/// First sample of the slice: 2 s of rest before the fast rotation starts (sample 7573).
pub const FIRST_SAMPLE: usize = 7000;
/// Samples in the slice: 7 s at 285.7 Hz.
pub const SAMPLES: usize = 2000;
/// Bytes per packed sample: 13 f32 (gyro, accelerometer, magnetometer, reference) and a flags
/// byte (bit 0: movement, bit 1: the reference is present).
pub const SAMPLE_BYTES: usize = 13 * 4 + 1;

/// One sample as both sides feed it to the filter: f32, converted once from the file's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliceSample {
    /// Gyroscope, sensor frame, rad/s.
    pub gyro_rad_s: [f32; 3],
    /// Accelerometer, sensor frame, m/s².
    pub acc_m_s2: [f32; 3],
    /// Magnetometer, sensor frame, µT.
    pub mag_ut: [f32; 3],
    /// Optical reference (scalar first, sensor relative to ENU), where the markers were seen.
    pub reference: Option<[f32; 4]>,
    /// Scored by BROAD's metric.
    pub movement: bool,
}

impl SliceSample {
    /// From the trial's f64 values (rounded to nearest f32, as the host's f32 runs do).
    pub fn from_f64(
        gyro_rad_s: [f64; 3],
        acc_m_s2: [f64; 3],
        mag_ut: [f64; 3],
        reference: Option<[f64; 4]>,
        movement: bool,
    ) -> Self {
        let f = |v: f64| v as f32;
        Self {
            gyro_rad_s: gyro_rad_s.map(f),
            acc_m_s2: acc_m_s2.map(f),
            mag_ut: mag_ut.map(f),
            reference: reference.map(|q| q.map(f)),
            movement,
        }
    }

    /// The packed form (little-endian f32, then the flags byte).
    pub fn to_bytes(self) -> [u8; SAMPLE_BYTES] {
        let mut out = [0u8; SAMPLE_BYTES];
        let values = self
            .gyro_rad_s
            .iter()
            .chain(&self.acc_m_s2)
            .chain(&self.mag_ut);
        let reference = self.reference.unwrap_or([0.0; 4]);
        for (i, v) in values.chain(&reference).enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(&v.to_le_bytes());
        }
        out[SAMPLE_BYTES - 1] = u8::from(self.movement) | (u8::from(self.reference.is_some()) << 1);
        out
    }

    /// Reads the packed form back.
    pub fn from_bytes(bytes: &[u8; SAMPLE_BYTES]) -> Self {
        let v = |i: usize| {
            f32::from_le_bytes([
                bytes[4 * i],
                bytes[4 * i + 1],
                bytes[4 * i + 2],
                bytes[4 * i + 3],
            ])
        };
        let flags = bytes[SAMPLE_BYTES - 1];
        Self {
            gyro_rad_s: [v(0), v(1), v(2)],
            acc_m_s2: [v(3), v(4), v(5)],
            mag_ut: [v(6), v(7), v(8)],
            reference: (flags & 2 != 0).then(|| [v(9), v(10), v(11), v(12)]),
            movement: flags & 1 != 0,
        }
    }
}

/// The filter's sample period: the trial's rate as the host's f32 run converts it.
pub fn dt_s(rate_hz: f64) -> f32 {
    (1.0 / rate_hz) as f32
}
