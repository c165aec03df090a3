//! The reference-vector check, shared word for word by the firmware and the host test
//! `tests/robustness_firmware_parity.rs` (which includes this file with `#[path]`), so that both
//! run the same calls in the same order and their result checksums can be compared bit for bit.
//!
//! Depends on `core` and `attitude` only: no allocation, no formatting, no I/O.

use attitude::{Math, Quaternion, Real};

/// Pitch accuracy everywhere, radians (f32 result against the f64 scipy reference).
pub const PITCH_TOL_RAD: f64 = 2e-6;
/// Roll, heading and yaw accuracy where |pitch| ≤ [`FAR_FROM_LOCK_RAD`], radians.
pub const ANGLE_TOL_RAD: f64 = 3e-6;
/// Rotation rebuilt from the angles against the input, radians.
pub const ROUND_TRIP_TOL_RAD: f64 = 3e-6;
/// 85°: beyond it roll and yaw are ill-conditioned and only the round trip is checked.
pub const FAR_FROM_LOCK_RAD: f64 = 85.0 * core::f64::consts::PI / 180.0;
/// ANO's inverse divides by c = |cos(roll)·cos(pitch)|; its round trip is checked where c is at
/// least cos 85°, the same margin from the singularity as the angle checks use ...
pub const ANO_INVERSE_MIN_COND: f64 = 0.087_155_742_747_658_17;
/// ... and bounded by this over c (error amplification 1/c; the worst seen is 4.3e-7 / c).
/// Unit input only: ANO's `1 − 2(…)` terms are not homogeneous, so a scaled q has other angles.
pub const ANO_ROUND_TRIP_TOL_TIMES_COND: f64 = 1e-6;

/// The firmware stores reference angles as round(angle · 2^29) in an i32 (build.rs), a
/// quantization error of at most 2^-30 rad; the host test quantizes the same way, so both sides
/// check exactly the same numbers.
pub const ANGLE_UNITS_PER_RAD: f64 = (1u64 << 29) as f64;

/// An angle from its stored i32 form.
pub fn dequantize_angle(units: i32) -> f64 {
    f64::from(units) / ANGLE_UNITS_PER_RAD
}

/// One reference row: an f32 quaternion and the scipy angles (f64, radians) for it.
#[derive(Clone, Copy, Debug)]
pub struct Row<'a> {
    /// The generator's kind label (`uniform`, `lock_zyx`, ...).
    pub kind: &'a str,
    /// q0..q3, scalar first.
    pub q: [f32; 4],
    /// Heading Ψ, pitch θ, roll γ.
    pub textbook: [f64; 3],
    /// Roll φ, pitch θ, yaw ψ.
    pub zyx: [f64; 3],
    /// ANO roll, pitch, yaw.
    pub ano: [f64; 3],
}

/// Which checks a row failed (a bit each); 0 means it passed.
pub mod fail {
    /// Textbook pitch off by more than the pitch bound.
    pub const TEXTBOOK_PITCH: u16 = 1 << 0;
    /// Textbook heading or roll off (|pitch| ≤ 85°).
    pub const TEXTBOOK_ANGLES: u16 = 1 << 1;
    /// Textbook angles do not rebuild the rotation.
    pub const TEXTBOOK_ROUND_TRIP: u16 = 1 << 2;
    /// Z-Y-X pitch off.
    pub const ZYX_PITCH: u16 = 1 << 3;
    /// Z-Y-X roll or yaw off (|pitch| ≤ 85°).
    pub const ZYX_ANGLES: u16 = 1 << 4;
    /// Z-Y-X angles do not rebuild the rotation.
    pub const ZYX_ROUND_TRIP: u16 = 1 << 5;
    /// ANO angles off (|pitch| ≤ 85°).
    pub const ANO_ANGLES: u16 = 1 << 6;
    /// ANO angles do not rebuild the rotation (where its inverse is well conditioned).
    pub const ANO_ROUND_TRIP: u16 = 1 << 7;
    /// The DCM → quaternion conversion does not give back the rotation.
    pub const DCM_ROUND_TRIP: u16 = 1 << 8;
    /// Normalization did not give a unit quaternion of the same rotation.
    pub const NORMALIZE: u16 = 1 << 9;
    /// A result was NaN or infinite.
    pub const NON_FINITE: u16 = 1 << 10;
}

