//! The dense linear algebra the fits need, on small fixed-size symmetric matrices: a damped
//! Cholesky solve (the Levenberg–Marquardt step) and Jacobi eigenvalues (the condition of a fit,
//! the scale factors of a soft-iron matrix). No allocation; every loop is bounded.

use crate::math::Math;
use crate::real::Real;

/// Square root through the scalar's default backend.
#[inline]
pub(crate) fn sqrt<F: Real>(x: F) -> F {
    <F::DefaultMath as Math<F>>::sqrt(x)
}

/// Solves `a·x = b` for a symmetric positive definite `a` by Cholesky; `None` when `a` is not
/// positive definite to working precision (a pivot ≤ 0 or not finite).
pub(crate) fn cholesky_solve<F: Real, const N: usize>(
    a: &[[F; N]; N],
    b: &[F; N],
) -> Option<[F; N]> {
    let mut l = [[F::ZERO; N]; N];
    for i in 0..N {
        for j in 0..=i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if !(s > F::ZERO) || !s.is_finite() {
                    return None;
                }
                l[i][i] = sqrt(s);
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = [F::ZERO; N];
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [F::ZERO; N];
    for i in (0..N).rev() {
        let mut s = y[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// The eigenvalues of a symmetric matrix (cyclic Jacobi, at most 50 sweeps), in no order.
/// Non-finite input gives non-finite output, which the callers refuse.
pub(crate) fn symmetric_eigenvalues<F: Real, const N: usize>(a: &[[F; N]; N]) -> [F; N] {
    let mut m = *a;
    for _sweep in 0..50 {
        let mut off = F::ZERO;
        let mut diag = F::ZERO;
        for (i, row) in m.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if i == j {
                    diag += *v * *v;
                } else {
                    off += *v * *v;
                }
            }
        }
        // Converged (or nothing to do): the off-diagonal part is below rounding.
        if !(off > diag * F::EPSILON * F::EPSILON) {
            break;
        }
        for p in 0..N {
            for q in p + 1..N {
                let apq = m[p][q];
                if apq == F::ZERO {
                    continue;
                }
                let theta = (m[q][q] - m[p][p]) / (F::TWO * apq);
                let t = F::ONE.copysign(theta) / (theta.abs() + sqrt(theta * theta + F::ONE));
                let c = F::ONE / sqrt(t * t + F::ONE);
                let s = t * c;
                for row in m.iter_mut() {
                    let (kp, kq) = (row[p], row[q]);
                    row[p] = c * kp - s * kq;
                    row[q] = s * kp + c * kq;
                }
                for k in 0..N {
                    let (pk, qk) = (m[p][k], m[q][k]);
                    m[p][k] = c * pk - s * qk;
                    m[q][k] = s * pk + c * qk;
                }
            }
        }
    }
    let mut e = [F::ZERO; N];
    for (i, v) in e.iter_mut().enumerate() {
        *v = m[i][i];
    }
    e
}

/// The smallest and largest of `values`.
pub(crate) fn min_max<F: Real>(values: &[F]) -> (F, F) {
    let mut lo = values.first().copied().unwrap_or(F::ZERO);
    let mut hi = lo;
    for &v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_a_known_system_and_refuses_an_indefinite_one() {
        let a = [[4.0f64, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for i in 0..3 {
            b[i] = (0..3).map(|j| a[i][j] * x[j]).sum();
        }
        let got = cholesky_solve(&a, &b).unwrap();
        for i in 0..3 {
            assert!((got[i] - x[i]).abs() < 1e-12);
        }
        let indefinite = [[1.0f64, 2.0], [2.0, 1.0]];
        assert!(cholesky_solve(&indefinite, &[1.0, 1.0]).is_none());
        assert!(cholesky_solve(&[[f64::NAN]], &[1.0]).is_none());
    }

    #[test]
    fn jacobi_finds_the_eigenvalues_of_a_rotated_diagonal() {
        // R·diag(1, 2, 5)·Rᵀ with R a rotation of 30° about z then 40° about x.
        let (c1, s1) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let (c2, s2) = (40f64.to_radians().cos(), 40f64.to_radians().sin());
        let rz = [[c1, -s1, 0.0], [s1, c1, 0.0], [0.0, 0.0, 1.0]];
        let rx = [[1.0, 0.0, 0.0], [0.0, c2, -s2], [0.0, s2, c2]];
        let mut r = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                r[i][j] = (0..3).map(|k| rz[i][k] * rx[k][j]).sum();
            }
        }
        let d = [1.0, 2.0, 5.0];
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = (0..3).map(|k| r[i][k] * d[k] * r[j][k]).sum();
            }
        }
        let mut e = symmetric_eigenvalues(&a);
        e.sort_by(|x, y| x.partial_cmp(y).unwrap());
        for (got, want) in e.iter().zip(d) {
            assert!((got - want).abs() < 1e-10, "{e:?}");
        }
        assert_eq!(min_max(&e), (e[0], e[2]));
    }
}
