//! A magnet that turns with the sensor (a battery, a motor and its wires, a speaker next to
//! the IMU) adds a constant vector to every reading in the *sensor* frame: m = Cᵀ·m_earth + b.
//! Its norm and dip sweep through Earth's values as the sensor turns, so the gate refuses the
//! raw field most of the time, lets chance matches through, and cannot confirm a reference
//! from it.
//!
//! b is found mostly without the attitude: as the sensor turns, m − b stays on a sphere of
//! Earth's radius, so b is the sphere's centre, fitted online from the readings alone. A fit
//! against the field the estimate predicts learns the estimate's own heading error, and an
//! estimate pulled by the magnet teaches the magnet back (simulated drones yawing at 3–8 °/s
//! with 6–13 µT of motor field, `docs/estimation.md`). A field fixed in the room leaves the
//! centre where it is: rotation keeps Cᵀ·(m_earth + d) on a sphere about the same centre; only
//! the radius changes, and the gate refuses the field for that.
//!
//! The fit is a normalised gradient step on (|m − b| − r)² along u − ū, the reading's
//! direction from the centre minus its running mean: the directions in which the readings
//! vary. A sensor turning about one axis sees u sweep a cone about it, so the centre's part
//! along the axis and the radius cannot be told apart; stepping along u − ū leaves that pair
//! to the radius and fits the rest at the rate of any rotation (1 − |ū|², the spread of u,
//! normalises the step). The spread is the sum of u's variances along the directions it
//! varies in, so the step is shared among them: a yaw (two directions) places the offset with
//! a time constant of 4·`tau_mag_s`, readings spread over the whole sphere with 6·`tau_mag_s`.
//! Each variance's own inverse would place it within `tau_mag_s`; on the simulated flights
//! that was worse (`docs/estimation.md`, "What limits the flights and the cars").
//!
//! What the rotation has not shown (the vertical part, for a drone that only yaws) comes from
//! the confirmed reference instead, and only while the gate refuses the field: then the heading
//! rests on the gyro, the reading's difference from the reference seen at the estimated
//! attitude is mostly the disturbance, and that difference is stepped into b as a running mean
//! since the readings came onto the sphere (a magnet that just came is learned in seconds). A
//! field the gate accepts teaches it nothing: its difference from the reference is the
//! estimate's own tilt and heading error (a car's long accelerations).
//!
//! A reading off the sphere by more than the gate tolerates (`mag_norm_rel`) moves the fit by
//! that much at most, and takes ten times its time from the rotation after which the corrected
//! field is used: a magnet that came or went, or garbage, moves every reading and is not
//! subtracted until the fit explains the readings again; vibration and spikes that leave the
//! sphere once in a while do not stop it.
//!
//! Whether b is real is a second question, answered by the raw field's strength: with a
//! magnet on the sensor it swings as the sensor turns, and b takes the swing out; a field fixed
//! in the room, or a centre the fit drew along the axis of a single-axis turn, leaves the raw
//! strength as steady as the corrected one. An offset that explains more than half of that
//! swing is *proven* (`UNEXPLAINED_INV`): it is used however small, and while the sensor turns
//! it outweighs a reference that the raw field matches.
//!
//! The fit runs at `FIT_RATE_HZ` (its turning time summed between steps), not per sample.

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, nan, V3};
use super::params::DecoupledParams;
use crate::ahrs::elapsed::ShortTimer;
use crate::math::Math;
use crate::real::Real;
use crate::vec3::{dot, sub};

/// The spread 1 − |ū|² below which the readings' directions have not varied enough to place
/// the centre (a cone of ≈ 6° half-angle): the fit then holds the centre and follows the
/// radius only.
const MIN_SPREAD_INV: u32 = 100;

/// The fit's rate. Magnetometers sample at 10–200 Hz, so a 1 kHz loop mostly sees the same
/// reading again, and the fit low-passes over `tau_mag_s` (9 s) and longer, which fifty
/// readings a second resolve as well as a thousand. A loop slower than this fits every reading.
const FIT_RATE_HZ: u32 = 50;

