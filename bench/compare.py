"""Side by side in one run, one core each: this tool's `launcher sweep` against the compiled peer
(bench/compiled_peer: sympy's M and f printed as C under a C DOP853, `cc -O3 -march=native`)
and against sympy + scipy (bench/sympy_scipy.py), at equal accuracy.

Every launch's exit time is compared with a converged reference (the tool's DOP853 at rtol
1e-14). For each program and each accuracy goal the cheapest tolerance that meets the goal on
every launch of the sweep is found, and the ratio of the times per launch is printed.

    python3 bench/compare.py [LAUNCHES]      # default 2000 (scipy: the reference launch)

Needs cc, and python3 with sympy, scipy and numpy. Not part of the tests.
"""
import csv
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAUNCHER = os.path.join(ROOT, "target", "release", "launcher")
GOALS = [1e-9, 1e-10, 1e-11, 1e-12]
RTOLS = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13]
ONE_CORE = dict(os.environ, RAYON_NUM_THREADS="1")


def tool(n, method, rtol, atol, work):
    out = os.path.join(work, f"tool-{method}-{rtol:g}")
    start = time.perf_counter()
    subprocess.run([LAUNCHER, "sweep", "--vary", f"rocket_mass=274:600:{n}", "--method", method,
                    "--rtol", repr(rtol), "--atol", repr(atol), "--out", out],
                   env=ONE_CORE, stdout=subprocess.DEVNULL, check=True)
    seconds = time.perf_counter() - start
    with open(os.path.join(out, "summary.csv")) as f:
        exits = [float(r["exit_time_s"]) for r in csv.DictReader(f)]
    return exits, seconds / n


def peer(binary, n, rtol, atol, work):
    out = os.path.join(work, f"peer-{rtol:g}.csv")
    text = subprocess.run([binary, str(n), repr(rtol), repr(atol), out], check=True,
                          capture_output=True, text=True).stdout
    us = float(next(l.split()[2] for l in text.splitlines() if "peer_us_per_launch" in l))
    with open(out) as f:
        exits = [float(r["exit_time_s"]) for r in csv.DictReader(f)]
    return exits, us * 1e-6


def build_peer(work):
    here = os.path.join(ROOT, "bench", "compiled_peer")
    model = os.path.join(work, "model.c")
    with open(model, "w") as f:
        subprocess.run([sys.executable, os.path.join(here, "generate.py")], stdout=f, check=True)
    binary = os.path.join(work, "peer")
    subprocess.run(["cc", "-O3", "-march=native", "-I", here, "-o", binary,
                    os.path.join(here, "peer.c"), model, "-lm"], check=True)
    return binary


def worst(exits, reference):
    return max(abs(a - b) for a, b in zip(exits, reference))


def cheapest(rows, goal):
    ok = [r for r in rows if r[2] <= goal]
    return min(ok, key=lambda r: r[1]) if ok else None


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    subprocess.run(["cargo", "build", "--release", "-q"], cwd=ROOT, check=True)
    with tempfile.TemporaryDirectory() as work:
        binary = build_peer(work)
        reference, _ = tool(n, "dop853", 1e-14, 1e-16, work)
        programs = [
            ("launcher dop853", lambda r: tool(n, "dop853", r, r * 1e-2, work)),
            ("launcher dopri5", lambda r: tool(n, "dopri5", r, r * 1e-2, work)),
            ("compiled peer (C DOP853)", lambda r: peer(binary, n, r, r * 1e-2, work)),
        ]
        # Three rounds, every setting once per round, the fastest kept: the machine's noise
        # falls on all alike.
        ladders = {name: {} for name, _ in programs}
        for _ in range(3):
            for name, run in programs:
                for rtol in RTOLS:
                    exits, seconds = run(rtol)
                    best = ladders[name].get(rtol, (rtol, seconds, worst(exits, reference)))
                    ladders[name][rtol] = (rtol, min(best[1], seconds), best[2])
        ladders = {name: list(rows.values()) for name, rows in ladders.items()}
        print(f"\n{n} launches (rocket mass 274-600 kg), one core, exit-time error against the "
              "tool's DOP853 at rtol 1e-14; atol = rtol/100")
        print(f"{'program':26} {'rtol':>7} {'us/launch':>10} {'max error [s]':>14}")
        for name, rows in ladders.items():
            for rtol, seconds, error in rows:
                print(f"{name:26} {rtol:7.0e} {seconds * 1e6:10.1f} {error:14.2e}")
        PEER = "compiled peer (C DOP853)"
        launcher_rows = [r for k, rows in ladders.items() if k.startswith("launcher") for r in rows]

        def launcher_at(goal):
            """The tool's cheapest setting, of either method, meeting `goal`."""
            return cheapest(launcher_rows, goal)

        print(f"\nat equal accuracy (the cheapest tolerance meeting the goal on every launch):")
        print(f"{'goal [s]':>9} {'launcher [us]':>14} {'peer [us]':>10} {'peer / launcher':>16}")
        for goal in GOALS:
            mine, theirs = launcher_at(goal), cheapest(ladders[PEER], goal)
            if mine and theirs:
                print(f"{goal:9.0e} {mine[1] * 1e6:14.1f} {theirs[1] * 1e6:10.1f} "
                      f"{theirs[1] / mine[1]:16.2f}")
            else:
                print(f"{goal:9.0e}  not reached by {'launcher' if not mine else 'the peer'}")
        mine, theirs = launcher_at(1e-11), cheapest(ladders[PEER], 1e-11)
        if mine and theirs:
            print(f"RESULT peer_ratio_at_1e-11 {theirs[1] / mine[1]:.3f}")

        # sympy + scipy: the reference launch (its M and f hold the reference rocket mass).
        sys.path.insert(0, os.path.join(ROOT, "bench"))
        import sympy_scipy as ss
        Mf, ff = ss.derive(ss.REF)
        runs, start = 5, time.perf_counter()
        for _ in range(runs):
            exit_time = ss.launch(Mf, ff, ss.REF, method="DOP853", rtol=1e-12, atol=1e-14)[1]
        scipy_seconds = (time.perf_counter() - start) / runs
        scipy_error = abs(exit_time - reference[0])
        mine = launcher_at(scipy_error)
        print(f"\nsympy + scipy (solve_ivp DOP853, rtol 1e-12, the reference launch): "
              f"{scipy_seconds * 1e3:.1f} ms per launch, error {scipy_error:.2e} s (its release "
              "ignores the launcher pressing the rocket back: docs/performance.md)")
        print(f"launcher at that accuracy: {mine[1] * 1e6:.1f} us: ratio {scipy_seconds / mine[1]:.0f}x")


if __name__ == "__main__":
    main()
