//! Euler angles in three orders, each its own type so that frames and angle names cannot mix.
//!
//! | type | order | frames | C_b^n |
//! |---|---|---|---|
//! | [`TextbookEuler`] | heading Ψ, pitch θ, roll γ (秦永元 eq. 9.2.41) | ENU navigation, RFU body | Rz(−Ψ)·Rx(θ)·Ry(γ) |
//! | [`ZyxEuler`] | yaw ψ, pitch θ, roll φ (aerospace, ArduPilot, PX4) | NED/FRD, NWU/FLU or ENU | Rz(ψ)·Ry(θ)·Rx(φ) |
//! | [`AnoEuler`] | roll, pitch, yaw of ANO's `to_euler` | FLU body, z-up navigation | none: not one sequence |
//!
//! Built from radians with a struct literal (`ZyxEuler { roll_rad, pitch_rad, yaw_rad }`) or
//! from degrees with one newtype per angle (`ZyxEuler::from_degrees(RollDeg(10.0),
//! PitchDeg(20.0), YawDeg(30.0))`), so that no two orders read the same three numbers
//! differently and swapping two angles does not compile.
//!
//! The textbook and Z-Y-X extractions take the angles straight from the quaternion
//! (the half-sum/half-difference method of Bernardes & Viollet 2022): pitch comes from an atan2
//! of two well-conditioned quantities, so it stays accurate through ±90°, where eq. 9.2.41's
//! `asin(T32)` loses half its digits. Away from ±90° the angles are those of eq. 9.2.41.
//!
//! **Gimbal lock.** At pitch ±90° only heading − roll (at +90°) or heading + roll (at −90°) is
//! observable. Within 2ε radians of ±90° (ε the type's machine epsilon: 2.4e-7 rad for `f32`)
//! roll is set to 0 and heading carries the whole observable angle; the rebuilt rotation is
//! then still within 1e-6 rad (`f32`) of the input. Outside that band no special case applies.
//!
//! **Bad input.** A zero quaternion, or one with a NaN or infinite component, yields all three
//! angles 0 (never NaN); call [`Quaternion::check`](crate::Quaternion::check) first to tell it
//! apart. A finite, nonzero, non-unit q yields the angles of q/|q| in the textbook and Z-Y-X
//! orders (the extraction is scale-free); the ANO order evaluates ANO's formulas on q as it is.
//! A [`UnitQuaternion`](crate::UnitQuaternion) needs none of these checks, and its extractions
//! skip them.
//!
//! **Degrees.** The `_deg` getters keep the documented ranges after the conversion's rounding:
//! (−180°, 180°] and [−90°, 90°].

/// The extraction `$method` on [`Quaternion`] (checked by `$prepare`, then `$kernel`), on
/// [`UnitQuaternion`] (`$kernel` alone), and on both views; the documentation given is the
/// `Quaternion` method's.
macro_rules! euler_extraction {
    ($(#[$doc:meta])* $method:ident -> $angles:ident, $prepare:path, $kernel:ident) => {
        impl<F: Real> Quaternion<F> {
            $(#[$doc])*
            #[must_use]
            #[inline(always)]
            pub fn $method(&self) -> $angles<F> {
                self.with_math::<F::DefaultMath>().$method()
            }
        }

        impl<F: Real, M: Math<F>> WithMath<Quaternion<F>, M> {
            #[doc = concat!("As [`Quaternion::", stringify!($method), "`], with the backend `M`.")]
            #[must_use]
            #[inline]
            pub fn $method(self) -> $angles<F> {
                match $prepare(self.get()) {
                    Ok(q) => $kernel::<F, M>(&q),
                    Err(_) => $angles::default(),
                }
            }
        }

        impl<F: Real> UnitQuaternion<F> {
            #[doc = concat!("As [`Quaternion::", stringify!($method), "`], the same angles for a unit input, without the zero, non-finite and rescaling branches an arbitrary quaternion needs.")]
            #[must_use]
            #[inline(always)]
            pub fn $method(&self) -> $angles<F> {
                self.with_math::<F::DefaultMath>().$method()
            }
        }

        impl<F: Real, M: Math<F>> WithMath<UnitQuaternion<F>, M> {
            #[doc = concat!("As [`UnitQuaternion::", stringify!($method), "`], with the backend `M`.")]
            #[must_use]
            #[inline]
            pub fn $method(self) -> $angles<F> {
                $kernel::<F, M>(self.get())
            }
        }
    };
}

/// The conversions every angle type offers on top of the view's own `try_to_quaternion`: the
/// default backend, the infallible form that falls back to the identity, and `with_math`.
macro_rules! quaternion_conversions {
    ($ty:ident) => {
        impl<F: Real> $ty<F> {
            /// The unit quaternion of these angles; [`UnitQuaternion::IDENTITY`] if an angle is
            #[doc = concat!("NaN or infinite (see [`", stringify!($ty), "::try_to_quaternion`]).")]
            #[must_use]
            #[inline(always)]
            pub fn to_quaternion(&self) -> UnitQuaternion<F> {
                self.with_math::<F::DefaultMath>().to_quaternion()
            }

            /// The unit quaternion, or [`AttitudeError::NonFinite`] if an angle is NaN or
            /// infinite.
            #[inline(always)]
            pub fn try_to_quaternion(&self) -> Result<UnitQuaternion<F>, AttitudeError> {
                self.with_math::<F::DefaultMath>().try_to_quaternion()
            }

            /// These angles seen through the math backend `M` (see [`WithMath`]).
            #[inline(always)]
            pub const fn with_math<M: Math<F>>(self) -> WithMath<Self, M> {
                WithMath::new(self)
            }
        }

        impl<F: Real, M: Math<F>> WithMath<$ty<F>, M> {
            #[doc = concat!("As [`", stringify!($ty), "::to_quaternion`], with the backend `M`.")]
            #[must_use]
            #[inline]
            pub fn to_quaternion(self) -> UnitQuaternion<F> {
                self.try_to_quaternion().unwrap_or(UnitQuaternion::IDENTITY)
            }
        }
    };
}

/// A newtype for one angle in degrees, so that constructors taking several cannot be called
/// with them in the wrong order.
macro_rules! degrees_newtype {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
        #[repr(transparent)]
        pub struct $name<F: Real = f32>(pub F);

        impl<F: Real> $name<F> {
            #[inline(always)]
            pub(crate) fn to_rad(self) -> F {
                self.0 * F::RAD_PER_DEG
            }
        }
    };
}

use crate::error::AttitudeError;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// The input check of the extractions whose kernels validate themselves (one range test in
/// their hot path, rescaling or rejection in their cold path): none here.
#[inline(always)]
fn as_is<F: Real>(q: &Quaternion<F>) -> Result<Quaternion<F>, AttitudeError> {
    Ok(*q)
}

/// Whether three angles are all finite, in one floating-point test: x·0 is ±0 for a finite x
/// and NaN otherwise. Three bit tests cost the Cortex-M4F more, and LLVM turns them into
/// branch-free selects as soon as the angles are a local copy.
#[inline(always)]
fn all_finite<F: Real>(a: F, b: F, c: F) -> bool {
    a * F::ZERO + b * F::ZERO + c * F::ZERO == F::ZERO
}

mod ano;
mod compass;
mod degrees;
mod half_angle;
mod safe_asin;
mod textbook;
mod zyx;

pub use ano::AnoEuler;
pub use degrees::{HeadingDeg, PitchDeg, RollDeg, YawDeg};
pub use safe_asin::safe_asin;
pub use textbook::TextbookEuler;
pub use zyx::ZyxEuler;
