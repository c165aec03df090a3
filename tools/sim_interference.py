#!/usr/bin/env python3
"""The magnetic interference a simulated recording holds, measured from its exact truth, and the
centre an attitude-free sphere fit finds from the readings alone.

    pip install numpy scipy
    python3 tools/sim_interference.py DIR/flight_s001_1000hz.csv.gz ...

Files written by `cargo run --release -p attitude-sim` (ENU, opt_* = the true sensor-to-ENU
quaternion, Earth's field 49 µT dipping 64° due north as in `sim/src/magnetic.rs`). Per file:
the reading minus Earth's field rotated into the sensor (what the sensor sees beyond Earth),
its mean and standard deviation per sensor axis in µT, then the least-squares sphere centre
of the readings over the first 60 s and over the whole file (|m|² = 2·m·b + c, linear in b
and c). Every 100th row is used (`--every N`). Files are read with `vqf_compare.load`.

With `--fit-earth`, for recordings whose Earth field is not known (BROAD trials): over each
third of the file, the field e (ENU) and the sensor-fixed offset b of m = Cᵀ·e + b fitted
jointly by least squares from the truth C, with the RMS residual per axis (what neither
explains: a field that does not turn with the sensor, or one that changes).

With `--by-time 5,10,30`, how soon the readings place the offset: at each time t, the error
(µT, per sensor axis, against the mean interference from the truth) of the sphere centre of the
readings over [0, t] (what an attitude-free fit can reach at best), of the joint least squares
with the true rotation over [0, t], and of an interval estimate that a filter could run online:
every `--interval` seconds of turning, the change of the reading seen in a frame that the
rotation does not move, (R₁ − R₀)·b = R₁·m₁ − R₀·m₀, solved for the part of b across the
rotation and averaged over the intervals. `--drift-deg-s` turns that frame about the vertical at
a constant rate, as a gyro frame drifts with the error of the vertical bias.
"""
import argparse
import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vqf_compare import load  # noqa: E402  (the trials' one loader)

EARTH_UT = 49.0
DIP_RAD = 1.117010721276371


def sphere_centre(m):
    a = np.c_[2.0 * m, np.ones(len(m))]
    sol, *_ = np.linalg.lstsq(a, (m * m).sum(axis=1), rcond=None)
    return sol[:3]


def truth_rotation(q):
    """The sensor-to-ENU rotations of rows of truth quaternions q (scalar first)."""
    return Rotation.from_quat(np.c_[q[:, 1:], q[:, 0]])


def beyond_earth(q, m, earth):
    """Per row, the reading m minus Earth's field turned into the sensor by the truth q."""
    return m - truth_rotation(q).inv().apply(earth)


def earth_and_offset(q, m):
    """Least squares of m = Cᵀ·e + b over rows of truth q (scalar first) and readings m."""
    to_sensor = truth_rotation(q).inv().as_matrix()
    a = np.concatenate([to_sensor, np.broadcast_to(np.eye(3), to_sensor.shape)], axis=2)
    sol, *_ = np.linalg.lstsq(a.reshape(-1, 6), m.reshape(-1), rcond=None)
    residual = (a.reshape(-1, 6) @ sol - m.reshape(-1)).reshape(-1, 3)
    return sol[:3], sol[3:], np.sqrt((residual**2).mean(axis=0))


def interval_offsets(rot, m, dt, interval_s, drift_rad_s, times):
    """The interval estimate of the offset (see `--by-time`) at each of `times`, seconds."""
    t = np.arange(len(m)) * dt
    turn = Rotation.from_rotvec(np.c_[0 * t, 0 * t, drift_rad_s * t])
    r = (turn * rot).as_matrix()
    step = max(1, int(round(interval_s / dt)))
    b, count, out, k0 = np.zeros(3), 0, {}, 0
    pending = sorted(times)
    for k in range(step, len(m), step):
        a = r[k] - r[k0]
        change = r[k] @ (m[k] - b) - r[k0] @ (m[k0] - b)
        # The part across the rotation: a rotation by less than ~3° leaves it unresolved.
        b = b + np.linalg.pinv(a, rcond=0.05) @ change / (count + 1)
        count += 1
        k0 = k
        while pending and t[k] >= pending[0]:
            out[pending.pop(0)] = b.copy()
    return out


def by_time(name, rate, d, times, every, interval_s, drift_deg_s, earth, fmt):
    d = d[::every]
    dt = every / rate
    ok = np.all(np.isfinite(d[:, 9:13]), axis=1)
    d = d[ok]
    rot = truth_rotation(d[:, 9:13])
    extra = beyond_earth(d[:, 9:13], d[:, 6:9], earth).mean(axis=0)
    online = interval_offsets(rot, d[:, 6:9], dt, interval_s, np.radians(drift_deg_s), times)
    print(f"{name} interference mean {fmt(extra)}; errors in µT, sensor axes")
    for t in times:
        n = int(t / dt)
        if n >= len(d):
            break
        sphere = sphere_centre(d[:n, 6:9]) - extra
        _, joint, _ = earth_and_offset(d[:n, 9:13], d[:n, 6:9])
        print(
            f"  {t:5.0f} s  sphere {fmt(sphere)}  joint {fmt(joint - extra)}  "
            f"interval {fmt(online.get(t, np.full(3, np.nan)) - extra)}"
        )


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--every", type=int, default=100, help="use every Nth row (default 100)")
    ap.add_argument(
        "--fit-earth",
        action="store_true",
        help="fit Earth's field and the offset jointly, per third of the file",
    )
    ap.add_argument("--by-time", help="comma-separated times, s: how soon the offset is placed")
    ap.add_argument("--interval", type=float, default=2.0, help="interval estimate's span, s")
    ap.add_argument(
        "--drift-deg-s", type=float, default=0.0, help="the interval frame's drift, °/s"
    )
    args = ap.parse_args()
    earth = np.array([0.0, EARTH_UT * np.cos(DIP_RAD), -EARTH_UT * np.sin(DIP_RAD)])
    fmt = lambda v: "[" + ", ".join(f"{x:6.2f}" for x in v) + "]"
    for path in args.files:
        name, rate, d = load(path)
        if args.by_time:
            times = [float(x) for x in args.by_time.split(",")]
            every = max(1, int(round(rate / 50.0)))
            by_time(name, rate, d, times, every, args.interval, args.drift_deg_s, earth, fmt)
            continue
        d = d[:: args.every]
        ok = np.all(np.isfinite(d[:, 9:13]), axis=1)
        if args.fit_earth:
            n = len(d)
            for i, (lo, hi) in enumerate([(0, n // 3), (n // 3, 2 * n // 3), (2 * n // 3, n)]):
                part = ok & (np.arange(n) >= lo) & (np.arange(n) < hi)
                e, b, r = earth_and_offset(d[part, 9:13], d[part, 6:9])
                print(f"{name} third {i + 1} earth {fmt(e)} offset {fmt(b)} residual rms {fmt(r)}")
            continue
        q = d[ok, 9:13]
        extra = beyond_earth(q, d[ok, 6:9], earth)
        first = d[: max(4, int(60.0 * rate / args.every)), 6:9]
        print(
            f"{name} interference mean {fmt(extra.mean(axis=0))} std {fmt(extra.std(axis=0))} "
            f"sphere centre 60 s {fmt(sphere_centre(first))} all {fmt(sphere_centre(d[:, 6:9]))}"
        )


if __name__ == "__main__":
    main()
