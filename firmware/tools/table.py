#!/usr/bin/env python3
"""Joins bench transcripts and callgraph.py outputs into the markdown tables bench.sh prints.

Usage: table.py M4F_BENCH_LOG M0_BENCH_LOG M4F_CALLGRAPH M0_CALLGRAPH
"""
import sys

ROWS = [
    ("to_textbook", "`to_textbook_euler`"),
    ("to_zyx", "`to_zyx_euler`"),
    ("to_ano", "`to_ano_euler`"),
    ("from_textbook", "`TextbookEuler::to_quaternion`"),
    ("from_zyx", "`ZyxEuler::to_quaternion`"),
    ("from_ano", "`AnoEuler::to_quaternion`"),
    ("normalize", "`try_normalize`"),
    ("to_dcm", "`to_dcm`"),
    ("dcm_to_quaternion", "`Dcm::try_to_quaternion`"),
    ("integrate_first_order", "`integrate::first_order`"),
    ("integrate_rk4", "`integrate::rk4`"),
    ("initial_attitude", "`initial_attitude` (accel + mag)"),
    ("mahony_imu", "`Mahony` update, IMU"),
    ("mahony_marg", "`Mahony` update, MARG"),
    ("madgwick_imu", "`Madgwick` update, IMU"),
    ("madgwick_marg", "`Madgwick` update, MARG"),
    ("decoupled_imu", "`DecoupledFilter` update, IMU"),
    ("decoupled_marg", "`DecoupledFilter` update, MARG"),
    ("decoupled_marg_tracked", "`DecoupledFilter` update, MARG, heading tracked in motion"),
    ("decoupled_marg_ned", "`DecoupledFilter` MARG, `framed::<NedFrd>`, no mounting"),
    ("decoupled_marg_ned_mounted", "`DecoupledFilter` MARG, `framed::<NedFrd>`, `roll_180_yaw_90`"),
    ("decoupled_marg_ned_yaw45", "`DecoupledFilter` MARG, `framed::<NedFrd>`, `yaw_45`"),
    ("mag_push", "`MagCalibrator::push`, 200 stored (scan, then too close)"),
    ("mag_fit", "`MagCalibrator::fit`, 200 readings"),
    ("mag_apply", "`MagCalibration::apply`"),
    ("gyro_offset_update", "`GyroOffset::update`"),
    ("accel_update", "`AccelCalibrator::update`"),
    ("naive_ano_asinf", "naive ANO port with `libm::asinf` (not the crate)"),
    ("all f32 hot functions", "all of the crate's functions above, together"),
]
# Bench names of filter rows -> the wrapper symbol measured (sizes come from the symbol).
SYMBOL = {
    "mahony_imu": "mahony_update", "mahony_marg": "mahony_update",
    "madgwick_imu": "madgwick_update", "madgwick_marg": "madgwick_update",
    "decoupled_imu": "decoupled_update", "decoupled_marg": "decoupled_update",
    "decoupled_marg_tracked": "decoupled_update",
    "decoupled_marg_ned": "framed_decoupled_update",
    "decoupled_marg_ned_mounted": "framed_decoupled_update",
    "decoupled_marg_ned_yaw45": "framed_decoupled_update",
}

# Flash rows of a wrapper whose first bench row's label does not name it.
SYMBOL_LABEL = {"framed_decoupled_update": "`Framed<DecoupledFilter, NedFrd>` update"}


def bench(path):
    out = {}
    for line in open(path):
        parts = line.split()
        if len(parts) == 4 and parts[0] == "bench":
            out[(parts[2], parts[1])] = parts[3]
    return out


def graph(path):
    out = {}
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        if len(f) >= 5 and "/" not in f[1]:
            out[(f[0], f[1])] = (f[3], f[4])
    return out


def lookup(table, fn, be):
    """A backend-independent function is listed under backend `-`: show it in every column."""
    return table.get((fn, be), table.get((fn, "-")))


def main(m4f_log, m0_log, m4f_graph, m0_graph):
    b4, b0, g4, g0 = bench(m4f_log), bench(m0_log), graph(m4f_graph), graph(m0_graph)
    backends = sorted({be for (_, be) in b4 if be != "-"}, key=lambda b: (b != "libm", b))
    head = " | ".join(f"M4F {b}" for b in backends) + " | " + " | ".join(f"M0 {b}" for b in backends)
    sep = "|---|" + "--:|" * (2 * len(backends))

    print("Instructions per call (‡: the Cortex-M4F build links soft-double routines for it)")
    print()
    print(f"| function | {head} |")
    print(sep)
    for fn, label in ROWS:
        if fn == "all f32 hot functions":
            continue
        sym = SYMBOL.get(fn, fn)
        cells = []
        for b, g in ((b4, g4), (b0, g0)):
            for be in backends:
                v = lookup(b, fn, be) or ""
                soft = (lookup(g4, sym, be) or ("", "-"))[1]
                cells.append(v + (" ‡" if v and g is g4 and soft != "-" else ""))
        if any(cells):
            print(f"| {label} | " + " | ".join(cells) + " |")

    print()
    print("Flash: `.text` bytes of the function and everything it calls (shared code counted in each row)")
    print()
    print(f"| function | {head} |")
    print(sep)
    seen = set()
    for fn, label in ROWS:
        sym = SYMBOL.get(fn, fn)
        if sym in seen:
            continue
        seen.add(sym)
        if sym in SYMBOL_LABEL:
            label = SYMBOL_LABEL[sym]
        elif sym != fn:
            label = label.split(" update")[0] + " update"
        cells = [(lookup(g, sym, be) or ("",))[0] for g in (g4, g0) for be in backends]
        if fn == "all f32 hot functions":
            # One union over every backend's functions: same value in each column.
            cells = [(g.get((fn, "-")) or ("",))[0] for g in (g4, g0) for _ in backends]
        if any(cells):
            print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
