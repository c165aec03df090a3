//! Gyro bias in motion on the axes the accelerometer sees: the inclination correction's lag as
//! a measurement of the bias, with the model that relates the two.
//!
//! A bias error ε (sensor frame) turns the gyro frame by R(t)·ε per second, R(t) the rotation
//! from the sensor to that frame, so gravity seen in the gyro frame drifts. The two equal
//! low-pass stages (τ/2 each, τ = `tau_acc_s`) that `feed_accelerometer` runs there fall behind
//! a drift: their difference, stage 1 − stage 2, is exactly (τ/2)·L(R·ε) in the horizontal plane
//! (L the same two-stage low-pass; see [`MotionBias`]). Gravity is constant in the gyro frame and
//! the linear acceleration is the derivative of a bounded velocity, so that difference holds
//! almost nothing but the drift. It is linear in ε with the known regressor H = P·L(R), P the
//! horizontal projection: the bias is learned by the least-squares step
//! ε̂ ← ε̂ − k·(1 + λ)·(A + λ·T_b·I)⁻¹·Hᵀ·y, A the HᵀH the fit remembers (in seconds of
//! each axis seen), with H the rotation low-passed by the same filter, which keeps the lag of
//! the measurement from turning the learned vector (the instantaneous accelerometer error has
//! no lag but carries every linear acceleration and every gyro/accelerometer timing offset of
//! a fast rotation, which a gradient integrates into a bias).
//!
//! The fit is a least-squares fit with forgetting: A sums HᵀH over a memory of
//! T_b·τ/`tau_acc_s` (τ the time constant the inclination uses now, `AccTrust`), and the step
//! is as long as A is short. A fit that starts (or an axis newly shown) has seen an axis for
//! T_b only, the fastest loop without overshoot, and learns at that rate; as it goes on
//! seeing the axis its step shrinks toward 1/memory. The memory is as long as the
//! accelerometer is distrusted: a τ lengthened m-fold means accelerations m times the
//! accepted lag (`trust`), a measurement whose noise the fit must average m times longer,
//! while a sensor without linear acceleration (a steady turn) keeps τ and the memory of T_b.
//! A rest measures every axis directly (`rest`), so the fit leaves one as though it had
//! remembered each axis for the longest memory the motion allows,
//! T_b·`tau_acc_max_s`/`tau_acc_s`: the bias a rest gave is then moved by the motion after it
//! as little as the most disturbed accelerometer would move it. A lag larger than any bias
//! within range explains (the clip below: a fault, a start, an acceleration that just ended)
//! breaks the fit's premise, and the fit forgets what it remembered: it starts again from the
//! memory of T_b.
//!
//! What a sensor that never turns cannot show, the bias along the vertical, is learned by the
//! heading loop (`learn_vertical_bias`); a sensor that turns shows every axis horizontal in
//! turn, and H, low-passed over the turn, tells how much of each axis was seen.

use super::kernels::{at_least, at_most, lowpass, lowpass_gain, nan, V3};
use super::params::DecoupledParams;
use super::rest::RestBias;
use super::DecoupledFilter;
use crate::math::Math;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::vec3::{dot, sub};

/// The bias is learned once per 1/`BLOCK_PER_S` s (40 ms), whatever the sample rate: the
/// measurement and H move with the time constant `tau_acc_s`, so 25 updates a second sample them
/// finely (H's low-pass sees rotation up to 12.5 Hz, 79 rad/s, beyond a ±2000 °/s gyro's range,
/// without aliasing), and a 1 kHz update pays the step once in 40 samples.
const BLOCK_PER_S: u32 = 25;

/// The bias time constant as a multiple of `tau_acc_s`. The loop ε̇ = −L(ε)/T_b (L the two
/// τ/2 stages) has the characteristic polynomial x³ + 4x² + 4x + 4τ/T_b (x = s·τ), which is
/// critically damped at T_b = 27τ/8 (a double root at x = −2/3, a time constant of 1.5·τ): any
/// faster overshoots. Twice that (slower, so that a transient tilt of the measured gravity
/// moves the bias half as far) was no better on the simulator's tuning seeds (8.72° against
/// 8.63° mean total) nor on BROAD, so the fastest loop without overshoot it is.
const T_BIAS_PER_TAU_ACC: f64 = 3.375;

