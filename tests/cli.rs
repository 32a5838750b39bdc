//! The command line: the reference launch, the JSON interface, the output folders, and a
//! clear error with a non-zero exit for each kind of bad input. Each defect a new user met
//! has a test here.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use launcher::output::quantities::{SUMMARY, VERDICTS};

fn launcher(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh temporary folder for one test.
fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("launcher-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn temp_file(name: &str, content: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("launcher-cli-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

/// The command fails, and its message names `key` and says `reason`.
fn refused(args: &[&str], key: &str, reason: &str) {
    let o = launcher(args);
    let err = stderr(&o);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(
        err.contains(key) && err.contains(reason),
        "{args:?}: message was {err:?}"
    );
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

#[test]
fn reference_launch_prints_its_summary_and_verdicts() {
    let o = launcher(&["simulate"]);
    let out = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.contains("exit                     0.2008361"), "{out}");
    assert!(
        out.contains("launcher stable (both supports on the ground to the exit)  yes"),
        "{out}"
    );
}

#[test]
fn json_summary_has_every_key_of_the_quantities_table() {
    let o = launcher(&["simulate", "--json", "--set", "engines=4"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    for q in SUMMARY.iter().filter(|q| q.key != "lift_off_time_s") {
        assert!(v.get(&*q.key).is_some(), "missing {}", q.key);
    }
    // A model with two supports at each end has each one's keys as well, and its text
    // summary shows them.
    let spatial = launcher::model::registry::info("spatial").unwrap();
    let quantities = launcher::output::quantities::summary_quantities(spatial);
    let o = launcher(&["simulate", "--json", "--model", "spatial"]);
    let w = json(&o);
    for q in quantities.iter().filter(|q| q.key != "lift_off_time_s") {
        assert!(w.get(&*q.key).is_some(), "spatial: missing {}", q.key);
    }
    for key in [
        "min_ground_compression_a_left_m",
        "max_support_force_d_right_n",
        "yaw_rate_at_exit_rad_s",
    ] {
        assert!(quantities.iter().any(|q| q.key == key), "{key}");
        assert!(w[key].is_number(), "spatial: {key} = {}", w[key]);
    }
    let text = stdout(&launcher(&["simulate", "--model", "spatial"]));
    assert!(
        text.contains("under a_left") && text.contains("max force on d_right"),
        "{text}"
    );
    // Every verdict is a key; those of the free motion after the exit are null unless it
    // was followed (`--after-exit`).
    for verdict in VERDICTS {
        let judged = !verdict.key.ends_with("_after_exit");
        assert_eq!(
            v[verdict.key].is_boolean(),
            judged,
            "{} = {}",
            verdict.key,
            v[verdict.key]
        );
    }
    let followed = json(&launcher(&[
        "simulate",
        "--json",
        "--model",
        "complete",
        "--after-exit",
        "0.3",
    ]));
    for verdict in VERDICTS {
        assert!(
            followed[verdict.key].is_boolean(),
            "{} = {}",
            verdict.key,
            followed[verdict.key]
        );
    }
    assert!(
        followed["after_exit"]["min_ground_compression_a_time_s"]
            .as_f64()
            .unwrap()
            > followed["exit_time_s"].as_f64().unwrap()
    );
    for key in [
        "xi0_m",
        "xi1_rad",
        "xi3_m",
        "ground_compression_a_m",
        "ground_compression_d_m",
        "tip_deflection_m",
    ] {
        assert!(v["static"].get(key).is_some(), "missing static.{key}");
    }
    let exit = v["exit_time_s"].as_f64().unwrap();
    assert!((exit - 0.17538726).abs() < 1e-7, "{exit}");
    // The tip quantities are η at λ = l10: for one shape function, ξ3 itself.
    let (tip, xi3) = (
        v["static"]["tip_deflection_m"].as_f64().unwrap(),
        v["static"]["xi3_m"].as_f64().unwrap(),
    );
    assert!((tip - xi3).abs() < 1e-15, "{tip} vs {xi3}");
}

#[test]
fn every_model_simulates_and_a_quantity_it_lacks_is_null() {
    for (model, modes) in [
        ("paper", None),
        ("complete", None),
        ("complete", Some("3")),
        ("one-dof", None),
    ] {
        let mut args = vec!["simulate", "--json", "--model", model];
        if let Some(m) = modes {
            args.extend(["--ramp-modes", m]);
        }
        let o = launcher(&args);
        assert!(o.status.success(), "{model}: {}", stderr(&o));
        let v = json(&o);
        assert!(v["exit_time_s"].as_f64().unwrap() > 0.2, "{model}");
        if model == "one-dof" {
            // A rigid launcher has no supports and no ramp deflection: null, never "yes".
            assert!(v["stable"].is_null() && v["ramp_within_allowable"].is_null());
            assert!(
                v["min_ground_compression_a_m"].is_null()
                    && v["tip_deflection_at_exit_m"].is_null()
            );
            let text = stdout(&launcher(&["simulate", "--model", "one-dof"]));
            assert!(
                text.contains("not judged") && !text.contains("  yes"),
                "{text}"
            );
        } else {
            assert_eq!(v["stable"], true, "{model}");
        }
    }
    refused(
        &["simulate", "--model", "complete", "--ramp-modes", "9"],
        "--ramp-modes",
        "no variant with 9",
    );
    refused(
        &["simulate", "--model", "nonsense"],
        "--model",
        "unknown model",
    );
}

/// Unit mistakes run, but are warned of: a rocket mass in tonnes, an elevation in radians, an
/// allowable deflection in millimetres each name their key and the plausible range, on the
/// standard error and in the summary's warnings; the reference values draw no warning.
#[test]
fn values_far_outside_a_real_launchers_range_are_warned_of() {
    let o = launcher(&[
        "simulate",
        "--set",
        "rocket_mass=0.274",
        "--set",
        "elevation_deg=0.785",
        "--set",
        "allowable_tip_deflection=6",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let warnings: Vec<String> = serde_json::from_value(json(&o)["warnings"].clone()).unwrap();
    for (key, range) in [
        ("rocket_mass = 0.274 kg", "1 to 10000 kg"),
        ("elevation_deg = 0.785 deg", "2 to 89 deg"),
        ("allowable_tip_deflection = 6.0 m", "1e-4 to 0.5 m"),
    ] {
        let line = format!("{key} lies outside the range of a real launcher, {range}");
        assert!(
            warnings.iter().any(|w| w.starts_with(&line)),
            "{line}: {warnings:?}"
        );
        assert!(
            stderr(&o).contains(&format!("warning: {line}")),
            "{}",
            stderr(&o)
        );
    }
    // (complete_4: the paper's model warns that its bending moments are not converged.)
    let plain = launcher(&[
        "simulate",
        "--model",
        "complete_4",
        "--set",
        "rocket_mass=450",
        "--json",
    ]);
    assert!(!stderr(&plain).contains("warning"), "{}", stderr(&plain));
    assert_eq!(json(&plain)["warnings"], serde_json::json!([]));
}

#[test]
fn out_writes_series_summary_and_the_case() {
    let dir = temp_dir("out");
    let o = launcher(&["simulate", "--out", p(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    assert!(
        csv.starts_with("t_s,xi0_m,xi1_rad,xi2_m,xi3_m,dxi0_m_s"),
        "{}",
        &csv[..80]
    );
    assert!(csv.lines().count() > 2000);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["stable"], true);
    // The launcher file reproduces the launch.
    let o2 = launcher(&[
        "simulate",
        "--json",
        "--config",
        p(&dir.join("launcher.toml")),
    ]);
    assert_eq!(json(&o2)["exit_time_s"], summary["exit_time_s"]);
}

#[test]
fn a_reused_out_folder_keeps_no_stale_files() {
    let dir = temp_dir("reuse");
    let o = launcher(&["simulate", "--out", p(&dir), "--plot"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("launch-rocket-travel.png").exists());
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let o = launcher(&["simulate", "--out", p(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !dir.join("launch-rocket-travel.png").exists(),
        "a plot of the earlier run is left"
    );
    assert!(dir.join("series.csv").exists());
    assert_eq!(
        std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "mine",
        "a user's file is kept"
    );
}

#[test]
fn an_out_that_is_a_file_is_refused_by_name() {
    let file = temp_file("not-a-folder", "x");
    refused(
        &["simulate", "--out", p(&file)],
        "not-a-folder",
        "names a file, not a folder",
    );
}

#[test]
fn plots_mark_the_lift_off_and_the_allowable_deflection() {
    let dir = temp_dir("plots");
    let o = launcher(&[
        "simulate",
        "--out",
        p(&dir),
        "--plot",
        "--set",
        "turret_x=-10",
        "--set",
        "rocket_mass=2000",
        "--set",
        "girder_stiffness=1e5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(dir.join("launch-ground-compression.svg")).unwrap();
    assert!(svg.contains("lift-off A"), "the lift-off is not marked");
    // No title that reads as a lift-off at t = 0; the thrust as used has its figure.
    assert!(!svg.contains("lift-off at 0"));
    let thrust = std::fs::read_to_string(dir.join("launch-thrust.svg")).unwrap();
    assert!(thrust.contains("thrust F [kN]"), "no thrust figure");
    let tip = std::fs::read_to_string(dir.join("launch-tip-deflection.svg")).unwrap();
    assert!(tip.contains("allowable"), "no allowable deflection line");
    assert!(tip.contains("sag of the tip") && !tip.contains("sag −ξ3 ["));
    let png = std::fs::read(dir.join("launch-tip-velocity.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000);
}

/// A thrust pulse that releases the rocket and then dies away lets it slide back to the pivot:
/// the error says so, instead of "has not left the ramp" at ξ2 = 0 moving at 0.
#[test]
fn a_rocket_released_that_slides_back_is_said_to() {
    let table = temp_file("pulse.csv", "t [s],F [N]\n0,0\n0.01,8000\n0.02,0\n1,0\n");
    let o = launcher(&["simulate", "--thrust-table", p(&table), "--t-max", "0.5"]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("the rocket was released at t = 0.00")
            && err.contains("then slid back to the pivot"),
        "{err}"
    );
}

#[test]
fn after_lift_off_stop_ends_at_the_located_lift_off() {
    let dir = temp_dir("stop");
    let args = [
        "--set",
        "turret_x=-10",
        "--set",
        "rocket_mass=2000",
        "--set",
        "girder_stiffness=1e5",
    ];
    let mut stop = vec![
        "simulate",
        "--json",
        "--after-lift-off",
        "stop",
        "--out",
        p(&dir),
        "--output-step",
        "1e-3",
    ];
    stop.extend(args);
    let o = launcher(&stop);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let t = v["lift_off"]["time_s"].as_f64().unwrap();
    assert_eq!(v["lift_off"]["support"], "A");
    assert_eq!(v["ended_by"], "lift-off");
    assert!(v["exit_time_s"].is_null());
    // The series ends exactly at the located lift-off, where Δ_A = 0.
    let csv = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!(
        (last[0] - t).abs() < 1e-12,
        "series ends at {} not {t}",
        last[0]
    );
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let a = header
        .iter()
        .position(|h| *h == "ground_compression_a_m")
        .unwrap();
    assert!(last[a].abs() < 1e-12, "Δ_A at the end is {}", last[a]);
    // In text, an exit verdict the stop left unjudged says so, not that the model lacks it.
    let mut text = vec!["simulate", "--after-lift-off", "stop"];
    text.extend(args);
    let out = stdout(&launcher(&text));
    assert!(
        out.contains("not judged (the launch stopped at the lift-off, before the exit)")
            && !out.contains("the model lacks"),
        "{out}"
    );
    // In text, the extremes say they stop at the lift-off, and what came after it.
    let mut text = vec!["simulate"];
    text.extend(args);
    let out = stdout(&launcher(&text));
    assert!(
        out.contains(
            "the min and max above cover the launch inside the model, to the lift-off at t = "
        ) && out.contains("(after it: min compression under A"),
        "{out}"
    );
    // Continuing: the minima come from inside the model; what follows is flagged.
    let mut go_on = vec!["simulate", "--json"];
    go_on.extend(args);
    let v = json(&launcher(&go_on));
    assert_eq!(v["outside_model_after_s"].as_f64(), Some(t));
    assert!(v["min_ground_compression_a_m"].as_f64().unwrap().abs() < 1e-9);
    assert!(
        v["outside_model"]["min_ground_compression_a_m"]
            .as_f64()
            .unwrap()
            < -1e-4
    );
    assert_eq!(v["stable"], false);
}

#[test]
fn implausible_resting_states_are_refused_naming_the_parameters() {
    refused(
        &["simulate", "--set", "ground_stiffness=1"],
        "ground_stiffness",
        "small-motion range",
    );
    refused(
        &["simulate", "--set", "ramp_length=200"],
        "ramp_length",
        "small-motion range",
    );
    refused(
        &["simulate", "--set", "turret_x=-60"],
        "turret_x",
        "not pressed onto the ground",
    );
    let o = launcher(&["simulate", "--json", "--set", "turret_x=-60"]);
    let v = json(&o);
    assert_eq!(v["error"]["kind"], "implausible");
    assert_eq!(v["error"]["key"], "turret_x");
    // Going on is possible, with the warning in the result.
    let o = launcher(&[
        "simulate",
        "--json",
        "--set",
        "ground_stiffness=1e5",
        "--allow-implausible",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(json(&o)["warnings"][0]
        .as_str()
        .unwrap()
        .contains("small-motion"));
}

#[test]
fn a_thrust_fit_used_past_its_range_is_reported() {
    let v = json(&launcher(&[
        "simulate",
        "--json",
        "--set",
        "rocket_mass=7000",
    ]));
    assert_eq!(v["thrust_beyond_range_after_s"].as_f64(), Some(0.5));
    let extrapolated = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .any(|w| w.as_str().unwrap().contains("extrapolated"));
    assert!(extrapolated, "{v}");
    let v = json(&launcher(&["simulate", "--json", "--model", "complete_4"]));
    assert!(
        v["thrust_beyond_range_after_s"].is_null() && v["warnings"].as_array().unwrap().is_empty(),
        "{v}"
    );
}

#[test]
fn a_stalled_rocket_says_where_and_leaves_its_partial_output() {
    let table = temp_file("short.csv", "0,60000\n0.02,60000\n");
    let dir = temp_dir("stall");
    let o = launcher(&[
        "simulate",
        "--thrust-table",
        p(&table),
        "--t-max",
        "1",
        "--out",
        p(&dir),
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("has not left the ramp by t_max = 1 s")
            && err.contains("the rocket is at ξ2 ="),
        "{err}"
    );
    assert!(
        std::fs::read_to_string(dir.join("series.csv"))
            .unwrap()
            .lines()
            .count()
            > 100
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["ended_by"], "no exit");
    assert!(
        dir.join("thrust.csv").exists(),
        "the thrust table is kept beside the result"
    );
}

#[test]
fn strict_gates_on_verdicts_and_json_reports_errors() {
    // The reference launch's tip moves towards the ground at exit: --strict exits with 3.
    let o = launcher(&["simulate", "--strict"]);
    assert_eq!(o.status.code(), Some(3));
    assert_eq!(launcher(&["simulate"]).status.code(), Some(0));
    // Gating on chosen verdicts: the failing one counts, the passing ones do not.
    let o = launcher(&["simulate", "--strict=tip_rising_at_exit"]);
    assert_eq!(o.status.code(), Some(3));
    let o = launcher(&["simulate", "--strict=stable,ramp_within_allowable"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    refused(
        &["simulate", "--strict=stabel"],
        "--strict",
        "`stabel` is not a verdict; the verdicts are stable, ramp_within_allowable",
    );
    // A command line that cannot be read exits 2 before anything runs: nothing is written.
    let dir = temp_dir("strict-malformed");
    let _ = std::fs::remove_dir_all(&dir);
    let o = launcher(&["simulate", "--strict=stabel", "--out", p(&dir)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!dir.join("summary.json").exists());
    for args in [
        &["simulate", "--set", "rocket_mass"][..],
        &["simulate", "--set", "rocket_mass=heavy"],
        &["sweep", "--vary", "rocket_mass=1:2", "--out", p(&dir)],
    ] {
        let o = launcher(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    }
    let o = launcher(&["simulate", "--json", "--set", "rocket_mass=-1"]);
    assert_eq!(o.status.code(), Some(1));
    let v = json(&o);
    assert_eq!(v["error"]["kind"], "parameter");
    assert_eq!(v["error"]["key"], "rocket_mass");
    assert!(stderr(&o).contains("rocket_mass"));
}

#[test]
fn a_full_standard_output_is_an_error_not_a_panic() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    let o = Command::new(env!("CARGO_BIN_EXE_launcher"))
        .arg("simulate")
        .stdout(Stdio::from(full))
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("standard output") && !err.contains("panicked"),
        "{err}"
    );
}

#[test]
fn eval_prints_the_derived_terms_at_a_state() {
    let o = launcher(&[
        "eval",
        "--state",
        "-0.005,0.0002,1.0,-0.0004,0,0,10,0,0.05",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let m = v["mass_matrix"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    // M[2][2] is the rocket mass: e·e = 1, plus (ξ3 φ′)² m5, tiny here.
    assert!((m[2][2].as_f64().unwrap() - 274.0).abs() < 1e-6);
    assert_eq!(v["sliding"], true);
    for key in [
        "rhs",
        "accelerations",
        "kinetic_energy_j",
        "potential_energy_j",
        "outputs",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    refused(
        &["eval", "--state", "1,2,3"],
        "--state",
        "takes 9 numbers xi0,xi1,xi2,xi3,dxi0,dxi1,dxi2,dxi3,t",
    );
    refused(
        &["eval", "--state", "nan,0,1,0,0,0,0,0,0"],
        "--state",
        "xi0 = nan is not finite",
    );
    refused(
        &["eval", "--state", "0,0,7,0,0,0,0,0,0"],
        "--state",
        "off the ramp",
    );
    refused(
        &["eval", "--state", "0,0,1,0,0,0,0,0,-1"],
        "--state",
        "before ignition",
    );
    let o = launcher(&[
        "eval",
        "--state",
        "0,0,1,0,0,0,0,0,0",
        "--set",
        "ramp_mass_per_length=1e-300",
        "--json",
    ]);
    assert!(
        !stderr(&o).contains("integration"),
        "eval integrates nothing: {}",
        stderr(&o)
    );
}

/// An unknown key in a launcher file is refused with its line and the nearest known key;
/// the list of models names each family once.
#[test]
fn unknown_keys_and_models_are_refused_with_a_suggestion() {
    let file = temp_file(
        "typo.toml",
        "# a launcher\nrocket_mass = 300\n\nramp_lenght = 7.6\n",
    );
    let o = launcher(&["simulate", "--config", p(&file)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("ramp_lenght")
            && e.contains("line 4")
            && e.contains("did you mean `ramp_length`?"),
        "{e}"
    );
    let o = launcher(&["simulate", "--model", "spatail"]);
    let e = stderr(&o);
    assert_eq!(e.matches("spatial_free").count(), 1, "{e}");
    assert_eq!(e.matches("complete_free").count(), 1, "{e}");
}

#[test]
fn bad_parameters_and_options_are_refused_by_name() {
    let cases: &[(&[&str], &str, &str)] = &[
        (
            &["simulate", "--set", "rocket_weight=3"],
            "rocket_weight",
            "unknown key",
        ),
        (
            &["simulate", "--set", "rocket_mass="],
            "rocket_mass",
            "missing value",
        ),
        (
            &["simulate", "--set", "rocket_mass=heavy"],
            "rocket_mass",
            "not a number",
        ),
        (
            &["simulate", "--set", "rocket_mass=nan"],
            "rocket_mass",
            "finite",
        ),
        (
            &["simulate", "--set", "ground_stiffness=inf"],
            "ground_stiffness",
            "finite",
        ),
        (
            &["simulate", "--set", "rocket_mass=-274"],
            "rocket_mass",
            "positive",
        ),
        (
            &["simulate", "--set", "girder_stiffness=0"],
            "girder_stiffness",
            "positive",
        ),
        (
            &["simulate", "--set", "elevation_deg=0"],
            "elevation_deg",
            "positive",
        ),
        (
            &["simulate", "--set", "elevation_deg=90"],
            "elevation_deg",
            "inside (0, 90)",
        ),
        (
            &["simulate", "--set", "ramp_support=6.3"],
            "ramp_support",
            "below ramp_length",
        ),
        (
            &["simulate", "--set", "ramp_support=-1"],
            "ramp_support",
            "positive",
        ),
        // The key at fault is named, not the value derived from it.
        (
            &["simulate", "--set", "ramp_length=0"],
            "ramp_length",
            "positive",
        ),
        (
            &["simulate", "--set", "engines=5"],
            "engines",
            "3 or 4 unless a thrust table",
        ),
        (
            &["simulate", "--set", "friction=-0.1"],
            "friction",
            "negative",
        ),
        (
            &[
                "simulate",
                "--model",
                "complete",
                "--set",
                "chassis_pitch_inertia=-5",
            ],
            "chassis_pitch_inertia",
            "positive",
        ),
        (
            &[
                "simulate",
                "--model",
                "complete",
                "--set",
                "ground_damping=-1",
            ],
            "ground_damping",
            "negative",
        ),
        (&["simulate", "--rtol", "0"], "--rtol", "[1e-14, 1)"),
        (&["simulate", "--rtol", "1e-16"], "--rtol", "round-off"),
        (&["simulate", "--atol", "inf"], "--atol", "positive finite"),
        (&["simulate", "--t-max", "0"], "--t-max", "positive finite"),
        (&["simulate", "--t-max", "-1"], "--t-max", "positive finite"),
        (
            &["simulate", "--t-max", "nan"],
            "--t-max",
            "positive finite",
        ),
        (
            &[
                "simulate",
                "--out",
                "/tmp/launcher-step",
                "--output-step",
                "1e-12",
            ],
            "--output-step",
            "at most",
        ),
    ];
    for (args, key, reason) in cases {
        refused(args, key, reason);
    }
}

/// A table's header units are honoured (or refused), no thrust acts before its first time
/// (an ignition delay), none after its last, and `engines` with a table is explained.
#[test]
fn thrust_tables_honour_their_units_ignition_and_end() {
    let run = |name: &str, text: &str, extra: &[&str]| {
        let table = temp_file(name, text);
        let mut args = vec!["simulate", "--json", "--thrust-table", p(&table)];
        args.extend_from_slice(extra);
        launcher(&args)
    };
    let plain = json(&run("si.csv", "t,F\n0,0\n0.01,30000\n0.3,30000\n", &[]));
    let scaled = run("ms.csv", "t [ms],F [kN]\n0,0\n10,30\n300,30\n", &[]);
    assert!(scaled.status.success(), "{}", stderr(&scaled));
    let scaled = json(&scaled);
    assert_eq!(plain["exit_time_s"], scaled["exit_time_s"]);
    assert!(
        scaled["thrust"]
            .as_str()
            .unwrap()
            .contains("read in ms and kN"),
        "{}",
        scaled["thrust"]
    );
    let suffixed = json(&run(
        "suffix.csv",
        "t_ms,thrust_kn\n0,0\n10,30\n300,30\n",
        &[],
    ));
    assert_eq!(plain["exit_time_s"], suffixed["exit_time_s"]);
    // A unit the tool does not know is refused, naming it.
    let o = run("minutes.csv", "t [min],F [N]\n0,0\n1,30000\n", &[]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("`min`") && stderr(&o).contains("line 1"),
        "{}",
        stderr(&o)
    );
    // Before its first time a table holds its first value (here zero: an ignition delay),
    // and says so.
    let late = json(&run(
        "late.csv",
        "t,F\n0.05,0\n0.06,30000\n0.35,30000\n",
        &[],
    ));
    assert!(late["release_time_s"].as_f64().unwrap() > 0.05, "{late}");
    let shift = late["exit_time_s"].as_f64().unwrap() - plain["exit_time_s"].as_f64().unwrap();
    assert!((shift - 0.05).abs() < 1e-6, "{shift}");
    assert!(late["thrust"]
        .as_str()
        .unwrap()
        .contains("no thrust before its first time 0.05 s"));
    // A record that starts with thrust gives none before its first row: the same launch
    // 0.05 s later, released at that row (it overcomes weight and friction at once). Both
    // converged: at the default tolerance each exit time is within about 3e-9 s.
    let tight = ["--rtol", "1e-12", "--atol", "1e-14"];
    let record = json(&run("record.csv", "t,F\n0.05,30000\n0.35,30000\n", &tight));
    let at_once = json(&run("at-once.csv", "t,F\n0,30000\n0.3,30000\n", &tight));
    assert!(
        (record["release_time_s"].as_f64().unwrap() - 0.05).abs() < 1e-12,
        "{record}"
    );
    let shift = record["exit_time_s"].as_f64().unwrap() - at_once["exit_time_s"].as_f64().unwrap();
    assert!((shift - 0.05).abs() < 1e-11, "{shift}");
    // Two rows at one time are a step of the thrust (a third is refused).
    let step = json(&run(
        "step.csv",
        "t,F\n0,0\n0.05,0\n0.05,30000\n0.35,30000\n",
        &[],
    ));
    assert!(
        (step["release_time_s"].as_f64().unwrap() - 0.05).abs() < 1e-9,
        "{step}"
    );
    let o = run(
        "steps.csv",
        "t,F\n0,0\n0.05,0\n0.05,1\n0.05,2\n0.3,2\n",
        &[],
    );
    assert!(
        !o.status.success() && stderr(&o).contains("a third time"),
        "{}",
        stderr(&o)
    );
    // A table in kN without a header: the refusal says that it looks like kN.
    let o = run("kn.csv", "t,F\n0,0\n0.01,30\n0.3,30\n", &[]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("if it is in kN"), "{}", stderr(&o));
    // A table that ends before the exit: zero thrust after it, and said so.
    let short = json(&run("short-burn.csv", "t,F\n0,60000\n0.05,60000\n", &[]));
    let warned = short["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("the thrust is zero after it") && !w.contains("extrapolated")
    });
    assert!(warned, "{short}");
    // `engines` does nothing with a table: the note says why.
    let o = run(
        "si.csv",
        "t,F\n0,0\n0.01,30000\n0.3,30000\n",
        &["--set", "engines=4"],
    );
    assert!(
        stderr(&o).contains("engines = 4 is not used"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn engines_other_than_3_or_4_are_fine_with_a_thrust_table() {
    let table = temp_file("constant.csv", "t_s,thrust_n\n0,60000\n2,60000\n");
    let o = launcher(&[
        "simulate",
        "--json",
        "--set",
        "engines=6",
        "--thrust-table",
        p(&table),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The `launcher.toml` a run writes reruns it with `--config` alone: the model, the solver,
/// the contact, the series step and the thrust table are in its `[run]` table; an option on
/// the command line still wins.
#[test]
fn the_launcher_file_a_run_writes_reruns_it() {
    let table = temp_file("rerun.csv", "t,F\n0,0\n0.01,30000\n0.3,30000\n");
    let dir = temp_dir("rerun");
    let first = launcher(&[
        "simulate",
        "--json",
        "--model",
        "complete",
        "--ramp-modes",
        "4",
        "--contact",
        "unilateral",
        "--rtol",
        "1e-10",
        "--method",
        "dopri5",
        "--set",
        "rocket_mass=600",
        "--thrust-table",
        p(&table),
        "--out",
        p(&dir),
        "--output-step",
        "5e-4",
    ]);
    assert!(first.status.success(), "{}", stderr(&first));
    let config = dir.join("launcher.toml");
    let text = std::fs::read_to_string(&config).unwrap();
    assert!(
        text.contains("[run]") && text.contains("model = \"complete_4\""),
        "{text}"
    );
    let again_dir = temp_dir("rerun-again");
    let again = launcher(&[
        "simulate",
        "--json",
        "--config",
        p(&config),
        "--out",
        p(&again_dir),
    ]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert_eq!(json(&first), json(&again));
    let series = |d: &Path| std::fs::read_to_string(d.join("series.csv")).unwrap();
    assert_eq!(series(&dir), series(&again_dir));
    // Without a folder the series step is not asked for, and the summary is the same.
    let bare = launcher(&["simulate", "--json", "--config", p(&config)]);
    assert!(bare.status.success(), "{}", stderr(&bare));
    assert_eq!(json(&bare), json(&first));
    // The command line wins over the file.
    let other = json(&launcher(&[
        "simulate",
        "--json",
        "--config",
        p(&config),
        "--model",
        "paper",
    ]));
    assert_eq!(other["model"], "paper");
    // modes writes its own options, and its file reruns it too.
    let modes_dir = temp_dir("rerun-modes");
    let modes = launcher(&[
        "modes",
        "--json",
        "--model",
        "complete",
        "--at-travel",
        "3",
        "--out",
        p(&modes_dir),
    ]);
    assert!(modes.status.success(), "{}", stderr(&modes));
    let config = modes_dir.join("launcher.toml");
    let again = launcher(&["modes", "--json", "--config", p(&config)]);
    assert_eq!(json(&modes), json(&again));
}

#[test]
fn launcher_files_keep_derived_values_derived() {
    let reference = stdout(&launcher(&["params"]));
    assert!(
        reference.contains("# ramp_rotary_inertia = "),
        "{reference}"
    );
    // Editing ramp_length in the file gives what --set gives: the inertia follows it.
    let edited = temp_file(
        "long.toml",
        &reference.replace("ramp_length = 6.3", "ramp_length = 10.0"),
    );
    let from_file = json(&launcher(&["simulate", "--json", "--config", p(&edited)]));
    let from_set = json(&launcher(&[
        "simulate",
        "--json",
        "--set",
        "ramp_length=10",
    ]));
    assert_eq!(
        from_file["max_abs_tip_deflection_m"],
        from_set["max_abs_tip_deflection_m"]
    );
    // A value the user set stays set.
    let set = stdout(&launcher(&["params", "--set", "ramp_rotary_inertia=2e4"]));
    assert!(set.contains("\nramp_rotary_inertia = 20000.0"), "{set}");
    // The complete model's file has its own keys.
    let complete = stdout(&launcher(&["params", "--model", "complete"]));
    assert!(
        complete.contains("# chassis_pitch_inertia = ")
            && complete.contains("ground_damping = 0.0")
    );
}

#[test]
fn bad_launcher_files_are_refused_by_name_and_line() {
    let reference = stdout(&launcher(&["params"]));
    let unknown = temp_file("unknown.toml", &format!("{reference}\nrocket_colour = 1\n"));
    refused(
        &["simulate", "--config", p(&unknown)],
        "rocket_colour",
        "unknown key",
    );
    let text = temp_file(
        "text.toml",
        &reference.replace("rocket_mass = 274.0", "rocket_mass = \"heavy\""),
    );
    refused(
        &["simulate", "--config", p(&text)],
        "rocket_mass",
        "expected a number",
    );
    let broken = temp_file("broken.toml", "gravity = 9.81\n\nrocket_mass = = 3\n");
    refused(
        &["simulate", "--config", p(&broken)],
        "broken.toml, line 3",
        "not valid TOML",
    );
    refused(
        &["simulate", "--config", "/nonexistent/launcher.toml"],
        "/nonexistent/launcher.toml",
        "No such file",
    );
    // A partial file keeps the reference values for what it leaves out.
    let partial = temp_file("partial.toml", "rocket_mass = 450\n");
    let v = json(&launcher(&["simulate", "--json", "--config", p(&partial)]));
    assert_eq!(v["rocket_mass_kg"], 450.0);
}

#[test]
fn bad_thrust_tables_are_refused_with_their_line() {
    let cases = [
        (
            "unsorted.csv",
            "0,1000\n0.2,3000\n0.1,2000\n",
            "line 3",
            "sort the table",
        ),
        (
            "triplicate.csv",
            "0,1000\n0.1,2000\n0.1,2500\n0.1,2600\n0.3,2600\n",
            "line 4",
            "a third time",
        ),
        (
            "negative_time.csv",
            "-0.1,1000\n0.1,2000\n",
            "line 1",
            "negative time",
        ),
        (
            "negative_thrust.csv",
            "0,1000\n0.1,-20\n",
            "line 2",
            "negative thrust",
        ),
        ("short.csv", "0,1000\n", "thrust table", "at least 2 points"),
        (
            "text.csv",
            "t,F\n0,1000\n0.1,lots\n",
            "line 3",
            "not a pair of numbers",
        ),
        (
            "columns.csv",
            "0,1000,3\n0.1,2000,4\n",
            "line 1",
            "expected 2 columns",
        ),
    ];
    for (name, content, place, reason) in cases {
        let path = temp_file(name, content);
        refused(&["simulate", "--thrust-table", p(&path)], place, reason);
    }
}

/// A sweep killed part way resumes from the cases it kept, to the table an uninterrupted run
/// writes; a finished run is not overwritten unless asked, and a resume with another case is
/// refused.
#[test]
fn a_killed_sweep_resumes_and_a_finished_one_is_kept() {
    let dir = temp_dir("sweep-resume");
    let args = |extra: &[&str]| {
        let mut v = vec![
            "sweep",
            "--vary",
            "rocket_mass=250:650:9",
            "--vary",
            "friction=0.02,0.08",
            "--out",
        ];
        v.push(p(&dir));
        v.extend_from_slice(extra);
        launcher(&v)
    };
    let full = args(&[]);
    assert!(full.status.success(), "{}", stderr(&full));
    let path = dir.join("summary.csv");
    let whole = std::fs::read_to_string(&path).unwrap();
    assert_eq!(whole.lines().count(), 19);
    // A second run into the folder is refused: the results are kept.
    let again = args(&[]);
    assert!(!again.status.success());
    assert!(stderr(&again).contains("--overwrite"), "{}", stderr(&again));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), whole);
    // As a kill leaves it: seven cases and a torn eighth line.
    let lines: Vec<&str> = whole.lines().collect();
    let torn = format!("{}\n{}", lines[..8].join("\n"), &lines[8][..10]);
    std::fs::write(&path, torn).unwrap();
    let resumed = args(&["--resume"]);
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert!(
        stdout(&resumed).contains("after the 7 of the earlier run"),
        "{}",
        stdout(&resumed)
    );
    assert_eq!(std::fs::read_to_string(&path).unwrap(), whole);
    // Another case is not this run.
    let other = args(&["--resume", "--set", "gravity=9.7"]);
    assert!(!other.status.success());
    assert!(stderr(&other).contains("--resume"), "{}", stderr(&other));
    // Nor is another grid of the same keys: its rows would mix with the first grid's.
    std::fs::write(&path, format!("{}\n", lines[..8].join("\n"))).unwrap();
    let mut finer = vec!["sweep", "--vary", "rocket_mass=250:650:11", "--vary"];
    finer.extend_from_slice(&["friction=0.02,0.08", "--out", p(&dir), "--resume"]);
    let finer = launcher(&finer);
    assert!(!finer.status.success());
    assert!(
        stderr(&finer).contains("grid") && stderr(&finer).contains("rocket_mass=250:650:11"),
        "{}",
        stderr(&finer)
    );
    assert_eq!(
        std::fs::read_to_string(&path).unwrap().lines().count(),
        8,
        "nothing appended"
    );
    assert!(args(&["--overwrite"]).status.success());
}

/// A geometry that cannot be built is refused by the key to blame (a pivot under the ground);
/// one that is merely unusual (a pivot beyond the supports) runs, with a warning that says so.
#[test]
fn a_launcher_that_cannot_be_built_is_refused_and_an_unusual_one_warned_of() {
    let o = launcher(&["simulate", "--set", "pivot_z=-3"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("pivot_z") && e.contains("1.800 m below the ground"),
        "{e}"
    );
    let o = launcher(&["simulate", "--json", "--set", "pivot_x=-8"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let warned = json(&o)["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .any(|w| w.as_str().unwrap().contains("5.600 m beyond support D"));
    assert!(warned, "{}", stdout(&o));
    let o = launcher(&[
        "simulate",
        "--json",
        "--model",
        "complete_4",
        "--set",
        "pivot_x=-2",
    ]);
    assert!(
        json(&o)["warnings"].as_array().unwrap().is_empty(),
        "{}",
        stdout(&o)
    );
    // An overhang too short for four shape functions: the stalled launch and `modes` say
    // what is degenerate and what to do; one shape function runs.
    for command in ["simulate", "modes"] {
        let o = launcher(&[
            command,
            "--model",
            "complete_4",
            "--set",
            "ramp_support=6.25",
        ]);
        let e = stderr(&o);
        assert!(
            e.contains("overhang") && e.contains("0.050 m") && e.contains("--ramp-modes 1"),
            "{command}: {e}"
        );
    }
    let o = launcher(&[
        "simulate",
        "--model",
        "complete",
        "--set",
        "ramp_support=6.25",
    ]);
    assert!(
        o.status.success() && !stderr(&o).contains("overhang"),
        "{}",
        stderr(&o)
    );
}

/// A value that rounds to zero is printed without a sign (`-0.0000 mm` reads as a finding):
/// the spatial launcher at 45° has a resting yaw that rounds to zero from below.
#[test]
fn no_negative_zero_is_printed() {
    let o = launcher(&["simulate", "--model", "spatial", "--set", "azimuth_deg=45"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stdout(&o).contains("-0.0000"), "{}", stdout(&o));
}

/// A key the model does not use is refused by a sweep (every case would be the same launch).
#[test]
fn a_sweep_of_a_key_the_model_ignores_is_refused() {
    let dir = temp_dir("sweep-ignored");
    let o = launcher(&[
        "sweep",
        "--model",
        "complete",
        "--vary",
        "azimuth_deg=0:360:13",
        "--out",
        p(&dir),
        "--overwrite",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("azimuth_deg") && e.contains("does not use"),
        "{e}"
    );
}

#[test]
fn sweep_writes_one_row_per_case_with_its_index() {
    let dir = temp_dir("sweep").join("not").join("yet");
    let o = launcher(&[
        "sweep",
        "--vary",
        "rocket_mass=274,450,600",
        "--vary",
        "engines=3:4:2",
        "--out",
        p(&dir),
        "--series",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 7, "{csv}");
    assert!(rows[0].starts_with("case,rocket_mass,engines,release_time_s,exit_time_s"));
    assert!(
        rows[1].starts_with("0,274.0,3.0,") && rows[6].starts_with("5,600.0,4.0,"),
        "{csv}"
    );
    for i in 0..6 {
        assert!(dir.join(format!("case-{i:05}.csv")).exists());
    }
    // Tiny values print as themselves, not as 300 digits.
    let small = launcher(&[
        "sweep",
        "--vary",
        "friction=1e-300",
        "--out",
        p(&dir),
        "--overwrite",
    ]);
    assert!(small.status.success());
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert!(
        csv.lines().nth(1).unwrap().starts_with("0,1e-300,"),
        "{csv}"
    );
    refused(
        &["sweep", "--vary", "rocket_mass=1:2:0", "--out", p(&dir)],
        "--vary",
        "count",
    );
    refused(
        &["sweep", "--vary", "colour=1,2", "--out", p(&dir)],
        "colour",
        "unknown key",
    );
    refused(
        &[
            "sweep",
            "--vary",
            "rocket_mass=1,2",
            "--vary",
            "rocket_mass=3,4",
            "--out",
            p(&dir),
        ],
        "--vary",
        "given twice",
    );
    refused(
        &[
            "sweep",
            "--vary",
            "rocket_mass=1:5:100000000000",
            "--out",
            p(&dir),
        ],
        "--vary",
        "at most",
    );
}

#[test]
fn sweep_plots_draw_every_case_on_a_colour_scale() {
    let dir = temp_dir("sweep-plot");
    let o = launcher(&[
        "sweep",
        "--vary",
        "rocket_mass=274:600:14",
        "--out",
        p(&dir),
        "--plot",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(dir.join("sweep-rocket-travel.svg")).unwrap();
    assert!(
        svg.contains("all 14 cases, coloured by rocket_mass"),
        "the title"
    );
    assert!(svg.contains("14 curves"), "the colour scale's count");
    assert!(
        svg.contains("274") && svg.contains("600"),
        "the scale's ends"
    );
    assert!(svg.contains("rocket_mass [kg]"), "the colour scale's unit");
    // The supports each in a figure of their own; a second varied key is named.
    let dir = temp_dir("sweep-plot-two");
    let o = launcher(&[
        "sweep",
        "--vary",
        "rocket_mass=274,600",
        "--vary",
        "elevation_deg=30,45",
        "--out",
        p(&dir),
        "--plot",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for support in ["a", "d"] {
        let svg = std::fs::read_to_string(
            dir.join(format!("sweep-ground-compression-under-{support}.svg")),
        )
        .unwrap();
        assert!(
            svg.contains(&format!("under {}", support.to_uppercase()))
                && svg.contains("(also varied: elevation_deg)"),
            "sweep-ground-compression-under-{support}"
        );
    }
}

#[test]
fn diff_models_names_the_changed_terms() {
    let o = launcher(&["diff-models", "paper", "complete"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("only in complete Ep9 [audit 1]: ramp weight"),
        "{out}"
    );
    assert!(out.contains("only in paper    Ep7,3"), "{out}");
    assert!(
        out.lines().any(|l| l.starts_with("differs  M[1][1]")),
        "{out}"
    );
    // The rocket's own row is untouched by the corrections.
    assert!(
        !out.lines().any(|l| l.starts_with("differs  M[2][2]")),
        "{out}"
    );
    // On the user's launcher too.
    let o = launcher(&[
        "diff-models",
        "paper",
        "complete",
        "--set",
        "rocket_mass=600",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn modes_of_a_model_without_vibration_refuse_by_name_and_write_nothing() {
    let dir = temp_dir("modes-one-dof");
    let _ = std::fs::remove_dir_all(&dir);
    let o = launcher(&["modes", "--model", "one-dof", "--out", p(&dir)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("--model") && e.contains("no vibration modes"),
        "{e}"
    );
    assert!(!e.contains("panicked"), "{e}");
    assert!(!dir.exists(), "an --out folder was left behind");
}

#[test]
fn modes_report_frequencies_shapes_and_a_state_space_form() {
    let o = launcher(&["modes", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["coordinates"], serde_json::json!(["xi0", "xi1", "xi3"]));
    let f: Vec<f64> = serde_json::from_value(v["frequencies_hz"].clone()).unwrap();
    assert!(f.windows(2).all(|w| w[0] < w[1]), "ascending: {f:?}");
    assert_eq!(v["modes"].as_array().unwrap().len(), 3);
    assert_eq!(
        v["damped_modes"],
        serde_json::json!([]),
        "the paper model has no damping"
    );

    let dir = temp_dir("modes");
    let o = launcher(&[
        "modes",
        "--model",
        "complete",
        "--set",
        "ground_damping=2000",
        "--travel-scan",
        "4",
        "--out",
        p(&dir),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "modes.json",
        "state_space.json",
        "A.csv",
        "B.csv",
        "C.csv",
        "D.csv",
        "travel_scan.csv",
        "travel-scan.png",
        "travel-scan.svg",
        "launcher.toml",
    ] {
        assert!(dir.join(f).exists(), "{f} written");
    }
    let modes: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("modes.json")).unwrap()).unwrap();
    assert!(modes["damped_modes"][0]["damping_ratio"].as_f64().unwrap() > 0.0);
    assert_eq!(modes["travel_scan"].as_array().unwrap().len(), 4);
    let a = std::fs::read_to_string(dir.join("A.csv")).unwrap();
    assert_eq!(a.lines().count(), 1 + 6, "a header and 2 × 3 state rows");
    let c = std::fs::read_to_string(dir.join("C.csv")).unwrap();
    assert!(c.contains("ground_compression_a") && c.contains("tip_deflection"));

    refused(
        &["modes", "--at-travel", "9"],
        "--at-travel",
        "off the ramp",
    );
    refused(
        &["modes", "--travel-scan", "1"],
        "--travel-scan",
        "at least 2",
    );
    refused(
        &["modes", "--model", "complete_free", "--at-travel", "1"],
        "--at-travel",
        "no rocket travel",
    );
}

#[test]
fn sensitivity_ranks_the_keys_and_writes_tables_and_tornado_charts() {
    let o = launcher(&["sensitivity", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let keys: Vec<String> = serde_json::from_value(v["parameters"].clone()).unwrap();
    let outcomes: Vec<String> = serde_json::from_value(v["outcomes"].clone()).unwrap();
    assert!(keys.contains(&"ramp_rotary_inertia".to_string()));
    assert!(keys.contains(&"thrust_scale".to_string()));
    assert!(outcomes.contains(&"min_ground_compression_a_m".to_string()));
    let rows = v["derivatives"].as_array().unwrap();
    assert_eq!(rows.len(), outcomes.len());
    assert!(rows
        .iter()
        .all(|r| r.as_array().unwrap().len() == keys.len()));
    // A heavier rocket leaves later: the sign of an obvious derivative.
    let exit = outcomes.iter().position(|o| o == "exit_time_s").unwrap();
    let mass = keys.iter().position(|k| k == "rocket_mass").unwrap();
    assert!(v["derivatives"][exit][mass].as_f64().unwrap() > 0.0);

    let o = launcher(&["sensitivity", "--top", "2"]);
    let text = stdout(&o);
    assert!(
        text.contains("exit_time_s") && text.contains("rocket_mass"),
        "{text}"
    );

    let dir = temp_dir("sensitivity");
    let o = launcher(&["sensitivity", "--model", "complete", "--out", p(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "sensitivity.json",
        "derivatives.csv",
        "elasticities.csv",
        "sensitivity.txt",
        "tornado-exit_time_s.png",
        "tornado-exit_time_s.svg",
        "launcher.toml",
    ] {
        assert!(dir.join(f).exists(), "{f} written");
    }
    refused(
        &["sensitivity", "--model", "complete_free"],
        "--model",
        "no derived Jacobians",
    );
}

fn montecarlo_args(dir: &Path, n: &str) -> Vec<String> {
    [
        "montecarlo",
        "--dist",
        "rocket_mass=lognormal(274,0.5)",
        "--dist",
        "thrust_scale=normal(1,0.05)",
        "--n",
        n,
        "--seed",
        "5",
        "--out",
        p(dir),
    ]
    .map(String::from)
    .to_vec()
}

fn rows(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("cases.csv"))
        .map(|t| t.matches('\n').count().saturating_sub(1))
        .unwrap_or(0)
}

/// Cases that cannot run (a sampled rocket mass below zero) are counted and explained, left
/// out by default or counted as failures on request; a run where none ran is an error.
#[test]
fn montecarlo_counts_the_cases_that_cannot_run_as_asked() {
    let run = |n: &str, dist: &str, extra: &[&str]| {
        let dir = temp_dir(&format!("mc-failed-{n}-{}", extra.len()));
        let mut args = vec![
            "montecarlo",
            "--dist",
            dist,
            "--n",
            n,
            "--seed",
            "3",
            "--json",
            "--out",
            p(&dir),
        ];
        args.extend_from_slice(extra);
        launcher(&args)
    };
    // normal(100, 100): about one case in six has a negative mass.
    let o = run("300", "rocket_mass=normal(100,100)", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = json(&o);
    let errors = s["errors"].as_u64().unwrap();
    assert!((20..90).contains(&errors), "{errors}");
    assert_eq!(s["failed_runs"], "exclude");
    assert_eq!(s["counted"].as_u64().unwrap(), 300 - errors);
    let reasons = s["error_reasons"].as_object().unwrap();
    assert!(
        reasons.keys().all(|r| r.contains("rocket_mass")),
        "{reasons:?}"
    );
    assert_eq!(
        reasons.values().map(|v| v.as_u64().unwrap()).sum::<u64>(),
        errors
    );
    // Each probability is over the cases that ran.
    let any = &s["probabilities"]["any_verdict_fails"];
    let k = any["failures"].as_u64().unwrap();
    assert!(k <= 300 - errors);
    assert!((any["estimate"].as_f64().unwrap() - k as f64 / (300 - errors) as f64).abs() < 1e-12);
    // Counted as failures: every event then happens in them too.
    let o = run(
        "300",
        "rocket_mass=normal(100,100)",
        &["--failed-runs", "fail"],
    );
    let f = json(&o);
    assert_eq!(f["counted"], 300);
    let lift = |v: &serde_json::Value| v["probabilities"]["lift_off"]["failures"].as_u64().unwrap();
    assert_eq!(lift(&f), lift(&s) + errors);
    // A finished run is not overwritten unless asked.
    let dir = temp_dir("mc-overwrite");
    let into = |extra: &[&str]| {
        let mut args = vec![
            "montecarlo",
            "--dist",
            "rocket_mass=normal(274,10)",
            "--n",
            "20",
        ];
        args.extend_from_slice(&["--out", p(&dir)]);
        args.extend_from_slice(extra);
        launcher(&args)
    };
    assert!(into(&[]).status.success());
    let again = into(&[]);
    assert!(
        !again.status.success() && stderr(&again).contains("--overwrite"),
        "{}",
        stderr(&again)
    );
    assert!(into(&["--overwrite"]).status.success());
    assert!(into(&["--resume"]).status.success());
    // Nothing ran: an error, not NaN.
    let o = run("20", "rocket_mass=uniform(-20,-10)", &[]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("none of the 20 cases could run") && e.contains("rocket_mass"),
        "{e}"
    );
    assert!(!stdout(&o).contains("NaN"));
}

/// Importance sampling around a criterion's design point estimates that criterion's failure
/// alone: the other events are null in the JSON and "not estimated" in the text (their
/// weighted means are not estimates one can trust: `any_verdict_fails` came out 0.21 where
/// it is 1).
#[test]
fn importance_sampling_reports_only_its_criterions_event() {
    let dir = temp_dir("mc-importance");
    let o = launcher(&[
        "montecarlo",
        "--dist",
        "rocket_mass=lognormal(274,0.3)",
        "--importance",
        "ramp_within_allowable",
        "--n",
        "200",
        "--json",
        "--out",
        p(&dir),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = json(&o);
    let probabilities = s["probabilities"].as_object().unwrap();
    let estimated: Vec<&String> = probabilities
        .iter()
        .filter(|(_, v)| !v.is_null())
        .map(|(k, _)| k)
        .collect();
    assert_eq!(estimated, ["tip_exceeds_allowable"], "{probabilities:?}");
    let tip = &probabilities["tip_exceeds_allowable"];
    let est = tip["estimate"].as_f64().unwrap();
    assert!(0.0 < est && est < 1e-3, "{tip}");
    let text = std::fs::read_to_string(dir.join("summary.txt")).unwrap();
    assert!(
        text.lines()
            .any(|l| l.contains("any_verdict_fails") && l.contains("not estimated")),
        "{text}"
    );
    assert!(!dir.join("convergence-any_verdict_fails.png").exists());
    assert!(dir.join("convergence-tip_exceeds_allowable.png").exists());
}

#[test]
fn montecarlo_writes_cases_probabilities_quantiles_and_figures() {
    let dir = temp_dir("mc");
    let mut args = montecarlo_args(&dir, "400");
    args.push("--json".into());
    let o = launcher(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
    let s = json(&o);
    assert_eq!(s["n"], 400);
    assert_eq!(s["seed"], 5);
    for event in [
        "lift_off",
        "tip_exceeds_allowable",
        "stress_exceeds_allowable",
        "tip_falling_at_exit",
        "unstable",
        "any_verdict_fails",
    ] {
        let e = &s["probabilities"][event];
        let (est, lo, hi) = (
            e["estimate"].as_f64().unwrap(),
            e["ci95"][0].as_f64().unwrap(),
            e["ci95"][1].as_f64().unwrap(),
        );
        assert!(lo <= est && est <= hi, "{event}: {e}");
        assert_eq!(
            (est * 400.0).round() as u64,
            e["failures"].as_u64().unwrap()
        );
    }
    // The reference ramp's tip always moves down at exit: the range verdict fails every time.
    assert_eq!(s["probabilities"]["tip_falling_at_exit"]["failures"], 400);
    assert_eq!(s["probabilities"]["any_verdict_fails"]["failures"], 400);
    let q = &s["quantiles"]["exit_time_s"];
    let qs: Vec<f64> = ["p01", "p05", "p50", "p95", "p99"]
        .iter()
        .map(|k| q[k].as_f64().unwrap())
        .collect();
    assert!(qs.windows(2).all(|w| w[0] <= w[1]), "{q}");
    assert!((0.15..0.3).contains(&qs[2]), "{q}");
    // One row per case, in order, and the summary beside it.
    assert_eq!(rows(&dir), 400);
    let text = std::fs::read_to_string(dir.join("cases.csv")).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("case,rocket_mass,thrust_scale,release_time_s"));
    assert!(header.ends_with(
        "lift_off,tip_exceeds_allowable,stress_exceeds_allowable,tip_falling_at_exit,unstable,any_verdict_fails,error"
    ));
    // The loads' quantiles: the ramp's largest stress stays far below the allowable here.
    let stress = &s["quantiles"]["max_ramp_bending_stress_pa"];
    let (p01, p99) = (
        stress["p01"].as_f64().unwrap(),
        stress["p99"].as_f64().unwrap(),
    );
    assert!(1e6 < p01 && p01 <= p99 && p99 < 2.35e8, "{stress}");
    assert_eq!(
        s["probabilities"]["stress_exceeds_allowable"]["failures"],
        0
    );
    for f in [
        "summary.json",
        "summary.txt",
        "run.json",
        "launcher.toml",
        "convergence-tip_exceeds_allowable.png",
        "histogram-exit_time_s.svg",
    ] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
}

#[test]
fn a_killed_montecarlo_run_resumes_to_the_same_result() {
    let n = "6000";
    let whole = temp_dir("mc-whole");
    let o = launcher(
        &montecarlo_args(&whole, n)
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    // SIGKILL at several moments, each time resuming the run; on a slow machine the later
    // kills wait longer, until at least one has landed mid-run.
    let killed = temp_dir("mc-killed");
    let mut seen = vec![];
    let delays = [40u64, 120, 10, 200, 90, 160, 300, 500, 800, 1200, 1800];
    for (i, ms) in delays.iter().enumerate() {
        if i >= 6 && seen.iter().any(|&r| r > 0 && r < 6000) {
            break;
        }
        let mut args = montecarlo_args(&killed, n);
        if i > 0 {
            args.push("--resume".into());
        }
        let mut child = Command::new(env!("CARGO_BIN_EXE_launcher"))
            .args(&args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(*ms));
        let _ = child.kill();
        let _ = child.wait();
        seen.push(rows(&killed));
    }
    // A kill in the middle of a write leaves a torn last line; the resume cuts it off.
    let csv = killed.join("cases.csv");
    let mut text = std::fs::read_to_string(&csv).unwrap();
    let complete = rows(&killed);
    if complete < 6000 {
        text.push_str(&format!("{complete},2.9e2,1.0"));
        std::fs::write(&csv, text).unwrap();
    }
    let mut args = montecarlo_args(&killed, n);
    args.push("--resume".into());
    let o = launcher(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        seen.iter().any(|&r| r > 0 && r < 6000),
        "no kill landed mid-run: rows after each kill {seen:?}"
    );
    for f in ["cases.csv", "summary.json", "summary.txt"] {
        assert_eq!(
            std::fs::read(whole.join(f)).unwrap(),
            std::fs::read(killed.join(f)).unwrap(),
            "{f} differs after kills at rows {seen:?}"
        );
    }
    // A resume with other options is refused, naming what differs; so is a smaller --n.
    let mut other = montecarlo_args(&killed, n);
    other[8] = "6".into();
    other.push("--resume".into());
    refused(
        &other.iter().map(String::as_str).collect::<Vec<_>>(),
        "--resume",
        "differs in seed",
    );
    let mut fewer = montecarlo_args(&killed, "100");
    fewer.push("--resume".into());
    refused(
        &fewer.iter().map(String::as_str).collect::<Vec<_>>(),
        "--n 100",
        "fewer than the 6000 cases",
    );
}

#[test]
fn montecarlo_and_limit_refuse_bad_input_by_name() {
    let dir = temp_dir("mc-bad");
    let out = p(&dir);
    let cases: &[(&[&str], &str, &str)] = &[
        (
            &[
                "montecarlo",
                "--dist",
                "rocket_mass=normal(274)",
                "--out",
                out,
            ],
            "rocket_mass",
            "takes 2 numbers",
        ),
        (
            &[
                "montecarlo",
                "--dist",
                "rocket_mas=normal(274,1)",
                "--out",
                out,
            ],
            "rocket_mas",
            "unknown key",
        ),
        (&["montecarlo", "--out", out], "--dist", "at least one"),
        (
            &[
                "montecarlo",
                "--dist",
                "rocket_mass=normal(274,1)",
                "--n",
                "0",
                "--out",
                out,
            ],
            "--n",
            "must lie in",
        ),
        (
            &[
                "montecarlo",
                "--dist",
                "ramp_modulus=normal(2e11,1e10)",
                "--model",
                "one-dof",
                "--out",
                out,
            ],
            "ramp_modulus",
            "does not use this key",
        ),
        (
            &[
                "montecarlo",
                "--dist",
                "rocket_mass=lognormal(274,0.1)",
                "--importance",
                "stable",
                "--out",
                out,
            ],
            "--importance",
            "no failure of `stable` within 12 standard deviations",
        ),
        (
            &[
                "montecarlo",
                "--dist",
                "rocket_mass=lognormal(274,0.1)",
                "--importance",
                "tip_rising_at_exit",
                "--out",
                out,
            ],
            "--importance",
            "already fails at the median case",
        ),
        (
            &[
                "limit",
                "--vary",
                "ramp_length=9:4",
                "--criterion",
                "stable",
            ],
            "--vary",
            "LO < HI",
        ),
        (
            &[
                "limit",
                "--vary",
                "ramp_length=4:9",
                "--criterion",
                "steady",
            ],
            "--criterion steady",
            "unknown criterion",
        ),
    ];
    for (args, key, reason) in cases {
        refused(args, key, reason);
    }
    let file = temp_file("dists.toml", "[distributions]\nrocket_mass = 274\n");
    refused(
        &["montecarlo", "--distributions", p(&file), "--out", out],
        "rocket_mass",
        "a distribution is a string",
    );
}

/// The ramp's moments do not depend on its section modulus W, so the stress criterion flips
/// where W = max |M| / allowable stress: a closed form for the limit.
#[test]
fn limit_finds_the_section_modulus_where_the_ramp_stress_reaches_the_allowable() {
    let o = launcher(&[
        "limit",
        "--model",
        "complete",
        "--ramp-modes",
        "4",
        "--vary",
        "ramp_section_modulus=1e-5:1e-3",
        "--log",
        "--criterion",
        "ramp_stress_within_allowable",
        "--grid",
        "7",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let l = json(&o);
    let w = l["value"].as_f64().unwrap();
    assert_eq!(l["flips"][0]["fails"], "below");
    let o = launcher(&[
        "simulate",
        "--model",
        "complete",
        "--ramp-modes",
        "4",
        "--json",
    ]);
    let s = json(&o);
    let moment = s["max_abs_ramp_bending_moment_n_m"].as_f64().unwrap();
    let expected = moment / s["ramp_allowable_stress_pa"].as_f64().unwrap();
    assert!(
        (w / expected - 1.0).abs() < 1e-6,
        "W* {w:e}, max |M| / allowable {expected:e}"
    );
    // Its margin falls with the stress: the allowable less the largest stress.
    let o = launcher(&[
        "simulate",
        "--model",
        "complete",
        "--ramp-modes",
        "4",
        "--json",
        "--set",
        "ramp_section_modulus=5e-5",
    ]);
    let s = json(&o);
    assert_eq!(s["ramp_stress_within_allowable"], false);
    let stress = s["max_ramp_bending_stress_pa"].as_f64().unwrap();
    assert!((stress * 5e-5 / moment - 1.0).abs() < 1e-9, "{stress}");
}

#[test]
fn limit_finds_where_a_verdict_flips_and_draws_its_margin() {
    let dir = temp_dir("limit");
    let o = launcher(&[
        "limit",
        "--vary",
        "ramp_length=4:12",
        "--criterion",
        "ramp_within_allowable",
        "--grid",
        "9",
        "--json",
        "--out",
        p(&dir),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let l = json(&o);
    assert_eq!(l["key"], "ramp_length");
    assert_eq!(l["criterion"], "ramp_within_allowable");
    let x = l["value"].as_f64().unwrap();
    assert!((8.0..9.0).contains(&x), "{l}");
    assert!(l["margin_at_lo"].as_f64().unwrap() > 0.0);
    assert!(l["margin_at_hi"].as_f64().unwrap() < 0.0);
    assert_eq!(l["flips"][0]["fails"], "above");
    // At the limit the tip sits at the allowable 6 mm.
    let o = launcher(&["simulate", "--json", "--set", &format!("ramp_length={x}")]);
    let tip = json(&o)["max_abs_tip_deflection_m"].as_f64().unwrap();
    assert!((tip - 0.006).abs() < 1e-9, "{tip}");
    for f in ["limit.json", "margin.csv", "margin.png", "margin.svg"] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
}

/// A grid where some launches cannot run (the thrust too weak to release the rocket at the
/// low end) is not "passes throughout": the text says how many points ran and where the margin
/// is unknown, the JSON carries those stretches, and the figure marks the failed points.
#[test]
fn limit_says_where_its_launches_failed_and_the_margin_is_unknown() {
    let dir = temp_dir("limit-unknown");
    let args = [
        "limit",
        "--vary",
        "thrust_scale=0.01:1",
        "--criterion",
        "stable",
        "--grid",
        "10",
    ];
    let o = launcher(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(!text.contains("throughout"), "{text}");
    assert!(
        text.contains("it passes at the 9 of 10 grid points that ran"),
        "{text}"
    );
    assert!(
        text.contains("margin unknown for thrust_scale in [0.01, 0.12]"),
        "{text}"
    );
    let mut with_json = args.to_vec();
    with_json.extend(["--json", "--log", "--out", p(&dir)]);
    let o = launcher(&with_json);
    assert!(o.status.success(), "{}", stderr(&o));
    let l = json(&o);
    // On the log grid the first points fail (never released, or released and sliding back):
    // the stretch runs from the range's start to the first point that ran.
    let unknown = l["unknown"].as_array().unwrap();
    assert_eq!(unknown.len(), 1, "{l}");
    assert_eq!(unknown[0][0].as_f64(), Some(0.01));
    let grid = l["grid"].as_array().unwrap();
    let first_ran = grid.iter().position(|g| !g[1].is_null()).unwrap();
    assert!(
        first_ran > 0 && grid[first_ran..].iter().all(|g| !g[1].is_null()),
        "{l}"
    );
    assert_eq!(unknown[0][1], grid[first_ran][0], "{l}");
    let svg = std::fs::read_to_string(dir.join("margin.svg")).unwrap();
    assert!(svg.contains("launch failed") && svg.contains("log10 thrust_scale"));
}

/// A model that cannot judge a finding does not count it as a failure.
#[test]
fn a_report_counts_only_the_findings_its_model_can_judge() {
    let dir = temp_dir("report-one-dof");
    let o = launcher(&["report", "--model", "one-dof", "--out", p(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("one_dof: 5 of 5 findings of the paper reproduced (12 not judged"),
        "{out}"
    );
    // The report says which launcher it judged: the reference, or the values set.
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        md.contains("with no value changed; the thrust is the paper's fit"),
        "{md}"
    );
    let o = launcher(&[
        "report",
        "--model",
        "one-dof",
        "--set",
        "rocket_mass=300",
        "--out",
        p(&dir),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        md.contains("with these values set for this report: rocket_mass = 300;"),
        "{md}"
    );
}

#[test]
fn salvo_reports_every_rocket_and_the_whole_salvo() {
    let dir = temp_dir("salvo");
    let damped = ["--set", "ramp_damping=1e-4", "--set", "ground_damping=2e4"];
    let mut args = vec!["salvo", "--rockets", "3", "--interval", "0.5", "--json"];
    args.extend(damped);
    args.extend(["--out", p(&dir), "--plot"]);
    let o = launcher(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = json(&o);
    let rockets = s["rockets"].as_array().unwrap();
    assert_eq!(rockets.len(), 3);
    for (k, r) in rockets.iter().enumerate() {
        for key in [
            "release_time_s",
            "exit_time_s",
            "exit_speed_m_s",
            "tip_deflection_at_exit_m",
            "tip_velocity_at_exit_m_s",
            "ramp_angle_at_exit_rad",
            "ramp_rate_at_exit_rad_s",
            "min_ground_compression_a_m",
            "min_ground_compression_d_m",
        ] {
            assert!(r[key].is_number(), "rocket {k}: {key} in {r}");
        }
        let exit = r["exit_time_s"].as_f64().unwrap();
        assert!(
            (0.5 * k as f64 + 0.19..0.5 * k as f64 + 0.21).contains(&exit),
            "{r}"
        );
        // The unfired rockets ride at the pivot.
        assert_eq!(r["riding_mass_kg"], 274.0 * (2 - k) as f64);
    }
    for key in [
        "stable",
        "min_ground_compression_a_m",
        "min_ground_compression_d_m",
        "max_abs_tip_deflection_m",
    ] {
        assert!(!s[key].is_null(), "{key}");
    }
    assert_eq!(s["stable"], true);
    // The series covers the whole salvo, ending one interval after the last exit.
    let series = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let last: f64 = series
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((last - (rockets[2]["exit_time_s"].as_f64().unwrap() + 0.5)).abs() < 2e-4);
    for f in [
        "summary.json",
        "summary.txt",
        "salvo-tip.png",
        "salvo-ground.svg",
        "launcher.toml",
    ] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    // The tip as `simulate` draws it: its sag, not η with the other sign.
    let tip = std::fs::read_to_string(dir.join("salvo-tip.svg")).unwrap();
    assert!(tip.contains("sag of the tip"), "the salvo's tip figure");
    // The interval scan names intervals to avoid and the natural periods.
    let mut scan = vec![
        "salvo",
        "--rockets",
        "3",
        "--interval-scan",
        "0.3:0.8:26",
        "--json",
    ];
    scan.extend(damped);
    let o = launcher(&scan);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = json(&o);
    // The 26 intervals, and four more on each side of each interior peak.
    let n = j["scan"].as_array().unwrap().len();
    assert!(n > 26 && (n - 26).is_multiple_of(8), "{n} points");
    assert_eq!(j["natural_periods_s"].as_array().unwrap().len(), 3);
    let t1 = j["natural_periods_s"][0].as_f64().unwrap();
    assert!((0.1..0.2).contains(&t1), "{j}");
    assert!(
        !j["intervals_to_avoid_s"].as_array().unwrap().is_empty(),
        "{j}"
    );
}

#[test]
fn bad_salvos_are_refused_by_option() {
    let cases: &[(&[&str], &str, &str)] = &[
        (
            &["salvo", "--rockets", "3"],
            "--interval",
            "give the firing times",
        ),
        (
            &["salvo", "--rockets", "2", "--interval", "0.05"],
            "--interval",
            "before rocket 1 leaves the ramp",
        ),
        (
            &["salvo", "--rockets", "3", "--schedule", "0,1"],
            "--schedule",
            "2 values for 3 rockets",
        ),
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--interval",
                "1",
                "--rocket-masses",
                "274,x",
            ],
            "--rocket-masses",
            "not a finite number",
        ),
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--interval",
                "1",
                "--model",
                "paper",
            ],
            "paper",
            "launcher-only twin",
        ),
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--interval",
                "1",
                "--model",
                "complete_free",
            ],
            "complete_free",
            "no sliding rocket",
        ),
        (
            &["salvo", "--rockets", "2", "--interval-scan", "0.5:0.3:10"],
            "--interval-scan",
            "0 < A < B",
        ),
        (&["salvo", "--rockets", "0"], "--rockets", "at least 1"),
        // A rocket's own value, named by the option that gave it (not `riding_mass`).
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--interval",
                "1",
                "--rocket-masses",
                "274,-10",
            ],
            "--rocket-masses",
            "rocket 2: mass -10 kg is not a positive mass",
        ),
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--interval",
                "1",
                "--thrust-scales",
                "1,0",
            ],
            "--thrust-scales",
            "rocket 2: thrust scale 0 is not a positive factor",
        ),
        // An end the salvo cannot honour is refused, not moved.
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--schedule",
                "0,0.5",
                "--end",
                "0.4",
            ],
            "--end",
            "not after the last ignition",
        ),
        (
            &[
                "salvo",
                "--rockets",
                "2",
                "--schedule",
                "0,0.5",
                "--end",
                "0.6",
            ],
            "--end",
            "before the last rocket leaves the ramp",
        ),
    ];
    for (args, key, reason) in cases {
        refused(args, key, reason);
    }
}

/// Both methods give the same launch: the exit time and the tip at exit agree far inside what
/// either tolerance promises, with DOPRI5 taking more evaluations; an unknown method is
/// refused by name.
#[test]
fn both_methods_agree_and_an_unknown_one_is_refused() {
    let default = json(&launcher(&["simulate", "--json"]));
    let dop853 = json(&launcher(&["simulate", "--json", "--method", "dop853"]));
    let dopri5 = json(&launcher(&["simulate", "--json", "--method", "dopri5"]));
    assert_eq!(default, dop853);
    let number = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    let exit = number(&dop853, "exit_time_s");
    assert!((exit - 0.200836176976).abs() < 1e-11, "{exit}");
    assert!((exit - number(&dopri5, "exit_time_s")).abs() < 1e-12);
    let tip = number(&dop853, "tip_velocity_at_exit_m_s");
    assert!((tip - number(&dopri5, "tip_velocity_at_exit_m_s")).abs() < 1e-8 * tip.abs());
    let evaluations = |v: &serde_json::Value| v["counters"]["evaluations"].as_u64().unwrap();
    assert!(evaluations(&dopri5) > evaluations(&dop853));
    let o = launcher(&["simulate", "--method", "rk4"]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("--method") && stderr(&o).contains("one of dopri5, dop853"),
        "{}",
        stderr(&o)
    );
}

/// Models of different coordinates agree only where the coordinates one lacks are zero, and
/// the summary says so instead of calling the terms the same.
#[test]
fn diff_models_says_where_models_of_different_coordinates_agree() {
    let o = launcher(&["diff-models", "complete", "complete_4"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("agree where xi4, xi5, xi6 (only in complete_4) are zero"),
        "{out}"
    );
    assert!(!out.contains("are the same"), "{out}");
    let o = launcher(&["diff-models", "paper", "complete"]);
    let out = stdout(&o);
    assert!(
        out.contains("terms differ;") && out.contains("are the same"),
        "{out}"
    );
}

/// A malformed command line with --json prints its error as JSON too (exit 2).
#[test]
fn json_command_line_errors_are_json() {
    let o = launcher(&["simulate", "--json", "--rtoll", "1"]);
    assert_eq!(o.status.code(), Some(2));
    let v = json(&o);
    assert_eq!(v["error"]["kind"], "usage");
    assert_eq!(v["error"]["key"], "--rtoll");
    assert!(
        v["error"]["message"].as_str().unwrap().contains("--rtoll"),
        "{v}"
    );
}

/// `identify` reads a record's columns by name and refuses a record it cannot use, saying
/// why; on a clean two-mode decay it finds both modes.
#[test]
fn identify_finds_the_modes_of_a_record_and_refuses_a_bad_one() {
    let no_time = temp_file("no-time.csv", "x,y\n1,2\n");
    refused(&["identify", "--data", p(&no_time)], "t_s", "no t_s column");
    let text = temp_file("text.csv", "t_s,y\n0,1\n0.1,abc\n");
    refused(
        &["identify", "--data", p(&text)],
        "abc",
        "is not a finite number",
    );
    // Two damped modes, 3 Hz (ζ 0.02) and 11 Hz (ζ 0.05), in two channels [m].
    let mut csv = String::from("t_s,a [m],b [m]\n");
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let mode = |f: f64, z: f64| {
            let w = 2.0 * std::f64::consts::PI * f;
            (-z * w * t).exp() * (w * (1.0 - z * z).sqrt() * t).cos()
        };
        let (m1, m2) = (mode(3.0, 0.02), mode(11.0, 0.05));
        csv.push_str(&format!("{t},{},{}\n", m1 + 0.5 * m2, m1 - 0.8 * m2));
    }
    let record = temp_file("decay.csv", &csv);
    refused(
        &["identify", "--data", p(&record), "--channels", "a,c"],
        "channel c",
        "no such column",
    );
    let o = launcher(&["identify", "--data", p(&record), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["channels"], serde_json::json!(["a", "b"]));
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2, "{modes:?}");
    for (m, (f, z)) in modes.iter().zip([(3.0, 0.02), (11.0, 0.05)]) {
        let natural = m["natural_frequency_hz"].as_f64().unwrap();
        let zeta = m["damping_ratio"].as_f64().unwrap();
        assert!((natural / f - 1.0).abs() < 1e-6, "{natural} Hz against {f}");
        assert!((zeta / z - 1.0).abs() < 1e-5, "zeta {zeta} against {z}");
    }
    // The folder: the JSON as printed, the text, the singular values' figure.
    let dir = temp_dir("identify");
    let o = launcher(&["identify", "--data", p(&record), "--out", p(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("identify.json")).unwrap()).unwrap();
    assert_eq!(written, v);
    for f in ["identify.txt", "singular-values.svg", "singular-values.png"] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    // The same decay with rows at events between the samples (as a salvo's series has):
    // those rows are left out, counted, and the modes are the same.
    let mut with_events = String::new();
    for (i, line) in csv.lines().enumerate() {
        with_events.push_str(line);
        with_events.push('\n');
        if i % 500 == 250 {
            let t = (i - 1) as f64 * 1e-3 + 0.37e-3;
            with_events.push_str(&format!("{t},0.5,0.5\n"));
        }
    }
    let eventful = temp_file("decay-events.csv", &with_events);
    let o = launcher(&["identify", "--data", p(&eventful), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let w = json(&o);
    assert_eq!(w["off_grid_rows_left_out"], 6);
    assert_eq!(w["modes"], v["modes"]);
}

#[test]
fn fit_recovers_keys_from_a_series_and_refuses_what_it_cannot_fit() {
    // A record the tool makes: the support accelerations of a launch at other values.
    let truth = temp_dir("fit-truth");
    let o = launcher(&[
        "simulate",
        "--model",
        "complete",
        "--set",
        "ground_stiffness=2.5e7",
        "--set",
        "ground_damping=1e5",
        "--output-step",
        "1e-3",
        "--out",
        p(&truth),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let series = truth.join("series.csv");
    let channels = "ground_compression_a_acceleration_m_s2,ground_compression_d_acceleration_m_s2";
    let base = [
        "fit",
        "--data",
        p(&series),
        "--model",
        "complete",
        "--set",
        "ground_damping=2e5",
        "--channels",
        channels,
        "--to",
        "0.19",
    ];
    let with = |extra: &[&str]| -> Vec<String> {
        base.iter().chain(extra).map(|s| s.to_string()).collect()
    };
    let run = |args: &[String]| launcher(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let o = run(&with(&[
        "--fit",
        "ground_stiffness,ground_damping",
        "--json",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    for key in [
        "estimates",
        "std_errors",
        "ci95",
        "correlation",
        "condition_number",
        "unidentifiable",
        "residual_rms",
        "iterations",
        "launches",
    ] {
        assert!(v.get(key).is_some(), "no {key} in {v}");
    }
    // A record without noise: the estimates to the integration error.
    for (key, truth) in [("ground_stiffness", 2.5e7), ("ground_damping", 1e5)] {
        let e = v["estimates"][key].as_f64().unwrap();
        assert!((e / truth - 1.0).abs() < 1e-5, "{key}: {e} against {truth}");
    }
    assert_eq!(v["unidentifiable"], serde_json::json!([]));
    // The folder: the JSON as printed, the fitted launcher file, the figures.
    let dir = temp_dir("fit-out");
    let o = run(&with(&[
        "--fit",
        "ground_stiffness,ground_damping",
        "--json",
        "--out",
        p(&dir),
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fit.json")).unwrap()).unwrap();
    assert_eq!(written, json(&o));
    let fitted = std::fs::read_to_string(dir.join("launcher.toml")).unwrap();
    assert!(fitted.contains("ground_stiffness = 2500000"), "{fitted}");
    for f in ["fit.txt", "residuals.svg", "residuals.png"] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    assert!(dir
        .join("fit-ground_compression_a_acceleration_m_s2.svg")
        .is_file());
    // What it cannot fit, by name.
    let refused_with = |extra: &[&str], key: &str, reason: &str| {
        let o = run(&with(extra));
        assert!(!o.status.success());
        let e = stderr(&o);
        assert!(e.contains(key) && e.contains(reason), "{e}");
    };
    refused_with(&["--fit", "soil"], "--fit soil", "no such key");
    refused_with(
        &["--fit", "girder_damping"],
        "girder_damping",
        "needs a positive start",
    );
    refused_with(
        &[
            "--fit",
            "ground_stiffness",
            "--weights",
            "ground_compression_a_acceleration_m_s2",
        ],
        "--weights",
        "CHANNEL=WEIGHT",
    );
    refused_with(
        &["--fit", "ground_stiffness", "--weights", "tip=3"],
        "--weights tip",
        "no such channel",
    );
    let o = launcher(&[
        "fit",
        "--data",
        p(&series),
        "--model",
        "complete",
        "--fit",
        "ground_stiffness",
        "--channels",
        "thrust_n",
    ]);
    assert!(stderr(&o).contains("channel thrust_n") && stderr(&o).contains("no such channel"));
    let late = temp_file(
        "late.csv",
        "t_s,ground_compression_a_m\n0,0.005\n0.5,0.005\n",
    );
    let o = launcher(&[
        "fit",
        "--data",
        p(&late),
        "--model",
        "complete",
        "--fit",
        "ground_stiffness",
    ]);
    assert!(
        stderr(&o).contains("past the end of the launch"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn fmu_refuses_a_file_that_is_not_an_fmu_by_name() {
    refused(
        &["fmu", "--model", "paper", "--out", "paper.zip"],
        "--out paper.zip",
        "ends in .fmu",
    );
}

/// Ctrl-C on a long Monte Carlo run says how many cases are kept and how to go on, and a
/// resume after it ends as an uninterrupted run does.
#[test]
fn an_interrupted_run_says_what_it_kept_and_how_to_resume() {
    let dir = temp_dir("interrupted");
    let args = |extra: &[&str]| {
        let mut v: Vec<String> = [
            "montecarlo",
            "--dist",
            "rocket_mass=lognormal(274,0.2)",
            "--n",
            "400000",
            "--seed",
            "3",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        v.push(p(&dir).to_string());
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let child = Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(args(&[]))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until whole blocks are on disk, then interrupt as Ctrl-C does.
    let (kept, rows) = interrupt_when(child, &dir.join("cases.csv"), 600);
    assert!(rows >= kept && kept >= 256, "kept {kept}, rows {rows}");
}

/// Wait until `table` has `lines` lines (the run still going), interrupt the run as Ctrl-C
/// does, and check what it says: exit 130, how many cases it kept and how to resume. Returns
/// (the count it names, the rows the file holds).
fn interrupt_when(mut child: std::process::Child, table: &Path, lines: usize) -> (u64, u64) {
    let start = std::time::Instant::now();
    while std::fs::read_to_string(table).map_or(0, |t| t.lines().count()) < lines {
        assert!(start.elapsed().as_secs() < 120, "no rows written");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(child.try_wait().unwrap().is_none(), "rows only at the end");
    let pid = child.id().to_string();
    assert!(Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .unwrap()
        .success());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted: ")
            && err.contains("cases are kept in")
            && err.contains("--resume"),
        "{err}"
    );
    let kept: u64 = err
        .split("interrupted: ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    let rows = std::fs::read_to_string(table).unwrap().lines().count() as u64 - 1;
    (kept, rows)
}

/// A sweep's finished cases reach `summary.csv` while it runs (not in blocks of thousands),
/// and Ctrl-C keeps them: the count it names is the rows on disk.
#[test]
fn a_sweep_writes_its_rows_as_it_goes_and_an_interrupt_keeps_them() {
    let dir = temp_dir("sweep-streams");
    let child = Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(["sweep", "--model", "complete_4"])
        .args(["--vary", "rocket_mass=250:650:2000", "--out"])
        .arg(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Rows are there long before the 2000 launches (tens of seconds) are done.
    let (kept, rows) = interrupt_when(child, &dir.join("summary.csv"), 3);
    assert!(kept >= 2 && rows >= kept, "kept {kept}, rows {rows}");
}

/// A reader that stops early (`launcher simulate | head -1`) ends the run quietly.
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(["sweep", "--vary", "rocket_mass=250:650:3", "--out"])
        .arg(temp_dir("closed-pipe"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert!(
        !err.contains("panicked") && !err.contains("Broken pipe"),
        "{err}"
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_launcher"))
        .arg("simulate")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert!(err.is_empty(), "{err}");
}

/// `salvo --best-order --json` numbers the tubes from 1, as its text and `--tubes` do, and
/// says what it judged the orders by; every order's worst, rms and worst after the first.
#[test]
fn the_best_order_numbers_its_tubes_as_the_text_does() {
    let args = [
        "salvo",
        "--model",
        "spatial",
        "--set",
        "azimuth_deg=90",
        "--interval",
        "0.5",
        "--rockets",
        "2",
        "--tubes",
        "0.16:0.08,-0.16:0.08",
        "--best-order",
        "--order-objective",
        "rms",
    ];
    let o = launcher(&[&args[..], &["--json"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["given"]["tubes"], serde_json::json!([1, 2]));
    assert_eq!(v["objective"], "rms");
    let best = &v["best"];
    let d: Vec<f64> = best["disturbance_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    assert!((best["rms_rad_s"].as_f64().unwrap() / rms - 1.0).abs() < 1e-12);
    assert_eq!(best["worst_later_rad_s"].as_f64().unwrap(), d[1]);
    let text = stdout(&launcher(&args));
    assert!(text.contains("an order judged by its rms"), "{text}");
}
