//! Instructions per call of the crate's hot functions, deterministic under QEMU `-icount
//! shift=0` (one instruction per nanosecond of virtual time): SysTick around N calls, minus N
//! calls of an empty function of the same signature through the same loop. Prints
//! `bench <backend> <function> <instructions per call>` lines for bench.sh.
//!
//! SysTick ticks at the machine's CPU clock (25 MHz on mps2-an386, 16 MHz on microbit), so one
//! tick is tens of instructions; a calibration loop of known length measures that ratio
//! instead of assuming it, and the bench reports it.
#![no_std]
#![no_main]

use attitude::ahrs::{
    AccelStatus, AttitudeFilter, DecoupledFilter, DecoupledParams, DtStatus, GyroStatus, InitError,
    Madgwick, MadgwickConfig, MagStatus, Mahony, MahonyConfig, UpdateReport,
};
#[cfg(target_abi = "eabihf")]
use attitude::calibration::{
    AccelCalibrator, CalibrationError, GyroOffset, MagCalibration, MagSample, Pose,
};
use attitude::frames::{BoardRotation, Mounting, NedFrd};
use attitude::{
    AnoEuler, AttitudeError, Dcm, Math, Quaternion, TextbookEuler, UnitQuaternion, ZyxEuler,
};
use attitude_firmware::{for_each_backend, hot, naive, table, MACHINE};
use core::hint::black_box;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;

/// Distinct inputs (unit quaternions from the reference file, kind `uniform`).
const INPUTS: usize = table::BENCH_QUATERNIONS;
/// SysTick is a 24-bit down counter.
const SYST_MASK: u32 = 0x00FF_FFFF;

/// A value for the empty function to return, of each result type measured.
trait Blank {
    fn blank() -> Self;
}
macro_rules! blank_default {
    ($($t:ty),*) => { $(impl Blank for $t { fn blank() -> Self { Self::default() } })* };
}
blank_default!(
    Quaternion<f32>,
    TextbookEuler<f32>,
    ZyxEuler<f32>,
    AnoEuler<f32>,
    [f32; 3],
    Option<[f32; 3]>
);
#[cfg(target_abi = "eabihf")]
impl Blank for Option<Pose> {
    fn blank() -> Self {
        None
    }
}
#[cfg(target_abi = "eabihf")]
impl Blank for MagSample {
    fn blank() -> Self {
        MagSample::TooClose
    }
}
#[cfg(target_abi = "eabihf")]
impl Blank for Result<MagCalibration<f32>, CalibrationError<f32>> {
    fn blank() -> Self {
        Err(CalibrationError::NoConvergence)
    }
}
impl Blank for Dcm<f32> {
    fn blank() -> Self {
        Dcm::IDENTITY
    }
}
impl Blank for UnitQuaternion<f32> {
    fn blank() -> Self {
        UnitQuaternion::IDENTITY
    }
}
impl Blank for Result<Quaternion<f32>, AttitudeError> {
    fn blank() -> Self {
        Err(AttitudeError::Zero)
    }
}
impl Blank for Result<UnitQuaternion<f32>, InitError> {
    fn blank() -> Self {
        Err(InitError::ZeroAccel)
    }
}
impl Blank for Result<UnitQuaternion<f32>, AttitudeError> {
    fn blank() -> Self {
        Err(AttitudeError::Zero)
    }
}
impl Blank for Result<(), AttitudeError> {
    fn blank() -> Self {
        Err(AttitudeError::Zero)
    }
}
impl Blank for UpdateReport {
    fn blank() -> Self {
        UpdateReport {
            dt: DtStatus::NonFinite,
            gyro: GyroStatus::Skipped,
            accel: AccelStatus::Skipped,
            mag: MagStatus::Skipped,
            initialising: false,
            recovering: false,
        }
    }
}

/// The loop body's baseline: same signature, no work beyond returning a constant.
#[inline(never)]
fn empty<I, O: Blank>(_: &I) -> O {
    O::blank()
}

