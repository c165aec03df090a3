//! `bytemuck` feature: Pod casts of the `#[repr(C)]` types, both ways, and a unit quaternion
//! that casts to bytes only.

use attitude::{Dcm, Quaternion, ZyxEuler};

#[test]
fn quaternions_cast_to_and_from_their_components() {
    let q = Quaternion::new(0.9f32, 0.1, 0.3, -0.2);
    let c: [f32; 4] = bytemuck::cast(q);
    assert_eq!(c, q.to_array());
    assert_eq!(bytemuck::cast::<[f32; 4], Quaternion<f32>>(c), q);
    let many = [q, -q, Quaternion::IDENTITY];
    let wide = [Quaternion::new(1.0f64, 2.0, 3.0, 4.0)];
    let flat: &[f64] = bytemuck::cast_slice(&wide);
    assert_eq!(flat, &[1.0, 2.0, 3.0, 4.0]);
    let bytes: &[u8] = bytemuck::cast_slice(&many);
    assert_eq!(bytes.len(), 3 * 16);
    assert_eq!(&bytes[0..4], &0.9f32.to_ne_bytes());
    let back: &[Quaternion<f32>] = bytemuck::cast_slice(bytes);
    assert_eq!(back, &many);
    assert_eq!(
        <Quaternion<f32> as bytemuck::Zeroable>::zeroed(),
        Quaternion::new(0.0, 0.0, 0.0, 0.0)
    );
}

#[test]
fn dcm_and_euler_cast_row_major() {
    let c = Quaternion::new(0.9f64, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap()
        .to_dcm();
    let flat: [f64; 9] = bytemuck::cast(c);
    assert_eq!(flat[1], c.rows[0][1]);
    assert_eq!(flat[3], c.rows[1][0]);
    assert_eq!(bytemuck::cast::<[f64; 9], Dcm<f64>>(flat), c);
    let e = ZyxEuler {
        roll_rad: 0.1f32,
        pitch_rad: 0.2,
        yaw_rad: 0.3,
    };
    assert_eq!(
        bytemuck::cast::<ZyxEuler<f32>, [f32; 3]>(e),
        [0.1, 0.2, 0.3]
    );
}

#[test]
fn a_unit_quaternion_casts_to_bytes() {
    let u = Quaternion::new(0.9f32, 0.1, 0.3, -0.2)
        .try_normalize()
        .unwrap();
    let bytes = bytemuck::bytes_of(&u);
    assert_eq!(bytes, bytemuck::bytes_of(u.quaternion()));
    // The way back: as a Quaternion, normalized (there is no Pod cast into UnitQuaternion).
    let q: Quaternion<f32> = bytemuck::pod_read_unaligned(bytes);
    assert_eq!(q, *u.quaternion()); // the same bits
                                    // Re-normalizing a unit value may move its last bit; angle_to resolves that (3.7e-9 rad).
    assert!(q.try_normalize().unwrap().angle_to(&u) < 1e-7);
}

#[test]
fn calibrations_cast_to_and_from_flash_words() {
    use attitude::calibration::{AccelCalibration, MagCalibration};
    let mut cal = MagCalibration::<f32>::identity();
    cal.offset_ut = [12.5, -3.0, 40.0];
    cal.field_ut = 48.0;
    let words: [f32; 16] = bytemuck::cast(cal);
    assert_eq!(&words[..4], &[12.5, -3.0, 40.0, 1.0]);
    assert_eq!(bytemuck::cast::<[f32; 16], MagCalibration<f32>>(words), cal);
    let a = AccelCalibration::<f64> {
        offset_m_s2: [0.1, 0.2, 0.3],
        matrix: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        residual_m_s2: 0.01,
    };
    let back: AccelCalibration<f64> = bytemuck::pod_read_unaligned(bytemuck::bytes_of(&a));
    assert_eq!(back, a);
}

#[test]
fn a_decoupled_state_casts_to_flash_words_and_back() {
    use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, DecoupledState};
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    for i in 0..500 {
        let t = i as f32 * 0.01;
        f.update(
            [0.1, 0.0, 0.4],
            [0.0, 0.3 * t.sin(), 9.8],
            Some([3.0, 20.0, -40.0]),
            0.01,
        );
    }
    let state = f.state();
    // As flash words (116 of them) and as bytes, the way firmware writes a page.
    let words: &[f32] = bytemuck::cast_slice(core::slice::from_ref(&state));
    assert_eq!(words.len(), 116);
    assert_eq!(
        words[0],
        DecoupledState::<f32>::FORMAT as f32,
        "the format comes first"
    );
    let flash: Vec<u8> = bytemuck::cast_slice(words).to_vec();
    let back: DecoupledState<f32> = bytemuck::pod_read_unaligned(&flash);
    assert_eq!(back, state);
    let mut g = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    g.set_state(&back).unwrap();
    assert_eq!(g.quaternion(), f.quaternion());
}
