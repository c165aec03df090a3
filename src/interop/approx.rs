//! `approx` comparisons, element by element.
//!
//! A [`Quaternion`] is compared as four numbers, so q and −q (the same rotation) are *not*
//! approximately equal. A [`UnitQuaternion`] is a rotation, so it is compared as one: `a ≈ b`
//! when `a`'s components are close to those of `b` *or* of `−b`. Euler angles are compared as stored, with no wrap-around
//! (π and −π + ε differ by 2π); every extraction returns them in its documented ranges.

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use crate::dcm::Dcm;
use crate::euler::{AnoEuler, TextbookEuler, ZyxEuler};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;

/// The three `approx` traits for a type, compared through its scalars listed by `$parts`.
macro_rules! elementwise {
    ($ty:ident, |$v:ident| $parts:expr) => {
        impl<F: Real + AbsDiffEq<Epsilon = F>> AbsDiffEq for $ty<F> {
            type Epsilon = F;

            fn default_epsilon() -> F {
                F::default_epsilon()
            }

            fn abs_diff_eq(&self, other: &Self, epsilon: F) -> bool {
                let (a, b) = ((|$v: &Self| $parts)(self), (|$v: &Self| $parts)(other));
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.abs_diff_eq(y, epsilon))
            }
        }

        impl<F: Real + RelativeEq<Epsilon = F>> RelativeEq for $ty<F> {
            fn default_max_relative() -> F {
                F::default_max_relative()
            }

            fn relative_eq(&self, other: &Self, epsilon: F, max_relative: F) -> bool {
                let (a, b) = ((|$v: &Self| $parts)(self), (|$v: &Self| $parts)(other));
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.relative_eq(y, epsilon, max_relative))
            }
        }

        impl<F: Real + UlpsEq<Epsilon = F>> UlpsEq for $ty<F> {
            fn default_max_ulps() -> u32 {
                F::default_max_ulps()
            }

            fn ulps_eq(&self, other: &Self, epsilon: F, max_ulps: u32) -> bool {
                let (a, b) = ((|$v: &Self| $parts)(self), (|$v: &Self| $parts)(other));
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.ulps_eq(y, epsilon, max_ulps))
            }
        }
    };
}

elementwise!(Quaternion, |q| q.to_array());
elementwise!(Dcm, |c| {
    let r = c.rows;
    [
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    ]
});
elementwise!(TextbookEuler, |e| [e.heading_rad, e.pitch_rad, e.roll_rad]);
elementwise!(ZyxEuler, |e| [e.roll_rad, e.pitch_rad, e.yaw_rad]);
elementwise!(AnoEuler, |e| [e.roll_rad, e.pitch_rad, e.yaw_rad]);

/// `a ≈ b` as rotations: component-wise against `b` or against `−b`.
macro_rules! either_sign {
    ($a:expr, $b:expr, |$x:ident, $y:ident| $cmp:expr) => {{
        let ($x, $y) = ($a.quaternion(), $b.quaternion());
        let first = $cmp;
        let ($x, $y) = ($a.quaternion(), &-*$b.quaternion());
        first || $cmp
    }};
}

impl<F: Real + AbsDiffEq<Epsilon = F>> AbsDiffEq for UnitQuaternion<F> {
    type Epsilon = F;

    fn default_epsilon() -> F {
        F::default_epsilon()
    }

    fn abs_diff_eq(&self, other: &Self, epsilon: F) -> bool {
        either_sign!(self, other, |a, b| a.abs_diff_eq(b, epsilon))
    }
}

impl<F: Real + RelativeEq<Epsilon = F>> RelativeEq for UnitQuaternion<F> {
    fn default_max_relative() -> F {
        F::default_max_relative()
    }

    fn relative_eq(&self, other: &Self, epsilon: F, max_relative: F) -> bool {
        either_sign!(self, other, |a, b| a.relative_eq(b, epsilon, max_relative))
    }
}

impl<F: Real + UlpsEq<Epsilon = F>> UlpsEq for UnitQuaternion<F> {
    fn default_max_ulps() -> u32 {
        F::default_max_ulps()
    }

    fn ulps_eq(&self, other: &Self, epsilon: F, max_ulps: u32) -> bool {
        either_sign!(self, other, |a, b| a.ulps_eq(b, epsilon, max_ulps))
    }
}
