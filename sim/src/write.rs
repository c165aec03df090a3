//! Writes a recording in the BROAD CSV format (two `#` lines, the column line, one row per
//! sample), gzip-compressed, so the repository's judge and `tools/vqf_compare.py` read it
//! unchanged. Values are written as the shortest decimal of their f32 rounding: a sensor
//! delivers no more, and the file reads back to exactly those f32 values.

use std::io::{self, Write};
use std::path::Path;

use flate2::write::GzEncoder;
use flate2::Compression;

use crate::sensors::Recording;

/// The column line.
pub const COLUMNS: &str =
    "gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,opt_w,opt_x,opt_y,opt_z,movement";

/// Writes `rec` as BROAD CSV text to `w`; `title` goes into the first comment line.
pub fn write_csv(mut w: impl Write, rec: &Recording, title: &str) -> io::Result<()> {
    writeln!(
        w,
        "# {title}; sampling_rate_hz={}; samples={}",
        rec.rate_hz,
        rec.rows.len()
    )?;
    writeln!(
        w,
        "# attitude-sim: simulated, truth exact (opt_* = true sensor-to-ENU quaternion)"
    )?;
    writeln!(w, "{COLUMNS}")?;
    let mut line = String::with_capacity(200);
    for r in &rec.rows {
        line.clear();
        for x in r
            .gyro_rad_s
            .iter()
            .chain(&r.acc_m_s2)
            .chain(&r.mag_ut)
            .chain(&r.truth)
        {
            use std::fmt::Write as _;
            // Writing into a String cannot fail.
            let _ = write!(line, "{},", *x as f32);
        }
        line.push(if r.movement { '1' } else { '0' });
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// Writes `rec` to `path` as gzip-compressed BROAD CSV.
pub fn write_gz(path: &Path, rec: &Recording, title: &str) -> io::Result<()> {
    let file = io::BufWriter::new(std::fs::File::create(path)?);
    let mut gz = GzEncoder::new(file, Compression::fast());
    write_csv(&mut gz, rec, title)?;
    gz.finish()?.flush()
}
