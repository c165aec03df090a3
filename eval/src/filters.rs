//! The filters the example can run, by name, with `--param KEY=VALUE` overrides.

use attitude::ahrs::{
    AttitudeFilter, DecoupledFilter, DecoupledParams, Madgwick, MadgwickConfig, Mahony,
    MahonyConfig,
};
use attitude::{Math, Real};

/// The filter run when `--filter` is not given: the one this crate recommends.
pub const RECOMMENDED: &str = "decoupled";

/// Every filter name with its parameters and defaults, for `--help`.
pub const HELP: &str = "\
  decoupled  (recommended) inclination from the accelerometer low-passed in an almost-inertial
             frame, heading from the magnetometer with disturbance rejection, gyro bias at rest
             and in motion.
             params: tau_acc_s=3 tau_mag_s=9 rest_gyro_deg_s=2 rest_acc_m_s2=0.5 rest_min_s=1.5
                     tau_bias_s=3 bias_max_deg_s=2 mag_norm_rel=0.1 mag_dip_deg=10 mag_new_s=20
                     mag_new_first_s=5 mag_min_undisturbed_s=0.5 mag_max_rejection_s=60
                     mag_fallback_gain=0.5
                     mag_new_gyro_deg_s=20 tau_mag_ref_s=30 max_dt_s=0.5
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
            "tau_acc_s" => p.tau_acc_s = v,
            "tau_mag_s" => p.tau_mag_s = v,
            "rest_gyro_deg_s" => p.rest_gyro_rad_s = deg,
            "rest_acc_m_s2" => p.rest_acc_m_s2 = v,
            "rest_min_s" => p.rest_min_s = v,
            "tau_bias_s" => p.tau_bias_s = v,
            "bias_max_deg_s" => p.bias_max_rad_s = deg,
            "mag_norm_rel" => p.mag_norm_rel = v,
            "mag_dip_deg" => p.mag_dip_rad = deg,
            "mag_new_s" => p.mag_new_s = v,
            "mag_new_first_s" => p.mag_new_first_s = v,
            "mag_min_undisturbed_s" => p.mag_min_undisturbed_s = v,
            "mag_max_rejection_s" => p.mag_max_rejection_s = v,
            "mag_fallback_gain" => p.mag_fallback_gain = v,
            "mag_new_gyro_deg_s" => p.mag_new_gyro_rad_s = deg,
            "tau_mag_ref_s" => p.tau_mag_ref_s = v,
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