/// The share of the raw field's strength variation the offset must explain to prove itself:
/// more than 1 − 1/`UNEXPLAINED_INV` (half). An offset that explains more of it than it
/// leaves is the better account of the readings; the raw field is, where the readings turn
/// about one axis only (a sphere through their circle is not unique), or where the field
/// changes with the place rather than the orientation.
const UNEXPLAINED_INV: u32 = 2;

/// The least swing of the raw strength an offset must explain to prove itself, as a fraction
/// 1/`PROVEN_MIN_INV` of the field (RMS; 0.5 µT of Earth's 49 µT, a magnetometer's noise): a
/// field that turns with the world, and rounding, leave the strength as steady as that, and an
/// offset that swings it less turns the heading by less than its own estimate is worth.
const PROVEN_MIN_INV: u32 = 100;

/// How much more an off-sphere reading takes from the learned time than an on-sphere one adds:
/// the fit counts as explaining the readings while fewer than one in this many leave the
/// sphere (a magnet that came or went moves them all, and is unlearned within `tau_mag_s` /
/// this; vibration and spikes leave a few).
const OFF_SPHERE_WEIGHT: u32 = 10;

/// How far, in offsets, half a sample's rotation may move the field before a refused field is
/// no longer tried without the offset. The gyro's rate integrated over a sample period puts the
/// estimate up to half that rotation from the reading's instant; once that moves the field
/// several times more than the offset does, it is the timing, not the offset, that decides
/// which fields match, and the fields the offset lets through are the ones the timing bent
/// toward the reference. Chosen among 1, 2, 4 and 8 on BROAD's fast rotation (07) and
/// stationary magnet (29) kept at every 3rd and 5th sample (95 and 57 Hz), where 1 and 2 also
/// refused fields that corrected 29's heading and 8 let 07's bent ones through; checked at
/// every 2nd and 4th (`docs/estimation.md`).
const TIMING_OFFSETS: u32 = 4;

#[derive(Clone, Copy, Debug)]
pub(super) struct MagOffset<F: Real> {
    /// The estimate of b, sensor frame, in the magnetometer's unit.
    pub(super) offset: V3<F>,
    /// The running mean of the readings' directions from the centre (unit vectors).
    pub(super) mean_dir: V3<F>,
    /// The sphere's radius, or NaN before the first reading.
    pub(super) radius: F,
    /// Rotation with the readings on the sphere, less `OFF_SPHERE_WEIGHT` times the rotation
    /// with them off it, saturated at `tau_mag_s`, the heading's time constant (short enough
    /// for a timer without carry, see `ShortTimer`).
    pub(super) learned_s: ShortTimer<F>,
    /// Turning time since the last step of the fit, below 1/`FIT_RATE_HZ`.
    pub(super) pending_s: F,
    /// The raw readings' strength, low-passed like the radius (NaN before the second step).
    pub(super) raw_norm: F,
    /// The mean square of the raw strength's deviation from `raw_norm`, less
    /// `UNEXPLAINED_INV` times that of the readings' from the sphere, both clipped like the
    /// radius's step: positive once the offset explains the share of the variation
    /// `UNEXPLAINED_INV` asks for.
    pub(super) fitness: F,
}

impl<F: Real> MagOffset<F> {
    pub(super) fn new() -> Self {
        Self {
            offset: [F::ZERO; 3],
            mean_dir: [F::ZERO; 3],
            radius: nan(),
            learned_s: ShortTimer::zero(),
            pending_s: F::ZERO,
            raw_norm: nan(),
            fitness: F::ZERO,
        }
    }

    /// Counts `dt_s` of turning, and gives the turning time the next step of the fit spans
    /// once it reaches 1/`FIT_RATE_HZ`.
    #[inline]
    pub(super) fn due(&mut self, dt_s: F) -> Option<F> {
        let t = self.pending_s + dt_s;
        if t * F::from_u32(FIT_RATE_HZ) >= F::ONE {
            self.pending_s = F::ZERO;
            Some(t)
        } else {
            self.pending_s = t;
            None
        }
    }

