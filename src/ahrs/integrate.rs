//! Attitude update from the gyroscope: one step q ← q ⊗ Δq.
//!
//! The attitude obeys q̇ = ½·q ⊗ (0, ω), ω the body (sensor-frame) rate in rad/s. Each method
//! below takes the rate samples it needs, returns the new attitude as a [`UnitQuaternion`], and
//! returns `Err` (never NaN) when an input is not finite or the result overflows; the caller
//! then keeps the last good attitude. The input q need not be unit (the step normalizes), so a
//! `&UnitQuaternion` is passed as it is (it derefs to `&Quaternion`).
//!
//! With another backend, each step is a method of the view [`WithMath`] under the same name:
//! `q.with_math::<M>().first_order(gyro_rad_s, dt_s)` for a [`Quaternion`] `q`
//! (`u.into_inner().with_math::<M>()` for a [`UnitQuaternion`] `u`), and
//! `WithMath::<UnitQuaternion<F>, M>::from_rotation_vector_rad(phi_rad)` for the rotation of one
//! rotation vector ([`UnitQuaternion::from_rotation_vector_rad`], the core's exponential map,
//! which [`exponential`] and [`delta_angle`] apply);
//! [`ConingIntegrator`] takes the backend as a type parameter, like the filters.
//!
//! | method | rate samples per step | global error, ω varying | ω constant over the step | cost per step |
//! |---|---|---|---|---|
//! | [`first_order`] | ω(t) | O(dt) | O(dt²) (normalizing fixes the axis; the angle is 2·atan(θ/2) for θ) | 1 product, 1 sqrt |
//! | [`rk2`] (Heun) | ω(t), ω(t+dt) | O(dt²) | O(dt²) | 2 products, 1 sqrt |
//! | [`rk4`] | ω(t), ω(t+dt/2), ω(t+dt) | O(dt⁴) | O(dt⁴) | 4 products, 1 sqrt |
//! | [`exponential`] | one ω (use the mid-step rate) | O(dt²) with ω(t+dt/2), O(dt) with ω(t) | exact (rounding only) | 1 product, 1 sqrt; a 4-term series below 0.5 rad per step in f32 (0.017 rad in f64), 1 sin_cos above |
//! | [`delta_angle`] | Δθ = ∫ω dt | O(dt²) (the coning term is lost) | exact | as `exponential` |
//! | [`ConingIntegrator`] | Δθ per sample | O(dt³) | exact | as `delta_angle` + 1 cross product |
//! | [`two_sample_rotation_vector`] + [`delta_angle`] | Δθ₁, Δθ₂ per step of two samples | O(dt⁴) | exact | as `delta_angle` + 1 cross product per two samples |
//!
//! A "product" is one quaternion-by-pure-quaternion product, 12 multiplications and 12
//! additions; every method ends with one normalization (1 sqrt, 1 division, 8 multiplications).
//! "Global error" is the attitude error after a fixed time T as dt shrinks; the integration
//! tests measure each order by halving dt.
//!
//! Δθ input: many gyros (and every gyro whose samples are averaged over the sample period)
//! deliver the integral of ω over the period rather than its value at an instant. Composing the
//! per-sample rotations loses the non-commutativity of rotations inside the period: under
//! *coning* motion (the rate vector itself rotating) this is a systematic drift, not noise.
//! [`two_sample_rotation_vector`] and [`ConingIntegrator`] add the classic correction
//! (Bortz's rotation-vector equation, truncated: φ = Δθ₁ + Δθ₂ + ⅔·Δθ₁ × Δθ₂ over two samples,
//! or φₖ = Δθₖ + 1/12·Δθₖ₋₁ × Δθₖ per sample).

use core::marker::PhantomData;

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

/// ½·q ⊗ (0, ω): the quaternion rate for the body rate ω.
#[inline]
fn rate<F: Real>(q: &Quaternion<F>, w: [F; 3]) -> Quaternion<F> {
    let h = F::HALF;
    let (wx, wy, wz) = (w[0] * h, w[1] * h, w[2] * h);
    Quaternion::new(
        -q.q1 * wx - q.q2 * wy - q.q3 * wz,
        q.q0 * wx + q.q2 * wz - q.q3 * wy,
        q.q0 * wy - q.q1 * wz + q.q3 * wx,
        q.q0 * wz + q.q1 * wy - q.q2 * wx,
    )
}

/// q + s·d.
#[inline]
fn add_scaled<F: Real>(q: &Quaternion<F>, d: &Quaternion<F>, s: F) -> Quaternion<F> {
    Quaternion::new(
        q.q0 + d.q0 * s,
        q.q1 + d.q1 * s,
        q.q2 + d.q2 * s,
        q.q3 + d.q3 * s,
    )
}

