//! Command-line parsing and filter construction of the `broad` example: every wrong input is
//! an error message, never a panic.

use args::{parse, Backend, Command, Precision};
use attitude_eval::{args, filters};
use filters::{build, FilterSpec};

fn p(args: &[&str]) -> Result<Command, String> {
    parse(args.iter().map(|s| s.to_string()))
}

fn spec(name: &str, params: &[(&str, f64)]) -> FilterSpec {
    FilterSpec {
        name: name.into(),
        params: params.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    }
}

#[test]
fn write_bias_takes_a_directory() {
    let Ok(Command::Run(a)) = p(&["--write-bias", "biases", "a.csv"]) else {
        panic!()
    };
    assert_eq!(a.bias_dir.unwrap().to_str(), Some("biases"));
    assert!(a.quaternion_dir.is_none());
    assert!(p(&["a.csv", "--write-bias"]).is_err());
}

#[test]
fn defaults_run_the_recommended_filter() {
    let Ok(Command::Run(a)) = p(&["a.csv.gz", "b.csv"]) else {
        panic!()
    };
    assert_eq!(a.filter.name, filters::RECOMMENDED);
    assert!(a.filter.params.is_empty());
    assert_eq!(a.files.len(), 2);
    assert_eq!(a.precision, Precision::F32);
    assert!(a.plot.is_none() && a.quaternion_dir.is_none() && !a.time && !a.stats);
    assert_eq!(a.math, Backend::Libm);
    let Ok(Command::Run(a)) = p(&["--math", "fast", "--stats", "a.csv"]) else {
        panic!()
    };
    assert_eq!(a.math, Backend::Fast);
    assert!(a.stats);
}

#[test]
fn options_are_read() {
    let Ok(Command::Run(a)) = p(&[
        "--filter",
        "mahony",
        "--param",
        "kp=0.5",
        "--param",
        " ki = 0.01 ",
        "--plot",
        "x.svg",
        "--write-quaternions",
        "out",
        "--precision",
        "f64",
        "--time",
        "t.csv.gz",
    ]) else {
        panic!()
    };
    assert_eq!(a.filter, spec("mahony", &[("kp", 0.5), ("ki", 0.01)]));
    assert_eq!(a.plot.unwrap().to_str(), Some("x.svg"));
    assert_eq!(a.quaternion_dir.unwrap().to_str(), Some("out"));
    assert_eq!(a.precision, Precision::F64);
    assert!(a.time);
    assert_eq!(p(&["--help"]), Ok(Command::Help));
}

#[test]
fn bad_command_lines_are_errors() {
    for bad in [
        &[][..],
        &["--filter"],
        &["--filter", "a", "--filter", "b", "x.csv"],
        &["--param", "kp", "x.csv"],
        &["--param", "=1", "x.csv"],
        &["--param", "kp=fast", "x.csv"],
        &["--param", "kp=inf", "x.csv"],
        &["--param", "kp=NaN", "x.csv"],
        &["--plot"],
        &["--precision", "f16", "x.csv"],
        &["--math", "cordic", "x.csv"],
        &["--math"],
        &["--frobnicate", "x.csv"],
        &["--filter", "mahony"],
    ] {
        let r = p(bad);
        assert!(r.is_err(), "{bad:?} gave {r:?}");
        assert!(!r.unwrap_err().is_empty());
    }
}

#[test]
fn every_filter_builds_with_its_defaults() {
    for name in filters::names() {
        assert!(
            build::<f32, attitude::Libm>(&spec(name, &[])).is_ok(),
            "{name}"
        );
        assert!(
            build::<f64, attitude::Libm>(&spec(name, &[])).is_ok(),
            "{name}"
        );
    }
}

