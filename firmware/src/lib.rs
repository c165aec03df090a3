//! Firmware harness for the `attitude` crate on QEMU's Cortex-M4F (`mps2-an386`) and
//! Cortex-M0 (`microbit`): the reference-vector self test, the link-time panic-freedom proof and
//! the instruction-count bench are the binaries in `src/bin/`; this library is what they share.
#![no_std]
#![deny(missing_docs)]

pub mod hot;
pub mod naive;
pub mod table;

/// Calls `$mac!(Backend, "name")` once per `attitude` math backend for `f32`. Adding a
/// backend to the self test, the panic proof and the bench is one line here (plus its
/// `Bounded` impl in `attitude_eval::reference` and one line in tests/robustness_firmware_parity.rs).
#[macro_export]
macro_rules! for_each_backend {
    ($mac:ident) => {
        $mac!(attitude::Libm, "libm");
        $mac!(attitude::Fast, "fast");
        $mac!(attitude::Micromath, "micromath");
    };
}

/// The QEMU machine this build is for (`mps2-an386` or `microbit`), chosen by build.rs.
pub const MACHINE: &str = env!("FIRMWARE_MACHINE");

/// Ends the QEMU run through semihosting with a passing or failing status.
pub fn exit(passed: bool) -> ! {
    cortex_m_semihosting::debug::exit(if passed {
        cortex_m_semihosting::debug::EXIT_SUCCESS
    } else {
        cortex_m_semihosting::debug::EXIT_FAILURE
    });
    #[allow(clippy::empty_loop)]
    loop {}
}

/// The body of the reporting binaries' panic handler: prints the panic, fails the run.
pub fn report_panic(info: &core::panic::PanicInfo) -> ! {
    cortex_m_semihosting::hprintln!("PANIC: {}", info);
    exit(false)
}
