//! The unit invariant of `UnitQuaternion` (||q| − 1| ≤ `NORM_TOLERANCE`) for every constructor
//! that returns one, every backend it takes, `f32` and `f64`: over the whole sphere of
//! directions and densely within 1e-6 rad … 5° of ±z, where the shortest arc to "up" is
//! ill-conditioned.

mod common;

use attitude::ahrs::integrate::{self, ConingIntegrator};
use attitude::ahrs::{
    AttitudeFilter, DecoupledFilter, DecoupledParams, Madgwick, MadgwickConfig, Mahony,
    MahonyConfig,
};
use attitude::{
    AnoEuler, Dcm, Fast, Libm, Math, Micromath, Quaternion, Real, TextbookEuler, UnitQuaternion,
    WithMath, ZyxEuler,
};
use common::SplitMix;

const TOL: f64 = UnitQuaternion::<f32>::NORM_TOLERANCE;
const FIVE_DEG_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// ||q| − 1| in f64 from the components.
fn unit_error<F: Real>(q: &Quaternion<F>) -> f64 {
    let n2: f64 = q.to_array().iter().map(|c| c.to_f64() * c.to_f64()).sum();
    (n2.sqrt() - 1.0).abs()
}

/// `n` log-spaced values from `lo` to `hi`.
fn log_space(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// Unit directions: a Fibonacci sphere, the six axes, and tilts of 1e-6 rad … 5° from +z and
/// from −z at 24 azimuths each.
fn directions() -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    let n = 1500;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    for i in 0..n {
        let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
        let r = (1.0 - z * z).sqrt();
        let a = golden * i as f64;
        out.push([r * a.cos(), r * a.sin(), z]);
    }
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut v = [0.0; 3];
            v[axis] = sign;
            out.push(v);
        }
    }
    out.extend(near_poles(24));
    out
}

/// Directions within 1e-6 rad … 5° of +z and of −z.
fn near_poles(azimuths: usize) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for pole in [1.0, -1.0] {
        for tilt in log_space(1e-6, FIVE_DEG_RAD, 60) {
            for k in 0..azimuths {
                let a = std::f64::consts::TAU * (k as f64 + 0.37) / azimuths as f64;
                out.push([
                    tilt.sin() * a.cos(),
                    tilt.sin() * a.sin(),
                    pole * tilt.cos(),
                ]);
            }
        }
    }
    out
}

fn to_f<F: Real>(v: [f64; 3], scale: f64) -> [F; 3] {
    v.map(|c| F::from_f64(c * scale))
}

/// A random unit quaternion (f64 normalization, then rounded to F).
fn random_unit<F: Real>(rng: &mut SplitMix) -> UnitQuaternion<F> {
    let q = Quaternion::<f64>::from_array([0; 4].map(|_: i32| rng.next_f64()));
    let u = q.with_math::<Libm>().normalize_or_identity();
    Quaternion::from_array(u.to_array().map(F::from_f64)).normalize_or_identity()
}

