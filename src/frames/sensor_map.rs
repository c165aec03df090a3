//! Crate-internal: the one place where a convention and a mounting meet the filters, which
//! run on the sensor's axes (relabelled to RFU) relative to ENU.
//!
//! q_int is the sensor (axes relabelled to RFU) relative to ENU, R_rfu the mounting in RFU
//! axes. The body relative to ENU is q_int ⊗ r_rfu*, and the convention relabels that.

use core::marker::PhantomData;

use super::attitude::Attitude;
use super::convention::{Convention, EnuRfu};
use super::mounting::Mounting;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::rotation_arc::arc_to_up;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SensorMap<F: Real, C: Convention> {
    /// The mounting with its axes relabelled to RFU.
    mounting_rfu: Mounting<F>,
    _convention: PhantomData<C>,
}

impl<F: Real, C: Convention> SensorMap<F, C> {
    pub(crate) fn new(mounting: Mounting<F>) -> Self {
        let r = C::quaternion_to_enu_rfu(mounting.quaternion().into_inner());
        let mounting_rfu = if mounting.is_identity() {
            Mounting::NONE
        } else {
            Mounting::from_quaternion(UnitQuaternion::new_unchecked(r))
        };
        Self {
            mounting_rfu,
            _convention: PhantomData,
        }
    }

    /// The mounting in the convention's axes.
    pub(crate) fn mounting(&self) -> Mounting<F> {
        if self.mounting_rfu.is_identity() {
            return Mounting::NONE;
        }
        let r = C::quaternion_from_enu_rfu(self.mounting_rfu.quaternion().into_inner());
        Mounting::from_quaternion(UnitQuaternion::new_unchecked(r))
    }

    /// A sensor sample (convention's axes) as the filters take it.
    #[inline(always)]
    pub(crate) fn sample_in(v: [F; 3]) -> [F; 3] {
        C::vec_to_enu_rfu(v)
    }

    /// The filter's estimate as the body attitude of the convention.
    #[inline]
    pub(crate) fn estimate_out(&self, q_int: UnitQuaternion<F>) -> Attitude<F, C> {
        let body_enu = self.body_enu_rfu(q_int);
        Attitude::<F, EnuRfu>::from_quaternion(body_enu).relabel::<C>()
    }

    /// The body (RFU-relabelled) relative to ENU for the filter's estimate `q_int`.
    #[inline]
    fn body_enu_rfu(&self, q_int: UnitQuaternion<F>) -> UnitQuaternion<F> {
        if self.mounting_rfu.is_identity() {
            q_int
        } else {
            q_int * self.mounting_rfu.quaternion().inverse()
        }
    }

    /// The filter state for the body attitude `a`: q_int = q_body ⊗ r_rfu.
    pub(crate) fn estimate_in(&self, a: &Attitude<F, C>) -> Quaternion<F> {
        let body_enu = a.relabel::<EnuRfu>().quaternion();
        if self.mounting_rfu.is_identity() {
            body_enu.into_inner()
        } else {
            (body_enu * self.mounting_rfu.quaternion()).into_inner()
        }
    }

    /// A vector of the filter's sensor frame (RFU axes), in the body axes of the convention.
    pub(crate) fn sensor_vector_out(&self, v_int: [F; 3]) -> [F; 3] {
        C::vec_from_enu_rfu(self.mounting_rfu.sensor_to_body(v_int))
    }

    /// A vector of ENU, in the navigation axes of the convention.
    pub(crate) fn nav_vector_out(v_enu: [F; 3]) -> [F; 3] {
        C::vec_from_enu_rfu(v_enu)
    }

    /// The filter's heading input that gives the body the heading `heading_rad`: a turn about
    /// the vertical moves the heading of every horizontal direction alike, so the sensor's
    /// heading moves by the same amount as the body's.
    pub(crate) fn heading_in<M: Math<F>>(&self, q_int: UnitQuaternion<F>, heading_rad: F) -> F {
        if self.mounting_rfu.is_identity() {
            return heading_rad;
        }
        let body = self.body_enu_rfu(q_int);
        let sensor_heading = q_int.with_math::<M>().to_textbook_euler().heading_rad;
        let body_heading = body.with_math::<M>().to_textbook_euler().heading_rad;
        sensor_heading + (heading_rad - body_heading)
    }

    /// Without a magnetometer a start takes the shortest arc from the measured up to ENU up;
    /// with a mounting, the filters take it for the sensor's axes. This is the body heading of
    /// the same arc taken for the body's axes (what an unmounted sensor would start with), or
    /// `None` when there is no mounting or no direction in `accel_int`.
    pub(crate) fn level_start_heading<M: Math<F>>(&self, accel_int: [F; 3]) -> Option<F> {
        if self.mounting_rfu.is_identity() {
            return None;
        }
        let up_sensor = vec3::unit::<F, M>(accel_int)?;
        let up_body = self.mounting_rfu.sensor_to_body(up_sensor);
        let arc = arc_to_up::<F, M>(up_body);
        Some(arc.with_math::<M>().to_textbook_euler().heading_rad)
    }
}