#[test]
fn unknown_filter_or_parameter_and_invalid_values_are_refused() {
    let err = |s: FilterSpec| build::<f32, attitude::Libm>(&s).err().unwrap_or_default();
    assert!(err(spec("kalman", &[])).contains("unknown filter"));
    assert!(err(spec("mahony", &[("beta", 0.1)])).contains("no parameter"));
    assert!(err(spec("madgwick", &[("kp", 0.1)])).contains("no parameter"));
    assert!(err(spec("decoupled", &[("kp", 0.1)])).contains("no parameter"));
    assert!(err(spec("mahony", &[("kp", -1.0)])).contains("kp"));
    assert!(err(spec("madgwick", &[("beta", -0.1)])).contains("beta"));
    assert!(err(spec("madgwick", &[("halve_mag_reference", 0.5)])).contains("0 or 1"));
    assert!(err(spec("decoupled", &[("tau_acc_s", 0.0)])).contains("tau_acc_s"));
    assert!(err(spec("decoupled", &[("mag_dip_deg", -3.0)])).contains("mag_dip_rad"));
    // A value that overflows f32 is not finite there and must be refused too.
    assert!(err(spec("decoupled", &[("tau_mag_s", 1e300)])).contains("tau_mag_s"));
    assert!(build::<f32, attitude::Libm>(&spec(
        "decoupled",
        &[("tau_acc_s", 2.0), ("tau_mag_s", 20.0)]
    ))
    .is_ok());
}

#[test]
fn start_fraction_is_read_and_checked() {
    let Ok(Command::Run(a)) = p(&["a.csv"]) else {
        panic!()
    };
    assert_eq!(a.start_fraction, 0.0);
    let Ok(Command::Run(a)) = p(&["--start-fraction", "0.5", "a.csv"]) else {
        panic!()
    };
    assert_eq!(a.start_fraction, 0.5);
    for bad in ["1", "1.5", "-0.1", "nan", "inf", "half", ""] {
        let e = p(&["--start-fraction", bad, "a.csv"]).unwrap_err();
        assert!(e.contains("--start-fraction"), "{bad}: {e}");
    }
    assert!(p(&["a.csv", "--start-fraction"])
        .unwrap_err()
        .contains("needs a value"));
}

#[test]
fn frame_and_mounting_are_read_and_checked() {
    use attitude::frames::BoardRotation;
    use attitude_eval::frame::Frame;
    let Ok(Command::Run(a)) = p(&["a.csv"]) else {
        panic!()
    };
    assert_eq!((a.frame, a.mounting), (Frame::EnuRfu, BoardRotation::None));
    for (name, frame) in [
        ("enu-rfu", Frame::EnuRfu),
        ("ned-frd", Frame::NedFrd),
        ("nwu-flu", Frame::NwuFlu),
    ] {
        let Ok(Command::Run(a)) = p(&["--frame", name, "--mounting", "roll_180_yaw_90", "a.csv"])
        else {
            panic!("{name}")
        };
        assert_eq!(a.frame, frame);
        assert_eq!(frame.name(), name);
        assert_eq!(a.mounting, BoardRotation::Roll180Yaw90);
    }
    // Every PX4 name parses to its rotation.
    for r in BoardRotation::ALL {
        let Ok(Command::Run(a)) = p(&["--mounting", r.name(), "a.csv"]) else {
            panic!("{r}")
        };
        assert_eq!(a.mounting, r);
    }
    // Wrong names are usage errors listing the valid ones.
    let e = p(&["--frame", "ned", "a.csv"]).unwrap_err();
    assert!(
        e.contains("enu-rfu") && e.contains("ned-frd") && e.contains("nwu-flu"),
        "{e}"
    );
    for bad in ["yaw_91", "ROTATION_YAW_90", "Yaw_90", " yaw_90", ""] {
        let e = p(&["--mounting", bad, "a.csv"]).unwrap_err();
        assert!(
            e.contains("yaw_90") && e.contains("roll_270_yaw_315"),
            "{bad}: {e}"
        );
    }
    assert!(p(&["--frame"]).is_err() && p(&["--mounting"]).is_err());
}

#[test]
fn frames_relabel_quaternions_to_enu_rfu() {
    use attitude_eval::frame::Frame;
    let q = [0.5, 0.1, -0.7, 0.3];
    assert_eq!(Frame::EnuRfu.to_enu_rfu(q), q);
    // NED/FRD (q0, q2, q1, −q3) of ENU/RFU, its own inverse; NWU/FLU (q0, q2, −q1, q3).
    assert_eq!(Frame::NedFrd.to_enu_rfu([0.5, -0.7, 0.1, -0.3]), q);
    assert_eq!(Frame::NwuFlu.to_enu_rfu([0.5, -0.7, -0.1, 0.3]), q);
}
