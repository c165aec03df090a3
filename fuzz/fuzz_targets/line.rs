//! The `euler` example's line parser on arbitrary text: never panics, and a quaternion only
//! when the line is four comma-separated numbers.
#![no_main]

use attitude_eval::euler_line::{parse_line, Line};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = core::str::from_utf8(data) else {
        return;
    };
    let fields = text.strip_suffix('\r').unwrap_or(text).trim();
    let four_numbers = !fields.is_empty()
        && !fields.starts_with('#')
        && fields.split(',').count() == 4
        && fields.split(',').all(|f| f.trim().parse::<f32>().is_ok());
    match parse_line::<f32>(text) {
        Line::Quaternion(q) => {
            assert!(four_numbers, "{text:?} -> {q:?}");
        }
        Line::Skip => assert!(fields.is_empty() || fields.starts_with('#'), "{text:?}"),
        Line::Malformed(_) => assert!(!four_numbers, "{text:?}"),
    }
    let _ = parse_line::<f64>(text);
});
