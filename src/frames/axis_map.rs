//! Crate-internal: the 24 proper signed permutations of three axes, the rotations an
//! axis-aligned mounting can be, and how a sample is put through one at no cost.
//!
//! Why a code and a dispatch instead of a 3×3 product with 0/±1 entries: the product is
//! exact but costs its 27 multiply-adds on every update. A dispatch over the 24 codes
//! whose arms are compiled for one fixed map each ([`AxisMap::fixed`]) only renames and
//! negates the samples on their way into the filter: register moves.

use crate::real::Real;

/// Output axis i is input axis `PERMUTATIONS[p][i]`.
const PERMUTATIONS: [[usize; 3]; 6] = [
    [0, 1, 2],
    [1, 2, 0],
    [2, 0, 1],
    [0, 2, 1],
    [2, 1, 0],
    [1, 0, 2],
];

/// A signed permutation: output i is input `PERMUTATIONS[code / 8][i]`, negated when bit i of
/// `code % 8` is set. Only the 24 with determinant +1 (rotations) are ever built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct AxisMap(u8);

impl AxisMap {
    pub(crate) const IDENTITY: Self = Self(0);
    /// Not a map (a code no dispatch arm has): the rotation is applied as a matrix.
    pub(crate) const NOT_A_RENAMING: Self = Self(u8::MAX);

    /// The map of rows that are a signed permutation matrix (each row one ±1, the rest 0)
    /// with determinant +1, or `None`.
    pub(crate) fn from_rows<F: Real>(rows: [[F; 3]; 3]) -> Option<Self> {
        let mut source = [0usize; 3];
        let mut signs = 0u8;
        for (i, row) in rows.iter().enumerate() {
            let mut nonzero = row.iter().enumerate().filter(|(_, x)| **x != F::ZERO);
            let (j, x) = nonzero.next()?;
            if nonzero.next().is_some() || x.abs() != F::ONE {
                return None;
            }
            source[i] = j;
            if *x < F::ZERO {
                signs |= 1 << i;
            }
        }
        let p = PERMUTATIONS.iter().position(|perm| *perm == source)?;
        let map = Self(p as u8 * 8 + signs);
        map.is_rotation().then_some(map)
    }

    /// Even permutations with an even number of sign changes, odd ones with an odd number.
    const fn is_rotation(self) -> bool {
        let odd_permutation = self.0 / 8 >= 3;
        let odd_signs = (self.0 % 8).count_ones() % 2 == 1;
        odd_permutation == odd_signs
    }

    /// The map applied to `v` (exact: components are only picked and negated).
    pub(crate) fn apply<F: Real>(self, v: [F; 3]) -> [F; 3] {
        let source = PERMUTATIONS[usize::from(self.0 / 8) % 6];
        let signs = self.0 % 8;
        [0, 1, 2].map(|i| {
            let x = v[source[i]];
            if signs & (1 << i) != 0 {
                -x
            } else {
                x
            }
        })
    }

    /// The inverse map applied to `v` (exact too).
    pub(crate) fn apply_inverse<F: Real>(self, v: [F; 3]) -> [F; 3] {
        let source = PERMUTATIONS[usize::from(self.0 / 8) % 6];
        let signs = self.0 % 8;
        let mut out = [F::ZERO; 3];
        for i in 0..3 {
            out[source[i]] = if signs & (1 << i) != 0 { -v[i] } else { v[i] };
        }
        out
    }

    /// The map's code, for a dispatch whose arms are [`with_rotation_codes`].
    #[inline(always)]
    pub(crate) const fn code(self) -> u8 {
        self.0
    }

    /// [`Self::apply`] for a map fixed at compile time: folds to moves and negations.
    #[inline(always)]
    pub(crate) fn fixed<F: Real, const CODE: u8>(v: [F; 3]) -> [F; 3] {
        Self(CODE).apply(v)
    }
}

/// `$arms!` called with the codes of the 24 rotations as literals (const generic arguments
/// for a dispatch): signs {0, 3, 5, 6} for the even permutations 0..3, {1, 2, 4, 7} for the
/// odd ones 3..6. A test checks the list against `is_rotation`.
macro_rules! with_rotation_codes {
    ($arms:ident) => {
        $arms!(0 3 5 6 8 11 13 14 16 19 21 22 25 26 28 31 33 34 36 39 41 42 44 47)
    };
}
pub(crate) use with_rotation_codes;

#[cfg(test)]
mod tests {
    use super::*;

    macro_rules! listed {
        ($($code:literal)*) => { [$($code),*] };
    }
    const ROTATION_CODES: [u8; 24] = with_rotation_codes!(listed);

    #[test]
    fn the_rotation_codes_are_the_24_rotations() {
        let built: usize = (0..48u8).filter(|c| AxisMap(*c).is_rotation()).count();
        assert_eq!(built, 24);
        for code in 0..=u8::MAX {
            let listed = ROTATION_CODES.contains(&code);
            assert_eq!(code < 48 && AxisMap(code).is_rotation(), listed, "{code}");
        }
        let v = [1.5f32, -2.25, 4.0];
        for code in ROTATION_CODES {
            let m = AxisMap(code);
            assert_eq!(m.apply_inverse(m.apply(v)), v);
            // A rotation keeps the handedness: x × y = z survives the map.
            let [x, y, z] =
                [[1.0f32, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|e| m.apply(e));
            let cross = [
                x[1] * y[2] - x[2] * y[1],
                x[2] * y[0] - x[0] * y[2],
                x[0] * y[1] - x[1] * y[0],
            ];
            assert_eq!(cross, z, "{code}");
        }
    }

    #[test]
    fn rows_of_a_rotation_give_its_map_and_others_none() {
        let rows = [[0.0f64, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let m = AxisMap::from_rows(rows).unwrap();
        assert_eq!(m.apply([1.0, 2.0, 3.0]), [2.0, -1.0, 3.0]);
        // A reflection, a row with two entries and a scaled row are refused.
        assert_eq!(
            AxisMap::from_rows([[0.0f64, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
            None
        );
        assert_eq!(
            AxisMap::from_rows([[1.0f64, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            None
        );
        assert_eq!(
            AxisMap::from_rows([[2.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            None
        );
        assert_eq!(
            AxisMap::from_rows([[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            Some(AxisMap::IDENTITY)
        );
    }
}
