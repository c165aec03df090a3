//! `DecoupledFilter::state` / `set_state`: a filter saved and restored into a fresh one
//! continues bit for bit like the one that never stopped; bad states are refused and leave
//! the filter as it was; the bias and magnetic reference setters.

mod common;

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, DecoupledState, MagStatus};
use attitude::{AttitudeError, Quaternion, Real, UnitQuaternion};
use common::SplitMix;

const DT: f64 = 0.01;

/// A sample of a sensor turning about a tilted axis with noise and a gyro bias, a magnet
/// attached between 20 s and 40 s and magnetometer garbage between 50 s and 52 s: every
/// part of the state gets used.
fn sample(i: usize, rng: &mut SplitMix) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let t = i as f64 * DT;
    let w = [0.3 * (0.5 * t).sin(), -0.2, 0.5];
    let angle = t * 0.5;
    let truth = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], angle).into_inner()
        * UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.2 * (0.3 * t).sin()).into_inner();
    let noise = |rng: &mut SplitMix, s: f64| [0; 3].map(|_| s * rng.next_f64());
    let n = noise(rng, 0.003);
    let gyro = [w[0] + 0.01 + n[0], w[1] - 0.005 + n[1], w[2] + 0.002 + n[2]];
    let a = truth.rotate_nav_to_body([0.0, 0.0, 9.81]);
    let na = noise(rng, 0.05);
    let acc = [a[0] + na[0], a[1] + na[1], a[2] + na[2]];
    let mut m = truth.rotate_nav_to_body([0.0, 20.0, -40.0]);
    if (20.0..40.0).contains(&t) {
        m[0] += 30.0;
    }
    if (50.0..52.0).contains(&t) {
        m = [1e3 * rng.next_f64(), 1e6 * rng.next_f64(), rng.next_f64()];
    }
    (gyro, acc, m)
}

fn cast<F: Real>(v: [f64; 3]) -> [F; 3] {
    v.map(F::from_f64)
}

fn bits<F: Real>(q: Quaternion<F>) -> [u64; 4] {
    [q.q0, q.q1, q.q2, q.q3].map(|c| c.to_f64().to_bits())
}

fn continues_bit_for_bit<F: Real>() {
    let params = DecoupledParams::<F>::default();
    // Saved at several moments: during the start, at rest detection, with the magnet, in the
    // garbage, long after.
    for save_at in [3usize, 150, 2500, 3500, 5050, 6000] {
        let mut rng = SplitMix(17);
        let mut a = DecoupledFilter::<F>::new(params).unwrap();
        let mut b = DecoupledFilter::<F>::new(params).unwrap();
        for i in 0..7000 {
            if i == save_at {
                let saved: DecoupledState<F> = a.state();
                if save_at == 150 {
                    // Before any confirmation: a provisional reference and its rotation time
                    // (held in the words of the confirmed reference and its undisturbed timer).
                    assert!(saved.mag_fields[1][3] == F::ZERO, "a confirmed reference");
                    assert!(saved.mag_fields[3][3] == F::ONE, "no provisional reference");
                    assert!(saved.timers_s[5][0] > F::ZERO, "no provisional time");
                }
                b.set_state(&saved).unwrap();
                assert_eq!(b.state(), saved, "save at {save_at}");
            }
            if i == 100 {
                // A heading set from outside: the start phase `Set` is part of the state.
                a.set_heading(F::from_f64(0.3)).unwrap();
                if i >= save_at {
                    b.set_heading(F::from_f64(0.3)).unwrap();
                }
            }
            let (g, acc, m) = sample(i, &mut rng);
            let ra = a.update(cast(g), cast(acc), Some(cast(m)), F::from_f64(DT));
            if i >= save_at {
                let rb = b.update(cast(g), cast(acc), Some(cast(m)), F::from_f64(DT));
                assert_eq!(ra, rb, "save at {save_at}, step {i}");
                assert_eq!(
                    bits(a.quaternion().into_inner()),
                    bits(b.quaternion().into_inner()),
                    "save at {save_at}, step {i}"
                );
            }
        }
        assert_eq!(a.state(), b.state(), "save at {save_at}");
        assert_eq!(a.gyro_bias_rad_s(), b.gyro_bias_rad_s());
    }
}

