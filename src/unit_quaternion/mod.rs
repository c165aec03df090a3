//! The unit quaternion: a [`Quaternion`] whose norm is 1 by construction, so its extractions
//! need no validation or rescaling.

pub(crate) mod construction;
pub(crate) mod conversion;
mod interpolation;
mod ops;
mod rotation_vector;

use core::ops::{Deref, Neg};

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::conversion::axis_angle;

/// A rotation: a [`Quaternion`] with |q| = 1 within [`UnitQuaternion::NORM_TOLERANCE`].
///
/// The field is private, so every value comes from a normalization
/// ([`Quaternion::try_normalize`], [`Quaternion::normalize_or_identity`], the integrators of
/// [`ahrs::integrate`](crate::ahrs::integrate)), from a constructor that builds a unit
/// quaternion ([`UnitQuaternion::from_axis_angle`], the Euler types' `to_quaternion`,
/// [`Dcm::try_to_quaternion`](crate::Dcm::try_to_quaternion)), or from
/// [`UnitQuaternion::new_unchecked`], where the caller vouches for the norm.
///
/// It reads as its quaternion (`Deref<Target = Quaternion<F>>`: `u.q0`, `u.to_array()`), and
/// its own Euler extractions, DCM and rotations skip the checks and the rescaling that an
/// arbitrary quaternion needs; on a unit quaternion both give the same angles.
///
/// ```
/// use attitude::{Quaternion, UnitQuaternion};
/// let u = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], core::f32::consts::FRAC_PI_2);
/// let v_n = u.rotate_body_to_nav([1.0, 0.0, 0.0]);
/// assert!(v_n[0].abs() < 1e-6 && (v_n[1] - 1.0).abs() < 1e-6);
/// let q: Quaternion<f32> = u.into_inner();
/// assert!((q.norm() - 1.0).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct UnitQuaternion<F: Real = f32> {
    q: Quaternion<F>,
}

impl<F: Real> Default for UnitQuaternion<F> {
    /// The identity rotation.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<F: Real> Deref for UnitQuaternion<F> {
    type Target = Quaternion<F>;

    #[inline(always)]
    fn deref(&self) -> &Quaternion<F> {
        &self.q
    }
}

impl<F: Real> UnitQuaternion<F> {
    /// The identity rotation, (1, 0, 0, 0).
    pub const IDENTITY: Self = Self {
        q: Quaternion::IDENTITY,
    };

    /// The guaranteed bound on ||q| − 1| for every value of this type built by the crate, with
    /// every backend and both scalar types.
    pub const NORM_TOLERANCE: f64 = 1e-6;

    /// Wraps `q` as it is, the caller guaranteeing ||q| − 1| ≤
    /// [`NORM_TOLERANCE`](Self::NORM_TOLERANCE) (e.g. a quaternion this crate normalized and
    /// that was stored and read back bit for bit). Nothing is checked or rescaled. If the
    /// guarantee does not hold, the Euler extractions still return the angles of q/|q| (they
    /// are scale-free) but the DCM and the rotations scale with |q|²; use
    /// [`Quaternion::try_normalize`] when in doubt.
    #[must_use]
    #[inline(always)]
    pub const fn new_unchecked(q: Quaternion<F>) -> Self {
        Self { q }
    }

    /// The quaternion itself.
    #[must_use]
    #[inline(always)]
    pub const fn into_inner(self) -> Quaternion<F> {
        self.q
    }

    /// The quaternion, by reference.
    #[must_use]
    #[inline(always)]
    pub const fn quaternion(&self) -> &Quaternion<F> {
        &self.q
    }

