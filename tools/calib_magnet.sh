#!/usr/bin/env bash
# The attached-magnet trials of BROAD (33: 2 cm, 35: 4 cm) calibrated from their own rotation
# with the magnet on, and three filters scored on them as recorded, with the magnet phase
# calibrated, and with the fit applied to the whole trial (docs/calibration.md).
#
#     bash tools/calib_magnet.sh BROAD
#
# BROAD is the folder of the converted trials. The magnet phase (42.5–98.5 s for 33, 43–99.5 s
# for 35) is where the field lies on the magnet's ellipsoid rather than Earth's; the fit uses
# 44–98 s, where the sensor turns with the magnet on.
set -euo pipefail
BROAD="${1:?usage: tools/calib_magnet.sh BROAD_DIR}"
cd "$(dirname "$0")/.."
cargo build --quiet --release --example calibrate --example broad
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
mkdir -p "$OUT/phase" "$OUT/whole"
for spec in "33 42.5 98.5" "35 43 99.5"; do
    read -r trial from to <<<"$spec"
    file="$(ls "$BROAD/${trial}"_*.csv.gz)"
    name="$(basename "$file")"
    line="$(target/release/examples/calibrate --start 44 --seconds 54 "$file")"
    echo "$trial $line"
    python3 tools/distort_mag.py apply --line "$line" --from-s "$from" --to-s "$to" "$file" "$OUT/phase/$name"
    python3 tools/distort_mag.py apply --line "$line" "$file" "$OUT/whole/$name"
    for filter in decoupled madgwick mahony; do
        for variant in as_recorded magnet_phase_calibrated whole_trial_calibrated; do
            case $variant in
                as_recorded) f="$file" ;;
                magnet_phase_calibrated) f="$OUT/phase/$name" ;;
                *) f="$OUT/whole/$name" ;;
            esac
            score="$(target/release/examples/broad --filter "$filter" "$f" | head -1)"
            echo "$trial $filter $variant ${score#* * }"
        done
    done
done
