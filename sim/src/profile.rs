//! The four profiles with their default sensors: what `--profile NAME --seed N` generates.

use crate::magnetic::MotorInterference;
use crate::motion::{car::Car, flight::Flight, handheld::Handheld, turning::Turning};
use crate::residuals::Residuals;
use crate::rng::Rng;
use crate::sensors::{record, Recording, SensorSpec, Vibration, RATE_RANGE_HZ};
use crate::truth::Motion;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// The streams of one seed: the motion and the sensors draw from separate generators.
const MOTION_STREAM: u64 = 1;
const SENSOR_STREAM: u64 = 2;
const RESIDUAL_STREAM: u64 = 3;

/// A motion profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Profile {
    /// A multicopter from take-off (or, `in_air`, from well after it).
    Flight {
        /// The recording starts in the air, not on the ground.
        in_air: bool,
    },
    /// A car.
    Car,
    /// A hand-held sensor (`lab`: with a calibrated sensor's residuals, see
    /// [`residuals`](crate::residuals), as another lab's recordings carry them).
    Handheld {
        /// The sensors carry calibration residuals.
        lab: bool,
    },
    /// 30 °/s about a tilted axis with 0.5 °/s of gyro bias per axis.
    Turning,
}

impl Profile {
    /// The profile of a CLI name: `flight`, `flight-air`, `car`, `handheld`, `handheld-lab`,
    /// `turning`.
    pub fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "flight" => Profile::Flight { in_air: false },
            "flight-air" => Profile::Flight { in_air: true },
            "car" => Profile::Car,
            "handheld" => Profile::Handheld { lab: false },
            "handheld-lab" => Profile::Handheld { lab: true },
            "turning" => Profile::Turning,
            _ => return None,
        })
    }

    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Flight { in_air: false } => "flight",
            Profile::Flight { in_air: true } => "flight-air",
            Profile::Car => "car",
            Profile::Handheld { lab: false } => "handheld",
            Profile::Handheld { lab: true } => "handheld-lab",
            Profile::Turning => "turning",
        }
    }

    /// Default output rate, Hz.
    pub fn default_rate_hz(self) -> f64 {
        match self {
            Profile::Flight { .. } => 1000.0,
            Profile::Car | Profile::Handheld { .. } => 100.0,
            Profile::Turning => 500.0,
        }
    }

    /// Default length, s.
    pub fn default_seconds(self) -> f64 {
        match self {
            Profile::Flight { .. } | Profile::Car => 600.0,
            Profile::Handheld { .. } | Profile::Turning => 300.0,
        }
    }

    /// The motion of `seed`, at least `seconds` long.
    pub fn motion(self, seed: u64, seconds: f64) -> Box<dyn Motion> {
        let mut rng = Rng::new(seed, MOTION_STREAM);
        match self {
            Profile::Flight { in_air } => Box::new(Flight::new(&mut rng, in_air)),
            Profile::Car => Box::new(Car::new(&mut rng, seconds)),
            Profile::Handheld { .. } => Box::new(Handheld::new(&mut rng, seconds)),
            Profile::Turning => Box::new(Turning::new(&mut rng)),
        }
    }

    /// The sensors of this profile at `rate_hz`, their random parts drawn from `rng`.
    pub fn sensors(self, rate_hz: f64, rng: &mut Rng) -> SensorSpec {
        // A consumer 6-axis MEMS IMU (ICM-42688/BMI088 class): gyro noise 0.005 °/s/√Hz,
        // accelerometer 200 µg/√Hz, ±2000 °/s and ±16 g; a magnetometer with 0.3 µT noise.
        let mut s = SensorSpec {
            rate_hz,
            gyro_noise_rad_s_sqrt_hz: 0.005 * DEG,
            gyro_bias_rad_s: 0.5 * DEG,
            gyro_bias_fixed_rad_s: None,
            // 0.005 °/s/√s: σ ≈ 0.12 °/s after 10 minutes, a MEMS gyro warming up.
            gyro_bias_walk_rad_s_sqrt_s: 0.005 * DEG,
            gyro_range_rad_s: 2000.0 * DEG,
            acc_noise_m_s2_sqrt_hz: 200e-6 * 9.806_65,
            acc_range_m_s2: 16.0 * 9.806_65,
            mag_noise_ut: 0.3,
            vibration: None,
            interference: None,
            residuals: None,
        };
        match self {
            Profile::Flight { .. } => {
                // A flight controller's gyro is trimmed less well and runs warmer.
                s.gyro_bias_rad_s = 1.0 * DEG;
                s.gyro_bias_walk_rad_s_sqrt_s = 0.01 * DEG;
                // Rotors at 100–170 Hz at hover; a soft-mounted board still sees a few m/s².
                let hover_hz = rng.uniform(100.0, 170.0);
                s.vibration = Some(Vibration::random(rng, hover_hz, 1.5, 0.02));
                s.interference = Some(MotorInterference::random(rng, (5.0, 15.0)));
            }
            Profile::Car => s.acc_range_m_s2 = 8.0 * 9.806_65,
            Profile::Handheld { lab: false } => {}
            Profile::Handheld { lab: true } => {
                // From a generator of their own, seeded off the sensor stream without advancing
                // it: the same seed without them has the same bias and noise.
                let mut r = Rng::new(rng.clone().next_u64(), RESIDUAL_STREAM);
                s.residuals = Some(Residuals::random(&mut r));
            }
            Profile::Turning => {
                s.gyro_bias_fixed_rad_s = Some([0, 1, 2].map(|_| rng.sign() * 0.5 * DEG));
                s.gyro_bias_walk_rad_s_sqrt_s = 0.0;
            }
        }
        s
    }
}

