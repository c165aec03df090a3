//! Smooth scalar signals with exact derivatives, the building blocks of the trajectories: the
//! truth's velocity is the exact derivative of its position and its acceleration the exact
//! derivative of its velocity, so the specific force is consistent with the motion.

use core::ops::{Add, Mul};

use crate::rng::Rng;

/// Value and first two time derivatives of a signal at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Jet {
    /// x(t).
    pub x: f64,
    /// dx/dt.
    pub d1: f64,
    /// d²x/dt².
    pub d2: f64,
}

impl Jet {
    /// A constant.
    pub fn constant(x: f64) -> Self {
        Jet {
            x,
            d1: 0.0,
            d2: 0.0,
        }
    }
}

impl Mul for Jet {
    type Output = Jet;

    /// The product rule up to the second derivative.
    fn mul(self, o: Jet) -> Jet {
        Jet {
            x: self.x * o.x,
            d1: self.d1 * o.x + self.x * o.d1,
            d2: self.d2 * o.x + 2.0 * self.d1 * o.d1 + self.x * o.d2,
        }
    }
}

impl Add for Jet {
    type Output = Jet;

    fn add(self, o: Jet) -> Jet {
        Jet {
            x: self.x + o.x,
            d1: self.d1 + o.d1,
            d2: self.d2 + o.d2,
        }
    }
}

/// Σ aᵢ·sin(ωᵢ t + φᵢ).
#[derive(Clone, Debug, Default)]
pub struct Sines {
    terms: Vec<(f64, f64, f64)>,
}

impl Sines {
    /// Adds the term a·sin(ω t + φ).
    pub fn push(&mut self, amplitude: f64, omega_rad_s: f64, phase_rad: f64) {
        self.terms.push((amplitude, omega_rad_s, phase_rad));
    }

    /// `n` terms with periods uniform in `period_s` and amplitudes uniform in `amplitude`,
    /// random phases.
    pub fn random(rng: &mut Rng, n: usize, amplitude: (f64, f64), period_s: (f64, f64)) -> Self {
        let mut s = Sines::default();
        for _ in 0..n {
            let a = rng.uniform(amplitude.0, amplitude.1);
            let w = core::f64::consts::TAU / rng.uniform(period_s.0, period_s.1);
            s.push(a, w, rng.uniform(0.0, core::f64::consts::TAU));
        }
        s
    }

    /// Scales every amplitude so that Σ|aᵢ|·ωᵢ (the bound on the derivative) is at most `max`.
    pub fn limit_rate(&mut self, max: f64) {
        let bound = self.rate_bound();
        if bound > max {
            let k = max / bound;
            for t in &mut self.terms {
                t.0 *= k;
            }
        }
    }

    /// Σ|aᵢ|: a bound on |x|.
    pub fn bound(&self) -> f64 {
        self.terms.iter().map(|t| t.0.abs()).sum()
    }

    /// Σ|aᵢ|·ωᵢ: a bound on |dx/dt|.
    pub fn rate_bound(&self) -> f64 {
        self.terms.iter().map(|t| t.0.abs() * t.1).sum()
    }

    /// The signal and its derivatives at `t_s`.
    pub fn at(&self, t_s: f64) -> Jet {
        let mut j = Jet::default();
        for &(a, w, p) in &self.terms {
            let (s, c) = (w * t_s + p).sin_cos();
            j.x += a * s;
            j.d1 += a * w * c;
            j.d2 -= a * w * w * s;
        }
        j
    }
}

/// A piecewise signal that holds values between knots and moves from one knot's value to the
/// next along the quintic smootherstep 6u⁵ − 15u⁴ + 10u³, whose first and second derivatives
/// vanish at both ends: a C² signal, so the acceleration it implies has no jumps.
#[derive(Clone, Debug, Default)]
pub struct Steps {
    /// (time, value), times strictly increasing.
    knots: Vec<(f64, f64)>,
}

/// The smootherstep and its first two derivatives in u.
pub fn smootherstep(u: f64) -> (f64, f64, f64) {
    if u <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if u >= 1.0 {
        (1.0, 0.0, 0.0)
    } else {
        let u2 = u * u;
        let s = u2 * u * (10.0 + u * (-15.0 + 6.0 * u));
        let d1 = 30.0 * u2 * (1.0 - u) * (1.0 - u);
        let d2 = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
        (s, d1, d2)
    }
}

/// The peak of smootherstep's derivative, 15/8 at u = 1/2: a move of Δ in T seconds peaks at
/// 1.875·Δ/T.
pub const SMOOTHERSTEP_PEAK_RATE: f64 = 1.875;

impl Steps {
    /// A signal starting at `value` at `t_s`.
    pub fn new(t_s: f64, value: f64) -> Self {
        Steps {
            knots: vec![(t_s, value)],
        }
    }

    /// Moves to `value`, arriving at `t_s` (after the last knot); `value` equal to the last
    /// value holds it.
    pub fn to(&mut self, t_s: f64, value: f64) {
        self.knots.push((t_s, value));
    }

    /// The value of the last knot.
    pub fn last_value(&self) -> f64 {
        self.knots.last().map_or(0.0, |k| k.1)
    }

    /// The time of the last knot.
    pub fn last_time(&self) -> f64 {
        self.knots.last().map_or(0.0, |k| k.0)
    }

    /// The signal and its derivatives at `t_s` (held before the first and after the last knot).
    pub fn at(&self, t_s: f64) -> Jet {
        let i = self.knots.partition_point(|k| k.0 <= t_s);
        if i == 0 {
            return Jet::constant(self.knots.first().map_or(0.0, |k| k.1));
        }
        if i == self.knots.len() {
            return Jet::constant(self.last_value());
        }
        let (t0, v0) = self.knots[i - 1];
        let (t1, v1) = self.knots[i];
        let span = t1 - t0;
        let (s, d1, d2) = smootherstep((t_s - t0) / span);
        let dv = v1 - v0;
        Jet {
            x: v0 + dv * s,
            d1: dv * d1 / span,
            d2: dv * d2 / (span * span),
        }
    }
}
