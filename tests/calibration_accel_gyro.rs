//! The accelerometer six-position calibration and the gyro offset on synthetic recordings.

use attitude::calibration::{
    AccelCalibrator, AccelCalibratorConfig, CalibrationError, GyroOffset, GyroOffsetConfig, Pose,
};

const G: f64 = 9.80665;
const DT: f64 = 0.005;

/// Sensitivity S and offset o: a_raw = S·a + o.
fn raw(s: &[[f64; 3]; 3], o: [f64; 3], a: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| s[i][k] * a[k]).sum::<f64>() + o[i])
}

/// Holds each pose in `poses` for 2 s, turning the sensor over (a burst of motion) between.
fn record(
    cal: &mut AccelCalibrator<f64>,
    s: &[[f64; 3]; 3],
    o: [f64; 3],
    poses: &[(Pose, [f64; 3])],
) -> Vec<Pose> {
    let mut seen = vec![];
    for (pose, tilt) in poses {
        let mut a = *tilt;
        a[pose.axis()] += G * f64::from(pose.sign());
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let a = a.map(|v| v * G / n);
        for i in 0..400 {
            let wobble = 0.02 * ((i as f64) * 1.7).sin();
            if let Some(p) = cal.update(raw(s, o, [a[0] + wobble, a[1], a[2]]), DT) {
                seen.push(p);
            }
        }
        for i in 0..40 {
            if let Some(p) = cal.update([15.0 * (i as f64).sin(), 5.0, 3.0], DT) {
                seen.push(p);
            }
        }
    }
    seen
}

fn six(tilt: [f64; 3]) -> Vec<(Pose, [f64; 3])> {
    Pose::ALL.iter().map(|p| (*p, tilt)).collect()
}

#[test]
fn six_poses_give_offsets_and_scale() {
    let s = [[1.03, 0.0, 0.0], [0.0, 0.97, 0.0], [0.0, 0.0, 1.01]];
    let o = [0.2, -0.3, 0.45];
    let mut cal = AccelCalibrator::new(Default::default()).unwrap();
    let seen = record(&mut cal, &s, o, &six([0.0; 3]));
    assert_eq!(seen, Pose::ALL.to_vec());
    assert_eq!(cal.poses_seen(), [true; 6]);
    let c = cal.fit().unwrap();
    for k in 0..3 {
        assert!(
            (c.offset_m_s2[k] - o[k]).abs() < 1e-3,
            "{:?}",
            c.offset_m_s2
        );
        assert!((c.matrix[k][k] * s[k][k] - 1.0).abs() < 1e-4);
    }
    assert!(c.residual_m_s2 < 1e-3);
    let a = c.apply(raw(&s, o, [0.0, 0.0, G])).unwrap();
    assert!((a[2] - G).abs() < 1e-3 && a[0].abs() < 1e-3);
    assert_eq!(c.apply([f64::NAN, 0.0, 0.0]), None);
}

#[test]
fn misalignment_is_estimated_when_asked() {
    let s = [
        [1.02, 0.01, -0.015],
        [0.008, 0.99, 0.012],
        [-0.01, 0.02, 1.0],
    ];
    let o = [0.1, 0.0, -0.2];
    let config = AccelCalibratorConfig {
        misalignment: true,
        ..Default::default()
    };
    let mut cal = AccelCalibrator::new(config).unwrap();
    record(&mut cal, &s, o, &six([0.0; 3]));
    let c = cal.fit().unwrap();
    let back = [[1.0, 0.2, -0.3], [0.0, 9.0, 1.0]];
    for a in back {
        let got = c.apply(raw(&s, o, a)).unwrap();
        for k in 0..3 {
            assert!((got[k] - a[k]).abs() < 2e-3, "{got:?} vs {a:?}");
        }
    }
}

#[test]
fn a_missing_pose_is_named() {
    let mut cal = AccelCalibrator::new(Default::default()).unwrap();
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let five: Vec<_> = six([0.0; 3])
        .into_iter()
        .filter(|(p, _)| *p != Pose::YDown)
        .collect();
    record(&mut cal, &id, [0.0; 3], &five);
    assert_eq!(cal.fit(), Err(CalibrationError::MissingPose(Pose::YDown)));
}

#[test]
fn a_repeated_pose_held_differently_is_named() {
    let mut cal = AccelCalibrator::new(Default::default()).unwrap();
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut poses = six([0.0; 3]);
    poses.push((Pose::ZUp, [2.0, 0.0, 0.0])); // z up again, tilted by 11°
    record(&mut cal, &id, [0.0; 3], &poses);
    assert_eq!(cal.fit(), Err(CalibrationError::RepeatedPose(Pose::ZUp)));
    // The same pose held the same way again is no error.
    let mut cal = AccelCalibrator::new(Default::default()).unwrap();
    let mut poses = six([0.0; 3]);
    poses.push((Pose::ZUp, [0.0; 3]));
    record(&mut cal, &id, [0.0; 3], &poses);
    assert!(cal.fit().is_ok());
}

#[test]
fn motion_alone_and_bad_readings_give_no_pose() {
    let mut cal = AccelCalibrator::<f64>::new(Default::default()).unwrap();
    for i in 0..4000 {
        let t = i as f64 * DT;
        assert_eq!(
            cal.update([3.0 * (7.0 * t).sin(), 2.0 * (5.0 * t).cos(), G], DT),
            None
        );
        assert_eq!(cal.update([f64::NAN, 0.0, G], DT), None);
        assert_eq!(cal.update([0.0, 0.0, G], f64::INFINITY), None);
    }
    assert_eq!(cal.poses_seen(), [false; 6]);
    assert_eq!(cal.fit(), Err(CalibrationError::MissingPose(Pose::XUp)));
}

#[test]
fn gyro_offset_learns_at_rest_not_in_motion_and_round_trips() {
    let bias = [0.01, -0.02, 0.015];
    let mut off = GyroOffset::new(GyroOffsetConfig::default()).unwrap();
    // Turning: nothing learned.
    for i in 0..2000 {
        let w = (i as f64 * 0.01).sin();
        let _ = off.update([bias[0] + w, bias[1], bias[2] - w], DT);
    }
    assert_eq!(off.offset_rad_s(), [0.0; 3]);
    assert!(!off.is_still());
    // 30 s still.
    let mut out = [0.0; 3];
    for _ in 0..6000 {
        out = off.update(bias, DT).unwrap();
    }
    assert!(off.is_still());
    for k in 0..3 {
        assert!((off.offset_rad_s()[k] - bias[k]).abs() < 1e-4);
        assert!(out[k].abs() < 1e-4);
    }
    assert_eq!(off.update([f64::NAN, 0.0, 0.0], DT), None);
    assert_eq!(off.update(bias, 0.0), None);
    assert!(!off.is_still());
    let stored = off.offset_rad_s();
    let mut fresh = GyroOffset::new(GyroOffsetConfig::default()).unwrap();
    fresh.set_offset_rad_s(stored).unwrap();
    assert_eq!(fresh.offset_rad_s(), stored);
    assert_eq!(
        fresh.set_offset_rad_s([f64::NAN, 0.0, 0.0]),
        Err(CalibrationError::InvalidStoredValue)
    );
    assert_eq!(
        fresh.set_offset_rad_s([1.0, 0.0, 0.0]),
        Err(CalibrationError::InvalidStoredValue)
    );
    assert_eq!(fresh.offset_rad_s(), stored);
    let bad = GyroOffsetConfig {
        tau_s: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        GyroOffset::new(bad),
        Err(CalibrationError::Config(_))
    ));
}
