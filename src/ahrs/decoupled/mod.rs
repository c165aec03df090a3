//! A decoupled orientation filter: gyro strapdown integration, an inclination correction from
//! the accelerometer low-pass filtered in an almost-inertial frame, a separate heading
//! correction from the magnetometer with disturbance rejection, and gyro bias estimation at
//! rest.
//!
//! The design follows the ideas that make VQF (Laidig & Seel, "VQF: Highly accurate IMU
//! orientation estimation with bias estimation and magnetic disturbance rejection",
//! Information Fusion 91, 2023) accurate; this is an independent, simpler implementation.
//!
//! The estimate is the product of three rotations, each owned by one sensor:
//!
//! q = Rz(δ) ⊗ q_inc ⊗ q_gyr
//!
//! - `q_gyr`: the gyro (minus the bias estimate) integrated with the exact exponential map. Its
//!   reference frame, the *gyro frame*, is almost inertial: it drifts only with the bias error.
//! - `q_inc`: the smallest rotation that turns the low-passed accelerometer, expressed in the
//!   gyro frame, straight up. In that frame gravity is constant and the linear acceleration
//!   is the derivative of a bounded velocity, so a low-pass (two first-order stages, together
//!   `tau_acc_s`) removes it, while the attitude changes themselves never pass through the
//!   filter: there is no lag from fast rotation, unlike a low-pass in the sensor frame.
//! - `Rz(δ)`: a rotation about the vertical only. The magnetometer, rotated into the
//!   inclination-corrected frame, gives the heading error; δ follows it with the time constant
//!   `tau_mag_s`, so the magnetometer can never tilt the estimate.
//!
//! Around them:
//!
//! - *Gyro bias*: learned only while the sensor rests (gyro and accelerometer steady for
//!   `rest_min_s`), where the gyro reads nothing but its bias; it is subtracted before
//!   integration and clipped to `bias_max_rad_s`.
//! - *Magnetic gate*: the field's norm and dip angle are compared with a reference learned
//!   while undisturbed; a sample that differs by more than `mag_norm_rel` or `mag_dip_rad`
//!   does not touch the heading (see `mag_new_s` for how a new field is adopted).
//! - *Start*: every low-pass starts as a running mean (gain max(k, 1/(n+1)) for its n-th
//!   sample), so the first seconds average the data instead of trusting the first sample,
//!   and calling [`update`](AttitudeFilter::update) without
//!   [`initialize`](AttitudeFilter::initialize) starts from the first sample.
//!
//! Firmware use: build once with [`DecoupledFilter::new`] (parameters are checked there), call
//! `update(gyro_rad_s, accel_m_s2, Some(mag) or None, dt_s)` every sample and read
//! `quaternion()` (sensor relative to ENU; see the [`ahrs`](super) module for NED/NWU). The
//! struct is `Copy`, holds no pointers and allocates nothing: 224 bytes in `f32`, parameters
//! included.
//!
//! Bad samples: a non-finite gyro or one above 100 rad/s, or a dt that is not finite, ≤ 0 or
//! above `max_dt_s`, rejects the whole sample (state unchanged, [`UpdateOutcome::Rejected`]).
//! A non-finite, zero or impossibly large (> 1000 m/s²) accelerometer is skipped (gyro
//! integrated, inclination kept); a non-finite or zero magnetometer, or one the disturbance
//! gate refuses, leaves the heading to the gyro ([`UpdateOutcome::GyroOnly`]). The state can
//! never become NaN.

mod mag_gate;
mod params;
mod rest;
mod vec3;

pub use params::DecoupledParams;

use super::{AttitudeFilter, ConfigError, UpdateOutcome};
use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;
use mag_gate::MagGate;
use rest::RestBias;
use vec3::{
    dot, is_finite3, lowpass, lowpass_gain, norm, renormalize, small_sin_cos, sub, tilt_to_up, V3,
};

/// Below this norm (m/s², or the magnetometer's unit) a vector has no usable direction.
const MIN_VECTOR_NORM: f64 = 1e-6;
/// Gyro readings above this rate (≈ 5700 °/s, beyond the range of any MEMS gyro) are not a
/// measurement: the sample is rejected rather than integrated.
const MAX_GYRO_RAD_S: f64 = 100.0;
/// Accelerometer readings above this (≈ 100 g, beyond any MEMS accelerometer's range) are
/// skipped, so that one corrupt sample cannot dominate the low-pass state for minutes.
const MAX_ACC_M_S2: f64 = 1000.0;
/// 1 g, m/s².
const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;

