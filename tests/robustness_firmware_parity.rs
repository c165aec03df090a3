//! The firmware's reference check (firmware/src/reference.rs, included verbatim) run on the
//! host, and the bit-for-bit comparison of its result checksums with the target's.
//!
//! Plain `cargo test` runs the check and prints the host checksums. firmware/run.sh then sets
//! `ATTITUDE_TARGET_LOGS` to the QEMU transcripts (colon-separated paths) and runs this test
//! again, which fails unless every `checksum <backend> <family> <hex>` line of every transcript
//! equals the host's value.

use attitude::Math;
use attitude_eval::reference;
use reference::{
    check_row, dequantize_angle, row_errors, Bounded, Checksums, Errors, Row, Tally,
    ANGLE_UNITS_PER_RAD,
};

struct OwnedRow {
    kind: String,
    q: [f32; 4],
    angles: [f64; 9],
}

fn rows() -> Vec<OwnedRow> {
    let text = include_str!("data/reference_vectors.csv");
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 14, "bad reference row {line}");
            // Parsed exactly as firmware/build.rs parses them, so both sides see the same bits.
            let mut q = [0f32; 4];
            for (dst, src) in q.iter_mut().zip(&f[1..5]) {
                *dst = src.parse().unwrap();
            }
            // Quantized as build.rs stores them for the target (see ANGLE_UNITS_PER_RAD).
            let mut angles = [0f64; 9];
            for (dst, src) in angles.iter_mut().zip(&f[5..14]) {
                let v: f64 = src.parse().unwrap();
                *dst = dequantize_angle((v * ANGLE_UNITS_PER_RAD).round() as i32);
            }
            OwnedRow {
                kind: f[0].to_string(),
                q,
                angles,
            }
        })
        .collect()
}

fn view(r: &OwnedRow) -> Row<'_> {
    let a = r.angles;
    Row {
        kind: &r.kind,
        q: r.q,
        textbook: [a[0], a[1], a[2]],
        zyx: [a[3], a[4], a[5]],
        ano: [a[6], a[7], a[8]],
    }
}

struct Run {
    tally: Tally,
    sums: Checksums,
    worst: Errors,
    failures: Vec<String>,
}

fn run<M: Math<f32> + Bounded>(rows: &[OwnedRow]) -> Run {
    let mut out = Run {
        tally: Tally::default(),
        sums: Checksums::default(),
        worst: Errors::default(),
        failures: Vec::new(),
    };
    for r in rows {
        let errors = row_errors::<M>(&view(r), &mut out.sums);
        out.worst.worst(&errors);
        let failed = errors.failed(&M::BOUNDS);
        // The firmware calls check_row; it must agree with the split used here.
        assert_eq!(check_row::<M>(&view(r), &mut Checksums::default()), failed);
        out.tally.count(failed);
        if failed != 0 {
            out.failures
                .push(format!("{} {:?}: checks {failed:#06x}", r.kind, r.q));
        }
    }
    out
}

/// (backend, family, value) for every backend the firmware runs; keep in step with
/// `for_each_backend!` in firmware/src/lib.rs.
fn host_checksums(rows: &[OwnedRow]) -> Vec<(String, String, u64)> {
    let mut out = Vec::new();
    let mut add = |backend: &str, sums: Checksums| {
        for (family, value) in sums.named() {
            out.push((backend.to_string(), family.to_string(), value));
        }
    };
    add("libm", run::<attitude::Libm>(rows).sums);
    add("fast", run::<attitude::Fast>(rows).sums);
    add("micromath", run::<attitude::Micromath>(rows).sums);
    out
}

fn check_backend<M: Math<f32> + Bounded>(name: &str) {
    let rows = rows();
    assert!(rows.len() > 2000);
    let r = run::<M>(&rows);
    for (family, value) in r.sums.named() {
        println!("checksum {name} {family} {value:016x}");
    }
    println!("{name} worst errors: {:#?}", r.worst);
    assert!(
        r.failures.is_empty(),
        "{name}: {} of {} rows failed:\n{}",
        r.tally.failed,
        rows.len(),
        r.failures.join("\n")
    );
    // The check is deterministic: a second run folds the same bits.
    assert_eq!(run::<M>(&rows).sums, r.sums);
}

#[test]
fn firmware_reference_check_passes_on_the_host_libm() {
    check_backend::<attitude::Libm>("libm");
}

#[test]
fn firmware_reference_check_passes_on_the_host_fast() {
    check_backend::<attitude::Fast>("fast");
}

#[test]
fn firmware_reference_check_passes_on_the_host_micromath() {
    check_backend::<attitude::Micromath>("micromath");
}

/// Backends whose host build takes another code path than the Cortex-M build on purpose, and
/// why. Their results must be the same bits on every target (the M4F and the M0 run the same
/// code), and meet the same bounds on both sides, but need not equal the host's bits.
const HOST_PATH_DIFFERS: &[(&str, &str)] = &[(
    "fast",
    "Fast::sqrt is libm's hardware root (correctly rounded) on x86_64 with SSE2 and on \
     AArch64, and a Newton kernel (within 1 ulp) elsewhere, Cortex-M included \
     (src/math/fast_sqrt.rs)",
)];

fn target_checksums(path: &str) -> Vec<(String, String, u64)> {
    let log = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut target = Vec::new();
    for line in log.lines() {
        let parts: Vec<&str> = line.split_whitespace().collect();
        if let ["checksum", backend, family, hex] = parts[..] {
            let value = u64::from_str_radix(hex, 16).unwrap();
            target.push((backend.to_string(), family.to_string(), value));
        }
    }
    target
}

#[test]
fn target_checksums_equal_the_host_bit_for_bit() {
    let Ok(paths) = std::env::var("ATTITUDE_TARGET_LOGS") else {
        println!("ATTITUDE_TARGET_LOGS not set: firmware/run.sh sets it to the QEMU transcripts");
        return;
    };
    let host = host_checksums(&rows());
    let mut first_target: Option<Vec<(String, String, u64)>> = None;
    for path in paths.split(':').filter(|p| !p.is_empty()) {
        let target = target_checksums(path);
        assert_eq!(
            target.len(),
            host.len(),
            "{path}: unexpected checksum lines"
        );
        let mut same = 0;
        let mut by_design: Vec<String> = Vec::new();
        for (backend, family, want) in &host {
            let got = target
                .iter()
                .find(|(b, f, _)| b == backend && f == family)
                .map(|t| t.2);
            let reason = HOST_PATH_DIFFERS.iter().find(|(b, _)| b == backend);
            match reason {
                None => assert_eq!(
                    got,
                    Some(*want),
                    "{path}: {backend} {family}: target {got:x?}, host {want:016x}"
                ),
                Some(_) if got == Some(*want) => {}
                Some(_) => {
                    assert!(got.is_some(), "{path}: no {backend} {family} checksum");
                    by_design.push(format!("{backend} {family}"));
                }
            }
            if got == Some(*want) {
                same += 1;
            }
        }
        // Every target must agree with every other, whatever the host does.
        match &first_target {
            None => first_target = Some(target),
            Some(first) => assert_eq!(first, &target, "{path}: targets disagree"),
        }
        println!("{path}: {same} checksums equal the host's");
        if !by_design.is_empty() {
            println!(
                "{path}: {} differ from the host by design ({}) and equal the other target's: {}",
                by_design.len(),
                by_design.join(", "),
                HOST_PATH_DIFFERS
                    .iter()
                    .map(|(b, why)| format!("{b}: {why}"))
                    .collect::<Vec<_>>()
                    .join("; ")
            );
        }
    }
}
