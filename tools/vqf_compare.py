#!/usr/bin/env python3
"""VQF (PyPI `vqf`, default parameters, 9D, f64) beside this crate's filter on BROAD trials,
from the first sample and from cold starts part-way in, scored with BROAD's metric.

    pip install vqf numpy
    python3 tools/vqf_compare.py BROAD/*.csv.gz
    python3 tools/vqf_compare.py --vqf-only --starts 0,0.5 FILE.csv.gz...

A start fraction F drops the first F of each trial's rows (header lines kept) and starts both
filters from the first remaining sample; the score covers the remaining movement samples that
have an optical reference (the same rows for both filters). The crate's figures come from
`cargo run --release --example broad -- --start-fraction F` (f32, its default backend),
so the two columns always see the same data in one run.

A trial with nothing left to score from a start (no movement sample with a reference, as
BROAD's 07 and 16 from 0.8 on) is "-" in both columns and left out of that start's means,
whose counts the mean line gives. A file the broad example skips costs only its own row: its
reason is passed on to stderr, every other row is printed, and the run ends with status 1.
"""

import argparse
import gzip
import math
import os
import re
import subprocess
import sys

import numpy as np

DEFAULT_STARTS = "0,0.25,0.3333333333333333,0.5"
DEFAULT_RATE_HZ = 285.7142857
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(path):
    """(name, rate_hz, float array of the 14 columns, empty cells as NaN)."""
    opener = gzip.open if path.endswith(".gz") else open
    rate = DEFAULT_RATE_HZ
    rows = []
    with opener(path, "rt") as f:
        for line in f:
            if line.startswith("#"):
                m = re.search(r"sampling_rate_hz=([0-9.eE+-]+)", line)
                if m:
                    rate = float(m.group(1))
                continue
            if line.startswith("gyr_x"):
                continue
            rows.append([float(c) if c else math.nan for c in line.rstrip("\n").split(",")])
    name = os.path.basename(path)
    for ext in (".gz", ".csv"):
        if name.endswith(ext):
            name = name[: -len(ext)]
    return name, rate, np.array(rows, dtype=float)


WRITTEN_COLUMNS = {"--write-quaternions": 4, "--write-bias": 3}


def load_written(out_dir, name, flag, n_rows):
    """(array, None) of what the broad example wrote for recording `name` with `flag`
    (`--write-quaternions` or `--write-bias`) into `out_dir`, or (None, why not): the file is
    missing, has the other flag's columns, or its rows do not match the recording's `n_rows`
    (another start fraction?)."""
    path = os.path.join(out_dir, name + ".csv")
    if not os.path.exists(path):
        return None, f"{name}: no {path} (run the broad example with {flag} {out_dir})"
    est = np.loadtxt(path, delimiter=",", ndmin=2)
    if est.shape[1] != WRITTEN_COLUMNS[flag]:
        return None, f"{name}: {est.shape[1]} columns in {path}, not what {flag} writes"
    if len(est) != n_rows:
        return None, f"{name}: {len(est)} rows in {path} for {n_rows} (another start fraction?)"
    return est, None


def error_quaternion(est, ref):
    """e = est ⊗ ref⁻¹ (rows scalar first, each normalised first), normalised."""
    a = est / np.linalg.norm(est, axis=1, keepdims=True)
    b = ref / np.linalg.norm(ref, axis=1, keepdims=True)
    w1, x1, y1, z1 = a.T
    w2, x2, y2, z2 = b[:, 0], -b[:, 1], -b[:, 2], -b[:, 3]
    e = np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=1,
    )
    return e / np.linalg.norm(e, axis=1, keepdims=True)


def rmse_deg(est, data):
    """BROAD's metric: e = est ⊗ ref⁻¹, total/heading/inclination RMSE in degrees."""
    ref = data[:, 9:13]
    scored = (data[:, 13] == 1) & np.all(np.isfinite(ref), axis=1)
    e = error_quaternion(est[scored], ref[scored])
    total = 2 * np.arccos(np.minimum(np.abs(e[:, 0]), 1))
    with np.errstate(divide="ignore"):
        heading = np.where(e[:, 0] == 0, math.pi, 2 * np.arctan(np.abs(e[:, 3] / e[:, 0])))
    incl = 2 * np.arccos(np.minimum(np.sqrt(e[:, 0] ** 2 + e[:, 3] ** 2), 1))
    return [math.degrees(math.sqrt(np.mean(x**2))) for x in (total, heading, incl)]


