//! Optional conversions and trait impls for other crates, one cargo feature each (this module
//! has nothing to import: the impls are on the crate's own types).
//!
//! Every feature is additive: it only adds impls, never changes a result of this crate. All
//! build for `no_std` targets (both thumb targets are built in CI with each one).
//!
//! | feature | what it adds |
//! |---|---|
//! | `mint` | `From` conversions to and from [`mint`](https://docs.rs/mint) types, the exchange format of glam, nalgebra and cgmath |
//! | `serde` | `Serialize` / `Deserialize`, named fields as in the Rust types (the calibrations too); a [`UnitQuaternion`](crate::UnitQuaternion) is normalized when read, and a zero or non-finite one is an error |
//! | `defmt` | `defmt::Format`, for firmware logging |
//! | `bytemuck` | `Pod` / `Zeroable` on [`Quaternion`](crate::Quaternion), [`Dcm`](crate::Dcm), the Euler types and the calibrations ([`MagCalibration`](crate::calibration::MagCalibration), [`AccelCalibration`](crate::calibration::AccelCalibration)) in `f32` and `f64` (`#[repr(C)]`), only `NoUninit` on [`UnitQuaternion`](crate::UnitQuaternion); the one feature with `unsafe` code (its impls) |
//! | `approx` | `AbsDiffEq`, `RelativeEq`, `UlpsEq`: element-wise, except that a unit quaternion equals its negative (the same rotation) |
//!
//! The `defmt` feature needs Rust 1.76, defmt's own minimum (1.81 for its newest releases).

#[cfg(feature = "approx")]
mod approx;
#[cfg(feature = "bytemuck")]
mod bytemuck;
#[cfg(feature = "defmt")]
mod defmt;
#[cfg(feature = "mint")]
mod mint;
#[cfg(feature = "serde")]
mod serde;
