//! DCM → quaternion on nine arbitrary f32 elements (no NaN inside Ok), and quaternion → DCM →
//! quaternion for any good f32 quaternion (same rotation back).
#![no_main]

mod bits;

use attitude::{AttitudeError, Dcm, Quaternion, UnitQuaternion};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let v = bits::f32s::<9>(data);
    let c = Dcm::from_rows([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
    let finite = v.iter().all(|x| x.is_finite());
    match c.try_to_quaternion() {
        Ok(q) => {
            assert!(finite, "{c:?}");
            assert!(
                q.to_array().iter().all(|x| x.is_finite()) && q.q0 >= 0.0,
                "{c:?} -> {q:?}"
            );
            assert!(
                bits::unit_error(&q) <= 4.0 * f64::from(f32::EPSILON),
                "{c:?} -> {q:?}"
            );
        }
        Err(e) => {
            if !finite {
                assert_eq!(e, AttitudeError::NonFinite);
            }
            assert_eq!(c.to_quaternion(), UnitQuaternion::IDENTITY);
        }
    }

    let q = Quaternion::new(v[0], v[1], v[2], v[3]);
    if let Ok(unit) = q.try_normalize() {
        let back = unit
            .to_dcm()
            .try_to_quaternion()
            .expect("a rotation matrix converts");
        let w = |q: Quaternion<f32>| Quaternion::<f64>::from_array(q.to_array().map(f64::from));
        let err = w(back.into_inner()).angle_to(&w(unit.into_inner()));
        assert!(err <= 2e-6, "{q:?}: DCM round trip off by {err:e} rad");
    }
});