    /// One step of the fit with a reading taken while the sensor turns (a reading that
    /// reaches here passed the sample gate: finite and within the magnetometer's range), over
    /// `dt_s` of turning. `predicted` is the confirmed reference in the sensor frame at the
    /// estimated attitude, given while the gate refuses the field. Not inlined: it runs on
    /// one sample in many, and inlined it cost the others registers.
    #[inline(never)]
    pub(super) fn learn<M: Math<F>>(
        &mut self,
        mag: V3<F>,
        predicted: Option<V3<F>>,
        dt_s: F,
        p: &DecoupledParams<F>,
    ) {
        let d = sub(mag, self.offset);
        let n2 = dot(d, d);
        if !(n2 > F::ZERO && n2.is_finite()) {
            return;
        }
        let inv = M::inv_sqrt(n2);
        let n = n2 * inv;
        let u = [d[0] * inv, d[1] * inv, d[2] * inv];
        if self.radius.is_nan() {
            self.radius = n;
            self.mean_dir = u;
            return;
        }
        let k = lowpass_gain(p.heading.tau_mag_s, dt_s);
        let limit = p.heading.mag_norm_rel * self.radius;
        let off_by = n - self.radius;
        let on_sphere = off_by.abs() <= limit;
        let residual = at_most(at_least(off_by, -limit), limit);
        let mean = lowpass(&mut self.mean_dir, u, k);
        let m2 = dot(mag, mag);
        if m2 > F::ZERO {
            let raw_n = m2 * M::inv_sqrt(m2);
            if self.raw_norm.is_nan() {
                self.raw_norm = raw_n;
            }
            self.raw_norm += k * (raw_n - self.raw_norm);
            let raw = at_most(at_least(raw_n - self.raw_norm, -limit), limit);
            let w = raw * raw - F::from_u32(UNEXPLAINED_INV) * residual * residual;
            self.fitness += k * (w - self.fitness);
        }
        // Bounded like the gate's fields: a radius no magnetometer could have measured.
        self.radius = at_most(self.radius + k * residual, F::TWO * p.gate.max_mag_ut);
        let spread = F::ONE - dot(mean, mean);
        // An offset beyond the range of a magnetometer axis could not have been measured.
        let max = p.gate.max_mag_ut;
        let mut step = |dir: V3<F>, g: F| {
            for (b, x) in self.offset.iter_mut().zip(dir) {
                *b = at_most(at_least(*b + g * x, -max), max);
            }
        };
        if spread * F::from_u32(MIN_SPREAD_INV) > F::ONE {
            let across = sub(u, mean);
            step(across, k * residual / (F::TWO * spread));
        }
        if let (Some(predicted), true) = (predicted, on_sphere) {
            // A direct measurement, so a running mean over the rotation since the readings
            // came onto the sphere, each axis clipped like the radius. Off the sphere
            // (garbage, a field changing) it teaches nothing.
            let count = self.learned_s.s() / dt_s + F::TWO;
            let e = sub(d, predicted).map(|x| at_most(at_least(x, -limit), limit));
            step(e, at_least(k, F::ONE / count));
        }
        if on_sphere {
            self.learned_s.add_up_to(dt_s, p.heading.tau_mag_s);
        } else {
            self.learned_s
                .sub_down_to_zero(F::from_u32(OFF_SPHERE_WEIGHT) * dt_s);
        }
    }

    /// Takes `step`, a change of the field seen on a sensor that did not turn, as the offset,
    /// learned (see `DecoupledFilter::seed_offset_from_step`), with the sphere's radius the
    /// reference's strength (`radius2` its square) and the raw strength (`raw2` its square)
    /// as the mean the fitness measures the swing from, so that the step itself is no swing.
    /// Not proven: only turning can show that the offset explains the raw strength.
    pub(super) fn seed<M: Math<F>>(
        &mut self,
        step: V3<F>,
        radius2: F,
        raw2: F,
        p: &DecoupledParams<F>,
    ) {
        let max = p.gate.max_mag_ut;
        self.offset = step.map(|b| at_most(at_least(b, -max), max));
        self.radius = radius2 * M::inv_sqrt(radius2);
        self.raw_norm = raw2 * M::inv_sqrt(raw2);
        self.fitness = F::ZERO;
        self.learned_s.set(p.heading.tau_mag_s);
    }

