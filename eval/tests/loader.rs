//! The BROAD trial loader (`attitude_eval::trial`): the committed sample, malformed input
//! that must give an error naming the line, never a panic, and non-finite sensor values that
//! load as bad samples.

use attitude_eval::trial;
use std::io::Write;
use std::path::{Path, PathBuf};

use attitude_eval::sample::DEFAULT_RATE_HZ;
use trial::{load, parse, trial_name, LoadError};

const SAMPLE: &str = "../examples/data/07_undisturbed_fast_rotation_B_first60s.csv.gz";
const HEADER: &str =
    "gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,opt_w,opt_x,opt_y,opt_z,movement";
const ROW_REF: &str = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,1,0,0,0,1";
const ROW_NOREF: &str = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,,,,,0";

fn sample_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(SAMPLE)
}

fn parse_text(text: &str) -> Result<trial::Trial, LoadError> {
    parse(text.as_bytes(), "test.csv", "test".into())
}

/// The 1-based line of a format error (panics in the test if it is another error).
fn error_line(text: &str) -> usize {
    match parse_text(text) {
        Err(LoadError::Format { line, .. }) => line,
        other => panic!("expected a format error, got {other:?}"),
    }
}

#[test]
fn committed_sample_loads() {
    let t = load(&sample_path()).expect("sample loads");
    assert_eq!(t.name, "07_undisturbed_fast_rotation_B_first60s");
    assert_eq!(t.samples.len(), 17_143);
    assert!((t.rate_hz - 285.714_285_7).abs() < 1e-6);
    let moving = t.samples.iter().filter(|s| s.movement).count();
    let scored = t
        .samples
        .iter()
        .filter(|s| s.movement && s.opt.is_some())
        .count();
    assert_eq!(moving, 9_570);
    assert!(scored > 9_000, "{scored}");
    // Values as converted: the accelerometer of the resting start reads about +g on z.
    let a = t.samples[0].acc_m_s2;
    assert!((a[2] - 9.81).abs() < 0.2, "{a:?}");
}

