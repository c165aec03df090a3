//! The attitude quaternion: Hamilton convention, scalar first, body frame relative to navigation frame.

use core::ops::{Mul, Neg};

use crate::error::AttitudeError;
use crate::math::Math;
use crate::real::Real;

/// A Hamilton quaternion Q = q0 + q1·i + q2·j + q3·k, scalar first (秦永元 eq. 9.2.32).
///
/// As an attitude it rotates the navigation frame n onto the body frame b: its direction cosine
/// matrix is C_b^n, which maps body coordinates to navigation coordinates (v_n = C_b^n · v_b).
/// `q` and `-q` are the same rotation. The type parameter defaults to `f32`, the firmware type.
///
/// ```
/// use attitude::Quaternion;
/// let q = Quaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], core::f32::consts::FRAC_PI_2);
/// let v_n = q.rotate_body_to_nav([1.0, 0.0, 0.0]);
/// assert!((v_n[0] - 0.0).abs() < 1e-6 && (v_n[1] - 1.0).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// Outside [2^-40, 2^40] the squared norm is rescaled first: inside, no product the crate forms
/// (up to ε²·|q|⁴ in the Euler kernel) can overflow or lose precision to underflow, in `f32`
/// or `f64`.
const SAFE_NORM_SQUARED_MIN: f64 = 9.094_947_017_729_282e-13; // 2^-40
const SAFE_NORM_SQUARED_MAX: f64 = 1_099_511_627_776.0; // 2^40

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
    #[inline]
    pub const fn new(q0: F, q1: F, q2: F, q3: F) -> Self {
        Self { q0, q1, q2, q3 }
    }

    /// Builds a quaternion from `[q0, q1, q2, q3]`.
    #[inline]
    pub const fn from_array(q: [F; 4]) -> Self {
        Self::new(q[0], q[1], q[2], q[3])
    }

    /// The components as `[q0, q1, q2, q3]`.
    #[inline]
    pub const fn to_array(self) -> [F; 4] {
        [self.q0, self.q1, self.q2, self.q3]
    }

    /// The rotation by `angle_rad` about `axis` (eq. 9.2.31), the axis given in the navigation
    /// frame. The axis need not be unit length.
    ///
    /// A zero or non-finite axis, or a non-finite angle, gives [`Quaternion::IDENTITY`].
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = Quaternion::<f64>::from_axis_angle([0.0, 0.0, 2.0], core::f64::consts::PI);
    /// assert!((q.q0).abs() < 1e-15 && (q.q3 - 1.0).abs() < 1e-15);
    /// ```
    pub fn from_axis_angle(axis: [F; 3], angle_rad: F) -> Self {
        Self::from_axis_angle_with::<F::DefaultMath>(axis, angle_rad)
    }

    /// [`Quaternion::from_axis_angle`] with the math backend `M`.
    pub fn from_axis_angle_with<M: Math<F>>(axis: [F; 3], angle_rad: F) -> Self {
        let Ok(u) = Self::new(F::ZERO, axis[0], axis[1], axis[2]).try_normalize_with::<M>() else {
            return Self::IDENTITY;
        };
        if !angle_rad.is_finite() {
            return Self::IDENTITY;
        }
        let (s, c) = M::sin_cos(angle_rad * F::HALF);
        Self::new(c, u.q1 * s, u.q2 * s, u.q3 * s)
    }

    /// q0² + q1² + q2² + q3².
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
    pub fn norm(&self) -> F {
        self.norm_with::<F::DefaultMath>()
    }

    /// [`Quaternion::norm`] with the math backend `M`.
    pub fn norm_with<M: Math<F>>(&self) -> F {
        match self.scaled_into_safe_range() {
            Ok((q, scale)) => M::sqrt(q.norm_squared()) / scale,
            Err(AttitudeError::Zero) => F::ZERO,
            Err(AttitudeError::NonFinite) => {
                let [a, b, c, d] = self.to_array();
                if a.is_nan() || b.is_nan() || c.is_nan() || d.is_nan() {
                    a + b + c + d
                } else {
                    F::ONE / F::ZERO
                }
            }
        }
    }

    /// The dot product of the components; |dot| = 1 for the same unit rotation, whatever the sign.
    #[inline]
    pub fn dot(&self, other: &Self) -> F {
        self.q0 * other.q0 + self.q1 * other.q1 + self.q2 * other.q2 + self.q3 * other.q3
    }

    /// The conjugate (q0, −q1, −q2, −q3): for a unit quaternion, the inverse rotation, whose
    /// DCM is C_n^b.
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
    pub fn check(self) -> Result<Self, AttitudeError> {
        self.scaled_into_safe_range().map(|_| self)
    }

    /// A copy scaled by an exact power of two so that |q|² lies in [2^-40, 2^40], and the
    /// factor used. Angles and the normalized quaternion are unchanged by such a scaling.
    pub(crate) fn scaled_into_safe_range(&self) -> Result<(Self, F), AttitudeError> {
        let n2 = self.norm_squared();
        // NaN fails both comparisons, so non-finite input takes the slow path too.
        if n2 >= F::from_f64(SAFE_NORM_SQUARED_MIN) && n2 <= F::from_f64(SAFE_NORM_SQUARED_MAX) {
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
    fn scale(&self, s: F) -> Self {
        Self::new(self.q0 * s, self.q1 * s, self.q2 * s, self.q3 * s)
    }

    /// q/|q|, or why it does not exist: [`AttitudeError::Zero`] for the zero quaternion,
    /// [`AttitudeError::NonFinite`] for NaN or ±∞ components. Tiny and huge (even subnormal)
    /// inputs normalize as accurately as unit ones.
    ///
    /// This is the one firmware should call: on `Err`, keep the last good attitude (an
    /// estimator that loses its state should re-initialize, not carry on from identity).
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = Quaternion::new(2.0f32, 0.0, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(q, Quaternion::IDENTITY);
    /// assert!(Quaternion::new(0.0f32, 0.0, 0.0, 0.0).try_normalize().is_err());
    /// ```
    pub fn try_normalize(&self) -> Result<Self, AttitudeError> {
        self.try_normalize_with::<F::DefaultMath>()
    }

    /// [`Quaternion::try_normalize`] with the math backend `M`.
    #[inline]
    pub fn try_normalize_with<M: Math<F>>(&self) -> Result<Self, AttitudeError> {
        let (q, _) = self.scaled_into_safe_range()?;
        Ok(q.scale(M::inv_sqrt(q.norm_squared())))
    }

    /// q/|q|, falling back to `fallback` (returned as given) when q is zero or not finite.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let last_good = Quaternion::new(0.0f32, 1.0, 0.0, 0.0);
    /// let q = Quaternion::new(f32::NAN, 0.0, 0.0, 0.0).normalize_or(last_good);
    /// assert_eq!(q, last_good);
    /// ```
    pub fn normalize_or(&self, fallback: Self) -> Self {
        self.try_normalize().unwrap_or(fallback)
    }

    /// q/|q|, falling back to [`Quaternion::IDENTITY`] when q is zero or not finite. Never fails,
    /// never returns NaN; prefer [`Quaternion::try_normalize`] or [`Quaternion::normalize_or`]
    /// where a better fallback (the last good attitude) exists.
    pub fn normalize_or_identity(&self) -> Self {
        self.normalize_or(Self::IDENTITY)
    }

    /// Rotates a body-frame vector into the navigation frame: v_n = C_b^n · v_b = q ⊗ v_b ⊗ q*.
    ///
    /// For any q this equals the eq. 9.2.33 matrix times `v_b`; it is a rotation for unit q.
    ///
    /// ```
    /// use attitude::Quaternion;
    /// // Pitched up 90° (textbook: about the body x axis, right wing): the nose (body y) points up.
    /// let q = Quaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], core::f64::consts::FRAC_PI_2);
    /// let up = q.rotate_body_to_nav([0.0, 1.0, 0.0]);
    /// assert!((up[2] - 1.0).abs() < 1e-15);
    /// ```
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

    /// Rotates a navigation-frame vector into the body frame: v_b = C_n^b · v_n.
    #[inline]
    pub fn rotate_nav_to_body(&self, v_n: [F; 3]) -> [F; 3] {
        self.conjugate().rotate_body_to_nav(v_n)
    }

    /// The angle in [0, π] radians of the rotation that takes `self` to `other`; 0 for q and −q.
    /// Both are normalized first; a zero or non-finite input gives π (as far apart as it gets).
    ///
    /// ```
    /// use attitude::Quaternion;
    /// let q = Quaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], 0.25);
    /// assert!((q.angle_to(&Quaternion::IDENTITY) - 0.25).abs() < 1e-15);
    /// assert_eq!(q.angle_to(&-q), 0.0);
    /// ```
    pub fn angle_to(&self, other: &Self) -> F {
        self.angle_to_with::<F::DefaultMath>(other)
    }

    /// [`Quaternion::angle_to`] with the math backend `M`.
    pub fn angle_to_with<M: Math<F>>(&self, other: &Self) -> F {
        let (Ok(a), Ok(b)) = (
            self.try_normalize_with::<M>(),
            other.try_normalize_with::<M>(),
        ) else {
            return F::PI;
        };
        let d = a.conjugate() * b;
        let v = M::sqrt(d.q1 * d.q1 + d.q2 * d.q2 + d.q3 * d.q3);
        F::TWO * M::atan2(v, d.q0.abs())
    }
}

#[inline]
pub(crate) fn cross<F: Real>(a: [F; 3], b: [F; 3]) -> [F; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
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
