//! `mint` feature: round trips to glam and nalgebra through mint, and the rotations agree.

use attitude::{AttitudeError, Dcm, Quaternion, UnitQuaternion};

fn sample() -> UnitQuaternion<f32> {
    Quaternion::new(0.9f32, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap()
}

#[test]
fn glam_quat_round_trip_is_the_same_rotation() {
    let q = sample();
    let g: glam::Quat = mint::Quaternion::from(q).into();
    assert_eq!([g.w, g.x, g.y, g.z], q.to_array());
    let v = [0.3f32, -1.2, 2.0];
    let by_glam = g * glam::Vec3::from(v);
    let by_us = q * v;
    for k in 0..3 {
        assert!(
            (by_glam[k] - by_us[k]).abs() < 1e-6,
            "{by_glam} vs {by_us:?}"
        );
    }
    let back = Quaternion::from(mint::Quaternion::from(g));
    assert_eq!(back, q.into_inner());
    let unit = UnitQuaternion::try_from(mint::Quaternion::from(g)).unwrap();
    assert!(unit.angle_to(&q) < 1e-6);
}

#[test]
fn glam_mat3_round_trip_through_both_layouts() {
    let c = sample().to_dcm();
    let by_rows: glam::Mat3 = mint::RowMatrix3::from(c).into();
    let by_columns: glam::Mat3 = mint::ColumnMatrix3::from(c).into();
    assert_eq!(by_rows, by_columns);
    // glam's rotation matrix of the quaternion is C_b^n too.
    let g: glam::Quat = mint::Quaternion::from(sample()).into();
    assert!(by_rows.abs_diff_eq(glam::Mat3::from_quat(g), 1e-6));
    assert_eq!(Dcm::from(mint::RowMatrix3::from(by_rows)), c);
    assert_eq!(Dcm::from(mint::ColumnMatrix3::from(by_columns)), c);
}

#[test]
fn nalgebra_round_trip_is_the_same_rotation() {
    let q = Quaternion::new(0.9f64, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap();
    let n: nalgebra::Quaternion<f64> = mint::Quaternion::from(q).into();
    assert_eq!([n.w, n.i, n.j, n.k], q.to_array());
    let n_unit = nalgebra::UnitQuaternion::new_unchecked(n);
    let v = [0.3f64, -1.2, 2.0];
    let by_nalgebra = n_unit * nalgebra::Vector3::from(v);
    let by_us = q * v;
    for k in 0..3 {
        assert!((by_nalgebra[k] - by_us[k]).abs() < 1e-15);
    }
    let m: nalgebra::Matrix3<f64> = mint::ColumnMatrix3::from(q.to_dcm()).into();
    assert!((m - n_unit.to_rotation_matrix().into_inner()).abs().max() < 1e-15);
    let back_m: mint::ColumnMatrix3<f64> = m.into();
    assert_eq!(Dcm::from(back_m), q.to_dcm());
    let back: mint::Quaternion<f64> = n_unit.into();
    // Normalized again on the way in, so equal to rounding.
    assert_eq!(Quaternion::from(back), q.into_inner());
    assert!(UnitQuaternion::try_from(back).unwrap().angle_to(&q) < 1e-15);
}

#[test]
fn a_zero_or_nan_mint_quaternion_is_not_a_unit_quaternion() {
    let zero: mint::Quaternion<f32> = Quaternion::new(0.0, 0.0, 0.0, 0.0).into();
    assert_eq!(UnitQuaternion::try_from(zero), Err(AttitudeError::Zero));
    let nan: mint::Quaternion<f32> = Quaternion::new(1.0, f32::NAN, 0.0, 0.0).into();
    assert_eq!(UnitQuaternion::try_from(nan), Err(AttitudeError::NonFinite));
}
