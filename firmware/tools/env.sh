# Sourced by run.sh and bench.sh: where the firmware builds go and where the LLVM tools are.
FIRMWARE_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TARGET_DIR="${CARGO_TARGET_DIR:-$FIRMWARE_DIR/target}"
M4F=thumbv7em-none-eabihf
M0=thumbv6m-none-eabi
# QEMU runs are short (well under a second each); the timeout only catches a hang.
QEMU_TIMEOUT_S="${QEMU_TIMEOUT_S:-300}"
llvm_bin() {
    local host
    host="$(rustc -vV | sed -n 's/^host: //p')"
    echo "$(rustc --print sysroot)/lib/rustlib/$host/bin"
}
elf() { echo "$TARGET_DIR/$1/release/$2"; }
