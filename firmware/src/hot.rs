//! The crate's public hot functions, each behind one `#[inline(never)]` wrapper.
//!
//! Never inlined so that every function keeps its own symbol: bench.sh reads its `.text` size
//! and what it calls (the soft-double check walks the call graph from these symbols), and the
//! bench calls it through a function pointer against an empty function of the same signature.
//! Everything takes and returns by reference or value exactly as firmware would.

use attitude::ahrs::{
    AttitudeFilter, DecoupledFilter, Framed, InitError, Madgwick, Mahony, UpdateReport,
};
use attitude::frames::NedFrd;
use attitude::{
    AnoEuler, AttitudeError, Dcm, Math, Quaternion, Real, TextbookEuler, UnitQuaternion, WithMath,
    ZyxEuler,
};

/// `Quaternion::with_math::<M>().try_normalize`.
#[inline(never)]
pub fn normalize<F: Real, M: Math<F>>(
    q: &Quaternion<F>,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<M>().try_normalize()
}

/// `Quaternion::normalize_or_identity` (default backend).
#[inline(never)]
pub fn normalize_or_identity<F: Real>(q: &Quaternion<F>) -> UnitQuaternion<F> {
    q.normalize_or_identity()
}

/// `Quaternion::to_dcm` (eq. 9.2.34, no transcendental).
#[inline(never)]
pub fn to_dcm<F: Real>(q: &Quaternion<F>) -> Dcm<F> {
    q.to_dcm()
}

/// `Quaternion::to_dcm_unit_form` (eq. 9.2.33).
#[inline(never)]
pub fn to_dcm_unit_form<F: Real>(q: &Quaternion<F>) -> Dcm<F> {
    q.to_dcm_unit_form()
}

/// `Dcm::with_math::<M>().try_to_quaternion` (Shepperd).
#[inline(never)]
pub fn dcm_to_quaternion<F: Real, M: Math<F>>(
    c: &Dcm<F>,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    c.with_math::<M>().try_to_quaternion()
}

/// `Quaternion::with_math::<M>().to_textbook_euler`.
#[inline(never)]
pub fn to_textbook<F: Real, M: Math<F>>(q: &Quaternion<F>) -> TextbookEuler<F> {
    q.with_math::<M>().to_textbook_euler()
}

/// `Quaternion::with_math::<M>().to_zyx_euler`.
#[inline(never)]
pub fn to_zyx<F: Real, M: Math<F>>(q: &Quaternion<F>) -> ZyxEuler<F> {
    q.with_math::<M>().to_zyx_euler()
}

/// `Quaternion::with_math::<M>().to_ano_euler`.
#[inline(never)]
pub fn to_ano<F: Real, M: Math<F>>(q: &Quaternion<F>) -> AnoEuler<F> {
    q.with_math::<M>().to_ano_euler()
}

/// `TextbookEuler::with_math::<M>().to_quaternion` (from_euler).
#[inline(never)]
pub fn from_textbook<F: Real, M: Math<F>>(e: &TextbookEuler<F>) -> UnitQuaternion<F> {
    e.with_math::<M>().to_quaternion()
}

/// `ZyxEuler::with_math::<M>().to_quaternion` (from_euler).
#[inline(never)]
pub fn from_zyx<F: Real, M: Math<F>>(e: &ZyxEuler<F>) -> UnitQuaternion<F> {
    e.with_math::<M>().to_quaternion()
}

/// `AnoEuler::with_math::<M>().to_quaternion` (from_euler).
#[inline(never)]
pub fn from_ano<F: Real, M: Math<F>>(e: &AnoEuler<F>) -> UnitQuaternion<F> {
    e.with_math::<M>().to_quaternion()
}