/// State of the motion bias estimate (see the module documentation).
///
/// `rows_lp1`, `rows_lp2`: the first two rows of the sensor-to-inclination-corrected-frame
/// rotation (its horizontal part, P·R), low-passed by the two stages the accelerometer uses,
/// so that stage 1 − stage 2 of the accelerometer equals (τ/2)·`rows_lp2`·ε for a bias error ε
/// that changes slowly against τ, and the sub-sampled low-pass of R matches the per-sample one
/// of the accelerometer to within a block.
#[derive(Clone, Copy, Debug)]
pub(super) struct MotionBias<F: Real> {
    /// Time since the bias was last learned.
    block_s: F,
    /// The accelerometer in the gyro frame integrated over the block (m/s): its mean is what
    /// the block's linear acceleration is judged from (see [`MotionBias::learn`]).
    acc_sum_gyr_m_s: V3<F>,
    rows_lp1: [V3<F>; 2],
    rows_lp2: [V3<F>; 2],
    /// HᵀH summed over the fit's memory, in seconds (a, b, c, d, e, f of the symmetric
    /// [[a, b, c], [b, d, e], [c, e, f]]): how long the accelerometer has shown each sensor axis
    /// lately. Its inverse scales the step, so that an axis seen a third of the time (turning)
    /// converges as fast as one seen all the time (still), and one seen for long steps less than
    /// one just shown, as a least-squares or Kalman gain would. A NaN `a` marks rows and matrix
    /// not seeded yet (see [`seeded`](Self::seeded)): a sum of squares low-passed from finite
    /// rows is never NaN, and the mark is read once a block, where a flag of the filter would
    /// cost a byte and its padding.
    info: [F; 6],
}

impl<F: Real> MotionBias<F> {
    pub(super) fn new() -> Self {
        Self {
            block_s: F::ZERO,
            acc_sum_gyr_m_s: [F::ZERO; 3],
            rows_lp1: [[F::ZERO; 3]; 2],
            rows_lp2: [[F::ZERO; 3]; 2],
            info: [nan(), F::ZERO, F::ZERO, F::ZERO, F::ZERO, F::ZERO],
        }
    }

    /// Adds one accelerometer sample (gyro frame) over `dt_s` to the block's integral.
    #[inline]
    pub(super) fn accumulate(&mut self, acc_gyr_m_s2: V3<F>, dt_s: F) {
        for (sum, a) in self.acc_sum_gyr_m_s.iter_mut().zip(acc_gyr_m_s2) {
            *sum += a * dt_s;
        }
    }

    /// Whether the sample of `dt_s` about to be counted ends a block.
    #[inline]
    pub(super) fn block_due(&self, dt_s: F) -> bool {
        self.block_ending(dt_s).is_some()
    }

    /// The length (s) of the block that the sample of `dt_s` about to be counted ends, `None`
    /// while the block goes on.
    #[inline]
    pub(super) fn block_ending(&self, dt_s: F) -> Option<F> {
        let s = self.block_s + dt_s;
        (s * F::from_u32(BLOCK_PER_S) >= F::ONE).then_some(s)
    }

    /// The gyro frame was re-anchored by `q_inc` (`fold_inclination`): the block's integral
    /// turns with it.
    pub(super) fn turn(&mut self, q_inc: &Quaternion<F>) {
        self.acc_sum_gyr_m_s = q_inc.rotate_body_to_nav(self.acc_sum_gyr_m_s);
    }

