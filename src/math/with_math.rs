//! The one way to pick a backend for a single call: a view of a value that carries the backend
//! in its type.

use core::marker::PhantomData;

/// `value` seen through the math backend `M`: every backend-dependent operation of `value`'s
/// type exists on this view under the same name and with the same documented behaviour,
/// computed with `M` instead of the scalar type's [`Real::DefaultMath`](crate::Real::DefaultMath).
///
/// Made by `value.with_math::<M>()` (on [`Quaternion`](crate::Quaternion),
/// [`UnitQuaternion`](crate::UnitQuaternion), [`Dcm`](crate::Dcm) and the Euler types) or by
/// [`WithMath::new`] for any value. Constructors that need a transcendental (from an axis and
/// angle, from a rotation vector) are associated functions of
/// `WithMath<UnitQuaternion<F>, M>`. The wrapper adds nothing at run time: `M` is a zero-sized
/// marker and every method is `#[inline(always)]` into the same kernel the plain method uses.
///
/// ```
/// use attitude::{Libm, Micromath, Quaternion, UnitQuaternion, WithMath};
/// let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2).normalize_or_identity();
/// let fast = q.to_zyx_euler(); // f32 default: Fast
/// let libm = q.with_math::<Libm>().to_zyx_euler();
/// assert!((fast.yaw_rad - libm.yaw_rad).abs() < 1e-6);
/// let z = WithMath::<UnitQuaternion<f32>, Micromath>::from_axis_angle([0.0, 0.0, 1.0], 0.5);
/// assert!((z.to_zyx_euler().yaw_rad - 0.5).abs() < 5e-3); // micromath: about 2e-3 rad
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct WithMath<T, M> {
    value: T,
    math: PhantomData<M>,
}

impl<T, M> WithMath<T, M> {
    /// Views `value` through the backend `M`.
    #[inline(always)]
    pub const fn new(value: T) -> Self {
        Self {
            value,
            math: PhantomData,
        }
    }

    /// The value itself, without the backend.
    #[inline(always)]
    pub fn into_inner(self) -> T {
        self.value
    }

    /// The value itself, by reference.
    #[inline(always)]
    pub const fn get(&self) -> &T {
        &self.value
    }
}
