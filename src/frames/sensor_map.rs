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
    _convention: PhantomData<C>,
}

impl<F: Real, C: Convention> SensorMap<F, C> {
    pub(crate) fn new(mounting: Mounting<F>) -> Self {
        Self {
            mounting,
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
    /// each). Without a mounting the relabelling is done in line, the samples loaded straight
    /// into the registers the filter takes them in; with one, [`mounted_update`] dispatches on
    /// one byte to a function compiled for its renaming of axes (or to the matrix), so an
    /// axis-aligned mounting costs that dispatch and some register moves, no arithmetic.
    #[inline(always)]
    pub(crate) fn update<Fi: AttitudeFilter<F>>(
        &self,
        filter: &mut Fi,
        gyro: [F; 3],
        accel: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        let code = self.mounting.axis_map().code();
        if code == AxisMap::IDENTITY.code() {
            let into = C::vec_to_enu_rfu;
            return filter.update(into(gyro), into(accel), mag.map(into), dt_s);
        }
        let [gx, gy, gz] = gyro;
        let [ax, ay, az] = accel;
        let [mx, my, mz] = mag.unwrap_or([F::ZERO; 3]);
        let given = mag.is_some();
        mounted_update::<F, Fi, C>(
            filter,
            &self.mounting,
            gx,
            gy,
            gz,
            ax,
            ay,
            az,
            mx,
            my,
            mz,
            dt_s,
            given,
        )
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

/// The dispatch of [`SensorMap::update`] for a mounting. The samples stay in the FPU's
/// registers, and every arm is a function of its own, so that each arm's argument set-up is a
/// few register moves: written as one function, LLVM merges the 24 set-ups through the stack.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn mounted_update<F: Real, Fi: AttitudeFilter<F>, C: Convention>(
    filter: &mut Fi,
    mounting: &Mounting<F>,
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
    macro_rules! arms {
        ($($code:literal)*) => {
            match mounting.axis_map().code() {
                $($code => through_axes::<F, Fi, C, $code>(
                    filter, gx, gy, gz, ax, ay, az, mx, my, mz, dt_s, mag_given,
                ),)*
                _ => through_rows::<F, Fi, C>(
                    filter, mounting.rows(), gx, gy, gz, ax, ay, az, mx, my, mz, dt_s, mag_given,
                ),
            }
        };
    }
    with_rotation_codes!(arms)
}

/// The arm of [`mounted_update`] for the axis map `CODE`: renames and negates.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn through_axes<F: Real, Fi: AttitudeFilter<F>, C: Convention, const CODE: u8>(
    filter: &mut Fi,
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
    let into = |v: [F; 3]| C::vec_to_enu_rfu(AxisMap::fixed::<F, CODE>(v));
    let [g, a, m] = [[gx, gy, gz], [ax, ay, az], [mx, my, mz]].map(into);
    filter.update_mag_flagged(g, a, m, mag_given, dt_s)
}

/// The arm of [`mounted_update`] for a mounting that is no renaming of axes: R·v, one
/// product per vector.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn through_rows<F: Real, Fi: AttitudeFilter<F>, C: Convention>(
    filter: &mut Fi,
    rows: &[[F; 3]; 3],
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
    let into = |v: [F; 3]| C::vec_to_enu_rfu(rows.map(|r| vec3::dot(r, v)));
    let [g, a, m] = [[gx, gy, gz], [ax, ay, az], [mx, my, mz]].map(into);
    filter.update_mag_flagged(g, a, m, mag_given, dt_s)
}