def skip(data, fraction):
    """The rows after the first `fraction`, the rule of the broad example's --start-fraction."""
    n = len(data)
    k = min(int(math.floor(n * fraction)), n - 1)
    return data[k:]


def scored_rows(data):
    """How many rows BROAD's metric scores: movement samples with a finite reference."""
    return int(np.sum((data[:, 13] == 1) & np.all(np.isfinite(data[:, 9:13]), axis=1)))


def vqf_rmse(data, rate):
    """VQF's [total, heading, inclination], or None where no row is scored."""
    if scored_rows(data) == 0:
        return None
    from vqf import VQF

    f = VQF(1.0 / rate)
    c = lambda a: np.ascontiguousarray(a, dtype=float)
    out = f.updateBatch(c(data[:, 0:3]), c(data[:, 3:6]), c(data[:, 6:9]))
    return rmse_deg(out["quat9D"], data)


def crate_rmse(files, fraction, filt):
    """({trial name: [total, heading, inclination]}, ok) from the broad example. A file it
    skips (it says why on stderr, passed on here) costs only its own row; ok is False then, or
    when the example could not run at all, so that the caller can exit with 1 at the end."""
    cmd = ["cargo", "run", "-q", "--release", "--example", "broad", "--",
           "--filter", filt, "--start-fraction", repr(fraction)] + files
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    res = {}
    pat = re.compile(r"^(\S+) \S+ total=([0-9.]+) heading=([0-9.]+) inclination=([0-9.]+)")
    for line in out.stdout.splitlines():
        m = pat.match(line)
        if m and m.group(1) != "mean":
            res[m.group(1)] = [float(m.group(i)) for i in (2, 3, 4)]
    if out.returncode != 0:
        print(f"vqf_compare: start {fraction}: {' '.join(cmd[:6])} ... exited with "
              f"{out.returncode}:\n{out.stderr.rstrip()}", file=sys.stderr)
    return res, out.returncode == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--starts", default=DEFAULT_STARTS, help="comma-separated start fractions")
    ap.add_argument("--filter", default="decoupled", help="the crate's filter (broad --filter)")
    ap.add_argument("--vqf-only", action="store_true", help="do not run the crate")
    a = ap.parse_args()
    try:
        starts = [float(s) for s in a.starts.split(",")]
    except ValueError:
        ap.error("--starts: comma-separated numbers in [0, 1)")
    if not all(0 <= s < 1 for s in starts):
        ap.error("--starts: every fraction must be in [0, 1)")
    files = [os.path.abspath(p) for p in a.files]
    trials = [load(p) for p in files]

    print(f"{'start':>6} {'trial':<36} {'VQF tot/head/incl':>20} {a.filter + ' tot/head/incl':>22}")
    all_ok = True
    for s in starts:
        ours, ok = ({}, True) if a.vqf_only else crate_rmse(files, s, a.filter)
        all_ok &= ok
        v_tot, o_tot = [], []
        for name, rate, data in trials:
            d = skip(data, s)
            v = vqf_rmse(d, rate)
            v_txt = "{:6.2f} {:6.2f} {:6.2f}".format(*v) if v else f"{'-':>20}"
            if v is not None:
                v_tot.append(v[0])
            else:
                print(f"vqf_compare: {name} from {s}: no movement sample with a reference "
                      "left to score", file=sys.stderr)
            o = ours.get(name)
            o_txt = "-" if o is None else "{:6.2f} {:6.2f} {:6.2f}".format(*o)
            if o is not None:
                o_tot.append(o[0])
            print(f"{s:6.3f} {name:<36} {v_txt} {o_txt:>22}")
        v_mean = f"{sum(v_tot) / len(v_tot):6.2f}" if v_tot else f"{'-':>6}"
        o_mean = f"{sum(o_tot) / len(o_tot):6.2f}" if o_tot else "-"
        counts = f"(of {len(v_tot)} / {len(o_tot)} scored)"
        print(f"{s:6.3f} {'mean total ' + counts:<36} {v_mean} {'':13} {o_mean:>8}")
    # Every row that could be scored is printed; a skipped one still fails the run, as it
    # fails the broad example.
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