#[test]
fn plain_csv_and_gzip_give_the_same_trial() {
    let text = format!("# x; sampling_rate_hz=100\n{HEADER}\n{ROW_REF}\n{ROW_NOREF}\n");
    let dir = std::env::temp_dir().join(format!("broad_loader_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plain = dir.join("t.csv");
    std::fs::write(&plain, &text).unwrap();
    let gz = dir.join("t.csv.gz");
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    enc.write_all(text.as_bytes()).unwrap();
    std::fs::write(&gz, enc.finish().unwrap()).unwrap();

    let a = load(&plain).unwrap();
    let b = load(&gz).unwrap();
    assert_eq!(a.samples, b.samples);
    assert_eq!(a.rate_hz, 100.0);
    assert_eq!(a.samples.len(), 2);
    assert_eq!(a.samples[0].opt, Some([1.0, 0.0, 0.0, 0.0]));
    assert!(a.samples[0].movement);
    assert_eq!(a.samples[1].opt, None);
    assert!(!a.samples[1].movement);
    // Corrupt gzip: an error, not a panic.
    std::fs::write(dir.join("bad.csv.gz"), [0x1f, 0x8b, 8, 0, 1, 2, 3]).unwrap();
    assert!(load(&dir.join("bad.csv.gz")).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn missing_file_is_an_io_error() {
    match load(Path::new("/nonexistent/trial.csv.gz")) {
        Err(e @ LoadError::Io(..)) => assert!(e.to_string().contains("/nonexistent/trial.csv.gz")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn rate_defaults_when_not_stated() {
    let t = parse_text(&format!("{HEADER}\n{ROW_REF}\n")).unwrap();
    assert_eq!(t.rate_hz, DEFAULT_RATE_HZ);
}

#[test]
fn malformed_input_names_the_line() {
    // No column line at all.
    assert_eq!(error_line(""), 0);
    assert_eq!(error_line("# only a comment\n"), 0);
    // Wrong column line.
    assert_eq!(error_line("a,b,c\n1,2,3\n"), 1);
    // Header but no samples.
    assert_eq!(error_line(&format!("{HEADER}\n")), 0);
    // Too few columns, on line 3.
    assert_eq!(error_line(&format!("{HEADER}\n{ROW_REF}\n1,2,3\n")), 3);
    // A cell that is not a number.
    let bad = ROW_REF.replacen("0.2", "zwei", 1);
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    // A non-finite reference is malformed (a sensor value is only a bad sample, below).
    let bad = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,NaN,0,0,0,1";
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    let bad = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,1,inf,0,0,1";
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    // Reference partly missing.
    let bad = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,1,,0,0,1";
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    // Reference that is not a rotation.
    let bad = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,0,0,0,0,1";
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    // Movement flag other than 0/1.
    let bad = "0.1,0.2,0.3,0.0,0.0,9.81,20,0,-40,1,0,0,0,2";
    assert_eq!(error_line(&format!("{HEADER}\n{bad}\n")), 2);
    // Unusable sampling rate.
    assert_eq!(
        error_line(&format!("# sampling_rate_hz=-5\n{HEADER}\n{ROW_REF}\n")),
        1
    );
    assert_eq!(
        error_line(&format!(
            "# a; sampling_rate_hz=fast\n{HEADER}\n{ROW_REF}\n"
        )),
        1
    );
}

#[test]
fn messages_say_file_and_line() {
    let e = parse_text(&format!("{HEADER}\n1,2\n"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("test.csv:2:"), "{e}");
    assert!(e.contains("columns"), "{e}");
}

#[test]
fn trial_names_drop_the_extension() {
    assert_eq!(trial_name(Path::new("/a/b/02_x_B.csv.gz")), "02_x_B");
    assert_eq!(trial_name(Path::new("c.csv")), "c");
    assert_eq!(trial_name(Path::new("d.gz")), "d");
    assert_eq!(trial_name(Path::new("e.txt")), "e.txt");
}

#[test]
fn non_finite_sensor_values_load_as_bad_samples() {
    let rows = [
        ROW_REF.replacen("0.2", "NaN", 1),
        ROW_REF.replacen("9.81", "inf", 1),
        ROW_REF.replacen("-40", "-inf", 1),
        ROW_REF.replacen("0.1", "nan", 1),
        ROW_REF.to_string(),
    ];
    let t = parse_text(&format!("{HEADER}\n{}\n", rows.join("\n"))).unwrap();
    assert_eq!(t.samples.len(), 5);
    let finite: Vec<bool> = t.samples.iter().map(|s| s.is_finite()).collect();
    assert_eq!(finite, [false, false, false, false, true]);
    assert!(t.samples[0].gyro_rad_s[1].is_nan());
    assert_eq!(t.samples[1].acc_m_s2[2], f64::INFINITY);
    assert_eq!(t.samples[2].mag_ut[2], f64::NEG_INFINITY);
    // The rest of such a row is read as usual.
    assert_eq!(t.samples[0].opt, Some([1.0, 0.0, 0.0, 0.0]));
    assert!(t.samples[0].movement);
}

#[test]
fn a_truncated_gzip_stream_is_an_error_not_a_short_trial() {
    let mut text = format!("{HEADER}\n");
    for _ in 0..2000 {
        text.push_str(ROW_REF);
        text.push('\n');
    }
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    enc.write_all(text.as_bytes()).unwrap();
    let gz = enc.finish().unwrap();
    let dir = std::env::temp_dir().join(format!("broad_loader_trunc_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let whole = dir.join("whole.csv.gz");
    std::fs::write(&whole, &gz).unwrap();
    assert_eq!(load(&whole).unwrap().samples.len(), 2000);
    for cut in [gz.len() - 4, gz.len() / 2, 20] {
        let path = dir.join(format!("cut_{cut}.csv.gz"));
        std::fs::write(&path, &gz[..cut]).unwrap();
        match load(&path) {
            Err(e @ LoadError::Io(..)) => assert!(e.to_string().contains("cut_"), "{e}"),
            other => panic!("cut at {cut}: {other:?}"),
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
