//! Turning an attitude about the vertical to a given heading (the textbook's ENU heading Ψ,
//! positive north-by-east, i.e. clockwise seen from above), tilt unchanged.

use crate::error::AttitudeError;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;

/// The rotation about ENU up, as a quaternion `r`, such that `r ⊗ q` has heading
/// `heading_rad` and the tilt of `q`. `q` must be a unit quaternion.
///
/// The current heading is atan2(T12, T22) (eq. 9.2.41); at pitch ±90° it is not observable
/// and that atan2 returns the angle of rounding noise, so the result then has a well-defined
/// but arbitrary split between heading and roll. `Err(NonFinite)` for a NaN or ±∞ heading.
pub(crate) fn turn_to_heading<F: Real, M: Math<F>>(
    q: &Quaternion<F>,
    heading_rad: F,
) -> Result<Quaternion<F>, AttitudeError> {
    if !heading_rad.is_finite() {
        return Err(AttitudeError::NonFinite);
    }
    let (q0, q1, q2, q3) = (q.q0, q.q1, q.q2, q.q3);
    let t12 = F::TWO * (q1 * q2 - q0 * q3);
    let t22 = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3;
    let current = M::atan2(t12, t22);
    // C_b^n = Rz(−Ψ)·Rx(θ)·Ry(γ): raising Ψ by Δ is Rz(−Δ) applied in the navigation frame.
    let (s, c) = M::sin_cos((current - heading_rad) * F::HALF);
    Ok(Quaternion::new(c, F::ZERO, F::ZERO, s))
}