/// A steady turn at 30 °/s about a tilted axis with a gyro bias, gyro and truth consistent and
/// never a rest: the state of the bias learner in motion is in use when saved. The bias it
/// learned after the restore is compared bit for bit.
fn continues_bit_for_bit_while_learning_the_bias_in_motion<F: Real>() {
    const DT: f64 = 0.005;
    let n = (0.5f64 * 0.5 + 0.3 * 0.3 + 1.0).sqrt();
    let axis = [0.5 / n, -0.3 / n, 1.0 / n];
    let rate = 30f64.to_radians();
    let step = UnitQuaternion::from_axis_angle(axis, rate * DT).into_inner();
    let bias = [
        0.5f64.to_radians(),
        -0.4f64.to_radians(),
        0.3f64.to_radians(),
    ];
    let w = axis.map(|x| x * rate);
    let gyro = [w[0] + bias[0], w[1] + bias[1], w[2] + bias[2]];
    let params = DecoupledParams::<F>::default();
    let save_at = 6000; // 30 s in: the learner has taken 750 steps
    let mut a = DecoupledFilter::<F>::new(params).unwrap();
    let mut b = DecoupledFilter::<F>::new(params).unwrap();
    let mut truth = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.2).into_inner();
    let mut learned_before_save = [0.0f64; 3];
    for i in 0..9000 {
        if i == save_at {
            learned_before_save = a.gyro_bias_rad_s().map(|x| x.to_f64());
            b.set_state(&a.state()).unwrap();
        }
        truth = (truth * step).normalize_or_identity().into_inner();
        let acc = truth.rotate_nav_to_body([0.0, 0.0, 9.81]);
        let mag = truth.rotate_nav_to_body([0.0, 20.0, -40.0]);
        let ra = a.update(cast(gyro), cast(acc), Some(cast(mag)), F::from_f64(DT));
        if i >= save_at {
            let rb = b.update(cast(gyro), cast(acc), Some(cast(mag)), F::from_f64(DT));
            assert_eq!(ra, rb, "step {i}");
            assert_eq!(
                bits(a.quaternion().into_inner()),
                bits(b.quaternion().into_inner()),
                "step {i}"
            );
        }
    }
    assert!(!a.at_rest());
    // The learner was at work (else this test would check nothing of it).
    let moved = learned_before_save
        .iter()
        .zip(a.gyro_bias_rad_s())
        .any(|(x, y)| (x - y.to_f64()).abs() > 1e-5);
    assert!(moved, "the bias did not move after {save_at} steps");
    assert_eq!(
        a.gyro_bias_rad_s().map(|x| x.to_f64().to_bits()),
        b.gyro_bias_rad_s().map(|x| x.to_f64().to_bits())
    );
    assert_eq!(a.state(), b.state());
}

#[test]
fn a_filter_restored_while_learning_the_bias_in_motion_continues_bit_for_bit() {
    continues_bit_for_bit_while_learning_the_bias_in_motion::<f32>();
    continues_bit_for_bit_while_learning_the_bias_in_motion::<f64>();
}

#[test]
fn a_restored_filter_continues_bit_for_bit() {
    continues_bit_for_bit::<f32>();
    continues_bit_for_bit::<f64>();
}

/// A change that makes a saved state invalid.
type Spoil = fn(&mut DecoupledState<f32>);

