//! The floating-point scalar the crate is generic over: `f32` (firmware) and `f64` (host reference).
//!
//! Only exact IEEE operations live here (arithmetic, comparisons, bit tricks). Everything that
//! rounds differently per implementation (sqrt, atan2, asin, sin/cos) goes through a
//! [`Math`](crate::Math) backend instead, so one test run can compare backends.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::math::{Fast, Libm, Math};

/// What only the crate's own kernels use: kept out of [`Real`]'s public surface, and it seals
/// `Real` to `f32` and `f64`.
pub(crate) mod sealed {
    /// Bit-level helpers and the constants of the kernels, as associated consts so that no
    /// per-sample code converts an `f64` literal at run time (a debug Cortex-M4F build would
    /// call a soft-double routine for it).
    pub trait Sealed: Sized {
        /// For a finite, nonzero `m`: a power of two `s` with `m·s` in [1, 2), or `None` when
        /// `m` is zero, subnormal or not finite. Multiplying by `s` is exact, so rescaling by it
        /// never changes an angle.
        fn recip_pow2(m: Self) -> Option<Self>;
        /// 2^64, used to lift subnormal values into the normal range exactly.
        const TWO_POW_64: Self;
        /// 2^-40 and 2^40: inside, no product the crate forms from |q|² (up to ε²·|q|⁴ in the
        /// Euler kernel) can overflow or lose precision to underflow, in `f32` or `f64`.
        const SAFE_NORM_SQUARED_MIN: Self;
        /// See [`Sealed::SAFE_NORM_SQUARED_MIN`].
        const SAFE_NORM_SQUARED_MAX: Self;
        /// 360.
        const FULL_TURN_DEG: Self;
        /// 180.
        const HALF_TURN_DEG: Self;
        /// 1e-3, [`Dcm::ROTATION_TOLERANCE`](crate::Dcm::ROTATION_TOLERANCE).
        const ROTATION_TOLERANCE: Self;
        /// The θ² below which the rotation-vector exponential uses its series: where the first
        /// omitted terms (θ⁸/10321920 and θ⁶/322560 relative) stay below ε/2.
        const ROTATION_VECTOR_SERIES_MAX_SQUARED: Self;
        /// The t² below which the rotation angle 2·atan(t) uses the series t − t³/3 + t⁵/5:
        /// where the first omitted term (t⁶/7 relative) stays below ε/2.
        const ATAN_SERIES_MAX_SQUARED: Self;
        /// 1e-6: a stored quaternion with ||q|² − 1| within this (||q| − 1| ≤ 5e-7, inside
        /// `UnitQuaternion::NORM_TOLERANCE`) is read back as it is.
        const STORED_UNIT_NORM_SQUARED_TOLERANCE: Self;
    }
}