/// The inputs of one `AttitudeFilter::update` (sensor frame; accelerometer +g on z when flat).
#[derive(Clone, Copy, Debug)]
pub struct ImuSample<F> {
    /// Gyroscope, rad/s.
    pub gyro_rad_s: [F; 3],
    /// Accelerometer, m/s².
    pub accel_m_s2: [F; 3],
    /// Magnetometer (any unit), or `None` for the IMU-only form.
    pub mag: Option<[F; 3]>,
    /// Time step, s.
    pub dt_s: F,
}

/// One filter step through the `AttitudeFilter` trait, as firmware's control loop calls it.
#[inline(always)]
fn step<F: Real, A: AttitudeFilter<F>>(filter: &mut A, s: &ImuSample<F>) -> UpdateReport {
    filter.update(s.gyro_rad_s, s.accel_m_s2, s.mag, s.dt_s)
}

/// `Framed::<_, DecoupledFilter, NedFrd>::update` (FRD samples, an axis-aligned or any
/// mounting): the convention and the mounting applied to every sample.
#[inline(never)]
pub fn framed_decoupled_update<F: Real, M: Math<F>>(
    f: &mut Framed<F, DecoupledFilter<F, M>, NedFrd>,
    s: &ImuSample<F>,
) -> UpdateReport {
    f.update(s.gyro_rad_s, s.accel_m_s2, s.mag, s.dt_s)
}

/// `Mahony::update`.
#[inline(never)]
pub fn mahony_update<F: Real, M: Math<F>>(f: &mut Mahony<F, M>, s: &ImuSample<F>) -> UpdateReport {
    step(f, s)
}

/// `Madgwick::update`.
#[inline(never)]
pub fn madgwick_update<F: Real, M: Math<F>>(
    f: &mut Madgwick<F, M>,
    s: &ImuSample<F>,
) -> UpdateReport {
    step(f, s)
}

/// `DecoupledFilter::update`.
#[inline(never)]
pub fn decoupled_update<F: Real, M: Math<F>>(
    f: &mut DecoupledFilter<F, M>,
    s: &ImuSample<F>,
) -> UpdateReport {
    step(f, s)
}

/// `q.with_math::<M>().first_order` (`ahrs::integrate::first_order` with backend M): one gyro integration step, kept on success.
#[inline(never)]
pub fn integrate_first_order<F: Real, M: Math<F>>(
    q: &mut Quaternion<F>,
    s: &ImuSample<F>,
) -> Result<(), AttitudeError> {
    *q = q
        .with_math::<M>()
        .first_order(s.gyro_rad_s, s.dt_s)?
        .into_inner();
    Ok(())
}

/// `q.with_math::<M>().rk4` (`ahrs::integrate::rk4` with backend M) (gyro held constant over the step), kept on success.
#[inline(never)]
pub fn integrate_rk4<F: Real, M: Math<F>>(
    q: &mut Quaternion<F>,
    s: &ImuSample<F>,
) -> Result<(), AttitudeError> {
    *q = q
        .with_math::<M>()
        .rk4(s.gyro_rad_s, s.gyro_rad_s, s.gyro_rad_s, s.dt_s)?
        .into_inner();
    Ok(())
}

/// `ahrs::with_math::<M>().initial_attitude`: tilt from the accelerometer, heading from the magnetometer.
#[inline(never)]
pub fn initial_attitude<F: Real, M: Math<F>>(
    s: &ImuSample<F>,
) -> Result<UnitQuaternion<F>, InitError> {
    WithMath::<UnitQuaternion<F>, M>::initial_attitude(s.accel_m_s2, s.mag)
}

/// `UnitQuaternion::with_math::<M>().slerp`.
#[inline(never)]
pub fn slerp<F: Real, M: Math<F>>(
    a: &UnitQuaternion<F>,
    b: &UnitQuaternion<F>,
    t: F,
) -> UnitQuaternion<F> {
    a.with_math::<M>().slerp(b, t)
}

/// `UnitQuaternion::with_math::<M>().nlerp`.
#[inline(never)]
pub fn nlerp<F: Real, M: Math<F>>(
    a: &UnitQuaternion<F>,
    b: &UnitQuaternion<F>,
    t: F,
) -> UnitQuaternion<F> {
    a.with_math::<M>().nlerp(b, t)
}

