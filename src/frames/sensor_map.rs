//! Crate-internal: the one place where a convention and a mounting meet the filters, which
//! run on body samples relabelled to RFU, relative to ENU.

use core::marker::PhantomData;

use super::attitude::Attitude;
use super::convention::{Convention, EnuRfu};
use super::mounting::Mounting;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SensorMap<F: Real, C: Convention> {
    mounting: Mounting<F>,
    _convention: PhantomData<C>,
}

impl<F: Real, C: Convention> SensorMap<F, C> {
    pub(crate) fn new(mounting: Mounting<F>) -> Self {
        Self {
            mounting,
            _convention: PhantomData,
        }
    }

    pub(crate) fn mounting(&self) -> Mounting<F> {
        self.mounting
    }

    /// A sensor sample (`C`'s axes) as the filters take it: R·v, relabelled to RFU.
    #[inline(always)]
    pub(crate) fn sample_in(&self, v: [F; 3]) -> [F; 3] {
        C::vec_to_enu_rfu(self.mounting.sensor_to_body(v))
    }

    /// The filter's estimate (body relabelled to RFU, relative to ENU) in `C`.
    #[inline]
    pub(crate) fn estimate_out(q_int: UnitQuaternion<F>) -> Attitude<F, C> {
        Attitude::<F, EnuRfu>::from_quaternion(q_int).relabel::<C>()
    }

    /// The filter state for the attitude `a` of `C`.
    pub(crate) fn estimate_in(a: &Attitude<F, C>) -> Quaternion<F> {
        a.relabel::<EnuRfu>().quaternion().into_inner()
    }

    /// A vector of the filter's body frame (RFU axes) or of ENU, in `C`'s axes.
    #[inline]
    pub(crate) fn vector_out(v: [F; 3]) -> [F; 3] {
        C::vec_from_enu_rfu(v)
    }
}
