//! The DCM: eq. 9.2.34 against 9.2.33, orthonormality, DCM → quaternion → DCM, vector rotation,
//! and the Euler angles against eq. 9.2.41 where it is well conditioned.

mod common;

use attitude::UnitQuaternion;
use attitude::{Dcm, Quaternion};
use common::strategies::unit_quaternion;
use common::{angle_diff, rotation_error};
use proptest::prelude::*;

fn max_diff(a: &Dcm<f64>, b: &Dcm<f64>) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a.rows[i][j] - b.rows[i][j]).abs());
        }
    }
    m
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn dcm_is_a_rotation(q in unit_quaternion()) {
        let c = q.to_dcm();
        prop_assert!(c.orthonormality_error() < 1e-14);
        prop_assert!((c.determinant() - 1.0).abs() < 1e-14);
        prop_assert!(max_diff(&c, &q.to_dcm_unit_form()) < 1e-14);
    }

    #[test]
    fn dcm_quaternion_dcm(q in unit_quaternion()) {
        let back = q.to_dcm().try_to_quaternion().unwrap();
        prop_assert!(rotation_error(&back, &q) < 1e-14);
        prop_assert!(back.q0 >= 0.0);
        prop_assert!(max_diff(&back.to_dcm(), &q.to_dcm()) < 1e-14);
        let q32 = common::to_f32(&q);
        let back32 = q32.to_dcm().try_to_quaternion().unwrap();
        prop_assert!(rotation_error(&back32, &q32) < 1e-6);
    }

    #[test]
    fn rotating_a_vector_is_multiplying_by_the_dcm(q in unit_quaternion(), v in prop::array::uniform3(-10.0f64..10.0)) {
        let by_q = q.rotate_body_to_nav(v);
        let by_c = q.to_dcm().mul_vec(v);
        for k in 0..3 {
            prop_assert!((by_q[k] - by_c[k]).abs() < 1e-13);
        }
        let back = q.rotate_nav_to_body(by_q);
        let by_ct = q.to_dcm().transpose().mul_vec(by_q);
        for k in 0..3 {
            prop_assert!((back[k] - v[k]).abs() < 1e-13 && (by_ct[k] - v[k]).abs() < 1e-13);
        }
    }

    /// C(p ⊗ q) = C(p)·C(q): the Hamilton product composes rotations as matrices do.
    #[test]
    fn product_composes_like_matrices(p in unit_quaternion(), q in unit_quaternion()) {
        let lhs = (p * q).to_dcm();
        let rhs = p.to_dcm().mul_dcm(&q.to_dcm());
        prop_assert!(max_diff(&lhs, &rhs) < 1e-14);
    }

    /// Eq. 9.2.34 scales with |q|²; eq. 9.2.33 does not, and differs on the diagonal only.
    #[test]
    fn homogeneous_and_unit_forms_differ_for_non_unit_q(q in unit_quaternion(), s in 0.5f64..2.0) {
        let scaled = Quaternion::new(q.q0 * s, q.q1 * s, q.q2 * s, q.q3 * s);
        let (h, u, c) = (scaled.to_dcm(), scaled.to_dcm_unit_form(), q.to_dcm());
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((h.rows[i][j] - s * s * c.rows[i][j]).abs() < 1e-13);
                if i != j {
                    prop_assert_eq!(h.rows[i][j], u.rows[i][j]);
                }
            }
            // Diagonal of 9.2.33 − 9.2.34 is (1 − |q|²): the unit form is not a multiple of a rotation.
            prop_assert!((u.rows[i][i] - h.rows[i][i] - (1.0 - s * s)).abs() < 1e-13);
        }
    }

    /// Where eq. 9.2.41 is well conditioned (|θ| ≤ 80°), the crate's angles are its angles,
    /// and likewise for the Z-Y-X formulas of docs/frames.md.
    #[test]
    fn angles_equal_the_dcm_formulas_away_from_lock(q in unit_quaternion()) {
        let t = q.to_dcm();
        let e = q.to_textbook_euler();
        if t.t32().abs() < 80f64.to_radians().sin() {
            prop_assert!((e.pitch_rad - t.t32().asin()).abs() < 1e-12);
            prop_assert!(angle_diff(e.roll_rad, (-t.t31()).atan2(t.t33())) < 1e-12);
            prop_assert!(angle_diff(e.heading_rad, t.t12().atan2(t.t22())) < 1e-12);
        }
        let z = q.to_zyx_euler();
        if t.t31().abs() < 80f64.to_radians().sin() {
            prop_assert!((z.pitch_rad - (-t.t31()).asin()).abs() < 1e-12);
            prop_assert!(angle_diff(z.roll_rad, t.t32().atan2(t.t33())) < 1e-12);
            prop_assert!(angle_diff(z.yaw_rad, t.t21().atan2(t.t11())) < 1e-12);
        }
    }

    /// A finite nonzero non-unit quaternion has the angles of q/|q| (textbook and Z-Y-X),
    /// however large or small it is.
    #[test]
    fn non_unit_quaternions_give_the_angles_of_the_normalized_one(q in unit_quaternion(), exp in -140i32..120) {
        let s = 2f64.powi(exp) * 1.37;
        let q32 = common::to_f32(&q);
        let scaled = Quaternion::new(q32.q0 * s as f32, q32.q1 * s as f32, q32.q2 * s as f32, q32.q3 * s as f32);
        prop_assume!(scaled.check().is_ok());
        // The scaling itself rounds (and underflows for the smallest): compare with the scaled
        // value normalized in f64.
        let unit = common::to_f64(&scaled).try_normalize().unwrap();
        let (a, b) = (scaled.to_zyx_euler(), unit.to_zyx_euler());
        prop_assert!((a.pitch_rad as f64 - b.pitch_rad).abs() < 2e-6, "{a:?} {b:?}");
        prop_assert!(rotation_error(&common::to_f64(&a.to_quaternion()), &unit) < 3e-6);
        let (a, b) = (scaled.to_textbook_euler(), unit.to_textbook_euler());
        prop_assert!((a.pitch_rad as f64 - b.pitch_rad).abs() < 2e-6, "{a:?} {b:?}");
        prop_assert!(rotation_error(&common::to_f64(&a.to_quaternion()), &unit) < 3e-6);
    }
}

#[test]
fn shepperd_handles_every_branch_and_the_half_turns() {
    // Half turns about each axis make q0 = 0: the trace branch would divide by zero.
    for axis in 0..3 {
        let mut a = [0.0f64; 3];
        a[axis] = 1.0;
        for angle in [std::f64::consts::PI, 3.0, 0.1] {
            let q = UnitQuaternion::from_axis_angle(a, angle);
            let back = q.to_dcm().try_to_quaternion().unwrap();
            assert!(
                rotation_error(&back, &q) < 1e-14,
                "axis {axis} angle {angle}"
            );
        }
    }
    assert_eq!(
        Dcm::<f32>::IDENTITY.to_quaternion(),
        UnitQuaternion::IDENTITY
    );
}
