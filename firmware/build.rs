//! Build script: picks the memory map for the target's QEMU machine and converts the committed
//! scipy reference vectors into a compact binary table (the CSV text, 520 kB, would not fit the
//! micro:bit's 256 kB of flash; the binary form is 53 bytes a row, 122 kB in all).

use std::env;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use attitude_eval::{slice, trial};

/// Bytes per row: kind index, 4 × f32 quaternion, 9 × i32 angles.
const ROW_BYTES: usize = 1 + 4 * 4 + 9 * 4;
/// Angles are stored as round(angle · 2^29) in an i32 (|angle| ≤ π < 4): a quantization error
/// of at most 2^-30 ≈ 9.3e-10 rad, under 0.05 % of the tightest bound checked (2e-6 rad). The
/// host parity test quantizes with the same constant.
use attitude_eval::reference::ANGLE_UNITS_PER_RAD;
/// Quaternions the bench times each function over (`table::bench_quaternions`).
const BENCH_QUATERNIONS: usize = 32;

fn main() {
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let target = env::var("TARGET").expect("cargo sets TARGET");

    // One QEMU machine per target: mps2-an386 (Cortex-M4F) and microbit (nRF51, Cortex-M0).
    let machine = if target.starts_with("thumbv7em") {
        "mps2-an386"
    } else if target.starts_with("thumbv6m") {
        "microbit"
    } else {
        panic!("no QEMU machine for target {target}; build with --target thumbv7em-none-eabihf or thumbv6m-none-eabi")
    };
    let memory = format!("memory/{machine}.x");
    fs::copy(&memory, out.join("memory.x")).expect("copy memory.x");
    println!("cargo:rerun-if-changed={memory}");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-env=FIRMWARE_MACHINE={machine}");

    let csv_path = "../tests/data/reference_vectors.csv";
    println!("cargo:rerun-if-changed={csv_path}");
    let csv = fs::read_to_string(csv_path).expect("read the reference vectors");
    let mut kinds: Vec<String> = Vec::new();
    let mut table = Vec::new();
    for line in csv.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 14, "bad reference row {line}");
        let kind = match kinds.iter().position(|k| k == fields[0]) {
            Some(i) => i,
            None => {
                kinds.push(fields[0].to_string());
                kinds.len() - 1
            }
        };
        table.push(u8::try_from(kind).expect("fewer than 256 kinds"));
        // Parsed exactly as the host tests parse them (str::parse), so both see the same bits.
        for field in &fields[1..5] {
            let v: f32 = field.parse().expect("f32 quaternion component");
            table.extend_from_slice(&v.to_le_bytes());
        }
        for field in &fields[5..14] {
            let v: f64 = field.parse().expect("f64 angle");
            let units = (v * ANGLE_UNITS_PER_RAD).round();
            assert!(units.abs() < i32::MAX as f64, "angle out of range: {v}");
            table.extend_from_slice(&(units as i32).to_le_bytes());
        }
    }
    assert_eq!(table.len() % ROW_BYTES, 0);
    // The bench's inputs, the first BENCH_QUATERNIONS `uniform` quaternions, in a file of their
    // own: the bench links 512 bytes instead of the whole table, which the micro:bit's flash
    // cannot hold beside the bench's code.
    let uniform = kinds
        .iter()
        .position(|k| k == "uniform")
        .expect("uniform rows") as u8;
    let bench: Vec<u8> = table
        .chunks_exact(ROW_BYTES)
        .filter(|row| row[0] == uniform)
        .take(BENCH_QUATERNIONS)
        .flat_map(|row| row[1..17].to_vec())
        .collect();
    assert_eq!(bench.len(), 16 * BENCH_QUATERNIONS, "too few uniform rows");
    fs::write(out.join("bench_quaternions.bin"), &bench).expect("write bench_quaternions.bin");
    assert!(table.len() / ROW_BYTES > 2000, "reference file truncated");
    fs::write(out.join("reference.bin"), &table).expect("write reference.bin");

    let mut src = String::new();
    writeln!(src, "/// Kind labels, indexed by each row's first byte.").unwrap();
    writeln!(src, "pub const KINDS: &[&str] = &{kinds:?};").unwrap();
    writeln!(src, "/// Bytes per row in `reference.bin`.").unwrap();
    writeln!(src, "pub const ROW_BYTES: usize = {ROW_BYTES};").unwrap();
    writeln!(src, "/// Quaternions in `bench_quaternions.bin`.").unwrap();
    writeln!(
        src,
        "pub const BENCH_QUATERNIONS: usize = {BENCH_QUATERNIONS};"
    )
    .unwrap();
    fs::write(out.join("reference_layout.rs"), src).expect("write reference_layout.rs");

    write_broad_slice(&out);
}

/// Packs the BROAD slice (`attitude_eval::slice`) into `broad_slice.bin`: the sample period's f32
/// bits, then the samples.
fn write_broad_slice(out: &Path) {
    let path = Path::new("..").join(slice::TRIAL_FILE);
    println!("cargo:rerun-if-changed={}", path.display());
    let trial = trial::load(&path).unwrap_or_else(|e| panic!("BROAD slice: {e}"));
    let end = slice::FIRST_SAMPLE + slice::SAMPLES;
    let samples = trial
        .samples
        .get(slice::FIRST_SAMPLE..end)
        .expect("trial too short");
    let mut bin = slice::dt_s(trial.rate_hz).to_le_bytes().to_vec();
    for s in samples {
        bin.extend_from_slice(&s.to_f32().to_bytes());
    }
    fs::write(out.join("broad_slice.bin"), bin).expect("write broad_slice.bin");
}
