mod common;
use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams, Mahony, MahonyConfig};
use attitude_sim::profile::{Profile, Scenario};

#[test]
#[ignore]
fn probe() {
    for (p, secs) in [
        (Profile::Flight { in_air: true }, 60.0),
        (Profile::Flight { in_air: false }, 60.0),
        (Profile::Turning, 60.0),
        (Profile::Handheld, 60.0),
    ] {
        for seed in [1u64, 2, 3, 4] {
            let rec = Scenario {
                seconds: secs,
                ..Scenario::new(p, seed)
            }
            .simulate();
            let mut d: DecoupledFilter<f32> =
                DecoupledFilter::new(DecoupledParams::default()).unwrap();
            let mut m: Mahony<f32> = Mahony::new(MahonyConfig::classic(0.74, 0.0012)).unwrap();
            let mut g: Mahony<f32> = Mahony::new(MahonyConfig::classic(0.0, 0.0)).unwrap();
            let a = common::rmse_deg(&common::run(&mut d, &rec), &rec);
            let b = common::rmse_deg(&common::run(&mut m, &rec), &rec);
            let c = common::rmse_deg(
                &common::run(&mut g as &mut dyn AttitudeFilter<f32>, &rec),
                &rec,
            );
            println!(
                "{} s{seed}: decoupled {:.2}/{:.2} mahony {:.2}/{:.2} gyro-only {:.2}/{:.2}",
                p.name(),
                a.0,
                a.1,
                b.0,
                b.1,
                c.0,
                c.1
            );
        }
    }
}
