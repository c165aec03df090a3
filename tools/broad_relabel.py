#!/usr/bin/env python3
"""Rewrite a BROAD trial (sensor columns RFU-like, reference sensor relative to ENU) into
another frame convention and/or a mounted sensor, for checking that the crate gives the same
answer whatever the convention and the board rotation.

    python3 tools/broad_relabel.py --frame ned-frd|nwu-flu|enu-rfu [--mounting NAME] IN OUT

--frame: the file's sensor columns become that convention's body axes (NED/FRD: x = y_RFU,
y = x_RFU, z = -z_RFU; NWU/FLU: x = y_RFU, y = -x_RFU, z = z_RFU), and the reference becomes
body relative to that navigation frame (the same renaming of both frames: q0 kept, the vector
part renamed like a vector).
--mounting: a PX4 rotation name in lower case without ROTATION_ (yaw_90, roll_180_yaw_90,
pitch_270, yaw_45, ...; 'none'): the sensor columns become those of a sensor mounted so that
v_body = R v_sensor, R = Rz(yaw) Ry(pitch) Rx(roll) about the body axes of --frame; the reference
(the body's attitude) does not change. Values are written with Python's shortest exact repr.
"""
import argparse
import gzip
import math
import re
import sys

RELABEL = {
    "enu-rfu": lambda v: [v[0], v[1], v[2]],
    "ned-frd": lambda v: [v[1], v[0], -v[2]],
    "nwu-flu": lambda v: [v[1], -v[0], v[2]],
}


def rotation(name):
    """R (rows) of a PX4 rotation name; axis-aligned angles give exact 0 and +-1 entries."""
    if name == "none":
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    parts = re.fullmatch(r"(?:roll_(\d+))?_?(?:pitch_(\d+))?_?(?:yaw_(\d+))?", name)
    if not parts or not any(parts.groups()):
        raise SystemExit(f"broad_relabel: not a rotation name: {name!r}")
    roll, pitch, yaw = (math.radians(int(g or 0)) for g in parts.groups())

    def cs(a):
        c, s = math.cos(a), math.sin(a)
        snap = lambda x: float(round(x)) if abs(x - round(x)) < 1e-12 else x
        return snap(c), snap(s)

    (cr, sr), (cp, sp), (cy, sy) = cs(roll), cs(pitch), cs(yaw)
    rz = [[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]]
    ry = [[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]]
    rx = [[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]]
    mul = lambda a, b: [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(mul(rz, ry), rx)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frame", choices=sorted(RELABEL), default="enu-rfu")
    ap.add_argument("--mounting", default="none")
    ap.add_argument("input")
    ap.add_argument("output")
    a = ap.parse_args()
    relabel = RELABEL[a.frame]
    r = rotation(a.mounting)
    # v_sensor = R^T v_body
    to_sensor = lambda v: [sum(r[k][j] * v[k] for k in range(3)) for j in range(3)]
    opener = gzip.open if a.input.endswith(".gz") else open
    out_open = gzip.open if a.output.endswith(".gz") else open
    with opener(a.input, "rt") as src, out_open(a.output, "wt") as dst:
        header_done = False
        for line in src:
            if line.startswith("#"):
                dst.write(line)
                continue
            if not header_done:
                dst.write(f"# rewritten by tools/broad_relabel.py: --frame {a.frame} --mounting {a.mounting}\n")
                dst.write(line)
                header_done = True
                continue
            cells = line.rstrip("\n").split(",")
            if len(cells) != 14:
                sys.exit(f"broad_relabel: a line without 14 columns: {line!r}")
            vec = [float(x) for x in cells[:9]]
            for i in (0, 3, 6):
                cells[i:i + 3] = [repr(x) for x in to_sensor(relabel(vec[i:i + 3]))]
            if cells[9]:
                w, x, y, z = (float(c) for c in cells[9:13])
                cells[9:13] = [repr(c) for c in [w] + relabel([x, y, z])]
            dst.write(",".join(cells) + "\n")


if __name__ == "__main__":
    main()
