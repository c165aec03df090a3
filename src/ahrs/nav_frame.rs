//! Re-expressing an estimate in another navigation frame, keeping the sensor frame.
//!
//! The filters report the sensor frame relative to ENU. The crate's
//! [`Quaternion::enu_rfu_to_ned_frd`] and friends relabel *both* frames (navigation and body),
//! which is right when the body axes are also renamed (RFU → FRD). A raw sensor frame (BROAD's,
//! or any IMU's "sensor" axes) is not renamed, so only the navigation frame changes:
//! q_nav' = s ⊗ q_enu, s the rotation from ENU to the new frame's axes. Its DCM is S·C_b^n.

use crate::quaternion::Quaternion;
use crate::real::Real;

/// The same sensor attitude relative to north-east-down: x' = north (ENU y), y' = east (ENU x),
/// z' = down. s = 180° about (1, 1, 0)/√2.
///
/// ```
/// use attitude::{ahrs::nav_frame, Quaternion};
/// let q_enu = attitude::UnitQuaternion::<f64>::from_axis_angle([0.3, -0.2, 0.9], 0.7).into_inner();
/// let v_b = [0.1, 0.5, -0.8];
/// let enu = q_enu.rotate_body_to_nav(v_b);
/// let ned = nav_frame::enu_to_ned(&q_enu).rotate_body_to_nav(v_b);
/// assert!((ned[0] - enu[1]).abs() < 1e-15 && (ned[1] - enu[0]).abs() < 1e-15);
/// assert!((ned[2] + enu[2]).abs() < 1e-15);
/// ```
pub fn enu_to_ned<F: Real>(q_enu: &Quaternion<F>) -> Quaternion<F> {
    let a = F::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let (q0, q1, q2, q3) = (q_enu.q0, q_enu.q1, q_enu.q2, q_enu.q3);
    Quaternion::new(-(q1 + q2) * a, (q0 + q3) * a, (q0 - q3) * a, (q2 - q1) * a)
}

/// The same sensor attitude relative to north-west-up (Madgwick's and Mahony's "earth" frame,
/// x magnetic north): x' = north, y' = west, z' = up. s = Rz(−90°), so q_nwu = Rz(−90°) ⊗ q_enu
/// (BROAD turns its NWU filters into ENU with the inverse, Rz(+90°) ⊗ q).
pub fn enu_to_nwu<F: Real>(q_enu: &Quaternion<F>) -> Quaternion<F> {
    let a = F::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let (q0, q1, q2, q3) = (q_enu.q0, q_enu.q1, q_enu.q2, q_enu.q3);
    Quaternion::new((q0 + q3) * a, (q1 + q2) * a, (q2 - q1) * a, (q3 - q0) * a)
}

/// The inverse of [`enu_to_ned`] (the map is its own inverse: s ⊗ s = −1, the same rotation).
pub fn ned_to_enu<F: Real>(q_ned: &Quaternion<F>) -> Quaternion<F> {
    -enu_to_ned(q_ned)
}

/// The inverse of [`enu_to_nwu`]: q_enu = Rz(+90°) ⊗ q_nwu.
pub fn nwu_to_enu<F: Real>(q_nwu: &Quaternion<F>) -> Quaternion<F> {
    let a = F::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let (q0, q1, q2, q3) = (q_nwu.q0, q_nwu.q1, q_nwu.q2, q_nwu.q3);
    // (a, 0, 0, a) ⊗ q
    Quaternion::new((q0 - q3) * a, (q1 - q2) * a, (q2 + q1) * a, (q3 + q0) * a)
}
