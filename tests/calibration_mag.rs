//! The magnetometer calibration on synthetic recordings: known distortions recovered, and each
//! recording that cannot give a calibration refused with its reason.

use attitude::calibration::{
    CalibrationError, MagCalibration, MagCalibrator, MagCalibratorConfig, MagSample,
};
use proptest::prelude::*;

/// A deterministic noise source (xorshift), uniform in [−1, 1].
struct Noise(u64);
impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn matmul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = a[j][i];
        }
    }
    t
}

/// A rotation from Euler angles (z, then y, then x).
fn rotation(z: f64, y: f64, x: f64) -> [[f64; 3]; 3] {
    let rz = [
        [z.cos(), -z.sin(), 0.0],
        [z.sin(), z.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ];
    let ry = [
        [y.cos(), 0.0, y.sin()],
        [0.0, 1.0, 0.0],
        [-y.sin(), 0.0, y.cos()],
    ];
    let rx = [
        [1.0, 0.0, 0.0],
        [0.0, x.cos(), -x.sin()],
        [0.0, x.sin(), x.cos()],
    ];
    matmul(&matmul(&rz, &ry), &rx)
}

/// A = R·diag(e)·Rᵀ.
fn symmetric(e: [f64; 3], r: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let d = [[e[0], 0.0, 0.0], [0.0, e[1], 0.0], [0.0, 0.0, e[2]]];
    matmul(&matmul(r, &d), &transpose(r))
}

/// Field directions of a vehicle turned through every orientation: a slow spiral from pole to
/// pole, `n` readings.
fn spiral(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let z = -1.0 + 2.0 * (i as f64 + 0.5) / n as f64;
            let lon = i as f64 * 0.05;
            let r = (1.0 - z * z).sqrt();
            [r * lon.cos(), r * lon.sin(), z]
        })
        .collect()
}

/// m = A·(field·d) + b (+ noise of amplitude `noise_ut`) for each direction.
fn distort(
    dirs: &[[f64; 3]],
    a: &[[f64; 3]; 3],
    b: [f64; 3],
    field: f64,
    noise_ut: f64,
) -> Vec<[f64; 3]> {
    let mut rng = Noise(0x9e37_79b9_7f4a_7c15);
    dirs.iter()
        .map(|d| {
            let mut m = [0.0; 3];
            for i in 0..3 {
                m[i] = (0..3).map(|k| a[i][k] * field * d[k]).sum::<f64>()
                    + b[i]
                    + noise_ut * rng.next();
            }
            m
        })
        .collect()
}

fn calibrate_f64(
    readings: &[[f64; 3]],
    config: MagCalibratorConfig<f64>,
) -> Result<MagCalibration<f64>, CalibrationError<f64>> {
    let mut c = MagCalibrator::<f64>::new(config).unwrap();
    for m in readings {
        let _ = c.push(*m);
    }
    c.fit()
}

fn calibrate_f32(readings: &[[f64; 3]]) -> Result<MagCalibration<f32>, CalibrationError<f32>> {
    let mut c = MagCalibrator::<f32>::new(Default::default()).unwrap();
    for m in readings {
        let _ = c.push([m[0] as f32, m[1] as f32, m[2] as f32]);
    }
    c.fit()
}

