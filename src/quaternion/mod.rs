//! The attitude quaternion: Hamilton convention, scalar first, body frame relative to navigation frame.

use core::ops::{Mul, Neg};

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3::cross;

/// A Hamilton quaternion Q = q0 + q1·i + q2·j + q3·k, scalar first (秦永元 eq. 9.2.32).
///
/// As an attitude it rotates the navigation frame n onto the body frame b: its direction cosine
/// matrix is C_b^n, which maps body coordinates to navigation coordinates (v_n = C_b^n · v_b).
/// `q` and `-q` are the same rotation. The type parameter defaults to `f32`, the firmware type.
///
/// ```
/// use attitude::Quaternion;
/// let h = core::f32::consts::FRAC_PI_4; // half of a 90° turn about z
/// let q = Quaternion::new(libm::cosf(h), 0.0, 0.0, libm::sinf(h));
/// let v_n = q.rotate_body_to_nav([1.0, 0.0, 0.0]);
/// assert!((v_n[0] - 0.0).abs() < 1e-6 && (v_n[1] - 1.0).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Quaternion<F: Real = f32> {
    /// Scalar part, cos(θ/2) for a rotation by θ.
    pub q0: F,
    /// i component, l·sin(θ/2).
    pub q1: F,
    /// j component, m·sin(θ/2).
    pub q2: F,
    /// k component, n·sin(θ/2).
    pub q3: F,
}

impl<F: Real> Default for Quaternion<F> {
    /// The identity rotation (not the zero quaternion, which is no rotation at all).
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<F: Real> Quaternion<F> {
    /// The identity rotation, (1, 0, 0, 0).
    pub const IDENTITY: Self = Self {
        q0: F::ONE,
        q1: F::ZERO,
        q2: F::ZERO,
        q3: F::ZERO,
    };

    /// Builds a quaternion from its components, scalar first.
    ///
    /// ```
    /// let q = attitude::Quaternion::new(1.0f32, 0.0, 0.0, 0.0);
    /// assert_eq!(q, attitude::Quaternion::IDENTITY);
    /// ```
    #[must_use]
    #[inline]
    pub const fn new(q0: F, q1: F, q2: F, q3: F) -> Self {
        Self { q0, q1, q2, q3 }
    }

    /// Builds a quaternion from `[q0, q1, q2, q3]`.
    #[must_use]
    #[inline]
    pub const fn from_array(q: [F; 4]) -> Self {
        Self::new(q[0], q[1], q[2], q[3])
    }

    /// The components as `[q0, q1, q2, q3]`.
    #[must_use]
    #[inline]
    pub const fn to_array(self) -> [F; 4] {
        [self.q0, self.q1, self.q2, self.q3]
    }

    /// q0² + q1² + q2² + q3².
    #[must_use]
    #[inline]
    pub fn norm_squared(&self) -> F {
        self.q0 * self.q0 + self.q1 * self.q1 + self.q2 * self.q2 + self.q3 * self.q3
    }

    /// The Euclidean norm |q|, without overflow or underflow for any finite input.
    ///
    /// ```
    /// let n = attitude::Quaternion::new(0.0f32, 3e30, 4e30, 0.0).norm();
    /// assert!((n / 5e30 - 1.0).abs() < 1e-6);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn norm(&self) -> F {
        self.with_math::<F::DefaultMath>().norm()
    }

    /// The dot product of the components; |dot| = 1 for the same unit rotation, whatever the sign.
    #[must_use]
    #[inline]
    pub fn dot(&self, other: &Self) -> F {
        self.q0 * other.q0 + self.q1 * other.q1 + self.q2 * other.q2 + self.q3 * other.q3
    }

    /// The conjugate (q0, −q1, −q2, −q3): for a unit quaternion, the inverse rotation, whose
    /// DCM is C_n^b.
    #[must_use]
    #[inline]
    pub fn conjugate(&self) -> Self {
        Self::new(self.q0, -self.q1, -self.q2, -self.q3)
    }