    /// vᵀ·A·v, A the remembered HᵀH: how long (s) the fit has lately seen the sensor
    /// direction `v` (unit) horizontal, or a rest has measured it; 0 before the fit is seeded.
    pub(super) fn seen_s(&self, v: V3<F>) -> F {
        let [a, b, c, d, e, f] = self.info;
        let seen = v[0] * (a * v[0] + F::TWO * (b * v[1] + c * v[2]))
            + v[1] * (d * v[1] + F::TWO * e * v[2])
            + f * v[2] * v[2];
        // (NaN while not seeded, which fails the comparison.)
        if seen > F::ZERO {
            seen
        } else {
            F::ZERO
        }
    }

    /// Whether the rows hold a low-pass (else the next block seeds them).
    pub(super) fn seeded(&self) -> bool {
        !self.info[0].is_nan()
    }

    /// The rows restart from the next block (the rotation's past is no longer comparable
    /// with its present).
    pub(super) fn unseed(&mut self) {
        self.info[0] = nan();
    }

    /// The state as plain numbers (for `DecoupledState`): the block time, the two stages of both
    /// regressor rows, the remembered HᵀH (its mark of not seeded as 0), 1 when the rows are
    /// seeded, and the block's accelerometer integral.
    pub(super) fn parts(&self) -> [F; 23] {
        let seeded = self.seeded();
        let mut p = [F::ZERO; 23];
        p[0] = self.block_s;
        let rows = self.rows_lp1.iter().chain(&self.rows_lp2).flatten();
        for (d, &x) in p[1..13].iter_mut().zip(rows) {
            *d = x;
        }
        p[13..19].copy_from_slice(&self.info);
        if !seeded {
            p[13] = F::ZERO;
        }
        p[19] = if seeded { F::ONE } else { F::ZERO };
        p[20..23].copy_from_slice(&self.acc_sum_gyr_m_s);
        p
    }

    /// The inverse of [`parts`](Self::parts) (the caller has checked the values).
    pub(super) fn from_parts(p: &[F; 23]) -> Self {
        let row = |i: usize| [p[i], p[i + 1], p[i + 2]];
        let mut info = [F::ZERO; 6];
        info.copy_from_slice(&p[13..19]);
        let mut state = Self {
            block_s: p[0],
            acc_sum_gyr_m_s: row(20),
            rows_lp1: [row(1), row(4)],
            rows_lp2: [row(7), row(10)],
            info,
        };
        if p[19] != F::ONE {
            state.unseed();
        }
        state
    }
}

/// λ = 1/`INFO_FLOOR_INV`: λ·T_b is added to the diagonal of the remembered HᵀH before it is
/// inverted, so an axis the accelerometer never shows (the vertical of a sensor that does not
/// turn) gets a bounded gain, (1 + λ)/λ = 2× that of one seen for T_b, rather than an infinite
/// one. λ = ¼ (5×) let a car's accelerations move the vertical bias further and was worse on
/// the tuning seeds (9.01° against 8.63°); an axis seen a third of the time still converges
/// 1.5× faster than without the scaling.
const INFO_FLOOR_INV: u32 = 1;

/// HᵀH of the rows of H, as (a, b, c, d, e, f) of the symmetric [[a, b, c], [b, d, e], [c, e, f]].
fn normal_matrix<F: Real>(rows: &[V3<F>; 2]) -> [F; 6] {
    let [r, s] = rows;
    [
        r[0] * r[0] + s[0] * s[0],
        r[0] * r[1] + s[0] * s[1],
        r[0] * r[2] + s[0] * s[2],
        r[1] * r[1] + s[1] * s[1],
        r[1] * r[2] + s[1] * s[2],
        r[2] * r[2] + s[2] * s[2],
    ]
}

/// The remembered HᵀH of a fit that has seen nothing but `rows`, for T_b = `t_bias_s`: the
/// shortest memory, whose step is the loop's own.
fn short_memory<F: Real>(rows: &[V3<F>; 2], t_bias_s: F) -> [F; 6] {
    normal_matrix(rows).map(|n| n * t_bias_s)
}

