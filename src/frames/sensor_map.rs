//! Crate-internal: the one place where a convention and a mounting meet the filters, which
//! run on body samples relabelled to RFU, relative to ENU.

use core::marker::PhantomData;

use super::attitude::Attitude;
use super::axis_map::{with_rotation_codes, AxisMap};
use super::convention::{Convention, EnuRfu};
use super::mounting::Mounting;
use crate::ahrs::{AttitudeFilter, UpdateReport};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::unit_quaternion::UnitQuaternion;
use crate::vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SensorMap<F: Real, C: Convention> {
    mounting: Mounting<F>,
    /// The mounting in the relabelled (ENU/RFU) axes, S·R·S⁻¹ (S the relabelling): the update
    /// relabels first, in line, then applies this, so that an unmounted update and a mounted
    /// one set the samples up alike. Its rows, and the same as a renaming of axes when R is
    /// axis-aligned ([`AxisMap::NOT_A_RENAMING`] otherwise).
    filter_rows: [[F; 3]; 3],
    filter_axes: AxisMap,
    _convention: PhantomData<C>,
}

impl<F: Real, C: Convention> SensorMap<F, C> {
    pub(crate) fn new(mounting: Mounting<F>) -> Self {
        // Column j of S·R·S⁻¹ is S·R·S⁻¹·e_j: S only permutes and negates, so the entries are
        // R's, exactly (0 and ±1 for an axis-aligned R).
        let e = [
            [F::ONE, F::ZERO, F::ZERO],
            [F::ZERO, F::ONE, F::ZERO],
            [F::ZERO, F::ZERO, F::ONE],
        ];
        let columns =
            e.map(|ej| C::vec_to_enu_rfu(mounting.sensor_to_body(C::vec_from_enu_rfu(ej))));
        let filter_rows = [0, 1, 2].map(|i| [columns[0][i], columns[1][i], columns[2][i]]);
        let filter_axes = if mounting.is_axis_aligned() {
            AxisMap::from_rows(filter_rows).unwrap_or(AxisMap::NOT_A_RENAMING)
        } else {
            AxisMap::NOT_A_RENAMING
        };
        Self {
            mounting,
            filter_rows,
            filter_axes,
            _convention: PhantomData,
        }
    }

    pub(crate) fn mounting(&self) -> Mounting<F> {
        self.mounting
    }

    /// A sensor sample (`C`'s axes) as the filters take it: R·v, relabelled to RFU.
    #[inline(always)]
    pub(crate) fn sample_in(&self, v: [F; 3]) -> [F; 3] {
        C::vec_to_enu_rfu(self.mounting.sensor_to_body(v))
    }

    /// `filter.update` on the three samples as the filters take them ([`Self::sample_in`] of
    /// each). The relabelling is done in line, the samples loaded straight into the registers
    /// the filter takes them in; a mounting is then dispatched on one byte to a function compiled
    /// for its renaming of axes (or to the matrix), which sets the filter's arguments up and
    /// calls it: an axis-aligned mounting costs that dispatch and some register moves.
    #[inline(always)]
    pub(crate) fn update<Fi: AttitudeFilter<F>>(
        &self,
        filter: &mut Fi,
        gyro: [F; 3],
        accel: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        let [gx, gy, gz] = C::vec_to_enu_rfu(gyro);
        let [ax, ay, az] = C::vec_to_enu_rfu(accel);
        let [mx, my, mz] = mag.map_or([F::ZERO; 3], C::vec_to_enu_rfu);
        let given = mag.is_some();
        if self.filter_axes.code() == AxisMap::IDENTITY.code() {
            let (g, a, m) = ([gx, gy, gz], [ax, ay, az], [mx, my, mz]);
            return filter.update_mag_flagged(g, a, m, given, dt_s);
        }
        // Every arm is a function of its own, so that each arm's argument set-up is a few
        // register moves: in line, LLVM merges the 24 set-ups through the stack.
        macro_rules! arms {
            ($($code:literal)*) => {
                match self.filter_axes.code() {
                    $($code => through(
                        filter, Axes::<$code>, gx, gy, gz, ax, ay, az, mx, my, mz, dt_s, given,
                    ),)*
                    _ => through(
                        filter, Rows(&self.filter_rows), gx, gy, gz, ax, ay, az, mx, my, mz,
                        dt_s, given,
                    ),
                }
            };
        }
        with_rotation_codes!(arms)
    }

    /// The filter's estimate (body relabelled to RFU, relative to ENU) in `C`.
    #[inline]
    pub(crate) fn estimate_out(q_int: UnitQuaternion<F>) -> Attitude<F, C> {
        Attitude::<F, EnuRfu>::from_quaternion(q_int).relabel::<C>()
    }

    /// The filter state for the attitude `a` of `C`.
    pub(crate) fn estimate_in(a: &Attitude<F, C>) -> Quaternion<F> {
        a.relabel::<EnuRfu>().quaternion().into_inner()
    }

    /// A vector of the filter's body frame (RFU axes) or of ENU, in `C`'s axes.
    #[inline]
    pub(crate) fn vector_out(v: [F; 3]) -> [F; 3] {
        C::vec_from_enu_rfu(v)
    }
}

/// How an arm of [`SensorMap::update`] turns the relabelled samples.
trait Turn<F: Real>: Copy {
    fn turn(self, v: [F; 3]) -> [F; 3];
}

/// The axis map `CODE` (of the relabelled axes): renames and negates, nothing to pass.
#[derive(Clone, Copy)]
struct Axes<const CODE: u8>;

impl<F: Real, const CODE: u8> Turn<F> for Axes<CODE> {
    #[inline(always)]
    fn turn(self, v: [F; 3]) -> [F; 3] {
        AxisMap::fixed::<F, CODE>(v)
    }
}

/// A mounting that is no renaming of axes: S·R·S⁻¹, one product per vector.
#[derive(Clone, Copy)]
struct Rows<'a, F>(&'a [[F; 3]; 3]);

impl<F: Real> Turn<F> for Rows<'_, F> {
    #[inline(always)]
    fn turn(self, v: [F; 3]) -> [F; 3] {
        self.0.map(|r| vec3::dot(r, v))
    }
}

/// An arm of [`SensorMap::update`]: the relabelled samples turned by `turn`, in the FPU's
/// registers, and handed to the filter.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn through<F: Real, Fi: AttitudeFilter<F>, T: Turn<F>>(
    filter: &mut Fi,
    turn: T,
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
    let [g, a, m] = [[gx, gy, gz], [ax, ay, az], [mx, my, mz]].map(|v| turn.turn(v));
    filter.update_mag_flagged(g, a, m, mag_given, dt_s)
}
