//! Interpolation between two attitudes: slerp (constant angular rate along the shorter great
//! arc) and nlerp (the same path at a non-uniform rate, cheaper).

use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::conversion::axis_angle;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> UnitQuaternion<F> {
    /// Spherical linear interpolation: the attitude a fraction `t` of the way from `self` to
    /// `other` along the shorter arc, turning at a constant rate; `self ⊗ exp(t·log(self* ⊗ other))`.
    ///
    /// - `t = 0` gives `self`, `t = 1` gives `other` or `-other` (the same rotation).
    /// - `other` and `-other` give the same path (the shorter way round); when the two are
    ///   exactly half a turn apart, both ways are equally short and the one along
    ///   +(q1, q2, q3) of `self* ⊗ other` is taken.
    /// - `t` outside [0, 1] extrapolates along the same great circle at the same rate (t = 2
    ///   turns twice as far; t = −1 as far the other way).
    /// - A non-finite `t`, or one so large that the turned angle overflows, gives `self`.
    ///
    /// Near-parallel inputs need no special case: the relative rotation's axis and angle come
    /// from a normalization and an atan2, both accurate for tiny angles.
    /// With another backend: [`WithMath::slerp`].
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let a = UnitQuaternion::<f64>::IDENTITY;
    /// let b = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0);
    /// let mid = a.slerp(&b, 0.25);
    /// assert!((mid.angle_to(&a) - 0.25).abs() < 1e-15);
    /// assert!(a.slerp(&-b, 0.25).angle_to(&mid) < 1e-15); // -b: the same shorter path
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn slerp(&self, other: &Self, t: F) -> Self {
        self.with_math::<F::DefaultMath>().slerp(other, t)
    }

    /// Normalized linear interpolation: (1 − t)·self + t·other', normalized, with other' = ±other
    /// on `self`'s side (the shorter way round). The same path and end points as
    /// [`slerp`](UnitQuaternion::slerp) for t ∈ [0, 1], and the same midpoint, but not a
    /// constant rate (between the end points of a half turn, t = 1/4 lands 8° short of
    /// slerp's); it costs one normalization instead of an atan2 and a sin/cos.
    ///
    /// `t` outside [0, 1] moves on along the same great circle, ever more slowly: as t → ±∞
    /// the result tends to ±(other' − self)/|other' − self|. The blend's norm is at least 1/√2
    /// for every finite `t`, so it never meets the zero quaternion; a non-finite `t`, or one so
    /// large that the blend overflows, gives `self`. With another backend: [`WithMath::nlerp`].
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let a = UnitQuaternion::<f64>::IDENTITY;
    /// let b = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.5);
    /// assert!((a.nlerp(&b, 0.5).angle_to(&a) - 0.25).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn nlerp(&self, other: &Self, t: F) -> Self {
        self.with_math::<F::DefaultMath>().nlerp(other, t)
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::slerp`], with the backend `M`.
    #[must_use]
    pub fn slerp(self, other: &UnitQuaternion<F>, t: F) -> UnitQuaternion<F> {
        let a = self.into_inner();
        // t·log(a* ⊗ b) as an axis and an angle: no square root on the way, which an
        // approximate backend would get wrong by its full error.
        let (axis, angle_rad) = axis_angle::<F, M>(&(a.conjugate() * **other));
        let turned_rad = angle_rad * t;
        // NaN or infinite t (even with a zero angle: ∞·0 is NaN), or an overflowing product.
        if !turned_rad.is_finite() {
            return a;
        }
        a * Self::from_axis_angle(axis, turned_rad)
    }

    /// As [`UnitQuaternion::nlerp`], with the backend `M`.
    #[must_use]
    pub fn nlerp(self, other: &UnitQuaternion<F>, t: F) -> UnitQuaternion<F> {
        let a = self.into_inner();
        if !t.is_finite() {
            return a;
        }
        let tb = if a.dot(other) < F::ZERO { -t } else { t };
        let ta = F::ONE - t;
        Quaternion::new(
            a.q0 * ta + other.q0 * tb,
            a.q1 * ta + other.q1 * tb,
            a.q2 * ta + other.q2 * tb,
            a.q3 * ta + other.q3 * tb,
        )
        .with_math::<M>()
        .try_normalize()
        .unwrap_or(a)
    }
}
