#!/usr/bin/env bash
# Everything on the emulated targets, from a fresh machine; exits non-zero on any failure.
#   1. installs qemu-system-arm and python3 with apt when missing, the two rustup targets and
#      llvm-tools;
#   2. runs the reference vectors on the Cortex-M4F (mps2-an386) and the Cortex-M0 (microbit),
#      each printing `N passed, M failed`, and compares their result checksums bit for bit
#      with the host's (tests/robustness_firmware_parity.rs);
#   3. the link-time panic-freedom proof on both targets, and its negative control (a build with
#      a deliberate panic must fail to link);
#   4. the soft-double check: no f64 emulation routine reachable from the f32 to_euler orders,
#      normalization and the DCM on the M4F, nor from from_euler with the f32-only backends
#      (and the checker must find the one in a naive `libm::asinf` port, so it cannot pass
#      vacuously);
#   5. the `hw-sqrt` feature: VSQRT.F32 gives libm::sqrtf's bits on the M4F (src/bin/hw_sqrt.rs);
#   6. the recommended filter (DecoupledFilter, f32, default backend) over 7 s of a BROAD trial
#      on the M4F (src/bin/broad.rs): its RMSE must equal the host's within 0.01°
#      (tests/broad_firmware_slice.rs);
#   7. bench.sh: the instruction-count and size table.
set -euo pipefail
source "$(dirname "$0")/tools/env.sh"
cd "$FIRMWARE_DIR"
step() { printf '\n== firmware: %s\n' "$*"; }

