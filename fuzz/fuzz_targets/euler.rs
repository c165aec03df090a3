//! Every to_euler and from_euler on any f32 bit patterns: finite in-range angles for good input,
//! all zeros for bad input; finite unit quaternions from finite angles, identity otherwise.
#![no_main]

mod bits;

use attitude::{
    AnoEuler, Fast, Libm, Micromath, Quaternion, TextbookEuler, UnitQuaternion, ZyxEuler,
};
use core::f32::consts::{FRAC_PI_2, PI};
use libfuzzer_sys::fuzz_target;

fn check_angles(a: [f32; 3], what: &str) {
    assert!(a.iter().all(|x| x.is_finite()), "{what}: {a:?}");
    assert!(
        a[0].abs() <= PI && a[2].abs() <= PI && a[1].abs() <= FRAC_PI_2,
        "{what}: {a:?}"
    );
}

fn check_unit(q: Quaternion<f32>, tol: f64, what: &str) {
    assert!(q.to_array().iter().all(|x| x.is_finite()), "{what}: {q:?}");
    assert!(bits::unit_error(&q) <= tol, "{what}: {q:?}");
}

macro_rules! one_backend {
    ($m:ty, $q:expr, $angles:expr, $unit_tol:expr) => {{
        let q: Quaternion<f32> = $q;
        let tb = q.with_math::<$m>().to_textbook_euler();
        let zyx = q.with_math::<$m>().to_zyx_euler();
        let ano = q.with_math::<$m>().to_ano_euler();
        if bits::good(&q) {
            check_angles([tb.heading_rad, tb.pitch_rad, tb.roll_rad], "textbook");
            check_angles([zyx.roll_rad, zyx.pitch_rad, zyx.yaw_rad], "zyx");
            check_angles([ano.roll_rad, ano.pitch_rad, ano.yaw_rad], "ano");
        } else {
            assert_eq!(tb, TextbookEuler::default());
            assert_eq!(zyx, ZyxEuler::default());
            assert_eq!(ano, AnoEuler::default());
        }
        let a: [f32; 3] = $angles;
        let finite = a.iter().all(|x| x.is_finite());
        let rebuilt = [
            TextbookEuler {
                heading_rad: a[0],
                pitch_rad: a[1],
                roll_rad: a[2],
            }
            .with_math::<$m>()
            .to_quaternion(),
            ZyxEuler {
                roll_rad: a[0],
                pitch_rad: a[1],
                yaw_rad: a[2],
            }
            .with_math::<$m>()
            .to_quaternion(),
            AnoEuler {
                roll_rad: a[0],
                pitch_rad: a[1],
                yaw_rad: a[2],
            }
            .with_math::<$m>()
            .to_quaternion(),
        ];
        for r in rebuilt {
            if finite {
                check_unit(r.into_inner(), $unit_tol, "from_euler");
            } else {
                assert_eq!(r, UnitQuaternion::IDENTITY);
            }
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    let v = bits::f32s::<7>(data);
    let q = Quaternion::new(v[0], v[1], v[2], v[3]);
    let angles = [v[4], v[5], v[6]];
    let eps = f64::from(f32::EPSILON);
    one_backend!(Libm, q, angles, 8.0 * eps);
    one_backend!(Fast, q, angles, 8.0 * eps);
    // micromath's sin/cos are only good to 2.4e-3, but from_euler normalizes after them.
    one_backend!(Micromath, q, angles, 8.0 * eps);
});
