//! The written file is BROAD CSV and reads back to the values written (their f32 rounding).

use std::io::Read;

use attitude_sim::profile::{Profile, Scenario};
use attitude_sim::write::{write_csv, write_gz, COLUMNS};

fn parse(text: &str) -> (f64, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let first = lines.next().unwrap();
    let second = lines.next().unwrap();
    assert!(first.starts_with('#') && second.starts_with('#'));
    let rate = first
        .split(';')
        .find_map(|f| f.trim().strip_prefix("sampling_rate_hz="))
        .expect("rate in the first line")
        .parse()
        .unwrap();
    assert_eq!(lines.next().unwrap(), COLUMNS);
    (
        rate,
        lines
            .map(|l| l.split(',').map(String::from).collect())
            .collect(),
    )
}

#[test]
fn a_written_recording_reads_back_to_the_same_values() {
    let s = Scenario {
        seconds: 3.0,
        rate_hz: 250.0,
        ..Scenario::new(Profile::Flight { in_air: true }, 8)
    };
    let rec = s.simulate();
    let mut buf = Vec::new();
    write_csv(&mut buf, &rec, "test").unwrap();
    let (rate, rows) = parse(std::str::from_utf8(&buf).unwrap());
    assert_eq!(rate, 250.0);
    assert_eq!(rows.len(), rec.rows.len());
    for (cells, r) in rows.iter().zip(&rec.rows) {
        assert_eq!(cells.len(), 14);
        let want: Vec<f64> = r
            .gyro_rad_s
            .iter()
            .chain(&r.acc_m_s2)
            .chain(&r.mag_ut)
            .chain(&r.truth)
            .map(|x| *x as f32 as f64)
            .collect();
        for (c, w) in cells[..13].iter().zip(want) {
            // Exactly the f32 written, whether read as f32 or (as the judge does) as f64 and
            // then rounded to f32.
            assert_eq!(c.parse::<f32>().unwrap(), w as f32, "cell `{c}`");
            assert_eq!(c.parse::<f64>().unwrap() as f32, w as f32, "cell `{c}`");
        }
        assert_eq!(cells[13], if r.movement { "1" } else { "0" });
    }
}

#[test]
fn the_gzip_file_holds_the_same_text() {
    let s = Scenario {
        seconds: 1.0,
        ..Scenario::new(Profile::Turning, 2)
    };
    let rec = s.simulate();
    let dir = std::env::temp_dir().join(format!("attitude-sim-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(s.file_name());
    write_gz(&path, &rec, "test").unwrap();
    let mut text = String::new();
    flate2::read::GzDecoder::new(std::fs::File::open(&path).unwrap())
        .read_to_string(&mut text)
        .unwrap();
    let mut plain = Vec::new();
    write_csv(&mut plain, &rec, "test").unwrap();
    assert_eq!(text.as_bytes(), &plain[..]);
    std::fs::remove_dir_all(&dir).unwrap();
}
