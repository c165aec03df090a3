//! The SVG plot, written by hand: heading, pitch and roll (the textbook ENU angles, degrees) of
//! the estimate and the optical reference over time, and the three BROAD errors. The movement
//! phase, the only part that is scored, is shaded.

use std::fmt::Write;

use attitude::Quaternion;

use crate::metric::errors_rad;
use crate::trial::Trial;

const WIDTH: f64 = 1200.0;
const PANEL_H: f64 = 190.0;
const GAP: f64 = 45.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 50.0;
/// At most this many points per line; the trials have ~53,000 samples.
const MAX_POINTS: usize = 4000;

/// A panel's title, curves and fixed value range (`None`: scaled to the data).
type PanelData = (String, Vec<Series>, Option<(f64, f64)>);

/// One curve: a label, a colour and per-sample values (`None` breaks the line).
struct Series {
    label: &'static str,
    colour: &'static str,
    values: Vec<Option<f64>>,
}

/// The SVG text.
pub fn svg(trial: &Trial, est: &[[f64; 4]], title: &str) -> String {
    let angles = |q: [f64; 4]| {
        let e = Quaternion::from_array(q).to_textbook_euler();
        [e.heading_rad, e.pitch_rad, e.roll_rad].map(f64::to_degrees)
    };
    let est_deg: Vec<[f64; 3]> = est.iter().map(|q| angles(*q)).collect();
    let ref_deg: Vec<Option<[f64; 3]>> = trial.samples.iter().map(|s| s.opt.map(angles)).collect();
    let err_deg: Vec<Option<[f64; 3]>> = trial
        .samples
        .iter()
        .zip(est)
        .map(|(s, q)| {
            s.opt
                .and_then(|r| errors_rad(*q, r))
                .map(|e| e.map(f64::to_degrees))
        })
        .collect();

    let n = est.len().min(trial.samples.len());
    let duration_s = n as f64 / trial.rate_hz;
    let names = ["heading (°)", "pitch (°)", "roll (°)"];
    let mut panels: Vec<PanelData> = Vec::new();
    for (k, name) in names.iter().enumerate() {
        panels.push((
            name.to_string(),
            vec![
                Series {
                    label: "estimate",
                    colour: "#7fb2e5",
                    values: est_deg.iter().map(|a| Some(a[k])).collect(),
                },
                Series {
                    label: "reference",
                    colour: "#222222",
                    values: ref_deg.iter().map(|r| r.map(|a| a[k])).collect(),
                },
            ],
            if k == 1 {
                Some((-90.0, 90.0))
            } else {
                Some((-180.0, 180.0))
            },
        ));
    }
    let colours = ["#d62728", "#ff7f0e", "#2ca02c"];
    let labels = ["total error", "heading error", "inclination error"];
    panels.push((
        "error (°)".to_string(),
        (0..3)
            .map(|k| Series {
                label: labels[k],
                colour: colours[k],
                values: err_deg.iter().map(|e| e.map(|e| e[k])).collect(),
            })
            .collect(),
        None,
    ));

    let height = TOP + panels.len() as f64 * (PANEL_H + GAP) + 10.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="15">{}</text>"#,
        WIDTH / 2.0,
        escape(title)
    );
    let stride = n.div_ceil(MAX_POINTS).max(1);
    for (p, (name, series, range)) in panels.iter().enumerate() {
        let y0 = TOP + p as f64 * (PANEL_H + GAP);
        let (lo, hi) = range.unwrap_or_else(|| error_range(series));
        let panel = Panel {
            x0: LEFT,
            x1: WIDTH - RIGHT,
            y0,
            y1: y0 + PANEL_H,
            t1: duration_s.max(1e-9),
            lo,
            hi,
        };
        panel.frame(&mut s, name, trial);
        let wraps = p == 0 || p == 2;
        // In order: the estimate (light) under the reference (dark), so both stay visible.
        for (j, ser) in series.iter().enumerate() {
            let width = if p < 3 && j == 0 { 2.4 } else { 1.0 };
            panel.line(&mut s, ser, stride, trial.rate_hz, wraps, width);
            let lx = panel.x1 - 150.0 * (series.len() - j) as f64;
            let _ = writeln!(
                s,
                r#"<line x1="{lx}" y1="{y}" x2="{x2}" y2="{y}" stroke="{c}" stroke-width="2"/><text x="{tx}" y="{ty}">{l}</text>"#,
                y = y0 - 8.0,
                x2 = lx + 20.0,
                c = ser.colour,
                tx = lx + 25.0,
                ty = y0 - 4.0,
                l = ser.label
            );
        }
    }
    s.push_str("</svg>\n");
    s
}

