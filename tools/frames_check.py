#!/usr/bin/env python3
"""The same trial in another convention and mounting gives the same attitude.

    python3 tools/frames_check.py [--frames ned-frd,nwu-flu] [--mountings yaw_45,roll_180_yaw_90] FILES

For each BROAD trial: the broad judge's default run, then for every frame x mounting the file
rewritten by tools/broad_relabel.py and run with `--frame F --mounting M`. Prints, per case, the
difference of the total RMSE and the largest angle between the written quaternions (relabelled
back to ENU/RFU) and the default run's, and whether they are equal to the last bit; then the
worst per frame x mounting. Needs numpy.
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Written quaternions are body relative to the navigation frame of --frame; back to ENU/RFU
# (vector part renamed like a vector: the inverse of broad_relabel.py's RELABEL).
BACK = {
    "enu-rfu": lambda q: q,
    "ned-frd": lambda q: np.stack([q[:, 0], q[:, 2], q[:, 1], -q[:, 3]], 1),
    "nwu-flu": lambda q: np.stack([q[:, 0], -q[:, 2], q[:, 1], q[:, 3]], 1),
}


def judge(args, path, out_dir):
    """Total RMSE of the broad judge's first line, and the quaternions it wrote."""
    cmd = ["cargo", "run", "-q", "--release", "--example", "broad", "--", *args,
           "--write-quaternions", out_dir, path]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, check=True).stdout
    total = float(re.search(r"total=([\d.]+)", out).group(1))
    (written,) = glob.glob(os.path.join(out_dir, "*.csv"))
    return total, np.loadtxt(written, delimiter=",", ndmin=2)


def worst_angle_deg(a, b):
    """Largest rotation between matching rows of two quaternion arrays, degrees."""
    a = a / np.linalg.norm(a, axis=1)[:, None]
    b = b / np.linalg.norm(b, axis=1)[:, None]
    w = np.abs(np.sum(a * b, 1))
    v = np.linalg.norm(a[:, :1] * b[:, 1:] - b[:, :1] * a[:, 1:] - np.cross(a[:, 1:], b[:, 1:]), axis=1)
    return float(np.degrees(2 * np.arctan2(v, w)).max())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", default="ned-frd,nwu-flu")
    ap.add_argument("--mountings", default="yaw_45,roll_180_yaw_90")
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()
    worst = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i, path in enumerate(a.files):
            name = os.path.basename(path).split(".")[0]
            total0, q0 = judge([], os.path.abspath(path), os.path.join(tmp, f"d{i}"))
            for frame in a.frames.split(","):
                for mounting in a.mountings.split(","):
                    rewritten = os.path.join(tmp, f"{name}_{frame}_{mounting}.csv.gz")
                    subprocess.run([sys.executable, os.path.join(REPO, "tools", "broad_relabel.py"),
                                    "--frame", frame, "--mounting", mounting, path, rewritten],
                                   check=True)
                    out = os.path.join(tmp, f"q{i}_{frame}_{mounting}")
                    total, q = judge(["--frame", frame, "--mounting", mounting], rewritten, out)
                    q = BACK[frame](q)
                    angle = worst_angle_deg(q0, q)
                    same = np.array_equal(q0, q)
                    d = abs(total - total0)
                    print(f"{name} {frame} {mounting}: dRMSE {d:.3f} worst {angle:.4f} deg"
                          f"{' bit-identical' if same else ''}")
                    w = worst.get((frame, mounting), (0.0, 0.0, True))
                    worst[(frame, mounting)] = (max(w[0], d), max(w[1], angle), w[2] and same)
    for (frame, mounting), (d, angle, same) in sorted(worst.items()):
        print(f"worst {frame} {mounting}: dRMSE {d:.3f} quaternion {angle:.4f} deg"
              f"{', every run bit-identical' if same else ''}")


if __name__ == "__main__":
    main()
