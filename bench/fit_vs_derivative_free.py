"""Launches a fit needs: `launcher.fit` (Levenberg–Marquardt with the exact Jacobian of the
variational equations, one launch per iteration) against derivative-free optimisers of
scipy (Nelder–Mead, differential evolution) minimising the same weighted least squares, side
by side in one run, on the same record: the three support and tip accelerometers of a launch
of the complete model at drawn values, with white noise at 20 dB, fitted for ground
stiffness, ground damping and ramp modulus from the reference values.

Run after `cargo build --release` and `pip install ./python scipy`. Prints, for each method,
the launches used, the wall time, the cost reached relative to the fit's, and the estimates.
"""

import time

import numpy as np
import scipy.optimize

import launcher

DAMPED = {"ramp_damping": 1e-4, "girder_damping": 1e4}
START = {"ground_stiffness": 2e7, "ground_damping": 2e5, "ramp_modulus": 2.1e11}
TRUTH = {"ground_stiffness": 2.6e7, "ground_damping": 1.5e5, "ramp_modulus": 1.8e11}
CHANNELS = [
    "ground_compression_a_acceleration_m_s2",
    "ground_compression_d_acceleration_m_s2",
    "tip_deflection_acceleration_m_s2",
]
STEP, END = 2e-4, 0.195


def channels_at(values):
    series = launcher.simulate("complete", output_step=STEP, **DAMPED, **values).series
    return series[series["t_s"] <= END + 1e-12][["t_s"] + CHANNELS].reset_index(drop=True)


def main():
    record = channels_at(TRUTH)
    rng = np.random.default_rng(2026)
    for c in CHANNELS:
        record[c] += 0.1 * record[c].std(ddof=0) * rng.standard_normal(len(record))
    keys = list(START)

    start = time.perf_counter()
    found = launcher.fit(record, keys, model="complete", **DAMPED, **START)
    lm_time = time.perf_counter() - start
    weights = {c["channel"]: c["weight"] for c in found["channels"]}

    launches = 0

    def cost_at(theta):
        nonlocal launches
        launches += 1
        values = {k: float(np.exp(t)) for k, t in zip(keys, theta)}
        try:
            fitted = channels_at(values)
        except ValueError:
            return np.inf
        if len(fitted) != len(record):
            return np.inf
        return 0.5 * sum(float(np.sum((weights[c] * (fitted[c] - record[c])) ** 2)) for c in CHANNELS)

    lm_theta = np.log([found["estimates"][k] for k in keys])
    lm_cost = cost_at(lm_theta)
    launches = 0
    rows = [("launcher.fit (LM, exact Jacobian)", found["launches"], lm_time, lm_cost,
             [found["estimates"][k] for k in keys])]

    theta0 = np.log([START[k] for k in keys])
    start = time.perf_counter()
    nm = scipy.optimize.minimize(cost_at, theta0, method="Nelder-Mead",
                                 options={"xatol": 1e-5, "fatol": 1e-6 * lm_cost, "maxfev": 20000})
    rows.append(("scipy Nelder-Mead", launches, time.perf_counter() - start, nm.fun,
                 list(np.exp(nm.x))))

    launches = 0
    bounds = [(t - np.log(2.0), t + np.log(2.0)) for t in theta0]
    start = time.perf_counter()
    de = scipy.optimize.differential_evolution(cost_at, bounds, seed=1, tol=1e-8, polish=False,
                                               maxiter=1000)
    rows.append(("scipy differential evolution", launches, time.perf_counter() - start, de.fun,
                 list(np.exp(de.x))))

    print(f"{'method':36} {'launches':>9} {'time [s]':>9} {'cost / fit':>11}  estimates ({', '.join(keys)})")
    for name, n, t, cost, est in rows:
        print(f"{name:36} {n:>9} {t:>9.2f} {cost / lm_cost:>11.6f}  " + ", ".join(f"{e:.6e}" for e in est))
    print(f"truth{'':69}" + ", ".join(f"{TRUTH[k]:.6e}" for k in keys))
    for name, n, t, _, _ in rows[1:]:
        print(f"{name}: {n / found['launches']:.0f} x the launches, {t / lm_time:.0f} x the time of launcher.fit")


if __name__ == "__main__":
    main()
