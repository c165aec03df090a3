//! A baseline that is not the crate: ANO's `to_euler` ported naively to `libm`, with
//! `libm::asinf` for pitch. The bench shows what it costs next to the crate's functions, and
//! bench.sh shows that it links the soft-double routines the crate avoids (on the Cortex-M4F,
//! `asinf` evaluates |x| ≥ 0.5 in f64, which that FPU cannot do).

/// (roll, pitch, yaw) in radians by ANO's formulas, pitch by plain `asinf` (NaN beyond ±1).
#[inline(never)]
pub fn ano_with_asinf(q: &attitude::Quaternion<f32>) -> [f32; 3] {
    let attitude::Quaternion { q0, q1, q2, q3 } = *q;
    [
        libm::atan2f(2.0 * (q0 * q1 + q2 * q3), 1.0 - 2.0 * (q1 * q1 + q2 * q2)),
        libm::asinf(2.0 * (q0 * q2 - q1 * q3)),
        libm::atan2f(2.0 * (q1 * q2 - q0 * q3), 2.0 * (q0 * q0 + q1 * q1) - 1.0),
    ]
}