/// The stateful baseline (filter updates, integration steps).
#[inline(never)]
fn empty_mut<S, I, O: Blank>(_: &mut S, _: &I) -> O {
    O::blank()
}

struct Bench {
    reps: u32,
    /// Instructions per SysTick tick, times 1000 (measured).
    milli_instr_per_tick: u64,
}

impl Bench {
    fn ticks<I, O>(&mut self, inputs: &[I], f: fn(&I) -> O) -> u32 {
        // Through black_box, so both the measured and the empty call are indirect calls.
        let f = black_box(f);
        let start = SYST::get_current();
        for _ in 0..self.reps {
            for x in inputs {
                black_box(f(black_box(x)));
            }
        }
        let end = SYST::get_current();
        // One wrap of the 24-bit counter is handled by the mask; every measurement here is far
        // shorter than a full period (2^24 ticks, over 6·10^8 instructions).
        start.wrapping_sub(end) & SYST_MASK
    }

    /// Instructions per call of `f` net of the loop and call overhead, in tenths.
    fn tenths<I, O: Blank>(&mut self, inputs: &[I], f: fn(&I) -> O) -> u64 {
        let work = self.ticks(inputs, f);
        let base = self.ticks(inputs, empty::<I, O>);
        let net_ticks = u64::from(work.saturating_sub(base));
        let calls = u64::from(self.reps) * inputs.len() as u64;
        (net_ticks * self.milli_instr_per_tick / 100 + calls / 2) / calls.max(1)
    }

    fn report<I, O: Blank>(&mut self, backend: &str, function: &str, inputs: &[I], f: fn(&I) -> O) {
        let t = self.tenths(inputs, f);
        hprintln!("bench {} {} {}.{}", backend, function, t / 10, t % 10);
    }

    /// As [`Bench::ticks`], for a function that updates a state (a filter, an attitude).
    fn ticks_mut<S, I, O>(&mut self, state: &mut S, inputs: &[I], f: fn(&mut S, &I) -> O) -> u32 {
        let f = black_box(f);
        let start = SYST::get_current();
        for _ in 0..self.reps {
            for x in inputs {
                black_box(f(black_box(&mut *state), black_box(x)));
            }
        }
        let end = SYST::get_current();
        start.wrapping_sub(end) & SYST_MASK
    }

    /// Instructions per step of `f` on `state` (one state for the measured run, a copy for the
    /// empty one), net of the loop and call overhead, printed like [`Bench::report`].
    fn report_mut<S: Clone, I, O: Blank>(
        &mut self,
        backend: &str,
        function: &str,
        state: &S,
        inputs: &[I],
        f: fn(&mut S, &I) -> O,
    ) {
        let work = self.ticks_mut(&mut state.clone(), inputs, f);
        let base = self.ticks_mut(&mut state.clone(), inputs, empty_mut::<S, I, O>);
        let net_ticks = u64::from(work.saturating_sub(base));
        let calls = u64::from(self.reps) * inputs.len() as u64;
        let t = (net_ticks * self.milli_instr_per_tick / 100 + calls / 2) / calls.max(1);
        hprintln!("bench {} {} {}.{}", backend, function, t / 10, t % 10);
    }
}

/// Runs `n` iterations of a two-instruction loop (`subs`, `bne`): exactly 2n instructions.
#[inline(never)]
fn known_loop(n: u32) {
    // SAFETY: touches only the register it declares; no memory, no stack.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {n}, #1",
            "bne 2b",
            n = inout(reg) n => _,
            options(nomem, nostack),
        );
    }
}

/// Instructions per SysTick tick, times 1000, from two runs of [`known_loop`].
fn calibrate() -> u64 {
    const SHORT: u32 = 1_000;
    const LONG: u32 = 201_000;
    let run = |n: u32| {
        let start = SYST::get_current();
        known_loop(black_box(n));
        let end = SYST::get_current();
        u64::from(start.wrapping_sub(end) & SYST_MASK)
    };
    let short = run(SHORT);
    let long = run(LONG);
    let instructions = 2 * u64::from(LONG - SHORT);
    (instructions * 1000 + (long - short) / 2) / (long - short).max(1)
}