/// max |(M·A)/c − I| with c = trace(M·A)/3: how far M·A is from a multiple of the identity.
fn off_identity(m: &[[f64; 3]; 3], a: &[[f64; 3]; 3]) -> f64 {
    let p = matmul(m, a);
    let c = (p[0][0] + p[1][1] + p[2][2]) / 3.0;
    let mut worst = 0.0f64;
    for (i, row) in p.iter().enumerate() {
        for (j, pij) in row.iter().enumerate() {
            let want = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((pij / c - want).abs());
        }
    }
    worst
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn a_known_distortion_is_recovered_in_f32_and_f64() {
    let a = symmetric([0.8, 1.25, 1.05], &rotation(0.4, -0.7, 1.1));
    let b = [30.0, -35.0, 18.0]; // |b| = 49.6 µT
    let readings = distort(&spiral(6000), &a, b, 48.0, 0.3);
    let c = calibrate_f64(&readings, Default::default()).unwrap();
    assert!(dist(c.offset_ut, b) < 0.2, "{:?}", c.offset_ut);
    assert!(off_identity(&c.matrix, &a) < 2e-3, "{:?}", c.matrix);
    // Scaled to the measured field: ∛det(A) times the true 48 µT.
    let det_a: f64 = 0.8 * 1.25 * 1.05;
    assert!(
        (c.field_ut - 48.0 * det_a.cbrt()).abs() < 0.2,
        "{}",
        c.field_ut
    );
    assert!(c.residual_pct < 1.0 && c.coverage_pct > 90.0 && c.condition < 100.0);
    let c32 = calibrate_f32(&readings).unwrap();
    let o32 = [
        c32.offset_ut[0] as f64,
        c32.offset_ut[1] as f64,
        c32.offset_ut[2] as f64,
    ];
    assert!(dist(o32, b) < 0.2, "{o32:?}");
    let m32 = c32.matrix.map(|r| r.map(f64::from));
    assert!(off_identity(&m32, &a) < 2e-3);
}

#[test]
fn a_given_field_strength_scales_the_calibrated_norm() {
    let a = symmetric([0.9, 1.1, 1.2], &rotation(1.0, 0.2, -0.3));
    let readings = distort(&spiral(4000), &a, [5.0, 10.0, -40.0], 50.0, 0.0);
    let config = MagCalibratorConfig {
        field_ut: Some(50.0),
        ..Default::default()
    };
    let c = calibrate_f64(&readings, config).unwrap();
    assert_eq!(c.field_ut, 50.0);
    for m in readings.iter().step_by(97) {
        let v = c.apply(*m).unwrap();
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        assert!((n - 50.0).abs() < 0.05, "{n}");
    }
}

#[test]
fn the_offset_is_the_value_subtracted_from_the_raw_reading() {
    let readings = distort(
        &spiral(3000),
        &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
        [12.0, -7.0, 3.0],
        45.0,
        0.0,
    );
    let c = calibrate_f64(&readings, Default::default()).unwrap();
    // The raw reading at the offset is the zero field.
    let zero = c.apply(c.offset_ut).unwrap();
    assert!(zero.iter().all(|v| v.abs() < 1e-12));
    assert!(dist(c.offset_ut, [12.0, -7.0, 3.0]) < 1e-3);
}

#[test]
fn a_recording_at_rest_is_refused_as_at_rest() {
    let mut rng = Noise(7);
    let still: Vec<[f64; 3]> = (0..3000)
        .map(|_| {
            [
                20.0 + 0.5 * rng.next(),
                5.0 + 0.5 * rng.next(),
                -40.0 + 0.5 * rng.next(),
            ]
        })
        .collect();
    assert!(matches!(
        calibrate_f64(&still, Default::default()),
        Err(CalibrationError::AtRest { .. })
    ));
}

#[test]
fn rotation_about_one_axis_only_is_refused_as_too_little_rotation() {
    // Turning about the vertical: the field sweeps a cone around it (dip 60°).
    for axis_tilt in [0.0, 0.6, 1.4] {
        let r = rotation(0.3, axis_tilt, 0.2);
        let dirs: Vec<[f64; 3]> = (0..4000)
            .map(|i| {
                let a = i as f64 * 0.01;
                let d = [0.5 * a.cos(), 0.5 * a.sin(), -0.866];
                [0, 1, 2].map(|k| (0..3).map(|j| r[k][j] * d[j]).sum())
            })
            .collect();
        let readings = distort(
            &dirs,
            &symmetric([0.9, 1.1, 1.0], &rotation(0.5, 0.5, 0.5)),
            [20.0, 0.0, 10.0],
            50.0,
            0.3,
        );
        let got = calibrate_f64(&readings, Default::default());
        assert!(
            matches!(got, Err(CalibrationError::TooLittleRotation { .. })),
            "{got:?}"
        );
    }
}

#[test]
fn nan_and_saturated_readings_are_refused_and_named() {
    let readings = distort(
        &spiral(3000),
        &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
        [0.0; 3],
        50.0,
        0.0,
    );
    let mut c = MagCalibrator::<f64>::new(Default::default()).unwrap();
    for (i, m) in readings.iter().enumerate() {
        let m = if i % 50 == 0 {
            [f64::NAN, m[1], m[2]]
        } else {
            *m
        };
        let _ = c.push(m);
    }
    assert_eq!(c.push([f64::INFINITY, 0.0, 0.0]), MagSample::NonFinite);
    assert!(matches!(
        c.fit(),
        Err(CalibrationError::NonFiniteSamples { .. })
    ));
    assert!(c.samples().iter().all(|s| s.iter().all(|v| v.is_finite())));

    let config = MagCalibratorConfig {
        saturation_ut: Some(45.0),
        ..Default::default()
    };
    let mut c = MagCalibrator::<f64>::new(config).unwrap();
    let mut saturated = 0;
    for m in &readings {
        saturated += usize::from(c.push(*m) == MagSample::Saturated);
    }
    assert!(saturated > 100);
    assert_eq!(
        c.fit(),
        Err(CalibrationError::SaturatedSamples {
            count: saturated as u32
        })
    );
}

#[test]
fn a_field_that_changes_during_the_recording_is_refused_by_its_residual() {
    let a = symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0));
    let mut readings = distort(&spiral(3000), &a, [0.0; 3], 50.0, 0.2);
    // A magnet comes close for the second half: 15 µT more on x.
    readings.extend(distort(&spiral(3000), &a, [15.0, 0.0, 0.0], 50.0, 0.2));
    let got = calibrate_f64(&readings, Default::default());
    assert!(
        matches!(got, Err(CalibrationError::ResidualTooLarge { residual_pct }) if residual_pct > 5.0),
        "{got:?}"
    );
}