    /// The estimate of the sensor-fixed offset (sensor frame, the magnetometer's unit).
    #[cfg(test)]
    pub(super) fn offset(&self) -> V3<F> {
        self.offset
    }

    /// The reading without the estimated offset, once [`learned`](Self::learned) and the
    /// offset is either one the gate would notice (beyond `mag_norm_rel` of the field) or
    /// [proven](Self::proven). A smaller one the raw field explains as well is as much the
    /// room's unevenness seen while moving as a magnet (BROAD's fast translation: 1 µT, which
    /// used would cost 2° of heading); a proven one turns the heading by up to its size over
    /// the horizontal field (a drone's 4 µT: 10°) though the gate accepts the raw field.
    pub(super) fn corrected(&self, mag: V3<F>, p: &DecoupledParams<F>) -> Option<V3<F>> {
        self.usable(p).then(|| sub(mag, self.offset))
    }

    /// The reading without the estimated offset, once [`learned`](Self::learned), whatever
    /// the offset's size: what a refused field is tried as, a second time. Not while the
    /// sensor turns so fast that half of this sample's rotation (`turn2_rad2`, the square of
    /// its angle) moves the field by `TIMING_OFFSETS` offsets or more (see there).
    pub(super) fn learned_field(
        &self,
        mag: V3<F>,
        turn2_rad2: F,
        p: &DecoupledParams<F>,
    ) -> Option<V3<F>> {
        // (θ/2·r)² < (n·|b|)², squared through: θ²·r² < 4n²·|b|².
        let moved2 = turn2_rad2 * self.radius * self.radius;
        let n = F::from_u32(TIMING_OFFSETS);
        let limit2 = F::from_u32(4) * n * n * dot(self.offset, self.offset);
        (self.learned(p) && moved2 < limit2).then(|| sub(mag, self.offset))
    }

    /// Whether the fit explains the readings: `tau_mag_s` of rotation learned (see
    /// `learned_s`).
    pub(super) fn learned(&self, p: &DecoupledParams<F>) -> bool {
        self.learned_s.s() >= p.heading.tau_mag_s
    }

    /// Whether the offset explains how the raw field's strength varies (see
    /// `UNEXPLAINED_INV`) better than the raw field does, by more than noise
    /// (`PROVEN_MIN_INV`).
    pub(super) fn proven(&self) -> bool {
        // NaN before the first reading: not proven.
        let floor = self.radius / F::from_u32(PROVEN_MIN_INV);
        self.fitness > floor * floor
    }