#[entry]
fn main() -> ! {
    let Some(mut peripherals) = cortex_m::Peripherals::take() else {
        hprintln!("bench: peripherals already taken");
        attitude_firmware::exit(false)
    };
    let syst = &mut peripherals.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(SYST_MASK);
    syst.clear_current();
    syst.enable_counter();

    let milli = calibrate();
    hprintln!(
        "calibration {} {}.{:03} instructions per SysTick tick",
        MACHINE,
        milli / 1000,
        milli % 1000
    );
    let mut bench = Bench {
        // Enough calls that the tick granularity is below a tenth of an instruction per call.
        reps: if MACHINE == "microbit" { 8 } else { 32 },
        milli_instr_per_tick: milli,
    };

    let inputs = Inputs::new();
    bench.report("-", "to_dcm", &inputs.quats, hot::to_dcm::<f32>);
    bench.report("-", "naive_ano_asinf", &inputs.quats, naive::ano_with_asinf);

    bench_calibration(&mut bench, &inputs.marg);

    macro_rules! bench_backend {
        ($backend:ty, $name:expr) => {
            bench_backend::<$backend>(&mut bench, $name, &inputs)
        };
    }
    for_each_backend!(bench_backend);
    hprintln!("bench done");
    attitude_firmware::exit(true)
}

/// The inputs every backend's rows are timed on.
struct Inputs {
    quats: [Quaternion<f32>; INPUTS],
    drifted: [Quaternion<f32>; INPUTS],
    dcms: [Dcm<f32>; INPUTS],
    imu: [hot::ImuSample<f32>; INPUTS],
    marg: [hot::ImuSample<f32>; INPUTS],
    /// `marg` relabelled to FRD, unmounted. (`marg` itself is also what a roll_180_yaw_90
    /// sensor on an FRD board reads: x_sensor = y_frd = x_rfu, y_sensor = x_frd = y_rfu,
    /// z_sensor = −z_frd = z_rfu.)
    marg_ned: [hot::ImuSample<f32>; INPUTS],
}

impl Inputs {
    /// Built where it is returned (one copy on the stack, not one per local).
    #[inline(never)]
    fn new() -> Self {
        let quats =
            table::bench_quaternions().map(|[a, b, c, d]| Quaternion::<f32>::new(a, b, c, d));
        // Drifted by 0.1 %, as an integrator leaves them between normalizations.
        let drifted =
            quats.map(|q| Quaternion::new(q.q0 * 1.001, q.q1 * 1.001, q.q2 * 1.001, q.q3 * 1.001));
        let dcms = quats.map(|q| q.to_dcm());
        let marg = samples(true);
        // The same samples in FRD axes of an unmounted sensor (x ↔ y, z negated): the convention
        // alone, without a mounting.
        let frd = |v: [f32; 3]| [v[1], v[0], -v[2]];
        let marg_ned = marg.map(|s| hot::ImuSample {
            gyro_rad_s: frd(s.gyro_rad_s),
            accel_m_s2: frd(s.accel_m_s2),
            mag: s.mag.map(frd),
            dt_s: s.dt_s,
        });
        let imu = samples(false);
        Self {
            quats,
            drifted,
            dcms,
            imu,
            marg,
            marg_ned,
        }
    }
}

