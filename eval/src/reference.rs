//! The reference-vector check, one code for the firmware and the host test
//! `tests/robustness_firmware_parity.rs`, so that both run the same calls in the same order and
//! their result checksums can be compared bit for bit.
//!
//! Depends on `core` and `attitude` only: no allocation, no formatting, no I/O.

use attitude::{Math, Quaternion, Real};

/// 85°: beyond it roll and yaw are ill-conditioned and only pitch and the round trip are checked.
pub const FAR_FROM_LOCK_RAD: f64 = 85.0 * core::f64::consts::PI / 180.0;
/// ANO's inverse divides by c = |cos(roll)·cos(pitch)|; its round trip is checked where c is at
/// least cos 85°, the same margin from the singularity as the angle checks use, and bounded by
/// [`Bounds::ano_round_trip_times_cond`] / c (the error grows like 1/c). Unit input only: ANO's
/// `1 − 2(…)` terms are not homogeneous, so a scaled q has other ANO angles.
pub const ANO_INVERSE_MIN_COND: f64 = 0.087_155_742_747_658_17;

/// The accuracy one backend is held to, radians unless stated (f32 results against the f64
/// scipy reference computed from the same f32 input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Textbook and Z-Y-X pitch, everywhere.
    pub pitch: f64,
    /// Textbook heading/roll, Z-Y-X roll/yaw and all three ANO angles, where |pitch| ≤ 85°.
    pub angles: f64,
    /// Rotation rebuilt from the textbook or Z-Y-X angles (`to_quaternion`) against the input.
    pub round_trip: f64,
    /// ANO round trip error times c (see [`ANO_INVERSE_MIN_COND`]).
    pub ano_round_trip_times_cond: f64,
    /// `Dcm::try_to_quaternion` of the normalized input's DCM against the input.
    pub dcm_round_trip: f64,
    /// | |q/|q||² − 1 | after `try_normalize` (dimensionless).
    pub normalize_norm: f64,
}

/// A backend's [`Bounds`]; implemented here for every backend the firmware runs.
pub trait Bounded {
    /// The bounds this backend is checked against.
    const BOUNDS: Bounds;
}

/// The reference backend: the host tests' bounds (tests/reference_vectors.rs).
impl Bounded for attitude::Libm {
    const BOUNDS: Bounds = Bounds {
        pitch: 2e-6,
        angles: 3e-6,
        round_trip: 3e-6,
        // Worst seen 4.3e-7.
        ano_round_trip_times_cond: 1e-6,
        dcm_round_trip: 3e-6,
        normalize_norm: 4.0 * f32::EPSILON as f64,
    };
}

/// The crate's fast f32 kernels, held to the same bounds as the reference backend (worst seen:
/// ANO angles 2.4e-6, everything else below 5e-7).
impl Bounded for attitude::Fast {
    const BOUNDS: Bounds = <attitude::Libm as Bounded>::BOUNDS;
}

/// The `micromath` crate as it is (documented: atan2 within 0.002 rad, sqrt within about 5 %).
/// These bounds are the worst errors measured on the reference file with some margin, a guard
/// against regressions rather than an accuracy claim; the worst seen are in the comments.
impl Bounded for attitude::Micromath {
    const BOUNDS: Bounds = Bounds {
        // 0.029
        pitch: 0.04,
        // ANO 0.018; textbook and Z-Y-X 0.0028
        angles: 0.025,
        // 0.031
        round_trip: 0.04,
        // 0.017
        ano_round_trip_times_cond: 0.025,
        // 0.15: Shepperd divides by a square root that micromath gets up to 5 % wrong.
        dcm_round_trip: 0.2,
        // 0.066
        normalize_norm: 0.1,
    };
}

/// The firmware stores reference angles as round(angle · 2^29) in an i32 (`firmware/build.rs`), a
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
    /// Normalization did not give a unit quaternion.
    pub const NORMALIZE: u16 = 1 << 9;
    /// A result was NaN or infinite, or a conversion of good input failed.
    pub const NON_FINITE: u16 = 1 << 10;
}