/// A floating-point scalar: implemented for `f32` and `f64` only (the trait is sealed).
///
/// ```
/// use attitude::Real;
/// fn half<F: Real>(x: F) -> F { x * F::HALF }
/// assert_eq!(half(3.0f32), 1.5);
/// assert_eq!(half(3.0f64), 1.5);
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Default
    + Debug
    + Display
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// The backend the plain methods use: [`Fast`] for `f32` (pure-f32 kernels, nothing that a
    /// Cortex-M4F would emulate in software), [`Libm`] for `f64` (reference accuracy). Fixed
    /// per type, so no cargo feature of any crate in a build changes it; pick another backend
    /// per call with [`WithMath`](crate::WithMath).
    type DefaultMath: Math<Self>;

    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 0.5.
    const HALF: Self;
    /// π.
    const PI: Self;
    /// π/2.
    const FRAC_PI_2: Self;
    /// 2π.
    const TAU: Self;
    /// Machine epsilon: the gap between 1 and the next representable value.
    const EPSILON: Self;
    /// Degrees per radian, 180/π.
    const DEG_PER_RAD: Self;
    /// Radians per degree, π/180.
    const RAD_PER_DEG: Self;

    /// Converts from `f64`, rounding to nearest.
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64` (exact for both implementations).
    fn to_f64(self) -> f64;
    /// Converts a count, rounding to nearest; one hardware instruction on an FPU, never
    /// through `f64` (which the Cortex-M4F would emulate in software).
    fn from_u32(n: u32) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `true` unless NaN or ±∞.
    fn is_finite(self) -> bool;
    /// `true` for NaN.
    fn is_nan(self) -> bool;
    /// The larger of two values; NaN loses against a number.
    fn max(self, other: Self) -> Self;
    /// The smaller of two values; NaN loses against a number.
    fn min(self, other: Self) -> Self;
    /// Magnitude of `self` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
}

/// `0 < x < ∞` (false for NaN), in two float comparisons: x − x is 0 exactly for every finite
/// x and NaN for ±∞ and NaN. Written as `x > 0 && x.is_finite()`, the two tests are merged by
/// LLVM into a class test that a Cortex-M4F evaluates with about 20 integer instructions.
#[inline]
#[allow(clippy::eq_op)] // x − x is the point: it is not 0 for ±∞ and NaN.
pub(crate) fn positive_finite<F: Real>(x: F) -> bool {
    x > F::ZERO && x - x == F::ZERO
}

impl Real for f32 {
    type DefaultMath = Fast;
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const TWO: Self = 2.0;
    const HALF: Self = 0.5;
    const PI: Self = core::f32::consts::PI;
    const FRAC_PI_2: Self = core::f32::consts::FRAC_PI_2;
    const TAU: Self = core::f32::consts::TAU;
    const EPSILON: Self = f32::EPSILON;
    const DEG_PER_RAD: Self = (180.0f64 / core::f64::consts::PI) as f32;
    const RAD_PER_DEG: Self = (core::f64::consts::PI / 180.0f64) as f32;

    #[inline]
    fn from_f64(v: f64) -> Self {
        v as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline]
    fn from_u32(n: u32) -> Self {
        n as f32
    }
    #[inline]
    fn abs(self) -> Self {
        f32::from_bits(self.to_bits() & 0x7fff_ffff)
    }
    #[inline]
    fn is_finite(self) -> bool {
        self.to_bits() & 0x7f80_0000 != 0x7f80_0000
    }
    #[inline]
    fn is_nan(self) -> bool {
        f32::is_nan(self)
    }
    #[inline]
    fn max(self, other: Self) -> Self {
        f32::max(self, other)
    }
    #[inline]
    fn min(self, other: Self) -> Self {
        f32::min(self, other)
    }
    #[inline]
    fn copysign(self, sign: Self) -> Self {
        f32::from_bits((self.to_bits() & 0x7fff_ffff) | (sign.to_bits() & 0x8000_0000))
    }
}

/// The kernel constants whose value is the same number in `f32` and `f64`.
macro_rules! same_in_both_precisions {
    () => {
        const TWO_POW_64: Self = 18_446_744_073_709_551_616.0;
        const SAFE_NORM_SQUARED_MIN: Self = 1.0 / 1_099_511_627_776.0; // 2^-40, exact
        const SAFE_NORM_SQUARED_MAX: Self = 1_099_511_627_776.0; // 2^40
        const FULL_TURN_DEG: Self = 360.0;
        const HALF_TURN_DEG: Self = 180.0;
        const ROTATION_TOLERANCE: Self = 1e-3;
        const STORED_UNIT_NORM_SQUARED_TOLERANCE: Self = 1e-6;
    };
}

impl sealed::Sealed for f32 {
    same_in_both_precisions!();
    const ROTATION_VECTOR_SERIES_MAX_SQUARED: Self = 0.25; // θ < 0.5 rad
    const ATAN_SERIES_MAX_SQUARED: Self = 4e-3; // t < 0.063: angles below 0.126 rad
    #[inline]
    fn recip_pow2(m: Self) -> Option<Self> {
        let exp = ((m.to_bits() >> 23) & 0xff) as i32;
        if exp == 0 || exp == 0xff {
            return None;
        }
        // m = 1.f · 2^(exp − 127); s = 2^(127 − exp), which is 2^-127 (a subnormal, still an
        // exact power of two) at the very top of the range.
        let e = 127 - (exp - 127);
        Some(if e >= 1 {
            f32::from_bits((e as u32) << 23)
        } else {
            f32::from_bits(1 << 22)
        })
    }
}

impl Real for f64 {
    type DefaultMath = Libm;
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const TWO: Self = 2.0;
    const HALF: Self = 0.5;
    const PI: Self = core::f64::consts::PI;
    const FRAC_PI_2: Self = core::f64::consts::FRAC_PI_2;
    const TAU: Self = core::f64::consts::TAU;
    const EPSILON: Self = f64::EPSILON;
    const DEG_PER_RAD: Self = 180.0f64 / core::f64::consts::PI;
    const RAD_PER_DEG: Self = core::f64::consts::PI / 180.0f64;

    #[inline]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn from_u32(n: u32) -> Self {
        n as f64
    }
    #[inline]
    fn abs(self) -> Self {
        f64::from_bits(self.to_bits() & 0x7fff_ffff_ffff_ffff)
    }
    #[inline]
    fn is_finite(self) -> bool {
        self.to_bits() & 0x7ff0_0000_0000_0000 != 0x7ff0_0000_0000_0000
    }
    #[inline]
    fn is_nan(self) -> bool {
        f64::is_nan(self)
    }
    #[inline]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline]
    fn min(self, other: Self) -> Self {
        f64::min(self, other)
    }
    #[inline]
    fn copysign(self, sign: Self) -> Self {
        f64::from_bits(
            (self.to_bits() & 0x7fff_ffff_ffff_ffff) | (sign.to_bits() & 0x8000_0000_0000_0000),
        )
    }
}

impl sealed::Sealed for f64 {
    same_in_both_precisions!();
    const ROTATION_VECTOR_SERIES_MAX_SQUARED: Self = 3e-4;
    const ATAN_SERIES_MAX_SQUARED: Self = 8e-6; // t < 2.8e-3: angles below 5.6e-3 rad
    #[inline]
    fn recip_pow2(m: Self) -> Option<Self> {
        let exp = ((m.to_bits() >> 52) & 0x7ff) as i64;
        if exp == 0 || exp == 0x7ff {
            return None;
        }
        let e = 1023 - (exp - 1023);
        Some(if e >= 1 {
            f64::from_bits((e as u64) << 52)
        } else {
            f64::from_bits(1 << 51)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::sealed::Sealed;
    use super::{positive_finite, Real};

    #[test]
    fn positive_finite_is_greater_than_zero_and_finite() {
        for x in [f32::MIN_POSITIVE / 4.0, 1e-30, 1.0, f32::MAX] {
            assert!(positive_finite(x), "{x}");
        }
        for x in [0.0, -0.0, -1.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            assert!(!positive_finite(x), "{x}");
        }
        for x in [f64::MIN_POSITIVE / 4.0, 1.0, f64::MAX] {
            assert!(positive_finite(x), "{x}");
        }
        for x in [0.0, -f64::MAX, f64::INFINITY, f64::NAN] {
            assert!(!positive_finite(x), "{x}");
        }
    }

    #[test]
    fn recip_pow2_brings_every_normal_magnitude_into_one_two() {
        for &m in &[f32::MIN_POSITIVE, 1e-30, 0.75, 1.0, 3.0, 1e30, f32::MAX] {
            let s = <f32 as Sealed>::recip_pow2(m).unwrap();
            let scaled = m * s;
            assert!((1.0..2.0).contains(&scaled), "{m} -> {scaled}");
        }
        for &m in &[f64::MIN_POSITIVE, 1e-300, 0.75, 1.0, 3.0, 1e300, f64::MAX] {
            let s = <f64 as Sealed>::recip_pow2(m).unwrap();
            let scaled = m * s;
            assert!((1.0..2.0).contains(&scaled), "{m} -> {scaled}");
        }
        assert_eq!(<f32 as Sealed>::recip_pow2(0.0), None);
        assert_eq!(<f32 as Sealed>::recip_pow2(1e-40), None);
        assert_eq!(<f32 as Sealed>::recip_pow2(f32::INFINITY), None);
        assert_eq!(<f64 as Sealed>::recip_pow2(f64::NAN), None);
    }

    #[test]
    fn bit_helpers_match_std() {
        for &x in &[0.0f32, -0.0, 1.5, -2.5, f32::INFINITY, f32::NAN, f32::MAX] {
            assert_eq!(Real::is_finite(x), x.is_finite());
            assert_eq!(Real::abs(x).to_bits(), x.abs().to_bits());
            assert_eq!(
                Real::copysign(2.0f32, x).to_bits(),
                2.0f32.copysign(x).to_bits()
            );
        }
    }
}