/// One backend's rows. A function of its own, so that its filters and tables (kilobytes) are
/// on the stack only while it runs: expanded in `main` for every backend, they left too little
/// of the micro:bit's 16 KiB for the updates' own frames.
#[inline(never)]
fn bench_backend<M: Math<f32> + Clone>(bench: &mut Bench, name: &str, inputs: &Inputs) {
    bench.report(name, "normalize", &inputs.drifted, hot::normalize::<f32, M>);
    bench.report(
        name,
        "dcm_to_quaternion",
        &inputs.dcms,
        hot::dcm_to_quaternion::<f32, M>,
    );
    bench.report(
        name,
        "to_textbook",
        &inputs.quats,
        hot::to_textbook::<f32, M>,
    );
    bench.report(name, "to_zyx", &inputs.quats, hot::to_zyx::<f32, M>);
    bench.report(name, "to_ano", &inputs.quats, hot::to_ano::<f32, M>);
    let tb = inputs.quats.map(|q| q.with_math::<M>().to_textbook_euler());
    let zyx = inputs.quats.map(|q| q.with_math::<M>().to_zyx_euler());
    let ano = inputs.quats.map(|q| q.with_math::<M>().to_ano_euler());
    bench.report(name, "from_textbook", &tb, hot::from_textbook::<f32, M>);
    bench.report(name, "from_zyx", &zyx, hot::from_zyx::<f32, M>);
    bench.report(name, "from_ano", &ano, hot::from_ano::<f32, M>);

    let start = inputs.quats[0];
    bench.report_mut(
        name,
        "integrate_first_order",
        &start,
        &inputs.imu,
        hot::integrate_first_order::<f32, M>,
    );
    bench.report_mut(
        name,
        "integrate_rk4",
        &start,
        &inputs.imu,
        hot::integrate_rk4::<f32, M>,
    );
    bench.report(
        name,
        "initial_attitude",
        &inputs.marg,
        hot::initial_attitude::<f32, M>,
    );
    match Mahony::<f32, M>::new(MahonyConfig::default()) {
        Ok(f) => {
            bench.report_mut(
                name,
                "mahony_imu",
                &f,
                &inputs.imu,
                hot::mahony_update::<f32, M>,
            );
            bench.report_mut(
                name,
                "mahony_marg",
                &f,
                &inputs.marg,
                hot::mahony_update::<f32, M>,
            );
        }
        Err(_) => hprintln!("bench {} mahony: default config rejected", name),
    }
    match Madgwick::<f32, M>::new(MadgwickConfig::default()) {
        Ok(f) => {
            bench.report_mut(
                name,
                "madgwick_imu",
                &f,
                &inputs.imu,
                hot::madgwick_update::<f32, M>,
            );
            bench.report_mut(
                name,
                "madgwick_marg",
                &f,
                &inputs.marg,
                hot::madgwick_update::<f32, M>,
            );
        }
        Err(_) => hprintln!("bench {} madgwick: default config rejected", name),
    }
    match DecoupledFilter::<f32, M>::new(DecoupledParams::default()) {
        Ok(f) => {
            bench.report_mut(
                name,
                "decoupled_imu",
                &f,
                &inputs.imu,
                hot::decoupled_update::<f32, M>,
            );
            bench.report_mut(
                name,
                "decoupled_marg",
                &f,
                &inputs.marg,
                hot::decoupled_update::<f32, M>,
            );
            // The rows above time the first second after a start (running means,
            // no confirmed magnetic reference); this one the steady state that a
            // flight spends nearly all its updates in.
            let warm =
                warmed_up_decoupled(f.clone(), &inputs.marg, hot::decoupled_update::<f32, M>);
            bench.report_mut(
                name,
                "decoupled_marg_steady",
                &warm,
                &inputs.marg,
                hot::decoupled_update::<f32, M>,
            );
            bench_tracked(bench, name, &f);
            bench.report_mut(
                name,
                "decoupled_marg_ned",
                &f.clone().framed::<NedFrd>(Mounting::NONE),
                &inputs.marg_ned,
                hot::framed_decoupled_update::<f32, M>,
            );
            // The same filter fed FRD samples of a board mounted roll_180_yaw_90
            // (x ↔ y, z negated: the ENU/RFU samples above, relabelled and mounted).
            let framed = f
                .clone()
                .framed::<NedFrd>(Mounting::named(BoardRotation::Roll180Yaw90));
            bench.report_mut(
                name,
                "decoupled_marg_ned_mounted",
                &framed,
                &inputs.marg,
                hot::framed_decoupled_update::<f32, M>,
            );
            let framed45 = f
                .clone()
                .framed::<NedFrd>(Mounting::named(BoardRotation::Yaw45));
            bench.report_mut(
                name,
                "decoupled_marg_ned_yaw45",
                &framed45,
                &inputs.marg,
                hot::framed_decoupled_update::<f32, M>,
            );
        }
        Err(_) => hprintln!("bench {} decoupled: default params rejected", name),
    }
}

