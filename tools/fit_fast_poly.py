#!/usr/bin/env python3
"""Derives the minimax coefficients of the `Fast` backend (src/math/fast_*.rs).

Run: python3 tools/fit_fast_poly.py   (numpy + mpmath; prints Rust constants and the max errors)

Method: Remez exchange on the weighted error of an even polynomial P(s), s = x^2, so that
x*P(x^2) (odd functions) or P(x^2) (even functions) is minimax in *absolute* error:
- atan(t), t in [0, 1]:           t*P(t^2),    error weight t
- sin(r),  r in [-pi/4, pi/4]:   r*P(r^2)
- cos(r),  r in [-pi/4, pi/4]:   P(r^2)
The coefficients are then rounded to f32 and the error of the rounded polynomial (in exact
arithmetic) is reported; the f32 evaluation error is measured by the Rust sweeps in
tests/backend_fast.rs.
"""
import mpmath as mp
import numpy as np

mp.mp.dps = 40


def remez(f, w, a, b, n, iters=30):
    """Minimax P of degree n in s on [a, b] for the error w(s) * (P(s) - f(s))."""
    m = n + 2
    # Chebyshev extrema as the initial reference
    xs = [mp.mpf(a) + (mp.mpf(b) - a) * (1 - mp.cos(mp.pi * k / (m - 1))) / 2 for k in range(m)]
    for _ in range(iters):
        # Solve w(x_k)(P(x_k) - f(x_k)) = (-1)^k E
        A = mp.matrix(m, m)
        rhs = mp.matrix(m, 1)
        for k, x in enumerate(xs):
            for j in range(n + 1):
                A[k, j] = w(x) * x**j
            A[k, n + 1] = (-1) ** k
            rhs[k] = w(x) * f(x)
        sol = mp.lu_solve(A, rhs)
        c = [sol[j] for j in range(n + 1)]

        def err(x):
            return w(x) * (sum(c[j] * x**j for j in range(n + 1)) - f(x))

        # New reference: extrema of err on a fine grid, one per sign alternation
        grid = np.linspace(float(a), float(b), 20000)
        e = np.array([float(err(mp.mpf(g))) for g in grid])
        # split into sign runs, take argmax |e| per run
        runs = []
        start = 0
        for i in range(1, len(grid)):
            if np.sign(e[i]) != np.sign(e[i - 1]) and e[i] != 0:
                runs.append((start, i))
                start = i
        runs.append((start, len(grid)))
        ext = [max(range(s, t), key=lambda i: abs(e[i])) for s, t in runs]
        if len(ext) < m:
            break
        # keep the m consecutive extrema with the largest minimum magnitude
        best = max(range(len(ext) - m + 1), key=lambda s: min(abs(e[i]) for i in ext[s:s + m]))
        xs = [mp.mpf(grid[i]) for i in ext[best:best + m]]
    return c, max(abs(e))


def f32(x):
    return float(np.float32(float(x)))


def report(name, c, fn, xs, odd):
    c32 = [f32(v) for v in c]
    worst = 0.0
    for x in xs:
        s = x * x
        p = sum(mp.mpf(c32[j]) * s**j for j in range(len(c32)))
        v = x * p if odd else p
        worst = max(worst, abs(float(v - fn(x))))
    print(f"// {name}: max |error| of the f32-rounded coefficients in exact arithmetic: {worst:.3e}")
    for j, v in enumerate(c32):
        print(f"    {np.float32(v)!r:>}  // c{j}")
    return worst


if __name__ == "__main__":
    # atan: t*P(t^2) on [0,1]; f(s) = atan(sqrt s)/sqrt s, weight sqrt s
    fa = lambda s: mp.atan(mp.sqrt(s)) / mp.sqrt(s) if s > 0 else mp.mpf(1)
    wa = lambda s: mp.sqrt(s)
    for n in (6, 7, 8):
        c, e = remez(fa, wa, mp.mpf(0), mp.mpf(1), n)
        print(f"atan degree {2*n+1}: minimax error {e:.3e}")
        if n == 7 or n == 8:
            report(f"atan deg {2*n+1}", c, mp.atan, [mp.mpf(i) / 4000 for i in range(4001)], True)
    q = mp.pi / 4
    q2 = q * q
    fs = lambda s: mp.sin(mp.sqrt(s)) / mp.sqrt(s) if s > 0 else mp.mpf(1)
    ws = lambda s: mp.sqrt(s)
    for n in (3, 4):
        c, e = remez(fs, ws, mp.mpf(0), q2, n)
        print(f"sin degree {2*n+1}: minimax error {e:.3e}")
        report(f"sin deg {2*n+1}", c, mp.sin, [q * i / 2000 for i in range(2001)], True)
    fc = lambda s: mp.cos(mp.sqrt(s))
    wc = lambda s: mp.mpf(1)
    for n in (3, 4):
        c, e = remez(fc, wc, mp.mpf(0), q2, n)
        print(f"cos degree {2*n}: minimax error {e:.3e}")
        report(f"cos deg {2*n}", c, mp.cos, [q * i / 2000 for i in range(2001)], False)
