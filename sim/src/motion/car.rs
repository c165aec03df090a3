//! A car: planar driving with long accelerations and braking, stops, turns, hills and road
//! bumps.
//!
//! Speed s, heading Ψ and road grade θ are C² step signals driven by one random schedule of
//! segments (cruise, speed change, turn, stop); the velocity is s·d(Ψ, θ) with d the unit
//! direction of travel plus the vertical bump motion, and the acceleration is its exact
//! derivative. The body pitches with the grade and with the longitudinal acceleration (squat and
//! dive), rolls with the lateral acceleration, and both wobble with the bumps.

use core::ops::Mul;

use crate::motion::textbook_q;
use crate::rng::Rng;
use crate::signal::{Jet, Sines, Steps};
use crate::truth::{Kinematics, Motion};

/// Bound on the speed, m/s (108 km/h).
pub const MAX_SPEED_M_S: f64 = 30.0;
/// Bound on the road grade, rad (±10 %).
pub const MAX_GRADE_RAD: f64 = 0.0997;
/// Seconds parked at the start (not scored).
pub const PARKED_S: f64 = 5.0;
/// Body pitch per m/s² of longitudinal acceleration (nose up when accelerating, down when braking), rad per m/s².
const SQUAT_RAD_PER_M_S2: f64 = 0.006;
/// Body roll per m/s² of lateral acceleration (outward), rad per m/s².
const ROLL_RAD_PER_M_S2: f64 = 0.008;
/// Speed at which the bumps reach full height, m/s.
const BUMP_FULL_SPEED_M_S: f64 = 8.0;

/// One drive.
#[derive(Clone, Debug)]
pub struct Car {
    speed: Steps,
    heading: Steps,
    grade: Steps,
    /// 0 parked, 1 moving: gates the bumps.
    rolling: Steps,
    bump_z: Sines,
    bump_pitch: Sines,
    bump_roll: Sines,
}

impl Car {
    /// A drive of at least `seconds` from `rng`.
    pub fn new(rng: &mut Rng, seconds: f64) -> Self {
        let t = PARKED_S;
        let h0 = rng.uniform(-core::f64::consts::PI, core::f64::consts::PI);
        let mut speed = Steps::new(t, 0.0);
        let mut heading = Steps::new(t, h0);
        let mut grade = Steps::new(t, 0.0);
        let mut rolling = Steps::new(t, 0.0);
        let mut now = t;
        while now < seconds + 10.0 {
            let s = speed.last_value();
            let choice = rng.unit();
            let (dur, s_new, dh, g_new) = if s < 1.0 {
                // Pull away: a long acceleration to a cruising speed.
                let target = rng.uniform(8.0, MAX_SPEED_M_S);
                (
                    target / rng.uniform(1.5, 3.0),
                    target,
                    0.0,
                    grade.last_value(),
                )
            } else if choice < 0.25 {
                // Speed change (accelerate or brake) lasting a while, 1–3 m/s².
                let target = rng.uniform(5.0, MAX_SPEED_M_S);
                let d = (target - s).abs() / rng.uniform(1.0, 3.0);
                (d.max(2.0), target, 0.0, grade.last_value())
            } else if choice < 0.55 {
                // A turn at the speed held: lateral acceleration s·Ψ' up to ~4 m/s².
                let angle = rng.sign() * rng.uniform(0.4, 1.8);
                let peak_rate = rng.uniform(1.5, 4.0) / s;
                let d = (1.875 * angle.abs() / peak_rate.min(0.5)).max(2.0);
                (d, s, angle, grade.last_value())
            } else if choice < 0.8 {
                // Into or out of a hill.
                let g = rng.uniform(-MAX_GRADE_RAD, MAX_GRADE_RAD);
                (rng.uniform(8.0, 20.0), s, 0.0, g)
            } else if choice < 0.9 {
                // Cruise.
                (rng.uniform(5.0, 20.0), s, 0.0, grade.last_value())
            } else {
                // Brake to a stop (1.5–4 m/s² on average, peaking at 1.875 times that), on
                // level road, and wait.
                let d = s / rng.uniform(1.5, 4.0);
                let d = d.max(2.0);
                speed.to(now + d, 0.0);
                heading.to(now + d, heading.last_value());
                grade.to(now + d, 0.0);
                rolling.to(now + d, 0.0);
                now += d;
                let wait = rng.uniform(3.0, 10.0);
                (wait, 0.0, 0.0, 0.0)
            };
            now += dur;
            speed.to(now, s_new);
            heading.to(now, heading.last_value() + dh);
            grade.to(now, g_new);
            rolling.to(now, if s_new > 0.0 { 1.0 } else { 0.0 });
        }
        Car {
            speed,
            heading,
            grade,
            rolling,
            bump_z: Sines::random(rng, 3, (0.002, 0.006), (0.3, 1.0)),
            bump_pitch: Sines::random(rng, 2, (0.002, 0.008), (0.4, 1.5)),
            bump_roll: Sines::random(rng, 2, (0.002, 0.008), (0.4, 1.5)),
        }
    }
}

impl Motion for Car {
    fn at(&self, t: f64) -> Kinematics {
        let s = self.speed.at(t);
        let psi = self.heading.at(t);
        let th = self.grade.at(t);
        let (sp, cp) = psi.x.sin_cos();
        let (st, ct) = th.x.sin_cos();
        let d = [ct * sp, ct * cp, st];
        let d_psi = [ct * cp, -ct * sp, 0.0];
        let d_th = [-st * sp, -st * cp, ct];
        // Bumps grow with speed up to BUMP_FULL_SPEED_M_S and vanish when parked.
        let rolling = self.rolling.at(t);
        let gate = if s.x < BUMP_FULL_SPEED_M_S {
            rolling.mul(Jet {
                x: s.x / BUMP_FULL_SPEED_M_S,
                d1: s.d1 / BUMP_FULL_SPEED_M_S,
                d2: s.d2 / BUMP_FULL_SPEED_M_S,
            })
        } else {
            rolling
        };
        let bump = gate.mul(self.bump_z.at(t));
        let mut vel = [0.0; 3];
        let mut acc = [0.0; 3];
        for i in 0..3 {
            vel[i] = s.x * d[i];
            acc[i] = s.d1 * d[i] + s.x * (d_psi[i] * psi.d1 + d_th[i] * th.d1);
        }
        vel[2] += bump.d1;
        acc[2] += bump.d2;
        let lateral = s.x * psi.d1;
        let pitch = th.x + SQUAT_RAD_PER_M_S2 * s.d1 + gate.x * self.bump_pitch.at(t).x;
        let roll = -ROLL_RAD_PER_M_S2 * lateral + gate.x * self.bump_roll.at(t).x;
        Kinematics {
            q_enu: textbook_q(psi.x, pitch, roll),
            vel_enu_m_s: vel,
            acc_enu_m_s2: acc,
            throttle: 0.0,
            movement: t >= PARKED_S,
        }
    }
}