/// One recording to generate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// The profile.
    pub profile: Profile,
    /// The seed.
    pub seed: u64,
    /// Output rate, Hz, within [`RATE_RANGE_HZ`].
    pub rate_hz: f64,
    /// Length, s.
    pub seconds: f64,
}

impl Scenario {
    /// The profile's defaults for `seed`.
    pub fn new(profile: Profile, seed: u64) -> Self {
        Scenario {
            profile,
            seed,
            rate_hz: profile.default_rate_hz(),
            seconds: profile.default_seconds(),
        }
    }

    /// `Err` when the rate is outside [`RATE_RANGE_HZ`] or the length is not positive.
    pub fn check(&self) -> Result<(), String> {
        if !(self.rate_hz >= RATE_RANGE_HZ.0 && self.rate_hz <= RATE_RANGE_HZ.1) {
            return Err(format!(
                "rate {} Hz outside {}–{} Hz",
                self.rate_hz, RATE_RANGE_HZ.0, RATE_RANGE_HZ.1
            ));
        }
        if !(self.seconds > 0.0 && self.seconds <= 86_400.0) {
            return Err(format!("length {} s not in (0, 86400]", self.seconds));
        }
        Ok(())
    }

    /// The file name: `PROFILE_sSEED_RATEhz.csv.gz`.
    pub fn file_name(&self) -> String {
        format!(
            "{}_s{:03}_{}hz.csv.gz",
            self.profile.name(),
            self.seed,
            self.rate_hz
        )
    }

    /// The sensors [`simulate`](Self::simulate) records with (their random parts drawn for
    /// this seed).
    pub fn sensors(&self) -> SensorSpec {
        self.sensors_and_stream().0
    }

    /// The sensors, and the sensor stream after their draws (the recording draws on from it).
    fn sensors_and_stream(&self) -> (SensorSpec, Rng) {
        let mut rng = Rng::new(self.seed, SENSOR_STREAM);
        let spec = self.profile.sensors(self.rate_hz, &mut rng);
        (spec, rng)
    }

    /// Generates the recording.
    pub fn simulate(&self) -> Recording {
        self.simulate_without(Without::NOTHING)
    }

    /// Generates the recording with the parts `without` names left out of the sensors, and
    /// everything else as [`simulate`](Self::simulate) draws it: the same motion and constant
    /// bias (the parts are drawn, then dropped), so that the difference is what those parts
    /// cost. Without the interference the noise is the same too; without the bias walk or the
    /// vibration it is drawn alike but not the same (those parts no longer draw from the
    /// stream they share with it).
    pub fn simulate_without(&self, without: Without) -> Recording {
        let motion = self.profile.motion(self.seed, self.seconds);
        let (mut spec, mut rng) = self.sensors_and_stream();
        if without.interference {
            spec.interference = None;
        }
        if without.bias_walk {
            spec.gyro_bias_walk_rad_s_sqrt_s = 0.0;
        }
        if without.vibration {
            spec.vibration = None;
        }
        record(motion.as_ref(), &spec, self.seconds, &mut rng)
    }
}

/// Parts of a profile's sensors to leave out (`attitude-sim --without LIST`): judges of what
/// each part costs a filter, on otherwise the same recording.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Without {
    /// The magnetic interference that follows the throttle (flights).
    pub interference: bool,
    /// The gyro bias's random walk (the constant bias stays).
    pub bias_walk: bool,
    /// The rotors' vibration (flights).
    pub vibration: bool,
}

impl Without {
    /// Nothing left out.
    pub const NOTHING: Self = Without {
        interference: false,
        bias_walk: false,
        vibration: false,
    };

    /// The parts of a comma-separated list of `interference`, `bias-walk`, `vibration`.
    pub fn parse(list: &str) -> Result<Self, String> {
        let mut w = Self::NOTHING;
        for part in list.split(',') {
            match part.trim() {
                "interference" => w.interference = true,
                "bias-walk" => w.bias_walk = true,
                "vibration" => w.vibration = true,
                other => {
                    return Err(format!(
                        "unknown part `{other}` (known: interference, bias-walk, vibration)"
                    ))
                }
            }
        }
        Ok(w)
    }

    /// The list, as `parse` reads it (empty for nothing).
    pub fn list(&self) -> String {
        let parts = [
            (self.interference, "interference"),
            (self.bias_walk, "bias-walk"),
            (self.vibration, "vibration"),
        ];
        let names: Vec<&str> = parts.iter().filter(|p| p.0).map(|p| p.1).collect();
        names.join(",")
    }
}
