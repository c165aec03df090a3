#!/usr/bin/env bash
# Deterministic instruction counts per call on the host, under valgrind's callgrind.
#
# Usage: tools/callgrind.sh [function ...]   (default: every function `instr_count list` names)
# Builds peers/examples/instr_count in release, runs each function over the 1280-quaternion bench
# set R1 and R2 times, and prints (Ir(R2) − Ir(R1)) / ((R2 − R1) · 1280): start-up and input
# generation cancel exactly. The loop's own cost is the `empty_loop` row; the last column
# subtracts it.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
cargo build --release -p attitude-peers --example instr_count >&2
bin="${CARGO_TARGET_DIR:-target}/release/examples/instr_count"
R1=2
R2=6
N=1280
ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 \
        | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_call() {
    local a b
    a=$(ir "$1" $R1)
    b=$(ir "$1" $R2)
    echo "scale=2; ($b - $a) / (($R2 - $R1) * $N)" | bc
}
if [ $# -gt 0 ]; then fns=("$@"); else mapfile -t fns < <("$bin" list); fi
empty=$(per_call empty_loop)
echo "| function | instructions/call | minus empty loop ($empty) |"
echo "|---|---|---|"
for f in "${fns[@]}"; do
    v=$(per_call "$f")
    echo "| $f | $v | $(echo "$v - $empty" | bc) |"
done
