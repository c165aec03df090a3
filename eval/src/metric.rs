//! BROAD's error metric (Laidig et al. 2021): with e = q_est ⊗ q_ref⁻¹ (both sensor relative to
//! ENU, so e is the error expressed in the Earth frame), the total error is the rotation angle
//! 2·acos|e_w|, the heading error the part about the vertical, 2·atan|e_z/e_w|, and the
//! inclination error the rest, 2·acos√(e_w² + e_z²). Each is an RMSE in degrees over the
//! samples of the movement phase that have a reference.
//!
//! `no_std` (libm, not std's float methods), so that the firmware's filter run on the emulated
//! Cortex-M4F scores with this same code ([`slice_run`](crate::slice_run)).

/// RMSE of the three errors, degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rmse {
    /// Total rotation error.
    pub total_deg: f64,
    /// Heading (about the vertical) error.
    pub heading_deg: f64,
    /// Inclination error.
    pub inclination_deg: f64,
}

/// The three error angles (radians) of one estimate against one reference; both are
/// normalised first, so any nonzero scaling is accepted. `None` when either is zero or
/// not finite.
pub fn errors_rad(est: [f64; 4], reference: [f64; 4]) -> Option<[f64; 3]> {
    let unit = |q: [f64; 4]| {
        let n = libm::sqrt(q.iter().map(|x| x * x).sum::<f64>());
        (n > 0.0 && n.is_finite()).then(|| q.map(|x| x / n))
    };
    let a = unit(est)?;
    let b = unit(reference)?;
    // e = a ⊗ conj(b), Hamilton product, scalar first.
    let (w1, x1, y1, z1) = (a[0], a[1], a[2], a[3]);
    let (w2, x2, y2, z2) = (b[0], -b[1], -b[2], -b[3]);
    let e = unit([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])?;
    let total = 2.0 * libm::acos(libm::fabs(e[0]).min(1.0));
    let heading = if e[0] == 0.0 {
        core::f64::consts::PI
    } else {
        2.0 * libm::atan(libm::fabs(e[3] / e[0]))
    };
    let inclination = 2.0 * libm::acos(libm::sqrt(e[0] * e[0] + e[3] * e[3]).min(1.0));
    Some([total, heading, inclination])
}

/// The RMSE over the pairs `(estimate, reference)` that are scored (the caller passes only
/// movement samples with a reference). `None` when there is none or an estimate is invalid.
pub fn rmse(pairs: impl IntoIterator<Item = ([f64; 4], [f64; 4])>) -> Option<Rmse> {
    let mut sum = [0.0f64; 3];
    let mut n = 0usize;
    for (est, reference) in pairs {
        let e = errors_rad(est, reference)?;
        for k in 0..3 {
            sum[k] += e[k] * e[k];
        }
        n += 1;
    }
    if n == 0 {
        return None;
    }
    let deg = |s: f64| libm::sqrt(s / n as f64).to_degrees();
    Some(Rmse {
        total_deg: deg(sum[0]),
        heading_deg: deg(sum[1]),
        inclination_deg: deg(sum[2]),
    })
}
