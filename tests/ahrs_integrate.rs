//! Gyro integration: closed-form rotations, measured convergence orders, norm drift, coning.

use attitude::ahrs::integrate::{self, ConingIntegrator};
use attitude::Quaternion;
use attitude::UnitQuaternion;

/// A rotation about a fixed unit axis by angle(t), with its rate.
struct Joint {
    axis: [f64; 3],
    angle: fn(f64) -> f64,
    rate: fn(f64) -> f64,
}

/// q(t) = q_1(t) ⊗ q_2(t) ⊗ … and its body rate ω_b = Σ_i C(q_{i+1}⊗…)ᵀ·θ̇_i·a_i.
fn truth(chain: &[Joint], t: f64) -> (Quaternion<f64>, [f64; 3]) {
    let mut q = Quaternion::IDENTITY;
    for j in chain {
        q = q * UnitQuaternion::from_axis_angle(j.axis, (j.angle)(t)).into_inner();
    }
    let mut w = [0.0; 3];
    for (i, j) in chain.iter().enumerate() {
        let mut tail = Quaternion::IDENTITY;
        for k in &chain[i + 1..] {
            tail = tail * UnitQuaternion::from_axis_angle(k.axis, (k.angle)(t)).into_inner();
        }
        let r = (j.rate)(t);
        let v = tail.rotate_nav_to_body([j.axis[0] * r, j.axis[1] * r, j.axis[2] * r]);
        for a in 0..3 {
            w[a] += v[a];
        }
    }
    (q, w)
}

fn rate_at(chain: &[Joint], t: f64) -> [f64; 3] {
    truth(chain, t).1
}

/// ∫ω dt over [t0, t1] by 5-point Gauss–Legendre (exact to degree 9: far below the errors
/// measured here).
fn delta_theta(chain: &[Joint], t0: f64, t1: f64) -> [f64; 3] {
    const X: [f64; 5] = [
        0.0,
        -0.538_469_310_105_683,
        0.538_469_310_105_683,
        -0.906_179_845_938_664,
        0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
        0.236_926_885_056_189,
    ];
    let (m, h) = ((t0 + t1) / 2.0, (t1 - t0) / 2.0);
    let mut s = [0.0; 3];
    for (x, w) in X.iter().zip(W) {
        let r = rate_at(chain, m + h * x);
        for a in 0..3 {
            s[a] += w * h * r[a];
        }
    }
    s
}

/// A tumbling motion: heading sweeping non-uniformly while the body nods about x and rolls
/// about y, so the rate axis moves all the time.
fn tumble() -> Vec<Joint> {
    vec![
        Joint {
            axis: [0.0, 0.0, 1.0],
            angle: |t| 0.7 * t + 0.3 * (2.0 * t).sin(),
            rate: |t| 0.7 + 0.6 * (2.0 * t).cos(),
        },
        Joint {
            axis: [1.0, 0.0, 0.0],
            angle: |t| 0.5 * (1.3 * t).sin(),
            rate: |t| 0.65 * (1.3 * t).cos(),
        },
        Joint {
            axis: [0.0, 1.0, 0.0],
            angle: |t| 0.4 * (0.9 * t + 0.2).cos(),
            rate: |t| -0.36 * (0.9 * t + 0.2).sin(),
        },
    ]
}

#[derive(Clone, Copy, Debug)]
enum Method {
    FirstOrder,
    Rk2,
    Rk4,
    ExponentialMid,
    DeltaAngle,
    Coning,
    TwoSample,
}

/// The attitude error (rad) after integrating `chain` over [0, T] with `n` steps.
fn final_error(chain: &[Joint], method: Method, n: usize, t_end: f64) -> f64 {
    let h = t_end / n as f64;
    let mut q = truth(chain, 0.0).0;
    let mut coning: ConingIntegrator<f64> = ConingIntegrator::new();
    let mut k = 0;
    while k < n {
        let t = k as f64 * h;
        q = match method {
            Method::FirstOrder => integrate::first_order(&q, rate_at(chain, t), h),
            Method::Rk2 => integrate::rk2(&q, rate_at(chain, t), rate_at(chain, t + h), h),
            Method::Rk4 => integrate::rk4(
                &q,
                rate_at(chain, t),
                rate_at(chain, t + h / 2.0),
                rate_at(chain, t + h),
                h,
            ),
            Method::ExponentialMid => integrate::exponential(&q, rate_at(chain, t + h / 2.0), h),
            Method::DeltaAngle => integrate::delta_angle(&q, delta_theta(chain, t, t + h)),
            Method::Coning => coning.step(&q, delta_theta(chain, t, t + h)),
            Method::TwoSample => {
                let phi = integrate::two_sample_rotation_vector(
                    delta_theta(chain, t, t + h),
                    delta_theta(chain, t + h, t + 2.0 * h),
                );
                k += 1;
                integrate::delta_angle(&q, phi)
            }
        }
        .unwrap()
        .into_inner();
        k += 1;
    }
    q.angle_to(&truth(chain, t_end).0)
}

