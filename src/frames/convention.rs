//! The three frame conventions as types: which way each axis of the navigation and the body
//! frame points, chosen once, so that an attitude of one convention cannot be read in another.

use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

mod sealed {
    pub trait Sealed {}
}

/// A navigation frame with the body frame that goes with it: [`EnuRfu`], [`NedFrd`] or
/// [`NwuFlu`] (sealed: these three are the whole list).
///
/// Each is the ENU/RFU convention with its axes renamed by one rotation S (v_C = S·v_ENU/RFU,
/// the same S for the navigation and the body axes), so converting vectors and quaternions
/// between conventions only permutes and negates components: exact, and free on a target.
/// In every convention the accelerometer measures the specific force, which points up:
/// flat, it reads +g on z in ENU/RFU and NWU/FLU, −g on z in NED/FRD.
pub trait Convention: sealed::Sealed + Copy + Default + core::fmt::Debug + 'static {
    /// The Euler angles this convention's users read (the order their code is written in).
    type Euler<F: Real>: Copy + core::fmt::Debug;
    /// The convention's name as the command-line tools spell it (`enu-rfu`, `ned-frd`, `nwu-flu`).
    const NAME: &'static str;

    /// A vector given in this convention's axes, in ENU/RFU axes (S⁻¹·v).
    fn vec_to_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3];
    /// A vector given in ENU/RFU axes, in this convention's axes (S·v).
    fn vec_from_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3];
    /// The convention's Euler angles of `q` (body relative to navigation, this convention).
    fn euler<F: Real>(q: &UnitQuaternion<F>) -> Self::Euler<F>;

    /// A quaternion of this convention (body relative to navigation) relabelled to ENU/RFU:
    /// s⁻¹ ⊗ q ⊗ s, whose vector part is S⁻¹ times that of `q`.
    #[inline]
    fn quaternion_to_enu_rfu<F: Real>(q: Quaternion<F>) -> Quaternion<F> {
        let [x, y, z] = Self::vec_to_enu_rfu([q.q1, q.q2, q.q3]);
        Quaternion::new(q.q0, x, y, z)
    }

    /// A quaternion of ENU/RFU relabelled to this convention: s ⊗ q ⊗ s⁻¹.
    #[inline]
    fn quaternion_from_enu_rfu<F: Real>(q: Quaternion<F>) -> Quaternion<F> {
        let [x, y, z] = Self::vec_from_enu_rfu([q.q1, q.q2, q.q3]);
        Quaternion::new(q.q0, x, y, z)
    }
}

/// East-north-up navigation, right-forward-up body (x right wing, **y nose**, z up): the
/// textbook's (秦永元) and VQF's. Its Euler angles are [`TextbookEuler`] (heading Ψ, pitch
/// about the right wing, roll about the nose). The crate's default.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct EnuRfu;

/// North-east-down navigation, forward-right-down body (**x nose**, y right wing, z down):
/// PX4's and ArduPilot's. Its Euler angles are [`ZyxEuler`] (yaw clockwise from north, pitch
/// nose up, roll right wing down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NedFrd;

/// North-west-up navigation, forward-left-up body (**x nose**, y left wing, z up): ANO's and
/// x-io Fusion's (`FusionConventionNwu`). Its Euler angles are [`AnoEuler`], ANO's `to_euler`;
/// Fusion's Z-Y-X angles are `quaternion().to_zyx_euler()` of the same attitude.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NwuFlu;

impl sealed::Sealed for EnuRfu {}
impl sealed::Sealed for NedFrd {}
impl sealed::Sealed for NwuFlu {}

impl Convention for EnuRfu {
    type Euler<F: Real> = TextbookEuler<F>;
    const NAME: &'static str = "enu-rfu";

    #[inline]
    fn vec_to_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        v
    }
    #[inline]
    fn vec_from_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        v
    }
    #[inline]
    fn euler<F: Real>(q: &UnitQuaternion<F>) -> TextbookEuler<F> {
        q.to_textbook_euler()
    }
}

/// S: x' = y, y' = x, z' = −z (180° about (1, 1, 0)/√2); its own inverse.
impl Convention for NedFrd {
    type Euler<F: Real> = ZyxEuler<F>;
    const NAME: &'static str = "ned-frd";

    #[inline]
    fn vec_to_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        [v[1], v[0], -v[2]]
    }
    #[inline]
    fn vec_from_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        [v[1], v[0], -v[2]]
    }
    #[inline]
    fn euler<F: Real>(q: &UnitQuaternion<F>) -> ZyxEuler<F> {
        q.to_zyx_euler()
    }
}

/// S = Rz(−90°): x' = y, y' = −x, z' = z.
impl Convention for NwuFlu {
    type Euler<F: Real> = AnoEuler<F>;
    const NAME: &'static str = "nwu-flu";

    #[inline]
    fn vec_to_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        [-v[1], v[0], v[2]]
    }
    #[inline]
    fn vec_from_enu_rfu<F: Real>(v: [F; 3]) -> [F; 3] {
        [v[1], -v[0], v[2]]
    }
    #[inline]
    fn euler<F: Real>(q: &UnitQuaternion<F>) -> AnoEuler<F> {
        q.to_ano_euler()
    }
}
