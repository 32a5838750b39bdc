"""The paper model (docs/model.md) in plain sympy + scipy, written for comparison with the
Rust tool: the way an engineer would otherwise do it. It derives M and f with sympy, lambdifies
them (with common-subexpression elimination), and integrates a launch with scipy's solve_ivp
(hold until release, slide until exit, both as terminal events).

    python3 bench/sympy_scipy.py     # prints the exit time and the time per launch
"""
import math
import sys
import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

REF = dict(g=9.81, m1=16000.0, m6=400.0, m2=3000.0, m3=1500.0, rhoA=200.0, m5=274.0, c=2.0e7,
           cs=5.0e7, l5=1.2, E=2.1e11, Iy=1.2e-4, mu=0.05, alpha=math.radians(45.0), l1=-0.2,
           l7=1.5, l2=-0.5, l11=0.7, l8=1.1, l3=2.8, l4=2.4, l6=1.2, l9=2.5, l10=6.3)
REF["Jr"] = REF["rhoA"] * REF["l10"] ** 3 / 3.0
FIT3 = (492.1433, -1488373.5, 957084.27, -96447.413, 699233.73)


def thrust(t):
    t = max(t, 0.0)
    c = FIT3
    return max(c[0] + c[1] * t + c[2] * t ** 1.5 + c[3] * t ** 3 + c[4] * math.sqrt(t), 0.0)


def equations(p, free=()):
    """M and f of M q'' = f as sympy expressions in q, q', the thrust Fp, the sliding switch
    and the parameters named in `free` (the rest substituted): (args, M, f)."""
    q = sp.symbols("xi0:4")
    v = sp.symbols("dxi0:4")
    lam, fp, sliding = sp.symbols("lam Fp s")
    n = {k: sp.Symbol(k) if k in free else sp.nsimplify(val) if k not in ("alpha",) else val
         for k, val in p.items()}
    x0, x1, x2, x3 = q

    def body(dx, dz):
        return sp.Matrix([dx - dz * x1, n["l6"] + x0 + dz + dx * x1])

    beta = n["alpha"] - x1
    e = sp.Matrix([-sp.cos(beta), sp.sin(beta)])
    nn = sp.Matrix([sp.sin(beta), sp.cos(beta)])
    phi = lambda x: (x ** 2 - n["l9"] * x) / (n["l10"] * (n["l10"] - n["l9"]))
    S = body(n["l1"], n["l7"]) + x2 * e + x3 * phi(x2) * nn

    def vel(r):
        return sum((r.diff(qi) * vi for qi, vi in zip(q, v)), sp.zeros(2, 1))

    half = sp.Rational(1, 2)
    T = half * n["m5"] * vel(S).dot(vel(S))
    for m, dx, dz in [("m1", 0, 0), ("m6", n["l3"], 0), ("m6", -n["l4"], 0), ("m2", n["l2"], n["l11"]), ("m3", n["l2"], n["l8"])]:
        r = body(dx, dz)
        T += half * n[m] * vel(r).dot(vel(r))
    T += half * n["rhoA"] * sp.integrate((v[3] * phi(lam)) ** 2, (lam, 0, n["l10"])) + half * n["Jr"] * v[1] ** 2
    g = n["g"]
    G5, q4 = n["m5"] * g, n["rhoA"] * g
    V = half * n["c"] * ((x0 + n["l3"] * x1) ** 2 + (x0 - n["l4"] * x1) ** 2)
    V += n["m1"] * g * (n["l6"] + x0) + half * n["cs"] * n["l5"] ** 2 * x1 ** 2
    V += n["m6"] * g * (2 * (n["l6"] + x0) + (n["l3"] - n["l4"]) * x1)
    V += n["m2"] * g * (n["l6"] + x0 + n["l2"] * x1 + n["l11"]) + n["m3"] * g * (n["l6"] + n["l8"] + x0 + n["l2"] * x1)
    eta = x3 * phi(lam)
    V += n["E"] * n["Iy"] / 2 * sp.integrate(sp.diff(eta, lam, 2) ** 2, (lam, 0, n["l10"]))
    N1 = q4 * sp.sin(beta) * (n["l10"] - lam)
    N2 = N1 + G5 * n["mu"] * sp.cos(beta) + G5 * sp.sin(beta)
    d1 = sp.diff(eta, lam) ** 2 / 2
    V += sp.integrate(N2 * d1, (lam, 0, x2)) + sp.integrate(N1 * d1, (lam, x2, n["l10"]))
    FK = (G5 * x2 + half * q4 * n["l10"] * n["l10"]) * sp.cos(beta) / n["l9"]
    Ft1 = q4 * (n["l10"] - lam) * sp.cos(beta)
    Ft2 = (q4 * (n["l10"] - lam) + G5) * sp.cos(beta)
    w = x3 * (lam - n["l9"]) / (n["l10"] * (n["l10"] - n["l9"])) / 2
    V += sp.integrate((Ft2 - FK) * w, (lam, 0, x2)) + sp.integrate((Ft1 - FK) * w, (lam, x2, n["l9"])) + sp.integrate(Ft1 * w, (lam, n["l9"], n["l10"]))
    V += G5 * S[1]
    axial = fp - sliding * n["mu"] * G5 * sp.cos(beta)
    Q = [axial * e.dot(S.diff(qi)) for qi in q]
    M = sp.Matrix(4, 4, lambda i, j: sp.diff(T, v[i], v[j]))
    f = [Q[i] + sp.diff(T, q[i]) - sp.diff(V, q[i]) - sum(sp.diff(T, v[i], q[k]) * v[k] for k in range(4)) for i in range(4)]
    args = list(q) + list(v) + [fp, sliding] + [n[k] for k in free]
    return args, M, f


