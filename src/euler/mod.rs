//! Euler angles in three orders, each its own type so that frames and angle names cannot mix.
//!
//! | type | order | frames | C_b^n |
//! |---|---|---|---|
//! | [`TextbookEuler`] | heading Ψ, pitch θ, roll γ (秦永元 eq. 9.2.41) | ENU navigation, RFU body | Rz(−Ψ)·Rx(θ)·Ry(γ) |
//! | [`ZyxEuler`] | yaw ψ, pitch θ, roll φ (aerospace, ArduPilot, PX4) | NED/FRD, NWU/FLU or ENU | Rz(ψ)·Ry(θ)·Rx(φ) |
//! | [`AnoEuler`] | roll, pitch, yaw of ANO's `to_euler` | FLU body, z-up navigation | none: not one sequence |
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

/// The three conversions every angle type offers on top of its own `try_to_quaternion_with`:
/// the default backend, and the infallible form that falls back to the identity.
macro_rules! quaternion_conversions {
    ($ty:ident) => {
        impl<F: Real> $ty<F> {
            /// The unit quaternion of these angles; [`Quaternion::IDENTITY`] if an angle is NaN
            #[doc = concat!("or infinite (see [`", stringify!($ty), "::try_to_quaternion`]).")]
            pub fn to_quaternion(&self) -> Quaternion<F> {
                self.to_quaternion_with::<F::DefaultMath>()
            }

            #[doc = concat!("[`", stringify!($ty), "::to_quaternion`] with the math backend `M`.")]
            pub fn to_quaternion_with<M: Math<F>>(&self) -> Quaternion<F> {
                self.try_to_quaternion_with::<M>()
                    .unwrap_or(Quaternion::IDENTITY)
            }

            /// The unit quaternion, or [`AttitudeError::NonFinite`] if an angle is NaN or
            /// infinite.
            pub fn try_to_quaternion(&self) -> Result<Quaternion<F>, AttitudeError> {
                self.try_to_quaternion_with::<F::DefaultMath>()
            }
        }
    };
}

mod ano;
mod half_angle;
mod safe_asin;
mod textbook;
mod zyx;

pub use ano::AnoEuler;
pub use safe_asin::{safe_asin, safe_asin_with};
pub use textbook::TextbookEuler;
pub use zyx::ZyxEuler;
