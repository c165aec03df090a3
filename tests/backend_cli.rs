//! The `euler` example's `--backend` flag: each backend answers, close to libm within its own
//! accuracy, and a bad name is a usage error.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn example() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap();
    let path = dir
        .join("examples")
        .join(format!("euler{}", std::env::consts::EXE_SUFFIX));
    assert!(path.exists(), "example not built at {path:?}");
    path
}

fn run(args: &[&str], input: &str) -> (i32, String) {
    let mut child = Command::new(example())
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
    )
}

fn degrees(line: &str) -> Vec<f64> {
    line.trim().split(',').map(|v| v.parse().unwrap()).collect()
}

const INPUT: &str = "0.9,0.1,0.3,-0.2\n0.5,0.5,0.5,0.5\n0.70710678,0,0.70710678,0\n";

#[test]
fn every_backend_answers_within_its_accuracy_of_libm() {
    for order in ["textbook", "ano", "zyx"] {
        let (code, libm) = run(&["--order", order, "--backend", "libm"], INPUT);
        assert_eq!(code, 0);
        for (backend, tol_deg) in [("fast", 1e-4), ("micromath", 2.0)] {
            let (code, out) = run(&["--order", order, "--backend", backend], INPUT);
            assert_eq!(code, 0, "{backend}");
            assert_eq!(out.lines().count(), 3);
            for (a, b) in out.lines().zip(libm.lines()) {
                for (x, y) in degrees(a).iter().zip(degrees(b)) {
                    let d = (x - y).abs().min(360.0 - (x - y).abs());
                    assert!(d <= tol_deg, "{order} {backend}: {a} vs {b}");
                }
            }
        }
    }
}

#[test]
fn fast_is_not_libm_bit_for_bit_but_the_default_is() {
    let (_, default) = run(&["--order", "zyx"], INPUT);
    let (_, libm) = run(&["--order", "zyx", "--backend=libm"], INPUT);
    let (_, fast) = run(&["--order", "zyx", "--backend=fast"], INPUT);
    if cfg!(not(any(
        feature = "default-fast",
        feature = "default-micromath"
    ))) {
        assert_eq!(default, libm);
    }
    // Different kernels: the flag really switches the backend.
    assert_ne!(fast, libm);
}

#[test]
fn an_unknown_backend_is_a_usage_error() {
    let (code, out) = run(&["--order", "zyx", "--backend", "cordic"], INPUT);
    assert_eq!((code, out.as_str()), (2, ""));
}
