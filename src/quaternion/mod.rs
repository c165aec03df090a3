//! The attitude quaternion: Hamilton convention, scalar first, body frame relative to navigation frame.
//!
//! The type and its construction; its norm and normalization are in `normalize.rs`, its
//! operations in `ops.rs`, its conversions in `conversion.rs` (docs/README.md maps every method).

mod conversion;
mod normalize;
mod ops;

use crate::math::{Math, WithMath};
use crate::real::Real;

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
}
