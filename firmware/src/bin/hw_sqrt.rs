//! The `hw-sqrt` feature on the target: `Libm`'s f32 square root (then `VSQRT.F32`) against
//! `libm::sqrtf` (the correctly rounded integer routine it replaces), bit for bit, over every
//! 4093rd bit pattern of all 2^32 (each sign, exponent and NaN payload range), every 7th
//! subnormal of each sign, and the special values. Results that are NaN must be NaN on both
//! sides (IEEE 754 leaves the payload open; the count of identical NaN bits is printed too).
//! Prints `hw-sqrt: N inputs, M differ`; exits with a failing status if M > 0.
#![no_std]
#![no_main]

use attitude::{Libm, Math};
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;

#[derive(Default)]
struct Tally {
    inputs: u32,
    differ: u32,
    nan: u32,
    nan_bits_equal: u32,
}

impl Tally {
    fn check(&mut self, bits: u32) {
        let x = f32::from_bits(core::hint::black_box(bits));
        let hw = <Libm as Math<f32>>::sqrt(x);
        let soft = libm::sqrtf(x);
        self.inputs += 1;
        let same = if soft.is_nan() {
            self.nan += 1;
            self.nan_bits_equal += u32::from(hw.to_bits() == soft.to_bits());
            hw.is_nan()
        } else {
            hw.to_bits() == soft.to_bits()
        };
        if !same {
            self.differ += 1;
            if self.differ <= 8 {
                hprintln!(
                    "DIFF x {:08x}: hw {:08x}, libm {:08x}",
                    bits,
                    hw.to_bits(),
                    soft.to_bits()
                );
            }
        }
    }
}

#[entry]
fn main() -> ! {
    let mut t = Tally::default();
    let mut bits = 0u32;
    loop {
        t.check(bits);
        match bits.checked_add(4093) {
            Some(next) => bits = next,
            None => break,
        }
    }
    for sign in [0, 0x8000_0000u32] {
        for m in (1..0x80_0000u32).step_by(7) {
            t.check(sign | m);
        }
    }
    let specials = [
        0.0f32,
        -0.0,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        -f32::NAN,
        f32::MIN_POSITIVE,
        f32::MAX,
        f32::EPSILON,
        1.0,
        2.0,
        4.0,
        0.25,
        -1.0,
    ];
    for x in specials {
        for delta in [-1i32, 0, 1] {
            t.check(x.to_bits().wrapping_add_signed(delta));
        }
    }
    // A signalling NaN and the largest subnormal.
    t.check(0x7f80_0001);
    t.check(0x007f_ffff);
    hprintln!(
        "hw-sqrt: {} inputs, {} differ ({} NaN results, {} of them with identical bits)",
        t.inputs,
        t.differ,
        t.nan,
        t.nan_bits_equal
    );
    attitude_firmware::exit(t.differ == 0)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    attitude_firmware::report_panic(info)
}
