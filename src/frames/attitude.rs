//! A unit quaternion that carries its frame convention in its type.

use core::marker::PhantomData;

use super::convention::{Convention, EnuRfu};
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

/// The body frame relative to the navigation frame of the convention `C` ([`EnuRfu`],
/// [`NedFrd`](super::NedFrd), [`NwuFlu`](super::NwuFlu)): a unit quaternion whose DCM is
/// C_b^n in `C`'s axes. The type keeps an attitude of one convention from being read as
/// another; [`Attitude::relabel`] is the one way across, and it renames the navigation and
/// the body axes together (the same physical attitude, exactly).
///
/// ```
/// use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
/// use attitude::frames::{Attitude, EnuRfu, NedFrd};
/// // Heading 30°, pitch 10° (nose up), roll 5° (right wing down) in textbook terms...
/// let e = attitude::TextbookEuler::<f64>::from_degrees(HeadingDeg(30.0), PitchDeg(10.0), RollDeg(5.0));
/// let enu = Attitude::<f64, EnuRfu>::from_quaternion(e.to_quaternion());
/// // ...is yaw 30°, pitch 10°, roll 5° in PX4's terms.
/// let px4 = enu.relabel::<NedFrd>().to_euler();
/// assert!((px4.yaw_deg() - 30.0).abs() < 1e-9);
/// assert!((px4.pitch_deg() - 10.0).abs() < 1e-9);
/// assert!((px4.roll_deg() - 5.0).abs() < 1e-9);
/// assert!((enu.heading_rad() - 30f64.to_radians()).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attitude<F: Real, C: Convention = EnuRfu> {
    q: UnitQuaternion<F>,
    _convention: PhantomData<C>,
}

impl<F: Real, C: Convention> Default for Attitude<F, C> {
    /// Level, nose north.
    fn default() -> Self {
        Self::from_quaternion(UnitQuaternion::IDENTITY)
    }
}

impl<F: Real, C: Convention> Attitude<F, C> {
    /// Labels `q` as the body of `C` relative to the navigation frame of `C`.
    #[must_use]
    #[inline]
    pub const fn from_quaternion(q: UnitQuaternion<F>) -> Self {
        Self {
            q,
            _convention: PhantomData,
        }
    }

    /// The quaternion (body relative to navigation, `C`'s axes, scalar first).
    #[must_use]
    #[inline]
    pub const fn quaternion(&self) -> UnitQuaternion<F> {
        self.q
    }

    /// The same physical attitude in the convention `D`: both frames renamed,
    /// C_D = S·C_C·Sᵀ; only permutes and negates components.
    #[must_use]
    #[inline]
    pub fn relabel<D: Convention>(&self) -> Attitude<F, D> {
        let enu_rfu = C::quaternion_to_enu_rfu(self.q.into_inner());
        Attitude::from_quaternion(UnitQuaternion::new_unchecked(D::quaternion_from_enu_rfu(
            enu_rfu,
        )))
    }

    /// The Euler angles of `C`'s users: [`TextbookEuler`](crate::TextbookEuler) for
    /// [`EnuRfu`], [`ZyxEuler`](crate::ZyxEuler) for [`NedFrd`](super::NedFrd) (PX4,
    /// ArduPilot), [`AnoEuler`](crate::AnoEuler) for [`NwuFlu`](super::NwuFlu) (ANO).
    #[must_use]
    #[inline]
    pub fn to_euler(&self) -> C::Euler<F> {
        C::euler(&self.q)
    }

    /// The heading: the direction of the nose (RFU y, FRD and FLU x) seen from above,
    /// clockwise from north, radians in (−π, π]. The same number in every convention (the
    /// textbook's Ψ, PX4's yaw); ANO's yaw and Fusion's NWU yaw are other angles.
    #[must_use]
    pub fn heading_rad(&self) -> F {
        let q = self.relabel::<EnuRfu>().q;
        q.to_textbook_euler().heading_rad
    }

    /// v_nav = C_b^n·v_body, both in `C`'s axes.
    #[must_use]
    #[inline]
    pub fn rotate_body_to_nav(&self, v_body: [F; 3]) -> [F; 3] {
        self.q.rotate_body_to_nav(v_body)
    }

    /// v_body = C_n^b·v_nav, both in `C`'s axes.
    #[must_use]
    #[inline]
    pub fn rotate_nav_to_body(&self, v_nav: [F; 3]) -> [F; 3] {
        self.q.rotate_nav_to_body(v_nav)
    }
}
