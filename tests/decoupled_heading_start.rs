//! The heading's start with a field the gate has not confirmed: its running mean lasts as long
//! as with a confirmed one, and the reduced gain slows the low-pass after it.

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};

const DT: f64 = 0.01;
const G: f64 = 9.81;
/// Earth's field in ENU, µT: north and down.
const MAG_ENU: [f64; 3] = [0.0, 20.0, -40.0];
/// When the field's bearing turns: after `tau_mag_s` (9 s), before `tau_mag_s`/0.5.
const TURN_S: f64 = 10.0;
/// How far it turns, degrees (norm and dip unchanged, so the gate's verdict stays).
const TURN_DEG: f64 = 30.0;

/// The estimate's heading (degrees, clockwise from north) at `to_s`, run on from `from_s` at
/// rest and level, with the field turned by `TURN_DEG` about the vertical from `TURN_S` on.
fn heading_deg(f: &mut DecoupledFilter<f64>, from_s: f64, to_s: f64) -> f64 {
    let (s, c) = TURN_DEG.to_radians().sin_cos();
    let turned = [
        c * MAG_ENU[0] + s * MAG_ENU[1],
        -s * MAG_ENU[0] + c * MAG_ENU[1],
        MAG_ENU[2],
    ];
    for k in (from_s / DT).round() as usize..(to_s / DT).round() as usize {
        let m = if (k as f64) * DT < TURN_S {
            MAG_ENU
        } else {
            turned
        };
        f.update([0.0; 3], [0.0, 0.0, G], Some(m), DT);
    }
    f.quaternion().to_textbook_euler().heading_deg()
}

/// How far (degrees) the heading follows the turned field in its first second.
fn step_after_turn_deg(confirmed: bool) -> f64 {
    let mut f = DecoupledFilter::<f64>::new(DecoupledParams::default()).unwrap();
    if confirmed {
        f.set_mag_reference_enu(MAG_ENU).unwrap();
    }
    let before = heading_deg(&mut f, 0.0, TURN_S);
    let after = heading_deg(&mut f, TURN_S, TURN_S + 1.0);
    let step = (after - before).rem_euclid(360.0);
    if step > 180.0 {
        step - 360.0
    } else {
        step
    }
}

#[test]
fn an_unconfirmed_field_ends_the_start_mean_with_a_confirmed_one() {
    // At rest the gate never confirms the field: it is used at `mag_fallback_gain` (0.5).
    let confirmed = step_after_turn_deg(true);
    let unconfirmed = step_after_turn_deg(false);
    // Confirmed: the low-pass, 30°·(1 − e^(−1/9)) ≈ 3.2°. Unconfirmed: half the gain, ≈ 1.6°;
    // a mean stretched to 18 s would still be averaging and take ≈ 30°/11 ≈ 2.7°.
    assert!(
        (2.5..3.8).contains(&confirmed.abs()),
        "confirmed field: {confirmed:.3}°"
    );
    let ratio = unconfirmed / confirmed;
    assert!(
        (0.4..0.65).contains(&ratio),
        "unconfirmed {unconfirmed:.3}° against confirmed {confirmed:.3}°"
    );
}
