//! BROAD's error metric (`attitude_eval::metric`) on cases with a known answer.

use attitude::Quaternion;
use attitude::UnitQuaternion;
use attitude_eval::metric;
use metric::{errors_rad, rmse};

fn q(axis: [f64; 3], deg: f64) -> Quaternion<f64> {
    UnitQuaternion::from_axis_angle(axis, deg.to_radians()).into_inner()
}

/// A spread of reference attitudes, so no case passes only at the identity.
fn references() -> Vec<Quaternion<f64>> {
    let mut out = vec![Quaternion::IDENTITY];
    for (i, axis) in [
        [1.0, 0.2, -0.3],
        [0.0, 1.0, 0.5],
        [-0.4, 0.3, 1.0],
        [1.0, 1.0, 1.0],
    ]
    .iter()
    .enumerate()
    {
        out.push(q(*axis, 37.0 + 41.0 * i as f64));
    }
    out
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn perfect_estimate_scores_zero() {
    for r in references() {
        let e = errors_rad(r.to_array(), r.to_array()).unwrap();
        assert!(e.iter().all(|x| x.abs() < 1e-7), "{e:?}");
        // q and −q are the same attitude.
        let e = errors_rad((-r).to_array(), r.to_array()).unwrap();
        assert!(e.iter().all(|x| x.abs() < 1e-7), "{e:?}");
    }
}

#[test]
fn earth_frame_heading_error_is_all_heading() {
    // est = Rz(10°) ⊗ ref: the estimate is turned 10° about the vertical.
    for r in references() {
        let est = q([0.0, 0.0, 1.0], 10.0) * r;
        let [total, heading, incl] = errors_rad(est.to_array(), r.to_array()).unwrap();
        assert!(close(total.to_degrees(), 10.0, 1e-9), "{total}");
        assert!(close(heading.to_degrees(), 10.0, 1e-9), "{heading}");
        assert!(incl.to_degrees().abs() < 1e-6, "{incl}");
    }
}

#[test]
fn earth_frame_tilt_error_is_all_inclination() {
    for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, -1.0, 0.0]] {
        for r in references() {
            let est = q(axis, 5.0) * r;
            let [total, heading, incl] = errors_rad(est.to_array(), r.to_array()).unwrap();
            assert!(close(total.to_degrees(), 5.0, 1e-9));
            assert!(heading.to_degrees().abs() < 1e-9);
            assert!(close(incl.to_degrees(), 5.0, 1e-9));
        }
    }
}

#[test]
fn body_frame_error_is_not_earth_frame_error() {
    // The same 10° about z applied on the body side (ref ⊗ Rz) of a tilted reference is not a
    // pure heading error: the metric measures in the Earth frame, as BROAD does.
    let r = q([1.0, 0.0, 0.0], 60.0);
    let est = r * q([0.0, 0.0, 1.0], 10.0);
    let [total, heading, incl] = errors_rad(est.to_array(), r.to_array()).unwrap();
    assert!(close(total.to_degrees(), 10.0, 1e-9));
    assert!(
        heading.to_degrees() < 9.0 && incl.to_degrees() > 1.0,
        "{heading} {incl}"
    );
}

#[test]
fn combined_error_splits_as_broad_defines() {
    // e = Rz(a) ⊗ Rx(b): heading a, inclination b, total from the composed rotation.
    let (a, b) = (20.0f64, 7.0f64);
    let e = q([0.0, 0.0, 1.0], a) * q([1.0, 0.0, 0.0], b);
    let r = q([0.3, -0.5, 0.8], 123.0);
    let [total, heading, incl] = errors_rad((e * r).to_array(), r.to_array()).unwrap();
    let expected_total = 2.0 * e.q0.abs().acos();
    assert!(close(total, expected_total, 1e-9));
    assert!(close(
        heading.to_degrees(),
        2.0 * (e.q3 / e.q0).atan().to_degrees(),
        1e-9
    ));
    assert!(close(
        incl,
        2.0 * (e.q0 * e.q0 + e.q3 * e.q3).sqrt().acos(),
        1e-9
    ));
    // Both parts are nonzero and neither exceeds the total.
    assert!(heading > 0.1 && incl > 0.1 && heading <= total + 1e-12 && incl <= total + 1e-12);
}

#[test]
fn rmse_of_known_errors() {
    let r = q([0.1, 0.7, -0.2], 80.0);
    // Half the samples 10° off in heading, half perfect: RMSE = 10/√2.
    let off = q([0.0, 0.0, 1.0], 10.0) * r;
    let pairs: Vec<_> = (0..100)
        .map(|i| {
            let est = if i % 2 == 0 { off } else { r };
            (est.to_array(), r.to_array())
        })
        .collect();
    let m = rmse(pairs).unwrap();
    let expected = 10.0 / 2f64.sqrt();
    assert!(close(m.total_deg, expected, 1e-9), "{m:?}");
    assert!(close(m.heading_deg, expected, 1e-9));
    assert!(m.inclination_deg < 1e-6);

    // Errors of 3° and 4° about x: RMSE = √((9 + 16)/2).
    let pairs = [3.0, 4.0].map(|d| ((q([1.0, 0.0, 0.0], d) * r).to_array(), r.to_array()));
    let m = rmse(pairs).unwrap();
    assert!(close(m.total_deg, 12.5f64.sqrt(), 1e-9), "{m:?}");
    assert!(close(m.inclination_deg, 12.5f64.sqrt(), 1e-9));
}

#[test]
fn scaled_quaternions_are_normalised_first() {
    let r = q([0.0, 1.0, 0.0], 30.0);
    let est = q([0.0, 0.0, 1.0], 6.0) * r;
    let scaled = est.to_array().map(|x| x * 3.5);
    let [total, ..] = errors_rad(scaled, r.to_array().map(|x| x * 0.2)).unwrap();
    assert!(close(total.to_degrees(), 6.0, 1e-9));
}

#[test]
fn nothing_to_score_or_invalid_estimate_is_none() {
    assert!(rmse(std::iter::empty()).is_none());
    let r = Quaternion::<f64>::IDENTITY.to_array();
    assert!(errors_rad([0.0; 4], r).is_none());
    assert!(errors_rad([f64::NAN, 0.0, 0.0, 1.0], r).is_none());
    assert!(rmse([([0.0; 4], r)]).is_none());
}