#[test]
fn offsets_and_scales_beyond_the_physical_are_refused() {
    let far = distort(
        &spiral(3000),
        &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
        [300.0, 0.0, 0.0],
        50.0,
        0.0,
    );
    let got = calibrate_f64(&far, Default::default());
    assert!(
        matches!(got, Err(CalibrationError::OffsetNotPhysical { offset_over_field }) if (offset_over_field - 6.0).abs() < 0.01),
        "{got:?}"
    );
    let squashed = distort(
        &spiral(3000),
        &symmetric([0.5, 1.2, 1.5], &rotation(0.2, 0.3, 0.4)),
        [10.0, 0.0, 0.0],
        50.0,
        0.0,
    );
    let got = calibrate_f64(&squashed, Default::default());
    assert!(
        matches!(got, Err(CalibrationError::ScaleNotPhysical { axis_ratio }) if (axis_ratio - 3.0).abs() < 0.01),
        "{got:?}"
    );
}

#[test]
fn a_bad_configuration_is_named() {
    let config = MagCalibratorConfig {
        min_separation_ut: f32::NAN,
        ..Default::default()
    };
    let err = MagCalibrator::<f32>::new(config).unwrap_err();
    assert!(matches!(err, CalibrationError::Config(e) if e.parameter() == "min_separation_ut"));
    let config = MagCalibratorConfig {
        field_ut: Some(-1.0f32),
        ..Default::default()
    };
    assert!(MagCalibrator::<f32>::new(config).is_err());
}

