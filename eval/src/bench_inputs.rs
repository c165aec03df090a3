//! The fixed benchmark input set, shared by the root bench `benches/orders.rs`, the peer
//! benches in `peers/benches/` and `peers/examples/instr_count.rs`.
//!
//! 1280 unit `f32` quaternions, generated deterministically (no file, no randomness at run
//! time): 1024 uniform on the unit 3-sphere (Shoemake's subgroup algorithm driven by
//! SplitMix64 with seed 0x0A77_17DE) followed by 256 near gimbal lock (Z-Y-X pitch
//! ±(90° − 10^-k°), k = 0…7, with yaw and roll from the same generator), so branchy
//! implementations pay for their lock handling in proportion. The first quaternion is
//! printed by the `inputs_are_the_documented_set` test of `peers/tests/backend_peers.rs`.

/// Number of quaternions in the set.
pub const N: usize = 1280;

struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1) with 53 random bits.
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The set as `[q0, q1, q2, q3]` (scalar first), each normalized in f64 and rounded to f32.
pub fn quaternions() -> Vec<[f32; 4]> {
    use std::f64::consts::TAU;
    let mut rng = SplitMix64(0x0a77_17de);
    let mut out = Vec::with_capacity(N);
    for _ in 0..1024 {
        let (u1, u2, u3) = (rng.unit(), rng.unit(), rng.unit());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let q = [
            a * (TAU * u2).sin(),
            a * (TAU * u2).cos(),
            b * (TAU * u3).sin(),
            b * (TAU * u3).cos(),
        ];
        out.push(q.map(|c| c as f32));
    }
    for i in 0..256i32 {
        let k = i % 8;
        let sign = if (i / 8) % 2 == 0 { 1.0 } else { -1.0 };
        let pitch = sign * (90.0 - 10f64.powi(-k)).to_radians();
        let yaw = (rng.unit() - 0.5) * TAU;
        let roll = (rng.unit() - 0.5) * TAU;
        // q = qz(yaw) ⊗ qy(pitch) ⊗ qx(roll), the Z-Y-X sequence.
        let (sy, cy) = (0.5 * yaw).sin_cos();
        let (sp, cp) = (0.5 * pitch).sin_cos();
        let (sr, cr) = (0.5 * roll).sin_cos();
        let q = [
            cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
        ];
        out.push(q.map(|c| c as f32));
    }
    out
}

/// Z-Y-X Euler angles (roll, pitch, yaw) of the set, for the `from_euler` benchmarks.
pub fn zyx_angles() -> Vec<[f32; 3]> {
    quaternions()
        .iter()
        .map(|q| {
            let [w, x, y, z] = q.map(f64::from);
            let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
            let pitch = (2.0 * (w * y - x * z)).clamp(-1.0, 1.0).asin();
            let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
            [roll as f32, pitch as f32, yaw as f32]
        })
        .collect()
}
