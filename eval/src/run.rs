//! Running one filter over one trial, the way BROAD's own evaluation does: start from the
//! accelerometer and magnetometer of the first sample, then update with every sample (the
//! first one included) at the trial's fixed rate, and keep the estimate after each update.
//! [`skip_start`] makes a cold start: the same run from a sample in the middle of the trial;
//! [`keep_every`] the same motion at a lower rate.
//! [`run_framed`] reads a file of another frame convention or a mounted sensor: the filter is
//! built [`framed`](AttitudeFilter::framed), so the crate does the relabelling and the rotation.

use std::time::Instant;

use attitude::ahrs::AttitudeFilter;
use attitude::frames::{BoardRotation, Convention, EnuRfu, Mounting, NedFrd, NwuFlu};
use attitude::{Math, Real};

use crate::filters::{build, FilterSpec, Named};
use crate::frame::Frame;
use crate::metric::{rmse, Rmse};
use crate::tally::Tally;
use crate::trial::Trial;

/// What one run produced.
pub struct Run {
    /// One estimate per sample, scalar first: the body relative to the navigation frame of
    /// the run's [`Frame`] (for [`run`], the sensor relative to ENU).
    pub quaternions: Vec<[f64; 4]>,
    /// The filter's gyro bias estimate after each sample (rad/s, in the body axes of the
    /// run's [`Frame`]).
    pub gyro_bias_rad_s: Vec<[f64; 3]>,
    /// BROAD's RMSE over the movement samples with a reference.
    pub rmse: Rmse,
    /// Host wall time per `update` call, nanoseconds.
    pub ns_per_update: f64,
    /// What the filter did with the samples.
    pub tally: Tally,
}

fn v3<F: Real>(v: [f64; 3]) -> [F; 3] {
    v.map(F::from_f64)
}

/// Runs `spec` over `trial` (a BROAD file as BROAD writes it: ENU/RFU, sensor = body) in
/// precision `F` with the math backend `M`.
pub fn run<F: Real, M: Math<F> + 'static>(spec: &FilterSpec, trial: &Trial) -> Result<Run, String> {
    run_framed::<F, M>(spec, Frame::EnuRfu, BoardRotation::None, trial)
}

/// Runs `spec` over `trial`, whose sensor columns are in the body axes of `frame` with the
/// sensor mounted `mounting` (v_body = R·v_sensor), and whose references are the body
/// relative to the navigation frame of `frame`; the estimates are in that frame too.
pub fn run_framed<F: Real, M: Math<F> + 'static>(
    spec: &FilterSpec,
    frame: Frame,
    mounting: BoardRotation,
    trial: &Trial,
) -> Result<Run, String> {
    match frame {
        Frame::EnuRfu => run_in::<F, M, EnuRfu>(spec, mounting, trial),
        Frame::NedFrd => run_in::<F, M, NedFrd>(spec, mounting, trial),
        Frame::NwuFlu => run_in::<F, M, NwuFlu>(spec, mounting, trial),
    }
}

fn run_in<F: Real, M: Math<F> + 'static, C: Convention>(
    spec: &FilterSpec,
    mounting: BoardRotation,
    trial: &Trial,
) -> Result<Run, String> {
    let mut filter = Named(build::<F, M>(spec)?).framed::<C>(Mounting::named(mounting));
    let first = trial
        .samples
        .first()
        .ok_or_else(|| format!("{}: no samples", trial.name))?;
    filter
        .initialize(v3(first.acc_m_s2), Some(v3(first.mag_ut)))
        .map_err(|e| format!("{}: cannot start from the first sample: {e}", trial.name))?;
    let dt = F::from_f64(1.0 / trial.rate_hz);
    let mut out = Vec::with_capacity(trial.samples.len());
    let mut bias = Vec::with_capacity(trial.samples.len());
    let mut tally = Tally::default();
    let start = Instant::now();
    for s in &trial.samples {
        let o = filter.update(v3(s.gyro_rad_s), v3(s.acc_m_s2), Some(v3(s.mag_ut)), dt);
        tally.add(&o, !s.is_finite());
        let q = filter.attitude().quaternion();
        out.push([q.q0.to_f64(), q.q1.to_f64(), q.q2.to_f64(), q.q3.to_f64()]);
        bias.push(filter.gyro_bias_body_rad_s().map(|b| b.to_f64()));
    }
    let elapsed = start.elapsed().as_secs_f64();
    let scored = trial
        .samples
        .iter()
        .zip(&out)
        .filter(|(s, _)| s.movement)
        .filter_map(|(s, q)| s.opt.map(|r| (*q, r)));
    let rmse = rmse(scored).ok_or_else(|| {
        format!(
            "{}: no movement sample with a reference (or an invalid estimate): nothing to score",
            trial.name
        )
    })?;
    Ok(Run {
        ns_per_update: elapsed * 1e9 / out.len() as f64,
        quaternions: out,
        gyro_bias_rad_s: bias,
        rmse,
        tally,
    })
}

/// The trial without its first `fraction` (in [0, 1)) of rows, so that a run starts from the
/// sample there: moving, tilted, perhaps inside a disturbance. At least one sample is kept.
pub fn skip_start(mut trial: Trial, fraction: f64) -> Trial {
    let n = trial.samples.len();
    let skip = ((n as f64 * fraction.clamp(0.0, 1.0)).floor() as usize).min(n.saturating_sub(1));
    trial.samples.drain(..skip);
    trial
}

/// The trial at 1/`n` of its rate: every `n`th row from the first (`n` = 0 acts as 1), each
/// reading an instant, as `tools/decimate_trial.py --every n` writes it.
pub fn keep_every(mut trial: Trial, n: usize) -> Trial {
    let n = n.max(1);
    trial.rate_hz /= n as f64;
    trial.samples = trial.samples.into_iter().step_by(n).collect();
    trial
}
