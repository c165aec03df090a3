#!/usr/bin/env python3
"""How far a filter's gyro bias estimate is from the true bias, on recordings with an exact truth.

    cargo run --release --example broad -- --write-bias BDIR FILES
    python3 tools/bias_error.py BDIR FILES [--every S]

For each recording (e.g. from `attitude-sim`) and the bias estimates the `broad` example wrote
for it, the true bias is the gyro minus the truth's body rate averaged over 2 s (as
`tools/without_bias.py` takes it out); prints the RMS error per axis (°/s) over 0–60 s, 60–300 s
and from 300 s on. With `--every S`, also the estimate and the true bias every S seconds.
"""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import load, load_written  # noqa: E402  (same directory)
from without_bias import true_bias  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("bdir")
    ap.add_argument("files", nargs="+")
    ap.add_argument("--every", type=float, default=0.0, help="print the estimate every S s")
    args = ap.parse_args()
    deg = 180.0 / math.pi
    for path in args.files:
        name, rate, data = load(path)
        est, why = load_written(args.bdir, name, "--write-bias", len(data))
        if est is None:
            print(why)
            continue
        if not np.all(np.isfinite(data[:, [0, 1, 2, 9, 10, 11, 12]])):
            print(f"{name}: an incomplete truth (gyro or attitude cells missing)")
            continue
        err = (est - true_bias(rate, data)) * deg
        t = np.arange(len(data)) / rate
        cells = []
        for lo, hi in ((0.0, 60.0), (60.0, 300.0), (300.0, math.inf)):
            m = (t >= lo) & (t < hi)
            if m.any():
                rms = np.sqrt(np.mean(err[m] ** 2, axis=0))
                cells.append(f"{lo:g}–{hi:g} s [{rms[0]:.3f} {rms[1]:.3f} {rms[2]:.3f}]")
        print(f"{name}: bias error RMS °/s " + ", ".join(cells))
        if args.every > 0:
            truth = true_bias(rate, data) * deg
            step = max(1, int(round(args.every * rate)))
            for i in range(0, len(data), step):
                e, b = est[i] * deg, truth[i]
                print(f"  t={t[i]:7.1f} s estimate [{e[0]:+.3f} {e[1]:+.3f} {e[2]:+.3f}] "
                      f"true [{b[0]:+.3f} {b[1]:+.3f} {b[2]:+.3f}] °/s")


if __name__ == "__main__":
    main()
