//! Property tests of the quaternion operations (slerp, log/exp, shortest arc, product, angle) against the crate's existing conversions
//! (to_dcm, angle_to, from_axis_angle, rotate_body_to_nav, the Euler angles), and the answers
//! they document for bad input.

use attitude::{
    AttitudeError, Dcm, Fast, Libm, Math, Micromath, Quaternion, UnitQuaternion, WithMath,
};
use proptest::prelude::*;

fn unit_q() -> impl Strategy<Value = UnitQuaternion<f64>> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("not near zero", |c| {
            c.iter().map(|x| x * x).sum::<f64>() > 0.01
        })
        .prop_map(|c| Quaternion::from_array(c).try_normalize().unwrap())
}

fn vec3(lim: f64) -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-lim..lim)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn dcm_dist(a: &Dcm<f64>, b: &Dcm<f64>) -> f64 {
    (0..3)
        .map(|i| dist(a.rows[i], b.rows[i]))
        .fold(0.0, f64::max)
}

/// The angle between two directions, by atan2 (accurate at 0 and π).
fn angle_between(u: [f64; 3], v: [f64; 3]) -> f64 {
    let c = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    norm(c).atan2(u[0] * v[0] + u[1] * v[1] + u[2] * v[2])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// slerp turns at a constant rate along the geodesic: a fraction t of the angle from a,
    /// 1 − t of it from b, for t inside and outside [0, 1]; and −b gives the same path.
    #[test]
    fn slerp_is_the_constant_rate_geodesic(a in unit_q(), b in unit_q(), u in 0.0f64..1.0) {
        let theta = a.angle_to(&b);
        // t in [−2, 3], where neither turned angle reaches π (beyond it angle_to folds back).
        let (lo, hi) = ((1.0 - 3.1 / theta).max(-2.0), (3.1 / theta).min(3.0));
        let t = lo + u * (hi - lo);
        let s = a.slerp(&b, t);
        prop_assert!((s.angle_to(&a) - t.abs() * theta).abs() < 1e-12);
        prop_assert!((s.angle_to(&b) - (1.0 - t).abs() * theta).abs() < 1e-12);
        prop_assert!(a.slerp(&-b, t).angle_to(&s) < 1e-12);
        prop_assert!((s.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn slerp_end_points(a in unit_q(), b in unit_q()) {
        prop_assert!(a.slerp(&b, 0.0).angle_to(&a) < 1e-15);
        prop_assert!(a.slerp(&b, 1.0).angle_to(&b) < 1e-12);
    }

    /// Near-parallel inputs: the relative rotation is tiny, and slerp resolves it to relative
    /// precision rather than snapping to an end point.
    #[test]
    fn slerp_near_parallel(a in unit_q(), axis in vec3(1.0), exp in -15.0f64..-3.0, t in 0.0f64..1.0) {
        prop_assume!(norm(axis) > 0.1);
        let angle = 10f64.powf(exp);
        let b = a * UnitQuaternion::from_axis_angle(axis, angle);
        let s = a.slerp(&b, t);
        // angle_to itself resolves angles down to a few 1e-16 rad.
        prop_assert!((s.angle_to(&a) - t * angle).abs() < 1e-9 * angle + 2e-15);
    }

    /// nlerp follows the same great circle as slerp (the two angles add up), meets slerp at
    /// the midpoint, and is monotonic in t.
    #[test]
    fn nlerp_stays_on_the_geodesic(a in unit_q(), b in unit_q(), t in 0.0f64..1.0) {
        let theta = a.angle_to(&b);
        let n = a.nlerp(&b, t);
        prop_assert!((n.angle_to(&a) + n.angle_to(&b) - theta).abs() < 1e-12);
        prop_assert!(a.nlerp(&b, 0.5).angle_to(&a.slerp(&b, 0.5)) < 1e-12);
        prop_assert!(a.nlerp(&b, t * 0.5).angle_to(&a) <= n.angle_to(&a) + 1e-15);
        prop_assert!(a.nlerp(&-b, t).angle_to(&n) < 1e-12);
    }

    /// to_axis_angle inverts from_axis_angle; the axis is the rotation's fixed direction
    /// (checked through the DCM) and the angle is angle_to(identity).
    #[test]
    fn axis_angle_round_trip(q in unit_q()) {
        let (axis, angle) = q.to_axis_angle();
        prop_assert!((norm(axis) - 1.0).abs() < 1e-15);
        prop_assert!((0.0..=std::f64::consts::PI).contains(&angle));
        prop_assert!((angle - q.angle_to(&UnitQuaternion::IDENTITY)).abs() < 1e-14);
        prop_assert!(UnitQuaternion::from_axis_angle(axis, angle).angle_to(&q) < 1e-14);
        prop_assert!(dist(q.to_dcm() * axis, axis) < 1e-14);
        prop_assert_eq!((-q).to_axis_angle(), (axis, angle));
    }

    /// exp and log: inverse of each other, |log q| is the rotation angle, exp(φ) is
    /// from_axis_angle(φ, |φ|).
    #[test]
    fn exp_log_round_trip(q in unit_q(), phi in vec3(1.8)) {
        let log = q.to_rotation_vector_rad();
        prop_assert!((norm(log) - q.angle_to(&UnitQuaternion::IDENTITY)).abs() < 1e-14);
        prop_assert!(UnitQuaternion::from_rotation_vector_rad(log).unwrap().angle_to(&q) < 1e-14);
        prop_assume!(norm(phi) < 3.1);
        let e = UnitQuaternion::from_rotation_vector_rad(phi).unwrap();
        prop_assert!(dist(e.to_rotation_vector_rad(), phi) < 1e-14);
        prop_assert!(e.angle_to(&UnitQuaternion::from_axis_angle(phi, norm(phi))) < 1e-14);
    }

    /// The shortest arc turns `from` onto `to`, by the angle between them, about an axis
    /// perpendicular to both; exactly and nearly opposite directions included.
    #[test]
    fn rotation_arc_maps_from_onto_to(u in vec3(100.0), v in vec3(100.0), opposite in any::<bool>(), nudge in -1e-9f64..1e-9) {
        prop_assume!(norm(u) > 1e-3 && norm(v) > 1e-3);
        let v = if opposite { [-u[0] * 2.0 + nudge, -u[1] * 2.0, -u[2] * 2.0] } else { v };
        let q = UnitQuaternion::from_rotation_arc(u, v).unwrap();
        let (un, vn) = (u.map(|x| x / norm(u)), v.map(|x| x / norm(v)));
        prop_assert!(dist(q * un, vn) < 1e-13, "{:?}", q * un);
        prop_assert!((q.angle_to(&UnitQuaternion::IDENTITY) - angle_between(u, v)).abs() < 1e-12);
        let (axis, _) = q.to_axis_angle();
        prop_assert!((axis[0] * un[0] + axis[1] * un[1] + axis[2] * un[2]).abs() < 1e-12);
    }

    /// The operators agree with the DCM: (a·b) as matrices, q * v as C_b^n · v, and
    /// Dcm * Dcm / Dcm * v as mul_dcm / mul_vec.
    #[test]
    fn operators_agree_with_the_dcm(a in unit_q(), b in unit_q(), v in vec3(10.0)) {
        prop_assert!(dcm_dist(&(a * b).to_dcm(), &(a.to_dcm() * b.to_dcm())) < 1e-14);
        prop_assert!(dist(a * v, a.to_dcm() * v) < 1e-13);
        prop_assert!(dist(a * v, a.rotate_body_to_nav(v)) == 0.0);
        prop_assert!(dist(a.inverse() * (a * v), v) < 1e-13);
        prop_assert_eq!(a.to_dcm() * b.to_dcm(), a.to_dcm().mul_dcm(&b.to_dcm()));
        prop_assert_eq!(a.to_dcm() * v, a.to_dcm().mul_vec(v));
        let mut c = a;
        c *= b;
        prop_assert_eq!(c, a * b);
    }

    /// q ⊗ q⁻¹ = 1 for any finite nonzero q, tiny and huge ones included.
    #[test]
    fn try_inverse_inverts(c in prop::array::uniform4(-1.0f64..1.0), scale_exp in -200i32..200) {
        prop_assume!(c.iter().map(|x| x * x).sum::<f64>() > 1e-4);
        let s = 2f64.powi(scale_exp);
        let q = Quaternion::from_array(c.map(|x| x * s));
        let inv = q.try_inverse().unwrap();
        for p in [q * inv, inv * q] {
            let e = (p.q0 - 1.0).abs().max(p.q1.abs()).max(p.q2.abs()).max(p.q3.abs());
            prop_assert!(e < 1e-15, "{:?}", p);
        }
    }

    /// Z-Y-X yaw in [0°, 360°): the same angle as yaw_deg, modulo 360°.
    #[test]
    fn yaw_0_360_is_yaw_modulo_a_turn(q in unit_q()) {
        let e = q.to_zyx_euler();
        let y = e.yaw_0_360_deg();
        prop_assert!((0.0..360.0).contains(&y));
        prop_assert!(((y - e.yaw_deg()).rem_euclid(360.0) % 360.0).min((e.yaw_deg() - y).rem_euclid(360.0)) < 1e-12);
        let e32 = Quaternion::from_array(q.to_array().map(|x| x as f32)).normalize_or_identity().to_zyx_euler();
        prop_assert!((0.0..360.0).contains(&e32.yaw_0_360_deg()));
    }
}

#[test]
fn yaw_0_360_edges() {
    let yaw = |rad: f32| {
        attitude::ZyxEuler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            yaw_rad: rad,
        }
        .yaw_0_360_deg()
    };
    assert_eq!(yaw(0.0), 0.0);
    assert_eq!(yaw(-0.0), 0.0);
    // −1e-7 rad is −5.7e-6°, and 360 − 5.7e-6 rounds to 360 in f32: reported as 0.
    assert_eq!(yaw(-1e-7), 0.0);
    assert!((yaw(-core::f32::consts::FRAC_PI_2) - 270.0).abs() < 1e-4);
    assert_eq!(yaw(core::f32::consts::PI), 180.0);
    assert!(yaw(f32::NAN).is_nan());
}

#[test]
fn exactly_opposite_directions_turn_half_way_round() {
    for u in [
        [1.0f64, 0.0, 0.0],
        [0.0, -2.0, 0.0],
        [0.0, 0.0, 5.0],
        [1.0, 1.0, 1.0],
        [3.0, -1.0, 2.0],
    ] {
        let v = u.map(|x| -x * 0.5);
        let q = UnitQuaternion::from_rotation_arc(u, v).unwrap();
        assert!(q.q0.abs() < 1e-15, "{q:?}");
        let un = u.map(|x| x / norm(u));
        assert!(dist(q * un, un.map(|x| -x)) < 1e-15, "{u:?}: {q:?}");
    }
    // The documented choice: about x × e, e the axis of x's smallest component (z for (1, 0, 0)
    // by the first-of-equals rule: y and z tie, y comes first, so e = y, axis = x × y = z).
    let q = UnitQuaternion::from_rotation_arc([1.0f64, 0.0, 0.0], [-1.0, 0.0, 0.0]).unwrap();
    assert_eq!(q.to_array(), [0.0, 0.0, 0.0, 1.0]);
    // Parallel directions give the identity.
    let q = UnitQuaternion::from_rotation_arc([0.0f32, 0.0, 2.0], [0.0, 0.0, 7.0]).unwrap();
    assert_eq!(q.to_array(), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn bad_input_answers() {
    let a = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 0.3);
    let b = UnitQuaternion::<f32>::from_axis_angle([1.0, 0.0, 0.0], 0.7);
    for t in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        assert_eq!(a.slerp(&b, t), a);
        assert_eq!(a.nlerp(&b, t), a);
    }
    // Huge finite t: where the turned angle or the blend overflows the answer is `a`, not NaN;
    // where it does not, nlerp gives its limit direction, unit as ever.
    let far = a.slerp(&b, f32::MAX); // 0.8 rad · f32::MAX: finite, so still a rotation
    assert!((far.norm() - 1.0).abs() < 1e-6);
    let half_turn_ish = UnitQuaternion::<f32>::from_axis_angle([0.0, 0.0, 1.0], 3.0);
    assert_eq!(
        UnitQuaternion::IDENTITY.slerp(&half_turn_ish, f32::MAX),
        UnitQuaternion::IDENTITY
    );
    let far = a.nlerp(&b, 1e30);
    assert!((far.norm() - 1.0).abs() < 1e-6);
    let c = UnitQuaternion::new_unchecked(Quaternion::new(0.6f32, 0.8, 0.0, 0.0));
    let d = UnitQuaternion::new_unchecked(Quaternion::new(0.6f32, -0.8, 0.0, 0.0));
    assert_eq!(c.nlerp(&d, f32::MAX), c); // −1.2·f32::MAX overflows

    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_arc([0.0; 3], [1.0, 0.0, 0.0]),
        Err(AttitudeError::Zero)
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_arc([1.0, 0.0, 0.0], [f32::NAN, 0.0, 0.0]),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_arc([f32::INFINITY, 0.0, 0.0], [1.0, 0.0, 0.0]),
        Err(AttitudeError::NonFinite)
    );
    // Tiny and huge vectors are fine.
    let q = UnitQuaternion::<f32>::from_rotation_arc([1e-40, 0.0, 0.0], [0.0, 3e38, 0.0]).unwrap();
    assert!(
        q.angle_to(&UnitQuaternion::from_axis_angle(
            [0.0, 0.0, 1.0],
            core::f32::consts::FRAC_PI_2
        )) < 1e-6
    );

    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_vector_rad([f32::NAN, 0.0, 0.0]),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_vector_rad([3e38, 3e38, 0.0]),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(
        UnitQuaternion::<f32>::from_rotation_vector_rad([0.0; 3]),
        Ok(UnitQuaternion::IDENTITY)
    );
    assert_eq!(
        UnitQuaternion::<f32>::IDENTITY.to_rotation_vector_rad(),
        [0.0; 3]
    );
    assert_eq!(
        UnitQuaternion::<f32>::IDENTITY.to_axis_angle(),
        ([1.0, 0.0, 0.0], 0.0)
    );

    assert_eq!(
        Quaternion::<f32>::new(0.0, 0.0, 0.0, 0.0).try_inverse(),
        Err(AttitudeError::Zero)
    );
    assert_eq!(
        Quaternion::new(f32::NAN, 0.0, 0.0, 0.0).try_inverse(),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(
        Quaternion::new(0.0, f32::INFINITY, 0.0, 0.0).try_inverse(),
        Err(AttitudeError::NonFinite)
    );
    // 1/1e-40 overflows f32.
    assert_eq!(
        Quaternion::new(1e-40f32, 0.0, 0.0, 0.0).try_inverse(),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(
        Quaternion::new(2e-38f32, 0.0, 0.0, 0.0).try_inverse(),
        Ok(Quaternion::new(5e37, 0.0, 0.0, 0.0))
    );
}

/// A vector part so small that its square underflows: the axis stays exact with every
/// backend, and the angle is exact to rounding with Libm (Fast's arctangent is accurate in
/// absolute terms, 5.5e-7 rad, and returns 0 for so tiny a ratio).
#[test]
fn tiny_rotations_keep_their_axis() {
    let q = UnitQuaternion::new_unchecked(Quaternion::new(1.0f32, 0.0, 3e-30, 4e-30));
    for (axis, angle) in [q.to_axis_angle(), q.with_math::<Libm>().to_axis_angle()] {
        assert!(
            (axis[1] - 0.6).abs() < 1e-6 && (axis[2] - 0.8).abs() < 1e-6,
            "{axis:?}"
        );
        assert!(angle.abs() < 1e-6);
    }
    let (_, angle) = q.with_math::<Libm>().to_axis_angle();
    assert!((angle / 1e-29 - 1.0).abs() < 1e-6, "{angle}");
    let phi = q.with_math::<Libm>().to_rotation_vector_rad();
    assert!((phi[1] / 6e-30 - 1.0).abs() < 1e-6 && (phi[2] / 8e-30 - 1.0).abs() < 1e-6);
}

/// Products of unit quaternions stay unit over a long chain (one Newton step per product),
/// where the plain Quaternion product drifts.
#[test]
fn long_product_chains_stay_unit() {
    let step = UnitQuaternion::<f32>::from_axis_angle([0.3, -0.5, 0.8], 0.001);
    let mut unit = UnitQuaternion::IDENTITY;
    let mut raw = Quaternion::IDENTITY;
    for _ in 0..100_000 {
        unit *= step;
        raw = raw * step.into_inner();
    }
    assert!(
        (unit.norm_squared() - 1.0).abs() < 1e-6,
        "{}",
        unit.norm_squared()
    );
    assert!(
        (raw.norm_squared() - 1.0).abs() > 1e-5,
        "the raw chain was expected to drift"
    );
}

fn unit_invariant_holds<M: Math<f32>>() {
    let a = UnitQuaternion::<f32>::from_axis_angle([0.1, 0.9, -0.3], 2.5);
    let b = UnitQuaternion::<f32>::from_axis_angle([-0.7, 0.2, 0.4], -1.9);
    let tol = UnitQuaternion::<f32>::NORM_TOLERANCE;
    for t in [-1.3f32, 0.0, 0.2, 0.5, 0.9, 1.0, 2.2] {
        let s = a.with_math::<M>().slerp(&b, t);
        let n = a.with_math::<M>().nlerp(&b, t);
        assert!(
            (f64::from(s.norm()) - 1.0).abs() <= tol,
            "slerp t={t}: {}",
            s.norm()
        );
        assert!(
            (f64::from(n.norm()) - 1.0).abs() <= tol,
            "nlerp t={t}: {}",
            n.norm()
        );
    }
    for phi in [
        [0.0f32, 0.0, 0.0],
        [1e-3, 0.0, 0.0],
        [0.3, -0.2, 0.1],
        [2.0, 1.0, -1.5],
        [40.0, 0.0, 3.0],
    ] {
        let e = WithMath::<UnitQuaternion<f32>, M>::from_rotation_vector_rad(phi).unwrap();
        assert!(
            (f64::from(e.norm()) - 1.0).abs() <= tol,
            "exp {phi:?}: {}",
            e.norm()
        );
    }
    for (u, v) in [
        ([1.0f32, 2.0, 3.0], [-3.0f32, 0.5, 2.0]),
        ([0.0, 0.0, 1.0], [0.0, 1e-3, -1.0]),
        ([5.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
    ] {
        let q = WithMath::<UnitQuaternion<f32>, M>::from_rotation_arc(u, v).unwrap();
        assert!(
            (f64::from(q.norm()) - 1.0).abs() <= tol,
            "arc {u:?} {v:?}: {}",
            q.norm()
        );
    }
}

#[test]
fn every_backend_keeps_the_unit_invariant() {
    unit_invariant_holds::<Fast>();
    unit_invariant_holds::<Libm>();
    unit_invariant_holds::<Micromath>();
}

/// The views pick the backend and nothing else: with Libm in f64 they are the plain methods.
#[test]
fn views_are_the_plain_methods_with_another_backend() {
    let a = UnitQuaternion::<f64>::from_axis_angle([0.1, 0.9, -0.3], 2.5);
    let b = UnitQuaternion::<f64>::from_axis_angle([-0.7, 0.2, 0.4], -1.9);
    assert_eq!(a.with_math::<Libm>().slerp(&b, 0.3), a.slerp(&b, 0.3));
    assert_eq!(a.with_math::<Libm>().nlerp(&b, 0.3), a.nlerp(&b, 0.3));
    assert_eq!(a.with_math::<Libm>().to_axis_angle(), a.to_axis_angle());
    assert_eq!(
        a.with_math::<Libm>().to_rotation_vector_rad(),
        a.to_rotation_vector_rad()
    );
    let a32 = UnitQuaternion::<f32>::from_axis_angle([0.1, 0.9, -0.3], 2.5);
    let b32 = UnitQuaternion::<f32>::from_axis_angle([-0.7, 0.2, 0.4], -1.9);
    assert_eq!(
        a32.with_math::<Fast>().slerp(&b32, 0.3),
        a32.slerp(&b32, 0.3)
    );
    let (fast, libm) = (
        a32.slerp(&b32, 0.3),
        a32.with_math::<Libm>().slerp(&b32, 0.3),
    );
    assert!(fast.angle_to(&libm) < 2e-6);
}
