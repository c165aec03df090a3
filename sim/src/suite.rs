//! The standard sets of recordings: seeds 1–6 are for TUNING (choose parameters on them),
//! seeds 101–106 for CHECKING (judge the chosen parameters on them, never tune on them).

use crate::profile::{Profile, Scenario};

/// The seeds to tune on.
pub const TUNING_SEEDS: [u64; 6] = [1, 2, 3, 4, 5, 6];
/// The seeds to check on.
pub const CHECKING_SEEDS: [u64; 6] = [101, 102, 103, 104, 105, 106];

/// The names `--suite` accepts.
pub const NAMES: [&str; 4] = ["tune", "check", "all", "small"];

fn set(seeds: &[u64; 6]) -> Vec<Scenario> {
    let mut v = Vec::new();
    // Six flights: the odd-numbered ones from take-off, the even ones started in the air.
    for (i, &seed) in seeds.iter().enumerate() {
        v.push(Scenario::new(Profile::Flight { in_air: i % 2 == 1 }, seed));
    }
    for &seed in &seeds[..2] {
        v.push(Scenario::new(Profile::Car, seed));
    }
    for &seed in &seeds[..3] {
        v.push(Scenario::new(Profile::Handheld { lab: false }, seed));
    }
    for (&seed, rate_hz) in seeds[..3].iter().zip([500.0, 50.0, 2000.0]) {
        v.push(Scenario {
            rate_hz,
            ..Scenario::new(Profile::Turning, seed)
        });
    }
    v
}

/// The scenarios of suite `name`, or `None` for an unknown name.
pub fn suite(name: &str) -> Option<Vec<Scenario>> {
    Some(match name {
        "tune" => set(&TUNING_SEEDS),
        "check" => set(&CHECKING_SEEDS),
        "all" => {
            let mut v = set(&TUNING_SEEDS);
            v.extend(set(&CHECKING_SEEDS));
            v
        }
        // One short recording per profile (tuning seed 1): a quick look.
        "small" => [
            Profile::Flight { in_air: false },
            Profile::Flight { in_air: true },
            Profile::Car,
            Profile::Handheld { lab: false },
            Profile::Turning,
        ]
        .into_iter()
        .map(|p| Scenario {
            seconds: 60.0,
            ..Scenario::new(p, 1)
        })
        .collect(),
        _ => return None,
    })
}

/// `tuning` or `checking` for a seed of the standard suites, `other` otherwise.
pub fn role(seed: u64) -> &'static str {
    if TUNING_SEEDS.contains(&seed) {
        "tuning"
    } else if CHECKING_SEEDS.contains(&seed) {
        "checking"
    } else {
        "other"
    }
}
