//! `mint` conversions. A quaternion maps to `mint::Quaternion { v: (q1, q2, q3), s: q0 }`, so
//! glam's `Quat` and nalgebra's `Quaternion` built from it are the same rotation; a [`Dcm`]
//! maps to both `RowMatrix3` and `ColumnMatrix3` with the same elements. Vectors are plain
//! `[F; 3]` arrays here, which `mint::Vector3` converts from and to already.

use crate::dcm::Dcm;
use crate::error::AttitudeError;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

impl<F: Real> From<Quaternion<F>> for mint::Quaternion<F> {
    fn from(q: Quaternion<F>) -> Self {
        mint::Quaternion {
            v: mint::Vector3 {
                x: q.q1,
                y: q.q2,
                z: q.q3,
            },
            s: q.q0,
        }
    }
}

impl<F: Real> From<mint::Quaternion<F>> for Quaternion<F> {
    fn from(q: mint::Quaternion<F>) -> Self {
        Quaternion::new(q.s, q.v.x, q.v.y, q.v.z)
    }
}

impl<F: Real> From<Dcm<F>> for mint::RowMatrix3<F> {
    fn from(c: Dcm<F>) -> Self {
        c.rows.into()
    }
}

impl<F: Real> From<mint::RowMatrix3<F>> for Dcm<F> {
    fn from(m: mint::RowMatrix3<F>) -> Self {
        Dcm::from_rows(m.into())
    }
}

impl<F: Real> From<Dcm<F>> for mint::ColumnMatrix3<F> {
    fn from(c: Dcm<F>) -> Self {
        // Column j of the matrix is row j of its transpose.
        c.transpose().rows.into()
    }
}

impl<F: Real> From<mint::ColumnMatrix3<F>> for Dcm<F> {
    fn from(m: mint::ColumnMatrix3<F>) -> Self {
        let columns: [[F; 3]; 3] = m.into();
        Dcm::from_rows(columns).transpose()
    }
}

impl<F: Real> From<UnitQuaternion<F>> for mint::Quaternion<F> {
    fn from(q: UnitQuaternion<F>) -> Self {
        q.into_inner().into()
    }
}

impl<F: Real> TryFrom<mint::Quaternion<F>> for UnitQuaternion<F> {
    type Error = AttitudeError;

    /// Normalizes, as [`Quaternion::try_normalize`]: any finite nonzero quaternion is accepted
    /// (other libraries' unit quaternions are unit only to their rounding).
    fn try_from(q: mint::Quaternion<F>) -> Result<Self, AttitudeError> {
        Quaternion::from(q).try_normalize()
    }
}
