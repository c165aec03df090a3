//! `bytemuck` casts: `Pod` and `Zeroable` for the `#[repr(C)]` value types in `f32` and `f64`.
//!
//! [`UnitQuaternion`] is only `NoUninit` (it casts *to* bytes, e.g. for logging or a radio
//! link): arbitrary bytes, all-zero ones included, would break its |q| = 1 invariant, so it is
//! neither `Pod` nor `Zeroable`. Read one back as a [`Quaternion`] and normalize it.
//!
//! These are the crate's only `unsafe` lines outside the hardware-square-root feature, and they
//! are compiled only with the `bytemuck` feature (the crate is `forbid(unsafe_code)` without
//! it). bytemuck's derive cannot verify padding for a generic struct, so the impls are written
//! per scalar type below, each next to a compile-time check of the layout it relies on.
#![allow(unsafe_code)]

use bytemuck::{NoUninit, Pod, Zeroable};

use crate::ahrs::DecoupledState;
use crate::calibration::{AccelCalibration, MagCalibration};
use crate::dcm::Dcm;
use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;
use crate::unit_quaternion::UnitQuaternion;

/// `Zeroable` and `Pod` for `$ty<$f>`, a `#[repr(C)]` struct of `$n` fields of type `$f` (or
/// arrays of it).
///
/// SAFETY: `#[repr(C)]` with fields of one type whose size is a multiple of its alignment leaves
/// no padding (the const assertion checks the size is exactly `$n` scalars); `f32` and `f64` are
/// `Pod`, so every bit pattern is a valid value and all-zero bytes are 0.0 in every field.
macro_rules! pod {
    ($ty:ident, $n:expr, $($f:ty),+) => {
        $(
            const _: () = assert!(core::mem::size_of::<$ty<$f>>() == $n * core::mem::size_of::<$f>());
            unsafe impl Zeroable for $ty<$f> {}
            unsafe impl Pod for $ty<$f> {}
        )+
    };
}

pod!(Quaternion, 4, f32, f64);
pod!(Dcm, 9, f32, f64);
pod!(TextbookEuler, 3, f32, f64);
pod!(ZyxEuler, 3, f32, f64);
pod!(AnoEuler, 3, f32, f64);
pod!(MagCalibration, 16, f32, f64);
pod!(AccelCalibration, 13, f32, f64);
pod!(DecoupledState, 116, f32, f64);

// SAFETY: `#[repr(C)]` around one `Quaternion<f32>` / `Quaternion<f64>` (checked: same size),
// which has no padding (above); `NoUninit` asks nothing of the bit patterns.
const _: () = assert!(core::mem::size_of::<UnitQuaternion<f32>>() == 16);
const _: () = assert!(core::mem::size_of::<UnitQuaternion<f64>>() == 32);
unsafe impl NoUninit for UnitQuaternion<f32> {}
unsafe impl NoUninit for UnitQuaternion<f64> {}
