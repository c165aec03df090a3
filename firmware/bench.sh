#!/usr/bin/env bash
# Instructions per call (QEMU -icount shift=0, SysTick, net of an empty call through the same
# loop) and flash bytes (every function reachable from the call, shared code included) of the
# crate's hot functions on the Cortex-M4F (mps2-an386) and the Cortex-M0 (microbit), printed as
# a markdown table. Needs what run.sh installs (qemu-system-arm, the two rustup targets,
# llvm-tools, python3); run.sh calls this script too.
set -euo pipefail
source "$(dirname "$0")/tools/env.sh"
cd "$FIRMWARE_DIR"
LLVM="$(llvm_bin)"
OUT="$TARGET_DIR/bench-out"
mkdir -p "$OUT"

for t in "$M4F" "$M0"; do
    cargo build --quiet --release --bin bench --target "$t"
    timeout "$QEMU_TIMEOUT_S" cargo run --quiet --release --bin bench --target "$t" >"$OUT/bench-$t.log"
    grep -q '^bench done' "$OUT/bench-$t.log"
    python3 tools/callgraph.py "$LLVM/llvm-objdump" "$LLVM/llvm-nm" "$(elf "$t" bench)" >"$OUT/callgraph-$t.tsv"
done

echo
grep '^calibration' "$OUT/bench-$M4F.log" "$OUT/bench-$M0.log" | sed 's/^.*calibration /SysTick calibration: /'
echo
python3 tools/table.py "$OUT/bench-$M4F.log" "$OUT/bench-$M0.log" "$OUT/callgraph-$M4F.tsv" "$OUT/callgraph-$M0.tsv"
