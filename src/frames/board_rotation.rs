//! PX4's named board rotations (`SENS_BOARD_ROT`, `enum Rotation` of PX4's `rotation.h`):
//! their names, numbers and angles, which are facts of that list.

use core::fmt;
use core::str::FromStr;

macro_rules! board_rotations {
    ($($variant:ident = $value:literal, $name:literal, $roll:literal, $pitch:literal, $yaw:literal;)*) => {
        /// A named board rotation of PX4's list, with PX4's number (`SENS_BOARD_ROT` value).
        ///
        /// Each is R = Rz(yaw)·Ry(pitch)·Rx(roll) of its angles, about the axes of the body
        /// frame, and maps a sensor vector to the body: v_body = R·v_sensor (PX4's semantics:
        /// "from board attitude to airframe attitude"). The names parse as PX4's in lower
        /// case without the `ROTATION_` prefix ([`BoardRotation::from_name`]).
        ///
        /// ```
        /// use attitude::frames::BoardRotation;
        /// let r: BoardRotation = "roll_180_yaw_90".parse().unwrap();
        /// assert_eq!(r, BoardRotation::Roll180Yaw90);
        /// assert_eq!(r as u8, 10); // PX4's SENS_BOARD_ROT value
        /// assert_eq!(r.angles_deg(), (180, 0, 90));
        /// assert!("yaw_91".parse::<BoardRotation>().is_err());
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u8)]
        pub enum BoardRotation {
            $(
                #[doc = concat!("`", $name, "`: roll ", $roll, "°, pitch ", $pitch, "°, yaw ", $yaw, "°.")]
                $variant = $value,
            )*
        }

        impl BoardRotation {
            /// Every named rotation, in PX4's order (index = PX4's number).
            pub const ALL: [BoardRotation; 48] = [$(BoardRotation::$variant),*];

            /// The name as parsed: PX4's, lower case, without `ROTATION_` (`"roll_180_yaw_90"`).
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self {
                    $(BoardRotation::$variant => $name,)*
                }
            }

            /// (roll, pitch, yaw) in whole degrees, as PX4's table lists them.
            #[must_use]
            pub const fn angles_deg(self) -> (u16, u16, u16) {
                match self {
                    $(BoardRotation::$variant => ($roll, $pitch, $yaw),)*
                }
            }
        }
    };
}