/// The decoupled inclination/heading filter (see the [module documentation](self)).
///
/// ```
/// use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
/// let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
/// f.initialize([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0])).unwrap();
/// for _ in 0..100 {
///     f.update([0.0, 0.0, 0.0], [0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]), 0.01);
/// }
/// let q = f.quaternion(); // flat, facing north: the identity relative to ENU
/// assert!((q.q0.abs() - 1.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct DecoupledFilter<F: Real, M: Math<F> = <F as Real>::DefaultMath> {
    params: DecoupledParams<F>,
    q_gyr: Quaternion<F>,
    /// First and second low-pass stage of the accelerometer in the gyro frame.
    acc_lp1_m_s2: V3<F>,
    acc_lp2_m_s2: V3<F>,
    acc_samples: u32,
    q_inc: Quaternion<F>,
    /// Rz(δ) as (cos δ/2, sin δ/2): kept as a unit pair rather than an angle, so that neither
    /// applying nor correcting it needs a sin/cos call in steady state.
    heading_half: [F; 2],
    mag_samples: u32,
    rest: RestBias<F>,
    mag_gate: MagGate<F>,
    estimate: Quaternion<F>,
    _math: core::marker::PhantomData<M>,
}

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// A filter with the given parameters, or the first invalid one.
    pub fn new(params: DecoupledParams<F>) -> Result<Self, ConfigError> {
        params.validate()?;
        Ok(Self {
            params,
            q_gyr: Quaternion::IDENTITY,
            acc_lp1_m_s2: [F::ZERO; 3],
            acc_lp2_m_s2: [F::ZERO; 3],
            acc_samples: 0,
            q_inc: Quaternion::IDENTITY,
            heading_half: [F::ONE, F::ZERO],
            mag_samples: 0,
            rest: RestBias::new(),
            mag_gate: MagGate::new(),
            estimate: Quaternion::IDENTITY,
            _math: core::marker::PhantomData,
        })
    }

    /// The parameters in use.
    pub fn params(&self) -> &DecoupledParams<F> {
        &self.params
    }

    /// The current gyro bias estimate (sensor frame, rad/s), subtracted before integration.
    pub fn gyro_bias_rad_s(&self) -> [F; 3] {
        self.rest.bias_rad_s
    }

    /// `true` while the rest detector holds the sensor still (the bias is being learned).
    pub fn at_rest(&self) -> bool {
        self.rest.at_rest(&self.params)
    }

    /// A usable direction vector: finite, with a finite norm (no overflow in the squares)
    /// that is not (almost) zero.
    fn usable(v: V3<F>) -> bool {
        let n = norm::<F, M>(v);
        is_finite3(v) && n.is_finite() && n > F::from_f64(MIN_VECTOR_NORM)
    }

    /// The gain of a first-order filter, raised to 1/(n+1) for the first samples so that the
    /// filter starts as a running mean of what it has seen and needs no separate
    /// initialisation phase.
    fn startup_gain(tau_s: F, dt_s: F, samples: u32) -> F {
        let n = F::from_u32(samples) + F::ONE;
        lowpass_gain(tau_s, dt_s).max(F::ONE / n)
    }

    fn feed_accelerometer(&mut self, acc_m_s2: V3<F>, dt_s: F) {
        let acc_gyr = self.q_gyr.rotate_body_to_nav(acc_m_s2);
        // Two equal stages of half the time constant: critically damped, no overshoot, and
        // -40 dB/decade against the oscillating accelerations of hand-held or vehicle motion.
        let k = Self::startup_gain(self.params.tau_acc_s * F::HALF, dt_s, self.acc_samples);
        lowpass(&mut self.acc_lp1_m_s2, acc_gyr, k);
        let stage1 = self.acc_lp1_m_s2;
        lowpass(&mut self.acc_lp2_m_s2, stage1, k);
        self.acc_samples = self.acc_samples.saturating_add(1);

        let n = norm::<F, M>(self.acc_lp2_m_s2);
        if n > F::from_f64(MIN_VECTOR_NORM) && n.is_finite() {
            let r = F::ONE / n;
            let v = self.acc_lp2_m_s2;
            self.q_inc = tilt_to_up::<F, M>([v[0] * r, v[1] * r, v[2] * r]);
        }
    }

    /// The heading the magnetometer asks for: the angle by which the horizontal field, seen
    /// in the inclination-corrected frame, must turn about the vertical to point north (+y).
    fn feed_magnetometer(&mut self, mag: V3<F>, rate_rad_s: F, dt_s: F) -> bool {
        let mag_nav = (self.q_inc * self.q_gyr).rotate_body_to_nav(mag);
        if !self
            .mag_gate
            .accept::<M>(mag_nav, rate_rad_s, dt_s, &self.params)
        {
            return false;
        }
        let horizontal2 = mag_nav[0] * mag_nav[0] + mag_nav[1] * mag_nav[1];
        if !horizontal2.is_finite() || horizontal2 <= F::ZERO {
            return false;
        }
        // The field as the full estimate sees it: turned by the current heading δ. Its
        // bearing (clockwise from north) is the heading error, already within ±π.
        let [c, s] = self.heading_half;
        let (cos_d, sin_d) = (c * c - s * s, F::TWO * c * s);
        let east = cos_d * mag_nav[0] - sin_d * mag_nav[1];
        let north = sin_d * mag_nav[0] + cos_d * mag_nav[1];
        let error_rad = M::atan2(east, north);
        let k = Self::startup_gain(self.params.tau_mag_s, dt_s, self.mag_samples);
        // δ += k·error, as the half-angle pair: (c, s) ⊗ (cos φ, sin φ), φ = k·error/2.
        let (sp, cp) = small_sin_cos::<F, M>(k * error_rad * F::HALF);
        let (c, s) = (c * cp - s * sp, s * cp + c * sp);
        let n = M::sqrt(c * c + s * s);
        if n.is_finite() && n > F::ZERO {
            self.heading_half = [c / n, s / n];
        }
        self.mag_samples = self.mag_samples.saturating_add(1);
        true
    }

    fn refresh_estimate(&mut self) {
        let [c, s] = self.heading_half;
        let heading = Quaternion::new(c, F::ZERO, F::ZERO, s);
        let q = heading * self.q_inc * self.q_gyr;
        self.estimate = renormalize::<F, M>(q, self.estimate);
    }
}

