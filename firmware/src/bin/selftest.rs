//! The reference vectors on the target: every row through the textbook, Z-Y-X and ANO
//! extractions and back, for each math backend, against the host tests' bounds. Prints one
//! checksum per result family (compared bit for bit with the host by run.sh), then
//! `N passed, M failed`; exits with a failing semihosting status if M > 0 or on a panic.
#![no_std]
#![no_main]

use attitude_eval::reference::{check_row, Checksums, Tally};
use attitude_firmware::{for_each_backend, table, MACHINE};
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;

/// Failing rows printed per backend before going quiet.
const SHOW_FAILURES: u32 = 8;

#[entry]
fn main() -> ! {
    hprintln!(
        "attitude selftest on {}: {} reference rows",
        MACHINE,
        table::len()
    );
    let mut total = Tally::default();
    macro_rules! run_backend {
        ($backend:ty, $name:expr) => {{
            let mut sums = Checksums::default();
            let mut tally = Tally::default();
            for row in table::rows() {
                let failed = check_row::<$backend>(&row, &mut sums);
                tally.count(failed);
                if failed != 0 && tally.failed <= SHOW_FAILURES {
                    // Bit patterns, not decimals: exact, and no float formatting code in flash.
                    let [a, b, c, d] = row.q.map(f32::to_bits);
                    hprintln!(
                        "FAIL {} {} q bits {:08x} {:08x} {:08x} {:08x}: checks {:#06x}",
                        $name,
                        row.kind,
                        a,
                        b,
                        c,
                        d,
                        failed
                    );
                }
            }
            for (family, value) in sums.named() {
                hprintln!("checksum {} {} {:016x}", $name, family, value);
            }
            hprintln!(
                "{}: {} passed, {} failed (failed checks {:#06x})",
                $name,
                tally.passed,
                tally.failed,
                tally.failed_checks
            );
            total.passed += tally.passed;
            total.failed += tally.failed;
        }};
    }
    for_each_backend!(run_backend);
    hprintln!("{} passed, {} failed", total.passed, total.failed);
    attitude_firmware::exit(total.failed == 0)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    attitude_firmware::report_panic(info)
}
