//! Optional conversions and trait impls for other crates, one cargo feature each.
//!
//! Every feature is additive: it only adds impls, never changes a result of this crate.
//!
//! | feature | what it adds |
//! |---|---|
//! | `mint` | `From` conversions to and from [`mint`](https://docs.rs/mint) types, the exchange format of glam, nalgebra and cgmath |
//! | `serde` | `Serialize` / `Deserialize`, named fields as in the Rust types |
//! | `defmt` | `defmt::Format`, for firmware logging |
//! | `bytemuck` | `Pod` / `Zeroable` on the `#[repr(C)]` value types, for casting to and from bytes |
//! | `approx` | `AbsDiffEq`, `RelativeEq`, `UlpsEq` |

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