step "setup"
missing=()
command -v qemu-system-arm >/dev/null || missing+=(qemu-system-arm)
command -v python3 >/dev/null || missing+=(python3)
if ((${#missing[@]})); then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
rustup target add "$M4F" "$M0" >/dev/null
rustup component add llvm-tools >/dev/null
LLVM="$(llvm_bin)"
qemu-system-arm --version | head -n 1

step "build (release)"
for t in "$M4F" "$M0"; do
    cargo build --quiet --release --bin selftest --bin bench --target "$t"
    "$LLVM/llvm-size" "$(elf "$t" selftest)" | sed "s|$TARGET_DIR/||"
done

step "reference vectors on the targets"
logs=()
for t in "$M4F" "$M0"; do
    log="$TARGET_DIR/selftest-$t.log"
    status=0
    timeout "$QEMU_TIMEOUT_S" cargo run --quiet --release --bin selftest --target "$t" >"$log" || status=$?
    grep -v '^checksum' "$log"
    if [ "$status" -ne 0 ]; then
        echo "selftest on $t exited with status $status" >&2
        exit 1
    fi
    grep -Eq '^[0-9]+ passed, 0 failed$' "$log"
    logs+=("$log")
done

step "target results equal the host's bit for bit"
parity_log="$TARGET_DIR/parity.log"
(cd .. && ATTITUDE_TARGET_LOGS="$(IFS=:; echo "${logs[*]}")" \
    cargo test --quiet --test robustness_firmware_parity -- --nocapture) >"$parity_log" 2>&1 ||
    { cat "$parity_log"; echo "host/target parity test failed" >&2; exit 1; }
grep -E 'checksums equal|by design|^test result' "$parity_log"

step "panic freedom (link-time proof)"
for t in "$M4F" "$M0"; do
    cargo build --quiet --release --bin proof --target "$t"
    timeout "$QEMU_TIMEOUT_S" cargo run --quiet --release --bin proof --target "$t"
    echo "$t: proof links (no panic path reachable) and runs"
    control="$TARGET_DIR/proof-control-$t.log"
    if cargo build --quiet --release --bin proof --target "$t" --features deliberate-panic >"$control" 2>&1; then
        echo "negative control linked on $t: the proof is vacuous" >&2
        exit 1
    fi
    grep -q 'undefined symbol: attitude_panic_path_reachable' "$control"
    echo "$t: negative control (deliberate panic) fails to link, as it must"
    # Leave the real proof binary in place for the checks below.
    cargo build --quiet --release --bin proof --target "$t"
done

step "soft-double check on the Cortex-M4F"
graph="$TARGET_DIR/callgraph-proof-$M4F.tsv"
python3 tools/callgraph.py "$LLVM/llvm-objdump" "$LLVM/llvm-nm" "$(elf "$M4F" proof)" >"$graph"
# Every f32 root must be clean: the to_euler orders, normalization, the DCM both ways, the
# filters, integration and initialization, with every backend. Reported, not failed: whatever
# reaches `libm::sincosf` (it works in f64) with the libm backend — from_euler, the
# exponential map (from_rotation_vector, the decoupled filter's large-step fallback) and slerp.
must_be_clean() { # function backend
    case "$1/$2" in
        */*/f64) return 1 ;;
        from_*/libm | decoupled_update/libm | slerp/libm) return 1 ;;
        "all f32 hot functions"/*) return 1 ;;
        *) return 0 ;;
    esac
}
fail=0
while IFS=$'\t' read -r fn backend own inclusive soft root; do
    [ "$root" = "-" ] && continue
    if must_be_clean "$fn" "$backend"; then
        if [ "$soft" != "-" ]; then
            echo "FAIL $fn ($backend) links soft-double routines: $soft" >&2
            fail=1
        else
            echo "ok   $fn ($backend): no soft-double routine reachable"
        fi
    elif [[ "$backend" == */f64 ]]; then
        : # f64 on a single-precision FPU is soft-double by nature
    elif [ "$soft" != "-" ]; then
        echo "note $fn ($backend) links soft-double routines (reported, not failed): $soft"
    else
        echo "ok   $fn ($backend): no soft-double routine reachable (not required)"
    fi
done <"$graph"
[ "$fail" -eq 0 ]
# Negative control: the checker must see the f64 inside libm::asinf.
python3 tools/callgraph.py "$LLVM/llvm-objdump" "$LLVM/llvm-nm" "$(elf "$M4F" bench)" |
    awk -F'\t' '$1 == "naive_ano_asinf" && $5 ~ /__aeabi_d/ { found = 1 } END { exit !found }'
echo "negative control: the checker finds soft-double in the naive libm::asinf port"

step "hw-sqrt: VSQRT.F32 against libm::sqrtf, bit for bit (Cortex-M4F)"
cargo build --quiet --release --bin hw_sqrt --features hw-sqrt --target "$M4F"
# Not vacuous: the build must contain the instruction it claims to check.
# (grep -c reads to the end: grep -q would stop early and fail the pipe under pipefail.)
vsqrt_count="$("$LLVM/llvm-objdump" -d "$(elf "$M4F" hw_sqrt)" | grep -c 'vsqrt.f32' || true)"
[ "$vsqrt_count" -gt 0 ] || { echo "hw_sqrt build contains no vsqrt.f32" >&2; exit 1; }
echo "the hw_sqrt build contains $vsqrt_count vsqrt.f32 instructions"
hw_log="$TARGET_DIR/hw-sqrt-$M4F.log"
timeout "$QEMU_TIMEOUT_S" cargo run --quiet --release --bin hw_sqrt --features hw-sqrt --target "$M4F" >"$hw_log" ||
    { cat "$hw_log"; echo "hw-sqrt check failed" >&2; exit 1; }
cat "$hw_log"
grep -Eq '^hw-sqrt: [0-9]+ inputs, 0 differ' "$hw_log"

step "the recommended filter on a BROAD slice (Cortex-M4F) against the host"
broad_log="$TARGET_DIR/broad-$M4F.log"
cargo build --quiet --release --bin broad --target "$M4F"
timeout "$QEMU_TIMEOUT_S" cargo run --quiet --release --bin broad --target "$M4F" >"$broad_log" ||
    { cat "$broad_log"; echo "filter run on the target failed" >&2; exit 1; }
cat "$broad_log"
broad_host_log="$TARGET_DIR/broad-host.log"
(cd .. && ATTITUDE_BROAD_TARGET_LOG="$broad_log" \
    cargo test --quiet --test broad_firmware_slice -- --nocapture) >"$broad_host_log" 2>&1 ||
    { cat "$broad_host_log"; echo "target and host filter RMSE differ" >&2; exit 1; }
grep -E '^host f32|difference|agree' "$broad_host_log"

step "instruction counts and sizes (bench.sh)"
./bench.sh

echo
echo "firmware: all checks passed"
