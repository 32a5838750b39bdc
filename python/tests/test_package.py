"""The package against the CLI on the same cases (identical numbers), and bad input."""

import json

import numpy as np
import pandas as pd
import pytest

import launcher


def test_simulate_gives_the_cli_summary_and_series(cli, tmp_path):
    launch = launcher.simulate(rocket_mass=300, friction=0.04)
    out = cli("simulate", "--set", "rocket_mass=300", "--set", "friction=0.04",
              "--out", tmp_path, "--json")
    assert launch.summary == json.loads(out.stdout)
    series = pd.read_csv(tmp_path / "series.csv")
    assert list(launch.series.columns) == list(series.columns)
    # The CSV holds each number in shortest round-trip form: equal, not close.
    assert np.array_equal(launch.series.to_numpy(), series.to_numpy())
    # A heavier rocket than the reference's 274 kg leaves later.
    assert launch.summary["exit_time_s"] > launcher.simulate(output_step=None).summary["exit_time_s"]


def test_a_thrust_table_as_rows_equals_the_cli_with_the_file(cli, tmp_path):
    rows = [(0.0, 0.0), (0.01, 30000.0), (0.3, 30000.0), (0.31, 0.0)]
    path = tmp_path / "thrust.csv"
    path.write_text("t,F\n" + "".join(f"{t!r},{f!r}\n" for t, f in rows))
    from_rows = launcher.simulate(thrust_table=np.array(rows), output_step=None)
    from_file = launcher.simulate(thrust_table=str(path), output_step=None)
    out = json.loads(cli("simulate", "--thrust-table", path, "--json").stdout)
    assert from_rows.summary == from_file.summary == out
    assert from_rows.series.empty


def test_sweep_equals_the_cli_sweep_in_case_order(cli, tmp_path):
    masses, frictions = [250.0, 400.0, 650.0], [0.02, 0.08]
    cases = [{"rocket_mass": m, "friction": f} for m in masses for f in frictions]
    table = launcher.sweep(cases)
    cli("sweep", "--vary", "rocket_mass=250,400,650", "--vary", "friction=0.02,0.08",
        "--out", tmp_path)
    expected = launcher._table((tmp_path / "summary.csv").read_text())
    pd.testing.assert_frame_equal(table, expected)
    assert list(table["case"]) == list(range(6))
    assert (table["error"] == "").all()
    # A DataFrame of cases gives the same table.
    pd.testing.assert_frame_equal(launcher.sweep(pd.DataFrame(cases)), table)


def test_a_failed_case_carries_its_error_and_the_others_run():
    table = launcher.sweep([{"rocket_mass": 300}, {"rocket_mass": -5}, {"rocket_mass": 500}])
    assert table["error"][0] == "" and table["error"][2] == ""
    assert "rocket_mass" in table["error"][1] and "positive" in table["error"][1]
    assert table["exit_time_s"].isna().tolist() == [False, True, False]


def test_modes_sensitivity_limit_and_montecarlo_equal_the_cli(cli, tmp_path):
    assert launcher.modes(at_travel=3.0) == json.loads(
        cli("modes", "--at-travel", "3", "--json").stdout)
    assert launcher.sensitivity(model="one-dof") == json.loads(
        cli("sensitivity", "--model", "one-dof", "--json").stdout)
    verified = launcher.verify(model="complete", ramp_modes=2)
    assert verified == json.loads(
        cli("verify", "--model", "complete", "--ramp-modes", "2", "--json").stdout)
    assert verified["richer_model"] == "complete_4" and verified["verdicts_changed"] == []
    assert verified["statics"]["error"] < 1e-9
    lim = launcher.limit("ramp_length", 4, 12, "ramp_within_allowable", grid=9)
    assert lim == json.loads(cli("limit", "--vary", "ramp_length=4:12", "--criterion",
                                 "ramp_within_allowable", "--grid", "9", "--json").stdout)
    assert 8.4 < lim["value"] < 8.6
    dists = {"rocket_mass": "lognormal(274,0.5)", "thrust_scale": "normal(1,0.05)"}
    run = launcher.montecarlo(dists, 300, seed=4)
    cli("montecarlo", "--dist", "rocket_mass=lognormal(274,0.5)", "--dist",
        "thrust_scale=normal(1,0.05)", "--n", "300", "--seed", "4", "--out", tmp_path)
    assert run.summary == json.loads((tmp_path / "summary.json").read_text())
    pd.testing.assert_frame_equal(run.cases, launcher._table((tmp_path / "cases.csv").read_text()))


