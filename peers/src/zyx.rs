//! The peers' Z-Y-X extraction on the same task: unit quaternion `[q0, q1, q2, q3]` (scalar
//! first, C_b^n) → `[roll, pitch, yaw]` radians with C_b^n = Rz(yaw)·Ry(pitch)·Rx(roll).
//! `peers/tests/backend_peers.rs` checks that each mapping agrees with `attitude::ZyxEuler`.

/// glam: `EulerRot::ZYX` is the intrinsic Z-Y-X sequence and returns (yaw, pitch, roll).
#[inline]
pub fn glam_zyx(q: &[f32; 4]) -> [f32; 3] {
    let (yaw, pitch, roll) =
        glam::Quat::from_xyzw(q[1], q[2], q[3], q[0]).to_euler(glam::EulerRot::ZYX);
    [roll, pitch, yaw]
}

/// nalgebra: `UnitQuaternion::euler_angles` returns (roll, pitch, yaw) of Rz·Ry·Rx.
#[inline]
pub fn nalgebra_zyx(q: &[f32; 4]) -> [f32; 3] {
    let u =
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
    let (roll, pitch, yaw) = u.euler_angles();
    [roll, pitch, yaw]
}

/// quaternion-core: intrinsic `ZYX` returns [yaw, pitch, roll] (the sequence's order).
#[inline]
pub fn quaternion_core_zyx(q: &[f32; 4]) -> [f32; 3] {
    use quaternion_core::{RotationSequence, RotationType};
    let [yaw, pitch, roll] = quaternion_core::to_euler_angles(
        RotationType::Intrinsic,
        RotationSequence::ZYX,
        (q[0], [q[1], q[2], q[3]]),
    );
    [roll, pitch, yaw]
}

/// micromath's `Quaternion::to_euler`: (roll, pitch, yaw), its own atan2/asin approximations.
#[inline]
pub fn micromath_zyx(q: &[f32; 4]) -> [f32; 3] {
    let (roll, pitch, yaw) = micromath::Quaternion::new(q[0], q[1], q[2], q[3]).to_euler();
    [roll, pitch, yaw]
}

/// The textbook formulas evaluated plainly with libm: DCM elements of eq. 9.2.34, then
/// roll = atan2(T32, T33), pitch = asin(−T31) (clamped to ±90° outside [−1, 1]),
/// yaw = atan2(T21, T11). What a straightforward port of a flight controller's code costs.
#[inline]
pub fn plain_libm_zyx(q: &[f32; 4]) -> [f32; 3] {
    let [q0, q1, q2, q3] = *q;
    let t11 = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3;
    let t21 = 2.0 * (q1 * q2 + q0 * q3);
    let t31 = 2.0 * (q1 * q3 - q0 * q2);
    let t32 = 2.0 * (q2 * q3 + q0 * q1);
    let t33 = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
    let s = -t31;
    let pitch = if s >= 1.0 {
        core::f32::consts::FRAC_PI_2
    } else if s <= -1.0 {
        -core::f32::consts::FRAC_PI_2
    } else {
        libm::asinf(s)
    };
    [libm::atan2f(t32, t33), pitch, libm::atan2f(t21, t11)]
}
