//! `serde` feature: JSON round trips of every type, the field names, and what a unit
//! quaternion accepts.

use attitude::{AnoEuler, Dcm, Quaternion, TextbookEuler, UnitQuaternion, ZyxEuler};

fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned>(x: &T) -> T {
    serde_json::from_str(&serde_json::to_string(x).unwrap()).unwrap()
}

#[test]
fn every_type_round_trips_bit_for_bit() {
    let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2);
    assert_eq!(round_trip(&q), q);
    let q64 = Quaternion::new(0.9f64, 0.1, 0.3, -0.2);
    assert_eq!(round_trip(&q64), q64);
    let u = q.try_normalize().unwrap();
    assert_eq!(round_trip(&u), u);
    let c = u.to_dcm();
    assert_eq!(round_trip(&c), c);
    let t = u.to_textbook_euler();
    assert_eq!(round_trip(&t), t);
    let z = u.to_zyx_euler();
    assert_eq!(round_trip(&z), z);
    let a = u.to_ano_euler();
    assert_eq!(round_trip(&a), a);
}

#[test]
fn fields_are_named_as_in_rust() {
    let json = serde_json::to_string(&Quaternion::new(1.0f32, 0.0, 0.5, 0.0)).unwrap();
    assert_eq!(json, r#"{"q0":1.0,"q1":0.0,"q2":0.5,"q3":0.0}"#);
    let z: ZyxEuler<f64> =
        serde_json::from_str(r#"{"roll_rad":0.1,"pitch_rad":0.2,"yaw_rad":0.3}"#).unwrap();
    assert_eq!((z.roll_rad, z.pitch_rad, z.yaw_rad), (0.1, 0.2, 0.3));
    let t: TextbookEuler<f64> =
        serde_json::from_str(r#"{"heading_rad":1,"pitch_rad":2,"roll_rad":3}"#).unwrap();
    assert_eq!((t.heading_rad, t.pitch_rad, t.roll_rad), (1.0, 2.0, 3.0));
    let a: AnoEuler<f32> =
        serde_json::from_str(r#"{"roll_rad":1,"pitch_rad":2,"yaw_rad":3}"#).unwrap();
    assert_eq!((a.roll_rad, a.pitch_rad, a.yaw_rad), (1.0, 2.0, 3.0));
    let json = serde_json::to_string(&Dcm::<f32>::IDENTITY).unwrap();
    assert_eq!(
        json,
        r#"{"rows":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]}"#
    );
}

#[test]
fn a_unit_quaternion_is_normalized_on_the_way_in_and_rejects_zero_and_nan() {
    let u: UnitQuaternion<f64> =
        serde_json::from_str(r#"{"q0":2.0,"q1":0.0,"q2":0.0,"q3":0.0}"#).unwrap();
    assert_eq!(u, UnitQuaternion::IDENTITY);
    let err = serde_json::from_str::<UnitQuaternion<f64>>(r#"{"q0":0,"q1":0,"q2":0,"q3":0}"#)
        .unwrap_err();
    assert!(err.to_string().contains("zero"), "{err}");
    // JSON has no NaN: a map of values does.
    use serde::de::{value::Error, value::MapDeserializer, Deserialize};
    let nan = MapDeserializer::<_, Error>::new(
        [("q0", 1.0f32), ("q1", f32::NAN), ("q2", 0.0), ("q3", 0.0)].into_iter(),
    );
    let err = UnitQuaternion::<f32>::deserialize(nan).unwrap_err();
    assert!(err.to_string().contains("NaN"), "{err}");
    let fine = MapDeserializer::<_, Error>::new(
        [("q0", 3.0f32), ("q1", 0.0), ("q2", 4.0), ("q3", 0.0)].into_iter(),
    );
    let u = UnitQuaternion::<f32>::deserialize(fine).unwrap();
    assert!((u.q0 - 0.6).abs() < 1e-6 && (u.q2 - 0.8).abs() < 1e-6);
    assert!(serde_json::from_str::<Quaternion<f32>>(r#"{"q0":1,"q1":0}"#).is_err());
}

mod bit_stability {
    use attitude::{Fast, Libm, Math, Micromath, Quaternion, Real, UnitQuaternion, WithMath};
    use proptest::prelude::*;

    fn bits<F: Real>(u: &UnitQuaternion<F>) -> [u64; 4] {
        u.to_array().map(|c| c.to_f64().to_bits())
    }

    /// Every unit quaternion the crate builds from `c` with the backend `M` (a normalization,
    /// an axis-angle rotation, a product, a slerp), written and read back twice: the bits stay.
    fn written_values_read_back_bit_for_bit<F, M>(c: [f64; 4]) -> Result<(), TestCaseError>
    where
        F: Real + serde::Serialize + serde::de::DeserializeOwned,
        M: Math<F>,
    {
        let q = Quaternion::from_array(c.map(F::from_f64));
        let Ok(u) = q.with_math::<M>().try_normalize() else {
            return Ok(());
        };
        let axis = [c[1], c[2], c[3]].map(F::from_f64);
        let r = WithMath::<UnitQuaternion<F>, M>::from_axis_angle(axis, F::from_f64(c[0] * 3.0));
        for v in [u, r, u * r, u.with_math::<M>().slerp(&r, F::from_f64(0.3))] {
            let once = super::round_trip(&v);
            prop_assert_eq!(bits(&once), bits(&v), "{:?} came back as {:?}", v, once);
            prop_assert_eq!(bits(&super::round_trip(&once)), bits(&v));
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        #[test]
        fn f32_values_the_crate_wrote_are_read_back_bit_for_bit(
            c in prop::array::uniform4(-10.0f64..10.0)
        ) {
            written_values_read_back_bit_for_bit::<f32, Fast>(c)?;
            written_values_read_back_bit_for_bit::<f32, Libm>(c)?;
            written_values_read_back_bit_for_bit::<f32, Micromath>(c)?;
        }

        #[test]
        fn f64_values_the_crate_wrote_are_read_back_bit_for_bit(
            c in prop::array::uniform4(-10.0f64..10.0)
        ) {
            written_values_read_back_bit_for_bit::<f64, Libm>(c)?;
        }

        /// A stored quaternion outside the unit tolerance is still normalized on the way in.
        #[test]
        fn a_value_off_the_unit_sphere_is_normalized(
            c in prop::array::uniform4(-1.0f64..1.0), k in 1.0001f64..10.0
        ) {
            let u = Quaternion::from_array(c.map(|x| x as f32)).try_normalize();
            let Ok(u) = u else { return Ok(()); };
            let scaled = Quaternion::from_array(u.to_array().map(|x| x * k as f32));
            let json = serde_json::to_string(&scaled).unwrap();
            let back: UnitQuaternion<f32> = serde_json::from_str(&json).unwrap();
            prop_assert!((back.norm_squared() - 1.0).abs() < 1e-6);
            prop_assert!(back.angle_to(&u) < 1e-3);
        }
    }
}

#[test]
fn calibrations_round_trip_with_named_fields() {
    use attitude::calibration::{AccelCalibration, MagCalibration};
    let mut cal = MagCalibration::<f32>::identity();
    cal.offset_ut = [12.5, -3.0, 40.0];
    cal.residual_pct = 1.5;
    let json = serde_json::to_string(&cal).unwrap();
    assert!(
        json.starts_with(r#"{"offset_ut":[12.5,-3.0,40.0],"matrix":[[1.0,0.0,0.0]"#),
        "{json}"
    );
    assert_eq!(round_trip(&cal), cal);
    let a = AccelCalibration::<f64> {
        offset_m_s2: [0.1, 0.2, 0.3],
        matrix: [[1.01, 0.0, 0.0], [0.0, 0.99, 0.0], [0.0, 0.0, 1.0]],
        residual_m_s2: 0.01,
    };
    assert_eq!(round_trip(&a), a);
    assert!(serde_json::from_str::<MagCalibration<f32>>(r#"{"offset_ut":[1,2]}"#).is_err());
}

#[test]
fn a_decoupled_state_round_trips_bit_for_bit() {
    use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, DecoupledState};
    fn run<F: attitude::Real + serde::Serialize + for<'de> serde::Deserialize<'de>>() {
        let mut f = DecoupledFilter::<F>::new(DecoupledParams::default()).unwrap();
        for i in 0..500 {
            let t = F::from_f64(i as f64 * 0.01);
            let a = [F::ZERO, F::from_f64(0.3) * t, F::from_f64(9.8)];
            let w = [F::from_f64(0.1), F::ZERO, F::from_f64(0.4)];
            let m = [3.0, 20.0, -40.0].map(F::from_f64);
            f.update(w, a, Some(m), F::from_f64(0.01));
        }
        let state = f.state();
        let json = serde_json::to_string(&state).unwrap();
        let head = format!(r#"{{"format":{}"#, DecoupledState::<F>::FORMAT);
        assert!(json.starts_with(&head), "{json}");
        let back: DecoupledState<F> = serde_json::from_str(&json).unwrap();
        // `==` on floats would take 0.0 for -0.0: compare the JSON, which keeps the sign.
        assert_eq!(serde_json::to_string(&back).unwrap(), json);
        let mut g = DecoupledFilter::<F>::new(DecoupledParams::default()).unwrap();
        g.set_state(&back).unwrap();
        assert_eq!(g.state(), state);
    }
    run::<f32>();
    run::<f64>();
}