#[test]
fn constant_rate_matches_the_closed_form_rotation() {
    // 1 rad/s about a skew axis for 2 s in 2000 steps: exact answer exp(ω·t/2).
    let axis = [0.48, -0.6, 0.64];
    let w = 1.0f64;
    let rate = [axis[0] * w, axis[1] * w, axis[2] * w];
    let (n, h) = (2000, 0.001);
    let exact = UnitQuaternion::from_axis_angle(axis, w * n as f64 * h);
    let mut q = [UnitQuaternion::<f64>::IDENTITY; 5];
    for _ in 0..n {
        q[0] = integrate::first_order(&q[0], rate, h).unwrap();
        q[1] = integrate::rk2(&q[1], rate, rate, h).unwrap();
        q[2] = integrate::rk4(&q[2], rate, rate, rate, h).unwrap();
        q[3] = integrate::exponential(&q[3], rate, h).unwrap();
        q[4] = integrate::delta_angle(&q[4], [rate[0] * h, rate[1] * h, rate[2] * h]).unwrap();
    }
    let err: Vec<f64> = q.iter().map(|q| q.angle_to(&exact)).collect();
    // First order: per step |ω|h − 2·atan(|ω|h/2) ≈ (|ω|h)³/12, times n steps.
    let predicted_first = n as f64 * (w * h).powi(3) / 12.0;
    assert!(
        (err[0] / predicted_first - 1.0).abs() < 0.01,
        "first order {} vs {predicted_first}",
        err[0]
    );
    assert!(err[1] < 2.0 * predicted_first, "rk2 {}", err[1]);
    assert!(err[2] < 1e-12, "rk4 {}", err[2]);
    assert!(err[3] < 1e-12, "exponential {}", err[3]);
    assert!(err[4] < 1e-12, "delta angle {}", err[4]);

    // Same in f32, one step of a large angle: the exponential map is exact to rounding.
    let q = integrate::exponential(&Quaternion::<f32>::IDENTITY, [0.0, 3.0, 0.0], 0.5).unwrap();
    let exact = UnitQuaternion::<f32>::from_axis_angle([0.0, 1.0, 0.0], 1.5);
    assert!(q.angle_to(&exact) < 1e-6);
}

fn ratio(method: Method, n: usize) -> f64 {
    let chain = tumble();
    final_error(&chain, method, n, 2.0) / final_error(&chain, method, 2 * n, 2.0)
}

fn assert_order(method: Method, n: usize, order: i32) {
    let r = ratio(method, n);
    let expected = 2f64.powi(order);
    println!("{method:?}: error ratio for dt → dt/2 = {r:.3} (2^{order} = {expected})");
    assert!(
        r > expected * 0.8 && r < expected * 1.25,
        "{method:?}: ratio {r} not within 20 % of 2^{order}"
    );
}

#[test]
fn halving_dt_shrinks_the_error_by_the_stated_order() {
    assert_order(Method::FirstOrder, 200, 1);
    assert_order(Method::Rk2, 200, 2);
    assert_order(Method::Rk4, 50, 4);
    assert_order(Method::ExponentialMid, 200, 2);
    assert_order(Method::DeltaAngle, 200, 2);
}

#[test]
fn coning_corrections_raise_the_order_for_delta_angles() {
    // Previous-sample correction: third order; two-sample (over sample pairs): fourth order.
    assert_order(Method::Coning, 100, 3);
    assert_order(Method::TwoSample, 100, 4);
}

#[test]
fn norm_stays_one_over_a_million_steps_f32() {
    let rate = [0.3f32, -1.1, 0.7];
    let h = 0.001f32;
    let mut q = [UnitQuaternion::<f32>::IDENTITY; 4];
    let mut raw = Quaternion::<f32>::IDENTITY;
    let dq =
        UnitQuaternion::from_rotation_vector_rad([rate[0] * h, rate[1] * h, rate[2] * h]).unwrap();
    let mut worst = [0.0f32; 4];
    for _ in 0..1_000_000 {
        q[0] = integrate::first_order(&q[0], rate, h).unwrap();
        q[1] = integrate::rk2(&q[1], rate, rate, h).unwrap();
        q[2] = integrate::rk4(&q[2], rate, rate, rate, h).unwrap();
        q[3] = integrate::exponential(&q[3], rate, h).unwrap();
        raw = raw * dq.into_inner();
        for (w, q) in worst.iter_mut().zip(q.iter()) {
            *w = w.max((q.norm() - 1.0).abs());
        }
    }
    println!(
        "worst | |q| - 1 | over 1e6 f32 steps: {worst:?}; without renormalizing: {}",
        (raw.norm() - 1.0).abs()
    );
    for w in worst {
        // Every method renormalizes: the norm is 1 to a few ulps at every step, no drift.
        assert!(w <= 4.0 * f32::EPSILON, "{w}");
    }
}

