//! The dense attitude sweep shared by `examples/accuracy` and `tests/backend_fast.rs`, and the
//! error measures of one extraction against the `f64` evaluation of the same `f32` input.

use attitude::euler::{HeadingDeg, PitchDeg, RollDeg, YawDeg};
use attitude::{Libm, Math, Quaternion, TextbookEuler, ZyxEuler};

/// Pitch values in degrees: every 0.25° in [−90°, 90°], plus 90° − d for
/// d = 1e-1 … 1e-6 degrees on both sides (the approach to gimbal lock).
pub fn pitch_grid_deg() -> Vec<f64> {
    let mut p: Vec<f64> = (-360..=360).map(|i| f64::from(i) * 0.25).collect();
    for k in 1..=6 {
        let d = 10f64.powi(-k);
        p.extend([90.0 - d, -90.0 + d]);
    }
    p
}

/// First and third angles in degrees: every `step_deg` from −180°, shifted by 1.3° so the grid
/// is not only made of round angles, plus ±180° and 0 themselves.
pub fn outer_grid_deg(step_deg: f64) -> Vec<f64> {
    let mut v = vec![-180.0, 0.0, 180.0];
    let mut a = -180.0 + 1.3;
    while a < 180.0 {
        v.push(a);
        a += step_deg;
    }
    v
}

/// Unit quaternions (as f32) on the Z-Y-X grid and on the textbook grid, so that both pitch
/// definitions reach ±90°. ANO's roll and pitch are the Z-Y-X ones.
pub fn sweep_quaternions(step_deg: f64) -> Vec<Quaternion<f32>> {
    let pitches = pitch_grid_deg();
    let outer = outer_grid_deg(step_deg);
    let mut out = Vec::with_capacity(2 * pitches.len() * outer.len() * outer.len());
    for &p in &pitches {
        for &a in &outer {
            for &b in &outer {
                let zyx = ZyxEuler::<f64>::from_degrees(RollDeg(b), PitchDeg(p), YawDeg(a))
                    .to_quaternion();
                let tb = TextbookEuler::<f64>::from_degrees(HeadingDeg(a), PitchDeg(p), RollDeg(b))
                    .to_quaternion();
                for q in [zyx, tb] {
                    out.push(Quaternion::new(
                        q.q0 as f32,
                        q.q1 as f32,
                        q.q2 as f32,
                        q.q3 as f32,
                    ));
                }
            }
        }
    }
    out
}

/// |a − b| modulo 2π.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(core::f64::consts::TAU);
    d.min(core::f64::consts::TAU - d)
}

/// The three Euler orders of the crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// heading, pitch, roll (ENU/RFU)
    Textbook,
    /// roll, pitch, yaw (Rz·Ry·Rx)
    Zyx,
    /// ANO's formulas
    Ano,
}

/// (pitch, first, third) of one order, as f64, in radians: first = heading/yaw, third = roll.
pub fn angles<F: attitude::Real, M: Math<F>>(q: &Quaternion<F>, order: Order) -> [f64; 3] {
    match order {
        Order::Textbook => {
            let e = q.with_math::<M>().to_textbook_euler();
            [
                e.pitch_rad.to_f64(),
                e.heading_rad.to_f64(),
                e.roll_rad.to_f64(),
            ]
        }
        Order::Zyx => {
            let e = q.with_math::<M>().to_zyx_euler();
            [
                e.pitch_rad.to_f64(),
                e.yaw_rad.to_f64(),
                e.roll_rad.to_f64(),
            ]
        }
        Order::Ano => {
            let e = q.with_math::<M>().to_ano_euler();
            [
                e.pitch_rad.to_f64(),
                e.yaw_rad.to_f64(),
                e.roll_rad.to_f64(),
            ]
        }
    }
}

/// The rotation the angles of `order` describe, built in f64 (None for ANO: not a sequence).
pub fn rebuild(a: [f64; 3], order: Order) -> Option<Quaternion<f64>> {
    let [pitch, first, third] = a;
    match order {
        Order::Textbook => Some(
            TextbookEuler {
                heading_rad: first,
                pitch_rad: pitch,
                roll_rad: third,
            }
            .to_quaternion()
            .into_inner(),
        ),
        Order::Zyx => Some(
            ZyxEuler {
                roll_rad: third,
                pitch_rad: pitch,
                yaw_rad: first,
            }
            .to_quaternion()
            .into_inner(),
        ),
        Order::Ano => None,
    }
}

/// Worst errors (radians) of one order × backend over a set of quaternions. For ANO the
/// first/third-angle columns are conditioned on [`ano_singularity_deg`] instead of pitch.
#[derive(Clone, Copy, Debug, Default)]
pub struct Worst {
    /// pitch, everywhere
    pub pitch: f64,
    /// first and third angles where |pitch| ≤ 85°
    pub outer_85: f64,
    /// first and third angles everywhere outside the f32 gimbal-lock band (|pitch| < 90° − 1e-4°)
    pub outer_all: f64,
    /// pitch where |pitch| ≤ 85° (for ANO's asin)
    pub pitch_85: f64,
    /// angle between the input and the rotation rebuilt from the angles, everywhere
    pub rebuilt: f64,
}