/// 64-bit FNV-1a over the bit patterns of f32 results.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv(pub u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    /// Mixes in the four bytes of `x.to_bits()`, little end first.
    pub fn add(&mut self, x: f32) {
        for byte in x.to_bits().to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// Mixes in several values in order.
    pub fn add_all(&mut self, xs: &[f32]) {
        for &x in xs {
            self.add(x);
        }
    }
}

/// One checksum per family of results, so that a mismatch says where it is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Checksums {
    /// `to_textbook_euler` angles.
    pub textbook: Fnv,
    /// `to_zyx_euler` angles.
    pub zyx: Fnv,
    /// `to_ano_euler` angles.
    pub ano: Fnv,
    /// The quaternions rebuilt by the three `to_quaternion` (from_euler) conversions.
    pub from_euler: Fnv,
    /// The nine elements of `to_dcm`.
    pub dcm: Fnv,
    /// `Dcm::try_to_quaternion` of that matrix.
    pub dcm_to_quaternion: Fnv,
    /// `try_normalize` of the input.
    pub normalize: Fnv,
}

impl Checksums {
    /// (name, value) pairs in a fixed order, for printing and comparing.
    pub fn named(&self) -> [(&'static str, u64); 7] {
        [
            ("textbook", self.textbook.0),
            ("zyx", self.zyx.0),
            ("ano", self.ano.0),
            ("from_euler", self.from_euler.0),
            ("dcm", self.dcm.0),
            ("dcm_to_quaternion", self.dcm_to_quaternion.0),
            ("normalize", self.normalize.0),
        ]
    }
}

/// |a − b| for two angles in [−π, π], taken modulo 2π (π and −π are 0 apart).
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    if d > core::f64::consts::PI {
        core::f64::consts::TAU - d
    } else {
        d
    }
}

fn widen(q: &Quaternion<f32>) -> Quaternion<f64> {
    Quaternion::new(q.q0.to_f64(), q.q1.to_f64(), q.q2.to_f64(), q.q3.to_f64())
}

/// The rotation angle between two f32 quaternions, evaluated in f64 (reference backend).
pub fn rotation_error(a: &Quaternion<f32>, b: &Quaternion<f32>) -> f64 {
    widen(a).angle_to_with::<attitude::Libm>(&widen(b))
}

