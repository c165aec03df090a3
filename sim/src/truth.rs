//! The truth of a simulated motion at one instant, and the trait every profile implements.

use attitude::UnitQuaternion;

/// Standard gravity, m/s².
pub const G_M_S2: f64 = 9.806_65;

/// The state of the sensor at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Kinematics {
    /// Sensor frame relative to ENU (Hamilton, scalar first).
    pub q_enu: UnitQuaternion<f64>,
    /// Velocity in ENU, m/s.
    pub vel_enu_m_s: [f64; 3],
    /// Acceleration in ENU, m/s² (the exact time derivative of `vel_enu_m_s`).
    pub acc_enu_m_s2: [f64; 3],
    /// Motor command as a fraction of hover thrust (thrust / (m·g)); 0 with the motors off and
    /// for profiles without motors. Drives vibration and magnetic interference.
    pub throttle: f64,
    /// Part of the scored movement phase (`movement` column).
    pub movement: bool,
}

impl Kinematics {
    /// The specific force in ENU, a − g_vec = a + g·up (what an accelerometer measures).
    pub fn specific_force_enu_m_s2(&self) -> [f64; 3] {
        let a = self.acc_enu_m_s2;
        [a[0], a[1], a[2] + G_M_S2]
    }

    /// The specific force in the sensor frame, f_b = C_n^b·(a + g·up).
    pub fn specific_force_sensor_m_s2(&self) -> [f64; 3] {
        self.q_enu
            .rotate_nav_to_body(self.specific_force_enu_m_s2())
    }
}

/// A trajectory defined for every time in its span: the truth is evaluated where the sensor
/// model asks, so the profiles are analytic (no integration state).
pub trait Motion {
    /// The truth at recording time `t_s` (0 = the first sample).
    fn at(&self, t_s: f64) -> Kinematics;
}
