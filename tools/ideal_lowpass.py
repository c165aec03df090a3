#!/usr/bin/env python3
"""The inclination an ideal low-pass of the accelerometer would give, on recordings with a truth.

    python3 tools/ideal_lowpass.py FILES [--tau S,S,...] [--from S]

For each recording (BROAD format with an exact truth, e.g. from `attitude-sim`), the
accelerometer is turned into ENU with the *true* attitude (no gyro drift, no bias) and low-passed
by two equal first-order stages of τ/2 each, as `DecoupledFilter`'s inclination does in its gyro
frame; the RMS angle between that low-pass and the vertical, over the movement samples from
`--from` seconds on (default 120: after the start), is what the linear accelerations alone leave
at that τ. A real filter adds the tilt its gyro drift leaves, about τ·ε for a bias error ε.
"""

import argparse
import os
import sys

import numpy as np
from scipy.signal import lfilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import load  # noqa: E402  (same directory)


def rotate_to_enu(q, v):
    """Rows of v (sensor frame) turned by the rows of q (sensor to ENU, scalar first)."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    r = np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        1,
    )
    return np.einsum("nij,nj->ni", r, v)


def stage(x, k):
    """One first-order low-pass stage of gain k per sample, started at the first row."""
    return lfilter([k], [1.0, -(1.0 - k)], x, axis=0, zi=np.outer([1.0 - k], x[0]))[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--tau", default="3,10,20,40", help="comma-separated time constants, s")
    ap.add_argument("--from", dest="start", type=float, default=120.0, help="first scored time, s")
    args = ap.parse_args()
    taus = [float(t) for t in args.tau.split(",")]
    for path in args.files:
        name, rate, data = load(path)
        ok = np.all(np.isfinite(data[:, 3:6]), axis=1) & np.all(np.isfinite(data[:, 9:13]), axis=1)
        if not ok.all():
            print(f"{name}: rows without accelerometer or truth; this tool needs a complete truth")
            continue
        acc = rotate_to_enu(data[:, 9:13], data[:, 3:6])
        scored = (data[:, 13] == 1) & (np.arange(len(data)) / rate >= args.start)
        cells = []
        for tau in taus:
            k = 1.0 / (1.0 + rate * tau / 2.0)
            lp = stage(stage(acc, k), k)
            tilt = np.degrees(np.arctan2(np.hypot(lp[:, 0], lp[:, 1]), lp[:, 2]))[scored]
            cells.append(f"τ={tau:g} s {np.sqrt(np.mean(tilt**2)):.2f}")
        print(f"{name:<28} " + "  ".join(cells))


if __name__ == "__main__":
    main()