/// The worst ||q| − 1| per constructor, for one scalar type and backend.
struct Worst(Vec<(&'static str, f64)>);

impl Worst {
    fn see<F: Real>(&mut self, name: &'static str, q: &UnitQuaternion<F>) {
        let e = unit_error(q);
        assert!(!e.is_nan(), "{name}: NaN component in {q:?}");
        match self.0.iter_mut().find(|(n, _)| *n == name) {
            Some((_, w)) => *w = w.max(e),
            None => self.0.push((name, e)),
        }
    }

    fn check(&self, label: &str) {
        let worst = self
            .0
            .iter()
            .cloned()
            .fold(("", 0.0), |a, b| if b.1 > a.1 { b } else { a });
        println!("{label}: worst ||q| - 1| {:.2e} ({})", worst.1, worst.0);
        let bad: Vec<_> = self.0.iter().filter(|(_, w)| *w > TOL).collect();
        assert!(bad.is_empty(), "{label}: ||q| - 1| above {TOL}: {bad:?}");
    }
}

fn sweep<F: Real, M: Math<F>>(label: &str) {
    let mut w = Worst(Vec::new());
    let mut rng = SplitMix(0x5eed);
    let dirs = directions();

    // The normalize family, over every scale.
    for &scale in &[1e-30, 1e-6, 1.0, 1e6, 1e30] {
        for _ in 0..2000 {
            let q =
                Quaternion::from_array([0; 4].map(|_: i32| F::from_f64(rng.next_f64() * scale)));
            let view = || q.with_math::<M>();
            if let Ok(u) = view().try_normalize() {
                w.see("try_normalize", &u);
            }
            w.see("normalize_or_identity", &view().normalize_or_identity());
            w.see(
                "normalize_or",
                &view().normalize_or(UnitQuaternion::IDENTITY),
            );
            if let Ok(u) = UnitQuaternion::try_from(q) {
                w.see("TryFrom<Quaternion>", &u);
            }
        }
    }

    let angles = log_space(1e-10, 10.0, 40);
    for (i, d) in dirs.iter().enumerate() {
        let axis = to_f::<F>(*d, 1.0 + (i % 7) as f64);
        for &a in angles.iter().step_by(3) {
            let u = WithMath::<UnitQuaternion<F>, M>::from_axis_angle(axis, F::from_f64(a));
            w.see("from_axis_angle", &u);
        }
        for &a in angles.iter().step_by(3) {
            let phi = to_f::<F>(*d, a);
            if let Ok(u) = WithMath::<UnitQuaternion<F>, M>::from_rotation_vector_rad(phi) {
                w.see("from_rotation_vector_rad", &u);
            }
        }
        // The arc to ±z, to an axis, to the opposite direction and to nearly opposite ones.
        let from = to_f::<F>(*d, 9.81);
        let mut targets = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]];
        targets.push([-d[0], -d[1], -d[2]]);
        for tilt in [1e-6, 1e-4, 1e-2] {
            let t = [
                -d[0] + tilt * d[1],
                -d[1] - tilt * d[2],
                -d[2] + tilt * d[0],
            ];
            targets.push(t);
        }
        for t in targets {
            if let Ok(u) =
                WithMath::<UnitQuaternion<F>, M>::from_rotation_arc(from, to_f::<F>(t, 3.0))
            {
                w.see("from_rotation_arc", &u);
            }
        }
        // A tilt-only start (the arc to up) and one with a field.
        let up = to_f::<F>(*d, 9.81);
        if let Ok(u) = WithMath::<UnitQuaternion<F>, M>::initial_attitude(up, None) {
            w.see("initial_attitude without magnetometer", &u);
        }
        let mag = to_f::<F>([20.0, 5.0, -40.0], 1.0);
        if let Ok(u) = WithMath::<UnitQuaternion<F>, M>::initial_attitude(up, Some(mag)) {
            w.see("initial_attitude with magnetometer", &u);
        }
        let mut mahony = Mahony::<F, M>::new(MahonyConfig::default()).unwrap();
        if mahony.initialize(up, None).is_ok() {
            w.see("Mahony::initialize", &mahony.quaternion());
        }
        let mut madgwick = Madgwick::<F, M>::new(MadgwickConfig::default()).unwrap();
        if madgwick.initialize(up, None).is_ok() {
            w.see("Madgwick::initialize", &madgwick.quaternion());
        }
    }

    // Attitudes with a field: the heading path goes through Dcm::try_to_quaternion.
    for _ in 0..3000 {
        let q = random_unit::<F>(&mut rng);
        let g = F::from_f64(9.81);
        let acc = q.rotate_nav_to_body([F::ZERO, F::ZERO, g]);
        let mag = q.rotate_nav_to_body(to_f::<F>([0.0, 20.0, -40.0], 1.0));
        if let Ok(u) = WithMath::<UnitQuaternion<F>, M>::initial_attitude(acc, Some(mag)) {
            w.see("initial_attitude with magnetometer", &u);
        }
        let c = q.to_dcm();
        if let Ok(u) = c.with_math::<M>().try_to_quaternion() {
            w.see("Dcm::try_to_quaternion", &u);
        }
        // Within the rotation tolerance but not orthonormal.
        let mut rows = c.rows;
        for row in rows.iter_mut() {
            for x in row.iter_mut() {
                *x += F::from_f64(rng.next_f64() * 1e-4);
            }
        }
        if let Ok(u) = Dcm::from_rows(rows).with_math::<M>().try_to_quaternion() {
            w.see("Dcm::try_to_quaternion", &u);
        }
        w.see("Dcm::to_quaternion", &c.with_math::<M>().to_quaternion());
    }

    // The Euler constructors, pitch dense near ±90°.
    let mut pitches: Vec<f64> = (-18..=18).map(|k| k as f64 * 5.0).collect();
    for e in log_space(1e-7, 1e-1, 12) {
        pitches.extend([90.0 - e.to_degrees(), -90.0 + e.to_degrees()]);
    }
    for &p in &pitches {
        for k in 0..24 {
            let (a, b) = (
                F::from_f64((k as f64 * 15.0 - 170.0).to_radians()),
                F::from_f64((k as f64 * 37.0 % 360.0 - 180.0).to_radians()),
            );
            let p = F::from_f64(p.to_radians());
            let t = TextbookEuler {
                heading_rad: a,
                pitch_rad: p,
                roll_rad: b,
            };
            w.see(
                "TextbookEuler::to_quaternion",
                &t.with_math::<M>().to_quaternion(),
            );
            let z = ZyxEuler {
                roll_rad: b,
                pitch_rad: p,
                yaw_rad: a,
            };
            w.see(
                "ZyxEuler::to_quaternion",
                &z.with_math::<M>().to_quaternion(),
            );
            let n = AnoEuler {
                roll_rad: b,
                pitch_rad: p,
                yaw_rad: a,
            };
            w.see(
                "AnoEuler::to_quaternion",
                &n.with_math::<M>().to_quaternion(),
            );
        }
    }

    // Products (a long chain), inverse, negation, canonical, slerp and nlerp.
    let mut chain = UnitQuaternion::<F>::IDENTITY;
    for _ in 0..3000 {
        let a = random_unit::<F>(&mut rng);
        let b = random_unit::<F>(&mut rng);
        chain *= a;
        w.see("product chain", &chain);
        w.see("product", &(a * b));
        w.see("inverse", &a.inverse());
        w.see("neg", &-a);
        w.see("canonical", &a.canonical());
        for t in [-3.0, -0.5, 0.0, 0.25, 0.5, 1.0, 1.7, 100.0] {
            let t = F::from_f64(t);
            w.see("slerp", &a.with_math::<M>().slerp(&b, t));
            w.see("nlerp", &a.with_math::<M>().nlerp(&b, t));
        }
    }

    // The integrators, from small to large steps.
    let mut coning = ConingIntegrator::<F, M>::new();
    for _ in 0..3000 {
        let q = random_unit::<F>(&mut rng).into_inner();
        let s = F::from_f64(10f64.powf(rng.next_f64() * 4.0));
        let g = |rng: &mut SplitMix| [0; 3].map(|_: i32| F::from_f64(rng.next_f64()) * s);
        let (w0, w1, w2) = (g(&mut rng), g(&mut rng), g(&mut rng));
        let dt = F::from_f64(0.0035);
        let view = || q.with_math::<M>();
        for (name, r) in [
            ("integrate::first_order", view().first_order(w0, dt)),
            ("integrate::rk2", view().rk2(w0, w1, dt)),
            ("integrate::rk4", view().rk4(w0, w1, w2, dt)),
            ("integrate::exponential", view().exponential(w0, dt)),
            ("integrate::delta_angle", view().delta_angle(w1)),
            ("ConingIntegrator::step", coning.step(&q, w2)),
        ] {
            if let Ok(u) = r {
                w.see(name, &u);
            }
        }
        let pair = integrate::two_sample_rotation_vector(w0, w1);
        if let Ok(u) = view().delta_angle(pair) {
            w.see("two_sample_rotation_vector + delta_angle", &u);
        }
    }

    // The recommended filter's inclination correction (the arc to up) near upside down.
    for d in near_poles(4) {
        let mut f = DecoupledFilter::<F, M>::new(DecoupledParams::default()).unwrap();
        let acc = to_f::<F>(d, 9.81);
        if f.initialize(acc, None).is_ok() {
            w.see("DecoupledFilter::initialize", &f.quaternion());
        }
        for _ in 0..20 {
            let _ = f.update([F::ZERO; 3], acc, None, F::from_f64(0.0035));
            w.see("DecoupledFilter::update", &f.quaternion());
        }
    }

    w.check(label);
}