    /// The rotation by `angle_rad` about `axis` (eq. 9.2.31), the axis given in the navigation
    /// frame. The axis need not be unit length.
    ///
    /// A zero or non-finite axis, or a non-finite angle, gives [`UnitQuaternion::IDENTITY`].
    /// With another backend: [`WithMath::<UnitQuaternion<F>, M>::from_axis_angle`](WithMath::from_axis_angle).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, 2.0], core::f64::consts::PI);
    /// assert!((q.q0).abs() < 1e-15 && (q.q3 - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn from_axis_angle(axis: [F; 3], angle_rad: F) -> Self {
        WithMath::<Self, F::DefaultMath>::from_axis_angle(axis, angle_rad)
    }

    /// The inverse rotation, q* (for a unit quaternion the conjugate is the inverse); its DCM
    /// is C_n^b.
    #[must_use]
    #[inline]
    pub fn inverse(&self) -> Self {
        Self::new_unchecked(self.q.conjugate())
    }

    /// The same rotation with q0 ≥ 0; see [`Quaternion::canonical`].
    #[must_use]
    #[inline]
    pub fn canonical(&self) -> Self {
        Self::new_unchecked(self.q.canonical())
    }

    /// Rotates a body-frame vector into the navigation frame: v_n = C_b^n · v_b = q ⊗ v_b ⊗ q*.
    #[must_use]
    #[inline]
    pub fn rotate_body_to_nav(&self, v_b: [F; 3]) -> [F; 3] {
        self.q.rotate_body_to_nav(v_b)
    }

    /// Rotates a navigation-frame vector into the body frame: v_b = C_n^b · v_n.
    #[must_use]
    #[inline]
    pub fn rotate_nav_to_body(&self, v_n: [F; 3]) -> [F; 3] {
        self.q.rotate_nav_to_body(v_n)
    }

    /// The angle in [0, π] radians of the rotation that takes `self` to `other`; 0 for q and −q.
    /// It is the angle of [`to_axis_angle`](UnitQuaternion::to_axis_angle) of `self* ⊗ other`,
    /// so small angles are accurate relative to their size with every backend (against the
    /// identity down to 1e-10 rad and below; between two arbitrary attitudes the product's
    /// rounding, about ε, is the floor).
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let tiny = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 1e-10);
    /// assert!((tiny.angle_to(&UnitQuaternion::IDENTITY) / 1e-10 - 1.0).abs() < 1e-6);
    /// let q = UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], 0.25);
    /// assert!((q.angle_to(&UnitQuaternion::IDENTITY) - 0.25).abs() < 1e-15);
    /// assert_eq!(q.angle_to(&-q), 0.0);
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn angle_to(&self, other: &Self) -> F {
        self.with_math::<F::DefaultMath>().angle_to(other)
    }

    /// This unit quaternion seen through the math backend `M` (see [`WithMath`]).
    #[inline(always)]
    pub const fn with_math<M: Math<F>>(self) -> WithMath<Self, M> {
        WithMath::new(self)
    }
}

impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
    /// As [`UnitQuaternion::from_axis_angle`], with the backend `M`.
    #[must_use]
    pub fn from_axis_angle(axis: [F; 3], angle_rad: F) -> UnitQuaternion<F> {
        let Ok(u) = Quaternion::new(F::ZERO, axis[0], axis[1], axis[2])
            .with_math::<M>()
            .try_normalize()
        else {
            return UnitQuaternion::IDENTITY;
        };
        if !angle_rad.is_finite() {
            return UnitQuaternion::IDENTITY;
        }
        let (s, c) = M::sin_cos(angle_rad * F::HALF);
        unit_from_sin_cos::<F, M>(Quaternion::new(c, u.q1 * s, u.q2 * s, u.q3 * s))
    }

    /// As [`UnitQuaternion::angle_to`], with the backend `M`.
    #[must_use]
    pub fn angle_to(self, other: &UnitQuaternion<F>) -> F {
        // The angle of the log map: a normalization, not a square root (an approximate
        // backend's sqrt is off by its full error for tiny vector parts), and a small-angle
        // series that keeps tiny angles relatively accurate with every backend.
        axis_angle::<F, M>(&(self.into_inner().conjugate() * **other)).1
    }
}

/// A stored unit quaternion read back: as it is when ||q|² − 1| is within the stored-value
/// tolerance (every value the crate builds, so a save and load keeps its bits), normalized
/// otherwise (another writer's rounding); `Err` for zero or NaN/±∞ components, as
/// [`Quaternion::try_normalize`].
pub(crate) fn from_stored<F: Real>(q: Quaternion<F>) -> Result<UnitQuaternion<F>, AttitudeError> {
    let q = q.check()?;
    if (q.norm_squared() - F::ONE).abs() <= F::STORED_UNIT_NORM_SQUARED_TOLERANCE {
        Ok(UnitQuaternion::new_unchecked(q))
    } else {
        q.try_normalize()
    }
}

/// A quaternion built from products of `M::sin_cos` values, unit when sin² + cos² = 1: wrapped
/// as it is for the backends whose sin_cos keeps that to rounding, normalized for the others
/// (a compile-time choice, so it costs the first kind nothing).
#[inline(always)]
pub(crate) fn unit_from_sin_cos<F: Real, M: Math<F>>(q: Quaternion<F>) -> UnitQuaternion<F> {
    if M::SIN_COS_ON_UNIT_CIRCLE {
        UnitQuaternion::new_unchecked(q)
    } else {
        q.with_math::<M>().normalize_or_identity()
    }
}

impl<F: Real> Neg for UnitQuaternion<F> {
    type Output = Self;

    /// All four components negated: the same rotation.
    #[inline]
    fn neg(self) -> Self {
        Self::new_unchecked(-self.q)
    }
}

impl<F: Real> From<UnitQuaternion<F>> for Quaternion<F> {
    fn from(u: UnitQuaternion<F>) -> Self {
        u.into_inner()
    }
}

impl<F: Real> TryFrom<Quaternion<F>> for UnitQuaternion<F> {
    type Error = AttitudeError;

    /// [`Quaternion::try_normalize`].
    fn try_from(q: Quaternion<F>) -> Result<Self, AttitudeError> {
        q.try_normalize()
    }
}