    /// The same rotation with q0 ≥ 0 (and, when q0 = 0, the first nonzero of q1, q2, q3
    /// positive), so that equal rotations compare equal.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// assert_eq!(Quaternion::new(-1.0f32, 0.0, 0.0, 0.0).canonical(), Quaternion::IDENTITY);
    /// ```
    #[must_use]
    pub fn canonical(&self) -> Self {
        let lead = if self.q0 != F::ZERO {
            self.q0
        } else if self.q1 != F::ZERO {
            self.q1
        } else if self.q2 != F::ZERO {
            self.q2
        } else {
            self.q3
        };
        if lead < F::ZERO {
            -*self
        } else {
            *self
        }
    }

    /// `Ok(self)` when every component is finite and at least one is nonzero, the inputs every
    /// Euler extraction and normalization accept; otherwise why not.
    ///
    /// ```
    /// use attitude::{AttitudeError, Quaternion};
    /// assert_eq!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).check(), Err(AttitudeError::Zero));
    /// assert_eq!(Quaternion::new(f32::NAN, 0.0, 0.0, 1.0).check(), Err(AttitudeError::NonFinite));
    /// ```
    #[must_use = "the check's answer is its only effect"]
    pub fn check(self) -> Result<Self, AttitudeError> {
        self.scaled_into_safe_range().map(|_| self)
    }

    /// A copy scaled by an exact power of two so that |q|² lies in [2^-40, 2^40], and the
    /// factor used. Angles and the normalized quaternion are unchanged by such a scaling.
    pub(crate) fn scaled_into_safe_range(&self) -> Result<(Self, F), AttitudeError> {
        let n2 = self.norm_squared();
        // NaN fails both comparisons, so non-finite input takes the slow path too.
        if n2 >= F::SAFE_NORM_SQUARED_MIN && n2 <= F::SAFE_NORM_SQUARED_MAX {
            return Ok((*self, F::ONE));
        }
        let [a, b, c, d] = self.to_array();
        if !(a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let m = a.abs().max(b.abs()).max(c.abs()).max(d.abs());
        if m == F::ZERO {
            return Err(AttitudeError::Zero);
        }
        let (lifted, lift) = match F::recip_pow2(m) {
            Some(_) => (*self, F::ONE),
            None => (self.scale(F::TWO_POW_64), F::TWO_POW_64),
        };
        let m = m * lift;
        match F::recip_pow2(m) {
            Some(s) => Ok((lifted.scale(s), lift * s)),
            // Unreachable for finite nonzero input (2^64 lifts every subnormal), but answer
            // the same as for zero rather than panic.
            None => Err(AttitudeError::Zero),
        }
    }

    #[inline]
    pub(crate) fn scale(&self, s: F) -> Self {
        Self::new(self.q0 * s, self.q1 * s, self.q2 * s, self.q3 * s)
    }

    /// q/|q|, or why it does not exist: [`AttitudeError::Zero`] for the zero quaternion,
    /// [`AttitudeError::NonFinite`] for NaN or ±∞ components. Tiny and huge (even subnormal)
    /// inputs normalize as accurately as unit ones, and with every backend the result is unit
    /// within [`UnitQuaternion::NORM_TOLERANCE`].
    ///
    /// This is the one firmware should call: on `Err`, keep the last good attitude (an
    /// estimator that loses its state should re-initialize, not carry on from identity).
    ///
    /// ```
    /// use attitude::{Quaternion, UnitQuaternion};
    /// let q = Quaternion::new(2.0f32, 0.0, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(q, UnitQuaternion::IDENTITY);
    /// assert!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).try_normalize().is_err());
    /// ```
    #[inline(always)]
    pub fn try_normalize(&self) -> Result<UnitQuaternion<F>, AttitudeError> {
        self.with_math::<F::DefaultMath>().try_normalize()
    }

    /// q/|q|, falling back to `fallback` (returned as given) when q is zero or not finite.
    ///
    /// ```
    /// use attitude::{Quaternion, UnitQuaternion};
    /// let last_good = UnitQuaternion::from_axis_angle([1.0f32, 0.0, 0.0], 1.0);
    /// let q = Quaternion::new(f32::NAN, 0.0, 0.0, 0.0).normalize_or(last_good);
    /// assert_eq!(q, last_good);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn normalize_or(&self, fallback: UnitQuaternion<F>) -> UnitQuaternion<F> {
        self.with_math::<F::DefaultMath>().normalize_or(fallback)
    }