def derive(p):
    args, M, f = equations(p)
    return sp.lambdify(args, M, "numpy", cse=True), sp.lambdify(args, f, "numpy", cse=True)


def launch(Mf, ff, p, method="RK45", rtol=1e-9, atol=1e-11):
    G5 = p["m5"] * p["g"]
    rest = lambda z: np.array(ff(z[0], z[1], 0.0, z[2], 0, 0, 0, 0, 0.0, 0.0))[[0, 1, 3]]
    z = fsolve(rest, [-0.005, 0.0, 0.0], xtol=1e-14)
    y0 = np.array([z[0], z[1], 0.0, z[2], 0, 0, 0, 0], dtype=float)

    def rhs(t, y, sliding):
        args = (*y, thrust(t), sliding)
        M = np.array(Mf(*args), dtype=float)
        f = np.array(ff(*args), dtype=float)
        a = np.zeros(4)
        if sliding:
            a = np.linalg.solve(M, f)
        else:
            idx = [0, 1, 3]
            a[idx] = np.linalg.solve(M[np.ix_(idx, idx)], f[idx])
        return np.concatenate([y[4:], a])

    def release(t, y, sliding):
        beta = p["alpha"] - y[1]
        return thrust(t) - G5 * (math.sin(beta) + p["mu"] * math.cos(beta))
    release.terminal, release.direction = True, 1

    def leave(t, y, sliding):
        return y[2] - p["l10"]
    leave.terminal, leave.direction = True, 1

    opts = dict(method=method, rtol=rtol, atol=atol)
    held = solve_ivp(rhs, (0.0, 5.0), y0, events=release, args=(0.0,), **opts)
    t_rel = held.t_events[0][0]
    slide = solve_ivp(rhs, (t_rel, 5.0), held.y_events[0][0], events=leave, args=(1.0,), **opts)
    return t_rel, slide.t_events[0][0]


def main():
    start = time.perf_counter()
    Mf, ff = derive(REF)
    derivation = time.perf_counter() - start
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    launch(Mf, ff, REF)  # warm-up
    start = time.perf_counter()
    for _ in range(runs):
        t_rel, t_exit = launch(Mf, ff, REF)
    each = (time.perf_counter() - start) / runs
    print(f"sympy derivation + lambdify: {derivation:.2f} s")
    print(f"release {t_rel:.9e} s, exit {t_exit:.12f} s")
    print(f"one launch (scipy solve_ivp RK45, rtol 1e-9): {each * 1e3:.1f} ms over {runs} runs")
    print(f"RESULT python_launch_seconds {each:e}")
    print(f"RESULT python_exit_time_s {t_exit:.15f}")


if __name__ == "__main__":
    main()