/// The calibration rows (f32 through its default backend, so one column "-"). Cortex-M4F only:
/// on the Cortex-M0 the fit overflows the stack in the micro:bit's 16 KiB of RAM.
#[cfg(target_abi = "eabihf")]
fn bench_calibration(bench: &mut Bench, marg: &[hot::ImuSample<f32>; INPUTS]) {
    let marg = *marg;
    match hot::filled_mag_calibrator(200) {
        Some(full) => {
            // Next to the newest stored reading: a scan of all 200, then refused as too close,
            // the cost of nearly every reading once the buffer has filled.
            let newest = full.samples().last().copied().unwrap_or([0.0; 3]);
            let near = marg.map(|s| {
                let w = s.accel_m_s2[0];
                [newest[0] + w, newest[1] - w, newest[2] + 0.5 * w]
            });
            bench.report_mut("-", "mag_push", &full, &near, hot::mag_push);
            hprintln!("bench - mag_stored {}", full.samples().len());
            bench.report("-", "mag_fit", core::slice::from_ref(&full), hot::mag_fit);
            match full.fit() {
                Ok(cal) => bench.report_mut("-", "mag_apply", &cal, &near, apply_step),
                Err(_) => hprintln!("bench - mag_fit: refused"),
            }
        }
        None => hprintln!("bench - mag calibrator: default config rejected"),
    }
    match GyroOffset::<f32>::new(Default::default()) {
        Ok(g) => bench.report_mut(
            "-",
            "gyro_offset_update",
            &g,
            &marg,
            hot::gyro_offset_update,
        ),
        Err(_) => hprintln!("bench - gyro offset: default config rejected"),
    }
    match AccelCalibrator::<f32>::new(Default::default()) {
        Ok(a) => bench.report_mut("-", "accel_update", &a, &marg, hot::accel_update),
        Err(_) => hprintln!("bench - accel calibrator: default config rejected"),
    }
    hprintln!(
        "bench - mag_calibrator_bytes {}",
        core::mem::size_of::<attitude::calibration::MagCalibrator<f32>>()
    );
    hprintln!(
        "bench - mag_calibration_bytes {}",
        core::mem::size_of::<MagCalibration<f32>>()
    );
    hprintln!(
        "bench - accel_calibrator_bytes {}",
        core::mem::size_of::<AccelCalibrator<f32>>()
    );
    hprintln!(
        "bench - gyro_offset_bytes {}",
        core::mem::size_of::<GyroOffset<f32>>()
    );
}

#[cfg(not(target_abi = "eabihf"))]
fn bench_calibration(_: &mut Bench, _: &[hot::ImuSample<f32>; INPUTS]) {}

/// `MagCalibration::apply` in the shape `report_mut` times.
#[cfg(target_abi = "eabihf")]
fn apply_step(c: &mut MagCalibration<f32>, m: &[f32; 3]) -> Option<[f32; 3]> {
    hot::mag_apply(c, m)
}

/// A slowly turning, nearly level sensor at 1 kHz: gyro, accelerometer (+g on z when flat) and
/// a magnetometer reading of a field with 60° dip, with small deterministic variations so the
/// samples are not all alike.
/// `f` after 30 s of the MARG samples turned at 1 rad/s about the vertical: past every
/// start-up running mean, with the magnetic reference confirmed (a field that stays the same
/// while the sensor turns faster than 20 °/s).
fn warmed_up_decoupled<S, O>(
    mut f: S,
    marg: &[hot::ImuSample<f32>],
    step: fn(&mut S, &hot::ImuSample<f32>) -> O,
) -> S {
    for i in 0..30_000 {
        let mut s = marg[i % marg.len()];
        s.gyro_rad_s[2] = 1.0;
        let _ = step(&mut f, &s);
    }
    f
}

