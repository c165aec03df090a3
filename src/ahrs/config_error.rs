//! Why a filter configuration was refused.

use core::fmt;

/// A filter parameter that cannot work, named after the config field that holds it.
///
/// Returned by the filter constructors ([`Mahony::new`](crate::ahrs::Mahony::new),
/// [`Madgwick::new`](crate::ahrs::Madgwick::new)): a filter never starts with a gain that
/// would make it diverge or turn its state into NaN.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ConfigError {
    /// The parameter is NaN or ±∞.
    NonFinite(&'static str),
    /// The parameter is negative (a negative gain pushes the estimate away from the measurement).
    Negative(&'static str),
    /// The parameter must be strictly positive (a limit, band or time step of zero).
    NotPositive(&'static str),
}

impl ConfigError {
    /// The name of the offending config field.
    pub fn parameter(&self) -> &'static str {
        match *self {
            ConfigError::NonFinite(p) | ConfigError::Negative(p) | ConfigError::NotPositive(p) => p,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ConfigError::NonFinite(p) => write!(f, "filter parameter `{p}` is NaN or infinite"),
            ConfigError::Negative(p) => write!(f, "filter parameter `{p}` is negative"),
            ConfigError::NotPositive(p) => write!(f, "filter parameter `{p}` must be > 0"),
        }
    }
}

/// `Ok` when `value` is finite and ≥ 0 (a gain).
pub(crate) fn check_gain<F: crate::real::Real>(
    name: &'static str,
    value: F,
) -> Result<(), ConfigError> {
    if !value.is_finite() {
        Err(ConfigError::NonFinite(name))
    } else if value < F::ZERO {
        Err(ConfigError::Negative(name))
    } else {
        Ok(())
    }
}

/// `Ok` when `value` is finite and > 0 (a limit, band or time).
pub(crate) fn check_positive<F: crate::real::Real>(
    name: &'static str,
    value: F,
) -> Result<(), ConfigError> {
    if !value.is_finite() {
        Err(ConfigError::NonFinite(name))
    } else if value <= F::ZERO {
        Err(ConfigError::NotPositive(name))
    } else {
        Ok(())
    }
}
