//! The filters the example can run, by name, with `--param KEY=VALUE` overrides.

use attitude::ahrs::{
    AttitudeFilter, DecoupledFilter, DecoupledParams, InitError, Madgwick, MadgwickConfig, Mahony,
    MahonyConfig, SampleGate, UpdateReport,
};
use attitude::{AttitudeError, Math, Quaternion, Real, UnitQuaternion};

/// The filter run when `--filter` is not given: the one this crate recommends.
pub const RECOMMENDED: &str = "decoupled";

/// Every filter name with its parameters and defaults, for `--help`.
pub const HELP: &str = "\
  decoupled  (recommended) inclination from the accelerometer low-passed in an almost-inertial
             frame, heading from the magnetometer with disturbance rejection, gyro bias at rest
             and in motion.
             params: tau_acc_s=3 adaptive_acc=1 tau_acc_max_s=20 tau_mag_s=9 rest_gyro_deg_s=2
                     rest_acc_m_s2=0.5 rest_min_s=1.5 tau_bias_s=3 bias_max_deg_s=2 mag_norm_rel=0.1 mag_dip_deg=10 mag_new_s=20
                     mag_new_first_s=5 mag_min_undisturbed_s=0.5 mag_max_rejection_s=60
                     mag_fallback_gain=0.5
                     mag_new_gyro_deg_s=20 tau_mag_ref_s=30 max_dt_s=0.5
             switches (1 on, 0 off): bias_at_rest=1 bias_in_motion=1 reject_disturbances=1
                     learn_sensor_offset=1
  mahony     the x-io Mahony complementary filter as BROAD ran it (no accelerometer gate, no
             integral clamp). params: kp=0.74 ki=0.0012 (BROAD's reference parameters)
  madgwick   Madgwick's gradient-descent filter with the paper's reference field (2·bx, 2·bz).
             params: beta=0.12 (BROAD's reference), halve_mag_reference=0 (1: BROAD's copy)";

/// A filter name and its parameter overrides, checked when the filter is built.
#[derive(Clone, Debug, PartialEq)]
pub struct FilterSpec {
    /// The filter's name.
    pub name: String,
    /// `KEY=VALUE` overrides in command-line order.
    pub params: Vec<(String, f64)>,
}

/// Builds the filter, or says which name or parameter is wrong.
pub fn build<F: Real, M: Math<F> + 'static>(
    spec: &FilterSpec,
) -> Result<Box<dyn AttitudeFilter<F>>, String> {
    match spec.name.as_str() {
        "decoupled" => build_decoupled::<F, M>(&spec.params),
        "mahony" => build_mahony::<F, M>(&spec.params),
        "madgwick" => build_madgwick::<F, M>(&spec.params),
        other => Err(format!(
            "unknown filter `{other}` (known: {})",
            names().join(", ")
        )),
    }
}

/// The known filter names.
pub fn names() -> Vec<&'static str> {
    vec!["decoupled", "mahony", "madgwick"]
}

fn build_decoupled<F: Real, M: Math<F> + 'static>(
    params: &[(String, f64)],
) -> Result<Box<dyn AttitudeFilter<F>>, String> {
    let mut p = DecoupledParams::<F>::default();
    for (key, value) in params {
        let v = F::from_f64(*value);
        let deg = F::from_f64(value.to_radians());
        match key.as_str() {
            "tau_acc_s" => p.inclination.tau_acc_s = v,
            "adaptive_acc" => p.inclination.adaptive = *value != 0.0,
            "tau_acc_max_s" => p.inclination.tau_acc_max_s = v,
            "tau_mag_s" => p.heading.tau_mag_s = v,
            "rest_gyro_deg_s" => p.bias.rest_gyro_rad_s = deg,
            "rest_acc_m_s2" => p.bias.rest_acc_m_s2 = v,
            "rest_min_s" => p.bias.rest_min_s = v,
            "tau_bias_s" => p.bias.tau_bias_s = v,
            "bias_max_deg_s" => p.bias.bias_max_rad_s = deg,
            "mag_norm_rel" => p.heading.mag_norm_rel = v,
            "mag_dip_deg" => p.heading.mag_dip_rad = deg,
            "mag_new_s" => p.heading.mag_new_s = v,
            "mag_new_first_s" => p.heading.mag_new_first_s = v,
            "mag_min_undisturbed_s" => p.heading.mag_min_undisturbed_s = v,
            "mag_max_rejection_s" => p.heading.mag_max_rejection_s = v,
            "mag_fallback_gain" => p.heading.mag_fallback_gain = v,
            "mag_new_gyro_deg_s" => p.heading.mag_new_gyro_rad_s = deg,
            "tau_mag_ref_s" => p.heading.tau_mag_ref_s = v,
            "bias_at_rest" => p.bias.at_rest = *value != 0.0,
            "bias_in_motion" => p.bias.in_motion = *value != 0.0,
            "reject_disturbances" => p.heading.reject_disturbances = *value != 0.0,
            "learn_sensor_offset" => p.heading.learn_sensor_offset = *value != 0.0,
            "max_dt_s" => p.gate.max_dt_s = v,
            _ => return Err(unknown_param("decoupled", key)),
        }
    }
    let f = DecoupledFilter::<F, M>::new(p).map_err(|e| format!("decoupled: {e}"))?;
    Ok(Box::new(f))
}

