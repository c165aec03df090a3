//! Runs one function over the benchmark input set a given number of times, for
//! `tools/callgrind.sh`, which counts the instructions under valgrind and differences two
//! repetition counts, so start-up and input generation cancel out exactly.
//!
//! Usage: `instr_count <function> <repetitions>`; `instr_count list` prints the names.

use attitude_eval::bench_inputs as inputs;
use attitude_peers::zyx as peers;

use attitude::{Dcm, Fast, Libm, Math, Micromath, Quaternion, ZyxEuler};
use std::hint::black_box;

type Job = (&'static str, fn(&Data));

struct Data {
    raw: Vec<[f32; 4]>,
    qs: Vec<Quaternion<f32>>,
    angles: Vec<ZyxEuler<f32>>,
    dcms: Vec<Dcm<f32>>,
}

fn each<T, R>(xs: &[T], f: impl Fn(&T) -> R) {
    for x in xs {
        black_box(f(black_box(x)));
    }
}

macro_rules! backend_jobs {
    ($m:ty, $name:literal) => {
        [
            (
                concat!($name, "/to_zyx_euler"),
                (|d: &Data| each(&d.qs, |q| q.with_math::<$m>().to_zyx_euler())) as fn(&Data),
            ),
            (concat!($name, "/to_textbook_euler"), |d: &Data| {
                each(&d.qs, |q| q.with_math::<$m>().to_textbook_euler())
            }),
            (concat!($name, "/to_ano_euler"), |d: &Data| {
                each(&d.qs, |q| q.with_math::<$m>().to_ano_euler())
            }),
            (concat!($name, "/from_zyx_euler"), |d: &Data| {
                each(&d.angles, |e| e.with_math::<$m>().to_quaternion())
            }),
            (concat!($name, "/normalize"), |d: &Data| {
                each(&d.qs, |q| q.with_math::<$m>().try_normalize())
            }),
            (concat!($name, "/normalize_or_identity"), |d: &Data| {
                each(&d.qs, |q| q.with_math::<$m>().normalize_or_identity())
            }),
            (concat!($name, "/dcm_to_quaternion"), |d: &Data| {
                each(&d.dcms, |m| m.with_math::<$m>().try_to_quaternion())
            }),
            (concat!($name, "/atan2"), |d: &Data| {
                each(&d.raw, |q| <$m as Math<f32>>::atan2(q[0], q[1]))
            }),
            (concat!($name, "/sqrt"), |d: &Data| {
                each(&d.raw, |q| <$m as Math<f32>>::sqrt(q[0] * q[0]))
            }),
            (concat!($name, "/sin_cos"), |d: &Data| {
                each(&d.angles, |e| <$m as Math<f32>>::sin_cos(e.yaw_rad))
            }),
        ]
    };
}

fn jobs() -> Vec<Job> {
    let mut v: Vec<Job> = vec![
        ("empty_loop", |d| each(&d.qs, |q| *q)),
        ("to_dcm", |d| each(&d.qs, Dcm::from_quaternion)),
        ("glam_to_euler_zyx", |d| each(&d.raw, peers::glam_zyx)),
        ("nalgebra_euler_angles", |d| {
            each(&d.raw, peers::nalgebra_zyx)
        }),
        ("quaternion_core_zyx", |d| {
            each(&d.raw, peers::quaternion_core_zyx)
        }),
        ("micromath_to_euler", |d| each(&d.raw, peers::micromath_zyx)),
        ("plain_libm_zyx", |d| each(&d.raw, peers::plain_libm_zyx)),
        ("glam_vec4_try_normalize", |d| {
            each(&d.raw, |q| {
                glam::Vec4::new(q[1], q[2], q[3], q[0]).try_normalize()
            })
        }),
        ("glam_normalize", |d| {
            each(&d.raw, |q| {
                glam::Quat::from_xyzw(q[1], q[2], q[3], q[0]).normalize()
            })
        }),
    ];
    v.extend(backend_jobs!(Libm, "libm"));
    v.extend(backend_jobs!(Fast, "fast"));
    v.extend(backend_jobs!(Micromath, "micromath"));
    v
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let jobs = jobs();
    if args.get(1).map(String::as_str) == Some("list") {
        for (name, _) in &jobs {
            println!("{name}");
        }
        return;
    }
    let (Some(name), Some(reps)) = (args.get(1), args.get(2).and_then(|r| r.parse::<u32>().ok()))
    else {
        eprintln!("usage: instr_count <function|list> <repetitions>");
        std::process::exit(2);
    };
    let Some((_, job)) = jobs.iter().find(|(n, _)| n == name) else {
        eprintln!("unknown function {name}; `instr_count list` shows the names");
        std::process::exit(2);
    };
    let raw = inputs::quaternions();
    let qs: Vec<Quaternion<f32>> = raw.iter().map(|&q| Quaternion::from_array(q)).collect();
    let angles = inputs::zyx_angles()
        .iter()
        .map(|&[r, p, y]| ZyxEuler {
            roll_rad: r,
            pitch_rad: p,
            yaw_rad: y,
        })
        .collect();
    let dcms = qs.iter().map(Dcm::from_quaternion).collect();
    let data = Data {
        raw,
        qs,
        angles,
        dcms,
    };
    for _ in 0..reps {
        job(black_box(&data));
    }
}
