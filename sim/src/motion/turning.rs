//! Steady turning: a constant 30 °/s about an axis tilted from the vertical, no translation,
//! no rest. With a constant gyro bias this is the case where the bias can only be learnt while
//! moving (the rate never drops to zero).

use attitude::UnitQuaternion;

use crate::rng::Rng;
use crate::truth::{Kinematics, Motion};

/// The turn rate, rad/s (30 °/s).
pub const RATE_RAD_S: f64 = core::f64::consts::FRAC_PI_6;
/// Range of the axis tilt from the vertical, rad (30°–60°).
pub const TILT_RAD: (f64, f64) = (core::f64::consts::FRAC_PI_6, core::f64::consts::FRAC_PI_3);

/// One steady turn.
#[derive(Clone, Debug)]
pub struct Turning {
    q0: UnitQuaternion<f64>,
    axis_enu: [f64; 3],
}

impl Turning {
    /// The turn of `rng`: a random heading, a random tilt of the axis, a random direction.
    pub fn new(rng: &mut Rng) -> Self {
        let tilt = rng.uniform(TILT_RAD.0, TILT_RAD.1);
        let az = rng.uniform(0.0, core::f64::consts::TAU);
        let sign = rng.sign();
        let axis_enu = [
            sign * tilt.sin() * az.cos(),
            sign * tilt.sin() * az.sin(),
            sign * tilt.cos(),
        ];
        let heading = rng.uniform(-core::f64::consts::PI, core::f64::consts::PI);
        Turning {
            q0: UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], heading),
            axis_enu,
        }
    }

    /// The rotation axis in ENU (unit).
    pub fn axis_enu(&self) -> [f64; 3] {
        self.axis_enu
    }
}

impl Motion for Turning {
    fn at(&self, t: f64) -> Kinematics {
        Kinematics {
            q_enu: UnitQuaternion::from_axis_angle(self.axis_enu, RATE_RAD_S * t) * self.q0,
            vel_enu_m_s: [0.0; 3],
            acc_enu_m_s2: [0.0; 3],
            throttle: 0.0,
            movement: true,
        }
    }
}
