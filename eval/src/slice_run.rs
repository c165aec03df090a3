//! The recommended filter (`DecoupledFilter`, f32, default backend) over the BROAD slice of
//! [`slice`](mod@crate::slice), scored with BROAD's [`metric`]: the run the
//! firmware does on the target and `tests/broad_firmware_slice.rs` repeats on the host.
//!
//! The filter is used through `new`, `update` and `quaternion` only, so a change of its other
//! API touches this file alone.

use attitude::ahrs::{AttitudeFilter, DecoupledFilter};

use crate::metric::{self, Rmse};
use crate::sample::Sample;

/// Runs the filter over `samples` with the sample period `dt_s`; the RMSE over the movement
/// samples with a reference, or `None` if there is none (or the filter cannot be built).
pub fn rmse(samples: impl Iterator<Item = Sample<f32>>, dt_s: f32) -> Option<Rmse> {
    let mut filter = DecoupledFilter::<f32>::new(Default::default()).ok()?;
    let scored = samples.filter_map(move |s| {
        filter.update(s.gyro_rad_s, s.acc_m_s2, Some(s.mag_ut), dt_s);
        let q = filter.quaternion();
        let est = [q.q0, q.q1, q.q2, q.q3].map(f64::from);
        match (s.movement, s.opt) {
            (true, Some(r)) => Some((est, r.map(f64::from))),
            _ => None,
        }
    });
    metric::rmse(scored)
}
