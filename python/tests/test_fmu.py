"""The FMU (`launcher fmu`) checked by an independent importer, fmpy: its description
validates; Model Exchange (fmpy's CVode) and Co-Simulation reproduce `launcher simulate`;
its directional derivatives are central differences of its own derivatives; a state saved
before the release and restored replays the launch bit for bit."""

import json
import subprocess

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi3 import FMU3Model, FMU3Slave  # noqa: E402, F401
from fmpy.validation import validate_fmu  # noqa: E402

from conftest import ROOT  # noqa: E402

MODELS = ["paper", "complete", "complete_4"]


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """Each model's FMU, its binary built (nothing to do when it is fresh)."""
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "launcher-fmu"], cwd=ROOT, check=True)
    binary = ROOT / "target" / "release" / "launcher"
    if not binary.exists():
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    folder = tmp_path_factory.mktemp("fmu")
    paths = {}
    for model in MODELS:
        path = folder / f"{model}.fmu"
        subprocess.run([str(binary), "fmu", "--model", model, "--out", str(path)], check=True,
                       capture_output=True)
        paths[model] = str(path)
    return paths


def launch(cli, model):
    out = cli("simulate", "--model", model, "--json", "--output-step", "1e-3", "--out",
              ROOT / "target" / f"fmu-check-{model}")
    summary = json.loads(out.stdout)
    import pandas as pd
    series = pd.read_csv(ROOT / "target" / f"fmu-check-{model}" / "series.csv")
    return summary, series


@pytest.mark.parametrize("model", MODELS)
def test_the_fmu_validates_and_both_interfaces_reproduce_the_launch(fmus, cli, model):
    assert validate_fmu(fmus[model]) == []
    summary, series = launch(cli, model)
    outputs = ["tip_deflection", "ground_compression_a", "dxi2", "exit_time", "exit_speed"]
    me = fmpy.simulate_fmu(fmus[model], fmi_type="ModelExchange", stop_time=1.0, output_interval=1e-3,
                           relative_tolerance=1e-10, output=outputs)
    cs = fmpy.simulate_fmu(fmus[model], fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-3,
                           output=outputs)
    exit_time, exit_speed = summary["exit_time_s"], summary["exit_speed_m_s"]
    tip = summary["tip_deflection_at_exit_m"]
    rel = lambda a, b: abs(a / b - 1)  # noqa: E731
    print(f"{model}: ME exit {rel(me['time'][-1], exit_time):.1e}, speed {rel(me['dxi2'][-1], exit_speed):.1e}, "
          f"tip {rel(me['tip_deflection'][-1], tip):.1e}; CS exit {rel(cs['exit_time'][-1], exit_time):.1e}, "
          f"speed {rel(cs['exit_speed'][-1], exit_speed):.1e}, tip {rel(cs['tip_deflection'][-1], tip):.1e}")
    # Model Exchange ends at the exit event: its last row is the exit.
    assert me["time"][-1] == pytest.approx(exit_time, rel=1e-6)
    assert me["dxi2"][-1] == pytest.approx(exit_speed, rel=1e-6)
    assert me["tip_deflection"][-1] == pytest.approx(tip, rel=1e-6)
    # Co-Simulation reports the exit as its outputs, and its state stays at the exit.
    assert cs["exit_time"][-1] == pytest.approx(exit_time, rel=1e-6)
    assert cs["exit_speed"][-1] == pytest.approx(exit_speed, rel=1e-6)
    assert cs["tip_deflection"][-1] == pytest.approx(tip, rel=1e-6)
    # The series at the output points, against each channel's largest value.
    grid = series[series["t_s"] < exit_time - 1e-9]
    for name, column in [("tip_deflection", "tip_deflection_m"), ("ground_compression_a", "ground_compression_a_m")]:
        scale = np.max(np.abs(grid[column]))
        for result in (me, cs):
            values = np.interp(grid["t_s"], result["time"], result[name])
            worst = np.max(np.abs(values - grid[column])) / scale
            print(f"  {name} series: worst {worst:.1e} of its largest value")
            assert worst < 1e-6, (model, name, worst)


def instance(path, kind):
    md = read_model_description(path)
    folder = extract(path)
    cls = FMU3Model if kind == "me" else FMU3Slave
    identifier = (md.modelExchange if kind == "me" else md.coSimulation).modelIdentifier
    fmu = cls(guid=md.guid, unzipDirectory=folder, modelIdentifier=identifier, instanceName="check")
    fmu.instantiate()
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return md, fmu


