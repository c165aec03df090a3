#!/usr/bin/env python3
"""Where a filter's heading error comes from, on recordings with a truth.

    cargo run --release --example broad -- --write-quaternions QDIR FILES
    python3 tools/heading_error.py QDIR FILES

For each recording (BROAD format, e.g. from `attitude-sim`) and the quaternions the `broad`
example wrote for it, the signed heading error h (degrees, BROAD's split of est ⊗ truth⁻¹,
movement samples only) is fitted by least squares, at 10 Hz, as

    h ≈ a + b·cos(yaw) + c·sin(yaw) + d·tilt_north + e·tilt_east

and the RMS of each part is printed. A part in cos/sin of the true yaw is a sensor-fixed field
left in the heading (hard iron the filter did not subtract: it turns with the sensor); a part
in the tilt about north is the inclination error reaching the heading through the dip (about
tan(dip) per degree); `a` is a constant bias of the heading, and what is left is everything
else (a start, a lag, a drifting gyro bias).
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import error_quaternion, load, load_written  # noqa: E402  (same directory)


def analyse(path, qdir):
    name, rate, data = load(path)
    est, why = load_written(qdir, name, "--write-quaternions", len(data))
    if est is None:
        return why
    ref = data[:, 9:13]
    keep = (data[:, 13] == 1) & np.all(np.isfinite(ref), axis=1) & np.all(np.isfinite(est), axis=1)
    step = max(1, int(round(rate / 10.0)))
    keep[np.arange(len(keep)) % step != 0] = False
    if keep.sum() < 10:
        return f"{name}: fewer than 10 scored samples"
    est, ref = est[keep], ref[keep] / np.linalg.norm(ref[keep], axis=1, keepdims=True)
    e = error_quaternion(est, ref)
    e *= np.where(e[:, :1] < 0, -1.0, 1.0)
    deg = 180.0 / math.pi
    h = 2.0 * np.arctan2(e[:, 3], e[:, 0]) * deg
    tilt_east, tilt_north = 2.0 * e[:, 1] * deg, 2.0 * e[:, 2] * deg
    w, x, y, z = ref.T
    yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    parts = {
        "constant": np.ones_like(h),
        "cos(yaw)": np.cos(yaw),
        "sin(yaw)": np.sin(yaw),
        "tilt north": tilt_north,
        "tilt east": tilt_east,
    }
    a = np.stack(list(parts.values()), axis=1)
    coef, *_ = np.linalg.lstsq(a, h, rcond=None)
    rms = lambda v: math.sqrt(float(np.mean(v * v)))
    fitted = {k: a[:, i] * coef[i] for i, k in enumerate(parts)}
    sensor_fixed = fitted["cos(yaw)"] + fitted["sin(yaw)"]
    tilt = fitted["tilt north"] + fitted["tilt east"]
    rest = h - a @ coef
    return (
        f"{name}: heading RMS {rms(h):.2f}°; constant {coef[0]:+.2f}°, sensor-fixed "
        f"{rms(sensor_fixed):.2f}° (amplitude {math.hypot(coef[1], coef[2]):.2f}°), tilt "
        f"{rms(tilt):.2f}° ({coef[3]:+.2f}·north {coef[4]:+.2f}·east), rest {rms(rest):.2f}°"
    )


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    qdir = sys.argv[1]
    for path in sys.argv[2:]:
        print(analyse(path, qdir))


if __name__ == "__main__":
    main()
