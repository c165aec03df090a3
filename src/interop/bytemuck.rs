//! `bytemuck` casts: `Pod` and `Zeroable` for the `#[repr(C)]` value types in `f32` and `f64`.
//!
//! These are the crate's only `unsafe` lines outside the hardware-square-root feature, and they
//! are compiled only with the `bytemuck` feature (the crate is `forbid(unsafe_code)` without
//! it). bytemuck's derive cannot verify padding for a generic struct, so the impls are written
//! per scalar type below, each next to a compile-time check of the layout it relies on.
#![allow(unsafe_code)]

use bytemuck::{Pod, Zeroable};

use crate::dcm::Dcm;
use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;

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
