//! The recommended filter on the target: `DecoupledFilter` (f32, default backend) over the BROAD
//! slice that build.rs packs (`attitude_eval::slice`), scored with BROAD's metric. Prints
//! `broad slice rmse_deg total T heading H inclination I`; run.sh compares it with the host's
//! run of the same samples (tests/broad_firmware_slice.rs) and fails beyond 0.01°.
#![no_std]
#![no_main]

use attitude_eval::sample::Sample;
use attitude_eval::slice::{SAMPLES, SAMPLE_BYTES};
use attitude_eval::slice_run;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;

static SLICE: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/broad_slice.bin"));

#[entry]
fn main() -> ! {
    let (dt, body) = SLICE.split_at(4);
    let dt_s = f32::from_le_bytes([dt[0], dt[1], dt[2], dt[3]]);
    let samples = body.chunks_exact(SAMPLE_BYTES).filter_map(|c| {
        let bytes: &[u8; SAMPLE_BYTES] = c.try_into().ok()?;
        Some(Sample::from_bytes(bytes))
    });
    let ok = match slice_run::rmse(samples, dt_s) {
        Some(r) => {
            hprintln!(
                "broad slice rmse_deg total {} heading {} inclination {} ({} samples)",
                r.total_deg,
                r.heading_deg,
                r.inclination_deg,
                SAMPLES
            );
            true
        }
        None => {
            hprintln!("broad slice: nothing scored");
            false
        }
    };
    attitude_firmware::exit(ok)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    attitude_firmware::report_panic(info)
}
