//! The Tait–Bryan extractions' first and third angles lie in (−π, π] with every backend: a half
//! turn reads +π, also where atan2 alone would give −π (a −0 or tiny negative numerator with a
//! negative denominator), which the `Fast` kernel maps without a float compare.

use attitude::{Fast, Libm, Math, Micromath, Quaternion};
use core::f32::consts::PI;

/// Half turns about z and x with every sign of zero, and tiny tilts that leave the numerator
/// a few ulp below zero.
fn half_turns() -> Vec<Quaternion<f32>> {
    let mut qs = Vec::new();
    for w in [0.0f32, -0.0, 1e-8, -1e-8, f32::EPSILON * 0.25] {
        for tiny in [0.0f32, -0.0, 1e-9, -1e-9, 3e-8, -3e-8] {
            for s in [1.0f32, -1.0] {
                qs.push(Quaternion::new(w, tiny, -tiny, s));
                qs.push(Quaternion::new(w, s, tiny, -tiny));
                qs.push(Quaternion::new(w, tiny, s, tiny));
            }
        }
    }
    qs
}

fn in_half_open(angle: f32) -> bool {
    angle > -PI && angle <= PI
}

fn check<M: Math<f32>>(name: &str) {
    let mut half_turn_reads = 0;
    for q in half_turns() {
        let z = q.with_math::<M>().to_zyx_euler();
        let t = q.with_math::<M>().to_textbook_euler();
        for (what, a) in [
            ("zyx roll", z.roll_rad),
            ("zyx yaw", z.yaw_rad),
            ("textbook heading", t.heading_rad),
            ("textbook roll", t.roll_rad),
        ] {
            assert!(in_half_open(a), "{name} {what} = {a:e} for {q:?}");
            half_turn_reads += usize::from(a == PI);
        }
    }
    // Not vacuous: many of these are exact or rounded half turns, all of them read +π.
    assert!(
        half_turn_reads > 100,
        "{name}: only {half_turn_reads} angles read π"
    );
}

#[test]
fn half_turns_read_plus_pi_with_every_backend() {
    check::<Fast>("fast");
    check::<Libm>("libm");
    check::<Micromath>("micromath");
}