    /// q/|q|, falling back to [`UnitQuaternion::IDENTITY`] when q is zero or not finite. Never
    /// fails, never returns NaN; prefer [`Quaternion::try_normalize`] or
    /// [`Quaternion::normalize_or`] where a better fallback (the last good attitude) exists.
    #[must_use]
    #[inline(always)]
    pub fn normalize_or_identity(&self) -> UnitQuaternion<F> {
        self.with_math::<F::DefaultMath>().normalize_or_identity()
    }

    /// This quaternion seen through the math backend `M`: every backend-dependent method of
    /// `Quaternion` is on the view under the same name (see [`WithMath`]).
    ///
    /// ```
    /// use attitude::{Micromath, Quaternion};
    /// let q = Quaternion::new(0.5002f32, -0.2757, -0.4828, -0.2913);
    /// let n = q.with_math::<Micromath>().try_normalize().unwrap();
    /// assert!((n.norm_squared() - 1.0).abs() < 1e-6);
    /// ```
    #[inline(always)]
    pub const fn with_math<M: Math<F>>(self) -> WithMath<Self, M> {
        WithMath::new(self)
    }

    /// Rotates a body-frame vector into the navigation frame: v_n = C_b^n · v_b.
    ///
    /// For a unit q this is q ⊗ v_b ⊗ q*. For any q it is exactly
    /// [`to_dcm_unit_form`](Quaternion::to_dcm_unit_form)`().mul_vec(v_b)` (eq. 9.2.33); it is
    /// *not* [`to_dcm`](Quaternion::to_dcm)`().mul_vec(v_b)` (eq. 9.2.34, which scales with
    /// |q|²) unless |q| = 1. For a rotation whatever q's drift, normalize first
    /// ([`UnitQuaternion::rotate_body_to_nav`]).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// // Pitched up 90° (textbook: about the body x axis, right wing): the nose (body y) points up.
    /// let q = UnitQuaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], core::f64::consts::FRAC_PI_2).into_inner();
    /// let up = q.rotate_body_to_nav([0.0, 1.0, 0.0]);
    /// assert!((up[2] - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline]
    pub fn rotate_body_to_nav(&self, v_b: [F; 3]) -> [F; 3] {
        // v' = v + 2·q0·(u × v) + 2·u × (u × v), u the vector part.
        let u = [self.q1, self.q2, self.q3];
        let t = cross(u, v_b);
        let t = [t[0] * F::TWO, t[1] * F::TWO, t[2] * F::TWO];
        let ut = cross(u, t);
        [
            v_b[0] + self.q0 * t[0] + ut[0],
            v_b[1] + self.q0 * t[1] + ut[1],
            v_b[2] + self.q0 * t[2] + ut[2],
        ]
    }

    /// Rotates a navigation-frame vector into the body frame: v_b = C_n^b · v_n (the same
    /// non-unit convention as [`Quaternion::rotate_body_to_nav`], with the conjugate).
    #[must_use]
    #[inline]
    pub fn rotate_nav_to_body(&self, v_n: [F; 3]) -> [F; 3] {
        self.conjugate().rotate_body_to_nav(v_n)
    }

