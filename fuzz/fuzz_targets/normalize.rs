//! Normalization of any f32/f64 bit patterns: Ok (finite, unit) exactly for good input.
#![no_main]

mod bits;

use attitude::{AttitudeError, Quaternion, UnitQuaternion};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let q32 = Quaternion::from_array(bits::f32s::<4>(data));
    match q32.try_normalize() {
        Ok(u) => {
            assert!(bits::good(&q32), "{q32:?}");
            assert!(
                bits::unit_error(&u) <= 4.0 * f64::from(f32::EPSILON),
                "{q32:?} -> {u:?}"
            );
        }
        Err(e) => {
            assert!(!bits::good(&q32), "{q32:?}: {e:?}");
            assert_eq!(q32.normalize_or_identity(), UnitQuaternion::IDENTITY);
        }
    }
    let q64 = Quaternion::from_array(bits::f64s::<4>(data));
    match q64.try_normalize() {
        Ok(u) => assert!(
            bits::unit_error(&u) <= 4.0 * f64::EPSILON,
            "{q64:?} -> {u:?}"
        ),
        Err(AttitudeError::Zero) => assert!(q64.to_array().iter().all(|&x| x == 0.0)),
        Err(AttitudeError::NonFinite) => assert!(q64.to_array().iter().any(|x| !x.is_finite())),
        Err(e) => panic!("{q64:?}: a quaternion cannot fail with {e}"),
    }
});
