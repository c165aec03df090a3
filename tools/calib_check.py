#!/usr/bin/env python3
"""The magnetometer calibration against known distortions of BROAD trials: for each trial and
seed, distort the field (tools/distort_mag.py), calibrate it (the `calibrate` example), undo
it, and score the recommended filter (the `broad` example) on the original, the distorted
and the calibrated recording.

    python3 tools/calib_check.py [--seeds 1,2,3] [--seconds S] BROAD/*.csv.gz

One line per trial and seed: the offset error against the applied one (b) and against the
applied one plus the trial's own offset seen through A (A·b0 + b, b0 from calibrating the
undistorted trial), how far M·A is from a multiple of the identity (largest element of
(M·A)/c − I, percent; and of M·A·M0⁻¹, M0 the undistorted trial's own fit), and the filter's
total RMSE on the original, the original through its own calibration, the distorted and the
calibrated recording (delta: calibrated minus own-calibrated). Pure Python.
"""

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "tools"))
import distort_mag  # noqa: E402


def run(cmd):
    p = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def calibrate(cmd, path, seconds):
    args = cmd + (["--seconds", str(seconds)] if seconds else []) + [path]
    rc, out, err = run(args)
    line = next((l for l in out.splitlines() if l.startswith("mag ")), None)
    if rc != 0 or line is None:
        return None, err.strip().splitlines()[-1] if err.strip() else "exit %d" % rc
    return line, None


def total(cmd, path):
    rc, out, err = run(cmd + [path])
    m = re.search(r"total=([0-9.]+)", out)
    if not m:
        sys.exit("calib_check.py: broad gave no score for %s: %s" % (path, err))
    return float(m.group(1))


def inverse(m):
    c = [[m[(i + 1) % 3][(j + 1) % 3] * m[(i + 2) % 3][(j + 2) % 3]
          - m[(i + 1) % 3][(j + 2) % 3] * m[(i + 2) % 3][(j + 1) % 3] for j in range(3)] for i in range(3)]
    det = sum(m[0][j] * c[0][j] for j in range(3))
    return [[c[j][i] / det for j in range(3)] for i in range(3)]


def off_identity_pct(m, a):
    p = distort_mag.matmul(m, a)
    c = (p[0][0] + p[1][1] + p[2][2]) / 3.0
    return 100.0 * max(abs(p[i][j] / c - (1.0 if i == j else 0.0)) for i in range(3) for j in range(3))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--seconds", type=float, default=None)
    ap.add_argument("--calibrate", default="cargo run --release --quiet --example calibrate --")
    ap.add_argument("--broad", default="cargo run --release --quiet --example broad --")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    cal_cmd, broad_cmd = args.calibrate.split(), args.broad.split()
    worst = [0.0, 0.0, 0.0, 0.0]
    tmp = tempfile.mkdtemp(prefix="calib_check_")
    for path in args.files:
        name = os.path.basename(path).split(".")[0]
        line0, why = calibrate(cal_cmd, path, args.seconds)
        if line0 is None:
            print("%s refused: %s" % (name, why))
            continue
        b0, m0 = distort_mag.parse_line(line0)
        t_orig = total(broad_cmd, path)
        own_dir = os.path.join(tmp, "own")
        os.makedirs(own_dir, exist_ok=True)
        opath = os.path.join(own_dir, os.path.basename(path))
        distort_mag.rewrite(path, opath, lambda m: [sum(m0[i][k] * (m[k] - b0[k]) for k in range(3)) for i in range(3)])
        t_own = total(broad_cmd, opath)
        for seed in [int(s) for s in args.seeds.split(",")]:
            # The same name in another folder, so the filter's figures line up by trial.
            d_dir = os.path.join(tmp, "d%d" % seed)
            c_dir = os.path.join(tmp, "c%d" % seed)
            os.makedirs(d_dir, exist_ok=True)
            os.makedirs(c_dir, exist_ok=True)
            dpath = os.path.join(d_dir, os.path.basename(path))
            cpath = os.path.join(c_dir, os.path.basename(path))
            a, b = distort_mag.distortion(seed, 50.0)
            distort_mag.rewrite(path, dpath, lambda m: [sum(a[i][k] * m[k] for k in range(3)) + b[i] for i in range(3)])
            line, why = calibrate(cal_cmd, dpath, args.seconds)
            if line is None:
                print("%s seed=%d refused: %s" % (name, seed, why))
                continue
            bf, mf = distort_mag.parse_line(line)
            expect = [sum(a[i][k] * b0[k] for k in range(3)) + b[i] for i in range(3)]
            e_b = math.dist(bf, b)
            e_b0 = math.dist(bf, expect)
            e_m = off_identity_pct(mf, a)
            # The trial's own field is not perfectly round either (its fit M0 is ~1 % off I):
            # M·A should equal c·M0, so compare M·A·M0⁻¹ with the identity too.
            e_m0 = off_identity_pct(distort_mag.matmul(mf, a), inverse(m0))
            distort_mag.rewrite(dpath, cpath, lambda m: [sum(mf[i][k] * (m[k] - bf[k]) for k in range(3)) for i in range(3)])
            t_dist = total(broad_cmd, dpath)
            t_cal = total(broad_cmd, cpath)
            worst = [max(worst[0], e_b0), max(worst[1], e_m), max(worst[2], e_m0),
                     max(worst[3], abs(t_cal - t_own))]
            print("%s seed=%d offset_err_ut=%.3f offset_err_vs_own_ut=%.3f ma_off_identity_pct=%.3f "
                  "ma_vs_own_pct=%.3f total_deg original=%.2f own_calibrated=%.2f distorted=%.2f "
                  "calibrated=%.2f delta_vs_own=%.2f"
                  % (name, seed, e_b, e_b0, e_m, e_m0, t_orig, t_own, t_dist, t_cal, t_cal - t_own))
    print("worst offset_err_vs_own_ut=%.3f ma_off_identity_pct=%.3f ma_vs_own_pct=%.3f "
          "|delta_vs_own_deg|=%.2f" % tuple(worst))


if __name__ == "__main__":
    main()