/// The errors of one row (or the worst over many), in the units of [`Bounds`]; a check that does
/// not apply to a row leaves its entry 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Errors {
    /// Textbook pitch.
    pub textbook_pitch: f64,
    /// Textbook heading and roll (|pitch| ≤ 85°).
    pub textbook_angles: f64,
    /// Textbook round trip.
    pub textbook_round_trip: f64,
    /// Z-Y-X pitch.
    pub zyx_pitch: f64,
    /// Z-Y-X roll and yaw (|pitch| ≤ 85°).
    pub zyx_angles: f64,
    /// Z-Y-X round trip.
    pub zyx_round_trip: f64,
    /// ANO angles (|pitch| ≤ 85°).
    pub ano_angles: f64,
    /// ANO round trip times c.
    pub ano_round_trip_times_cond: f64,
    /// DCM → quaternion round trip.
    pub dcm_round_trip: f64,
    /// | |u|² − 1 | of the normalized input.
    pub normalize_norm: f64,
    /// A NaN or infinite result, or an `Err` for good input.
    pub non_finite: bool,
}

impl Errors {
    /// The checks that exceed `b`, as a [`fail`] mask.
    pub fn failed(&self, b: &Bounds) -> u16 {
        let mut f = 0;
        let mut flag = |err: f64, bound: f64, bit: u16| {
            // A NaN error fails too.
            if err.is_nan() || err > bound {
                f |= bit;
            }
        };
        flag(self.textbook_pitch, b.pitch, fail::TEXTBOOK_PITCH);
        flag(self.textbook_angles, b.angles, fail::TEXTBOOK_ANGLES);
        flag(
            self.textbook_round_trip,
            b.round_trip,
            fail::TEXTBOOK_ROUND_TRIP,
        );
        flag(self.zyx_pitch, b.pitch, fail::ZYX_PITCH);
        flag(self.zyx_angles, b.angles, fail::ZYX_ANGLES);
        flag(self.zyx_round_trip, b.round_trip, fail::ZYX_ROUND_TRIP);
        flag(self.ano_angles, b.angles, fail::ANO_ANGLES);
        flag(
            self.ano_round_trip_times_cond,
            b.ano_round_trip_times_cond,
            fail::ANO_ROUND_TRIP,
        );
        flag(self.dcm_round_trip, b.dcm_round_trip, fail::DCM_ROUND_TRIP);
        flag(self.normalize_norm, b.normalize_norm, fail::NORMALIZE);
        if self.non_finite {
            f |= fail::NON_FINITE;
        }
        f
    }

    /// The entry-wise worst of `self` and `other` (NaN counts as worst).
    pub fn worst(&mut self, other: &Errors) {
        let pairs = [
            (&mut self.textbook_pitch, other.textbook_pitch),
            (&mut self.textbook_angles, other.textbook_angles),
            (&mut self.textbook_round_trip, other.textbook_round_trip),
            (&mut self.zyx_pitch, other.zyx_pitch),
            (&mut self.zyx_angles, other.zyx_angles),
            (&mut self.zyx_round_trip, other.zyx_round_trip),
            (&mut self.ano_angles, other.ano_angles),
            (
                &mut self.ano_round_trip_times_cond,
                other.ano_round_trip_times_cond,
            ),
            (&mut self.dcm_round_trip, other.dcm_round_trip),
            (&mut self.normalize_norm, other.normalize_norm),
        ];
        for (mine, theirs) in pairs {
            // Keep the larger; a NaN on either side wins, so it is never hidden.
            if mine.is_nan() || theirs.is_nan() || *mine < theirs {
                *mine = theirs;
            }
        }
        self.non_finite |= other.non_finite;
    }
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
    widen(a).with_math::<attitude::Libm>().angle_to(&widen(b))
}

