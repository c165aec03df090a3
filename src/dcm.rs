//! The direction cosine matrix C_b^n: from a quaternion (eqs. 9.2.33 and 9.2.34) and back.

use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

/// T_ij accessors with the textbook's 1-based names, checked at compile time.
macro_rules! element_accessors {
    ($($name:ident => $i:literal, $j:literal;)*) => {
        $(
            #[doc = concat!("T", stringify!($i), stringify!($j), ", `rows[", stringify!($i), " - 1][", stringify!($j), " - 1]`.")]
            #[must_use]
            #[inline(always)]
            pub const fn $name(&self) -> F {
                self.rows[$i - 1][$j - 1]
            }
        )*
    };
}

/// A 3×3 direction cosine matrix. Built from a quaternion it is C_b^n, body to navigation
/// (v_n = C_b^n · v_b); its [`transpose`](Dcm::transpose) is C_n^b.
///
/// `rows[i - 1][j - 1]` is the textbook's T_ij; [`Dcm::t21`] and its siblings read it by name.
///
/// ```
/// use attitude::UnitQuaternion;
/// let c = UnitQuaternion::<f64>::from_axis_angle([0.0, 0.0, 1.0], 0.3).to_dcm();
/// assert!((c.t21() - 0.3f64.sin()).abs() < 1e-15);
/// assert!((c.determinant() - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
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
    #[must_use]
    #[inline]
    pub const fn from_rows(rows: [[F; 3]; 3]) -> Self {
        Self { rows }
    }

    /// How far from a rotation [`Dcm::try_to_quaternion`] accepts a matrix: both
    /// [`Dcm::orthonormality_error`] and |[`Dcm::determinant`] − 1| at most 1e-3 (a matrix
    /// rounded to about three digits, or one that drifted for a while, still passes; a scaled,
    /// sheared or reflected one does not).
    pub const ROTATION_TOLERANCE: F = F::ROTATION_TOLERANCE;

    element_accessors! {
        t11 => 1, 1; t12 => 1, 2; t13 => 1, 3;
        t21 => 2, 1; t22 => 2, 2; t23 => 2, 3;
        t31 => 3, 1; t32 => 3, 2; t33 => 3, 3;
    }

    /// The elements, row-major: `rows()[i - 1][j - 1]` is T_ij.
    #[must_use]
    #[inline(always)]
    pub const fn rows(&self) -> [[F; 3]; 3] {
        self.rows
    }

    /// Eq. 9.2.34, the homogeneous form: every element is a quadratic form in q, so the matrix
    /// is |q|² times a rotation for any q. This is the form the textbook's Euler formulas
    /// (eq. 9.2.41) are written against. The elements are |q|²-sized, so they overflow to ±∞
    /// (or NaN) past |q| ≈ 1.8e19 in `f32`: normalize such a q first.
    ///
    /// ```
    /// use attitude::Dcm;
    /// let q = attitude::Quaternion::new(2.0f32, 0.0, 0.0, 0.0);
    /// assert_eq!(Dcm::from_quaternion(&q).t11(), 4.0); // |q|² = 4
    /// ```
    #[must_use]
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
    /// assert_eq!(Dcm::from_quaternion_unit_form(&q).t11(), 1.0);
    /// ```
    #[must_use]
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
    #[must_use]
    pub fn transpose(&self) -> Self {
        let r = &self.rows;
        Self::from_rows([
            [r[0][0], r[1][0], r[2][0]],
            [r[0][1], r[1][1], r[2][1]],
            [r[0][2], r[1][2], r[2][2]],
        ])
    }

    /// Matrix times column vector: for C_b^n, body coordinates in, navigation coordinates out.
    #[must_use]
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
    #[must_use]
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
    #[must_use]
    pub fn determinant(&self) -> F {
        let r = &self.rows;
        r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
            - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
    }

    /// The largest element of |C·Cᵀ − I|: 0 for an orthonormal matrix.
    #[must_use]
    pub fn orthonormality_error(&self) -> F {
        let r = &self.rows;
        let dot = |a: &[F; 3], b: &[F; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        // C·Cᵀ is symmetric to the bit (its (i, j) and (j, i) sums have the same terms in the
        // same order), so its upper triangle is all there is to measure. A sum of squares
        // that overflows makes its diagonal term ∞, so no overflow hides behind a NaN.
        let diagonal = [dot(&r[0], &r[0]), dot(&r[1], &r[1]), dot(&r[2], &r[2])];
        let off = [dot(&r[0], &r[1]), dot(&r[0], &r[2]), dot(&r[1], &r[2])];
        let mut worst = F::ZERO;
        for d in diagonal {
            worst = worst.max((d - F::ONE).abs());
        }
        for o in off {
            worst = worst.max(o.abs());
        }
        worst
    }

    /// The unit quaternion of this rotation matrix, scalar made non-negative
    /// ([`Quaternion::canonical`]).
    ///
    /// Errors: [`AttitudeError::NonFinite`] for a NaN or infinite element;
    /// [`AttitudeError::NotRotation`] when the matrix is further than
    /// [`Dcm::ROTATION_TOLERANCE`] from orthonormal or its determinant is not +1 within it (the
    /// zero matrix, a reflection, a scaled rotation). A matrix within the tolerance gives the
    /// unit quaternion of the nearest-by-construction rotation (the result is normalized).
    ///
    /// Shepperd's method: it starts from the largest of q0², q1², q2², q3² (read off the trace
    /// and the diagonal), so no division by a small number happens for any rotation.
    ///
    /// ```
    /// use attitude::{AttitudeError, Dcm, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::from_axis_angle([1.0, 2.0, 3.0], 3.0);
    /// let back = q.to_dcm().try_to_quaternion().unwrap();
    /// assert!(back.angle_to(&q) < 1e-14);
    /// let mirror = Dcm::from_rows([[1.0f32, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
    /// assert_eq!(mirror.try_to_quaternion(), Err(AttitudeError::NotRotation));
    /// ```
    #[inline(always)]
    pub fn try_to_quaternion(&self) -> Result<UnitQuaternion<F>, AttitudeError> {
        self.with_math::<F::DefaultMath>().try_to_quaternion()
    }

    /// [`Dcm::try_to_quaternion`], falling back to [`UnitQuaternion::IDENTITY`] on error.
    #[must_use]
    #[inline(always)]
    pub fn to_quaternion(&self) -> UnitQuaternion<F> {
        self.with_math::<F::DefaultMath>().to_quaternion()
    }

    /// This matrix seen through the math backend `M` (see [`WithMath`]).
    #[inline(always)]
    pub const fn with_math<M: Math<F>>(self) -> WithMath<Self, M> {
        WithMath::new(self)
    }
}

