#!/usr/bin/env python3
"""Rewrites the magnetometer columns of a BROAD trial (csv or csv.gz), leaving every other
byte of each row as it was: the test bench of the magnetometer calibration.

    python3 tools/distort_mag.py distort --seed S [--offset-ut 50] IN OUT
        m' = A·m + b with A symmetric, its eigenvalues drawn in [0.8, 1.25] along random
        axes, and b of norm --offset-ut in a random direction (both from --seed); prints
        `A=a11,...,a33 b=bx,by,bz` on standard output.
    python3 tools/distort_mag.py apply --line "mag offset_ut=... matrix=..." [--from-s T0]
                                 [--to-s T1] IN OUT
        m' = M·(m − b), the calibration that `cargo run --example calibrate` printed; with
        --from-s / --to-s only to the rows from T0 s to before T1 s (time = row index / rate,
        the rate from the `sampling_rate_hz=` comment), e.g. while a magnet was attached.

Pure Python (no numpy), so it runs wherever the repository's other tools do.
"""

import argparse
import gzip
import math
import random
import re
import sys


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def random_rotation(rng):
    """A uniformly random rotation matrix (from a normalized Gaussian quaternion)."""
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(x * x for x in q))
    w, x, y, z = (v / n for v in q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def distortion(seed, offset_ut):
    """(A, b): A = R·diag(e)·Rᵀ with e in [0.8, 1.25], b of norm offset_ut."""
    rng = random.Random(seed)
    r = random_rotation(rng)
    # Log-uniform, so 0.8 and 1.25 (= 1/0.8) are equally likely ends; the extremes included.
    e = [math.exp(rng.uniform(math.log(0.8), math.log(1.25))) for _ in range(3)]
    e[0], e[1] = 0.8, 1.25
    a = matmul(matmul(r, [[e[0], 0, 0], [0, e[1], 0], [0, 0, e[2]]]), transpose(r))
    d = [rng.gauss(0, 1) for _ in range(3)]
    n = math.sqrt(sum(x * x for x in d))
    b = [offset_ut * x / n for x in d]
    return a, b


def parse_line(line):
    """(b, M) from `mag offset_ut=… matrix=…`."""
    b = re.search(r"offset_ut=([^ ]+)", line)
    m = re.search(r"matrix=([^ ]+)", line)
    if not b or not m:
        sys.exit("distort_mag.py: --line needs offset_ut=... and matrix=...")
    bv = [float(x) for x in b.group(1).split(",")]
    mv = [float(x) for x in m.group(1).split(",")]
    return bv, [mv[0:3], mv[3:6], mv[6:9]]


# BROAD's rate (2000 Hz / 7) when a file does not state one, as the trial loader does.
DEFAULT_RATE_HZ = 2000.0 / 7.0


def rewrite(src, dst, f, from_s=None, to_s=None):
    """Copies src to dst, mag columns 6..9 of each data row through f (only the rows from
    from_s to before to_s when given)."""
    opener_in = gzip.open if src.endswith(".gz") else open
    opener_out = gzip.open if dst.endswith(".gz") else open
    rate = DEFAULT_RATE_HZ
    row = -1
    with opener_in(src, "rt") as fin, opener_out(dst, "wt") as fout:
        for line in fin:
            if line.startswith("#") or line.startswith("gyr"):
                m = re.search(r"sampling_rate_hz=([0-9.eE+-]+)", line)
                if m:
                    rate = float(m.group(1))
                fout.write(line)
                continue
            row += 1
            t = row / rate
            if (from_s is not None and t < from_s) or (to_s is not None and t >= to_s):
                fout.write(line)
                continue
            cells = line.rstrip("\n").split(",")
            try:
                m = [float(c) for c in cells[6:9]]
            except ValueError:
                fout.write(line)
                continue
            if all(math.isfinite(x) for x in m):
                cells[6:9] = ["%.6f" % v for v in f(m)]
            fout.write(",".join(cells) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("distort")
    d.add_argument("--seed", type=int, required=True)
    d.add_argument("--offset-ut", type=float, default=50.0)
    d.add_argument("src")
    d.add_argument("dst")
    a = sub.add_parser("apply")
    a.add_argument("--line", required=True)
    a.add_argument("--from-s", type=float, default=None)
    a.add_argument("--to-s", type=float, default=None)
    a.add_argument("src")
    a.add_argument("dst")
    args = p.parse_args()
    if args.cmd == "distort":
        am, b = distortion(args.seed, args.offset_ut)
        rewrite(args.src, args.dst,
                lambda m: [sum(am[i][k] * m[k] for k in range(3)) + b[i] for i in range(3)])
        print("A=" + ",".join("%.9f" % v for row in am for v in row)
              + " b=" + ",".join("%.9f" % v for v in b))
    else:
        b, mm = parse_line(args.line)
        rewrite(args.src, args.dst,
                lambda m: [sum(mm[i][k] * (m[k] - b[k]) for k in range(3)) for i in range(3)],
                args.from_s, args.to_s)


if __name__ == "__main__":
    main()