    /// Whether [`corrected`](Self::corrected) gives a field.
    pub(super) fn usable(&self, p: &DecoupledParams<F>) -> bool {
        let limit = p.heading.mag_norm_rel * self.radius;
        let o = self.offset;
        self.learned(p) && (dot(o, o) > limit * limit || self.proven())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Libm;

    /// Earth's field (49 µT, dip 64°) seen by a sensor yawing at `rate` (rad/s) with a 5°
    /// wobble of its tilt, plus `b`, at time `t`.
    fn reading(t: f32, rate: f32, b: V3<f32>, earth_scale: f32) -> V3<f32> {
        let (h, v) = (21.5 * earth_scale, -44.0 * earth_scale);
        let (s, c) = (rate * t).sin_cos();
        let tilt = 0.087 * (0.3 * t).sin();
        // Yaw, then a roll by `tilt`: the field's components in the sensor frame.
        let (x, y, z) = (c * 0.0 + s * h, -s * 0.0 + c * h, v);
        let (st, ct) = tilt.sin_cos();
        [x + b[0], ct * y + st * z + b[1], -st * y + ct * z + b[2]]
    }

    fn run(b: V3<f32>, earth_scale: f32, seconds: f32) -> MagOffset<f32> {
        run_at(b, earth_scale, seconds, 0.01)
    }

    /// Samples at 1/`dt` Hz, each offered to the fit through `due` as the filter does.
    fn run_at(b: V3<f32>, earth_scale: f32, seconds: f32, dt: f32) -> MagOffset<f32> {
        run_yawing(b, 5f32.to_radians(), earth_scale, seconds, dt)
    }

    /// `run_at` with the yaw at `rate` (rad/s).
    fn run_yawing(
        b: V3<f32>,
        rate: f32,
        earth_scale: f32,
        seconds: f32,
        dt: f32,
    ) -> MagOffset<f32> {
        let p = DecoupledParams::<f32>::default();
        let mut o = MagOffset::<f32>::new();
        for i in 0..(seconds / dt) as u32 {
            let m = reading(i as f32 * dt, rate, b, earth_scale);
            if let Some(fit_dt) = o.due(dt) {
                o.learn::<Libm>(m, None, fit_dt, &p);
            }
        }
        o
    }

    #[test]
    fn the_fit_steps_at_its_own_rate_whatever_the_sample_rate() {
        let mut o = MagOffset::<f32>::new();
        // 1 kHz: one step in 1000 / FIT_RATE_HZ samples, spanning their time.
        let (mut count, mut spanned) = (0, 0.0f32);
        for _ in 0..1000 {
            if let Some(t) = o.due(0.001) {
                assert!((t - 1.0 / FIT_RATE_HZ as f32).abs() < 1e-4, "{t}");
                count += 1;
                spanned += t;
            }
        }
        assert_eq!(count, FIT_RATE_HZ);
        assert!((spanned - 1.0).abs() < 1e-3, "{spanned}");
        // Slower than the fit: every sample, with its own dt.
        let mut o = MagOffset::<f32>::new();
        assert_eq!(o.due(0.04), Some(0.04));
        // The same motion at 2 kHz and at 25 Hz ends at the same centre.
        let b = [9.0, -4.0, 2.0];
        let fast = run_at(b, 1.0, 180.0, 0.0005).offset();
        let slow = run_at(b, 1.0, 180.0, 0.04).offset();
        assert!((fast[0] - slow[0]).abs() < 0.2 && (fast[1] - slow[1]).abs() < 0.2);
        assert!((fast[0] - b[0]).abs() < 0.5 && (slow[1] - b[1]).abs() < 0.5);
    }

    #[test]
    fn an_offset_is_proven_only_where_it_explains_the_raw_strength() {
        // A magnet on a yawing sensor: the raw strength swings with the yaw, the corrected
        // one does not.
        let proven = run([9.0, -4.0, 2.0], 1.0, 120.0);
        assert!(proven.proven(), "{}", proven.fitness);
        // No magnet: whatever centre the fit holds, the raw strength is as steady as the
        // corrected one, and the raw field stays the better account.
        let none = run([0.0; 3], 1.0, 120.0);
        assert!(!none.proven(), "{}", none.fitness);
        // A wrong centre along the axis the sensor turns about (the readings' circle lies on
        // a sphere around it too) is not proven either.
        let p = DecoupledParams::<f32>::default();
        let mut wrong = MagOffset::<f32>::new();
        wrong.offset = [0.0, 0.0, 10.0];
        for i in 0..(120.0 / 0.02) as u32 {
            let m = reading(i as f32 * 0.02, 5f32.to_radians(), [0.0; 3], 1.0);
            wrong.learn::<Libm>(m, None, 0.02, &p);
        }
        assert!(!wrong.proven(), "{}", wrong.fitness);
    }

    #[test]
    fn a_yaw_places_the_offset_with_four_times_the_headings_time_constant() {
        // The step along u − ū moves the error along each direction the readings vary in by
        // k·(their variance there)/(2·spread). Those variances sum to the spread, and a yaw
        // splits it between the two horizontal axes: each converges at k/4 a second, a time
        // constant of 4·`tau_mag_s` (36 s), whatever the rate of the yaw.
        let p = DecoupledParams::<f32>::default();
        let b = [9.0, -4.0, 2.0];
        for rate_deg_s in [5.0f32, 20.0] {
            let horizontal_error_after = |seconds: f32| {
                let o = run_yawing(b, rate_deg_s.to_radians(), 1.0, seconds, 0.01);
                let (x, y) = (o.offset[0] - b[0], o.offset[1] - b[1]);
                (x * x + y * y).sqrt()
            };
            let at_30_s = horizontal_error_after(30.0);
            let tau_s = 70.0 / (at_30_s / horizontal_error_after(100.0)).ln();
            let per_tau_mag = tau_s / p.heading.tau_mag_s;
            assert!(
                (3.0..5.0).contains(&per_tau_mag),
                "{rate_deg_s} °/s: {tau_s} s ({at_30_s} µT at 30 s)"
            );
        }
    }

    #[test]
    fn a_small_proven_offset_is_used() {
        // 4 µT on a yawing sensor, below the 4.9 µT the gate would notice: it turns the
        // heading by up to 10°, and proven, it is taken out.
        let p = DecoupledParams::<f32>::default();
        let b = [-2.8, 2.9, 0.0];
        let fit = run(b, 1.0, 180.0);
        assert!(dot(b, b) < (p.heading.mag_norm_rel * fit.radius).powi(2));
        assert!(fit.proven(), "{}", fit.fitness);
        let m = [10.0, 20.0, -40.0];
        let c = fit.corrected(m, &p).expect("used");
        let o = fit.offset();
        assert_eq!(c, sub(m, o));
        assert!(
            (o[0] - b[0]).abs() < 0.5 && (o[1] - b[1]).abs() < 0.5,
            "{o:?}"
        );
    }

    #[test]
    fn a_refused_field_is_tried_without_the_offset_only_while_the_timing_moves_it_less() {
        // A 1 µT offset on Earth's 49 µT: half a sample's rotation may move the field by up
        // to 4 µT, θ = 2·4/49 rad, before the fields it lets through are the timing's.
        let p = DecoupledParams::<f32>::default();
        let b = [0.6, -0.8, 0.0];
        let fit = run(b, 1.0, 180.0);
        assert!(fit.learned(&p));
        let o = fit.offset();
        let limit_rad = 2.0 * TIMING_OFFSETS as f32 * dot(o, o).sqrt() / fit.radius;
        let m = [10.0, 20.0, -40.0];
        for (theta, tried) in [
            (0.0, true),
            (0.9 * limit_rad, true),
            (1.1 * limit_rad, false),
        ] {
            let field = fit.learned_field(m, theta * theta, &p);
            assert_eq!(
                field.is_some(),
                tried,
                "θ = {theta} rad, limit {limit_rad} rad"
            );
            if let Some(c) = field {
                assert_eq!(c, sub(m, o));
            }
        }
        // At 57 Hz: a sensor turning at 1 rad/s (1° a sample) is tried, one turning at 12 rad/s
        // (12° a sample, BROAD's fast rotation) is not.
        for (rate_rad_s, tried) in [(1.0f32, true), (12.0, false)] {
            let theta = rate_rad_s / 57.0;
            let field = fit.learned_field(m, theta * theta, &p);
            assert_eq!(
                field.is_some(),
                tried,
                "{rate_rad_s} rad/s, limit {limit_rad} rad"
            );
        }
    }

    #[test]
    fn spikes_leave_the_fit_in_use_and_a_magnet_that_came_stops_it() {
        let p = DecoupledParams::<f32>::default();
        let b = [9.0, -4.0, 2.0];
        let dt = 0.02;
        let mut fit = run_at(b, 1.0, 180.0, dt);
        assert!(fit.usable(&p));
        // One reading in twenty 20 µT off the sphere (vibration, a spike): still in use.
        let t0 = 180.0;
        for i in 0..3000 {
            let t = t0 + i as f32 * dt;
            let mut m = reading(t, 5f32.to_radians(), b, 1.0);
            if i % 20 == 0 {
                m[0] += 20.0;
            }
            fit.learn::<Libm>(m, None, dt, &p);
        }
        assert!(fit.usable(&p), "{:?}", fit.learned_s);
        // A second magnet arrives: every reading is off the sphere, and within a tenth of
        // tau_mag_s (with a margin) the corrected field is no longer used.
        let t1 = t0 + 3000.0 * dt;
        let steps = (p.heading.tau_mag_s / OFF_SPHERE_WEIGHT as f32 / dt) as u32 + 5;
        for i in 0..steps {
            let m = reading(
                t1 + i as f32 * dt,
                5f32.to_radians(),
                [30.0, -4.0, 2.0],
                1.0,
            );
            fit.learn::<Libm>(m, None, dt, &p);
        }
        assert!(!fit.usable(&p) && fit.learned_s.s() == 0.0);
    }

    #[test]
    fn a_refused_field_teaches_what_the_yaw_cannot_show_from_the_reference() {
        // A yaw about z shows nothing of b's z part; the reference at the attitude does.
        let p = DecoupledParams::<f32>::default();
        let b = [9.0, -4.0, 6.0];
        let dt = 0.02;
        let mut o = MagOffset::<f32>::new();
        for i in 0..(120.0 / dt) as u32 {
            let t = i as f32 * dt;
            let m = reading(t, 5f32.to_radians(), b, 1.0);
            let predicted = reading(t, 5f32.to_radians(), [0.0; 3], 1.0);
            o.learn::<Libm>(m, Some(predicted), dt, &p);
        }
        let got = o.offset();
        assert!(
            got.iter().zip(b).all(|(g, w)| (g - w).abs() < 0.5),
            "{got:?}"
        );
        // Without it the z part stays where the sphere fit cannot see it.
        let blind = run_at(b, 1.0, 120.0, dt).offset();
        assert!((blind[2] - b[2]).abs() > 2.0, "{blind:?}");
    }

    #[test]
    fn a_slow_yaw_finds_a_motor_field_without_any_attitude() {
        // A drone yawing at 5 °/s: 72 s a turn. The horizontal centre is what the heading needs.
        let b = [9.0, -4.0, 2.0];
        let o = run(b, 1.0, 180.0).offset();
        assert!(
            (o[0] - b[0]).abs() < 0.5 && (o[1] - b[1]).abs() < 0.5,
            "{o:?}"
        );
        let p = DecoupledParams::<f32>::default();
        let fit = run(b, 1.0, 180.0);
        let c = fit.corrected([0.0; 3], &p).expect("a 10 µT offset is used");
        assert!((c[0] + b[0]).abs() < 0.5, "{c:?}");
    }

    #[test]
    fn a_field_fixed_in_the_room_is_not_taken_for_a_magnet_on_the_sensor() {
        // A stronger field centred on zero (the room's, turning with the world): the radius
        // changes, the centre stays, and nothing is subtracted.
        let fit = run([0.0; 3], 1.3, 180.0);
        let o = fit.offset();
        assert!(dot(o, o) < 0.25, "{o:?}");
        assert!((fit.radius - 63.7).abs() < 1.0, "{}", fit.radius);
        let p = DecoupledParams::<f32>::default();
        assert_eq!(fit.corrected([1.0, 2.0, 3.0], &p), None);
    }

    #[test]
    fn bad_readings_move_the_fit_by_a_bounded_step() {
        let p = DecoupledParams::<f32>::default();
        let mut o = MagOffset::<f32>::new();
        // A zero reading has no direction: ignored, the fit not even started.
        o.learn::<Libm>([0.0; 3], None, 0.01, &p);
        assert!(o.radius.is_nan());
        let b = [9.0, -4.0, 2.0];
        let mut fit = run(b, 1.0, 180.0);
        let before = fit.offset();
        // One reading at the magnetometer's limit: the residual is clipped to mag_norm_rel
        // of the radius, so the centre moves by at most that times its gain.
        fit.learn::<Libm>([4000.0, -4000.0, 4000.0], None, 0.01, &p);
        let moved = sub(fit.offset(), before);
        assert!(dot(moved, moved).sqrt() < 0.1, "{moved:?}");
        // However many arrive, each axis stays within the range of a magnetometer.
        for _ in 0..100_000 {
            fit.learn::<Libm>([1e19, -1e19, 1e19], None, 0.01, &p);
        }
        let max = p.gate.max_mag_ut;
        assert!(fit.offset().iter().all(|x| x.abs() <= max && x.is_finite()));
        assert!(fit.radius.is_finite());
    }
}
