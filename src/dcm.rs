//! The direction cosine matrix C_b^n: from a quaternion (eqs. 9.2.33 and 9.2.34) and back.

use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// A 3×3 direction cosine matrix. Built from a quaternion it is C_b^n, body to navigation
/// (v_n = C_b^n · v_b); its [`transpose`](Dcm::transpose) is C_n^b.
///
/// `rows[i - 1][j - 1]` is the textbook's T_ij; [`Dcm::t`] reads it with 1-based indices.
///
/// ```
/// use attitude::Quaternion;
/// let c = Quaternion::<f64>::from_axis_angle([0.0, 0.0, 1.0], 0.3).to_dcm();
/// assert!((c.t(2, 1) - 0.3f64.sin()).abs() < 1e-15);
/// assert!((c.determinant() - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dcm<F: Real = f32> {
    /// Row-major elements: `rows[i][j]` = T_(i+1)(j+1).
    pub rows: [[F; 3]; 3],
}

impl<F: Real> Dcm<F> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self {
        rows: [
            [F::ONE, F::ZERO, F::ZERO],
            [F::ZERO, F::ONE, F::ZERO],
            [F::ZERO, F::ZERO, F::ONE],
        ],
    };

    /// Wraps row-major elements.
    #[inline]
    pub const fn from_rows(rows: [[F; 3]; 3]) -> Self {
        Self { rows }
    }

    /// T_ij with the textbook's 1-based indices (`t(3, 2)` is T32). Indices outside 1..=3 are
    /// clamped into it, so this never panics.
    #[inline]
    pub fn t(&self, i: usize, j: usize) -> F {
        self.rows[i.clamp(1, 3) - 1][j.clamp(1, 3) - 1]
    }

    /// Eq. 9.2.34, the homogeneous form: every element is a quadratic form in q, so the matrix
    /// is |q|² times a rotation for any q. This is the form the textbook's Euler formulas
    /// (eq. 9.2.41) are written against. The elements are |q|²-sized, so they overflow to ±∞
    /// (or NaN) past |q| ≈ 1.8e19 in `f32`: normalize such a q first.
    ///
    /// ```
    /// use attitude::Dcm;
    /// let q = attitude::Quaternion::new(2.0f32, 0.0, 0.0, 0.0);
    /// assert_eq!(Dcm::from_quaternion(&q).t(1, 1), 4.0); // |q|² = 4
    /// ```
    pub fn from_quaternion(q: &Quaternion<F>) -> Self {
        let Quaternion { q0, q1, q2, q3 } = *q;
        let (s0, s1, s2, s3) = (q0 * q0, q1 * q1, q2 * q2, q3 * q3);
        let two = F::TWO;
        Self::from_rows([
            [
                s0 + s1 - s2 - s3,
                two * (q1 * q2 - q0 * q3),
                two * (q1 * q3 + q0 * q2),
            ],
            [
                two * (q1 * q2 + q0 * q3),
                s0 - s1 + s2 - s3,
                two * (q2 * q3 - q0 * q1),
            ],
            [
                two * (q1 * q3 - q0 * q2),
                two * (q2 * q3 + q0 * q1),
                s0 - s1 - s2 + s3,
            ],
        ])
    }

    /// Eq. 9.2.33, the form with the diagonal written 1 − 2(…), as ArduPilot, PX4 and Betaflight
    /// compute it. It equals [`Dcm::from_quaternion`] only for |q| = 1: for |q|² = 1 + ε its
    /// diagonal is off by about ε (not scaled with the rest), so the matrix is no longer a
    /// multiple of a rotation; for a unit q it is the one to use, as it is closer to orthonormal
    /// when q has drifted slightly.
    ///
    /// ```
    /// use attitude::{Dcm, Quaternion};
    /// let q = Quaternion::new(2.0f32, 0.0, 0.0, 0.0);
    /// assert_eq!(Dcm::from_quaternion_unit_form(&q).t(1, 1), 1.0);
    /// ```
    pub fn from_quaternion_unit_form(q: &Quaternion<F>) -> Self {
        let Quaternion { q0, q1, q2, q3 } = *q;
        let (s1, s2, s3) = (q1 * q1, q2 * q2, q3 * q3);
        let (one, two) = (F::ONE, F::TWO);
        Self::from_rows([
            [
                one - two * (s2 + s3),
                two * (q1 * q2 - q0 * q3),
                two * (q1 * q3 + q0 * q2),
            ],
            [
                two * (q1 * q2 + q0 * q3),
                one - two * (s1 + s3),
                two * (q2 * q3 - q0 * q1),
            ],
            [
                two * (q1 * q3 - q0 * q2),
                two * (q2 * q3 + q0 * q1),
                one - two * (s1 + s2),
            ],
        ])
    }

    /// The transpose; for C_b^n that is C_n^b, navigation to body.
    pub fn transpose(&self) -> Self {
        let r = &self.rows;
        Self::from_rows([
            [r[0][0], r[1][0], r[2][0]],
            [r[0][1], r[1][1], r[2][1]],
            [r[0][2], r[1][2], r[2][2]],
        ])
    }

    /// Matrix times column vector: for C_b^n, body coordinates in, navigation coordinates out.
    #[inline]
    pub fn mul_vec(&self, v: [F; 3]) -> [F; 3] {
        let r = &self.rows;
        [
            r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
            r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
            r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
        ]
    }

    /// The matrix product `self · rhs`.
    pub fn mul_dcm(&self, rhs: &Self) -> Self {
        let mut out = [[F::ZERO; 3]; 3];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = self.rows[i][0] * rhs.rows[0][j]
                    + self.rows[i][1] * rhs.rows[1][j]
                    + self.rows[i][2] * rhs.rows[2][j];
            }
        }
        Self::from_rows(out)
    }

    /// The determinant: 1 for a rotation.
    pub fn determinant(&self) -> F {
        let r = &self.rows;
        r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
            - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
    }

    /// The largest element of |C·Cᵀ − I|: 0 for an orthonormal matrix.
    pub fn orthonormality_error(&self) -> F {
        let p = self.mul_dcm(&self.transpose());
        let mut worst = F::ZERO;
        for (i, row) in p.rows.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                let target = if i == j { F::ONE } else { F::ZERO };
                worst = worst.max((x - target).abs());
            }
        }
        worst
    }

    /// The unit quaternion of this rotation matrix, scalar made non-negative
    /// ([`Quaternion::canonical`]).
    ///
    /// Shepperd's method: it starts from the largest of q0², q1², q2², q3² (read off the trace
    /// and the diagonal), so no division by a small number happens for any rotation. The input
    /// should be a rotation matrix; for a slightly non-orthonormal one the result is normalized.
    /// Errors: [`AttitudeError::NonFinite`] for a NaN or infinite element, or when the elements
    /// are so large (≳ 1e38 in `f32`) that their sums overflow. Any other finite matrix gives a
    /// unit quaternion: the four candidates 4·qk² add up to 4, so the pivot is at least ½.
    ///
    /// ```
    /// use attitude::{Dcm, Quaternion};
    /// let q = Quaternion::<f64>::from_axis_angle([1.0, 2.0, 3.0], 3.0);
    /// let back = Dcm::from_quaternion(&q).try_to_quaternion().unwrap();
    /// assert!(back.angle_to(&q) < 1e-14);
    /// ```
    pub fn try_to_quaternion(&self) -> Result<Quaternion<F>, AttitudeError> {
        self.try_to_quaternion_with::<F::DefaultMath>()
    }

    /// [`Dcm::try_to_quaternion`] with the math backend `M`.
    pub fn try_to_quaternion_with<M: Math<F>>(&self) -> Result<Quaternion<F>, AttitudeError> {
        let r = &self.rows;
        if !r.iter().flatten().all(|x| x.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let (t11, t22, t33) = (r[0][0], r[1][1], r[2][2]);
        let trace = t11 + t22 + t33;
        let quarter = F::HALF * F::HALF;
        // 4·qk² for each k; the largest is at least 1 for a rotation, so its root is safe to divide by.
        let q = if trace >= t11 && trace >= t22 && trace >= t33 {
            let q0 = F::HALF * M::sqrt((F::ONE + trace).max(F::ZERO));
            let k = quarter / q0;
            Quaternion::new(
                q0,
                (r[2][1] - r[1][2]) * k,
                (r[0][2] - r[2][0]) * k,
                (r[1][0] - r[0][1]) * k,
            )
        } else if t11 >= t22 && t11 >= t33 {
            let q1 = F::HALF * M::sqrt((F::ONE + t11 - t22 - t33).max(F::ZERO));
            let k = quarter / q1;
            Quaternion::new(
                (r[2][1] - r[1][2]) * k,
                q1,
                (r[0][1] + r[1][0]) * k,
                (r[0][2] + r[2][0]) * k,
            )
        } else if t22 >= t33 {
            let q2 = F::HALF * M::sqrt((F::ONE - t11 + t22 - t33).max(F::ZERO));
            let k = quarter / q2;
            Quaternion::new(
                (r[0][2] - r[2][0]) * k,
                (r[0][1] + r[1][0]) * k,
                q2,
                (r[1][2] + r[2][1]) * k,
            )
        } else {
            let q3 = F::HALF * M::sqrt((F::ONE - t11 - t22 + t33).max(F::ZERO));
            let k = quarter / q3;
            Quaternion::new(
                (r[1][0] - r[0][1]) * k,
                (r[0][2] + r[2][0]) * k,
                (r[1][2] + r[2][1]) * k,
                q3,
            )
        };
        Ok(q.try_normalize_with::<M>()?.canonical())
    }

    /// [`Dcm::try_to_quaternion`], falling back to [`Quaternion::IDENTITY`] on error.
    pub fn to_quaternion(&self) -> Quaternion<F> {
        self.try_to_quaternion().unwrap_or(Quaternion::IDENTITY)
    }
}

impl<F: Real> Quaternion<F> {
    /// C_b^n by eq. 9.2.34 (the homogeneous form); see [`Dcm::from_quaternion`].
    #[inline]
    pub fn to_dcm(&self) -> Dcm<F> {
        Dcm::from_quaternion(self)
    }

    /// C_b^n by eq. 9.2.33 (the 1 − 2(…) form); see [`Dcm::from_quaternion_unit_form`].
    #[inline]
    pub fn to_dcm_unit_form(&self) -> Dcm<F> {
        Dcm::from_quaternion_unit_form(self)
    }
}
