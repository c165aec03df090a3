//! The magnetometer fit on a set of stored readings: a linear sphere fit for the start, then
//! Levenberg–Marquardt on the 9 parameters of an ellipsoid — the offset b and the symmetric
//! matrix M with |M·(m − b)| = 1 — minimising the geometric residual Σ(|M·(m_i − b)| − 1)²
//! (ArduPilot's and PX4's two stages; the residual is that of the field strength, not of the
//! algebraic quadric, so it reads directly as a fraction of the field).
//!
//! The readings are centred on their mean and scaled by their RMS spread first, so every sum
//! is of numbers near 1 and the `f32` fit loses nothing to the size of the offset.

use super::coverage::SphereMask;
use super::linalg::{cholesky_solve, sqrt, symmetric_eigenvalues};
use crate::real::Real;
use crate::vec3::{dot, scale, sub};

/// Iterations of Levenberg–Marquardt at most (from a sphere start, distortions of ±30 %
/// converge in well under 20).
const MAX_ITERATIONS: u32 = 40;
/// Parameters: the offset (3), then M11, M22, M33, M12, M13, M23.
const P: usize = 9;

/// A fitted ellipsoid in the readings' unit.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ellipsoid<F: Real> {
    /// b: the centre of the readings, subtracted from each.
    pub(crate) offset: [F; 3],
    /// M, symmetric, with |M·(m − b)| ≈ 1 on the readings.
    pub(crate) matrix: [[F; 3]; 3],
    /// RMS of |M·(m_i − b)| − 1: the residual as a fraction of the field.
    pub(crate) residual: F,
    /// λmax/λmin of the normal matrix of the fit scaled to unit diagonal: how well the readings
    /// pin all nine parameters (large for readings on a circle).
    pub(crate) condition: F,
}

/// Why no ellipsoid came out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FitFailure {
    /// The readings do not determine the parameters (a singular system, e.g. all on a plane).
    Singular,
    /// The iteration did not reach a finite minimum.
    NoConvergence,
}

/// Mean and RMS spread of the readings: the centring and scale of the fit.
fn normalisation<F: Real>(samples: &[[F; 3]]) -> Option<([F; 3], F)> {
    let n = F::from_u32(samples.len() as u32);
    let mut mean = [F::ZERO; 3];
    for s in samples {
        for k in 0..3 {
            mean[k] += s[k];
        }
    }
    let mean = scale(mean, F::ONE / n);
    let var = samples
        .iter()
        .map(|s| {
            let d = sub(*s, mean);
            dot(d, d)
        })
        .fold(F::ZERO, |a, b| a + b)
        / n;
    (var > F::ZERO && var.is_finite()).then(|| (mean, sqrt(var)))
}

/// The least-squares sphere |u − c|² = r² through the centred, scaled readings (linear in
/// c and r² − |c|²): its centre and radius.
fn sphere<F: Real>(samples: &[[F; 3]], mean: [F; 3], spread: F) -> Option<([F; 3], F)> {
    let mut a = [[F::ZERO; 4]; 4];
    let mut rhs = [F::ZERO; 4];
    for s in samples {
        let u = scale(sub(*s, mean), F::ONE / spread);
        let row = [F::TWO * u[0], F::TWO * u[1], F::TWO * u[2], F::ONE];
        let y = dot(u, u);
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] += row[i] * row[j];
            }
            rhs[i] += row[i] * y;
        }
    }
    let x = cholesky_solve(&a, &rhs)?;
    let c = [x[0], x[1], x[2]];
    let r2 = x[3] + dot(c, c);
    (r2 > F::ZERO).then(|| (c, sqrt(r2)))
}

/// The symmetric matrix of parameters 3..9.
fn matrix_of<F: Real>(p: &[F; P]) -> [[F; 3]; 3] {
    [[p[3], p[6], p[7]], [p[6], p[4], p[8]], [p[7], p[8], p[5]]]
}