fn build_mahony<F: Real, M: Math<F> + 'static>(
    params: &[(String, f64)],
) -> Result<Box<dyn AttitudeFilter<F>>, String> {
    let (mut kp, mut ki) = (0.74, 0.0012);
    for (key, value) in params {
        match key.as_str() {
            "kp" => kp = *value,
            "ki" => ki = *value,
            _ => return Err(unknown_param("mahony", key)),
        }
    }
    let config = MahonyConfig::classic(F::from_f64(kp), F::from_f64(ki));
    let f = Mahony::<F, M>::new(config).map_err(|e| format!("mahony: {e}"))?;
    Ok(Box::new(f))
}

fn build_madgwick<F: Real, M: Math<F> + 'static>(
    params: &[(String, f64)],
) -> Result<Box<dyn AttitudeFilter<F>>, String> {
    let mut config = MadgwickConfig::new(F::from_f64(0.12));
    for (key, value) in params {
        match key.as_str() {
            "beta" => config.beta = F::from_f64(*value),
            "halve_mag_reference" => {
                config.halve_mag_reference = if *value == 0.0 {
                    false
                } else if *value == 1.0 {
                    true
                } else {
                    return Err("madgwick: halve_mag_reference must be 0 or 1".into());
                }
            }
            _ => return Err(unknown_param("madgwick", key)),
        }
    }
    let f = Madgwick::<F, M>::new(config).map_err(|e| format!("madgwick: {e}"))?;
    Ok(Box::new(f))
}

fn unknown_param(filter: &str, key: &str) -> String {
    format!("filter `{filter}` has no parameter `{key}` (see --help)")
}

/// A filter chosen by name at run time, as one sized [`AttitudeFilter`], so that
/// [`AttitudeFilter::framed`] (which takes the filter by value) can wrap it: every call is
/// passed on unchanged.
pub struct Named<F: Real>(pub Box<dyn AttitudeFilter<F>>);

impl<F: Real> AttitudeFilter<F> for Named<F> {
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError> {
        self.0.initialize(accel_m_s2, mag)
    }
    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        self.0.update(gyro_rad_s, accel_m_s2, mag, dt_s)
    }
    fn quaternion(&self) -> UnitQuaternion<F> {
        self.0.quaternion()
    }
    fn reset(&mut self) {
        self.0.reset();
    }
    fn set_quaternion(&mut self, q: Quaternion<F>) -> Result<(), AttitudeError> {
        self.0.set_quaternion(q)
    }
    fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError> {
        self.0.set_heading(heading_rad)
    }
    fn gyro_bias_rad_s(&self) -> [F; 3] {
        self.0.gyro_bias_rad_s()
    }
    fn sample_gate(&self) -> &SampleGate<F> {
        self.0.sample_gate()
    }
    fn linear_accel_sensor_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        self.0.linear_accel_sensor_m_s2(accel_m_s2)
    }
    fn linear_accel_enu_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        self.0.linear_accel_enu_m_s2(accel_m_s2)
    }
}
