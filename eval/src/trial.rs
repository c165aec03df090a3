//! Loading one BROAD trial from the CSV written by the data converter, plain or gzip.
//!
//! Format: `#` comment lines (one may carry `sampling_rate_hz=…`), a column line, then one row per sample with the 14 columns
//! `gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,opt_w,opt_x,opt_y,opt_z,movement`.
//! The four `opt_*` cells are all empty where the optical markers were lost.
//!
//! A sensor cell may hold `NaN` or `inf` (a real log has them): that is a bad *sample*, kept
//! for the filter's gate to answer. Anything else that does not fit (a wrong column count, a
//! cell that is not a number, a non-finite reference, a truncated gzip stream) makes the
//! file unusable: an error naming the line.

use std::fmt;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

use crate::sample::{Sample, COLUMNS, DEFAULT_RATE_HZ};

/// A loaded trial.
#[derive(Clone, Debug)]
pub struct Trial {
    /// The file name without `.csv.gz` / `.csv`.
    pub name: String,
    /// Sampling rate in Hz.
    pub rate_hz: f64,
    /// The samples, in time order (at least one).
    pub samples: Vec<Sample>,
}

/// Why a file could not be loaded; `line` is 1-based.
#[derive(Debug)]
pub enum LoadError {
    /// The file could not be opened or read (or is not valid gzip).
    Io(String, std::io::Error),
    /// The content is not a BROAD trial.
    Format {
        /// The file.
        file: String,
        /// 1-based line number (0: the file as a whole).
        line: usize,
        /// What is wrong.
        what: String,
    },
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Io(file, e) => write!(f, "{file}: {e}"),
            LoadError::Format {
                file,
                line: 0,
                what,
            } => write!(f, "{file}: {what}"),
            LoadError::Format { file, line, what } => write!(f, "{file}:{line}: {what}"),
        }
    }
}

/// The trial name for a path: the file name without `.csv.gz`, `.csv` or `.gz`.
pub fn trial_name(path: &Path) -> String {
    let file = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    for suffix in [".csv.gz", ".csv", ".gz"] {
        if let Some(stem) = file.strip_suffix(suffix) {
            return stem.to_string();
        }
    }
    file
}

/// Loads a trial from a file; gzip is recognised by its magic bytes, whatever the name.
pub fn load(path: &Path) -> Result<Trial, LoadError> {
    let display = path.display().to_string();
    let io_err = |e| LoadError::Io(display.clone(), e);
    let mut file = BufReader::new(File::open(path).map_err(io_err)?);
    let is_gzip = file.fill_buf().map_err(io_err)?.starts_with(&[0x1f, 0x8b]);
    let reader: Box<dyn Read> = if is_gzip {
        Box::new(flate2::read::MultiGzDecoder::new(file))
    } else {
        Box::new(file)
    };
    parse(BufReader::new(reader), &display, trial_name(path))
}

/// Parses trial text from any reader; `file` names it in error messages.
pub fn parse(reader: impl BufRead, file: &str, name: String) -> Result<Trial, LoadError> {
    let format = |line: usize, what: String| LoadError::Format {
        file: file.to_string(),
        line,
        what,
    };
    let mut rate_hz = None;
    let mut header_seen = false;
    let mut samples = Vec::new();
    for (i, line) in reader.lines().enumerate() {
        let n = i + 1;
        let line = line.map_err(|e| LoadError::Io(file.to_string(), e))?;
        let line = line.trim_end_matches('\r');
        if let Some(comment) = line.strip_prefix('#') {
            if let Some(rate) = parse_rate(comment) {
                let r = rate.map_err(|w| format(n, w))?;
                rate_hz = Some(r);
            }
            continue;
        }
        if line.trim().is_empty() {
            continue;
        }
        if !header_seen {
            let cols: Vec<&str> = line.split(',').map(str::trim).collect();
            if cols != COLUMNS {
                return Err(format(
                    n,
                    format!("expected the column line `{}`", COLUMNS.join(",")),
                ));
            }
            header_seen = true;
            continue;
        }
        samples.push(parse_row(line).map_err(|w| format(n, w))?);
    }
    if !header_seen {
        return Err(format(0, "no column line: not a BROAD trial CSV".into()));
    }
    if samples.is_empty() {
        return Err(format(0, "no samples".into()));
    }
    Ok(Trial {
        name,
        rate_hz: rate_hz.unwrap_or(DEFAULT_RATE_HZ),
        samples,
    })
}

/// `Some(Ok(rate))` for a comment carrying `sampling_rate_hz=…`, `Some(Err)` if its value is
/// unusable, `None` for any other comment.
fn parse_rate(comment: &str) -> Option<Result<f64, String>> {
    let field = comment
        .split(';')
        .map(str::trim)
        .find_map(|f| f.strip_prefix("sampling_rate_hz="))?;
    Some(match field.trim().parse::<f64>() {
        Ok(r) if r.is_finite() && r > 0.0 => Ok(r),
        _ => Err(format!("bad sampling_rate_hz `{field}`")),
    })
}

fn parse_row(line: &str) -> Result<Sample, String> {
    let cells: Vec<&str> = line.split(',').map(str::trim).collect();
    if cells.len() != COLUMNS.len() {
        return Err(format!(
            "{} columns, expected {}",
            cells.len(),
            COLUMNS.len()
        ));
    }
    // Sensor cells may be NaN or ±inf (bad samples); reference cells must be finite.
    let any = |j: usize| -> Result<f64, String> {
        cells[j]
            .parse()
            .map_err(|_| format!("{}: `{}` is not a number", COLUMNS[j], cells[j]))
    };
    let num = |j: usize| -> Result<f64, String> {
        let v = any(j)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("{}: `{}` is not finite", COLUMNS[j], cells[j]))
        }
    };
    let v3 = |j: usize| -> Result<[f64; 3], String> { Ok([any(j)?, any(j + 1)?, any(j + 2)?]) };
    let opt_empty = cells[9..13].iter().filter(|c| c.is_empty()).count();
    let opt = match opt_empty {
        4 => None,
        0 => {
            let q = [num(9)?, num(10)?, num(11)?, num(12)?];
            let n2: f64 = q.iter().map(|x| x * x).sum();
            if !(n2 > 0.25 && n2 < 4.0) {
                return Err("opt_*: not a unit quaternion".into());
            }
            Some(q)
        }
        _ => return Err("opt_*: some but not all reference cells are empty".into()),
    };
    let movement = match cells[13] {
        "0" => false,
        "1" => true,
        other => return Err(format!("movement: `{other}` is neither 0 nor 1")),
    };
    Ok(Sample {
        gyro_rad_s: v3(0)?,
        acc_m_s2: v3(3)?,
        mag_ut: v3(6)?,
        opt,
        movement,
    })
}
