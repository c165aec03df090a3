//! Simulated IMU recordings with known truth, for judging the `attitude` filters beside BROAD:
//! a multicopter flight, a car, a hand-held sensor (also with a calibrated sensor's residuals)
//! and a steady turn, each from a seed, at any
//! rate from 50 Hz to 2 kHz, written in the BROAD CSV format. See `docs/simulation.md`.

#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod magnetic;
pub mod motion;
pub mod profile;
pub mod residuals;
pub mod rng;
pub mod sensors;
pub mod signal;
pub mod suite;
pub mod truth;
pub mod v3;
pub mod write;
