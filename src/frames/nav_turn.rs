//! Crate-internal: the navigation frame turned about the vertical by ±90° with the sensor frame
//! kept (Madgwick's filter works in north-west-up; the crate reports east-north-up).

use crate::quaternion::Quaternion;
use crate::real::Real;

/// q_nwu = Rz(−90°) ⊗ q_enu: the same sensor attitude relative to north-west-up.
pub(crate) fn enu_to_nwu<F: Real>(q_enu: &Quaternion<F>) -> Quaternion<F> {
    let a = F::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let (q0, q1, q2, q3) = (q_enu.q0, q_enu.q1, q_enu.q2, q_enu.q3);
    Quaternion::new((q0 + q3) * a, (q1 + q2) * a, (q2 - q1) * a, (q3 - q0) * a)
}

/// q_enu = Rz(+90°) ⊗ q_nwu, the inverse of [`enu_to_nwu`].
pub(crate) fn nwu_to_enu<F: Real>(q_nwu: &Quaternion<F>) -> Quaternion<F> {
    let a = F::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let (q0, q1, q2, q3) = (q_nwu.q0, q_nwu.q1, q_nwu.q2, q_nwu.q3);
    Quaternion::new((q0 - q3) * a, (q1 - q2) * a, (q2 + q1) * a, (q3 + q0) * a)
}
