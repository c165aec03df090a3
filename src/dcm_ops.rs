//! Operators on direction cosine matrices: composition and applying one to a vector.

use core::ops::Mul;

use crate::dcm::Dcm;
use crate::real::Real;

impl<F: Real> Mul for Dcm<F> {
    type Output = Self;

    /// The matrix product, [`Dcm::mul_dcm`]: `c_b_n * c_s_b` is C_s^n, the rotation `c_s_b`
    /// applied first. For DCMs of unit quaternions, `a.to_dcm() * b.to_dcm()` is
    /// `(a * b).to_dcm()`.
    ///
    /// ```
    /// use attitude::UnitQuaternion;
    /// let (a, b) = (UnitQuaternion::<f64>::from_axis_angle([1.0, 0.0, 0.0], 0.4),
    ///               UnitQuaternion::<f64>::from_axis_angle([0.0, 1.0, 0.0], -1.1));
    /// let (c, v) = (a.to_dcm() * b.to_dcm(), [0.2, -0.5, 0.9]);
    /// let (by_matrix, by_quaternion) = (c * v, (a * b) * v);
    /// assert!((0..3).all(|k| (by_matrix[k] - by_quaternion[k]).abs() < 1e-15));
    /// ```
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_dcm(&rhs)
    }
}

impl<F: Real> Mul<[F; 3]> for Dcm<F> {
    type Output = [F; 3];

    /// Matrix times column vector, [`Dcm::mul_vec`]: for C_b^n, `c_b_n * v_b` is v_n.
    #[inline]
    fn mul(self, v: [F; 3]) -> [F; 3] {
        self.mul_vec(v)
    }
}