fn mat_vec<F: Real>(m: &[[F; 3]; 3], v: [F; 3]) -> [F; 3] {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// Σ r_i² at `p`, and (when `normal` is given) the normal matrix JᵀJ and gradient Jᵀr.
fn evaluate<F: Real>(
    samples: &[[F; 3]],
    mean: [F; 3],
    spread: F,
    p: &[F; P],
    mut normal: Option<(&mut [[F; P]; P], &mut [F; P])>,
) -> F {
    let m = matrix_of(p);
    let b = [p[0], p[1], p[2]];
    let mut cost = F::ZERO;
    if let Some((h, g)) = normal.as_mut() {
        **h = [[F::ZERO; P]; P];
        **g = [F::ZERO; P];
    }
    for s in samples {
        let d = sub(scale(sub(*s, mean), F::ONE / spread), b);
        let v = mat_vec(&m, d);
        let len = sqrt(dot(v, v));
        if !(len > F::ZERO) {
            continue;
        }
        let r = len - F::ONE;
        cost += r * r;
        if let Some((h, g)) = normal.as_mut() {
            let w = scale(v, F::ONE / len);
            let mw = mat_vec(&m, w);
            let j = [
                -mw[0],
                -mw[1],
                -mw[2],
                w[0] * d[0],
                w[1] * d[1],
                w[2] * d[2],
                w[0] * d[1] + w[1] * d[0],
                w[0] * d[2] + w[2] * d[0],
                w[1] * d[2] + w[2] * d[1],
            ];
            for a in 0..P {
                for c in a..P {
                    h[a][c] += j[a] * j[c];
                }
                g[a] += j[a] * r;
            }
        }
    }
    if let Some((h, _)) = normal {
        for a in 0..P {
            for c in 0..a {
                h[a][c] = h[c][a];
            }
        }
    }
    cost
}

/// λmax/λmin of `h` scaled to unit diagonal (a zero diagonal element: infinite).
fn condition<F: Real>(h: &[[F; P]; P]) -> F {
    let mut c = [[F::ZERO; P]; P];
    for i in 0..P {
        for j in 0..P {
            let den = sqrt(h[i][i] * h[j][j]);
            c[i][j] = h[i][j] / den;
        }
    }
    let e = symmetric_eigenvalues(&c);
    let (lo, hi) = super::linalg::min_max(&e);
    if lo > F::ZERO && hi.is_finite() {
        hi / lo
    } else {
        // No finite ratio: report the largest finite number the type has, not NaN.
        F::ONE / F::EPSILON / F::EPSILON
    }
}

/// Fits the ellipsoid to `samples` (at least 9 distinct, finite readings).
pub(crate) fn fit_ellipsoid<F: Real>(samples: &[[F; 3]]) -> Result<Ellipsoid<F>, FitFailure> {
    if samples.len() < P {
        return Err(FitFailure::Singular);
    }
    let (mean, spread) = normalisation(samples).ok_or(FitFailure::Singular)?;
    let (c, r) = sphere(samples, mean, spread).ok_or(FitFailure::Singular)?;
    let inv_r = F::ONE / r;
    let mut p = [
        c[0],
        c[1],
        c[2],
        inv_r,
        inv_r,
        inv_r,
        F::ZERO,
        F::ZERO,
        F::ZERO,
    ];
    let mut h = [[F::ZERO; P]; P];
    let mut g = [F::ZERO; P];
    let mut cost = evaluate(samples, mean, spread, &p, Some((&mut h, &mut g)));
    let mut lambda = F::from_f64(1e-3);
    let ten = F::from_u32(10);
    for _ in 0..MAX_ITERATIONS {
        let mut damped = h;
        for (i, row) in damped.iter_mut().enumerate() {
            row[i] += lambda * h[i][i];
        }
        let mut neg_g = g;
        for v in neg_g.iter_mut() {
            *v = -*v;
        }
        let Some(step) = cholesky_solve(&damped, &neg_g) else {
            lambda *= ten;
            continue;
        };
        let mut trial = p;
        for (t, s) in trial.iter_mut().zip(step) {
            *t += s;
        }
        let trial_cost = evaluate(samples, mean, spread, &trial, None);
        if trial_cost < cost {
            let gain = cost - trial_cost;
            p = trial;
            cost = evaluate(samples, mean, spread, &p, Some((&mut h, &mut g)));
            lambda = (lambda / ten).max(F::from_f64(1e-9));
            // Converged: the last step gained less than the rounding of the cost.
            if gain <= cost * F::from_f64(1e-6) {
                break;
            }
        } else {
            lambda *= ten;
            if lambda > F::from_f64(1e9) {
                break;
            }
        }
    }
    if !cost.is_finite() || p.iter().any(|v| !v.is_finite()) {
        return Err(FitFailure::NoConvergence);
    }
    let m_u = matrix_of(&p);
    let b_u = [p[0], p[1], p[2]];
    let inv_spread = F::ONE / spread;
    let mut matrix = m_u;
    for row in matrix.iter_mut() {
        for v in row.iter_mut() {
            *v *= inv_spread;
        }
    }
    let offset = [
        mean[0] + spread * b_u[0],
        mean[1] + spread * b_u[1],
        mean[2] + spread * b_u[2],
    ];
    let residual = sqrt(cost / F::from_u32(samples.len() as u32));
    Ok(Ellipsoid {
        offset,
        matrix,
        residual,
        condition: condition(&h),
    })
}

/// The centre of the readings from the sphere fit alone, and the sections of the sphere the
/// readings cover as seen from it: the progress of a recording, cheaper than the full fit.
pub(crate) fn sphere_coverage<F: Real>(samples: &[[F; 3]]) -> Option<SphereMask> {
    if samples.len() < 4 {
        return None;
    }
    let (mean, spread) = normalisation(samples)?;
    let (c, _) = sphere(samples, mean, spread)?;
    let mut mask = SphereMask::default();
    for s in samples {
        mask.mark(sub(scale(sub(*s, mean), F::ONE / spread), c));
    }
    Some(mask)
}

/// The sections of the sphere the calibrated readings M·(m − b) cover. For a symmetric
/// distortion A of a field m (m' = A·m + b) the fit gives M = c·A⁻¹, so these are the field's
/// own directions: the coverage of a recording does not depend on its soft iron, unlike the
/// sphere fit's view, which an axis squeezed by 0.8 tilts by a few percent of the sections.
pub(crate) fn ellipsoid_coverage<F: Real>(samples: &[[F; 3]], e: &Ellipsoid<F>) -> SphereMask {
    let mut mask = SphereMask::default();
    for s in samples {
        mask.mark(mat_vec(&e.matrix, sub(*s, e.offset)));
    }
    mask
}
