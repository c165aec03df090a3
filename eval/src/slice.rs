//! A few seconds of BROAD trial 07 for the filter run on the target: which samples, and their
//! packed form. The firmware's build script packs them with this code, and the host twin of the
//! firmware run (`tests/broad_firmware_slice.rs`) unpacks the same bytes, so the two sides
//! cannot disagree on the data.

use crate::sample::Sample;

/// The trial file, relative to the repository root.
pub const TRIAL_FILE: &str = "examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";
/// First sample of the slice: 2 s of rest before the fast rotation starts (sample 7573).
pub const FIRST_SAMPLE: usize = 7000;
/// Samples in the slice: 7 s at 285.7 Hz.
pub const SAMPLES: usize = 2000;
/// Bytes per packed sample: 13 f32 (gyro, accelerometer, magnetometer, reference) and a flags
/// byte (bit 0: movement, bit 1: the reference is present).
pub const SAMPLE_BYTES: usize = 13 * 4 + 1;

impl Sample<f32> {
    /// The packed form (little-endian f32, then the flags byte); an absent reference packs as
    /// zeros with its flag bit clear.
    pub fn to_bytes(self) -> [u8; SAMPLE_BYTES] {
        let mut out = [0u8; SAMPLE_BYTES];
        let values = self
            .gyro_rad_s
            .iter()
            .chain(&self.acc_m_s2)
            .chain(&self.mag_ut);
        let reference = self.opt.unwrap_or([0.0; 4]);
        for (i, v) in values.chain(&reference).enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(&v.to_le_bytes());
        }
        out[SAMPLE_BYTES - 1] = u8::from(self.movement) | (u8::from(self.opt.is_some()) << 1);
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
            opt: (flags & 2 != 0).then(|| [v(9), v(10), v(11), v(12)]),
            movement: flags & 1 != 0,
        }
    }
}

/// The filter's sample period: the trial's rate as the host's f32 run converts it.
pub fn dt_s(rate_hz: f64) -> f32 {
    (1.0 / rate_hz) as f32
}
