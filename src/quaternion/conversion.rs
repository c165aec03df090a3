//! A [`Quaternion`] as other types: C_b^n in both forms and `[q0, q1, q2, q3]` (the Euler
//! extractions are generated per order in `src/euler/mod.rs`).

use crate::dcm::Dcm;
use crate::quaternion::Quaternion;
use crate::real::Real;

impl<F: Real> Quaternion<F> {
    /// C_b^n by eq. 9.2.34 (the homogeneous form, |q|² times a rotation); see
    /// [`Dcm::from_quaternion`] and, for how this differs from
    /// [`Quaternion::rotate_body_to_nav`] on a non-unit q, its documentation.
    #[must_use]
    #[inline]
    pub fn to_dcm(&self) -> Dcm<F> {
        Dcm::from_quaternion(self)
    }

    /// C_b^n by eq. 9.2.33 (the 1 − 2(…) form); see [`Dcm::from_quaternion_unit_form`]. For
    /// every q, `to_dcm_unit_form().mul_vec(v)` is [`Quaternion::rotate_body_to_nav`]`(v)`.
    #[must_use]
    #[inline]
    pub fn to_dcm_unit_form(&self) -> Dcm<F> {
        Dcm::from_quaternion_unit_form(self)
    }
}

impl<F: Real> From<[F; 4]> for Quaternion<F> {
    fn from(q: [F; 4]) -> Self {
        Self::from_array(q)
    }
}

impl<F: Real> From<Quaternion<F>> for [F; 4] {
    fn from(q: Quaternion<F>) -> Self {
        q.to_array()
    }
}
