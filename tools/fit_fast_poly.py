#!/usr/bin/env python3
"""Derives the minimax coefficients of the `Fast` backend (src/math/fast_*.rs).

Run: python3 tools/fit_fast_poly.py   (numpy + mpmath; prints Rust constants and the max errors)

- atan(u), u in [-1, 1] (fast_atan2.rs): the [5/4] rational u*P(u^2)/Q(u^2), minimax in
  absolute error by linear programming (bisection on the error bound E; for fixed E the
  conditions |u*P - atan*Q| <= E*Q are linear in the coefficients), with P(1)/Q(1) pinned to the
  f32 value of pi/4 so that atan2(0, x) comes out exactly 0. Coefficients are rounded to f32 one
  at a time, re-solving for the rest after each, then the +-2-ulp neighbourhood is searched with
  the f32 evaluation itself (numpy float32, the kernel's operation order).
- sin(r), cos(r), r in [-pi/4, pi/4] (fast_sincos.rs): Remez exchange on r*P(r^2) and P(r^2).
The f32 evaluation error of the whole kernels is measured by the Rust sweeps in
tests/backend_fast.rs. Takes a few minutes.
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
        grid = np.linspace(float(a), float(b), 4000)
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


def fit_atan_rational(n_p=3, n_q=2):
    import itertools
    from scipy.optimize import linprog

    F = np.float32
    t = np.unique(np.concatenate([np.linspace(0, 1, 3000), 1 - np.logspace(-7, 0, 300)]))
    s, f = t * t, np.arctan(t)
    pm = np.stack([t * s**i for i in range(n_p)], 1)
    qm = np.stack([s**j for j in range(1, n_q + 1)], 1)
    PM = np.hstack([pm, np.zeros_like(qm)])
    QM = np.hstack([np.zeros_like(pm), qm])
    pi4 = float(F(np.pi / 4))

    def feasible(e, fixed):
        a_ub = np.vstack([PM - (f + e)[:, None] * QM, -PM + (f - e)[:, None] * QM, -QM])
        b_ub = np.concatenate([f + e, -(f - e), np.full(len(t), 0.5)])
        bounds = [(fixed[i], fixed[i]) if i in fixed else (None, None) for i in range(n_p + n_q)]
        a_eq = np.array([[1.0] * n_p + [-pi4] * n_q])
        r = linprog(np.zeros(n_p + n_q), A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=[pi4],
                    bounds=bounds, method="highs")
        return r.x if r.status == 0 else None

    def fit(fixed):
        lo, hi, best = 1e-10, 1e-3, None
        for _ in range(45):
            mid = np.sqrt(lo * hi)
            x = feasible(mid, fixed)
            if x is None:
                lo = mid
            else:
                hi, best = mid, x
        return hi, best

    def ev(u, c):
        u = F(u)
        s = u * u
        p = F(0)
        for k in reversed(range(n_p)):
            p = p * s + F(c[k])
        q = F(0)
        for k in reversed(range(n_q)):
            q = q * s + F(c[n_p + k])
        q = q * s + F(1)
        return (u * p) / q

    tt = np.float32(np.linspace(0, 1, 300001))

    def err(c, grid):
        return np.max(np.abs(ev(grid, c).astype(np.float64) - np.arctan(grid.astype(np.float64))))

    e, x = fit({})
    print(f"atan [{2*n_p-1}/{2*n_q}] rational: minimax {e:.3e} rad (exact coefficients)")
    fixed = {}
    for idx in [n_p + n_q - 1, n_p - 1, n_p + n_q - 2, 1, 0][: n_p + n_q]:
        _, x = fit(fixed)
        fixed[idx] = float(F(x[idx]))
    _, x = fit(fixed)
    c = [F(v) for v in x]
    best = None
    for d in itertools.product(range(-2, 3), repeat=n_p + n_q):
        cc = list(c)
        for i, k in enumerate(d):
            for _ in range(abs(k)):
                cc[i] = np.nextafter(cc[i], F(10) if k > 0 else F(-10))
        if ev(1, cc) != F(np.pi / 4):
            continue
        e32 = err(cc, tt[::10])
        if best is None or e32 < best[0]:
            best = (e32, cc)
    _, cc = best
    print(f"// atan: max |error| of the f32 evaluation on a 300001-point grid: {err(cc, tt):.3e}")
    print("    ATAN_P:", [repr(v) for v in cc[:n_p]])
    print("    ATAN_Q:", [repr(v) for v in cc[n_p:]])


if __name__ == "__main__":
    fit_atan_rational()
    q = mp.pi / 4
    q2 = q * q
    fs = lambda s: mp.sin(mp.sqrt(s)) / mp.sqrt(s) if s > 0 else mp.mpf(1)
    ws = lambda s: mp.sqrt(s)
    c, e = remez(fs, ws, mp.mpf(0), q2, 3)
    print(f"sin degree 7: minimax error {e:.3e}")
    report("sin deg 7", c, mp.sin, [q * i / 2000 for i in range(2001)], True)
    fc = lambda s: mp.cos(mp.sqrt(s))
    wc = lambda s: mp.mpf(1)
    c, e = remez(fc, wc, mp.mpf(0), q2, 4)
    print(f"cos degree 8: minimax error {e:.3e}")
    report("cos deg 8", c, mp.cos, [q * i / 2000 for i in range(2001)], False)
