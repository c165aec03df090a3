#!/usr/bin/env python3
"""Turns criterion's results of `cargo bench --bench euler` into the README's host table.

Usage: python3 tools/bench_table.py [CRITERION_DIR]
CRITERION_DIR defaults to $CARGO_TARGET_DIR/criterion or target/criterion. Prints ns per call
(criterion's mean over the 1280-quaternion set / 1280) and, for the Z-Y-X task, the ratio of
each peer's time to each attitude backend's time (> 1: attitude is faster).
"""
import json
import os
import sys

N = 1280

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.environ.get("CARGO_TARGET_DIR", "target"), "criterion")


def ns(group, bench):
    p = os.path.join(root, group, bench, "new", "estimates.json")
    with open(p) as f:
        est = json.load(f)
    return est["mean"]["point_estimate"] / N, est["mean"]["confidence_interval"]


rows = []
for g in ("libm", "fast", "micromath"):
    for b in ("to_zyx_euler", "to_textbook_euler", "to_ano_euler", "from_zyx_euler",
              "normalize", "normalize_or_identity", "dcm_to_quaternion"):
        rows.append((g, b))
rows += [("common", "to_dcm"), ("common", "empty_loop")]
peers = ["glam_to_euler_zyx", "nalgebra_euler_angles", "quaternion_core_zyx",
         "micromath_to_euler", "plain_libm_zyx", "glam_normalize", "glam_vec4_try_normalize",
         "nalgebra_normalize",
         "glam_to_dcm", "glam_dcm_to_quaternion", "glam_from_euler_zyx"]
rows += [("peers", b) for b in peers]

print("| group | function | ns/call |")
print("|---|---|---|")
t = {}
for g, b in rows:
    try:
        v, _ = ns(g, b)
    except FileNotFoundError:
        continue
    t[(g, b)] = v
    print(f"| {g} | {b} | {v:.2f} |")

print()
print("Z-Y-X to_euler: peer time / attitude time (> 1 means attitude is faster)\n")
zyx_peers = peers[:5]
print("| peer | " + " | ".join(f"attitude {g}" for g in ("libm", "fast", "micromath")) + " |")
print("|---|---|---|---|")
for p in zyx_peers:
    if ("peers", p) not in t:
        continue
    cells = []
    for g in ("libm", "fast", "micromath"):
        a = t.get((g, "to_zyx_euler"))
        cells.append(f"{t[('peers', p)] / a:.2f}" if a else "-")
    print(f"| {p} | " + " | ".join(cells) + " |")
if ("peers", "glam_normalize") in t:
    print()
    for g in ("libm", "fast"):
        a = t.get((g, "normalize"))
        if a:
            print(f"normalize: glam Quat::normalize / attitude {g} = "
                  f"{t[('peers', 'glam_normalize')] / a:.2f}; glam Vec4::try_normalize / "
                  f"attitude {g} = {t.get(('peers', 'glam_vec4_try_normalize'), float('nan')) / a:.2f}")
