//! The Mahony complementary filter (explicit complementary filter on SO(3)), the estimator of
//! the ANO and Betaflight family and of the x-io `MahonyAHRS` code.
//!
//! The gyro rate is corrected by a proportional-integral feedback of the misalignment between
//! measured and predicted reference directions, then integrated:
//!
//! ```text
//! v = C_n^b·(0, 0, 1)                  predicted "up" in the sensor frame (accelerometer direction)
//! h = C_b^n·m̂,  b = (0, √(hx² + hy²), hz)   the measured field in ENU, turned to magnetic north (+y)
//! w = C_n^b·b                          predicted field direction in the sensor frame
//! e = â × v + m̂ × w                    error (rad-like: |â × v| = sin of the tilt error);
//!                                      with `mag_heading_only`, m̂ × w is replaced by its
//!                                      component along v (heading only)
//! I ← I + ki·e·dt                      integral: minus the gyro bias, rad/s (clamped)
//! ω' = ω + kp·e + I
//! q ← normalize(q + ½·q ⊗ (0, ω')·dt)
//! ```
//!
//! `kp` and `ki` are exactly Mahony's k_P and k_I with the full cross product above. The x-io C
//! code stores `twoKp = 2·Kp` but multiplies it by the *half* error, so its `Kp` is this `kp`
//! (BROAD's Kp = 0.74, Ki = 0.0012 are `kp = 0.74`, `ki = 0.0012` here).
//!
//! Mahony's paper and the x-io code write the reference field as (bx, 0, bz), north along
//! the earth x axis (a north-west-up frame). Here north is +y, so the estimate is relative to
//! ENU directly; the filter is the same up to that relabelling of the navigation frame (the
//! sensor-frame errors are identical, so results agree with BROAD's after its Rz(90°) fix-up,
//! from the same start; BROAD's own start differs, see [`initial_attitude`]).
//!
//! [`initial_attitude`]: crate::ahrs::initial_attitude

use core::marker::PhantomData;

use crate::ahrs::config_error::{check_gain, check_positive, ConfigError};
use crate::ahrs::heading::turn_to_heading;
use crate::ahrs::init::attitude_from_directions;
use crate::ahrs::init_error::InitError;
use crate::ahrs::phase::Phase;
use crate::ahrs::report::{GyroStatus, UpdateReport};
use crate::ahrs::sample_gate::SampleGate;
use crate::ahrs::AttitudeFilter;
use crate::error::AttitudeError;
use crate::math::{refined_sqrt, Math};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

/// Gains and limits of a [`Mahony`] filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MahonyConfig<F: Real> {
    /// Proportional gain k_P, rad/s per unit error (the error is ≈ the sine of the misalignment,
    /// summed over accelerometer and magnetometer). Larger: faster correction, more noise.
    pub kp: F,
    /// Integral gain k_I, rad/s² per unit error: learns the gyro bias. 0 disables the integral
    /// (and keeps it at zero, as the classic code does).
    pub ki: F,
    /// Anti-windup: each axis of the integral term is clamped to ±this, rad/s. `None`: no clamp.
    pub integral_limit_rad_s: Option<F>,
    /// Anti-windup as in Betaflight: the integral is frozen while the measured rotation rate
    /// exceeds this, rad/s (fast rotation makes the error a poor bias signal). `None`: always
    /// integrate.
    pub integral_spin_limit_rad_s: Option<F>,
    /// `true`: only the vertical component (sensor frame, along the estimated up) of the
    /// magnetometer error is fed back, so the magnetometer corrects heading and never tilt (as
    /// Betaflight does); a disturbed field then cannot tip the estimate. `false`: the full
    /// cross product, as in Mahony's paper and the x-io code.
    pub mag_heading_only: bool,
    /// Which samples are used (accelerometer band, longest dt).
    pub gate: SampleGate<F>,
}

impl<F: Real> MahonyConfig<F> {
    /// The x-io / BROAD behaviour with these gains: no accelerometer band, no clamp, no spin
    /// limit. `MahonyConfig::classic(0.74, 0.0012)` reproduces BROAD's Mahony.
    pub fn classic(kp: F, ki: F) -> Self {
        Self {
            kp,
            ki,
            integral_limit_rad_s: None,
            integral_spin_limit_rad_s: None,
            mag_heading_only: false,
            gate: SampleGate::default(),
        }
    }

    /// `Ok` when the filter can run with this config: gains finite and ≥ 0, limits finite and
    /// > 0, and the [`SampleGate`] valid.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_gain("kp", self.kp)?;
        check_gain("ki", self.ki)?;
        if let Some(l) = self.integral_limit_rad_s {
            check_positive("integral_limit_rad_s", l)?;
        }
        if let Some(l) = self.integral_spin_limit_rad_s {
            check_positive("integral_spin_limit_rad_s", l)?;
        }
        self.gate.validate()
    }
}

