//! The `euler` example as its users call it: the interface other tools depend on.

mod common;

use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
use attitude_eval::euler_line as line;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

use line::{parse_line, Line};

fn example() -> PathBuf {
    common::example_binary("euler")
}

fn run(args: &[&str], input: &str) -> (i32, String, String) {
    let mut child = Command::new(example())
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A usage error exits before reading: a broken pipe here is expected then.
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(',').map(|f| f.parse::<f64>().unwrap()).collect()
}

#[test]
fn converts_each_order_with_ten_significant_digits() {
    // Heading 30°, pitch 10°, roll −5° in the textbook's order, built in f64.
    let q = attitude::TextbookEuler::<f64>::from_degrees(
        HeadingDeg(30.0),
        PitchDeg(10.0),
        RollDeg(-5.0),
    )
    .to_quaternion();
    let input = format!("# comment\n\n{},{},{},{}\n", q.q0, q.q1, q.q2, q.q3);
    for precision in ["f32", "f64"] {
        let (code, out, err) = run(&["--order", "textbook", "--precision", precision], &input);
        assert_eq!(code, 0, "{err}");
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 1);
        let v = numbers(lines[0]);
        let tol = if precision == "f32" { 1e-4 } else { 1e-9 };
        assert!(
            (v[0] + 5.0).abs() < tol && (v[1] - 10.0).abs() < tol && (v[2] - 30.0).abs() < tol,
            "{v:?}"
        );
        for field in lines[0].split(',') {
            let digits = field.chars().filter(|c| c.is_ascii_digit()).count();
            assert!(digits >= 10, "{field}");
        }
    }
    let zyx = q.to_zyx_euler();
    let (_, out, _) = run(&["--order", "zyx", "--precision", "f64"], &input);
    let v = numbers(out.trim());
    assert!((v[0] - zyx.roll_deg()).abs() < 1e-9 && (v[2] - zyx.yaw_deg()).abs() < 1e-9);
    let ano = q.to_ano_euler();
    let (_, out, _) = run(&["--order=ano", "--precision=f64"], &input);
    let v = numbers(out.trim());
    assert!((v[1] - ano.pitch_deg()).abs() < 1e-9 && (v[2] - ano.yaw_deg()).abs() < 1e-9);
}

#[test]
fn malformed_lines_are_reported_and_the_rest_converted() {
    let input = "1,0,0,0\n1,2,3\nnot,a,quaternion,at all\n0,0,0,0\nnan,0,0,1\n0.7071068,0.7071068,0,0\n1,0,0,0,5\n";
    let (code, out, err) = run(&["--order", "zyx"], input);
    assert_eq!(code, 1);
    assert_eq!(out.lines().count(), 2, "{out}");
    for (n, text) in [
        (2, "1,2,3"),
        (3, "not,a"),
        (4, "0,0,0,0"),
        (5, "nan,0,0,1"),
        (7, "1,0,0,0,5"),
    ] {
        let line = err
            .lines()
            .find(|l| l.starts_with(&format!("line {n}:")))
            .unwrap_or_else(|| panic!("{err}"));
        assert!(line.contains(text), "{line}");
    }
    assert!(!err.contains("line 1:") && !err.contains("line 6:"));
}

#[test]
fn crlf_and_non_utf8_input() {
    let mut input = b"1,0,0,0\r\n".to_vec();
    input.extend_from_slice(b"\xff\xfe\n0,0,0,1\n");
    let mut child = Command::new(example())
        .args(["--order", "textbook"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(&input).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 2);
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 2:"));
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &[][..],
        &["--order", "xyz"],
        &["--order", "ano", "--precision", "f16"],
        &["--bogus"],
    ] {
        let (code, out, err) = run(args, "1,0,0,0\n");
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty() && err.contains("usage"), "{err}");
    }
}

#[test]
fn the_shipped_sample_converts_cleanly() {
    let sample = include_str!("../examples/data/attitudes.csv");
    for order in ["textbook", "ano", "zyx"] {
        let (code, out, err) = run(&["--order", order], sample);
        assert_eq!(code, 0, "{err}");
        let expected = sample
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
            .count();
        assert_eq!(out.lines().count(), expected);
    }
}

#[test]
fn parse_line_cases() {
    assert_eq!(parse_line::<f32>(""), Line::Skip);
    assert_eq!(parse_line::<f32>("   \t"), Line::Skip);
    assert_eq!(parse_line::<f32>("  # note"), Line::Skip);
    assert_eq!(
        parse_line::<f32>(" 1 , -0.5,2e-3,\t4\r"),
        Line::Quaternion([1.0, -0.5, 2e-3, 4.0])
    );
    assert!(matches!(parse_line::<f32>("1,2,3"), Line::Malformed(_)));
    assert!(matches!(parse_line::<f32>("1,2,3,4,5"), Line::Malformed(_)));
    assert!(matches!(parse_line::<f32>("1,,3,4"), Line::Malformed(_)));
    assert!(matches!(parse_line::<f64>("1;2;3;4"), Line::Malformed(_)));
    assert!(matches!(parse_line::<f64>("0x1,2,3,4"), Line::Malformed(_)));
}

// The --backend flag: each backend answers, close to libm within its own accuracy.

fn degrees(line: &str) -> Vec<f64> {
    line.trim().split(',').map(|v| v.parse().unwrap()).collect()
}

const INPUT: &str = "0.9,0.1,0.3,-0.2\n0.5,0.5,0.5,0.5\n0.70710678,0,0.70710678,0\n";

#[test]
fn every_backend_answers_within_its_accuracy_of_libm() {
    for order in ["textbook", "ano", "zyx"] {
        let (code, libm, _) = run(&["--order", order, "--backend", "libm"], INPUT);
        assert_eq!(code, 0);
        for (backend, tol_deg) in [("fast", 1e-4), ("micromath", 2.0)] {
            let (code, out, _) = run(&["--order", order, "--backend", backend], INPUT);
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
fn the_default_backend_is_fast_in_f32_and_libm_in_f64() {
    let (_, default, _) = run(&["--order", "zyx"], INPUT);
    let (_, libm, _) = run(&["--order", "zyx", "--backend=libm"], INPUT);
    let (_, fast, _) = run(&["--order", "zyx", "--backend=fast"], INPUT);
    assert_eq!(default, fast);
    // Different kernels: the flag really switches the backend.
    assert_ne!(fast, libm);
    let (_, default64, _) = run(&["--order", "zyx", "--precision", "f64"], INPUT);
    let (_, libm64, _) = run(
        &["--order", "zyx", "--precision", "f64", "--backend=libm"],
        INPUT,
    );
    assert_eq!(default64, libm64);
}

#[test]
fn an_unknown_backend_is_a_usage_error() {
    let (code, out, _) = run(&["--order", "zyx", "--backend", "cordic"], INPUT);
    assert_eq!((code, out.as_str()), (2, ""));
}