#[test]
fn bad_states_are_refused_and_change_nothing() {
    let mut rng = SplitMix(3);
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    for i in 0..3000 {
        let (g, a, m) = sample(i, &mut rng);
        f.update(cast(g), cast(a), Some(cast(m)), DT as f32);
    }
    let good = f.state();
    let cases: [(Spoil, AttitudeError); 22] = [
        (|s| s.gyro_frame[1] = f32::NAN, AttitudeError::NonFinite),
        (
            |s| s.timers_s[3][1] = f32::INFINITY,
            AttitudeError::NonFinite,
        ),
        (|s| s.estimate = [0.0; 4], AttitudeError::Zero),
        (|s| s.heading_half = [0.9, 0.0], AttitudeError::Zero),
        (|s| s.format = 1.0, AttitudeError::OutOfRange), // the layout before the motion learner
        (|s| s.format = 2.0, AttitudeError::OutOfRange), // the layout before the accelerometer trust
        (|s| s.acc_trust[0] = f32::NAN, AttitudeError::NonFinite),
        (|s| s.acc_trust[9] = -1.0, AttitudeError::OutOfRange),
        (|s| s.acc_trust[10] = 2.0, AttitudeError::OutOfRange), // below tau_acc_s
        (|s| s.acc_trust[10] = 21.0, AttitudeError::OutOfRange), // above tau_acc_max_s
        (|s| s.motion_bias[5] = f32::NAN, AttitudeError::NonFinite),
        (|s| s.motion_bias[19] = 0.5, AttitudeError::OutOfRange),
        (|s| s.motion_bias[0] = -1.0, AttitudeError::OutOfRange),
        (|s| s.flags[0] = 0.5, AttitudeError::OutOfRange),
        (|s| s.samples[1] = -2.0, AttitudeError::OutOfRange),
        (|s| s.gyro_bias_rad_s[2] = 1.0, AttitudeError::OutOfRange),
        (|s| s.mag_offset[0] = 1e17, AttitudeError::OutOfRange),
        // The offset fit's turning time since its last step, in the carry's place.
        (|s| s.timers_s[6][1] = -0.01, AttitudeError::OutOfRange),
        (|s| s.mag_offset_fit[3] = -1.0, AttitudeError::OutOfRange),
        // A field's norm is positive (a provisional reference is held as its norm negated).
        (
            |s| s.mag_fields[3] = [0.0, 1.0, 1.0, 1.0],
            AttitudeError::OutOfRange,
        ),
        (
            |s| s.mag_fields[1] = [-50.0, 20.0, -40.0, 1.0],
            AttitudeError::OutOfRange,
        ),
        // The gate's disturbed flag contradicting its undisturbed timer.
        (|s| s.flags[3] = 1.0 - s.flags[3], AttitudeError::OutOfRange),
    ];
    for (i, (spoil, err)) in cases.into_iter().enumerate() {
        let mut bad = good;
        spoil(&mut bad);
        assert_eq!(f.set_state(&bad), Err(err), "case {i}");
        assert_eq!(f.state(), good, "case {i} changed the state");
    }
    assert_eq!(f.set_state(&good), Ok(()));
}

#[test]
fn the_bias_and_the_magnetic_reference_can_be_set() {
    let mut f = DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap();
    assert_eq!(f.mag_reference_enu(), None);
    let bias = [0.01, -0.02, 0.005];
    f.set_gyro_bias_rad_s(bias).unwrap();
    assert_eq!(f.gyro_bias_rad_s(), bias);
    // Clipped to bias_max_rad_s (2 °/s), as the learned one.
    f.set_gyro_bias_rad_s([1.0, 0.0, 0.0]).unwrap();
    let max = f.params().bias.bias_max_rad_s;
    assert_eq!(f.gyro_bias_rad_s(), [max, 0.0, 0.0]);
    assert_eq!(
        f.set_gyro_bias_rad_s([f64::NAN, 0.0, 0.0]),
        Err(AttitudeError::NonFinite)
    );
    assert_eq!(f.gyro_bias_rad_s(), [max, 0.0, 0.0]);

    f.set_mag_reference_enu([0.0, 20.0, -40.0]).unwrap();
    let r = f.mag_reference_enu().unwrap();
    assert!(
        (r[1] - 20.0).abs() < 1e-9 && (r[2] + 40.0).abs() < 1e-9,
        "{r:?}"
    );
    assert_eq!(
        f.set_mag_reference_enu([0.0, 0.0, -40.0]),
        Err(AttitudeError::Zero)
    );
    assert_eq!(
        f.set_mag_reference_enu([0.0, 2e4, -4e4]),
        Err(AttitudeError::OutOfRange)
    );
    // `initialize` clears what was learned, the reference with it.
    f.initialize([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]))
        .unwrap();
    assert_eq!(f.mag_reference_enu(), None);

    // A reference restored after the start judges the first fields at once: one 60 %
    // stronger is refused, where without it the start takes whatever it sees.
    let strong = [0.0, 32.0, -64.0];
    for with_reference in [true, false] {
        let mut g = DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap();
        g.initialize([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]))
            .unwrap();
        if with_reference {
            g.set_mag_reference_enu([0.0, 20.0, -40.0]).unwrap();
        }
        let r = g.update([0.0; 3], [0.0, 0.0, 9.81], Some(strong), DT);
        assert_eq!(
            r.mag == MagStatus::Disturbed,
            with_reference,
            "with reference {with_reference}: {r:?}"
        );
    }
}
