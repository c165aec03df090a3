//! A hand-held sensor: rotations about random axes separated by rests of a few seconds, fast
//! turns about the vertical up to 7 rad/s, and bouts of shaking (translation) of 4–8 m/s² RMS.
//!
//! Each segment moves along one smootherstep: a rotation by α about a fixed axis
//! (q = q_start ⊗ exp(axis·α(u)/2) about a sensor axis, exp(up·α(u)/2) ⊗ q_start about the
//! vertical), or a translation p = w(t)·Σ sinusoids under a smooth window w, with v and a its
//! exact derivatives. Position returns to the start after each shake.

use core::ops::Mul;

use attitude::UnitQuaternion;

use crate::rng::Rng;
use crate::signal::{Jet, Sines, Steps, SMOOTHERSTEP_PEAK_RATE};
use crate::truth::{Kinematics, Motion};

/// Seconds at rest at the start (not scored).
pub const FIRST_REST_S: f64 = 4.0;
/// Bound on the angular rate, rad/s: the fastest yaw turns.
pub const MAX_RATE_RAD_S: f64 = 7.0;
/// Range of the shaking's RMS acceleration over a bout, m/s².
pub const SHAKE_RMS_M_S2: (f64, f64) = (4.0, 8.0);
/// Range of the rests between movements, s.
pub const REST_S: (f64, f64) = (2.0, 5.0);
/// Seconds over which a shake fades in and out.
const SHAKE_RAMP_S: f64 = 0.5;

#[derive(Clone, Debug)]
enum Kind {
    Rest,
    /// About a sensor axis by `angle_rad`.
    Body {
        axis: [f64; 3],
        angle_rad: f64,
    },
    /// About the vertical by `angle_rad`.
    Vertical {
        angle_rad: f64,
    },
    /// Translation.
    Shake {
        window: Steps,
        pos: [Sines; 3],
    },
}

#[derive(Clone, Debug)]
struct Segment {
    t0_s: f64,
    dur_s: f64,
    q0: UnitQuaternion<f64>,
    kind: Kind,
}

/// One hand-held recording.
#[derive(Clone, Debug)]
pub struct Handheld {
    segments: Vec<Segment>,
}

fn rotated(q0: UnitQuaternion<f64>, kind: &Kind, u: f64) -> UnitQuaternion<f64> {
    let (s, _, _) = crate::signal::smootherstep(u);
    match kind {
        Kind::Body { axis, angle_rad } => {
            q0 * UnitQuaternion::from_axis_angle(*axis, angle_rad * s)
        }
        Kind::Vertical { angle_rad } => {
            UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], angle_rad * s) * q0
        }
        _ => q0,
    }
}

impl Handheld {
    /// A recording of at least `seconds` from `rng`.
    pub fn new(rng: &mut Rng, seconds: f64) -> Self {
        let mut segments = Vec::new();
        let heading = rng.uniform(-core::f64::consts::PI, core::f64::consts::PI);
        let mut q = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], heading);
        let mut t = 0.0;
        let push = |segments: &mut Vec<Segment>,
                    t: &mut f64,
                    q: &mut UnitQuaternion<f64>,
                    dur: f64,
                    kind: Kind| {
            let end = rotated(*q, &kind, 1.0);
            segments.push(Segment {
                t0_s: *t,
                dur_s: dur,
                q0: *q,
                kind,
            });
            *t += dur;
            *q = end;
        };
        push(&mut segments, &mut t, &mut q, FIRST_REST_S, Kind::Rest);
        while t < seconds + 10.0 {
            let choice = rng.unit();
            if choice < 0.45 {
                // Slow roll, pitch or a mix: peak 0.5–2 rad/s.
                let angle = rng.sign() * rng.uniform(0.5, 2.0);
                let peak = rng.uniform(0.5, 2.0);
                let dur = SMOOTHERSTEP_PEAK_RATE * angle.abs() / peak;
                let kind = Kind::Body {
                    axis: rng.unit_vector(),
                    angle_rad: angle,
                };
                push(&mut segments, &mut t, &mut q, dur, kind);
            } else if choice < 0.7 {
                // A yaw turn, slow or as fast as 7 rad/s.
                let angle = rng.sign() * rng.uniform(1.0, 6.0);
                let peak = rng.uniform(0.5, MAX_RATE_RAD_S);
                let dur = SMOOTHERSTEP_PEAK_RATE * angle.abs() / peak;
                push(
                    &mut segments,
                    &mut t,
                    &mut q,
                    dur,
                    Kind::Vertical { angle_rad: angle },
                );
            } else {
                // Shaking at 1.5–4 Hz: per-axis acceleration amplitudes a_i = √2·rms·w_i with
                // |w| = 1, so the RMS of |a| over the bout is `rms`.
                let dur = rng.uniform(5.0, 15.0);
                let rms = rng.uniform(SHAKE_RMS_M_S2.0, SHAKE_RMS_M_S2.1);
                let w = rng.unit_vector();
                let pos = [0, 1, 2].map(|i| {
                    let omega = core::f64::consts::TAU * rng.uniform(1.5, 4.0);
                    let mut s = Sines::default();
                    s.push(
                        core::f64::consts::SQRT_2 * rms * w[i] / (omega * omega),
                        omega,
                        rng.uniform(0.0, core::f64::consts::TAU),
                    );
                    s
                });
                let mut window = Steps::new(t, 0.0);
                window.to(t + SHAKE_RAMP_S, 1.0);
                window.to(t + dur - SHAKE_RAMP_S, 1.0);
                window.to(t + dur, 0.0);
                push(
                    &mut segments,
                    &mut t,
                    &mut q,
                    dur,
                    Kind::Shake { window, pos },
                );
            }
            let rest = rng.uniform(REST_S.0, REST_S.1);
            push(&mut segments, &mut t, &mut q, rest, Kind::Rest);
        }
        Handheld { segments }
    }
}

impl Motion for Handheld {
    fn at(&self, t: f64) -> Kinematics {
        let i = self
            .segments
            .partition_point(|s| s.t0_s <= t)
            .saturating_sub(1);
        let seg = &self.segments[i];
        let u = ((t - seg.t0_s) / seg.dur_s).clamp(0.0, 1.0);
        let mut vel = [0.0; 3];
        let mut acc = [0.0; 3];
        if let Kind::Shake { window, pos } = &seg.kind {
            let w = window.at(t);
            for k in 0..3 {
                let j: Jet = w.mul(pos[k].at(t));
                vel[k] = j.d1;
                acc[k] = j.d2;
            }
        }
        Kinematics {
            q_enu: rotated(seg.q0, &seg.kind, u),
            vel_enu_m_s: vel,
            acc_enu_m_s2: acc,
            throttle: 0.0,
            movement: t >= FIRST_REST_S,
        }
    }
}