/// `UnitQuaternion::with_math::<M>().to_axis_angle`.
#[inline(never)]
pub fn to_axis_angle<F: Real, M: Math<F>>(q: &UnitQuaternion<F>) -> ([F; 3], F) {
    q.with_math::<M>().to_axis_angle()
}

/// `UnitQuaternion::with_math::<M>().to_rotation_vector_rad` (log).
#[inline(never)]
pub fn to_rotation_vector<F: Real, M: Math<F>>(q: &UnitQuaternion<F>) -> [F; 3] {
    q.with_math::<M>().to_rotation_vector_rad()
}

/// `WithMath::<UnitQuaternion<F>, M>::from_rotation_vector_rad` (exp).
#[inline(never)]
pub fn from_rotation_vector<F: Real, M: Math<F>>(
    phi_rad: [F; 3],
) -> Result<UnitQuaternion<F>, AttitudeError> {
    attitude::WithMath::<UnitQuaternion<F>, M>::from_rotation_vector_rad(phi_rad)
}

/// `WithMath::<UnitQuaternion<F>, M>::from_rotation_arc`.
#[inline(never)]
pub fn from_rotation_arc<F: Real, M: Math<F>>(
    from: [F; 3],
    to: [F; 3],
) -> Result<UnitQuaternion<F>, AttitudeError> {
    attitude::WithMath::<UnitQuaternion<F>, M>::from_rotation_arc(from, to)
}

/// `MagCalibrator::push` (f32, the default 200 readings).
#[inline(never)]
pub fn mag_push(
    c: &mut attitude::calibration::MagCalibrator<f32>,
    m: &[f32; 3],
) -> attitude::calibration::MagSample {
    c.push(*m)
}

/// `MagCalibrator::fit` (f32, the default 200 readings).
#[inline(never)]
pub fn mag_fit(
    c: &attitude::calibration::MagCalibrator<f32>,
) -> Result<attitude::calibration::MagCalibration<f32>, attitude::calibration::CalibrationError<f32>>
{
    c.fit()
}

/// `MagCalibration::apply`.
#[inline(never)]
pub fn mag_apply(c: &attitude::calibration::MagCalibration<f32>, m: &[f32; 3]) -> Option<[f32; 3]> {
    c.apply(*m)
}

/// `GyroOffset::update`.
#[inline(never)]
pub fn gyro_offset_update(
    g: &mut attitude::calibration::GyroOffset<f32>,
    s: &ImuSample<f32>,
) -> Option<[f32; 3]> {
    g.update(s.gyro_rad_s, s.dt_s)
}

/// `AccelCalibrator::update`.
#[inline(never)]
pub fn accel_update(
    a: &mut attitude::calibration::AccelCalibrator<f32>,
    s: &ImuSample<f32>,
) -> Option<attitude::calibration::Pose> {
    a.update(s.accel_m_s2, s.dt_s)
}

/// A calibrator filled with `count` readings of a 50 µT field offset by (20, −10, 5) µT, on a
/// spiral from pole to pole: what a recording leaves in it (`None` only if the default config
/// were refused).
pub fn filled_mag_calibrator(count: usize) -> Option<attitude::calibration::MagCalibrator<f32>> {
    let mut c = attitude::calibration::MagCalibrator::new(Default::default()).ok()?;
    let n = count as f32;
    for i in 0..count {
        let z = -1.0 + 2.0 * (i as f32 + 0.5) / n;
        let lon = i as f32 * 2.4;
        let r = libm::sqrtf(1.0 - z * z);
        let _ = c.push([
            20.0 + 50.0 * r * libm::cosf(lon),
            -10.0 + 50.0 * r * libm::sinf(lon),
            5.0 + 50.0 * z,
        ]);
    }
    Some(c)
}