#[test]
fn the_buffer_thins_when_full_and_stays_spread() {
    let readings = distort(
        &spiral(20_000),
        &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
        [0.0; 3],
        50.0,
        0.1,
    );
    let mut c = MagCalibrator::<f64, 40>::new(Default::default()).unwrap();
    for m in &readings {
        let _ = c.push(*m);
    }
    assert!(c.samples().len() <= 40);
    assert!(c.separation_ut() > 5.0);
    // Still enough for a fit, from 40 readings.
    let fit = c.fit().unwrap();
    assert!(dist(fit.offset_ut, [0.0; 3]) < 0.5);
    let mut empty = MagCalibrator::<f64, 0>::new(Default::default()).unwrap();
    assert_eq!(empty.push([1.0, 2.0, 3.0]), MagSample::TooClose);
    assert!(matches!(
        empty.fit(),
        Err(CalibrationError::AtRest {
            distinct_samples: 0
        })
    ));
}

#[test]
fn progress_grows_with_the_rotation() {
    let readings = distort(
        &spiral(4000),
        &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
        [10.0, 0.0, 0.0],
        50.0,
        0.1,
    );
    let mut c = MagCalibrator::<f32>::new(Default::default()).unwrap();
    let mut last = 0.0f32;
    for (i, m) in readings.iter().enumerate() {
        let _ = c.push([m[0] as f32, m[1] as f32, m[2] as f32]);
        if i % 1000 == 999 {
            let p = c.progress();
            assert!(p.coverage_pct >= last, "{} after {last}", p.coverage_pct);
            last = p.coverage_pct;
        }
    }
    assert!(last > 90.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Any symmetric distortion with eigenvalues in [0.8, 1.25] and an offset of 50 µT.
    #[test]
    fn random_distortions_are_recovered(
        e in prop::array::uniform3(0.8f64..1.25),
        angles in prop::array::uniform3(-3.0f64..3.0),
        dir in prop::array::uniform3(-1.0f64..1.0),
    ) {
        let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt().max(1e-3);
        let b = dir.map(|v| 50.0 * v / n);
        let a = symmetric(e, &rotation(angles[0], angles[1], angles[2]));
        let readings = distort(&spiral(4000), &a, b, 50.0, 0.3);
        let c = calibrate_f32(&readings).unwrap();
        let o = c.offset_ut.map(f64::from);
        prop_assert!(dist(o, b) < 1.0, "{o:?} vs {b:?}");
        prop_assert!(off_identity(&c.matrix.map(|r| r.map(f64::from)), &a) < 0.01);
    }
}

#[test]
fn the_coverage_is_the_recordings_whatever_its_soft_iron() {
    // Two thirds of the sphere (z from −1 to 1/3), as a partial calibration dance leaves it.
    let dirs: Vec<[f64; 3]> = spiral(3000)
        .into_iter()
        .filter(|d| d[2] < 1.0 / 3.0)
        .collect();
    let round = calibrate_f64(
        &distort(
            &dirs,
            &symmetric([1.0; 3], &rotation(0.0, 0.0, 0.0)),
            [0.0; 3],
            48.0,
            0.0,
        ),
        Default::default(),
    )
    .unwrap();
    for (e, r) in [
        ([0.8, 1.25, 1.0], rotation(0.3, 1.2, -0.4)),
        ([1.25, 0.9, 0.8], rotation(-1.0, 0.2, 0.7)),
    ] {
        let a = symmetric(e, &r);
        let c = calibrate_f64(
            &distort(&dirs, &a, [20.0, -35.0, 10.0], 48.0, 0.0),
            Default::default(),
        )
        .unwrap();
        // Counted on M·(m − b) = c·d: the same sections, to the readings the buffer kept.
        assert!(
            (c.coverage_pct - round.coverage_pct).abs() <= 2.5,
            "{} vs {}",
            c.coverage_pct,
            round.coverage_pct
        );
        assert!(round.coverage_pct > 50.0 && round.coverage_pct < 90.0);
    }
}

#[test]
fn the_default_calibrator_fits_in_3_kb() {
    // 200 readings of 12 bytes and the bookkeeping (more on a 64-bit host than on the target).
    assert!(std::mem::size_of::<MagCalibrator<f32>>() <= 3 * 1024);
    assert_eq!(std::mem::size_of::<MagCalibration<f32>>(), 64);
}