impl<F: Real, M: Math<F>> WithMath<Dcm<F>, M> {
    /// As [`Dcm::try_to_quaternion`], with the backend `M`.
    pub fn try_to_quaternion(self) -> Result<UnitQuaternion<F>, AttitudeError> {
        let dcm = self.into_inner();
        let r = &dcm.rows;
        if !r.iter().flatten().all(|x| x.is_finite()) {
            return Err(AttitudeError::NonFinite);
        }
        let tol = F::ROTATION_TOLERANCE;
        // Written so that an overflowed (∞ or NaN) measure of a huge finite matrix fails too.
        let near_rotation =
            dcm.orthonormality_error() <= tol && (dcm.determinant() - F::ONE).abs() <= tol;
        if !near_rotation {
            return Err(AttitudeError::NotRotation);
        }
        let (t11, t22, t33) = (r[0][0], r[1][1], r[2][2]);
        let trace = t11 + t22 + t33;
        // x = 4·qk² of the pivot is at least 1 - tolerance here, so 1/√x is safe; the pivot is
        // qk = x·(1/√x)/2 and the others are differences and sums times 1/(4·qk) = (1/√x)/2.
        // inv_sqrt, not sqrt: it is the kernel every backend keeps within 1e-7.
        let pivot = |x: F| {
            let r = M::inv_sqrt(x);
            (F::HALF * x * r, F::HALF * r)
        };
        let q = if trace >= t11 && trace >= t22 && trace >= t33 {
            let (q0, k) = pivot(F::ONE + trace);
            Quaternion::new(
                q0,
                (r[2][1] - r[1][2]) * k,
                (r[0][2] - r[2][0]) * k,
                (r[1][0] - r[0][1]) * k,
            )
        } else if t11 >= t22 && t11 >= t33 {
            let (q1, k) = pivot(F::ONE + t11 - t22 - t33);
            Quaternion::new(
                (r[2][1] - r[1][2]) * k,
                q1,
                (r[0][1] + r[1][0]) * k,
                (r[0][2] + r[2][0]) * k,
            )
        } else if t22 >= t33 {
            let (q2, k) = pivot(F::ONE - t11 + t22 - t33);
            Quaternion::new(
                (r[0][2] - r[2][0]) * k,
                (r[0][1] + r[1][0]) * k,
                q2,
                (r[1][2] + r[2][1]) * k,
            )
        } else {
            let (q3, k) = pivot(F::ONE - t11 - t22 + t33);
            Quaternion::new(
                (r[1][0] - r[0][1]) * k,
                (r[0][2] + r[2][0]) * k,
                (r[1][2] + r[2][1]) * k,
                q3,
            )
        };
        Ok(q.with_math::<M>().try_normalize()?.canonical())
    }

    /// As [`Dcm::to_quaternion`], with the backend `M`.
    #[must_use]
    pub fn to_quaternion(self) -> UnitQuaternion<F> {
        self.try_to_quaternion().unwrap_or(UnitQuaternion::IDENTITY)
    }
}
