//! A multicopter flight: take-off from rest, then never at rest.
//!
//! The velocity is a smooth random signal (a slow orbit plus a few sinusoids per axis) faded in
//! after take-off; the acceleration is its exact derivative. A multicopter's rotors push along
//! its body z only, so the thrust per unit mass is T = a + g·up + k_drag·v (it must supply the
//! acceleration, hold up against gravity and overcome the linear rotor drag −k_drag·v) and the
//! attitude is the one whose body z is along T, with a yaw that keeps turning. The accelerometer
//! then reads thrust and drag only: in the body it sees no horizontal acceleration but the drag,
//! which is why tilt from the accelerometer is wrong in flight.

use core::ops::{Add, Mul};

use crate::motion::thrust_q;
use crate::rng::Rng;
use crate::signal::{Jet, Sines, Steps};
use crate::truth::{Kinematics, Motion, G_M_S2};
use crate::v3;

/// Seconds on the ground before the motors start.
pub const GROUND_S: f64 = 3.0;
/// Seconds over which the random manoeuvres fade in after take-off.
pub const FADE_IN_S: f64 = 8.0;
/// Seconds of flight skipped when the recording starts in the air.
pub const IN_AIR_START_S: f64 = 45.0;
/// Bound on the horizontal speed, m/s (the sum of the signal amplitudes stays below it).
pub const MAX_HORIZONTAL_SPEED_M_S: f64 = 16.0;
/// Bound on the vertical speed, m/s.
pub const MAX_VERTICAL_SPEED_M_S: f64 = 4.5;
/// The yaw rate never falls below this, rad/s (the yaw keeps turning: never at rest).
pub const MIN_YAW_RATE_RAD_S: f64 = 0.05;
/// Linear rotor-drag coefficient, 1/s: the drag per unit mass per m/s of airspeed, PX4's
/// default rotor momentum drag coefficient (EKF2_MCOEF = 0.15 1/s), so 10 m/s costs 1.5 m/s²:
/// an accelerometer tilt 9° wrong.
pub const DRAG_PER_S: f64 = 0.15;

/// One flight.
#[derive(Clone, Debug)]
pub struct Flight {
    /// Recording time 0 is this flight time (0: on the ground; [`IN_AIR_START_S`]: in the air).
    t0_s: f64,
    fade: Steps,
    climb: Steps,
    vel: [Sines; 3],
    heading0_rad: f64,
    yaw_rate_rad_s: f64,
    yaw: Sines,
}

impl Flight {
    /// The flight of `rng`; `in_air` starts the recording after take-off.
    pub fn new(rng: &mut Rng, in_air: bool) -> Self {
        let t_off = GROUND_S;
        let mut fade = Steps::new(t_off, 0.0);
        fade.to(t_off + FADE_IN_S, 1.0);
        // Climb to a few metres at up to 2 m/s, then let the random vertical motion take over.
        let mut climb = Steps::new(t_off, 0.0);
        climb.to(t_off + 2.0, 2.0);
        climb.to(t_off + 5.0, 2.0);
        climb.to(t_off + 7.0, 0.0);
        // A slow orbit (constant-magnitude acceleration) plus three sinusoids per horizontal
        // axis with periods of 6–30 s: position changes a pilot or a mission would command.
        let orbit_v = rng.uniform(2.0, 5.0);
        let orbit_w = core::f64::consts::TAU / rng.uniform(20.0, 60.0);
        let orbit_p = rng.uniform(0.0, core::f64::consts::TAU);
        let mut vx = Sines::random(rng, 3, (0.5, 2.0), (6.0, 30.0));
        let mut vy = Sines::random(rng, 3, (0.5, 2.0), (6.0, 30.0));
        vx.push(orbit_v, orbit_w, orbit_p + core::f64::consts::FRAC_PI_2);
        vy.push(orbit_v, orbit_w, orbit_p);
        let vz = Sines::random(rng, 2, (0.3, 1.2), (5.0, 20.0));
        // Yaw turns steadily one way at 3–8 °/s with a wobble that never cancels it.
        let yaw_rate = rng.sign() * rng.uniform(3.0, 8.0).to_radians();
        let mut yaw = Sines::random(rng, 2, (0.2, 1.0), (8.0, 40.0));
        yaw.limit_rate(yaw_rate.abs() - MIN_YAW_RATE_RAD_S);
        Flight {
            t0_s: if in_air { IN_AIR_START_S } else { 0.0 },
            fade,
            climb,
            vel: [vx, vy, vz],
            heading0_rad: rng.uniform(-core::f64::consts::PI, core::f64::consts::PI),
            yaw_rate_rad_s: yaw_rate,
            yaw,
        }
    }
}

impl Motion for Flight {
    fn at(&self, t_rec_s: f64) -> Kinematics {
        let t = t_rec_s + self.t0_s;
        let fade = self.fade.at(t);
        let mut vel = [0.0; 3];
        let mut acc = [0.0; 3];
        for (i, s) in self.vel.iter().enumerate() {
            let mut j = fade.mul(s.at(t));
            if i == 2 {
                j = j.add(self.climb.at(t));
            }
            vel[i] = j.x;
            acc[i] = j.d1;
        }
        let yaw_on = fade.mul(Jet {
            x: self.yaw_rate_rad_s * (t - GROUND_S),
            d1: self.yaw_rate_rad_s,
            d2: 0.0,
        });
        let heading = self.heading0_rad + yaw_on.x + fade.mul(self.yaw.at(t)).x;
        let flying = t >= GROUND_S;
        let thrust = if flying {
            v3::add(
                [acc[0], acc[1], acc[2] + G_M_S2],
                v3::scale(vel, DRAG_PER_S),
            )
        } else {
            [0.0, 0.0, G_M_S2]
        };
        Kinematics {
            q_enu: thrust_q(thrust, heading),
            vel_enu_m_s: vel,
            acc_enu_m_s2: acc,
            throttle: if flying {
                v3::norm(thrust) / G_M_S2
            } else {
                0.0
            },
            movement: flying,
        }
    }
}
