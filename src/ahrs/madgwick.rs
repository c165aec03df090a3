//! Madgwick's gradient-descent orientation filter, IMU and MARG forms, written from his report
//! (S. O. H. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic
//! sensor arrays", 2010), including the factor 2 on the reference field components.
//!
//! Each step takes one normalized gradient-descent step on the misalignment of the predicted
//! and measured reference directions and blends it with the gyro rate:
//!
//! ```text
//! f_g(q) = C_n^b(q)·(0, 0, 1) − â                 gravity: predicted up − measured up
//! h = C_b^n·m̂,  b = (√(hx² + hy²), 0, hz)           the measured field turned to north (x, NWU)
//! f_b(q) = C_n^b(q)·b − m̂                          magnetometer (MARG form only)
//! ∇ = J_gᵀ f_g + J_bᵀ f_b                          gradient of ½|f|² with respect to q
//! q̇ = ½·q ⊗ (0, ω) − β·∇/|∇|
//! q ← normalize(q + q̇·dt)
//! ```
//!
//! Written out, f_b's rows contain 2·b_x and 2·b_z (the report's "2b_x", "2b_z": the factor
//! comes from the rotation matrix, e.g. T11 = 1 − 2(q2² + q3²) = 2(½ − q2² − q3²)). The
//! widely copied x-io C code, and BROAD's copy of it, assign √(hx² + hy²) itself to the
//! variable named `_2bx` (and hz to `_2bz`): its reference field has half the length of the
//! unit measurement, so the magnetometer terms of its gradient weigh half as much (the minimum
//! is the same, the balance between heading and tilt correction is not).
//! [`MadgwickConfig::halve_mag_reference`] reproduces that variant for comparison.
//!
//! β (rad/s) is the gyro error the correction can absorb: the correction turns the estimate
//! at a rate of at most β about the gradient direction.
//!
//! Frames. The report's earth frame puts magnetic north on x and up on z (north-west-up), the
//! reference field in the x–z plane: b = (√(hx² + hy²), 0, hz). The filter keeps its state
//! in that frame and reports q_ENU = Rz(+90°) ⊗ q_NWU (a crate-internal turn), exactly as
//! BROAD post-processes its copy. This is not a cosmetic choice: the report writes the rows of
//! C in the unit form (½ − q² …), which differs from the rotation matrix off the unit sphere,
//! so the gradient has a component along q that depends on where north lies in the navigation
//! frame; the normalization ∇/|∇| then turns it into a different step length. Written directly
//! in ENU (b along +y) it is a measurably different filter on BROAD's trials. Kept in NWU,
//! the halved variant reproduces BROAD's figures to the printed digits (docs/estimation.md).

use core::marker::PhantomData;

use crate::ahrs::config_error::{check_gain, ConfigError};
use crate::ahrs::heading::turn_to_heading;
use crate::ahrs::init::attitude_from_directions;
use crate::ahrs::init_error::InitError;
use crate::ahrs::phase::Phase;
use crate::ahrs::report::{GyroStatus, UpdateReport};
use crate::ahrs::sample_gate::SampleGate;
use crate::ahrs::AttitudeFilter;
use crate::error::AttitudeError;
use crate::frames::nav_turn;
use crate::math::{refined_sqrt, Math};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

/// Gain and options of a [`Madgwick`] filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MadgwickConfig<F: Real> {
    /// β, rad/s: the rate of the gradient correction. Madgwick suggests √(3/4)·(gyro error).
    pub beta: F,
    /// `false` (the default): the report's f_b with 2·b. `true`: the x-io C / BROAD variant with
    /// the reference field halved (see the module docs). Only for reproducing that code.
    pub halve_mag_reference: bool,
    /// Which samples are used (accelerometer band, longest dt).
    pub gate: SampleGate<F>,
}

impl<F: Real> MadgwickConfig<F> {
    /// The report's filter with gain `beta`, every finite nonzero accelerometer sample used (as in
    /// the classic code), dt ≤ 1 s.
    pub fn new(beta: F) -> Self {
        Self {
            beta,
            halve_mag_reference: false,
            gate: SampleGate::default(),
        }
    }

