//! The hardware square root of a single-precision VFP: `VSQRT.F32`, one correctly rounded
//! instruction, where `libm::sqrtf` runs about 50 integer instructions (stable Rust has no
//! `sqrt` in `core`, so it cannot reach the instruction otherwise). With the register transfers
//! that stable `asm!` needs on thumbv7em (see below) it is five instructions in all.
//!
//! Compiled only with the opt-in cargo feature `hw-sqrt` (which needs Rust 1.78, for
//! `cfg(target_abi)`), and used only on a hard-float ARM target (`target_abi = "eabihf"`: every
//! such target has a VFP, and VSQRT.F32 is in every VFP version, VFPv2 to FPv5); elsewhere
//! [`sqrtf`] is `libm::sqrtf`. IEEE 754 defines the square root as correctly rounded, so it
//! returns the same bits as `libm::sqrtf` for every non-NaN input (±0, subnormals, +∞; NaN for
//! negative input), which `firmware/run.sh` checks bit for bit on the emulated Cortex-M4F.
//! That is why enabling the feature changes no result, only speed.
//!
//! This module is the crate's only `unsafe` code.

/// √x, correctly rounded (IEEE 754): [`vsqrt`] on a hard-float ARM target, else `libm::sqrtf`.
#[inline(always)]
pub(crate) fn sqrtf(x: f32) -> f32 {
    #[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
    {
        vsqrt(x)
    }
    #[cfg(not(all(target_arch = "arm", target_abi = "eabihf")))]
    {
        libm::sqrtf(x)
    }
}

/// √x by `VSQRT.F32`.
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
#[inline(always)]
#[allow(unsafe_code)]
fn vsqrt(x: f32) -> f32 {
    let root_bits: u32;
    // Stable rustc (up to at least 1.95) does not let asm! name an S register on
    // thumbv7em-none-eabihf (its `sreg` class asks for a `vfp2` feature that target does not
    // list), so the operands travel in core registers and s0 is borrowed and restored.
    //
    // SAFETY: the block reads and writes only the named core registers and s0, which it puts
    // back before it ends; it touches no memory, no stack and no condition flags. VSQRT.F32,
    // like every float operation, only sets FPSCR's cumulative exception bits (VFP exception
    // traps are off by default, and not implemented on Cortex-M).
    unsafe {
        core::arch::asm!(
            "vmov {saved}, s0",
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {root}, s0",
            "vmov s0, {saved}",
            x = in(reg) x.to_bits(),
            saved = out(reg) _,
            root = lateout(reg) root_bits,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    f32::from_bits(root_bits)
}