/// The state a flight or a hand-held sensor spends its updates in: moving, the field agreeing
/// with the gyro, so that the heading loop and its bias integral run on every update (the
/// other MARG rows refuse the field, or carry a heading error too large to integrate). Its own
/// function, so that its filter and samples are on the stack only while it runs (the
/// micro:bit has 16 KiB).
#[inline(never)]
fn bench_tracked<M: Math<f32> + Clone>(
    bench: &mut Bench,
    name: &str,
    fresh: &DecoupledFilter<f32, M>,
) {
    let marg = tracked_samples();
    let mut f = fresh.clone();
    let _ = hot::decoupled_update::<f32, M>(&mut f, &marg[0]);
    // Confirmed from the start (a drone's is within seconds of moving; this yaw is too small
    // to confirm one in the bench's time).
    let _ = f.set_mag_reference_enu([0.0, 20.0, -34.6]);
    for i in 0..30_000 {
        let _ = hot::decoupled_update::<f32, M>(&mut f, &marg[i % TRACKED_INPUTS]);
    }
    bench.report_mut(
        name,
        "decoupled_marg_tracked",
        &f,
        &marg,
        hot::decoupled_update::<f32, M>,
    );
}

/// The samples of one to-and-fro of `tracked_samples` (few: the micro:bit's stack holds them).
const TRACKED_INPUTS: usize = 8;

/// A level sensor yawing to and fro by ±`TRACKED_YAW_RAD` once over `TRACKED_INPUTS` samples
/// (a peak rate of 1 rad/s at 1 kHz, above the rest detector's threshold), its gyro the mean
/// rate over each interval plus a bias of 0.5 °/s about the vertical, and its field Earth's
/// turned back by the yaw: the same every time round, so that the gyro and the field agree however long the bench
/// runs, and the heading loop has a bias to learn.
fn tracked_samples() -> [hot::ImuSample<f32>; TRACKED_INPUTS] {
    const TRACKED_YAW_RAD: f32 = 0.00125;
    let dt_s = 0.001;
    let n = TRACKED_INPUTS;
    let yaw = |i: usize| {
        let phase = core::f32::consts::TAU * (i % n) as f32 / n as f32;
        TRACKED_YAW_RAD * libm::sinf(phase)
    };
    let mut out = [hot::ImuSample {
        gyro_rad_s: [0.0; 3],
        accel_m_s2: [0.0; 3],
        mag: None,
        dt_s,
    }; TRACKED_INPUTS];
    for (i, s) in out.iter_mut().enumerate() {
        let (theta, before) = (yaw(i), yaw(i + n - 1));
        let (sin, cos) = (libm::sinf(theta), libm::cosf(theta));
        s.gyro_rad_s = [0.0, 0.0, (theta - before) / dt_s + 0.5f32.to_radians()];
        s.accel_m_s2 = [0.0, 0.0, 9.81];
        // Earth's field (20, 0, −34.6) µT seen by a sensor yawed by θ: turned by −θ.
        s.mag = Some([20.0 * cos, -20.0 * sin, -34.6]);
    }
    out
}

fn samples(with_mag: bool) -> [hot::ImuSample<f32>; INPUTS] {
    let mut out = [hot::ImuSample {
        gyro_rad_s: [0.0; 3],
        accel_m_s2: [0.0, 0.0, 9.81],
        mag: None,
        dt_s: 0.001,
    }; INPUTS];
    for (i, s) in out.iter_mut().enumerate() {
        // In [-0.5, 0.5), different for every sample.
        let wiggle = ((i * 37 % INPUTS) as f32 / INPUTS as f32) - 0.5;
        s.gyro_rad_s = [0.02 * wiggle, -0.01 + 0.01 * wiggle, 0.3];
        s.accel_m_s2 = [0.2 * wiggle, -0.1 * wiggle, 9.81 + 0.05 * wiggle];
        if with_mag {
            s.mag = Some([20.0 + wiggle, 3.0 * wiggle, -34.6 + 0.5 * wiggle]);
        }
    }
    out
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    attitude_firmware::report_panic(info)
}