def test_params_models_and_parameters():
    p = launcher.params()
    assert p["rocket_mass"] == 274.0 and p["ramp_length"] == 6.3
    assert launcher.params(rocket_mass=500)["rocket_mass"] == 500.0
    table = launcher.parameters("complete")
    assert {"key", "value", "unit", "description", "derived"} <= set(table.columns)
    assert table.set_index("key").loc["chassis_pitch_inertia", "derived"]
    assert not launcher.parameters("complete", chassis_pitch_inertia=3e4).set_index("key").loc[
        "chassis_pitch_inertia", "derived"]
    assert "paper" in set(launcher.models()["name"])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: launcher.simulate(rocket_mas=3), "parameter `rocket_mas`: unknown key"),
        (lambda: launcher.simulate(rocket_mass=-1), "parameter `rocket_mass`: must be positive"),
        (lambda: launcher.simulate(rocket_mass="heavy"), "parameter `rocket_mass`: 'heavy' is not a number"),
        (lambda: launcher.simulate(rtol=1e-20), "`rtol` must lie in"),
        (lambda: launcher.simulate(contact="sticky"), "contact: unknown contact model \"sticky\""),
        (lambda: launcher.simulate(method="rk4"), "method: unknown method \"rk4\""),
        (lambda: launcher.simulate(model="nope"), "nope"),
        (lambda: launcher.simulate(thrust_table=[[0, 1, 2]]), "thrust_table: expected rows"),
        (lambda: launcher.simulate(thrust_table="/no/such/file.csv"), "thrust_table"),
        (lambda: launcher.sweep([{"rocket_mas": 3}]), "parameter `rocket_mas`"),
        (lambda: launcher.sweep([{"rocket_mass": "x"}]), "must be numbers"),
        (lambda: launcher.limit("ramp_length", 9, 4, "stable"), "LO < HI"),
        (lambda: launcher.limit("ramp_length", 4, 9, "steady"), "unknown"),
        (lambda: launcher.montecarlo({"rocket_mass": "normal(1)"}), "takes 2 numbers"),
        (lambda: launcher.montecarlo({"rocket_mass": "normal(274,1)"}, 0), "n must be at least 1"),
    ],
)
def test_bad_input_raises_value_error_with_the_cli_message(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert message in str(e.value)


def test_the_cli_message_is_the_same(cli):
    out = cli("simulate", "--set", "rocket_mass=-1", check=False)
    with pytest.raises(ValueError) as e:
        launcher.simulate(rocket_mass=-1)
    assert out.returncode == 1 and str(e.value) in out.stderr


def test_salvo_equals_the_cli_salvo(cli, tmp_path):
    damping = {"ramp_damping": 1e-4, "ground_damping": 2e4}
    s = launcher.salvo(3, 0.5, **damping)
    out = cli("salvo", "--rockets", "3", "--interval", "0.5", "--set", "ramp_damping=1e-4",
              "--set", "ground_damping=2e4", "--json", "--out", tmp_path)
    assert s.summary == json.loads(out.stdout)
    series = pd.read_csv(tmp_path / "series.csv")
    assert list(s.series.columns) == list(series.columns)
    assert np.array_equal(s.series.to_numpy(), series.to_numpy())
    assert set(s.series["rocket_on_ramp"]) == {0.0, 1.0, 2.0, 3.0}
    with pytest.raises(ValueError, match="launcher-only twin"):
        launcher.salvo(2, 1.0, model="paper")
    with pytest.raises(ValueError, match="before rocket 1 leaves the ramp"):
        launcher.salvo(2, 0.05)


def test_a_salvo_from_the_pack_equals_the_cli_salvo(cli):
    tubes = [(0.3, 0.1), (-0.3, 0.1), (0.3, -0.1)]
    s = launcher.salvo(3, 0.5, model="spatial", tubes=tubes, azimuth_deg=90)
    out = cli("salvo", "--model", "spatial", "--rockets", "3", "--interval", "0.5",
              "--tubes", "0.3:0.1,-0.3:0.1,0.3:-0.1", "--set", "azimuth_deg=90", "--json")
    assert s.summary == json.loads(out.stdout)
    assert [r["tube_lateral_offset_m"] for r in s.summary["rockets"]] == [0.3, -0.3, 0.3]
    # The tubes left and right throw the pack's direction to either side.
    yaw = [r["yaw_rate_at_exit_rad_s"] for r in s.summary["rockets"]]
    assert yaw[0] * yaw[1] < 0
    with pytest.raises(ValueError, match="2 tubes for 3 rockets"):
        launcher.salvo(3, 0.5, model="spatial", tubes=tubes[:2])
    with pytest.raises(ValueError, match="has no tubes"):
        launcher.salvo(3, 0.5, tubes=tubes)


def test_the_loads_reach_python_with_their_verdict():
    launch = launcher.simulate(model="complete_4")
    s = launch.summary
    # At rest the supports carry the whole weight; the cylinder the ramp's statics.
    assert 2.0e5 < s["static"]["support_force_a_n"] + s["static"]["support_force_d_n"] < 2.5e5
    assert s["max_ramp_bending_stress_pa"] > abs(s["static"]["ramp_bending_stress_at_support_pa"])
    assert s["ramp_stress_within_allowable"] is True
    for column in ("support_force_a_n", "girder_force_n", "ramp_bending_moment_at_support_n_m"):
        assert column in launch.series.columns
    # The paper model's one-term ramp has no shear, so no cylinder force.
    assert launcher.simulate(output_step=None).summary["max_cylinder_force_n"] is None
    frame = launcher.sweep([{"rocket_mass": 274.0}, {"rocket_mass": 600.0}], model="complete_4")
    assert frame["ramp_stress_within_allowable"].dtype == "boolean"
    assert frame["max_ramp_bending_stress_pa"].is_monotonic_increasing


def test_identify_finds_the_modes_of_the_decay_after_a_salvo(cli, tmp_path):
    damping = {"ramp_damping": 1e-4, "ground_damping": 2e4, "girder_damping": 1e4}
    s = launcher.salvo(1, 1.0, end=1.2, **damping)
    channels = ["ground_compression_a_m", "ground_compression_d_m", "tip_deflection_m", "tip_direction_rad"]
    found = launcher.identify(s.series, channels=channels, start=0.25)
    predicted = launcher.modes("complete_free", **damping)["damped_modes"]
    assert len(found["modes"]) == len(predicted) == 3
    for f, p in zip(found["modes"], predicted):
        assert abs(f["damped_frequency_hz"] / p["damped_frequency_hz"] - 1) < 1e-4
        assert abs(f["damping_ratio"] / p["damping_ratio"] - 1) < 1e-3
    s.series.to_csv(tmp_path / "record.csv", index=False)
    out = cli("identify", "--data", tmp_path / "record.csv", "--channels", ",".join(channels),
              "--from", "0.25", "--json")
    by_cli = json.loads(out.stdout)
    assert by_cli["order"] == found["order"]
    for a, b in zip(by_cli["modes"], found["modes"]):
        assert a["damped_frequency_hz"] == pytest.approx(b["damped_frequency_hz"], rel=1e-9)
    with pytest.raises(ValueError, match="no such column"):
        launcher.identify(s.series, channels=["nosuch"])


def test_fit_recovers_the_ground_from_noisy_accelerations_as_the_cli_does(cli, tmp_path):
    truth = {"ground_stiffness": 2.5e7, "ground_damping": 1.2e5}
    launch = launcher.simulate("complete", output_step=2e-4, **truth)
    channels = ["ground_compression_a_acceleration_m_s2", "tip_deflection_acceleration_m_s2"]
    record = launch.series[launch.series["t_s"] <= 0.195][["t_s"] + channels].copy()
    rng = np.random.default_rng(11)
    for c in channels:
        record[c] += 0.1 * record[c].std(ddof=0) * rng.standard_normal(len(record))
    keys = ["ground_stiffness", "ground_damping"]
    found = launcher.fit(record, keys, model="complete", ground_damping=2e5)
    for key in keys:
        lo, hi = found["ci95"][key]
        assert abs(found["estimates"][key] / truth[key] - 1) < 0.02
        assert lo < found["estimates"][key] < hi
    assert found["unidentifiable"] == []
    assert all(c["within_noise"] for c in found["channels"])
    record.to_csv(tmp_path / "record.csv", index=False, float_format="%.17g")
    out = cli("fit", "--data", tmp_path / "record.csv", "--model", "complete", "--set", "ground_damping=2e5",
              "--fit", ",".join(keys), "--json")
    by_cli = json.loads(out.stdout)
    for key in keys:
        assert by_cli["estimates"][key] == pytest.approx(found["estimates"][key], rel=1e-9)
    assert by_cli["launches"] == found["launches"]
    with pytest.raises(ValueError, match="no such key"):
        launcher.fit(record, ["soil"], model="complete")


def test_the_solver_choices_are_read_by_the_library_s_one_table(cli):
    # The same names, in any case, and the same refusal, from Python and the command line.
    by_python = launcher.simulate(contact="Unilateral", after_lift_off="STOP", output_step=None).summary
    by_cli = json.loads(cli("simulate", "--contact", "UNILATERAL", "--after-lift-off", "Stop", "--json").stdout)
    assert by_python["exit_time_s"] == by_cli["exit_time_s"]
    with pytest.raises(ValueError, match="unknown contact model \"sideways\": one of bilateral, unilateral"):
        launcher.simulate(contact="sideways")
    refused = cli("simulate", "--contact", "sideways", check=False)
    assert "unknown contact model \"sideways\": one of bilateral, unilateral" in refused.stderr


def test_the_free_motion_after_the_exit_reaches_python_as_the_cli_gives_it(cli):
    by_python = launcher.simulate("complete", after_exit=0.5, settle_margin=1.25,
                                  ground_damping=2e4, output_step=None).summary
    by_cli = json.loads(cli("simulate", "--model", "complete", "--after-exit", "0.5",
                            "--set", "ground_damping=2e4", "--json").stdout)
    assert by_python == by_cli
    after = by_python["after_exit"]
    assert after["free_model"] == "complete_free"
    assert after["min_ground_compression_a_time_s"] > by_python["exit_time_s"]
    assert by_python["stable_after_exit"] is True


def test_a_montecarlo_kept_in_a_folder_resumes_to_the_uninterrupted_run(cli, tmp_path):
    dists = {"rocket_mass": "lognormal(274,0.3)", "ground_stiffness": "normal(2.58e7,2e6)"}
    whole = launcher.montecarlo(dists, 600, seed=3, out=tmp_path / "whole")
    launcher.montecarlo(dists, 250, seed=3, out=tmp_path / "part")
    # A kill in the middle of a write leaves a torn last line; the resume cuts it off.
    with open(tmp_path / "part" / "cases.csv", "a", encoding="utf-8") as f:
        f.write("250,281.5,2.6")
    with pytest.raises(ValueError, match="holds the results of an earlier run"):
        launcher.montecarlo(dists, 600, seed=3, out=tmp_path / "part")
    with pytest.raises(ValueError, match="differs in seed"):
        launcher.montecarlo(dists, 600, seed=4, out=tmp_path / "part", resume=True)
    with pytest.raises(ValueError, match="fewer than the 250 cases"):
        launcher.montecarlo(dists, 100, seed=3, out=tmp_path / "part", resume=True)
    resumed = launcher.montecarlo(dists, 600, seed=3, out=tmp_path / "part", resume=True)
    assert resumed.summary == whole.summary
    for name in ["cases.csv", "summary.json", "summary.txt"]:
        assert (tmp_path / "part" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes()
    # The cases are the CLI's and the in-memory run's.
    cli("montecarlo", "--dist", "rocket_mass=lognormal(274,0.3)", "--dist",
        "ground_stiffness=normal(2.58e7,2e6)", "--n", "600", "--seed", "3", "--out",
        tmp_path / "cli")
    assert (tmp_path / "cli" / "cases.csv").read_bytes() == (tmp_path / "whole" / "cases.csv").read_bytes()
    assert launcher.montecarlo(dists, 600, seed=3).summary == whole.summary


def test_cases_that_cannot_run_count_as_the_user_chooses():
    # A normal mass of 274 ± 200 kg draws negative masses, which cannot run.
    dists = {"rocket_mass": "normal(274,200)"}
    left_out = launcher.montecarlo(dists, 400, seed=2)
    failing = launcher.montecarlo(dists, 400, seed=2, failed_runs="fail")
    errors = left_out.summary["errors"]
    assert errors > 0 and errors == failing.summary["errors"]
    assert left_out.summary["counted"] == 400 - errors
    assert failing.summary["counted"] == 400
    with pytest.raises(ValueError, match="failed_runs: `sometimes`: expected exclude or fail"):
        launcher.montecarlo(dists, 10, failed_runs="sometimes")


def test_the_solver_options_are_named_once_by_the_library(cli):
    assert set(launcher.solver_options()) == {
        "ramp_modes", "method", "rtol", "atol", "t_max", "contact", "after_lift_off",
        "allow_implausible", "after_exit", "settle_margin"}
    # Each reaches the launch as the CLI's flag does.
    given = dict(ramp_modes=2, method="dop853", rtol=1e-8, atol=1e-10, t_max=2.0,
                 contact="unilateral", after_lift_off="stop")
    launch = launcher.simulate("complete", output_step=None, **given)
    flags = [f for k, v in given.items() for f in (f"--{k.replace('_', '-')}", str(v))]
    assert launch.summary == json.loads(cli("simulate", "--model", "complete", *flags,
                                            "--json").stdout)
    assert launch.summary["model"] == "complete_2"
    with pytest.raises(ValueError, match=r"parameter `rocket_mass`: \[1, 2\] is not a number"):
        launcher.simulate(rocket_mass=[1, 2])
    with pytest.raises(ValueError, match="`ramp_modes` must be a whole number"):
        launcher.simulate(model="complete", ramp_modes=2.5)
    with pytest.raises(ValueError, match="`allow_implausible`: expected True or False"):
        launcher.simulate(allow_implausible="yes")
    with pytest.raises(ValueError, match="`rtol`: 'tight' is not a number"):
        launcher.simulate(rtol="tight")