fn error_range(series: &[Series]) -> (f64, f64) {
    // Scale to the 99.5th percentile of the total error so one start-up spike cannot flatten
    // the rest; anything above is clipped at the top edge.
    let mut v: Vec<f64> = series
        .iter()
        .flat_map(|s| s.values.iter().flatten().copied())
        .filter(|x| x.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    let top = v.get(v.len() * 995 / 1000).copied().unwrap_or(1.0);
    (0.0, nice_ceiling(top.max(0.5)))
}

fn nice_ceiling(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|v| *v >= x)
        .unwrap_or(10.0 * p)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

struct Panel {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    t1: f64,
    lo: f64,
    hi: f64,
}

impl Panel {
    fn x(&self, t: f64) -> f64 {
        self.x0 + (self.x1 - self.x0) * t / self.t1
    }
    fn y(&self, v: f64) -> f64 {
        let v = v.clamp(self.lo, self.hi);
        self.y1 - (self.y1 - self.y0) * (v - self.lo) / (self.hi - self.lo)
    }

    fn frame(&self, s: &mut String, name: &str, trial: &Trial) {
        // Movement phase: shaded spans.
        let mut start = None;
        let samples = &trial.samples;
        for (i, smp) in samples.iter().enumerate() {
            match (smp.movement, start) {
                (true, None) => start = Some(i),
                (false, Some(a)) => {
                    self.shade(s, a, i, trial.rate_hz);
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(a) = start {
            self.shade(s, a, samples.len(), trial.rate_hz);
        }
        // Grid and ticks.
        let steps = 4;
        for k in 0..=steps {
            let v = self.lo + (self.hi - self.lo) * k as f64 / steps as f64;
            let y = self.y(v);
            let _ = writeln!(
                s,
                r##"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="#dddddd"/><text x="{}" y="{}" text-anchor="end">{}</text>"##,
                self.x0,
                self.x1,
                self.x0 - 6.0,
                y + 4.0,
                fmt_tick(v)
            );
        }
        let t_step = nice_ceiling(self.t1 / 10.0);
        let mut t = 0.0;
        while t <= self.t1 + 1e-9 {
            let x = self.x(t);
            let _ = writeln!(
                s,
                r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#eeeeee"/><text x="{x}" y="{}" text-anchor="middle">{}</text>"##,
                self.y0,
                self.y1,
                self.y1 + 15.0,
                fmt_tick(t)
            );
            t += t_step;
        }
        let _ = writeln!(
            s,
            r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#444444"/><text x="{}" y="{}" font-weight="bold">{}</text><text x="{}" y="{}" text-anchor="end">time (s)</text>"##,
            self.x0,
            self.y0,
            self.x1 - self.x0,
            self.y1 - self.y0,
            self.x0,
            self.y0 - 6.0,
            escape(name),
            self.x1,
            self.y1 + 30.0
        );
    }

    fn shade(&self, s: &mut String, a: usize, b: usize, rate_hz: f64) {
        let xa = self.x(a as f64 / rate_hz);
        let xb = self.x(b as f64 / rate_hz);
        let _ = writeln!(
            s,
            r##"<rect x="{xa:.1}" y="{}" width="{:.1}" height="{}" fill="#f3f3e0"/>"##,
            self.y0,
            (xb - xa).max(0.5),
            self.y1 - self.y0
        );
    }

    /// A polyline per unbroken stretch; a jump of more than 180° (an angle wrapping at ±180°)
    /// or a missing value starts a new stretch.
    fn line(
        &self,
        s: &mut String,
        ser: &Series,
        stride: usize,
        rate_hz: f64,
        wraps: bool,
        width: f64,
    ) {
        let mut pts = String::new();
        let mut prev: Option<f64> = None;
        let flush = |s: &mut String, pts: &mut String| {
            if pts.contains(' ') {
                let _ = writeln!(
                    s,
                    r#"<polyline fill="none" stroke="{}" stroke-width="{width}" points="{}"/>"#,
                    ser.colour,
                    pts.trim_end()
                );
            }
            pts.clear();
        };
        for (i, v) in ser.values.iter().enumerate().step_by(stride) {
            match v {
                Some(v) if v.is_finite() => {
                    if let Some(p) = prev {
                        if wraps && (v - p).abs() > 180.0 {
                            flush(s, &mut pts);
                        }
                    }
                    let _ = write!(pts, "{:.1},{:.1} ", self.x(i as f64 / rate_hz), self.y(*v));
                    prev = Some(*v);
                }
                _ => {
                    flush(s, &mut pts);
                    prev = None;
                }
            }
        }
        flush(s, &mut pts);
    }
}

fn fmt_tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round())
    } else {
        format!("{v:.2}")
    }
}