fn finite(xs: &[f32]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// Runs one row through every order with backend `M`, folds every f32 result into `sums`, and
/// returns the failed checks (a [`fail`] bit mask, 0 when all passed).
pub fn check_row<M: Math<f32> + Bounded>(row: &Row<'_>, sums: &mut Checksums) -> u16 {
    row_errors::<M>(row, sums).failed(&M::BOUNDS)
}

/// Runs one row through every order with backend `M`, folds every f32 result into `sums`, and
/// returns its errors.
pub fn row_errors<M: Math<f32>>(row: &Row<'_>, sums: &mut Checksums) -> Errors {
    let mut e = Errors::default();
    let [a, b, c, d] = row.q;
    let q = Quaternion::new(a, b, c, d);

    let tb = q.with_math::<M>().to_textbook_euler();
    let tb_out = [tb.heading_rad, tb.pitch_rad, tb.roll_rad];
    sums.textbook.add_all(&tb_out);
    let zyx = q.with_math::<M>().to_zyx_euler();
    let zyx_out = [zyx.roll_rad, zyx.pitch_rad, zyx.yaw_rad];
    sums.zyx.add_all(&zyx_out);
    let ano = q.with_math::<M>().to_ano_euler();
    let ano_out = [ano.roll_rad, ano.pitch_rad, ano.yaw_rad];
    sums.ano.add_all(&ano_out);

    let tb_q = tb.with_math::<M>().to_quaternion();
    let zyx_q = zyx.with_math::<M>().to_quaternion();
    let ano_q = ano.with_math::<M>().to_quaternion();
    for r in [tb_q, zyx_q, ano_q] {
        sums.from_euler.add_all(&r.to_array());
    }

    let dcm = q.to_dcm();
    for row in dcm.rows {
        sums.dcm.add_all(&row);
    }
    // The homogeneous DCM is |q|² times a rotation; Shepperd's method expects a rotation, so
    // convert the DCM of the normalized input (what firmware would hold).
    let unit = q.with_math::<M>().try_normalize();
    let dcm_q = unit.map(|u| u.to_dcm().with_math::<M>().try_to_quaternion());
    match (unit, dcm_q) {
        (Ok(u), Ok(Ok(back))) => {
            sums.normalize.add_all(&u.to_array());
            sums.dcm_to_quaternion.add_all(&back.to_array());
            e.dcm_round_trip = rotation_error(&back, &q);
            e.normalize_norm = (widen(&u).norm_squared() - 1.0).abs();
            e.non_finite |= !(finite(&u.to_array()) && finite(&back.to_array()));
        }
        // Every reference quaternion is finite and nonzero.
        _ => e.non_finite = true,
    }

    e.non_finite |= !(finite(&tb_out)
        && finite(&zyx_out)
        && finite(&ano_out)
        && finite(&tb_q.to_array())
        && finite(&zyx_q.to_array())
        && finite(&ano_q.to_array()));

    e.textbook_pitch = (f64::from(tb.pitch_rad) - row.textbook[1]).abs();
    if row.textbook[1].abs() <= FAR_FROM_LOCK_RAD {
        e.textbook_angles = angle_diff(f64::from(tb.heading_rad), row.textbook[0])
            .max(angle_diff(f64::from(tb.roll_rad), row.textbook[2]));
    }
    e.textbook_round_trip = rotation_error(&tb_q, &q);

    e.zyx_pitch = (f64::from(zyx.pitch_rad) - row.zyx[1]).abs();
    if row.zyx[1].abs() <= FAR_FROM_LOCK_RAD {
        e.zyx_angles = angle_diff(f64::from(zyx.roll_rad), row.zyx[0])
            .max(angle_diff(f64::from(zyx.yaw_rad), row.zyx[2]));
    }
    e.zyx_round_trip = rotation_error(&zyx_q, &q);

    if row.ano[1].abs() <= FAR_FROM_LOCK_RAD {
        for (got, want) in ano_out.iter().zip(row.ano) {
            e.ano_angles = e.ano_angles.max(angle_diff(f64::from(*got), want));
        }
    }
    let cond = (libm_cos(row.ano[0]) * libm_cos(row.ano[1])).abs();
    let unit_input = (widen(&q).norm_squared() - 1.0).abs() <= 1e-6;
    if unit_input && cond >= ANO_INVERSE_MIN_COND {
        e.ano_round_trip_times_cond = rotation_error(&ano_q, &q) * cond;
    }
    e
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