/// The fit's memory (s) while the inclination uses the time constant `tau_s`: T_b·`tau_s`/
/// `tau_min_s`, T_b = `t_bias_s` (see the module documentation).
fn memory_s<F: Real>(t_bias_s: F, tau_s: F, tau_min_s: F) -> F {
    t_bias_s * tau_s / tau_min_s
}

/// The first two rows of the rotation matrix of `q` (body to navigation frame).
fn horizontal_rows<F: Real>(q: &Quaternion<F>) -> [V3<F>; 2] {
    let (w, x, y, z) = (q.q0, q.q1, q.q2, q.q3);
    let two = F::TWO;
    [
        [
            w * w + x * x - y * y - z * z,
            two * (x * y - w * z),
            two * (x * z + w * y),
        ],
        [
            two * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            two * (y * z - w * x),
        ],
    ]
}

impl<F: Real, M: Math<F>> DecoupledFilter<F, M> {
    /// One sample's part of the motion bias estimate; `q_6d` is `q_inc ⊗ q_gyr` after this
    /// sample's accelerometer update (and after the magnetometer's, whose heading loop learns
    /// its bias once a block too, over the block that `block_ending` gives it).
    #[inline]
    pub(super) fn learn_tilt_bias(
        &mut self,
        acc_m_s2: Option<V3<F>>,
        q_6d: &Quaternion<F>,
        dt_s: F,
    ) {
        let mb = &mut self.motion_bias;
        mb.block_s += dt_s;
        if mb.block_s * F::from_u32(BLOCK_PER_S) < F::ONE {
            return;
        }
        let dt_block_s = mb.block_s;
        mb.block_s = F::ZERO;
        let r = F::ONE / dt_block_s;
        let sum = core::mem::replace(&mut mb.acc_sum_gyr_m_s, [F::ZERO; 3]);
        let input = Block {
            dt_block_s,
            acc_given: acc_m_s2.is_some(),
            acc_mean_gyr_m_s2: [sum[0] * r, sum[1] * r, sum[2] * r],
            q_6d: *q_6d,
            acc_starting: self.phase.flags.acc_starting,
            lag_gyr_m_s2: sub(self.acc_lp1_m_s2, self.acc_lp2_m_s2),
            q_inc: self.q_inc_quaternion(),
            tau_acc_s: self.acc_trust.tau_acc_s(),
        };
        // The switch is read once a block, not once a sample.
        if self.params.bias.in_motion {
            self.motion_bias.learn(&mut self.rest, &self.params, input);
        }
        self.acc_trust
            .update(self.phase.flags.acc_starting, dt_block_s, &self.params);
    }
}

/// What one block needs from the filter, by value: the step is generic over the scalar only,
/// so every math backend shares one copy of it.
struct Block<F: Real> {
    dt_block_s: F,
    /// Whether the block's last sample had an accelerometer reading.
    acc_given: bool,
    /// The accelerometer's mean over the block, gyro frame (samples without a reading count
    /// as zero).
    acc_mean_gyr_m_s2: V3<F>,
    q_6d: Quaternion<F>,
    acc_starting: bool,
    /// Stage 1 − stage 2 of the accelerometer low-pass, gyro frame.
    lag_gyr_m_s2: V3<F>,
    q_inc: Quaternion<F>,
    /// The accelerometer low-pass's time constant in use (`AccTrust`).
    tau_acc_s: F,
}

