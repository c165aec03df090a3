//! Parity with glam (f32) and nalgebra (f64) on the same random inputs: slerp, the shortest
//! arc, axis-angle and the rotation vector agree as rotations wherever the peer is defined.

use attitude::{Quaternion, UnitQuaternion};
use proptest::prelude::*;

fn unit_q() -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("not near zero", |c| {
            c.iter().map(|x| x * x).sum::<f64>() > 0.01
        })
        .prop_map(|c| {
            let n = c.iter().map(|x| x * x).sum::<f64>().sqrt();
            c.map(|x| x / n)
        })
}

fn ours64(q: [f64; 4]) -> UnitQuaternion<f64> {
    Quaternion::from_array(q).try_normalize().unwrap()
}

fn ours32(q: [f64; 4]) -> UnitQuaternion<f32> {
    Quaternion::from_array(q.map(|x| x as f32))
        .try_normalize()
        .unwrap()
}

fn na(q: [f64; 4]) -> nalgebra::UnitQuaternion<f64> {
    nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
}

fn from_na(q: &nalgebra::UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    ours64([q.w, q.i, q.j, q.k])
}

fn gl(q: [f64; 4]) -> glam::Quat {
    glam::Quat::from_xyzw(q[1] as f32, q[2] as f32, q[3] as f32, q[0] as f32).normalize()
}

fn from_gl(q: glam::Quat) -> UnitQuaternion<f32> {
    Quaternion::new(q.w, q.x, q.y, q.z).try_normalize().unwrap()
}

fn unit3(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn slerp_agrees_with_nalgebra_and_glam(a in unit_q(), b in unit_q(), t in 0.0f64..1.0) {
        // nalgebra interpolates the given signs; on a's side of b both take the shorter way.
        let b = if a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>() < 0.0 { b.map(|x| -x) } else { b };
        prop_assume!(a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>() < 1.0 - 1e-9);
        let theirs = from_na(&na(a).slerp(&na(b), t));
        prop_assert!(ours64(a).slerp(&ours64(b), t).angle_to(&theirs) < 1e-12);
        let theirs32 = from_gl(gl(a).slerp(gl(b), t as f32));
        prop_assert!(ours32(a).slerp(&ours32(b), t as f32).angle_to(&theirs32) < 3e-6);
    }

    #[test]
    fn rotation_arc_agrees_with_nalgebra_and_glam(u in prop::array::uniform3(-1.0f64..1.0), v in prop::array::uniform3(-1.0f64..1.0)) {
        prop_assume!(unit3(u).iter().all(|x| x.is_finite()) && unit3(v).iter().all(|x| x.is_finite()));
        let (uu, vv) = (unit3(u), unit3(v));
        let dot = uu[0] * vv[0] + uu[1] * vv[1] + uu[2] * vv[2];
        // Away from opposite directions, where the arc is not unique.
        prop_assume!(dot > -0.999);
        let theirs = nalgebra::UnitQuaternion::rotation_between(&nalgebra::Vector3::from(u), &nalgebra::Vector3::from(v)).unwrap();
        let ours = UnitQuaternion::from_rotation_arc(u, v).unwrap();
        prop_assert!(ours.angle_to(&from_na(&theirs)) < 1e-12);
        let g = glam::Quat::from_rotation_arc(glam::Vec3::from(uu.map(|x| x as f32)).normalize(), glam::Vec3::from(vv.map(|x| x as f32)).normalize());
        let ours32 = UnitQuaternion::from_rotation_arc(u.map(|x| x as f32), v.map(|x| x as f32)).unwrap();
        // glam's arc is cos θ-based, so its own error grows towards opposite directions:
        // compared where it is well conditioned.
        if dot > -0.9 {
            prop_assert!(ours32.angle_to(&from_gl(g)) < 2e-6);
        }
    }

    #[test]
    fn axis_angle_and_rotation_vector_agree_with_nalgebra_and_glam(q in unit_q()) {
        let ours = ours64(q);
        let (axis, angle) = ours.to_axis_angle();
        // nalgebra's scaled_axis is its log, the shorter way like ours.
        let phi = na(q).scaled_axis();
        let log = ours.to_rotation_vector_rad();
        for k in 0..3 {
            prop_assert!((log[k] - phi[k]).abs() < 1e-12);
            prop_assert!((axis[k] * angle - phi[k]).abs() < 1e-12);
        }
        let back = nalgebra::UnitQuaternion::from_scaled_axis(nalgebra::Vector3::from(log));
        prop_assert!(UnitQuaternion::from_rotation_vector_rad(log).unwrap().angle_to(&from_na(&back)) < 1e-14);
        // glam's to_axis_angle does not take the shorter way: compare the rotations it names.
        let (g_axis, g_angle) = gl(q).to_axis_angle();
        let g_rot = UnitQuaternion::<f32>::from_axis_angle(g_axis.to_array(), g_angle);
        let (a32, angle32) = ours32(q).to_axis_angle();
        prop_assert!(UnitQuaternion::from_axis_angle(a32, angle32).angle_to(&g_rot) < 2e-6);
    }
}

/// Nearly opposite directions in f32. As a rotation the arc is ill-conditioned there (an f32
/// rounding of either vector moves its axis by ε/δ, δ the distance from opposite), so what is
/// compared is what it is for: how far `q * unit(from)` lands from `unit(to)`, in f64. glam's
/// is printed beside ours.
#[test]
fn nearly_opposite_arc_in_f32() {
    let mut worst_ours = 0.0f64;
    let mut worst_glam = 0.0f64;
    for k in 1..=7 {
        let eps = 10f32.powi(-k);
        let (u, v) = ([1.0f32, 0.2, -0.3], [-1.0f32, -0.2 + eps, 0.3]);
        let (uu, vv) = (unit3(u.map(f64::from)), unit3(v.map(f64::from)));
        let miss = |q: UnitQuaternion<f32>| {
            let image = ours64(q.to_array().map(f64::from)) * uu;
            (0..3).map(|i| (image[i] - vv[i]).abs()).fold(0.0, f64::max)
        };
        let g = glam::Quat::from_rotation_arc(
            glam::Vec3::from(u).normalize(),
            glam::Vec3::from(v).normalize(),
        );
        worst_ours = worst_ours.max(miss(UnitQuaternion::from_rotation_arc(u, v).unwrap()));
        worst_glam = worst_glam.max(miss(from_gl(g)));
    }
    eprintln!("nearly opposite arcs in f32, worst miss of unit(to): ours {worst_ours:e}, glam {worst_glam:e}");
    assert!(worst_ours < 1e-6, "{worst_ours:e}");
}
