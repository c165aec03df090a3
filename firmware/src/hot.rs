//! The crate's public hot functions, each behind one `#[inline(never)]` wrapper.
//!
//! Never inlined so that every function keeps its own symbol: bench.sh reads its `.text` size
//! and what it calls (the soft-double check walks the call graph from these symbols), and the
//! bench calls it through a function pointer against an empty function of the same signature.
//! Everything takes and returns by reference or value exactly as firmware would.

use attitude::{AnoEuler, AttitudeError, Dcm, Math, Quaternion, Real, TextbookEuler, ZyxEuler};

/// `Quaternion::try_normalize_with::<M>`.
#[inline(never)]
pub fn normalize<F: Real, M: Math<F>>(q: &Quaternion<F>) -> Result<Quaternion<F>, AttitudeError> {
    q.try_normalize_with::<M>()
}

/// `Quaternion::normalize_or_identity` (default backend).
#[inline(never)]
pub fn normalize_or_identity<F: Real>(q: &Quaternion<F>) -> Quaternion<F> {
    q.normalize_or_identity()
}

/// `Quaternion::to_dcm` (eq. 9.2.34, no transcendental).
#[inline(never)]
pub fn to_dcm<F: Real>(q: &Quaternion<F>) -> Dcm<F> {
    q.to_dcm()
}

/// `Quaternion::to_dcm_unit_form` (eq. 9.2.33).
#[inline(never)]
pub fn to_dcm_unit_form<F: Real>(q: &Quaternion<F>) -> Dcm<F> {
    q.to_dcm_unit_form()
}

/// `Dcm::try_to_quaternion_with::<M>` (Shepperd).
#[inline(never)]
pub fn dcm_to_quaternion<F: Real, M: Math<F>>(c: &Dcm<F>) -> Result<Quaternion<F>, AttitudeError> {
    c.try_to_quaternion_with::<M>()
}

/// `Quaternion::to_textbook_euler_with::<M>`.
#[inline(never)]
pub fn to_textbook<F: Real, M: Math<F>>(q: &Quaternion<F>) -> TextbookEuler<F> {
    q.to_textbook_euler_with::<M>()
}

/// `Quaternion::to_zyx_euler_with::<M>`.
#[inline(never)]
pub fn to_zyx<F: Real, M: Math<F>>(q: &Quaternion<F>) -> ZyxEuler<F> {
    q.to_zyx_euler_with::<M>()
}

/// `Quaternion::to_ano_euler_with::<M>`.
#[inline(never)]
pub fn to_ano<F: Real, M: Math<F>>(q: &Quaternion<F>) -> AnoEuler<F> {
    q.to_ano_euler_with::<M>()
}

/// `TextbookEuler::to_quaternion_with::<M>` (from_euler).
#[inline(never)]
pub fn from_textbook<F: Real, M: Math<F>>(e: &TextbookEuler<F>) -> Quaternion<F> {
    e.to_quaternion_with::<M>()
}

/// `ZyxEuler::to_quaternion_with::<M>` (from_euler).
#[inline(never)]
pub fn from_zyx<F: Real, M: Math<F>>(e: &ZyxEuler<F>) -> Quaternion<F> {
    e.to_quaternion_with::<M>()
}

/// `AnoEuler::to_quaternion_with::<M>` (from_euler).
#[inline(never)]
pub fn from_ano<F: Real, M: Math<F>>(e: &AnoEuler<F>) -> Quaternion<F> {
    e.to_quaternion_with::<M>()
}
