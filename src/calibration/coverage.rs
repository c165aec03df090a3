//! How much of the sphere of field directions a recording has seen: 80 sections of equal area
//! (8 bands of equal height in z — equal area by Archimedes' hat-box theorem — times 10 sectors
//! of longitude), the count ArduPilot's compass calibrator uses, here on a grid whose section
//! of a direction is two comparisons chains and one atan2.

use crate::math::Math;
use crate::real::Real;

/// Bands of equal height in z.
const BANDS: u32 = 8;
/// Sectors of equal longitude per band.
const SECTORS: u32 = 10;
/// The number of sections of the sphere.
pub const SECTIONS: u32 = BANDS * SECTORS;

/// A set of the sections hit so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct SphereMask(u128);

impl SphereMask {
    /// Marks the section of the unit (or any nonzero finite) direction `d`; a zero or
    /// non-finite direction marks nothing.
    pub(crate) fn mark<F: Real>(&mut self, d: [F; 3]) {
        if let Some(s) = section(d) {
            self.0 |= 1u128 << s;
        }
    }

    /// Sections hit.
    pub(crate) fn count(&self) -> u32 {
        self.0.count_ones()
    }

    /// Sections hit, in percent of [`SECTIONS`].
    pub(crate) fn percent<F: Real>(&self) -> F {
        F::from_u32(self.count() * 100) / F::from_u32(SECTIONS)
    }
}

/// The number of steps of width `1/per_unit` that `x` (in [0, 1]) has passed, clamped to
/// `0..n`: a comparison chain, so no float-to-integer conversion is needed.
fn bin<F: Real>(x: F, n: u32) -> u32 {
    let scaled = x * F::from_u32(n);
    (1..n).filter(|&k| scaled >= F::from_u32(k)).count() as u32
}

/// The section index of direction `d`.
fn section<F: Real>(d: [F; 3]) -> Option<u32> {
    let n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if !(n2 > F::ZERO) || !n2.is_finite() {
        return None;
    }
    let z = d[2] / <F::DefaultMath as Math<F>>::sqrt(n2);
    let band = bin((z + F::ONE) * F::HALF, BANDS);
    let lon = <F::DefaultMath as Math<F>>::atan2(d[1], d[0]);
    let sector = bin((lon + F::PI) / F::TAU, SECTORS);
    Some(band * SECTORS + sector)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dense_sphere_covers_every_section_and_a_circle_few() {
        let mut all = SphereMask::default();
        let mut circle = SphereMask::default();
        for i in 0..200 {
            for j in 0..100 {
                let z = -1.0 + (2.0 * j as f64 + 1.0) / 100.0;
                let a = i as f64 * core::f64::consts::TAU / 200.0;
                let r = (1.0 - z * z).sqrt();
                all.mark([r * a.cos(), r * a.sin(), z]);
            }
            let a = i as f64 * core::f64::consts::TAU / 200.0;
            circle.mark([a.cos(), a.sin(), 0.0f64]);
        }
        assert_eq!(all.count(), SECTIONS);
        assert_eq!(all.percent::<f64>(), 100.0);
        // The equator touches the two middle bands' boundary: one band of 10 sectors.
        assert_eq!(circle.count(), 10);
    }

    #[test]
    fn zero_and_nan_directions_mark_nothing() {
        let mut m = SphereMask::default();
        m.mark([0.0f32; 3]);
        m.mark([f32::NAN, 0.0, 1.0]);
        m.mark([f32::INFINITY, 0.0, 1.0]);
        assert_eq!(m.count(), 0);
    }
}