/// Classic coning: the body z axis cones at half-angle α about the reference z axis at Ω rad/s,
/// q(t) = Rz(Ωt) ⊗ Rx(α) ⊗ Rz(−Ωt); its rate has no fixed axis but the attitude stays bounded.
#[test]
fn coning_compensation_reduces_the_error_under_coning_motion() {
    let chain = vec![
        Joint {
            axis: [0.0, 0.0, 1.0],
            angle: |t| 2.0 * core::f64::consts::PI * 20.0 * t,
            rate: |_| 2.0 * core::f64::consts::PI * 20.0,
        },
        Joint {
            axis: [1.0, 0.0, 0.0],
            angle: |_| 0.1,
            rate: |_| 0.0,
        },
        Joint {
            axis: [0.0, 0.0, 1.0],
            angle: |t| -2.0 * core::f64::consts::PI * 20.0 * t,
            rate: |_| -2.0 * core::f64::consts::PI * 20.0,
        },
    ];
    // 10 s at 1 kHz of Δθ samples.
    let plain = final_error(&chain, Method::DeltaAngle, 10_000, 10.0);
    let coning = final_error(&chain, Method::Coning, 10_000, 10.0);
    let two = final_error(&chain, Method::TwoSample, 10_000, 10.0);
    println!(
        "coning 20 Hz, 5.7°, 1 kHz, 10 s: uncompensated {:.3e} rad, previous-sample {:.3e}, two-sample {:.3e}",
        plain, coning, two
    );
    assert!(
        plain > 1e-3,
        "the uncompensated drift should be visible: {plain}"
    );
    assert!(coning < plain / 50.0, "{coning} vs {plain}");
    assert!(two < plain / 50.0, "{two} vs {plain}");
}

#[test]
fn bad_inputs_are_errors_not_nan() {
    let q = Quaternion::<f32>::IDENTITY;
    assert!(integrate::first_order(&q, [f32::NAN, 0.0, 0.0], 0.01).is_err());
    assert!(integrate::rk2(&q, [0.0; 3], [f32::INFINITY, 0.0, 0.0], 0.01).is_err());
    assert!(integrate::rk4(&q, [0.0; 3], [0.0; 3], [0.0; 3], f32::NAN).is_err());
    assert!(integrate::exponential(&q, [1e30, 1e30, 0.0], 1.0).is_err());
    assert!(integrate::delta_angle(&q, [0.0, f32::NAN, 0.0]).is_err());
    let mut c: ConingIntegrator<f32> = ConingIntegrator::new();
    assert!(c.step(&q, [f32::NAN; 3]).is_err());
    // A zero rate or angle is the identity step, exactly.
    assert_eq!(
        integrate::exponential(&q, [0.0; 3], 0.01)
            .unwrap()
            .into_inner(),
        q
    );
    assert_eq!(
        UnitQuaternion::from_rotation_vector_rad([0.0f64; 3]).unwrap(),
        UnitQuaternion::IDENTITY
    );
    // A subnormal angle stays accurate (series branch).
    let tiny = UnitQuaternion::from_rotation_vector_rad([1e-40f32, 0.0, 0.0]).unwrap();
    assert_eq!(tiny.q0, 1.0);
    assert!(tiny.q1 > 0.0);
}

#[test]
fn rotation_vector_series_and_sin_cos_branches_agree_to_rounding() {
    // Sweep the angle across both branch limits (0.5 rad in f32, 0.017 rad in f64) on a skew
    // axis; compare with the direct formula in f64.
    let axis = [0.36, 0.48, -0.8];
    let mut worst32 = 0.0f64;
    let mut worst64 = 0.0f64;
    let mut theta = 1e-7f64;
    while theta < 3.0 {
        let phi = axis.map(|a| a * theta);
        let (s, c) = (theta / 2.0).sin_cos();
        let exact = [
            c,
            phi[0] * s / theta,
            phi[1] * s / theta,
            phi[2] * s / theta,
        ];
        let q64 = UnitQuaternion::from_rotation_vector_rad(phi)
            .unwrap()
            .to_array();
        let q32 = UnitQuaternion::from_rotation_vector_rad(phi.map(|x| x as f32))
            .unwrap()
            .to_array();
        for k in 0..4 {
            worst64 = worst64.max((q64[k] - exact[k]).abs());
            worst32 = worst32.max((q32[k] as f64 - exact[k]).abs());
        }
        theta *= 1.01;
    }
    println!("rotation vector to quaternion, worst component error: f32 {worst32:.2e}, f64 {worst64:.2e}");
    assert!(worst32 < 3.0 * f32::EPSILON as f64, "{worst32}");
    assert!(worst64 < 3.0 * f64::EPSILON, "{worst64}");
}