/// First-order (Euler) step q + ½·q ⊗ (0, ω)·dt, normalized: what the x-io, ANO and Betaflight
/// codes do. First order in dt for a varying rate; for a rate constant over the step the
/// normalization makes the axis exact and the angle 2·atan(|ω|dt/2) instead of |ω|dt
/// (error (|ω|dt)³/12 per step).
///
/// ```
/// use attitude::{ahrs::integrate, UnitQuaternion};
/// let q = integrate::first_order(&UnitQuaternion::<f64>::IDENTITY, [0.0, 0.0, 1.0], 0.001).unwrap();
/// // 2·atan(0.0005) instead of 0.001: (0.001)³/12 short.
/// assert!((q.angle_to(&UnitQuaternion::IDENTITY) - 0.001).abs() < 1e-10);
/// ```
#[inline(always)]
pub fn first_order<F: Real>(
    q: &Quaternion<F>,
    gyro_rad_s: [F; 3],
    dt_s: F,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<F::DefaultMath>()
        .first_order(gyro_rad_s, dt_s)
}

/// Second-order Runge–Kutta (Heun) step with the rates at the start and at the end of the step,
/// normalized. Pass the same rate twice when only one sample is known (then it is the
/// second-order Taylor step).
#[inline(always)]
pub fn rk2<F: Real>(
    q: &Quaternion<F>,
    gyro_start_rad_s: [F; 3],
    gyro_end_rad_s: [F; 3],
    dt_s: F,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<F::DefaultMath>()
        .rk2(gyro_start_rad_s, gyro_end_rad_s, dt_s)
}

/// Classic fourth-order Runge–Kutta step with the rates at the start, the middle and the end of
/// the step, normalized. Fourth order only when the middle rate is really measured there
/// (e.g. take steps over two gyro samples); interpolating it gives second order.
#[inline(always)]
pub fn rk4<F: Real>(
    q: &Quaternion<F>,
    gyro_start_rad_s: [F; 3],
    gyro_mid_rad_s: [F; 3],
    gyro_end_rad_s: [F; 3],
    dt_s: F,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<F::DefaultMath>()
        .rk4(gyro_start_rad_s, gyro_mid_rad_s, gyro_end_rad_s, dt_s)
}

/// The exact step for a rate constant over the step: q ⊗ exp(ω·dt/2), normalized. With the
/// rate at mid-step it is second order for a varying rate.
///
/// ```
/// use attitude::{ahrs::integrate, UnitQuaternion};
/// // 90°/s about z for one second, in one step: exactly 90°.
/// let w = core::f64::consts::FRAC_PI_2;
/// let q = integrate::exponential(&UnitQuaternion::<f64>::IDENTITY, [0.0, 0.0, w], 1.0).unwrap();
/// let exact = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], w);
/// assert!(q.angle_to(&exact) < 1e-15);
/// ```
#[inline(always)]
pub fn exponential<F: Real>(
    q: &Quaternion<F>,
    gyro_rad_s: [F; 3],
    dt_s: F,
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<F::DefaultMath>()
        .exponential(gyro_rad_s, dt_s)
}

/// One step from an incremental angle Δθ = ∫ω dt over the sample (rad, sensor frame):
/// q ⊗ exp(Δθ/2), normalized. Exact when the rate axis is fixed during the sample; under
/// coning use [`ConingIntegrator`].
#[inline(always)]
pub fn delta_angle<F: Real>(
    q: &Quaternion<F>,
    delta_theta_rad: [F; 3],
) -> Result<UnitQuaternion<F>, AttitudeError> {
    q.with_math::<F::DefaultMath>().delta_angle(delta_theta_rad)
}

impl<F: Real, M: Math<F>> WithMath<Quaternion<F>, M> {
    /// As [`first_order`], with the backend `M`.
    #[inline]
    pub fn first_order(
        self,
        gyro_rad_s: [F; 3],
        dt_s: F,
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        let q = self.get();
        add_scaled(q, &rate(q, gyro_rad_s), dt_s)
            .with_math::<M>()
            .try_normalize()
    }

    /// As [`rk2`], with the backend `M`.
    pub fn rk2(
        self,
        gyro_start_rad_s: [F; 3],
        gyro_end_rad_s: [F; 3],
        dt_s: F,
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        let q = self.get();
        let k1 = rate(q, gyro_start_rad_s);
        let k2 = rate(&add_scaled(q, &k1, dt_s), gyro_end_rad_s);
        let half_dt = dt_s * F::HALF;
        add_scaled(&add_scaled(q, &k1, half_dt), &k2, half_dt)
            .with_math::<M>()
            .try_normalize()
    }

