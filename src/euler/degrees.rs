//! Angles in degrees: one newtype per angle name for the constructors, and the conversion of
//! the getters that keeps the documented ranges.

use crate::real::Real;

degrees_newtype! {
    /// A heading Ψ in degrees (textbook order).
    HeadingDeg
}
degrees_newtype! {
    /// A pitch θ in degrees (every order).
    PitchDeg
}
degrees_newtype! {
    /// A roll in degrees (every order).
    RollDeg
}
degrees_newtype! {
    /// A yaw in degrees (Z-Y-X and ANO orders).
    YawDeg
}

/// An angle in (−π, π] radians in degrees, in (−180°, 180°]: the product can round to −180°
/// (from just above −π) or past 180°, which the documented range excludes. An angle outside
/// [−π, π] (built by hand) is converted as it is; NaN stays NaN.
#[inline]
pub(crate) fn half_open_deg<F: Real>(rad: F) -> F {
    let d = rad * F::DEG_PER_RAD;
    let in_range = rad >= -F::PI && rad <= F::PI;
    if in_range && (d <= -F::HALF_TURN_DEG || d > F::HALF_TURN_DEG) {
        F::HALF_TURN_DEG
    } else {
        d
    }
}

/// An angle in [−limit_rad, limit_rad] in degrees, within [−limit_deg, limit_deg] despite the
/// conversion's rounding (90° for pitch, 180° for ANO's closed ranges). Outside the range
/// (built by hand) it is converted as it is; NaN stays NaN.
#[inline]
pub(crate) fn closed_deg<F: Real>(rad: F, limit_rad: F, limit_deg: F) -> F {
    let d = rad * F::DEG_PER_RAD;
    if rad < -limit_rad || rad > limit_rad {
        d
    } else if d < -limit_deg {
        -limit_deg
    } else if d > limit_deg {
        limit_deg
    } else {
        d
    }
}

/// A pitch in [−π/2, π/2] in degrees, within [−90°, 90°].
#[inline]
pub(crate) fn pitch_deg<F: Real>(rad: F) -> F {
    closed_deg(rad, F::FRAC_PI_2, F::HALF_TURN_DEG * F::HALF)
}

#[cfg(test)]
mod tests {
    use super::{closed_deg, half_open_deg, pitch_deg};

    #[test]
    fn half_open_degrees_never_give_minus_180_or_more_than_180() {
        let just_above_minus_pi = f32::from_bits((-core::f32::consts::PI).to_bits() - 1);
        assert!(just_above_minus_pi > -core::f32::consts::PI);
        assert_eq!(half_open_deg(just_above_minus_pi), 180.0);
        assert_eq!(half_open_deg(core::f32::consts::PI), 180.0);
        assert_eq!(half_open_deg(-core::f32::consts::PI), 180.0);
        assert_eq!(half_open_deg(core::f64::consts::PI), 180.0);
        assert_eq!(half_open_deg(0.0f32), 0.0);
        assert!(half_open_deg(f32::NAN).is_nan() && pitch_deg(f32::NAN).is_nan());
        assert!((half_open_deg(4.0f64) - 229.1831180523293).abs() < 1e-9);
        assert!((half_open_deg(-1.0f64) + 57.29577951308232).abs() < 1e-12);
    }

    #[test]
    fn closed_degrees_stay_inside_the_limit() {
        assert_eq!(pitch_deg(core::f32::consts::FRAC_PI_2), 90.0);
        assert_eq!(pitch_deg(-core::f32::consts::FRAC_PI_2), -90.0);
        let pi = core::f32::consts::PI;
        assert_eq!(closed_deg(-pi, pi, 180.0), -180.0);
        assert!((pitch_deg(2.0f64) - 114.59155902616465).abs() < 1e-9);
    }
}
