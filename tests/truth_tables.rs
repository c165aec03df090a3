//! Tables 9.2.1 (heading) and 9.2.2 (roll) of 秦永元《惯性导航》, row by row: the quadrant the
//! table assigns from the signs of T22, T12 and T33 is the one the crate returns.

use attitude::euler::{HeadingDeg, PitchDeg, RollDeg};
use attitude::{Dcm, TextbookEuler};

/// Table 9.2.1 as printed: the principal value Ψ± = arctan(T12/T22), corrected by the signs.
fn table_heading_deg(t12: f64, t22: f64) -> f64 {
    const ZERO: f64 = 1e-12; // "T22 → 0"
    if t22.abs() < ZERO {
        return if t12 > 0.0 { 90.0 } else { -90.0 };
    }
    let principal = (t12 / t22).atan().to_degrees();
    match (t22 > 0.0, t12 > 0.0) {
        (true, _) => principal,
        (false, true) => principal + 180.0,
        (false, false) => principal - 180.0,
    }
}

/// Table 9.2.2 as printed: γ± = arctan(−T31/T33), corrected by the signs of γ± and T33.
fn table_roll_deg(t31: f64, t33: f64) -> f64 {
    let principal = (-t31 / t33).atan().to_degrees();
    match (principal > 0.0, t33 > 0.0) {
        (_, true) => principal,
        (true, false) => principal - 180.0,
        (false, false) => principal + 180.0,
    }
}

fn dcm_of(h: f64, p: f64, r: f64) -> (TextbookEuler<f64>, Dcm<f64>) {
    let q =
        TextbookEuler::<f64>::from_degrees(HeadingDeg(h), PitchDeg(p), RollDeg(r)).to_quaternion();
    (q.to_textbook_euler(), q.to_dcm())
}

#[test]
fn heading_table_9_2_1_every_row() {
    // (heading, the row it exercises): T22 = cosΨ·cosθ, T12 = sinΨ·cosθ for |θ| < 90°.
    let rows = [
        (90.0, "T22 → 0, T12 +"),
        (-90.0, "T22 → 0, T12 −"),
        (35.0, "T22 +, T12 +"),
        (-35.0, "T22 +, T12 −"),
        (145.0, "T22 −, T12 +"),
        (-145.0, "T22 −, T12 −"),
    ];
    for (heading, row) in rows {
        for pitch in [-60.0, 0.0, 45.0] {
            for roll in [-120.0, 0.0, 30.0] {
                let (e, c) = dcm_of(heading, pitch, roll);
                let want = table_heading_deg(c.t12(), c.t22());
                assert!(
                    (e.heading_deg() - want).abs() < 1e-9 && (want - heading).abs() < 1e-9,
                    "{row}: crate {} table {want} true {heading}",
                    e.heading_deg()
                );
            }
        }
    }
}

#[test]
fn heading_table_9_2_1_dense() {
    for k in -179..=180 {
        let heading = k as f64;
        let (e, c) = dcm_of(heading, 20.0, -10.0);
        let want = table_heading_deg(c.t12(), c.t22());
        assert!((e.heading_deg() - want).abs() < 1e-9, "heading {heading}");
    }
}

#[test]
fn t22_tending_to_zero_gives_plus_minus_90() {
    // T22 of order 1e-17 (rounding of cos 90°) and exactly 0 through a hand-made matrix.
    let (e, c) = dcm_of(90.0, 10.0, 5.0);
    assert!(c.t22().abs() < 1e-15);
    assert!((e.heading_deg() - 90.0).abs() < 1e-12);
    let (e, _) = dcm_of(-90.0, 10.0, 5.0);
    assert!((e.heading_deg() + 90.0).abs() < 1e-12);
    // Through the Shepperd path from an exact matrix with T22 = 0.
    let c = Dcm::<f64>::from_rows([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    let e = c.to_quaternion().to_textbook_euler();
    assert!((e.heading_deg() - 90.0).abs() < 1e-12, "{e:?}");
}

#[test]
fn roll_table_9_2_2_every_row() {
    // T33 = cosγ·cosθ, −T31 = sinγ·cosθ.
    let rows = [
        (40.0, "γ± +, T33 +"),
        (-40.0, "γ± −, T33 +"),
        (-140.0, "γ± +, T33 −"),
        (140.0, "γ± −, T33 −"),
    ];
    for (roll, row) in rows {
        for pitch in [-70.0, 0.0, 30.0] {
            for heading in [-100.0, 0.0, 170.0] {
                let (e, c) = dcm_of(heading, pitch, roll);
                let want = table_roll_deg(c.t31(), c.t33());
                assert!(
                    (e.roll_deg() - want).abs() < 1e-9 && (want - roll).abs() < 1e-9,
                    "{row}: crate {} table {want} true {roll}",
                    e.roll_deg()
                );
            }
        }
    }
}

#[test]
fn heading_can_be_read_on_a_compass_scale() {
    for k in -179..=180 {
        let e =
            TextbookEuler::<f64>::from_degrees(HeadingDeg(k as f64), PitchDeg(0.0), RollDeg(0.0));
        let h = e.heading_0_360_deg();
        assert!((0.0..360.0).contains(&h), "{k} -> {h}");
        assert!((h - (k as f64).rem_euclid(360.0)).abs() < 1e-9);
    }
    let tiny = TextbookEuler::<f32> {
        heading_rad: -1e-9,
        pitch_rad: 0.0,
        roll_rad: 0.0,
    };
    assert!((0.0..360.0).contains(&tiny.heading_0_360_deg()));
}