    /// As [`rk4`], with the backend `M`.
    pub fn rk4(
        self,
        gyro_start_rad_s: [F; 3],
        gyro_mid_rad_s: [F; 3],
        gyro_end_rad_s: [F; 3],
        dt_s: F,
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        let q = self.get();
        let half_dt = dt_s * F::HALF;
        let k1 = rate(q, gyro_start_rad_s);
        let k2 = rate(&add_scaled(q, &k1, half_dt), gyro_mid_rad_s);
        let k3 = rate(&add_scaled(q, &k2, half_dt), gyro_mid_rad_s);
        let k4 = rate(&add_scaled(q, &k3, dt_s), gyro_end_rad_s);
        let sixth_dt = dt_s / F::from_u32(6);
        let third_dt = dt_s / F::from_u32(3);
        let q = add_scaled(q, &k1, sixth_dt);
        let q = add_scaled(&q, &k2, third_dt);
        let q = add_scaled(&q, &k3, third_dt);
        add_scaled(&q, &k4, sixth_dt)
            .with_math::<M>()
            .try_normalize()
    }

    /// As [`exponential`], with the backend `M`.
    #[inline]
    pub fn exponential(
        self,
        gyro_rad_s: [F; 3],
        dt_s: F,
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        self.delta_angle(vec3::scale(gyro_rad_s, dt_s))
    }

    /// As [`delta_angle`], with the backend `M`.
    pub fn delta_angle(self, delta_theta_rad: [F; 3]) -> Result<UnitQuaternion<F>, AttitudeError> {
        if !vec3::is_finite(delta_theta_rad) {
            return Err(AttitudeError::NonFinite);
        }
        let dq = WithMath::<UnitQuaternion<F>, M>::rotation_vector_to_quaternion(delta_theta_rad)?;
        (*self.get() * *dq).with_math::<M>().try_normalize()
    }
}

/// The rotation vector over two consecutive samples with the two-sample coning correction:
/// φ = Δθ₁ + Δθ₂ + ⅔·Δθ₁ × Δθ₂ (Δθ₁ the earlier), the classic cure for coning drift. The
/// cross term is the rotation-vector (Bortz) correction for a rate varying linearly across
/// the pair; for a smooth rate the attitude error is fourth order in the sample period
/// (measured in the tests: halving dt divides it by 16).
#[must_use]
pub fn two_sample_rotation_vector<F: Real>(
    delta_theta_1_rad: [F; 3],
    delta_theta_2_rad: [F; 3],
) -> [F; 3] {
    let coning = vec3::cross(delta_theta_1_rad, delta_theta_2_rad);
    let two_thirds = F::TWO / F::from_u32(3);
    vec3::add(
        vec3::add(delta_theta_1_rad, delta_theta_2_rad),
        vec3::scale(coning, two_thirds),
    )
}

/// Integrates incremental angles one sample at a time with the previous-sample coning
/// correction φₖ = Δθₖ + 1/12·Δθₖ₋₁ × Δθₖ (the first sample, and the one after a rejected
/// sample, is taken uncorrected). Third order in the sample period for a smooth rate (halving
/// dt divides the error by 8), against second order without the correction.
///
/// The math backend is the type parameter `M` (the scalar type's default unless given).
///
/// ```
/// use attitude::{ahrs::integrate::ConingIntegrator, UnitQuaternion};
/// let mut coning: ConingIntegrator<f64> = ConingIntegrator::new();
/// let mut q = UnitQuaternion::IDENTITY;
/// for _ in 0..100 {
///     q = coning.step(&q, [0.0, 0.0, 0.01]).unwrap(); // a fixed axis: no correction
/// }
/// assert!((q.angle_to(&UnitQuaternion::IDENTITY) - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConingIntegrator<F: Real, M: Math<F> = <F as Real>::DefaultMath> {
    previous_rad: Option<[F; 3]>,
    math: PhantomData<M>,
}

impl<F: Real, M: Math<F>> Default for ConingIntegrator<F, M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<F: Real, M: Math<F>> ConingIntegrator<F, M> {
    /// No previous sample yet.
    pub const fn new() -> Self {
        Self {
            previous_rad: None,
            math: PhantomData,
        }
    }

    /// Forgets the previous sample (after a gap in the data).
    pub fn reset(&mut self) {
        self.previous_rad = None;
    }

    /// q ⊗ exp(φₖ/2) for this sample's Δθ, normalized. On `Err` (non-finite Δθ or q) the
    /// previous sample is forgotten and the caller keeps its q.
    pub fn step(
        &mut self,
        q: &Quaternion<F>,
        delta_theta_rad: [F; 3],
    ) -> Result<UnitQuaternion<F>, AttitudeError> {
        let phi = match self.previous_rad {
            Some(prev) => vec3::add(
                delta_theta_rad,
                vec3::scale(vec3::cross(prev, delta_theta_rad), F::ONE / F::from_u32(12)),
            ),
            None => delta_theta_rad,
        };
        match q.with_math::<M>().delta_angle(phi) {
            Ok(next) => {
                self.previous_rad = Some(delta_theta_rad);
                Ok(next)
            }
            Err(e) => {
                self.previous_rad = None;
                Err(e)
            }
        }
    }
}
