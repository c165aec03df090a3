//! `--without`: each part left out is gone from the recording, and what it does not name stays.

use attitude_sim::profile::{Profile, Scenario, Without};

fn flight() -> Scenario {
    Scenario {
        seconds: 20.0,
        rate_hz: 200.0,
        ..Scenario::new(Profile::Flight { in_air: true }, 9)
    }
}

#[test]
fn without_interference_the_field_is_earths_and_the_rest_the_same() {
    let full = flight().simulate();
    let without = flight().simulate_without(Without::parse("interference").unwrap());
    let mut field_moved = 0.0f64;
    for (a, b) in full.rows.iter().zip(&without.rows) {
        assert_eq!(a.gyro_rad_s, b.gyro_rad_s);
        assert_eq!(a.acc_m_s2, b.acc_m_s2);
        assert_eq!(a.truth, b.truth);
        for i in 0..3 {
            field_moved = field_moved.max((a.mag_ut[i] - b.mag_ut[i]).abs());
        }
    }
    // The motors' field at hover is 5–15 µT (`sim/src/profile.rs`).
    assert!(
        field_moved > 4.0,
        "the interference moved the field by {field_moved} µT"
    );
}

#[test]
fn without_the_bias_walk_the_bias_is_the_constant_one() {
    let full = flight().simulate();
    let without = flight().simulate_without(Without::parse("bias-walk").unwrap());
    // The same constant bias: the full recording's first sample has taken one step of the
    // walk from it (0.01 °/s/√s over 5 ms: 1.2e-5 rad/s).
    for i in 0..3 {
        assert!((full.gyro_bias_rad_s[0][i] - without.gyro_bias_rad_s[0][i]).abs() < 1e-4);
    }
    assert!(without
        .gyro_bias_rad_s
        .iter()
        .all(|b| *b == without.gyro_bias_rad_s[0]));
    assert!(full
        .gyro_bias_rad_s
        .iter()
        .any(|b| *b != full.gyro_bias_rad_s[0]));
    assert_eq!(full.rows.len(), without.rows.len());
    for (a, b) in full.rows.iter().zip(&without.rows) {
        assert_eq!(a.truth, b.truth);
    }
}

#[test]
fn the_list_reads_back_and_unknown_parts_are_refused() {
    let w = Without::parse("vibration, bias-walk").unwrap();
    assert!(w.vibration && w.bias_walk && !w.interference);
    assert_eq!(Without::parse(&w.list()).unwrap(), w);
    assert!(Without::parse("interference,magnets").is_err());
    assert!(Without::parse("").is_err());
    assert_eq!(Without::NOTHING.list(), "");
}
