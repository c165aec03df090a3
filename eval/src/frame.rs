//! The frame convention and the board mounting of a trial file (`--frame`, `--mounting`):
//! which axes its sensor columns are in, and which frames its reference quaternions relate.
//! The run builds the filter with [`AttitudeFilter::framed`](attitude::ahrs::AttitudeFilter::framed),
//! so the crate itself does every relabelling and rotation; nothing here touches a sample.

use attitude::frames::{BoardRotation, Convention, EnuRfu, NedFrd, NwuFlu};
use attitude::Quaternion;

/// A file's frame convention: its sensor columns are in this body frame, its reference
/// quaternions (and the ones `--write-quaternions` writes) are body relative to this
/// navigation frame, scalar first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Frame {
    /// ENU navigation, RFU body (BROAD's own files; the default).
    #[default]
    EnuRfu,
    /// NED navigation, FRD body (PX4, ArduPilot).
    NedFrd,
    /// NWU navigation, FLU body (ANO, Fusion).
    NwuFlu,
}

impl Frame {
    /// Every convention, in the order the usage text lists them.
    pub const ALL: [Frame; 3] = [Frame::EnuRfu, Frame::NedFrd, Frame::NwuFlu];

    /// The name as the command line spells it (the crate's [`Convention::NAME`]).
    pub fn name(self) -> &'static str {
        match self {
            Frame::EnuRfu => EnuRfu::NAME,
            Frame::NedFrd => NedFrd::NAME,
            Frame::NwuFlu => NwuFlu::NAME,
        }
    }

    /// The convention named `name`, or a message listing the valid names.
    pub fn parse(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|f| f.name()).collect();
                format!("--frame: `{name}` is not one of {}", names.join(", "))
            })
    }

    /// A quaternion of this convention (scalar first), relabelled to ENU/RFU: the same
    /// physical attitude, for the plot's textbook angles.
    pub fn to_enu_rfu(self, q: [f64; 4]) -> [f64; 4] {
        let q = Quaternion::from_array(q);
        match self {
            Frame::EnuRfu => q,
            Frame::NedFrd => NedFrd::quaternion_to_enu_rfu(q),
            Frame::NwuFlu => NwuFlu::quaternion_to_enu_rfu(q),
        }
        .to_array()
    }
}

/// The board rotation named `name` (PX4's names in lower case without `ROTATION_`), or a
/// message listing every valid name.
pub fn parse_mounting(name: &str) -> Result<BoardRotation, String> {
    BoardRotation::from_name(name).map_err(|_| {
        let names: Vec<&str> = BoardRotation::ALL.iter().map(|r| r.name()).collect();
        format!(
            "--mounting: `{name}` is not a PX4 board rotation; valid: {}",
            names.join(", ")
        )
    })
}
