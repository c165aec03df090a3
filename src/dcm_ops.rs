//! Operators on direction cosine matrices: composition and applying one to a vector.

use core::ops::Mul;

use crate::dcm::Dcm;
use crate::real::Real;

impl<F: Real> Mul for Dcm<F> {
    type Output = Self;

    /// The matrix product, [`Dcm::mul_dcm`]: `c_b_n * c_s_b` is C_s^n, the rotation `c_s_b`
    /// applied first.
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
