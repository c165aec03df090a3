//! The [`AttitudeFilter`] contract of the decoupled filter: the sample gate around its
//! update, start, reset and the setters.

use super::kernels::renormalize;
use super::mag_gate::MagUse;
use super::start::StartPhase;
use super::DecoupledFilter;
use crate::ahrs::elapsed::Elapsed;
use crate::ahrs::heading::turn_to_heading;
use crate::ahrs::init_error::InitError;
use crate::ahrs::report::{AccelStatus, GyroStatus, MagStatus, UpdateReport};
use crate::ahrs::sample_gate::{SampleGate, STANDARD_GRAVITY_M_S2};
use crate::ahrs::AttitudeFilter;
use crate::error::AttitudeError;
use crate::math::{Math, WithMath};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3::{dot, sub};

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// After `set_quaternion` / `set_heading` the given heading is trusted: the magnetometer
    /// correction continues at its normal gain instead of starting as a running mean (which
    /// would replace it by the next sample's heading).
    fn trust_heading(&mut self) {
        self.mag_start = StartPhase::SET;
        // Nor is it replaced by doubtful fields as a heading nobody set would be.
        self.phase.flags.heading_steady = true;
    }
}

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// The update on the samples as ten scalars (gyro, accelerometer, magnetometer, dt):
    /// floats pass in the FPU's registers, arrays through memory, so a caller that relabels
    /// or mounts the samples first ([`Framed`](crate::ahrs::Framed)) hands them over as
    /// cheaply as one that does not. Not inlined: one copy of the body serves both.
    // Ten floats and a flag: one argument per register is the point.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn update_scalars(
        &mut self,
        gx: F,
        gy: F,
        gz: F,
        ax: F,
        ay: F,
        az: F,
        mx: F,
        my: F,
        mz: F,
        dt_s: F,
        mag_given: bool,
    ) -> UpdateReport {
        let gyro_rad_s = [gx, gy, gz];
        let accel_m_s2 = [ax, ay, az];
        let mag = mag_given.then_some([mx, my, mz]);
        let mut report = self
            .params
            .gate
            .judge(gyro_rad_s, accel_m_s2, mag, dt_s, &self.estimate);
        if report.is_rejected() {
            return report;
        }
        // Before any start, the running-mean low-passes start from this sample by themselves.
        self.phase.step(&mut report, dt_s, &self.params.gate);
        if report.gyro == GyroStatus::Saturated {
            // The clipped rate turned the gyro frame wrongly: what the low-passes hold is stale.
            // Restarted as running means, inclination and heading re-converge as at start-up.
            self.acc_start = StartPhase::FRESH;
            self.mag_start = StartPhase::FRESH;
        }
        let acc = (report.accel == AccelStatus::Used).then_some(accel_m_s2);

        if !self.phase.flags.rest_seeded {
            if let Some(a) = acc {
                // The rest detector's low-passes start from the first usable sample.
                self.rest.seed(gyro_rad_s, a);
                self.phase.flags.rest_seeded = true;
            }
        }
        let rate2 = self.rest.update(gyro_rad_s, acc, dt_s, &self.params);
        let omega = sub(gyro_rad_s, self.rest.bias_rad_s);
        let theta = [omega[0] * dt_s, omega[1] * dt_s, omega[2] * dt_s];
        // Finite and bounded (each axis ≤ max_rate_rad_s, dt ≤ max_dt_s), so this cannot
        // fail; the state is kept if it ever did.
        // Written back on both paths: one value after the branch, kept in registers for the
        // accelerometer's rotation below instead of loaded again from `self`.
        let q_gyr = self.q_gyr;
        self.q_gyr = match WithMath::<UnitQuaternion<F>, M>::rotation_vector_to_quaternion(theta) {
            Ok(dq) => renormalize::<F, M>(q_gyr * dq.into_inner(), q_gyr),
            Err(_) => q_gyr,
        };

        if let Some(a) = acc {
            self.feed_accelerometer(a, dt_s);
        }
        let q_6d = self.q_6d();
        if let (MagStatus::Used, Some(m)) = (report.mag, mag) {
            // This sample's squared angle of rotation: how far the estimate may be from the
            // reading's instant (see `MagOffset::learned_field`).
            match self.feed_magnetometer(m, &q_6d, rate2, dot(theta, theta), dt_s) {
                MagUse::Disturbed => {
                    report.mag = MagStatus::Disturbed;
                    self.mag_disturbed_s.add(dt_s);
                }
                MagUse::NoHorizontal => report.mag = MagStatus::ParallelToGravity,
                // Used, at full gain or (Unconfirmed, Fallback, Offset) reduced or corrected.
                _ => self.mag_disturbed_s = Elapsed::zero(),
            }
        }
        // After the magnetometer: its heading loop learns over the block this sample may end
        // (`MotionBias::block_ending`), without the block's length carried through.
        self.learn_tilt_bias(acc, &q_6d, dt_s);
        self.refresh_estimate(&q_6d);
        report
    }
}

