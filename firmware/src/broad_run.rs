//! The recommended filter (`DecoupledFilter`, f32, default backend) over the BROAD slice of
//! [`broad_slice`](super::broad_slice), scored with BROAD's metric (`examples/broad/metric.rs`,
//! the code the `broad` example scores with). Shared verbatim with the host test
//! `tests/broad_firmware_slice.rs`, which runs it on the host and compares.
//!
//! The filter is used through `new`, `update` and `quaternion` only, so a change of its other
//! API touches this file alone.

use attitude::ahrs::{AttitudeFilter, DecoupledFilter};

use super::broad_slice::SliceSample;

#[path = "../../examples/broad/metric.rs"]
#[allow(dead_code)]
pub mod metric;

/// Runs the filter over `samples` with the sample period `dt_s`; the RMSE over the movement
/// samples with a reference, or `None` if there is none (or the filter cannot be built).
pub fn rmse(samples: impl Iterator<Item = SliceSample>, dt_s: f32) -> Option<metric::Rmse> {
    let mut filter = DecoupledFilter::<f32>::new(Default::default()).ok()?;
    let scored = samples.filter_map(move |s| {
        filter.update(s.gyro_rad_s, s.acc_m_s2, Some(s.mag_ut), dt_s);
        let q = filter.quaternion();
        let est = [q.q0, q.q1, q.q2, q.q3].map(f64::from);
        match (s.movement, s.reference) {
            (true, Some(r)) => Some((est, r.map(f64::from))),
            _ => None,
        }
    });
    metric::rmse(scored)
}
