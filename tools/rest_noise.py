#!/usr/bin/env python3
"""How far the gyro's 0.5 s low-pass strays from its mean during rests, per recording.

The bound of `REST_DRIFT_DIVISOR` (`src/ahrs/decoupled/rest.rs`, `rest_gyro_rad_s`/8 =
0.25 °/s) must lie well above this noise, or true rest samples would be refused. Rests are
found as the filter finds them, with its defaults: for 1.5 s without a break the gyro and the
accelerometer stay within 2 °/s and 0.5 m/s² of their 0.5 s low-passes, and the gyro's
low-pass itself stays under 2 °/s. From 0.5 s after each rest is declared (where the gate
starts) to 2 s before its end (those 2 s hold the onset of the motion that ends it), the
distance of the low-pass from the mean of the rest's first 0.5 s is taken; the line per
recording gives its 99th percentile and maximum in °/s, over the rests long enough to leave
at least 1 s past their declaration.

    python3 tools/rest_noise.py FILE.csv.gz...   (BROAD trials or attitude-sim recordings)
"""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import load  # noqa: E402  (same directory)

TAU_S = 0.5
REST_GYRO_RAD_S = math.radians(2.0)
REST_ACC_M_S2 = 0.5
REST_MIN_S = 1.5
# The last seconds of a detected rest are left out: they hold the onset of the motion that
# ends it (a slow start takes up to 2 s to trip the detector), which is what the bound is for.
TAIL_S = 2.0


def lowpass(x, k):
    y = np.empty_like(x)
    y[0] = x[0]
    for i in range(1, len(x)):
        y[i] = y[i - 1] + k * (x[i] - y[i - 1])
    return y


def rests(still, n_min):
    """(declared, end) sample indices of every rest: `still` for `n_min` samples, then on."""
    out, run = [], 0
    for i, s in enumerate(still):
        run = run + 1 if s else 0
        if run == n_min:
            start = i
        if run >= n_min and (i + 1 == len(still) or not still[i + 1]):
            out.append((start, i + 1))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    deg = 180.0 / math.pi
    for path in args.files:
        name, rate, data = load(path)
        dt = 1.0 / rate
        k = 2.0 * dt / (1.0 + 2.0 * dt)  # the filter's dt/(τ + dt), τ = 0.5 s
        gyro, acc = data[:, 0:3], data[:, 3:6]
        ok = np.all(np.isfinite(data[:, 0:6]), axis=1)
        gyro, acc = gyro[ok], acc[ok]
        g_lp, a_lp = lowpass(gyro, k), lowpass(acc, k)
        still = (
            (np.linalg.norm(g_lp, axis=1) < REST_GYRO_RAD_S)
            & (np.linalg.norm(gyro - g_lp, axis=1) < REST_GYRO_RAD_S)
            & (np.linalg.norm(acc - a_lp, axis=1) < REST_ACC_M_S2)
        )
        n_tau = int(round(TAU_S * rate))
        n_tail = int(round(TAIL_S * rate))
        devs = []
        count = 0
        for lo, hi in rests(still, int(round(REST_MIN_S * rate))):
            hi -= n_tail
            if hi - lo < 2 * n_tau:
                continue
            count += 1
            mean = g_lp[lo : lo + n_tau].mean(axis=0)
            devs.append(np.linalg.norm(g_lp[lo + n_tau : hi] - mean, axis=1))
        if not devs:
            print(f"{name}: no rest long enough (1 s past its declaration, 2 s before its end)")
            continue
        d = np.concatenate(devs) * deg
        print(
            f"{name}: {count} rests, low-pass from the rest's early mean: "
            f"99th percentile {np.percentile(d, 99):.3f} °/s, max {d.max():.3f} °/s"
        )


if __name__ == "__main__":
    main()