impl<F: Real, M: Math<F>> AttitudeFilter<F> for DecoupledFilter<F, M> {
    /// Restarts the filter (bias estimate and magnetic reference included) with tilt from
    /// `accel_m_s2` and heading from `mag`, judged by the gate
    /// ([`SampleGate::judge_start`]). On error the filter is left as it was.
    fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError> {
        let (up_b, _) = self.params.gate.judge_start::<M>(accel_m_s2, mag)?;
        *self = Self::fresh(self.params);
        // With no samples seen, the start gain is 1: the filters take these values exactly.
        // Only the direction matters; scaling it to 1 g keeps an odd first magnitude out of
        // the low-pass state.
        let g = F::from_f64(STANDARD_GRAVITY_M_S2);
        self.feed_accelerometer(up_b.map(|x| x * g), F::ONE);
        if let Some(m) = mag {
            // The raw field: its norm becomes the disturbance gate's first reference.
            let rate = self.rest.gyro_lp_rad_s();
            self.feed_magnetometer(m, &self.q_6d(), dot(rate, rate), F::ZERO, F::ONE);
        }
        self.refresh_estimate(&self.q_6d());
        self.phase.start();
        Ok(())
    }

    #[inline(always)]
    fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        let m = mag.unwrap_or([F::ZERO; 3]);
        self.update_mag_flagged(gyro_rad_s, accel_m_s2, m, mag.is_some(), dt_s)
    }

    #[inline(always)]
    fn update_mag_flagged(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: [F; 3],
        mag_given: bool,
        dt_s: F,
    ) -> UpdateReport {
        let [gx, gy, gz] = gyro_rad_s;
        let [ax, ay, az] = accel_m_s2;
        let [mx, my, mz] = mag;
        self.update_scalars(gx, gy, gz, ax, ay, az, mx, my, mz, dt_s, mag_given)
    }

    fn quaternion(&self) -> UnitQuaternion<F> {
        // `refresh_estimate` is the only writer, and it normalizes.
        UnitQuaternion::new_unchecked(self.estimate)
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.params);
    }

    /// The gyro frame restarts at `q` (inclination and heading corrections cleared, the
    /// accelerometer low-pass set to gravity straight up); bias and magnetic reference kept.
    fn set_quaternion(&mut self, q: Quaternion<F>) -> Result<(), AttitudeError> {
        let q = q.with_math::<M>().try_normalize()?.into_inner();
        self.q_gyr = q;
        self.q_inc = [F::ONE, F::ZERO, F::ZERO];
        self.heading_half = [F::ONE, F::ZERO];
        let up = [F::ZERO, F::ZERO, F::from_f64(STANDARD_GRAVITY_M_S2)];
        self.acc_lp1_m_s2 = up;
        self.acc_lp2_m_s2 = up;
        self.acc_trust.seed(up);
        // Likewise for the inclination: the low-pass continues from gravity at normal gain.
        self.acc_start = StartPhase::SET;
        // The rotation's past is no longer comparable with its present: H restarts.
        self.motion_bias.unseed();
        self.trust_heading();
        self.estimate = q;
        self.phase.start();
        Ok(())
    }

    /// Turns the heading correction Rz(δ); inclination and gyro frame unchanged.
    fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError> {
        let turn = turn_to_heading::<F, M>(&self.estimate, heading_rad)?;
        let [c, s] = self.heading_half;
        // Both are rotations about z: (c_t, s_t) ⊗ (c, s) = (c_t·c − s_t·s, s_t·c + c_t·s).
        let turned = Quaternion::new(
            turn.q0 * c - turn.q3 * s,
            F::ZERO,
            F::ZERO,
            turn.q3 * c + turn.q0 * s,
        );
        let turned = renormalize::<F, M>(turned, Quaternion::new(c, F::ZERO, F::ZERO, s));
        self.heading_half = [turned.q0, turned.q3];
        self.trust_heading();
        self.refresh_estimate(&self.q_6d());
        Ok(())
    }

    /// The bias learned at rest and in motion (subtracted before integration).
    fn gyro_bias_rad_s(&self) -> [F; 3] {
        self.rest.bias_rad_s
    }

    fn sample_gate(&self) -> &SampleGate<F> {
        &self.params.gate
    }
}
