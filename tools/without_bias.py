#!/usr/bin/env python3
"""Copies of recordings with the gyro's bias taken out, from their exact truth: what a filter
could do if it knew the bias.

    python3 tools/without_bias.py OUTDIR FILES

For each recording (BROAD format with an exact truth, e.g. from `attitude-sim`), the body rate
is recovered from consecutive truth quaternions, the gyro's difference from it averaged over 2 s
(the bias, plus noise averaged away) is subtracted from the gyro, and the result is written to
OUTDIR under the same name, header kept. Run the `broad` example on the copies (for instance
with `--param bias_in_motion=0`, so that nothing is learned that is not there) to see what the
remaining error owes to the accelerometer, the magnetometer and the start alone.
"""

import gzip
import os
import sys

import numpy as np
from scipy.ndimage import uniform_filter1d

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import load  # noqa: E402  (same directory)


def product(a, b):
    w1, x1, y1, z1 = a.T
    w2, x2, y2, z2 = b.T
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        1,
    )


def true_bias(rate, data):
    """Per row, the gyro minus the body rate of the truth quaternions, averaged over 2 s (rad/s):
    the bias, its noise averaged away. `data` as `vqf_compare.load` gives it, truth complete."""
    q = data[:, 9:13] / np.linalg.norm(data[:, 9:13], axis=1, keepdims=True)
    dq = product(q[:-1] * np.array([1, -1, -1, -1]), q[1:])
    dq *= np.where(dq[:, :1] < 0, -1.0, 1.0)
    rate_body = np.vstack([2.0 * dq[:, 1:] * rate, 2.0 * dq[-1:, 1:] * rate])
    return uniform_filter1d(data[:, 0:3] - rate_body, size=int(2 * rate), axis=0, mode="nearest")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    for path in sys.argv[2:]:
        name, rate, data = load(path)
        if not np.all(np.isfinite(data[:, 9:13])) or not np.all(np.isfinite(data[:, 0:3])):
            print(f"{name}: rows without gyro or truth; this tool needs a complete truth")
            continue
        data[:, 0:3] -= true_bias(rate, data)
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rt") as f:
            header = [line for line in f if line.startswith("#") or line.startswith("gyr_x")]
        out = os.path.join(out_dir, os.path.basename(path))
        with (gzip.open if out.endswith(".gz") else open)(out, "wt") as f:
            f.writelines(header)
            np.savetxt(f, data, delimiter=",", fmt="%.9g")
        print(f"{name}: {out}")


if __name__ == "__main__":
    main()
