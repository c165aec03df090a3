//! `DecoupledFilter`'s bias fit in motion remembers what it has seen (`motion_bias`): on a
//! multicopter flight, whose accelerometer the inclination distrusts, the bias learned is not
//! moved by each block's noise as much as a fit without memory moves it.
//!
//! The gyro is given without its bias (the simulator's truth taken out), so the true bias is
//! zero and whatever the filter learns is the learner's own noise: the error that limits the
//! flights once the bias is known (`docs/estimation.md`, "The fit's memory").

use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
use attitude_sim::profile::{Profile, Scenario};

/// The RMS (°/s, over the three axes) of the bias the filter learns from `from_s` on, the
/// recording's gyro fed without its true bias.
fn learned_noise_after(s: &Scenario, from_s: f64) -> f64 {
    let rec = s.simulate();
    let mut f = DecoupledFilter::<f32>::new(DecoupledParams::default()).unwrap();
    let v = |a: [f64; 3]| a.map(|x| x as f32);
    let first = rec.rows[0];
    f.initialize(v(first.acc_m_s2), Some(v(first.mag_ut)))
        .expect("the first sample starts the filter");
    let dt = (1.0 / rec.rate_hz) as f32;
    let skip = (from_s * rec.rate_hz).round() as usize;
    let (mut sum2, mut n) = (0.0f64, 0usize);
    for (i, (r, bias)) in rec.rows.iter().zip(&rec.gyro_bias_rad_s).enumerate() {
        let gyro = [0, 1, 2].map(|k| r.gyro_rad_s[k] - bias[k]);
        f.update(v(gyro), v(r.acc_m_s2), Some(v(r.mag_ut)), dt);
        if i >= skip {
            sum2 += f
                .gyro_bias_rad_s()
                .iter()
                .map(|&b| f64::from(b).powi(2))
                .sum::<f64>();
            n += 3;
        }
    }
    (sum2 / n as f64).sqrt().to_degrees()
}

#[test]
fn a_flight_does_not_learn_its_accelerations_as_bias() {
    // Ground starts, none a tuning seed (1–6) or a checking one (101–106). A fit without
    // memory (one loop of T_b for every block) learned 0.046, 0.062, 0.054 and 0.121 °/s
    // here, 0.071 on average; with the memory 0.036, 0.045, 0.038 and 0.081, 0.050.
    let mut sum = 0.0;
    let seeds = [23, 25, 26, 27];
    for seed in seeds {
        let s = Scenario {
            seconds: 240.0,
            rate_hz: 200.0,
            ..Scenario::new(Profile::Flight { in_air: false }, seed)
        };
        let e = learned_noise_after(&s, 60.0);
        eprintln!("flight seed {seed}: learned {e:.3} °/s RMS from 60 s on, true bias 0");
        assert!(e <= 0.1, "seed {seed}: {e:.3} °/s");
        sum += e;
    }
    let mean = sum / seeds.len() as f64;
    assert!(mean <= 0.06, "mean {mean:.3} °/s");
}