/// Measures backend `M` in `f32` against the `Libm` `f64` evaluation of the same inputs.
pub fn measure_f32<M: Math<f32>>(qs: &[Quaternion<f32>], order: Order) -> Worst {
    let mut w = Worst::default();
    for q in qs {
        let q64 = Quaternion::new(q.q0 as f64, q.q1 as f64, q.q2 as f64, q.q3 as f64);
        let got = angles::<f32, M>(q, order);
        let want = angles::<f64, Libm>(&q64, order);
        let dp = (got[0] - want[0]).abs();
        let dout = angle_diff(got[1], want[1]).max(angle_diff(got[2], want[2]));
        let pitch_deg = want[0].abs().to_degrees();
        // ANO's yaw has a second singularity (|T13| → 1) besides pitch ±90°.
        let outer_deg = if order == Order::Ano {
            ano_singularity_deg(q)
        } else {
            pitch_deg
        };
        w.pitch = w.pitch.max(dp);
        if pitch_deg <= 85.0 {
            w.pitch_85 = w.pitch_85.max(dp);
        }
        if outer_deg <= 85.0 {
            w.outer_85 = w.outer_85.max(dout);
        }
        if outer_deg < 90.0 - 1e-4 {
            w.outer_all = w.outer_all.max(dout);
        }
        if let Some(r) = rebuild(got, order) {
            w.rebuilt = w.rebuilt.max(r.angle_to(&q64.normalize_or_identity()));
        }
    }
    w
}

/// Measures `f64` extraction with backend `M` against the exact angles of an f64 grid
/// (the quaternions are built in f64 from the grid angles and rounded once).
pub fn measure_f64<M: Math<f64>>(step_deg: f64, order: Order) -> Worst {
    let mut w = Worst::default();
    let pitches = pitch_grid_deg();
    let outer = outer_grid_deg(step_deg);
    for &p in &pitches {
        for &a in &outer {
            for &b in &outer {
                // first = a (heading/yaw), third = b (roll)
                let (q, want) = match order {
                    Order::Textbook => (
                        TextbookEuler::<f64>::from_degrees(HeadingDeg(a), PitchDeg(p), RollDeg(b))
                            .to_quaternion(),
                        [p, a, b],
                    ),
                    Order::Zyx => (
                        ZyxEuler::<f64>::from_degrees(RollDeg(b), PitchDeg(p), YawDeg(a))
                            .to_quaternion(),
                        [p, a, b],
                    ),
                    Order::Ano => {
                        // ANO roll and pitch are the Z-Y-X ones; ANO yaw is the Z-Y-X yaw of
                        // the conjugate (docs/frames.md), taken with the half-angle method.
                        let q = ZyxEuler::<f64>::from_degrees(RollDeg(b), PitchDeg(p), YawDeg(a))
                            .to_quaternion();
                        let yaw = q.conjugate().to_zyx_euler().yaw_rad.to_degrees();
                        (q, [p, yaw, b])
                    }
                };
                let got = angles::<f64, M>(&q, order);
                let want = want.map(f64::to_radians);
                let dp = (got[0] - want[0]).abs();
                let dout = angle_diff(got[1], want[1]).max(angle_diff(got[2], want[2]));
                w.pitch = w.pitch.max(dp);
                if p.abs() <= 85.0 {
                    w.outer_85 = w.outer_85.max(dout);
                    w.pitch_85 = w.pitch_85.max(dp);
                }
                if p.abs() < 90.0 - 1e-4 {
                    w.outer_all = w.outer_all.max(dout);
                }
                if let Some(r) = rebuild(got, order) {
                    w.rebuilt = w.rebuilt.max(r.angle_to(&q));
                }
            }
        }
    }
    w
}

/// How close ANO's formulas are to their singularities, in degrees: max(|asin T31|, |asin T13|).
/// ANO roll and pitch lose accuracy as |T31| → 1 (pitch ±90°), ANO yaw = atan2(T12, T11) as
/// |T13| → 1 (then T11 and T12 both vanish, e.g. roll ±90° with the nose east or west), for
/// every backend: the f32 rounding of T11, T12 (or T32, T33) is amplified by 1/√(1 − T13²).
pub fn ano_singularity_deg(q: &Quaternion<f32>) -> f64 {
    let q =
        Quaternion::new(q.q0 as f64, q.q1 as f64, q.q2 as f64, q.q3 as f64).normalize_or_identity();
    let t = attitude::Dcm::from_quaternion(&q);
    let t13 = t.rows[0][2].clamp(-1.0, 1.0);
    let t31 = t.rows[2][0].clamp(-1.0, 1.0);
    t13.asin().abs().max(t31.asin().abs()).to_degrees()
}
