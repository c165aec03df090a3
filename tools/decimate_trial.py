#!/usr/bin/env python3
"""A trial at a lower rate: every Nth row of a recording (plain or gzip CSV, BROAD's columns).

    python3 tools/decimate_trial.py TRIAL.csv.gz OUT.csv.gz --every 3 [--mean]

BROAD records at 285.7 Hz; `--every 3` gives 95.2 Hz, the rate of a lab that records at 100 Hz.
Without `--mean` the kept rows are copied as text (rows 0, N, 2N, …): a sensor sampled at the
lower rate, each reading an instant. With `--mean` (N odd) the nine sensor columns of a kept row
are the mean of the N rows centred on it and the other columns (truth, movement) are the kept
row's own: a sensor whose output filter averages over its sample period. The mean is centred
so that the averaged reading belongs to the kept row's instant; averaging the N rows before
it instead would lag the sensors (N − 1)/2 rows behind the truth, which on a fast rotation is a
heading error of its own. A cell that is empty in any of the N rows stays empty.

The first comment line is restated with the new rate and count; the other lines are kept.
"""
import argparse
import gzip
import re
import sys

SENSOR_COLUMNS = 9


def mean_row(block, kept):
    cells = [row.split(",") for row in block]
    out = kept.split(",")
    for c in range(SENSOR_COLUMNS):
        values = [r[c] for r in cells]
        if all(values):
            out[c] = repr(sum(float(v) for v in values) / len(values))
        else:
            out[c] = ""
    return ",".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trial")
    ap.add_argument("out")
    ap.add_argument("--every", type=int, required=True, help="keep one row in N (N ≥ 1)")
    ap.add_argument("--mean", action="store_true", help="sensor columns: centred mean of N rows")
    args = ap.parse_args()
    n = args.every
    if n < 1 or (args.mean and n % 2 == 0):
        sys.exit("--every must be at least 1, and odd with --mean")
    opener = gzip.open if open(args.trial, "rb").read(2) == b"\x1f\x8b" else open
    with opener(args.trial, "rt", newline="") as f:
        lines = f.read().splitlines()
    comments = [line for line in lines if line.startswith("#")]
    body = [line for line in lines if not line.startswith("#") and line.strip()]
    if not comments or len(body) < 2:
        sys.exit(f"{args.trial}: no comment line or no data rows")
    header, rows = body[0], body[1:]
    rate = re.search(r"sampling_rate_hz=([0-9.eE+-]+)", comments[0])
    if not rate:
        sys.exit(f"{args.trial}: the first comment line has no sampling_rate_hz")
    half = n // 2
    if args.mean:
        kept = [mean_row(rows[k - half : k + half + 1], rows[k]) for k in range(half, len(rows) - half, n)]
    else:
        kept = rows[::n]
    first = re.sub(
        r"sampling_rate_hz=[0-9.eE+-]+",
        f"sampling_rate_hz={float(rate.group(1)) / n:.7f}",
        comments[0],
    )
    first = re.sub(r"samples=\d+", f"samples={len(kept)}", first)
    opener = gzip.open if args.out.endswith(".gz") else open
    with opener(args.out, "wt", newline="") as f:
        f.write("\n".join([first] + comments[1:] + [header] + kept) + "\n")


if __name__ == "__main__":
    main()
