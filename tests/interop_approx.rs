//! `approx` feature: element-wise comparisons, and q ≈ −q for unit quaternions only.

use approx::{
    assert_abs_diff_eq, assert_relative_eq, assert_ulps_eq, AbsDiffEq, RelativeEq, UlpsEq,
};
use attitude::{Dcm, Quaternion, UnitQuaternion, ZyxEuler};

#[test]
fn quaternions_compare_element_wise_and_not_up_to_sign() {
    let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2);
    let nudged = Quaternion::new(0.9f32 + 1e-7, 0.1, 0.3, -0.2);
    assert_abs_diff_eq!(q, nudged, epsilon = 1e-6);
    assert_relative_eq!(q, nudged, max_relative = 1e-6);
    assert_ulps_eq!(q, nudged, max_ulps = 2);
    assert!(!q.abs_diff_eq(&Quaternion::new(0.9, 0.1, 0.3, -0.19), 1e-3));
    assert!(!q.abs_diff_eq(&-q, 1e-3));
    assert!(!q.relative_eq(&-q, 1e-3, 1e-3));
}

#[test]
fn unit_quaternions_compare_as_rotations() {
    let u = Quaternion::new(0.9f64, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap();
    assert_abs_diff_eq!(u, -u);
    assert_relative_eq!(u, -u);
    assert_ulps_eq!(u, -u);
    let other = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.1) * u;
    assert!(!u.abs_diff_eq(&other, 1e-3) && !u.abs_diff_eq(&-other, 1e-3));
    assert!(!u.relative_eq(&other, 1e-3, 1e-3) && !u.ulps_eq(&other, 1e-3, 4));
}

#[test]
fn dcm_and_euler_compare_element_wise() {
    let c = Quaternion::new(0.9f64, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap()
        .to_dcm();
    let mut d = c;
    d.rows[2][1] += 1e-12;
    assert_abs_diff_eq!(c, d, epsilon = 1e-11);
    assert!(!c.abs_diff_eq(&d, 1e-13));
    assert!(!c.abs_diff_eq(&Dcm::IDENTITY, 1e-3));
    let e = ZyxEuler {
        roll_rad: 0.1f32,
        pitch_rad: 0.2,
        yaw_rad: 0.3,
    };
    assert_relative_eq!(
        e,
        ZyxEuler {
            roll_rad: 0.1,
            pitch_rad: 0.2,
            yaw_rad: 0.3 + 1e-8
        }
    );
    // No wrap-around: π and −π are different numbers.
    let p = ZyxEuler {
        roll_rad: 0.0f64,
        pitch_rad: 0.0,
        yaw_rad: core::f64::consts::PI,
    };
    assert!(!p.abs_diff_eq(
        &ZyxEuler {
            yaw_rad: -core::f64::consts::PI,
            ..p
        },
        1e-6
    ));
}