impl<F: Real, M: Math<F>> AttitudeFilter<F> for DecoupledFilter<F, M> {
    /// Restarts the filter (bias estimate and magnetic reference included) with tilt from
    /// `accel_m_s2` and heading from `mag`. A non-finite or zero vector is an error, and the
    /// filter is then left as it was.
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), AttitudeError> {
        for v in core::iter::once(accel_m_s2).chain(mag) {
            if !is_finite3(v) {
                return Err(AttitudeError::NonFinite);
            }
            if !Self::usable(v) {
                return Err(AttitudeError::Zero);
            }
        }
        let params = self.params;
        *self = match Self::new(params) {
            Ok(f) => f,
            Err(_) => return Err(AttitudeError::NonFinite),
        };
        // With no samples seen, the start gain is 1: the filters take these values exactly.
        // Only the direction matters; scaling it to 1 g keeps an odd first magnitude out of
        // the low-pass state.
        let r = F::from_f64(STANDARD_GRAVITY_M_S2) / norm::<F, M>(accel_m_s2);
        self.feed_accelerometer(accel_m_s2.map(|x| x * r), F::ONE);
        if let Some(m) = mag {
            self.feed_magnetometer(m, F::ZERO, F::ONE);
        }
        self.refresh_estimate();
        Ok(())
    }

    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateOutcome {
        let max_rate = F::from_f64(MAX_GYRO_RAD_S);
        if !is_finite3(gyro_rad_s)
            || dot(gyro_rad_s, gyro_rad_s) > max_rate * max_rate
            || !dt_s.is_finite()
            || dt_s <= F::ZERO
            || dt_s > self.params.max_dt_s
        {
            return UpdateOutcome::Rejected;
        }
        let max_acc = F::from_f64(MAX_ACC_M_S2);
        let acc = Some(accel_m_s2).filter(|a| Self::usable(*a) && dot(*a, *a) <= max_acc * max_acc);

        self.rest.update(gyro_rad_s, acc, dt_s, &self.params);
        let omega = sub(gyro_rad_s, self.rest.bias_rad_s);
        let theta = [omega[0] * dt_s, omega[1] * dt_s, omega[2] * dt_s];
        // Finite and bounded (|ω| ≤ 100 rad/s, dt ≤ max_dt_s), so this cannot fail; the state
        // is kept if it ever did.
        if let Ok(dq) =
            crate::WithMath::<crate::UnitQuaternion<F>, M>::rotation_vector_to_quaternion(theta)
        {
            self.q_gyr = renormalize::<F, M>(self.q_gyr * dq.into_inner(), self.q_gyr);
        }

        if let Some(a) = acc {
            self.feed_accelerometer(a, dt_s);
        }
        let mag_used = match mag.filter(|m| Self::usable(*m)) {
            Some(m) => self.feed_magnetometer(m, M::sqrt(dot(omega, omega)), dt_s),
            None => false,
        };
        self.refresh_estimate();

        if acc.is_some() && (mag.is_none() || mag_used) {
            UpdateOutcome::Corrected
        } else {
            UpdateOutcome::GyroOnly
        }
    }

    fn quaternion(&self) -> Quaternion<F> {
        self.estimate
    }
}
