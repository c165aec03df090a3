#!/usr/bin/env python3
"""How fast a recording's slow horizontal acceleration turns in the sensor, from its truth.

    python3 tools/acceleration_in_sensor.py FILES [--mean S] [--from S]

For each recording with an exact truth (BROAD format, e.g. from `attitude-sim`): the
accelerometer turned into ENU by the true attitude, less gravity, averaged over `--mean` seconds
(default 10: what outlasts the inclination's low-pass), gives the slow horizontal acceleration.
Printed, from `--from` seconds on (default 60): its RMS, the rate at which its direction turns
in ENU, the rate of the sensor's yaw, and their difference, the rate at which it turns in the
sensor. A slow acceleration that turns in the sensor much slower than the bias learner's time
constant looks to it like a tilt drifting with a bias (`docs/estimation.md`, "What limits the
flights and the cars").
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ideal_lowpass import rotate_to_enu  # noqa: E402  (same directory)
from vqf_compare import load  # noqa: E402

G_M_S2 = 9.81


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--mean", type=float, default=10.0, help="averaging window, s")
    ap.add_argument("--from", dest="start", type=float, default=60.0, help="first second")
    args = ap.parse_args()
    for path in args.files:
        name, rate, data = load(path)
        q = data[:, 9:13]
        ok = np.all(np.isfinite(q), axis=1) & np.all(np.isfinite(data[:, 3:6]), axis=1)
        if not ok.any():
            print(f"{name}: no sample with a truth")
            continue
        t = np.arange(len(data))[ok] / rate
        acc = rotate_to_enu(q[ok], data[ok, 3:6])
        acc[:, 2] -= G_M_S2
        x_enu = rotate_to_enu(q[ok], np.tile([1.0, 0.0, 0.0], (ok.sum(), 1)))
        # A running mean over the window, by cumulative sums.
        n = max(1, int(round(args.mean * rate)))
        c = np.cumsum(np.vstack([np.zeros((1, 3)), acc]), axis=0)
        slow = (c[n:] - c[:-n]) / n
        ts = t[n - 1:]
        keep = ts >= args.start
        if keep.sum() < 2:
            print(f"{name}: shorter than --from + --mean")
            continue
        slow, ts = slow[keep], ts[keep]
        yaw = np.unwrap(np.arctan2(x_enu[n - 1:, 1][keep], x_enu[n - 1:, 0][keep]))
        direction = np.unwrap(np.arctan2(slow[:, 1], slow[:, 0]))
        span = ts[-1] - ts[0]
        rms = np.sqrt(np.mean(slow[:, 0] ** 2 + slow[:, 1] ** 2))
        turn = np.degrees((direction[-1] - direction[0]) / span)
        yaw_rate = np.degrees((yaw[-1] - yaw[0]) / span)
        print(
            f"{name}: slow horizontal acceleration {rms:.2f} m/s² RMS, turning {turn:+.2f} °/s "
            f"in ENU, yaw {yaw_rate:+.2f} °/s, in the sensor {turn - yaw_rate:+.2f} °/s"
        )


if __name__ == "__main__":
    main()