impl<F: Real> MotionBias<F> {
    /// The step of one block. Out of line: one copy per scalar type (the soft-float
    /// Cortex-M0 has little flash), called once in 40 ms.
    #[inline(never)]
    fn learn(&mut self, rest: &mut RestBias<F>, params: &DecoupledParams<F>, input: Block<F>) {
        let Block {
            dt_block_s,
            acc_given,
            acc_mean_gyr_m_s2,
            q_6d,
            acc_starting,
            lag_gyr_m_s2,
            q_inc,
            tau_acc_s,
        } = input;
        let mb = self;
        let rows = horizontal_rows(&q_6d);
        let t_bias_s = tau_acc_s * F::from_f64(T_BIAS_PER_TAU_ACC);
        if acc_starting || !mb.seeded() {
            // While the accelerometer is a running mean its two stages are equal and the
            // inclination may be far off: nothing to learn yet, and H starts from here.
            mb.rows_lp1 = rows;
            mb.rows_lp2 = rows;
            mb.info = short_memory(&rows, t_bias_s);
            if acc_starting {
                mb.unseed();
            }
            return;
        }
        let k_lp = lowpass_gain(tau_acc_s * F::HALF, dt_block_s);
        for (lp1, (lp2, row)) in mb.rows_lp1.iter_mut().zip(mb.rows_lp2.iter_mut().zip(rows)) {
            lowpass(lp1, row, k_lp);
            lowpass(lp2, *lp1, k_lp);
        }
        let tau_min_s = params.inclination.tau_acc_s;
        if params.bias.at_rest && rest.at_rest(params) {
            // A rest measures every axis directly: the fit leaves it as though it had
            // remembered each axis for the longest memory the motion allows.
            let tau_max_s = at_least(params.inclination.tau_acc_max_s, tau_min_s);
            let t = memory_s(t_bias_s, tau_max_s, tau_min_s);
            mb.info = [t, F::ZERO, F::ZERO, t, F::ZERO, t];
        }
        // Stage 1 − stage 2 in the inclination-corrected frame, where gravity is +z, over g:
        // the lag angle, whose cross product with up is the horizontal rotation vector
        // (τ/2)·P·L(R·ε).
        let g = params.gate.gravity;
        // What a bias can make the accelerometer differ from the estimated gravity by: the
        // second stage's lag τ·|ε|, below τ·bias_max (as a fraction of g). A larger difference
        // is a linear acceleration, which also tilts the low-pass: no measurement of the bias
        // then (a vehicle's sustained acceleration would otherwise be learned as one). Judged
        // on the block's mean, not on one sample: vibration (a multicopter's rotors at
        // 100–170 Hz, a few m/s²) is no linear acceleration and tilts nothing, but a single
        // sample carries all of it, and it kept four blocks in five of a simulated flight's
        // first 30 s out, where the bias is furthest off. The mean over 40 ms takes it down by
        // 1/(π·f·40 ms), to under a tenth; a block with samples missing has a short mean and
        // is judged as the acceleration that would leave it.
        let limit = tau_acc_s * params.bias.bias_max_rad_s * g;
        if !acc_given {
            return;
        }
        let mean_nav = q_inc.rotate_body_to_nav(acc_mean_gyr_m_s2);
        let dev = [mean_nav[0], mean_nav[1], mean_nav[2] - g];
        // (A NaN cannot pass on: `learn_in_motion` refuses a non-finite step.)
        if dot(dev, dev) > limit * limit {
            return;
        }
        let lag_nav = q_inc.rotate_body_to_nav(lag_gyr_m_s2);
        // The lag of stage 2 behind stage 1 is half of that at most; a larger one is the
        // transient of an acceleration that just ended, and counts only up to that.
        let limit = limit * F::HALF;
        let clip = |v: F| at_most(at_least(v, -limit), limit);
        let y = [clip(lag_nav[1]), clip(-lag_nav[0])];
        if y != [lag_nav[1], -lag_nav[0]] {
            // A lag that no bias within range explains (a fault, a start, an acceleration
            // that just ended) breaks the fit's premise, and what it remembers from before may
            // hold the transient: it trusts only what it sees from here. Kept, the memory made
            // the recovery from a stuck gyro twice as long (`docs/estimation.md`).
            mb.info = short_memory(&mb.rows_lp2, t_bias_s);
        }
        let [r0, r1] = mb.rows_lp2;
        let hty = [
            r0[0] * y[0] + r1[0] * y[1],
            r0[1] * y[0] + r1[1] * y[1],
            r0[2] * y[0] + r1[2] * y[1],
        ];
        // The information of the last `memory` seconds, forgotten with that time constant.
        let memory_now_s = memory_s(t_bias_s, tau_acc_s, tau_min_s);
        let k_info = lowpass_gain(memory_now_s, dt_block_s);
        let hth = normal_matrix(&mb.rows_lp2);
        for (a, n) in mb.info.iter_mut().zip(hth) {
            *a += k_info * (n * memory_now_s - *a);
        }
        // (1 + λ)·(A + λ·T_b·I)⁻¹·Hᵀ·y: a fit that has seen an axis for only T_b (a start, or
        // an axis newly shown) steps with the loop's own time constant T_b, one that has seen it
        // for its whole memory with that memory; λ·T_b bounds the gain of an axis seen rarely
        // to (1 + λ)/λ that of T_b, so that noise on it is not amplified without limit.
        let lambda = F::ONE / F::from_u32(INFO_FLOOR_INV);
        let floor_s = lambda * t_bias_s;
        let [a, b, c, d, e, f] = mb.info;
        let (a, d, f) = (a + floor_s, d + floor_s, f + floor_s);
        let adj = [
            d * f - e * e,
            c * e - b * f,
            b * e - c * d,
            a * f - c * c,
            b * c - a * e,
            a * d - b * b,
        ];
        // det ≥ (λ·T_b)³ > 0: A is a sum of outer products (positive semi-definite).
        let det = a * adj[0] + b * adj[1] + c * adj[2];
        // k·(A + λ·T_b·I)⁻¹·Hᵀ·y with y = (τ/2)·H·ε: the step that makes ε decay with the
        // memory's time constant, with the 1/g of the lag angle and the 2/τ of the
        // measurement's scale folded in.
        let k = dt_block_s * F::TWO * (F::ONE + lambda) / (tau_acc_s * g * det);
        let step = [
            k * (adj[0] * hty[0] + adj[1] * hty[1] + adj[2] * hty[2]),
            k * (adj[1] * hty[0] + adj[3] * hty[1] + adj[4] * hty[2]),
            k * (adj[2] * hty[0] + adj[4] * hty[1] + adj[5] * hty[2]),
        ];
        rest.learn_in_motion(step, params);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seen_is_the_fits_memory_along_a_direction() {
        let mut mb = MotionBias::<f64>::new();
        // Not seeded: nothing seen.
        assert_eq!(mb.seen_s([0.0, 0.0, 1.0]), 0.0);
        // A rest measures every axis: 40 s along any direction.
        mb.info = [40.0, 0.0, 0.0, 40.0, 0.0, 40.0];
        for v in [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.6, 0.0, 0.8]] {
            assert!((mb.seen_s(v) - 40.0).abs() < 1e-12, "{v:?}");
        }
        // A level sensor shows its x and y axes, never its vertical: 10 s of x, none of z,
        // half of that along the diagonal between them.
        mb.info = short_memory(&horizontal_rows(&Quaternion::new(1.0, 0.0, 0.0, 0.0)), 10.0);
        let h = core::f64::consts::FRAC_1_SQRT_2;
        assert!((mb.seen_s([1.0, 0.0, 0.0]) - 10.0).abs() < 1e-12);
        assert_eq!(mb.seen_s([0.0, 0.0, 1.0]), 0.0);
        assert!((mb.seen_s([h, 0.0, h]) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn the_rows_are_those_of_the_rotation() {
        let q = Quaternion::new(0.8f64, 0.1, -0.5, 0.3);
        let n = (0.64f64 + 0.01 + 0.25 + 0.09).sqrt();
        let q = Quaternion::new(q.q0 / n, q.q1 / n, q.q2 / n, q.q3 / n);
        let rows = horizontal_rows(&q);
        for (j, e) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            .into_iter()
            .enumerate()
        {
            let nav = q.rotate_body_to_nav(e);
            assert!((rows[0][j] - nav[0]).abs() < 1e-12, "row 0 col {j}");
            assert!((rows[1][j] - nav[1]).abs() < 1e-12, "row 1 col {j}");
        }
    }
}