    /// The angle in [0, π] radians of the rotation that takes `self` to `other`; 0 for q and −q.
    /// Both are normalized first; a zero or non-finite input gives π (as far apart as it gets).
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = attitude::UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], 0.25).into_inner();
    /// assert!((q.angle_to(&Quaternion::IDENTITY) - 0.25).abs() < 1e-15);
    /// assert_eq!(q.angle_to(&-q), 0.0);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn angle_to(&self, other: &Self) -> F {
        self.with_math::<F::DefaultMath>().angle_to(other)
    }
}

impl<F: Real, M: Math<F>> WithMath<Quaternion<F>, M> {
    /// As [`Quaternion::norm`], with the backend `M`.
    #[must_use]
    pub fn norm(self) -> F {
        let q = self.into_inner();
        match q.scaled_into_safe_range() {
            Ok((scaled, scale)) => M::sqrt(scaled.norm_squared()) / scale,
            Err(AttitudeError::Zero) => F::ZERO,
            // NaN stays NaN, ±∞ gives +∞ (the error enum has no other variant for a quaternion).
            Err(_) => {
                let [a, b, c, d] = q.to_array();
                if a.is_nan() || b.is_nan() || c.is_nan() || d.is_nan() {
                    a + b + c + d
                } else {
                    F::ONE / F::ZERO
                }
            }
        }
    }

    /// As [`Quaternion::try_normalize`], with the backend `M`.
    #[inline]
    pub fn try_normalize(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        let (q, _) = self.into_inner().scaled_into_safe_range()?;
        Ok(UnitQuaternion::new_unchecked(
            q.scale(M::inv_sqrt(q.norm_squared())),
        ))
    }

    /// As [`Quaternion::normalize_or`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn normalize_or(self, fallback: UnitQuaternion<F>) -> UnitQuaternion<F> {
        self.try_normalize().unwrap_or(fallback)
    }

    /// As [`Quaternion::normalize_or_identity`], with the backend `M`.
    #[must_use]
    #[inline]
    pub fn normalize_or_identity(self) -> UnitQuaternion<F> {
        self.normalize_or(UnitQuaternion::IDENTITY)
    }

    /// As [`Quaternion::angle_to`], with the backend `M`.
    #[must_use]
    pub fn angle_to(self, other: &Quaternion<F>) -> F {
        match (self.try_normalize(), other.with_math::<M>().try_normalize()) {
            (Ok(a), Ok(b)) => a.with_math::<M>().angle_to(&b),
            _ => F::PI,
        }
    }
}

impl<F: Real> Mul for Quaternion<F> {
    type Output = Self;

    /// The Hamilton product `self ⊗ rhs`: the rotation `rhs` applied in the frame `self` leads to
    /// (C(self ⊗ rhs) = C(self)·C(rhs)).
    #[inline]
    fn mul(self, r: Self) -> Self {
        let l = self;
        Self::new(
            l.q0 * r.q0 - l.q1 * r.q1 - l.q2 * r.q2 - l.q3 * r.q3,
            l.q0 * r.q1 + l.q1 * r.q0 + l.q2 * r.q3 - l.q3 * r.q2,
            l.q0 * r.q2 - l.q1 * r.q3 + l.q2 * r.q0 + l.q3 * r.q1,
            l.q0 * r.q3 + l.q1 * r.q2 - l.q2 * r.q1 + l.q3 * r.q0,
        )
    }
}

impl<F: Real> Neg for Quaternion<F> {
    type Output = Self;

    /// All four components negated: the same rotation.
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.q0, -self.q1, -self.q2, -self.q3)
    }
}

impl<F: Real> From<[F; 4]> for Quaternion<F> {
    fn from(q: [F; 4]) -> Self {
        Self::from_array(q)
    }
}

impl<F: Real> From<Quaternion<F>> for [F; 4] {
    fn from(q: Quaternion<F>) -> Self {
        q.to_array()
    }
}