#[test]
fn every_constructor_is_unit_f32_fast() {
    sweep::<f32, Fast>("f32 Fast");
}

#[test]
fn every_constructor_is_unit_f32_libm() {
    sweep::<f32, Libm>("f32 Libm");
}

#[test]
fn every_constructor_is_unit_f32_micromath() {
    sweep::<f32, Micromath>("f32 Micromath");
}

#[test]
fn every_constructor_is_unit_f64_libm() {
    sweep::<f64, Libm>("f64 Libm");
}

#[test]
fn every_constructor_is_unit_f64_fast() {
    sweep::<f64, Fast>("f64 Fast");
}

#[test]
fn every_constructor_is_unit_f64_micromath() {
    sweep::<f64, Micromath>("f64 Micromath");
}

/// The adversarial probe's sample: 0.0256° from upside down, norm 0.7444 before the fix.
#[test]
fn the_issue_sample_starts_unit_and_reads_no_linear_acceleration_at_rest() {
    let acc = [0.003_969_991_6f32, 0.001_820_172_8, -9.809_999];
    let q = attitude::ahrs::initial_attitude::<f32>(acc, None).unwrap();
    assert!(unit_error(&q) <= TOL, "{q:?}: |q| = {}", q.norm());
    assert!(q.to_dcm().try_to_quaternion().is_ok());
    let mut m = Mahony::<f32>::new(MahonyConfig::default()).unwrap();
    m.initialize(acc, None).unwrap();
    // At rest only the sample's excess over the gate's gravity is left (−8.74 m/s² before).
    let lin = m.linear_accel_enu_m_s2(acc).unwrap();
    let excess = (acc.iter().map(|c| c * c).sum::<f32>()).sqrt() - m.sample_gate().gravity;
    assert!(lin[0].abs() < 1e-5 && lin[1].abs() < 1e-5, "{lin:?}");
    assert!((lin[2] - excess).abs() < 1e-5, "{lin:?} against {excess}");
    let up = q.rotate_body_to_nav(acc);
    assert!(up[0].abs() < 1e-4 && up[1].abs() < 1e-4, "{up:?}");
}

/// The promise, checked within 5° of upside down (dense near the pole, every
/// length the accelerometer may read), f32 default backend.
#[test]
fn initial_attitude_near_upside_down_is_unit_and_points_up() {
    let mut worst = 0.0f64;
    for d in near_poles(72).into_iter().filter(|d| d[2] < 0.0) {
        for g in [1.0, 9.81, 9.81 * 1.7, 1e-3] {
            let acc = to_f::<f32>(d, g);
            let q = attitude::ahrs::initial_attitude::<f32>(acc, None).unwrap();
            worst = worst.max(unit_error(&q));
            // The arc keeps no vertical part and takes the measured up onto ENU up.
            assert_eq!(q.q3, 0.0);
            let up = q.rotate_body_to_nav(to_f::<f32>(d, 1.0));
            assert!((up[2] - 1.0).abs() < 1e-6, "{d:?}: {up:?}");
        }
    }
    println!(
        "initial_attitude, f32 default, within 5° of upside down: worst ||q| - 1| {worst:.2e}"
    );
    assert!(worst <= TOL, "worst ||q| - 1| {worst}");
}
