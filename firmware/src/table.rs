//! The reference vectors as build.rs packed them (see build.rs for the layout).

use attitude_eval::reference::{dequantize_angle, Row};

include!(concat!(env!("OUT_DIR"), "/reference_layout.rs"));

static TABLE: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/reference.bin"));

/// Every reference row, in file order.
pub fn rows() -> impl Iterator<Item = Row<'static>> {
    TABLE.chunks_exact(ROW_BYTES).map(decode)
}

/// The first `BENCH_QUATERNIONS` quaternions of kind `uniform`, `[w, x, y, z]`, in file order:
/// the bench's inputs, stored apart so that the bench does not link the whole table.
pub fn bench_quaternions() -> [[f32; 4]; BENCH_QUATERNIONS] {
    static BENCH: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/bench_quaternions.bin"));
    let mut out = [[0.0; 4]; BENCH_QUATERNIONS];
    for (q, bytes) in out.iter_mut().zip(BENCH.chunks_exact(16)) {
        for (c, b) in q.iter_mut().zip(bytes.chunks_exact(4)) {
            *c = f32::from_le_bytes(b.try_into().unwrap_or([0; 4]));
        }
    }
    out
}

/// Number of rows.
pub fn len() -> usize {
    TABLE.len() / ROW_BYTES
}

fn decode(bytes: &[u8]) -> Row<'static> {
    // `chunks_exact` hands out exactly ROW_BYTES, so every read below is in range; the
    // fallbacks (empty kind, zero) only keep the code free of panic paths.
    let f32_at = |i: usize| {
        let mut b = [0u8; 4];
        if let Some(src) = bytes.get(i..i + 4) {
            b.copy_from_slice(src);
        }
        f32::from_le_bytes(b)
    };
    let i32_at = |i: usize| {
        let mut b = [0u8; 4];
        if let Some(src) = bytes.get(i..i + 4) {
            b.copy_from_slice(src);
        }
        i32::from_le_bytes(b)
    };
    let kind = bytes
        .first()
        .and_then(|&k| KINDS.get(usize::from(k)))
        .copied()
        .unwrap_or("");
    let angle = |k: usize| dequantize_angle(i32_at(17 + 4 * k));
    Row {
        kind,
        q: [f32_at(1), f32_at(5), f32_at(9), f32_at(13)],
        textbook: [angle(0), angle(1), angle(2)],
        zyx: [angle(3), angle(4), angle(5)],
        ano: [angle(6), angle(7), angle(8)],
    }
}
