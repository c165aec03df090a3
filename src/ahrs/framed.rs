//! A filter in the frame convention and with the board mounting chosen once, at construction.

use core::marker::PhantomData;

use crate::ahrs::{AttitudeFilter, InitError, UpdateReport};
use crate::error::AttitudeError;
use crate::frames::sensor_map::SensorMap;
use crate::frames::{Attitude, Convention, EnuRfu, Mounting};
use crate::real::Real;

/// Any [`AttitudeFilter`] speaking the convention `C` ([`EnuRfu`], [`NedFrd`](crate::frames::NedFrd),
/// [`NwuFlu`](crate::frames::NwuFlu)) with the board rotation `mounting`: samples go in in the
/// sensor's axes labelled as `C` labels them (NED/FRD: a flat sensor's accelerometer reads
/// −g on z, as PX4's and ArduPilot's do), and every output is the body of `C` relative to the
/// navigation frame of `C`: [`Framed::attitude`], [`Framed::euler`] (the convention's own Euler
/// order), the bias and the linear acceleration. Built with [`AttitudeFilter::framed`].
///
/// Cost: the relabelling is a permutation with signs fixed by the type, done in line. A
/// mounting is dispatched once per update on one byte: an axis-aligned one to a function
/// compiled for its renaming of axes (register moves and sign changes, exact), any other one
/// to one 3×3 product per vector. `DecoupledFilter` takes the samples in the FPU's registers,
/// so a relabelling costs its sign changes and little else (figures and command in
/// `docs/firmware.md`). Every sample is turned into the body frame before the filter, so the
/// filter runs as it would on an unmounted sensor, and its start, its heading without a
/// magnetometer included, is the body's; the gyro's clipping
/// ([`SampleGate::gyro_range_rad_s`](crate::ahrs::SampleGate::gyro_range_rad_s)) is then judged
/// on the body's axes, which for an axis-aligned mounting are the sensor's axes renamed, and
/// for any other mixes two sensor axes (set the range lower by the factor cos 45° to be safe).
/// ```
/// use attitude::ahrs::{AttitudeFilter, DecoupledFilter, DecoupledParams};
/// use attitude::frames::{BoardRotation, Mounting, NedFrd};
/// // A PX4 board, the IMU turned 90° about z: FRD samples, NED attitude, Z-Y-X angles out.
/// let mut ahrs = DecoupledFilter::<f32>::new(DecoupledParams::default())
///     .unwrap()
///     .framed::<NedFrd>(Mounting::named(BoardRotation::Yaw90));
/// // Flat and still, body nose north: the sensor's x axis points east, its y axis south.
/// let (acc_frd, mag_frd) = ([0.0f32, 0.0, -9.81], [0.0f32, -20.0, 40.0]);
/// ahrs.initialize(acc_frd, Some(mag_frd)).unwrap();
/// let r = ahrs.update([0.0; 3], acc_frd, Some(mag_frd), 0.005);
/// assert!(r.tilt_corrected() && r.heading_corrected());
/// let e = ahrs.euler(); // ZyxEuler: PX4's roll, pitch, yaw
/// assert!(e.roll_deg().abs() < 0.1 && e.pitch_deg().abs() < 0.1 && e.yaw_deg().abs() < 0.1);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Framed<F: Real, Fi, C: Convention = EnuRfu> {
    filter: Fi,
    map: SensorMap<F, C>,
    _real: PhantomData<fn() -> F>,
}

impl<F: Real, Fi: AttitudeFilter<F>, C: Convention> Framed<F, Fi, C> {
    /// `filter` (its state kept as it is) read in the convention `C` with `mounting`.
    pub fn new(filter: Fi, mounting: Mounting<F>) -> Self {
        Self {
            filter,
            map: SensorMap::new(mounting),
            _real: PhantomData,
        }
    }

