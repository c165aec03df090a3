//! Parsing one input line of the `euler` example: `q0,q1,q2,q3`, scalar first.
//!
//! Kept free of I/O so that tests can feed it arbitrary text.

use core::str::FromStr;

/// What one input line holds.
#[derive(Debug, PartialEq)]
pub enum Line<F> {
    /// Blank, or a `#` comment: no output.
    Skip,
    /// Four numbers, scalar first.
    Quaternion([F; 4]),
    /// Anything else, with the reason.
    Malformed(&'static str),
}

/// Parses one line (without its line terminator). Fields are separated by commas and may be
/// padded with spaces or tabs; a trailing `\r` is ignored. NaN and infinities parse as numbers
/// here; whether they form a valid rotation is the caller's decision.
pub fn parse_line<F: FromStr>(line: &str) -> Line<F> {
    let line = line.strip_suffix('\r').unwrap_or(line);
    let trimmed = line.trim();
    if trimmed.is_empty() || trimmed.starts_with('#') {
        return Line::Skip;
    }
    let mut out: [Option<F>; 4] = [None, None, None, None];
    let mut fields = trimmed.split(',');
    for slot in out.iter_mut() {
        let Some(field) = fields.next() else {
            return Line::Malformed("expected 4 comma-separated numbers, found fewer");
        };
        match field.trim().parse::<F>() {
            Ok(v) => *slot = Some(v),
            Err(_) => return Line::Malformed("a field is not a number"),
        }
    }
    if fields.next().is_some() {
        return Line::Malformed("expected 4 comma-separated numbers, found more");
    }
    match out {
        [Some(a), Some(b), Some(c), Some(d)] => Line::Quaternion([a, b, c, d]),
        _ => Line::Malformed("expected 4 comma-separated numbers"),
    }
}
