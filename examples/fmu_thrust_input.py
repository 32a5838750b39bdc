"""The launcher as an FMU in fmpy with a measured thrust table, beside the command line's
launch with the same table, two ways:

- the table built into the FMU (`launcher fmu --thrust-table FILE`): the FMU interpolates it
  as the tool does, and agrees with `launcher simulate --thrust-table FILE` to the tolerance;
- the table connected to the FMU's `thrust_input` (with `use_thrust_input = true`): fmpy holds
  an input constant over each communication step, so the launch follows a staircase of the
  table and comes closer as the step shrinks.

    cargo build --release && cargo build --release -p launcher-fmu
    python3 examples/fmu_thrust_input.py complete_4 examples/thrust_measured.csv

Writes fmu_thrust_input.png: the ramp tip's deflection from each, and their differences.
"""

import json
import pathlib
import subprocess
import sys
import tempfile

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
LAUNCHER = str(ROOT / "target" / "release" / "launcher")


def main(model, table):
    folder = pathlib.Path(tempfile.mkdtemp())
    built_in, plain = folder / "with_table.fmu", folder / "plain.fmu"
    subprocess.run([LAUNCHER, "fmu", "--model", model, "--thrust-table", table, "--out", built_in], check=True)
    subprocess.run([LAUNCHER, "fmu", "--model", model, "--out", plain], check=True)
    summary = json.loads(subprocess.run(
        [LAUNCHER, "simulate", "--model", model, "--thrust-table", table, "--output-step", "1e-4",
         "--out", folder / "cli", "--json"], capture_output=True, text=True, check=True).stdout)
    series = pd.read_csv(folder / "cli" / "series.csv")

    a = fmpy.simulate_fmu(str(built_in), fmi_type="ModelExchange", stop_time=1.0, output_interval=1e-4,
                          relative_tolerance=1e-10, output=["tip_deflection"])
    rows = np.loadtxt(table, delimiter=",", skiprows=1)
    signal = np.array([tuple(r) for r in rows], dtype=[("time", np.float64), ("thrust_input", np.float64)])
    b = fmpy.simulate_fmu(str(plain), fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-4,
                          start_values={"use_thrust_input": True}, input=signal,
                          output=["tip_deflection", "exit_time"])

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    top.plot(series["t_s"], 1e3 * series["tip_deflection_m"], label="launcher simulate --thrust-table")
    top.plot(a["time"], 1e3 * a["tip_deflection"], "--", label="FMU with the table built in (ME, CVode)")
    top.plot(b["time"], 1e3 * b["tip_deflection"], ":", label="FMU with the table as its input (CS, 0.1 ms)")
    top.set_ylabel("tip deflection [mm]")
    top.legend()
    grid = series[series["t_s"] <= min(a["time"][-1], summary["exit_time_s"])]
    for result, label in [(a, "built in"), (b, "as input")]:
        on_grid = np.interp(grid["t_s"], result["time"], result["tip_deflection"])
        bottom.plot(grid["t_s"], 1e3 * (on_grid - grid["tip_deflection_m"]), label=label)
    bottom.set_ylabel("FMU − CLI [mm]")
    bottom.set_xlabel("t [s]")
    bottom.legend()
    fig.suptitle(f"{model}, a measured thrust: exit at {summary['exit_time_s']:.6f} s (CLI),\n"
                 f"{a['time'][-1]:.6f} s (built in), {b['exit_time'][-1]:.6f} s (as input)")
    fig.tight_layout()
    fig.savefig("fmu_thrust_input.png", dpi=100)
    print(f"exit: CLI {summary['exit_time_s']:.9f} s, built in {a['time'][-1]:.9f} s, "
          f"as input {b['exit_time'][-1]:.9f} s")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