@pytest.mark.parametrize("model", ["paper", "complete_4"])
def test_directional_derivatives_are_differences_of_the_derivatives(fmus, model):
    # Part-way up the ramp, the rocket sliding.
    md, cs = instance(fmus[model], "cs")
    t = 0.0
    for _ in range(10):
        cs.doStep(t, 1e-2)
        t += 1e-2
    variables = md.modelVariables
    states = [v.valueReference for v in variables if v.causality == "local" and v.initial == "calculated"
              and not v.name.startswith(("der(", "indicator_"))]
    derivatives = [d.variable.valueReference for d in md.derivatives]
    outputs = [v.valueReference for v in variables if v.causality == "output" and v.variability == "continuous"
               and v.name != "thrust"]
    assert len(states) == len(derivatives)
    x = cs.getFloat64(states)

    def at(state):
        cs.setFloat64(states, state)
        return np.array(cs.getFloat64(derivatives)), np.array(cs.getFloat64(outputs))

    worst = {"derivatives": 0.0, "outputs": 0.0}
    base = at(x)
    for j in range(len(states)):
        h = 1e-4 * max(abs(x[j]), 1e-3)
        plus, minus = list(x), list(x)
        plus[j] += h
        minus[j] -= h
        (dp, op), (dm, om) = at(plus), at(minus)
        at(x)
        for name, unknowns, difference, scale in [
            ("derivatives", derivatives, (dp - dm) / (2 * h), np.abs(base[0])),
            ("outputs", outputs, (op - om) / (2 * h), np.abs(base[1])),
        ]:
            exact = np.array(cs.getDirectionalDerivative(unknowns, [states[j]], [1.0]))
            # Against the difference, where the column is not zero.
            size = max(np.max(np.abs(difference)), np.max(np.abs(exact)), 1e-300)
            worst[name] = max(worst[name], np.max(np.abs(exact - difference)) / size)
    cs.terminate()
    cs.freeInstance()
    print(model, worst)
    assert worst["derivatives"] < 1e-5 and worst["outputs"] < 1e-5, worst


def test_a_state_saved_before_the_release_and_restored_replays_the_launch_bit_for_bit(fmus):
    md, cs = instance(fmus["complete"], "cs")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    cs.doStep(0.0, 1e-6)  # the release is at 4.8 us

    def run_out(t):
        while True:
            _, terminate, _, last = cs.doStep(t, 1e-3)
            t = last
            if terminate:
                return cs.getFloat64([vr["exit_time"], vr["exit_speed"], vr["tip_deflection"], vr["release_time"]])

    state = cs.getFMUState()
    first = run_out(1e-6)
    cs.setFMUState(state)
    second = run_out(1e-6)
    restored = cs.deserializeFMUState(cs.serializeFMUState(state))
    cs.setFMUState(restored)
    third = run_out(1e-6)
    cs.freeFMUState(state)
    cs.terminate()
    cs.freeInstance()
    assert first[3] > 1e-6 and first[1] > 60
    assert first == second == third


def test_a_thrust_input_drives_the_fmu_as_a_thrust_table_drives_the_cli(fmus, cli, tmp_path):
    # A motor of constant 45 kN from ignition: released at once, out at about 0.28 s.
    table = tmp_path / "thrust.csv"
    table.write_text("t [s],F [N]\n0,45000\n2,45000\n")
    summary = json.loads(cli("simulate", "--model", "paper", "--thrust-table", table, "--json").stdout)
    signal = np.array([(0.0, 45000.0), (2.0, 45000.0)], dtype=[("time", np.float64), ("thrust_input", np.float64)])
    for kind in ("ModelExchange", "CoSimulation"):
        result = fmpy.simulate_fmu(fmus["paper"], fmi_type=kind, stop_time=1.0, output_interval=1e-3,
                                   relative_tolerance=1e-10, start_values={"use_thrust_input": True},
                                   input=signal, output=["exit_time", "thrust", "dxi2"])
        exit_time = result["time"][-1] if kind == "ModelExchange" else result["exit_time"][-1]
        assert exit_time == pytest.approx(summary["exit_time_s"], rel=1e-6), kind
        assert result["thrust"][1] == pytest.approx(45000.0)
