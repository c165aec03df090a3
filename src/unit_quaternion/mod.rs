//! The unit quaternion: a [`Quaternion`] whose norm is 1 by construction, so its extractions
//! need no validation or rescaling.
//!
//! The type and its invariant; building one is in `construction.rs`, its other forms in
//! `conversion.rs`, its operations in `ops.rs`, slerp and nlerp in `interpolation.rs`
//! (docs/README.md maps every method).

pub(crate) mod construction;
pub(crate) mod conversion;
mod interpolation;
mod ops;

use core::ops::{Deref, Neg};

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;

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

    /// This unit quaternion seen through the math backend `M` (see [`WithMath`]).
    #[inline(always)]
    pub const fn with_math<M: Math<F>>(self) -> WithMath<Self, M> {
        WithMath::new(self)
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

impl<F: Real> Neg for UnitQuaternion<F> {
    type Output = Self;

    /// All four components negated: the same rotation.
    #[inline]
    fn neg(self) -> Self {
        Self::new_unchecked(-self.q)
    }
}
