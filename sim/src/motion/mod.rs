//! The motion profiles, each an analytic [`Motion`](crate::truth::Motion), and the attitude
//! constructions they share.

pub mod car;
pub mod flight;
pub mod handheld;
pub mod turning;

use attitude::{Dcm, UnitQuaternion};

use crate::v3;

/// The textbook (秦永元, ENU) attitude: heading Ψ north-by-east, then pitch θ about the new x
/// (nose up), then roll γ about the newest y: C_b^n = Rz(−Ψ)·Rx(θ)·Ry(γ).
pub fn textbook_q(heading_rad: f64, pitch_rad: f64, roll_rad: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], -heading_rad)
        * UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], pitch_rad)
        * UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], roll_rad)
}

/// The attitude whose body z (up) is `up_enu` and whose nose (body y) points as close to
/// heading Ψ (north-by-east) as that allows: how a multicopter's thrust axis and yaw set its
/// attitude. `up_enu` must have a positive vertical component.
pub fn thrust_q(up_enu: [f64; 3], heading_rad: f64) -> UnitQuaternion<f64> {
    let z = v3::unit(up_enu);
    let (s, c) = heading_rad.sin_cos();
    let f = [s, c, 0.0];
    let y = v3::unit(v3::sub(f, v3::scale(z, v3::dot(f, z))));
    let x = v3::cross(y, z);
    Dcm::from_rows([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]).to_quaternion()
}