    /// `Ok` when the filter can run with this config: β finite and ≥ 0, the gate valid.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_gain("beta", self.beta)?;
        self.gate.validate()
    }
}

impl<F: Real> Default for MadgwickConfig<F> {
    /// β = 0.12 (BROAD's best common value for this filter over its 39 trials; the x-io
    /// code's default is 0.1), no accelerometer band.
    fn default() -> Self {
        Self::new(F::from_f64(0.12))
    }
}

/// β during the recovery after gyro saturation (ramped down to `beta` over
/// [`SampleGate::recovery_s`]), rad/s: the normalized gradient step then turns the estimate
/// at up to 2.5 rad/s, so a 90° inclination error left by a clipped spin is gone in ≈ 0.6 s.
const RECOVERY_BETA: f64 = 2.5;

/// Madgwick's filter: the attitude plus its [`MadgwickConfig`]; `M` is the math backend.
///
/// ```
/// use attitude::ahrs::{AttitudeFilter, Madgwick, MadgwickConfig};
/// let mut f = Madgwick::<f64>::new(MadgwickConfig::new(0.12)).unwrap();
/// // Start 90° off in heading and let the magnetometer pull it to north.
/// f.set_quaternion(attitude::UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 1.5).into_inner()).unwrap();
/// for _ in 0..20_000 {
///     f.update([0.0; 3], [0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]), 0.0035);
/// }
/// assert!(f.quaternion().angle_to(&attitude::UnitQuaternion::IDENTITY) < 1e-3);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Madgwick<F: Real, M: Math<F> = <F as Real>::DefaultMath> {
    config: MadgwickConfig<F>,
    /// The attitude relative to the report's earth frame, north-west-up (see the module docs).
    q_nwu: Quaternion<F>,
    phase: Phase<F>,
    /// `max(beta, RECOVERY_BETA)`, converted once.
    recovery_beta: F,
    _math: PhantomData<fn() -> M>,
}