impl<F: Real> Default for MahonyConfig<F> {
    /// BROAD's best common gains for this filter over all 39 of its trials (kp = 0.74,
    /// ki = 0.0012), plus the anti-windup guards (integral clamped to ±0.1 rad/s, frozen above
    /// 20°/s as in Betaflight) and the magnetometer for heading only; no accelerometer band,
    /// the default [`SampleGate`] otherwise.
    ///
    /// The band is off because under sustained acceleration (BROAD's fast-translation trial) it
    /// makes the estimate worse: a large fraction of the moving samples is rejected, and the
    /// rejected stretches are integrated open-loop. Turn it on (`gate.accel_tolerance`) for vehicles whose
    /// accelerations are rare spikes rather than sustained.
    fn default() -> Self {
        Self {
            kp: F::from_f64(0.74),
            ki: F::from_f64(0.0012),
            integral_limit_rad_s: Some(F::from_f64(0.1)),
            integral_spin_limit_rad_s: Some(F::from_f64(20.0) * F::RAD_PER_DEG),
            mag_heading_only: true,
            gate: SampleGate::default(),
        }
    }
}

/// Mahony's proportional gain during the recovery after gyro saturation (ramped down to
/// `kp` over [`SampleGate::recovery_s`]): x-io Fusion's start-up gain, the same feedback
/// form, an inclination time constant of 0.1 s.
const RECOVERY_KP: f64 = 10.0;

/// The Mahony filter: state (attitude and integral term) plus its [`MahonyConfig`].
///
/// `M` is the math backend (default: the crate's default). 6-axis: [`Mahony::update_imu`];
/// 9-axis: [`Mahony::update_marg`]; or the [`AttitudeFilter`] trait.
///
/// ```
/// use attitude::ahrs::{AttitudeFilter, Mahony, MahonyConfig, AccelStatus, MagStatus};
/// let mut f = Mahony::<f32>::new(MahonyConfig::classic(0.74, 0.0012)).unwrap();
/// f.initialize([0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0])).unwrap();
/// let r = f.update([0.0, 0.0, 0.01], [0.0, 0.0, 9.81], Some([0.0, 20.0, -40.0]), 0.0035);
/// assert_eq!((r.accel, r.mag), (AccelStatus::Used, MagStatus::Used));
/// assert!(f.quaternion().angle_to(&attitude::UnitQuaternion::IDENTITY) < 1e-3);
/// // Negative gains are refused when configuring.
/// assert!(Mahony::<f32>::new(MahonyConfig::classic(-1.0, 0.0)).is_err());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Mahony<F: Real, M: Math<F> = <F as Real>::DefaultMath> {
    config: MahonyConfig<F>,
    q: UnitQuaternion<F>,
    integral_rad_s: [F; 3],
    phase: Phase<F>,
    /// `max(kp, RECOVERY_KP)`, converted once.
    recovery_kp: F,
    _math: PhantomData<fn() -> M>,
}