board_rotations! {
    None = 0, "none", 0, 0, 0;
    Yaw45 = 1, "yaw_45", 0, 0, 45;
    Yaw90 = 2, "yaw_90", 0, 0, 90;
    Yaw135 = 3, "yaw_135", 0, 0, 135;
    Yaw180 = 4, "yaw_180", 0, 0, 180;
    Yaw225 = 5, "yaw_225", 0, 0, 225;
    Yaw270 = 6, "yaw_270", 0, 0, 270;
    Yaw315 = 7, "yaw_315", 0, 0, 315;
    Roll180 = 8, "roll_180", 180, 0, 0;
    Roll180Yaw45 = 9, "roll_180_yaw_45", 180, 0, 45;
    Roll180Yaw90 = 10, "roll_180_yaw_90", 180, 0, 90;
    Roll180Yaw135 = 11, "roll_180_yaw_135", 180, 0, 135;
    Pitch180 = 12, "pitch_180", 0, 180, 0;
    Roll180Yaw225 = 13, "roll_180_yaw_225", 180, 0, 225;
    Roll180Yaw270 = 14, "roll_180_yaw_270", 180, 0, 270;
    Roll180Yaw315 = 15, "roll_180_yaw_315", 180, 0, 315;
    Roll90 = 16, "roll_90", 90, 0, 0;
    Roll90Yaw45 = 17, "roll_90_yaw_45", 90, 0, 45;
    Roll90Yaw90 = 18, "roll_90_yaw_90", 90, 0, 90;
    Roll90Yaw135 = 19, "roll_90_yaw_135", 90, 0, 135;
    Roll270 = 20, "roll_270", 270, 0, 0;
    Roll270Yaw45 = 21, "roll_270_yaw_45", 270, 0, 45;
    Roll270Yaw90 = 22, "roll_270_yaw_90", 270, 0, 90;
    Roll270Yaw135 = 23, "roll_270_yaw_135", 270, 0, 135;
    Pitch90 = 24, "pitch_90", 0, 90, 0;
    Pitch270 = 25, "pitch_270", 0, 270, 0;
    Pitch180Yaw90 = 26, "pitch_180_yaw_90", 0, 180, 90;
    Pitch180Yaw270 = 27, "pitch_180_yaw_270", 0, 180, 270;
    Roll90Pitch90 = 28, "roll_90_pitch_90", 90, 90, 0;
    Roll180Pitch90 = 29, "roll_180_pitch_90", 180, 90, 0;
    Roll270Pitch90 = 30, "roll_270_pitch_90", 270, 90, 0;
    Roll90Pitch180 = 31, "roll_90_pitch_180", 90, 180, 0;
    Roll270Pitch180 = 32, "roll_270_pitch_180", 270, 180, 0;
    Roll90Pitch270 = 33, "roll_90_pitch_270", 90, 270, 0;
    Roll180Pitch270 = 34, "roll_180_pitch_270", 180, 270, 0;
    Roll270Pitch270 = 35, "roll_270_pitch_270", 270, 270, 0;
    Roll90Pitch180Yaw90 = 36, "roll_90_pitch_180_yaw_90", 90, 180, 90;
    Roll90Yaw270 = 37, "roll_90_yaw_270", 90, 0, 270;
    Roll90Pitch68Yaw293 = 38, "roll_90_pitch_68_yaw_293", 90, 68, 293;
    Pitch315 = 39, "pitch_315", 0, 315, 0;
    Roll90Pitch315 = 40, "roll_90_pitch_315", 90, 315, 0;
    Roll270Yaw180 = 41, "roll_270_yaw_180", 270, 0, 180;
    Roll270Yaw270 = 42, "roll_270_yaw_270", 270, 0, 270;
    Pitch90Yaw180 = 43, "pitch_90_yaw_180", 0, 90, 180;
    Pitch9Yaw180 = 44, "pitch_9_yaw_180", 0, 9, 180;
    Pitch45 = 45, "pitch_45", 0, 45, 0;
    Roll270Yaw225 = 46, "roll_270_yaw_225", 270, 0, 225;
    Roll270Yaw315 = 47, "roll_270_yaw_315", 270, 0, 315;
}

/// A board rotation name that is not in PX4's list (see [`BoardRotation::from_name`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct UnknownBoardRotation;

impl fmt::Display for UnknownBoardRotation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("not a PX4 board rotation name (e.g. none, yaw_90, roll_180_yaw_90, pitch_270)")
    }
}

impl BoardRotation {
    /// The rotation named `name` (PX4's name in lower case without the `ROTATION_` prefix:
    /// `none`, `yaw_90`, `roll_180_yaw_90`, `pitch_270`, …), or `UnknownBoardRotation`.
    /// The match is exact: no other case, no surrounding spaces.
    pub fn from_name(name: &str) -> Result<Self, UnknownBoardRotation> {
        Self::ALL
            .iter()
            .copied()
            .find(|r| r.name() == name)
            .ok_or(UnknownBoardRotation)
    }

    /// `true` when every angle is a multiple of 90°: R is a permutation of the axes with signs.
    #[must_use]
    pub const fn is_axis_aligned(self) -> bool {
        let (r, p, y) = self.angles_deg();
        r % 90 == 0 && p % 90 == 0 && y % 90 == 0
    }
}

impl FromStr for BoardRotation {
    type Err = UnknownBoardRotation;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::from_name(s)
    }
}

impl fmt::Display for BoardRotation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