impl<F: Real, M: Math<F>> Madgwick<F, M> {
    /// A filter at the identity attitude, not started, or why `config` cannot work.
    pub fn new(config: MadgwickConfig<F>) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(Self {
            config,
            q_nwu: nav_turn::enu_to_nwu(&Quaternion::IDENTITY),
            phase: Phase::new(),
            recovery_beta: config.beta.max(F::from_f64(RECOVERY_BETA)),
            _math: PhantomData,
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &MadgwickConfig<F> {
        &self.config
    }

    /// IMU form (gyro and accelerometer); bad input answered as in
    /// [`sample_gate`](crate::ahrs::sample_gate).
    pub fn update_imu(&mut self, gyro_rad_s: [F; 3], accel: [F; 3], dt_s: F) -> UpdateReport {
        self.step(gyro_rad_s, accel, None, dt_s)
    }

    /// MARG form (gyro, accelerometer, magnetometer in any unit).
    pub fn update_marg(
        &mut self,
        gyro_rad_s: [F; 3],
        accel: [F; 3],
        mag: [F; 3],
        dt_s: F,
    ) -> UpdateReport {
        self.step(gyro_rad_s, accel, Some(mag), dt_s)
    }

    fn step(
        &mut self,
        gyro_rad_s: [F; 3],
        accel: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        let c = &self.config;
        // Up is the same axis in NWU and ENU, so the gate may judge against q_nwu.
        let mut report = c.gate.judge(gyro_rad_s, accel, mag, dt_s, &self.q_nwu);
        if report.is_rejected() {
            return report;
        }
        let mut phase = self.phase;
        let mut q = self.q_nwu;
        let start_now = phase.step(&mut report, dt_s, &c.gate);
        let accel_b = report.used_accel::<F, M>(accel);
        let mag_b = report.used_mag::<F, M>(mag);
        if start_now {
            if let Some(up_b) = accel_b {
                q = nav_turn::enu_to_nwu(&attitude_from_directions::<F, M>(up_b, mag_b));
            }
        }
        let w = phase.recovery_weight(&c.gate);
        let beta = c.beta + w * (self.recovery_beta - c.beta);
        let h = F::HALF;
        let (wx, wy, wz) = (gyro_rad_s[0] * h, gyro_rad_s[1] * h, gyro_rad_s[2] * h);
        let mut q_dot = Quaternion::new(
            -q.q1 * wx - q.q2 * wy - q.q3 * wz,
            q.q0 * wx + q.q2 * wz - q.q3 * wy,
            q.q0 * wy - q.q1 * wz + q.q3 * wx,
            q.q0 * wz + q.q1 * wy - q.q2 * wx,
        );
        let grad_g = accel_b.map(|a_b| gravity_gradient(&q, a_b));
        let grad_b = mag_b.map(|m_b| field_gradient::<F, M>(&q, m_b, c.halve_mag_reference));
        let grad = match (grad_g, grad_b) {
            (Some(g), Some(b)) => Some(Quaternion::new(
                g.q0 + b.q0,
                g.q1 + b.q1,
                g.q2 + b.q2,
                g.q3 + b.q3,
            )),
            (g, b) => g.or(b),
        };
        // A zero gradient means the estimate already fits the measurement: no step.
        if let Some(Ok(step)) = grad.map(|g| g.with_math::<M>().try_normalize()) {
            q_dot = Quaternion::new(
                q_dot.q0 - beta * step.q0,
                q_dot.q1 - beta * step.q1,
                q_dot.q2 - beta * step.q2,
                q_dot.q3 - beta * step.q3,
            );
        }
        let next = Quaternion::new(
            q.q0 + q_dot.q0 * dt_s,
            q.q1 + q_dot.q1 * dt_s,
            q.q2 + q_dot.q2 * dt_s,
            q.q3 + q_dot.q3 * dt_s,
        );
        match next.with_math::<M>().try_normalize() {
            Ok(n) => {
                self.q_nwu = n.into_inner();
                self.phase = phase;
                report
            }
            Err(_) => UpdateReport::rejected(report.dt, GyroStatus::StepNotFinite),
        }
    }
}

/// J_gᵀ·f_g for the unit accelerometer direction `a` (sensor frame), as a quaternion.
fn gravity_gradient<F: Real>(q: &Quaternion<F>, a: [F; 3]) -> Quaternion<F> {
    let (q0, q1, q2, q3) = (q.q0, q.q1, q.q2, q.q3);
    let two = F::TWO;
    // Predicted up in the sensor frame (third row of C_b^n) minus the measurement.
    let f1 = two * (q1 * q3 - q0 * q2) - a[0];
    let f2 = two * (q0 * q1 + q2 * q3) - a[1];
    let f3 = two * (F::HALF - q1 * q1 - q2 * q2) - a[2];
    // Jacobian rows: ∂f1/∂q = 2(−q2, q3, −q0, q1), ∂f2/∂q = 2(q1, q0, q3, q2),
    // ∂f3/∂q = 4(0, −q1, −q2, 0).
    let four = two * two;
    Quaternion::new(
        two * (-q2 * f1 + q1 * f2),
        two * (q3 * f1 + q0 * f2) - four * q1 * f3,
        two * (-q0 * f1 + q3 * f2) - four * q2 * f3,
        two * (q1 * f1 + q2 * f2),
    )
}

/// J_bᵀ·f_b for the unit magnetometer direction `m` (sensor frame), as a quaternion; `q` is
/// relative to north-west-up, the reference field b = (b_x, 0, b_z) (eqs. 28–32 of the report).
fn field_gradient<F: Real, M: Math<F>>(q: &Quaternion<F>, m: [F; 3], halve: bool) -> Quaternion<F> {
    let (q0, q1, q2, q3) = (q.q0, q.q1, q.q2, q.q3);
    let two = F::TWO;
    let h_n = q.rotate_body_to_nav(m);
    let b_x = refined_sqrt::<F, M>(h_n[0] * h_n[0] + h_n[1] * h_n[1]);
    let b_z = h_n[2];
    // The report's 2·b_x, 2·b_z; the x-io code's variables of that name hold b itself.
    let (x2, z2) = if halve {
        (b_x, b_z)
    } else {
        (two * b_x, two * b_z)
    };
    let (x4, z4) = (two * x2, two * z2);
    // f_b = C_n^b·(b_x, 0, b_z) − m, rows of C in the report's unit form.
    let f1 = x2 * (F::HALF - q2 * q2 - q3 * q3) + z2 * (q1 * q3 - q0 * q2) - m[0];
    let f2 = x2 * (q1 * q2 - q0 * q3) + z2 * (q0 * q1 + q2 * q3) - m[1];
    let f3 = x2 * (q0 * q2 + q1 * q3) + z2 * (F::HALF - q1 * q1 - q2 * q2) - m[2];
    // Jacobian (columns q0..q3):
    // ∂f1: (−2bz q2, 2bz q3, −4bx q2 − 2bz q0, −4bx q3 + 2bz q1)
    // ∂f2: (−2bx q3 + 2bz q1, 2bx q2 + 2bz q0, 2bx q1 + 2bz q3, −2bx q0 + 2bz q2)
    // ∂f3: (2bx q2, 2bx q3 − 4bz q1, 2bx q0 − 4bz q2, 2bx q1)
    Quaternion::new(
        -z2 * q2 * f1 + (z2 * q1 - x2 * q3) * f2 + x2 * q2 * f3,
        z2 * q3 * f1 + (x2 * q2 + z2 * q0) * f2 + (x2 * q3 - z4 * q1) * f3,
        -(x4 * q2 + z2 * q0) * f1 + (x2 * q1 + z2 * q3) * f2 + (x2 * q0 - z4 * q2) * f3,
        (z2 * q1 - x4 * q3) * f1 + (z2 * q2 - x2 * q0) * f2 + x2 * q1 * f3,
    )
}

impl<F: Real, M: Math<F>> AttitudeFilter<F> for Madgwick<F, M> {
    /// Tilt and heading from the sample ([`initial_attitude`](crate::ahrs::initial_attitude),
    /// judged by this filter's gate). On error the state is unchanged.
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError> {
        let (up_b, mag_b) = self.config.gate.judge_start::<M>(accel_m_s2, mag)?;
        self.q_nwu = nav_turn::enu_to_nwu(&attitude_from_directions::<F, M>(up_b, mag_b));
        self.phase.start();
        Ok(())
    }

    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        self.step(gyro_rad_s, accel_m_s2, mag, dt_s)
    }

    fn quaternion(&self) -> UnitQuaternion<F> {
        // Every assignment to q_nwu is a normalization or its exact relabel.
        UnitQuaternion::new_unchecked(nav_turn::nwu_to_enu(&self.q_nwu))
    }

    fn reset(&mut self) {
        self.q_nwu = nav_turn::enu_to_nwu(&Quaternion::IDENTITY);
        self.phase = Phase::new();
    }

    fn set_quaternion(&mut self, q: Quaternion<F>) -> Result<(), AttitudeError> {
        self.q_nwu = nav_turn::enu_to_nwu(&q.with_math::<M>().try_normalize()?.into_inner());
        self.phase.start();
        Ok(())
    }

    fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError> {
        let q = self.quaternion();
        let turn = turn_to_heading::<F, M>(&q, heading_rad)?;
        let turned = (turn * *q).with_math::<M>().normalize_or(q);
        self.q_nwu = nav_turn::enu_to_nwu(&turned);
        Ok(())
    }

    /// Madgwick's filter estimates no gyro bias: zeros.
    fn gyro_bias_rad_s(&self) -> [F; 3] {
        [F::ZERO; 3]
    }

    fn sample_gate(&self) -> &SampleGate<F> {
        &self.config.gate
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Libm;

    /// At the true attitude the report's objective is exactly zero, so is its gradient; the
    /// halved reference leaves a residual −½·m̂ whose gradient points along q itself (it only
    /// asks to shrink |q|), which the gradient normalization then lets dilute the useful part.
    #[test]
    fn gradient_at_the_true_attitude() {
        let truth = Quaternion::<f64>::new(0.9, 0.2, -0.3, 0.25)
            .try_normalize()
            .unwrap();
        // North-west-up: the field in the x–z plane.
        let m_n = [0.37, 0.0, -0.93];
        let n = Libm::sqrt(m_n[0] * m_n[0] + m_n[2] * m_n[2]);
        let m_b = truth.rotate_nav_to_body([m_n[0] / n, 0.0, m_n[2] / n]);
        let paper = field_gradient::<f64, Libm>(&truth, m_b, false);
        assert!(paper.norm() < 1e-12, "{paper:?}");
        let halved = field_gradient::<f64, Libm>(&truth, m_b, true);
        let along_q = halved.dot(&truth);
        assert!((along_q.abs() - halved.norm()).abs() < 1e-12, "{halved:?}");
        assert!(halved.norm() > 0.01, "{}", halved.norm());
        let up_b = truth.rotate_nav_to_body([0.0, 0.0, 1.0]);
        assert!(gravity_gradient(&truth, up_b).norm() < 1e-12);
    }
}

#[cfg(test)]
mod gradient_tests {
    use super::*;
    use crate::math::Libm;

    /// ½|f|² with f written from the report (unit-form rows, NWU, b = (b_x, 0, b_z) given).
    fn objective(q: [f64; 4], a: [f64; 3], m: [f64; 3], b: (f64, f64)) -> f64 {
        let [q0, q1, q2, q3] = q;
        let (bx, bz) = b;
        let fg = [
            2.0 * (q1 * q3 - q0 * q2) - a[0],
            2.0 * (q0 * q1 + q2 * q3) - a[1],
            2.0 * (0.5 - q1 * q1 - q2 * q2) - a[2],
        ];
        let fb = [
            2.0 * bx * (0.5 - q2 * q2 - q3 * q3) + 2.0 * bz * (q1 * q3 - q0 * q2) - m[0],
            2.0 * bx * (q1 * q2 - q0 * q3) + 2.0 * bz * (q0 * q1 + q2 * q3) - m[1],
            2.0 * bx * (q0 * q2 + q1 * q3) + 2.0 * bz * (0.5 - q1 * q1 - q2 * q2) - m[2],
        ];
        0.5 * fg.iter().chain(fb.iter()).map(|f| f * f).sum::<f64>()
    }

    /// The hand-derived Jacobians against central differences of the report's objective
    /// (b held at the value the filter computes from the current q, as the report does).
    #[test]
    fn gradients_match_finite_differences() {
        let q = Quaternion::<f64>::new(0.8, -0.3, 0.4, 0.33)
            .try_normalize()
            .unwrap();
        let a = [0.2, -0.5, 0.84];
        let an = Libm::sqrt(a.iter().map(|x| x * x).sum::<f64>());
        let a = a.map(|x| x / an);
        let m = [0.3, 0.6, -0.74];
        let mn = Libm::sqrt(m.iter().map(|x| x * x).sum::<f64>());
        let m = m.map(|x| x / mn);
        let h = q.rotate_body_to_nav(m);
        let b = (Libm::sqrt(h[0] * h[0] + h[1] * h[1]), h[2]);
        let g = gravity_gradient(&q, a);
        let f = field_gradient::<f64, Libm>(&q, m, false);
        let analytic = [g.q0 + f.q0, g.q1 + f.q1, g.q2 + f.q2, g.q3 + f.q3];
        let eps = 1e-6;
        for k in 0..4 {
            let mut up = q.to_array();
            let mut down = q.to_array();
            up[k] += eps;
            down[k] -= eps;
            let numeric = (objective(up, a, m, b) - objective(down, a, m, b)) / (2.0 * eps);
            assert!(
                (numeric - analytic[k]).abs() < 1e-8,
                "{k}: {numeric} vs {}",
                analytic[k]
            );
        }
    }
}
