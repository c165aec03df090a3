//! Command-line parsing for the `broad` example, kept free of I/O so tests can include it.

use std::path::PathBuf;

use attitude::frames::BoardRotation;

use crate::filters::{FilterSpec, RECOMMENDED};
use crate::frame::{parse_mounting, Frame};

/// Arithmetic precision the filters run in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f32`, what flight-controller firmware runs (the default).
    F32,
    /// `f64`.
    F64,
}

/// The math backend the filters use (`attitude::{Libm, Micromath, Fast}`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// `libm`, the crate's default.
    Libm,
    /// `micromath`.
    Micromath,
    /// The crate's `Fast` kernels.
    Fast,
}

/// Everything the command line asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct Args {
    /// The filter and its parameter overrides.
    pub filter: FilterSpec,
    /// The trial files.
    pub files: Vec<PathBuf>,
    /// `--write-quaternions DIR`.
    pub quaternion_dir: Option<PathBuf>,
    /// `--write-bias DIR`.
    pub bias_dir: Option<PathBuf>,
    /// `--plot FILE.svg`.
    pub plot: Option<PathBuf>,
    /// `--time`: also report the host cost per update.
    pub time: bool,
    /// `--precision f32|f64`.
    pub precision: Precision,
    /// `--math libm|micromath|fast`.
    pub math: Backend,
    /// `--stats`: also print how many updates were corrected, gyro-only or rejected.
    pub stats: bool,
    /// `--start-fraction F`: the share of each trial's rows skipped before the start, in [0, 1).
    pub start_fraction: f64,
    /// `--frame enu-rfu|ned-frd|nwu-flu`: the convention of the files' columns and quaternions.
    pub frame: Frame,
    /// `--mounting NAME`: how the sensor sits on the body (v_body = R·v_sensor).
    pub mounting: BoardRotation,
}

/// What the command line wants.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Run the filter over the files.
    Run(Args),
    /// Print the usage text.
    Help,
}

/// The usage text.
pub const USAGE: &str = "\
usage: broad [--filter NAME] [--param KEY=VALUE]... [--write-quaternions DIR] [--write-bias DIR]
             [--plot FILE.svg] [--precision f32|f64] [--math libm|micromath|fast] [--time] [--stats]
             [--start-fraction F] [--frame enu-rfu|ned-frd|nwu-flu] [--mounting NAME]
             FILE.csv[.gz]...

Runs an orientation filter over BROAD trials (started from the first sample's accelerometer and
magnetometer; with --start-fraction F, 0 <= F < 1, the first F of the rows are skipped and the
filter starts from the first remaining one, a cold start in mid-motion) and prints, per file,
`NAME FILTER total=X heading=Y inclination=Z` (RMSE in degrees over the movement samples with a
reference), then the mean over the files.

--frame C: the files' sensor columns are in the body frame of C (enu-rfu: BROAD's own, the
default; ned-frd: PX4/ArduPilot, a flat accelerometer reads -g on z; nwu-flu: ANO/Fusion), their
reference quaternions, and those --write-quaternions writes, are that body relative to the
navigation frame of C, scalar first.
--write-bias DIR: DIR/NAME.csv gets the filter's gyro bias estimate after each update
(`bx,by,bz`, rad/s, in the body axes of the files' convention).
--mounting NAME: the sensor is mounted rotated on the body, v_body = R·v_sensor with
R = Rz(yaw)·Ry(pitch)·Rx(roll) about the axes of C's body frame; NAME is PX4's rotation name in
lower case without ROTATION_ (none, the default; yaw_90, roll_180, roll_180_yaw_90, pitch_270,
yaw_45, ...). The reference is the body's attitude, not the sensor's.";

/// Parses the arguments after the program name.
pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Command, String> {
    let mut name = None;
    let mut params = Vec::new();
    let mut files = Vec::new();
    let mut quaternion_dir = None;
    let mut bias_dir = None;
    let mut plot = None;
    let mut time = false;
    let mut stats = false;
    let mut math = Backend::Libm;
    let mut precision = Precision::F32;
    let mut start_fraction = 0.0;
    let mut frame = Frame::EnuRfu;
    let mut mounting = BoardRotation::None;
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        let mut value = |flag: &str| it.next().ok_or_else(|| format!("{flag} needs a value"));
        match arg.as_str() {
            "-h" | "--help" => return Ok(Command::Help),
            "--filter" => {
                if name.replace(value("--filter")?).is_some() {
                    return Err("--filter given twice".into());
                }
            }
            "--param" => params.push(parse_param(&value("--param")?)?),
            "--write-quaternions" => quaternion_dir = Some(PathBuf::from(value(&arg)?)),
            "--write-bias" => bias_dir = Some(PathBuf::from(value(&arg)?)),
            "--plot" => plot = Some(PathBuf::from(value(&arg)?)),
            "--time" => time = true,
            "--stats" => stats = true,
            "--start-fraction" => start_fraction = parse_fraction(&value(&arg)?)?,
            "--frame" => frame = Frame::parse(&value(&arg)?)?,
            "--mounting" => mounting = parse_mounting(&value(&arg)?)?,
            "--math" => {
                math = match value(&arg)?.as_str() {
                    "libm" => Backend::Libm,
                    "micromath" => Backend::Micromath,
                    "fast" => Backend::Fast,
                    other => {
                        return Err(format!("--math: `{other}` is not libm, micromath or fast"))
                    }
                }
            }
            "--precision" => {
                precision = match value(&arg)?.as_str() {
                    "f32" => Precision::F32,
                    "f64" => Precision::F64,
                    other => return Err(format!("--precision: `{other}` is not f32 or f64")),
                }
            }
            flag if flag.starts_with("--") => return Err(format!("unknown option `{flag}`")),
            file => files.push(PathBuf::from(file)),
        }
    }
    if files.is_empty() {
        return Err("no trial file given".into());
    }
    Ok(Command::Run(Args {
        filter: FilterSpec {
            name: name.unwrap_or_else(|| RECOMMENDED.to_string()),
            params,
        },
        files,
        quaternion_dir,
        bias_dir,
        plot,
        time,
        precision,
        stats,
        math,
        start_fraction,
        frame,
        mounting,
    }))
}

/// A start fraction: a number in [0, 1) (1 would leave nothing to score).
pub fn parse_fraction(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(f) if (0.0..1.0).contains(&f) => Ok(f),
        _ => Err(format!("--start-fraction: `{s}` is not a number in [0, 1)")),
    }
}

/// `KEY=VALUE` with a finite number as value.
pub fn parse_param(s: &str) -> Result<(String, f64), String> {
    let (key, value) = s
        .split_once('=')
        .ok_or_else(|| format!("--param `{s}`: expected KEY=VALUE"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(format!("--param `{s}`: empty key"));
    }
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("--param `{s}`: `{value}` is not a number"))?;
    if !v.is_finite() {
        return Err(format!("--param `{s}`: value must be finite"));
    }
    Ok((key.to_string(), v))
}
