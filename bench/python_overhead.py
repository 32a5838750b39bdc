"""The cost of a Python call against the CLI and against the library itself, side by side in
one run: one launch of the reference launcher (no series) by
  - launcher.simulate (one Python call, one launch),
  - the `launcher simulate --json` process,
  - launcher.sweep of many cases (per launch: what the library costs without per-call overhead).
Prints the ratios. Run after `cargo build --release` and `pip install ./python`.
"""

import pathlib
import subprocess
import time

import launcher

ROOT = pathlib.Path(__file__).resolve().parents[1]
BINARY = ROOT / "target" / "release" / "launcher"


def per_call(f, n):
    f()
    start = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - start) / n


def main():
    python_call = per_call(lambda: launcher.simulate(output_step=None), 2000)
    cli_call = per_call(lambda: subprocess.run([str(BINARY), "simulate", "--json"],
                                               capture_output=True, check=True), 100)
    cases = [{"rocket_mass": 274.0}] * 20000
    start = time.perf_counter()
    launcher.sweep(cases)
    sweep_per_launch = (time.perf_counter() - start) / len(cases)
    print(f"launcher.simulate          {python_call * 1e6:9.1f} us per call")
    print(f"launcher simulate --json   {cli_call * 1e6:9.1f} us per process")
    print(f"launcher.sweep (2 cores)   {sweep_per_launch * 1e6:9.1f} us per launch")
    print(f"CLI process / Python call  {cli_call / python_call:9.1f}")
    print(f"Python call / sweep launch {python_call / sweep_per_launch:9.2f}")


if __name__ == "__main__":
    main()