impl<F: Real, M: Math<F>> Mahony<F, M> {
    /// A filter at the identity attitude with a zero integral, not started, or why `config`
    /// cannot work.
    pub fn new(config: MahonyConfig<F>) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(Self {
            config,
            q: UnitQuaternion::IDENTITY,
            integral_rad_s: [F::ZERO; 3],
            phase: Phase::new(),
            recovery_kp: config.kp.max(F::from_f64(RECOVERY_KP)),
            _math: PhantomData,
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &MahonyConfig<F> {
        &self.config
    }

    /// The integral feedback term I, rad/s: the filter's estimate of minus the gyro bias.
    pub fn integral_rad_s(&self) -> [F; 3] {
        self.integral_rad_s
    }

    /// 6-axis update (gyro and accelerometer): see [`sample_gate`](crate::ahrs::sample_gate)
    /// for the answer to bad input.
    pub fn update_imu(&mut self, gyro_rad_s: [F; 3], accel: [F; 3], dt_s: F) -> UpdateReport {
        self.step(gyro_rad_s, accel, None, dt_s)
    }

    /// 9-axis update (gyro, accelerometer, magnetometer in any unit).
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
        let mut report = c.gate.judge(gyro_rad_s, accel, mag, dt_s, &self.q);
        if report.is_rejected() {
            return report;
        }
        // Work on copies: a step that turns out not finite leaves everything as it was.
        let mut phase = self.phase;
        let mut q = self.q;
        let mut integral = self.integral_rad_s;
        let start_now = phase.step(&mut report, dt_s, &c.gate);
        let accel_b = report.used_accel::<F, M>(accel);
        let mag_b = report.used_mag::<F, M>(mag);
        if start_now {
            if let Some(up_b) = accel_b {
                q = attitude_from_directions::<F, M>(up_b, mag_b);
                integral = [F::ZERO; 3];
            }
        }
        let w = phase.recovery_weight(&c.gate);
        let kp = c.kp + w * (self.recovery_kp - c.kp);
        let mut proportional = [F::ZERO; 3];
        if accel_b.is_some() || mag_b.is_some() {
            let e = error_vector::<F, M>(&q, accel_b, mag_b, c.mag_heading_only);
            if c.ki > F::ZERO {
                let spinning = match c.integral_spin_limit_rad_s {
                    Some(limit) => vec3::dot(gyro_rad_s, gyro_rad_s) > limit * limit,
                    None => false,
                };
                // While recovering the error is the attitude the clipped gyro lost, not bias.
                if !spinning && w == F::ZERO {
                    integral = vec3::add(integral, vec3::scale(e, c.ki * dt_s));
                    if let Some(l) = c.integral_limit_rad_s {
                        integral = integral.map(|i| i.max(-l).min(l));
                    }
                }
            } else {
                integral = [F::ZERO; 3];
            }
            proportional = vec3::scale(e, kp);
        }
        // The integral (the bias estimate) keeps compensating the gyro while the accelerometer
        // is rejected; the classic code drops it then, which lets the bias back in.
        let omega = vec3::add(vec3::add(gyro_rad_s, integral), proportional);
        match q.into_inner().with_math::<M>().first_order(omega, dt_s) {
            Ok(next) if vec3::is_finite(integral) => {
                self.q = next;
                self.integral_rad_s = integral;
                self.phase = phase;
                report
            }
            _ => UpdateReport::rejected(report.dt, GyroStatus::StepNotFinite),
        }
    }
}

/// e = â × v + m̂ × w (see the module docs), sensor frame; each term only for a sensor given.
fn error_vector<F: Real, M: Math<F>>(
    q: &Quaternion<F>,
    accel_b: Option<[F; 3]>,
    mag_b: Option<[F; 3]>,
    mag_heading_only: bool,
) -> [F; 3] {
    let up_b = vec3::up_in_sensor(q);
    let mut e = match accel_b {
        Some(a_b) => vec3::cross(a_b, up_b),
        None => [F::ZERO; 3],
    };
    if let Some(m_b) = mag_b {
        let h_n = q.rotate_body_to_nav(m_b);
        // The measured field turned about the vertical onto magnetic north (+y in ENU): only
        // its horizontal direction carries heading, its dip is taken as measured.
        let north = refined_sqrt::<F, M>(h_n[0] * h_n[0] + h_n[1] * h_n[1]);
        let w_b = q.rotate_nav_to_body([F::ZERO, north, h_n[2]]);
        let e_mag = vec3::cross(m_b, w_b);
        let e_mag = if mag_heading_only {
            // up_b is a unit vector (q is kept normalized): keep the part about the vertical.
            vec3::scale(up_b, vec3::dot(e_mag, up_b))
        } else {
            e_mag
        };
        e = vec3::add(e, e_mag);
    }
    e
}

impl<F: Real, M: Math<F>> AttitudeFilter<F> for Mahony<F, M> {
    /// Tilt and heading from the sample ([`initial_attitude`](crate::ahrs::initial_attitude),
    /// judged by this filter's gate); clears the integral. On error the state is unchanged.
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError> {
        let (up_b, mag_b) = self.config.gate.judge_start::<M>(accel_m_s2, mag)?;
        self.q = attitude_from_directions::<F, M>(up_b, mag_b);
        self.integral_rad_s = [F::ZERO; 3];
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
        self.q
    }

    fn reset(&mut self) {
        self.q = UnitQuaternion::IDENTITY;
        self.integral_rad_s = [F::ZERO; 3];
        self.phase = Phase::new();
    }

    /// Keeps the integral (the bias estimate).
    fn set_quaternion(&mut self, q: Quaternion<F>) -> Result<(), AttitudeError> {
        self.q = q.with_math::<M>().try_normalize()?;
        self.phase.start();
        Ok(())
    }

    fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError> {
        let turn = turn_to_heading::<F, M>(&self.q, heading_rad)?;
        self.q = (turn * *self.q).with_math::<M>().normalize_or(self.q);
        Ok(())
    }

    /// Minus the integral term.
    fn gyro_bias_rad_s(&self) -> [F; 3] {
        self.integral_rad_s.map(|i| -i)
    }

    fn sample_gate(&self) -> &SampleGate<F> {
        &self.config.gate
    }
}
