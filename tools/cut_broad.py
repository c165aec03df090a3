#!/usr/bin/env python3
"""Cuts a window out of a BROAD trial CSV (plain or gzip) without changing a value.

Usage: tools/cut_broad.py TRIAL.csv.gz FIRST_ROW ROWS OUT.csv.gz

FIRST_ROW is 0-based among the data rows (after the comment and column lines). The output keeps
the column line and every source line except the first comment, which is restated with the
window (1-based rows FIRST_ROW+1 .. FIRST_ROW+ROWS of the trial), the rate and the new count.
Rows are copied as text, so every value is the source's own digits.
"""
import gzip
import re
import sys


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    src, first, count, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    opener = gzip.open if open(src, "rb").read(2) == b"\x1f\x8b" else open
    with opener(src, "rt", newline="") as f:
        lines = f.read().splitlines()
    comments = [l for l in lines if l.startswith("#")]
    body = [l for l in lines if not l.startswith("#") and l.strip()]
    header, rows = body[0], body[1:]
    if first < 0 or count <= 0 or first + count > len(rows):
        sys.exit(f"{src}: rows {first}..{first + count} outside the trial's {len(rows)}")
    name = re.search(r"BROAD trial (\S+?);", comments[0])
    rate = re.search(r"sampling_rate_hz=([0-9.]+)", comments[0])
    if not (name and rate):
        sys.exit(f"{src}: first comment line names no trial or rate: {comments[0]}")
    rate_hz = float(rate.group(1))
    first_line = (
        f"# BROAD trial {name.group(1)}, {count / rate_hz:.0f} s from {first / rate_hz:.1f} s "
        f"(rows {first + 1}-{first + count} of the trial, values unchanged); "
        f"sampling_rate_hz={rate.group(1)}; samples={count}"
    )
    text = "\n".join([first_line, *comments[1:], header, *rows[first : first + count]]) + "\n"
    # mtime=0: the same cut gives the same bytes.
    with open(out, "wb") as f:
        f.write(gzip.compress(text.encode(), compresslevel=9, mtime=0))


if __name__ == "__main__":
    main()