    /// The filter inside, for its own getters (they speak its terms: the body relabelled to
    /// RFU, relative to ENU).
    pub fn inner(&self) -> &Fi {
        &self.filter
    }

    /// The mounting in use (in `C`'s axes).
    pub fn mounting(&self) -> Mounting<F> {
        self.map.mounting()
    }

    /// [`AttitudeFilter::initialize`] from samples in `C`'s sensor axes.
    pub fn initialize(&mut self, accel_m_s2: [F; 3], mag: Option<[F; 3]>) -> Result<(), InitError> {
        let mag = mag.map(|m| self.map.sample_in(m));
        self.filter.initialize(self.map.sample_in(accel_m_s2), mag)
    }

    /// [`AttitudeFilter::update`] from samples in `C`'s sensor axes (gyro rad/s,
    /// accelerometer m/s², magnetometer any unit, dt s).
    #[inline]
    pub fn update(
        &mut self,
        gyro_rad_s: [F; 3],
        accel_m_s2: [F; 3],
        mag: Option<[F; 3]>,
        dt_s: F,
    ) -> UpdateReport {
        self.map
            .update(&mut self.filter, gyro_rad_s, accel_m_s2, mag, dt_s)
    }

    /// The body of `C` relative to the navigation frame of `C`.
    #[inline]
    pub fn attitude(&self) -> Attitude<F, C> {
        SensorMap::<F, C>::estimate_out(self.filter.quaternion())
    }

    /// The Euler angles of `C`'s users (see [`Attitude::to_euler`]), in one call.
    #[inline]
    pub fn euler(&self) -> C::Euler<F> {
        self.attitude().to_euler()
    }

    /// The heading of the nose, clockwise from north ([`Attitude::heading_rad`]).
    pub fn heading_rad(&self) -> F {
        self.attitude().heading_rad()
    }

    /// Sets the body attitude (see [`AttitudeFilter::set_quaternion`]; the bias estimate is kept).
    pub fn set_attitude(&mut self, attitude: Attitude<F, C>) -> Result<(), AttitudeError> {
        self.filter
            .set_quaternion(SensorMap::<F, C>::estimate_in(&attitude))
    }

    /// Turns the estimate about the vertical so that the nose points `heading_rad` clockwise
    /// from north ([`Attitude::heading_rad`]), tilt unchanged; `Err(NonFinite)` for NaN or ±∞,
    /// state unchanged (see [`AttitudeFilter::set_heading`]).
    pub fn set_heading(&mut self, heading_rad: F) -> Result<(), AttitudeError> {
        // The filter's body is `C`'s relabelled to RFU: its nose (y) is `C`'s nose.
        self.filter.set_heading(heading_rad)
    }

    /// Back to the filter's `new` state (see [`AttitudeFilter::reset`]); mounting kept.
    pub fn reset(&mut self) {
        self.filter.reset();
    }

    /// The gyro bias estimate, rad/s, in `C`'s body axes.
    pub fn gyro_bias_body_rad_s(&self) -> [F; 3] {
        SensorMap::<F, C>::vector_out(self.filter.gyro_bias_rad_s())
    }

    /// The linear acceleration (gravity removed) in `C`'s body axes, from the accelerometer
    /// sample (sensor axes) of the last update; `None` for NaN or ±∞.
    pub fn linear_accel_body_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        let v = self
            .filter
            .linear_accel_sensor_m_s2(self.map.sample_in(accel_m_s2))?;
        Some(SensorMap::<F, C>::vector_out(v))
    }

    /// The linear acceleration (gravity removed) in `C`'s navigation axes (NED: z down, so
    /// a climb is negative z); `None` for NaN or ±∞.
    pub fn linear_accel_nav_m_s2(&self, accel_m_s2: [F; 3]) -> Option<[F; 3]> {
        let v = self
            .filter
            .linear_accel_enu_m_s2(self.map.sample_in(accel_m_s2))?;
        Some(SensorMap::<F, C>::vector_out(v))
    }
}