fn finite(xs: &[f32]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// Runs one row through every order with backend `M`, folds every f32 result into `sums`, and
/// returns the failed checks (a [`fail`] bit mask, 0 when all passed).
pub fn check_row<M: Math<f32>>(row: &Row<'_>, sums: &mut Checksums) -> u16 {
    let mut failed = 0u16;
    let [a, b, c, d] = row.q;
    let q = Quaternion::new(a, b, c, d);

    let tb = q.to_textbook_euler_with::<M>();
    let tb_out = [tb.heading_rad, tb.pitch_rad, tb.roll_rad];
    sums.textbook.add_all(&tb_out);
    let zyx = q.to_zyx_euler_with::<M>();
    let zyx_out = [zyx.roll_rad, zyx.pitch_rad, zyx.yaw_rad];
    sums.zyx.add_all(&zyx_out);
    let ano = q.to_ano_euler_with::<M>();
    let ano_out = [ano.roll_rad, ano.pitch_rad, ano.yaw_rad];
    sums.ano.add_all(&ano_out);

    let tb_q = tb.to_quaternion_with::<M>();
    let zyx_q = zyx.to_quaternion_with::<M>();
    let ano_q = ano.to_quaternion_with::<M>();
    for r in [tb_q, zyx_q, ano_q] {
        sums.from_euler.add_all(&r.to_array());
    }

    let dcm = q.to_dcm();
    for row in dcm.rows {
        sums.dcm.add_all(&row);
    }
    // The homogeneous DCM is |q|² times a rotation; Shepperd's method expects a rotation, so
    // convert the DCM of the normalized input (what firmware would hold).
    let unit = q.try_normalize_with::<M>();
    let dcm_q = unit.map(|u| u.to_dcm().try_to_quaternion_with::<M>());
    match (unit, dcm_q) {
        (Ok(u), Ok(Ok(back))) => {
            sums.normalize.add_all(&u.to_array());
            sums.dcm_to_quaternion.add_all(&back.to_array());
            if rotation_error(&back, &q) > ROUND_TRIP_TOL_RAD {
                failed |= fail::DCM_ROUND_TRIP;
            }
            let n = widen(&u).norm_squared();
            if (n - 1.0).abs() > 4.0 * f64::from(f32::EPSILON) || rotation_error(&u, &q) > 1e-6 {
                failed |= fail::NORMALIZE;
            }
        }
        // Every reference quaternion is finite and nonzero.
        _ => failed |= fail::NORMALIZE | fail::DCM_ROUND_TRIP,
    }

    let outputs_finite = finite(&tb_out)
        && finite(&zyx_out)
        && finite(&ano_out)
        && finite(&tb_q.to_array())
        && finite(&zyx_q.to_array())
        && finite(&ano_q.to_array());
    if !outputs_finite {
        failed |= fail::NON_FINITE;
    }

    let far_from_lock_tb = row.textbook[1].abs() <= FAR_FROM_LOCK_RAD;
    if (f64::from(tb.pitch_rad) - row.textbook[1]).abs() > PITCH_TOL_RAD {
        failed |= fail::TEXTBOOK_PITCH;
    }
    if far_from_lock_tb
        && (angle_diff(f64::from(tb.heading_rad), row.textbook[0]) > ANGLE_TOL_RAD
            || angle_diff(f64::from(tb.roll_rad), row.textbook[2]) > ANGLE_TOL_RAD)
    {
        failed |= fail::TEXTBOOK_ANGLES;
    }
    if rotation_error(&tb_q, &q) > ROUND_TRIP_TOL_RAD {
        failed |= fail::TEXTBOOK_ROUND_TRIP;
    }

    let far_from_lock_zyx = row.zyx[1].abs() <= FAR_FROM_LOCK_RAD;
    if (f64::from(zyx.pitch_rad) - row.zyx[1]).abs() > PITCH_TOL_RAD {
        failed |= fail::ZYX_PITCH;
    }
    if far_from_lock_zyx
        && (angle_diff(f64::from(zyx.roll_rad), row.zyx[0]) > ANGLE_TOL_RAD
            || angle_diff(f64::from(zyx.yaw_rad), row.zyx[2]) > ANGLE_TOL_RAD)
    {
        failed |= fail::ZYX_ANGLES;
    }
    if rotation_error(&zyx_q, &q) > ROUND_TRIP_TOL_RAD {
        failed |= fail::ZYX_ROUND_TRIP;
    }

    if row.ano[1].abs() <= FAR_FROM_LOCK_RAD
        && (0..3).any(|i| angle_diff(f64::from(ano_out[i]), row.ano[i]) > ANGLE_TOL_RAD)
    {
        failed |= fail::ANO_ANGLES;
    }
    let cond = (libm_cos(row.ano[0]) * libm_cos(row.ano[1])).abs();
    let unit_input = (widen(&q).norm_squared() - 1.0).abs() <= 1e-6;
    if unit_input
        && cond >= ANO_INVERSE_MIN_COND
        && rotation_error(&ano_q, &q) * cond > ANO_ROUND_TRIP_TOL_TIMES_COND
    {
        failed |= fail::ANO_ROUND_TRIP;
    }
    failed
}

/// cos in f64 through the crate's reference backend (no `std` here).
fn libm_cos(x: f64) -> f64 {
    <attitude::Libm as Math<f64>>::sin_cos(x).1
}

/// Pass/fail counts over many rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Rows with every check passed.
    pub passed: u32,
    /// Rows with at least one failed check.
    pub failed: u32,
    /// The union of all failure bits seen.
    pub failed_checks: u16,
}

impl Tally {
    /// Counts one row's [`check_row`] result.
    pub fn count(&mut self, failed_checks: u16) {
        if failed_checks == 0 {
            self.passed += 1;
        } else {
            self.failed += 1;
            self.failed_checks |= failed_checks;
        }
    }
}
