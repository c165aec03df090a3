//! The log map and `angle_to` for small rotations, with every backend: relative
//! accuracy from 1e-10 to 1e-2 rad, against the exact angle of the quaternion tested.

use attitude::{Fast, Libm, Math, Micromath, Quaternion, Real, UnitQuaternion};

/// The largest relative error of the rotation-vector length, of `to_axis_angle`'s angle and of
/// `angle_to` against the identity (both ways, unit and plain quaternion), over 1e-10 … 1e-2
/// rad (log-spaced) about several axes; and whether every rotation vector kept its axis.
fn worst_relative<F: Real, M: Math<F>>() -> f64 {
    let axes: [[f64; 3]; 5] = [
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        [1.0, 2.0, 3.0],
        [-0.3, 0.9, 0.1],
        [0.577, -0.577, 0.577],
    ];
    let n = 600;
    let mut worst = 0.0f64;
    for axis in axes {
        let len = axis.iter().map(|c| c * c).sum::<f64>().sqrt();
        let u = axis.map(|c| c / len);
        for i in 0..n {
            let theta = 1e-10 * (1e8f64).powf(i as f64 / (n - 1) as f64);
            let (s, c) = (theta / 2.0).sin_cos();
            let q = Quaternion::new(
                F::from_f64(c),
                F::from_f64(u[0] * s),
                F::from_f64(u[1] * s),
                F::from_f64(u[2] * s),
            );
            // The exact angle of the rounded quaternion (q0 rounds to 1 in f32 below ~5e-4 rad).
            let v: f64 = [q.q1, q.q2, q.q3]
                .iter()
                .map(|c| c.to_f64() * c.to_f64())
                .sum::<f64>()
                .sqrt();
            let exact = 2.0 * v.atan2(q.q0.to_f64());
            let unit = UnitQuaternion::new_unchecked(q);
            let rel = |got: F| (got.to_f64() - exact).abs() / exact;
            let phi = unit.with_math::<M>().to_rotation_vector_rad();
            let phi_len = phi
                .iter()
                .map(|c| c.to_f64() * c.to_f64())
                .sum::<f64>()
                .sqrt();
            worst = worst.max((phi_len - exact).abs() / exact);
            // (A zero φ fails the length check above.)
            for k in (0..3).filter(|_| phi_len > 0.0) {
                // The axis: each component of φ/|φ| against the exact axis of q.
                let axis_err =
                    (phi[k].to_f64() / phi_len - [q.q1, q.q2, q.q3][k].to_f64() / v).abs();
                assert!(axis_err < 1e-5, "axis off by {axis_err} at {theta} rad");
            }
            let (_, angle) = unit.with_math::<M>().to_axis_angle();
            let id = UnitQuaternion::<F>::IDENTITY;
            for got in [
                angle,
                unit.with_math::<M>().angle_to(&id),
                id.with_math::<M>().angle_to(&unit),
                q.with_math::<M>().angle_to(&Quaternion::IDENTITY),
            ] {
                worst = worst.max(rel(got));
            }
        }
    }
    worst
}

#[test]
fn small_angles_are_relatively_accurate_with_every_backend() {
    let results = [
        ("f32 Fast", worst_relative::<f32, Fast>()),
        ("f32 Libm", worst_relative::<f32, Libm>()),
        ("f32 Micromath", worst_relative::<f32, Micromath>()),
        ("f64 Fast", worst_relative::<f64, Fast>()),
        ("f64 Libm", worst_relative::<f64, Libm>()),
        ("f64 Micromath", worst_relative::<f64, Micromath>()),
    ];
    for (name, worst) in results {
        println!("{name}: worst relative error 1e-10 … 1e-2 rad {worst:.2e}");
    }
    for (name, worst) in results {
        assert!(worst <= 1e-5, "{name}: relative error {worst:.3e}");
    }
}

/// The defaults the issue measured: 1e-10 rad came back as 0, 1e-5 rad 0.14 % off (f32).
#[test]
fn the_default_backend_keeps_1e_10_rad() {
    for theta in [1e-10f32, 1e-5] {
        let q = UnitQuaternion::<f32>::from_axis_angle([0.0, 1.0, 0.0], theta);
        let phi = q.to_rotation_vector_rad();
        assert!((phi[1] / theta - 1.0).abs() < 1e-5, "{theta}: {phi:?}");
        let a = q.angle_to(&UnitQuaternion::IDENTITY);
        assert!((a / theta - 1.0).abs() < 1e-5, "{theta}: {a}");
    }
}
