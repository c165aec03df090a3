//! Turns fuzzer bytes into f32/f64 bit patterns (every pattern reachable), shared by the targets.
#![allow(dead_code)]

use attitude::{Quaternion, Real};

/// `N` f32 values from the first 4·N bytes (zero-padded).
pub fn f32s<const N: usize>(data: &[u8]) -> [f32; N] {
    let mut out = [0f32; N];
    for (i, x) in out.iter_mut().enumerate() {
        let mut b = [0u8; 4];
        for (j, byte) in b.iter_mut().enumerate() {
            *byte = data.get(4 * i + j).copied().unwrap_or(0);
        }
        *x = f32::from_bits(u32::from_le_bytes(b));
    }
    out
}

/// `N` f64 values from the first 8·N bytes (zero-padded).
pub fn f64s<const N: usize>(data: &[u8]) -> [f64; N] {
    let mut out = [0f64; N];
    for (i, x) in out.iter_mut().enumerate() {
        let mut b = [0u8; 8];
        for (j, byte) in b.iter_mut().enumerate() {
            *byte = data.get(8 * i + j).copied().unwrap_or(0);
        }
        *x = f64::from_bits(u64::from_le_bytes(b));
    }
    out
}

/// Finite, and at least one component nonzero: the input every function accepts.
pub fn good<F: Real>(q: &Quaternion<F>) -> bool {
    let c = q.to_array();
    c.iter().all(|x| x.is_finite()) && c.iter().any(|&x| x != F::ZERO)
}

/// | |q|² − 1 | in f64.
pub fn unit_error<F: Real>(q: &Quaternion<F>) -> f64 {
    (q.norm_squared().to_f64() - 1.0).abs()
}
