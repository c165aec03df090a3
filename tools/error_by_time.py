#!/usr/bin/env python3
"""When a filter's error happens, on recordings with a truth.

    cargo run --release --example broad -- --write-quaternions QDIR FILES
    python3 tools/error_by_time.py QDIR FILES [--window S] [--from S,S,...]

For each recording (BROAD format, e.g. from `attitude-sim`) and the quaternions the `broad`
example wrote for it, prints the heading and inclination RMSE (degrees, BROAD's split, movement
samples only) in consecutive windows of `--window` seconds (default 60), as `heading/inclination`;
then, over all recordings, the mean total, heading and inclination RMSE counting only the samples
from each time in `--from` on (default 0,60,120): how much of the mean is the start's.
"""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import error_quaternion, load, load_written  # noqa: E402  (same directory)


def split_deg(est, ref):
    """Per sample (total, heading, inclination) in degrees, BROAD's split of est ⊗ ref⁻¹."""
    e = error_quaternion(est, ref)
    w = np.minimum(np.abs(e[:, 0]), 1.0)
    total = 2.0 * np.arccos(w)
    with np.errstate(divide="ignore", invalid="ignore"):
        heading = np.where(e[:, 0] == 0, math.pi, 2.0 * np.arctan(np.abs(e[:, 3] / e[:, 0])))
    incl = 2.0 * np.arccos(np.minimum(np.sqrt(e[:, 0] ** 2 + e[:, 3] ** 2), 1.0))
    return np.degrees(total), np.degrees(heading), np.degrees(incl)


def rms(v):
    return math.sqrt(float(np.mean(v * v))) if len(v) else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("qdir")
    ap.add_argument("files", nargs="+")
    ap.add_argument("--window", type=float, default=60.0, help="window length, s")
    ap.add_argument("--from", dest="starts", default="0,60,120", help="comma-separated times, s")
    args = ap.parse_args()
    starts = [float(s) for s in args.starts.split(",")]
    sums = {t: [] for t in starts}
    for path in args.files:
        name, rate, data = load(path)
        est, why = load_written(args.qdir, name, "--write-quaternions", len(data))
        if est is None:
            print(why)
            continue
        ref = data[:, 9:13]
        keep = (data[:, 13] == 1) & np.all(np.isfinite(ref), axis=1)
        keep &= np.all(np.isfinite(est), axis=1)
        t = np.arange(len(data)) / rate
        total, heading, incl = split_deg(est[keep], ref[keep])
        t = t[keep]
        cells = []
        for w0 in np.arange(0.0, t[-1] if len(t) else 0.0, args.window):
            m = (t >= w0) & (t < w0 + args.window)
            if m.any():
                cells.append(f"{rms(heading[m]):5.1f}/{rms(incl[m]):4.1f}")
        print(f"{name:<28} " + " ".join(cells))
        for s in starts:
            m = t >= s
            sums[s].append((rms(total[m]), rms(heading[m]), rms(incl[m])))
    for s in starts:
        if sums[s]:
            a = np.array(sums[s])
            print(
                f"from {s:g} s, mean of {len(a)}: total {a[:, 0].mean():.2f} "
                f"heading {a[:, 1].mean():.2f} inclination {a[:, 2].mean():.2f}"
            )


if __name__ == "__main__":
    main()
