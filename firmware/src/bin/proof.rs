//! Link-time proof that no panic is reachable from the crate's public functions that firmware
//! calls: the panic handler calls a function that is declared but defined nowhere, so a release
//! build links only if the optimizer removed every path to a panic. `cargo build --release
//! --bin proof` succeeding is the proof; with `--features deliberate-panic` it must fail
//! (run.sh checks both, so the proof cannot pass vacuously).
//!
//! Inputs go through `black_box`, so nothing is constant-folded away, and every result is kept.
#![no_std]
#![no_main]

use attitude::ahrs::{
    self, integrate, AttitudeFilter, DecoupledFilter, DecoupledParams, Madgwick, MadgwickConfig,
    Mahony, MahonyConfig, SampleGate,
};
use attitude::euler::{HeadingDeg, PitchDeg, RollDeg, YawDeg};
use attitude::frames::{Attitude, BoardRotation, EnuRfu, Mounting, NedFrd, NwuFlu};
use attitude::UnitQuaternion;
use attitude::{AnoEuler, Dcm, Math, Quaternion, Real, TextbookEuler, ZyxEuler};
use attitude_firmware::{for_each_backend, hot};
use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;

#[entry]
fn main() -> ! {
    macro_rules! exercise_f32 {
        ($backend:ty, $name:expr) => {
            exercise::<f32, $backend>();
        };
    }
    for_each_backend!(exercise_f32);
    // f64 too: a host-reference build on a target must be just as panic-free.
    exercise::<f64, attitude::Libm>();

    #[cfg(feature = "deliberate-panic")]
    {
        // Negative control: an index the optimizer cannot prove in range.
        let table = [1u8, 2, 3];
        keep(table[black_box(7usize)]);
    }

    debug::exit(debug::EXIT_SUCCESS);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// Keeps a result alive (and its computation with it).
fn keep<T>(x: T) {
    let _ = black_box(x);
}

fn input<F: Real>(x: f64) -> F {
    black_box(F::from_f64(x))
}

fn exercise<F: Real, M: Math<F>>() {
    let q = Quaternion::new(input::<F>(0.7), input(-0.1), input(0.5), input(0.3));
    let other = Quaternion::new(input::<F>(0.2), input(0.9), input(-0.3), input(0.1));

    // The hot functions (the bench measures the same wrappers).
    let unit = black_box(hot::normalize::<F, M>(&q));
    keep(hot::normalize_or_identity(&q));
    let dcm = black_box(hot::to_dcm(&q));
    keep(hot::to_dcm_unit_form(&q));
    keep(hot::dcm_to_quaternion::<F, M>(&dcm));
    let tb = black_box(hot::to_textbook::<F, M>(&q));
    let zyx = black_box(hot::to_zyx::<F, M>(&q));
    let ano = black_box(hot::to_ano::<F, M>(&q));
    keep(hot::from_textbook::<F, M>(&tb));
    keep(hot::from_zyx::<F, M>(&zyx));
    keep(hot::from_ano::<F, M>(&ano));

    // The rest of the public surface firmware is likely to call.
    keep(q.check());
    keep(q.try_normalize());
    keep(q.normalize_or(UnitQuaternion::new_unchecked(other)));
    keep(q.norm_squared());
    keep(q.with_math::<M>().norm());
    keep(q.dot(&other));
    keep(q.conjugate());
    keep(q.canonical());
    keep(q * other);
    keep(-q);
    keep(q.with_math::<M>().angle_to(&other));
    keep(q.rotate_body_to_nav([input(1.0), input(2.0), input(3.0)]));
    keep(q.rotate_nav_to_body([input(1.0), input(2.0), input(3.0)]));
    keep(attitude::WithMath::<UnitQuaternion<F>, M>::from_axis_angle(
        [input(0.0), input(0.6), input(0.8)],
        input(1.2),
    ));
    let enu = Attitude::<F, EnuRfu>::from_quaternion(q.normalize_or_identity());
    keep(enu.relabel::<NedFrd>());
    keep(enu.relabel::<NwuFlu>());
    keep(
        enu.relabel::<NedFrd>()
            .relabel::<NwuFlu>()
            .relabel::<EnuRfu>(),
    );
    keep(enu.heading_rad());
    keep(enu.relabel::<NedFrd>().to_euler());
    keep(enu.relabel::<NwuFlu>().to_euler());
    keep(q.to_array());
    keep(Quaternion::from_array([
        input::<F>(1.0),
        input(0.0),
        input(0.0),
        input(0.0),
    ]));
    if let Ok(u) = unit {
        black_box(u.to_textbook_euler());
        black_box(u.to_zyx_euler());
        black_box(u.to_ano_euler());
    }

    // The quaternion operations (slerp, log, arc, product); the backend-dependent ones through their hot.rs
    // wrappers, so the soft-double check below walks them too.
    let u = q.normalize_or_identity();
    let w = other.normalize_or_identity();
    let t = input::<F>(0.3);
    let v = [input::<F>(0.3), input(-1.0), input(2.0)];
    keep(u * w);
    keep(u * v);
    keep(hot::slerp::<F, M>(&u, &w, t));
    keep(hot::nlerp::<F, M>(&u, &w, t));
    keep(hot::to_axis_angle::<F, M>(&u));
    keep(hot::to_rotation_vector::<F, M>(&u));
    keep(hot::from_rotation_vector::<F, M>(v));
    keep(hot::from_rotation_arc::<F, M>(
        v,
        [input(0.0), input(0.0), input(1.0)],
    ));
    keep(q.try_inverse());
    keep(dcm * dcm);
    keep(dcm * v);
    keep(u.to_zyx_euler().yaw_0_360_deg());

    keep((dcm.t11(), dcm.t12(), dcm.t13(), dcm.t21(), dcm.t22()));
    keep((dcm.t23(), dcm.t31(), dcm.t32(), dcm.t33(), dcm.rows()));
    keep(dcm.transpose());
    keep(dcm.mul_vec([input(1.0), input(0.0), input(0.0)]));
    keep(dcm.mul_dcm(&dcm));
    keep(dcm.determinant());
    keep(dcm.orthonormality_error());
    keep(dcm.to_quaternion());
    keep(dcm.try_to_quaternion());
    keep(
        Dcm::from_rows(black_box(dcm.rows))
            .with_math::<M>()
            .try_to_quaternion(),
    );

    keep(tb.with_math::<M>().try_to_quaternion());
    keep(tb.to_quaternion());
    keep((
        tb.heading_deg(),
        tb.heading_0_360_deg(),
        tb.pitch_deg(),
        tb.roll_deg(),
    ));
    keep(TextbookEuler::from_degrees(
        HeadingDeg(input::<F>(10.0)),
        PitchDeg(input(20.0)),
        RollDeg(input(30.0)),
    ));
    keep(zyx.with_math::<M>().try_to_quaternion());
    keep(zyx.to_quaternion());
    keep((zyx.roll_deg(), zyx.pitch_deg(), zyx.yaw_deg()));
    keep(ZyxEuler::from_degrees(
        RollDeg(input::<F>(10.0)),
        PitchDeg(input(20.0)),
        YawDeg(input(30.0)),
    ));
    keep(ano.with_math::<M>().try_to_quaternion());
    keep(ano.to_quaternion());
    keep((ano.roll_deg(), ano.pitch_deg(), ano.yaw_deg()));
    keep(AnoEuler::from_degrees(
        RollDeg(input::<F>(10.0)),
        PitchDeg(input(20.0)),
        YawDeg(input(30.0)),
    ));

    keep(attitude::WithMath::<F, M>::new(input(1.5)).safe_asin());
    keep(attitude::safe_asin(input::<F>(-0.3)));

    // The Cortex-M0's 256 KiB of flash hold the f32 filters and calibration beside every
    // conversion of both scalars, not the f64 filters as well (soft-double, tens of KiB): there
    // the estimation is proven in f32, the scalar a target without an FPU runs it in, and the
    // Cortex-M4F build proves the f64 instances. The condition is a constant, so the f64
    // instance is not linked on the M0 at all.
    if cfg!(target_abi = "eabihf") || core::mem::size_of::<F>() == 4 {
        exercise_ahrs::<F, M>(q);
    }
}

/// The attitude filters and gyro integration: construction, initialization, updates (IMU and
/// MARG, through the trait and the inherent methods) and every accessor.
fn exercise_ahrs<F: Real, M: Math<F>>(q: Quaternion<F>) {
    let gyro = [input::<F>(0.01), input(-0.02), input(0.03)];
    let accel = [input::<F>(0.1), input(-0.2), input(9.8)];
    let mag = [input::<F>(20.0), input(5.0), input(-40.0)];
    let dt = input::<F>(0.001);
    let marg = hot::ImuSample {
        gyro_rad_s: gyro,
        accel_m_s2: accel,
        mag: black_box(Some(mag)),
        dt_s: dt,
    };
    let imu = hot::ImuSample {
        mag: black_box(None),
        ..marg
    };

    if let Ok(mut f) = Mahony::<F, M>::new(black_box(MahonyConfig::default())) {
        keep(f.initialize(accel, Some(mag)));
        keep(hot::mahony_update(&mut f, &marg));
        keep(hot::mahony_update(&mut f, &imu));
        keep(f.update_imu(gyro, accel, dt));
        keep(f.update_marg(gyro, accel, mag, dt));
        keep(f.set_quaternion(q));
        keep(f.set_heading(dt));
        keep((f.quaternion(), f.integral_rad_s(), f.config().validate()));
        keep((f.gyro_bias_rad_s(), f.linear_accel_sensor_m_s2(accel)));
        keep(f.linear_accel_enu_m_s2(accel));
        f.reset();
    }
    keep(MahonyConfig::classic(input::<F>(1.0), input(0.1)).validate());
    if let Ok(mut f) = Madgwick::<F, M>::new(black_box(MadgwickConfig::default())) {
        keep(f.initialize(accel, None));
        keep(hot::madgwick_update(&mut f, &marg));
        keep(hot::madgwick_update(&mut f, &imu));
        keep(f.update_imu(gyro, accel, dt));
        keep(f.update_marg(gyro, accel, mag, dt));
        keep(f.set_quaternion(q));
        keep(f.set_heading(dt));
        keep((f.quaternion(), f.config().validate(), f.gyro_bias_rad_s()));
        f.reset();
    }
    keep(MadgwickConfig::new(input::<F>(0.05)).validate());
    if let Ok(mut f) = DecoupledFilter::<F, M>::new(black_box(DecoupledParams::default())) {
        keep(f.initialize(accel, Some(mag)));
        keep(hot::decoupled_update(&mut f, &marg));
        keep(hot::decoupled_update(&mut f, &imu));
        keep((f.quaternion(), f.gyro_bias_rad_s(), f.at_rest()));
        keep((f.mag_disturbed(), f.mag_disturbed_s()));
        keep(f.set_quaternion(q));
        keep(f.set_heading(dt));
        f.reset();
        keep(f.params().validate());
    }

    let mut state = q;
    keep(hot::integrate_first_order::<F, M>(&mut state, &marg));
    keep(hot::integrate_rk4::<F, M>(&mut state, &marg));
    keep(hot::initial_attitude::<F, M>(&marg));
    keep(hot::initial_attitude::<F, M>(&imu));
    keep(integrate::first_order(&q, gyro, dt));
    keep(q.with_math::<M>().rk2(gyro, gyro, dt));
    keep(integrate::rk4(&q, gyro, gyro, gyro, dt));
    keep(q.with_math::<M>().exponential(gyro, dt));
    keep(attitude::WithMath::<attitude::UnitQuaternion<F>, M>::from_rotation_vector_rad(gyro));
    keep(q.with_math::<M>().delta_angle(gyro));
    keep(integrate::two_sample_rotation_vector(gyro, mag));
    keep(ahrs::initial_attitude(accel, Some(mag)));

    for rotation in BoardRotation::ALL {
        let m = Mounting::<F>::named(black_box(rotation));
        keep(m.sensor_to_body(gyro));
        keep(m.body_to_sensor(gyro));
    }
    keep(BoardRotation::from_name(black_box("roll_180_yaw_90")));
    keep(Mounting::<F>::from_angles(
        RollDeg(input(1.0)),
        PitchDeg(input(2.0)),
        YawDeg(input(3.0)),
    ));
    if let Ok(f) = DecoupledFilter::<F, M>::new(DecoupledParams::default()) {
        let mut framed = f.framed::<NedFrd>(Mounting::named(black_box(BoardRotation::Yaw45)));
        keep(framed.initialize(accel, Some(mag)));
        keep(framed.update(gyro, accel, Some(mag), dt));
        keep(framed.euler());
        keep(framed.set_heading(input(0.3)));
        keep(framed.set_attitude(Attitude::<F, NedFrd>::from_quaternion(
            framed.attitude().quaternion(),
        )));
        keep(framed.gyro_bias_body_rad_s());
        keep(framed.linear_accel_nav_m_s2(accel));
        keep(framed.linear_accel_body_m_s2(accel));
    }

    let gate = black_box(SampleGate::<F>::default());
    keep(gate.validate());
    keep(gate.judge_dt(dt));
    keep(gate.judge_gyro(gyro));
    keep(gate.judge_accel(accel));
    keep(gate.judge_mag(Some(mag), || accel));
    keep(gate.judge_start::<M>(accel, Some(mag)));

    calibration::<F>(gyro, accel, mag, dt);
}

/// The calibration API (it picks its backend from `F`, so once per scalar type is enough; it
/// runs with every backend's `exercise` anyway).
fn calibration<F: Real>(gyro: [F; 3], accel: [F; 3], mag: [F; 3], dt: F) {
    use attitude::calibration::{
        AccelCalibrator, GyroOffset, MagCalibration, MagCalibrator, MagCalibratorConfig,
    };
    let config = black_box(MagCalibratorConfig::<F>::default());
    if let Ok(mut c) = MagCalibrator::<F>::new(config) {
        for i in 0..black_box(300u32) {
            let k = F::from_u32(i);
            keep(c.push([mag[0] + k, mag[1] - k, mag[2] * k]));
        }
        keep(c.progress());
        let fitted = c.fit();
        if let Ok(cal) = fitted {
            keep(cal.apply(mag));
        }
        keep(fitted);
        c.reset();
    }
    keep(black_box(MagCalibration::<F>::identity()).apply(mag));
    if let Ok(mut a) = AccelCalibrator::<F>::new(Default::default()) {
        keep(a.update(accel, dt));
        keep(a.poses_seen());
        let fitted = a.fit();
        if let Ok(cal) = fitted {
            keep(cal.apply(accel));
        }
        keep(fitted);
    }
    if let Ok(mut g) = GyroOffset::<F>::new(Default::default()) {
        keep(g.update(gyro, dt));
        keep(g.set_offset_rad_s(gyro));
        keep(g.offset_rad_s());
        keep(g.is_still());
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "C" {
        /// Defined nowhere, on purpose: referencing it makes the link fail.
        fn attitude_panic_path_reachable() -> !;
    }
    // SAFETY: never executed in a binary that links, because the symbol does not exist; the
    // linker rejects any build in which this handler is still reachable.
    unsafe { attitude_panic_path_reachable() }
}
