//! The command line: the reference launch, the JSON interface, and a clear error with a
//! non-zero exit for each kind of bad input.

use std::process::{Command, Output};

fn launcher(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn temp_file(name: &str, content: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("launcher-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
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

#[test]
fn reference_launch_prints_its_summary_and_verdicts() {
    let o = launcher(&["simulate"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.contains("exit              t = 0.2008"), "{out}");
    assert!(
        out.contains("launcher stable (Δ_A, Δ_D ≥ 0 throughout)     yes"),
        "{out}"
    );
}

#[test]
fn json_summary_has_the_stable_keys() {
    let o = launcher(&["simulate", "--json", "--set", "engines=4"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "release_time_s",
        "exit_time_s",
        "exit_speed_m_s",
        "tip_deflection_at_exit_m",
        "tip_velocity_at_exit_m_s",
        "min_ground_compression_a_m",
        "min_ground_compression_a_time_s",
        "min_ground_compression_d_m",
        "min_ground_compression_d_time_s",
        "max_abs_tip_deflection_m",
        "stable",
        "ramp_within_allowable",
        "tip_rising_at_exit",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for key in [
        "xi0_m",
        "xi1_rad",
        "xi3_m",
        "ground_compression_a_m",
        "ground_compression_d_m",
    ] {
        assert!(v["static"].get(key).is_some(), "missing static.{key}");
    }
    let exit = v["exit_time_s"].as_f64().unwrap();
    assert!((exit - 0.17538726).abs() < 1e-7, "{exit}");
}

#[test]
fn out_writes_series_and_summary() {
    let dir = std::env::temp_dir().join(format!("launcher-cli-out-{}", std::process::id()));
    let o = launcher(&["simulate", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let rows = csv.lines().count();
    assert!(csv.starts_with("t_s,xi0_m"), "{}", &csv[..80]);
    assert!(rows > 2000, "{rows} rows at 1e-4 s over 0.2 s");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["stable"], true);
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
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = v["mass_matrix"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    // M[2][2] is the rocket mass: e·e = 1.
    assert!((m[2][2].as_f64().unwrap() - 274.0).abs() < 1e-6); // m5 (1 + (ξ3 φ')²)
    assert_eq!(v["sliding"], true);
    for key in [
        "rhs",
        "accelerations",
        "kinetic_energy_j",
        "potential_energy_j",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    refused(&["eval", "--state", "1,2,3"], "--state", "9 finite numbers");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    refused(
        &["simulate", "--set", "rocket_weight=3"],
        "rocket_weight",
        "unknown key",
    );
    refused(
        &["simulate", "--set", "rocket_mass="],
        "rocket_mass",
        "missing value",
    );
    refused(
        &["simulate", "--set", "rocket_mass=heavy"],
        "rocket_mass",
        "not a number",
    );
    refused(
        &["simulate", "--set", "rocket_mass=nan"],
        "rocket_mass",
        "finite",
    );
    refused(
        &["simulate", "--set", "ground_stiffness=inf"],
        "ground_stiffness",
        "finite",
    );
    refused(
        &["simulate", "--set", "rocket_mass=-274"],
        "rocket_mass",
        "positive",
    );
    refused(
        &["simulate", "--set", "girder_stiffness=0"],
        "girder_stiffness",
        "positive",
    );
    refused(
        &["simulate", "--set", "elevation_deg=0"],
        "elevation_deg",
        "(0°, 90°)",
    );
    refused(
        &["simulate", "--set", "elevation_deg=90"],
        "elevation_deg",
        "(0°, 90°)",
    );
    refused(
        &["simulate", "--set", "ramp_support=6.3"],
        "ramp_support",
        "inside (0, ramp_length",
    );
    refused(
        &["simulate", "--set", "ramp_support=-1"],
        "ramp_support",
        "positive",
    );
    refused(
        &["simulate", "--set", "engines=5"],
        "engines",
        "3 or 4 unless a thrust table",
    );
    refused(
        &["simulate", "--set", "friction=-0.1"],
        "friction",
        "negative",
    );
    refused(
        &[
            "simulate",
            "--model",
            "complete",
            "--set",
            "chassis_pitch_inertia=-5",
        ],
        "chassis_pitch_inertia",
        "positive",
    );
    refused(&["simulate", "--rtol", "0"], "rtol", "(0, 1)");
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
        table.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn bad_launcher_files_are_refused_by_name() {
    let reference = String::from_utf8(launcher(&["params"]).stdout).unwrap();
    let complete = temp_file("complete.toml", &reference);
    let o = launcher(&["simulate", "--json", "--config", complete.to_str().unwrap()]);
    assert!(
        o.status.success(),
        "the printed reference file reads back: {}",
        stderr(&o)
    );

    let missing = temp_file(
        "missing.toml",
        &reference.replace("rocket_mass = 274.0", ""),
    );
    refused(
        &["simulate", "--config", missing.to_str().unwrap()],
        "rocket_mass",
        "missing value",
    );
    let unknown = temp_file("unknown.toml", &format!("{reference}\nrocket_colour = 1\n"));
    refused(
        &["simulate", "--config", unknown.to_str().unwrap()],
        "rocket_colour",
        "unknown key",
    );
    let text = temp_file(
        "text.toml",
        &reference.replace("rocket_mass = 274.0", "rocket_mass = \"heavy\""),
    );
    refused(
        &["simulate", "--config", text.to_str().unwrap()],
        "rocket_mass",
        "expected a number",
    );
    let broken = temp_file("broken.toml", "rocket_mass = = 3\n");
    refused(
        &["simulate", "--config", broken.to_str().unwrap()],
        "(file)",
        "not valid TOML",
    );
    refused(
        &["simulate", "--config", "/nonexistent/launcher.toml"],
        "/nonexistent/launcher.toml",
        "No such file",
    );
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
            "duplicate.csv",
            "0,1000\n0.1,2000\n0.1,2500\n",
            "line 3",
            "duplicate time",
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
        refused(
            &["simulate", "--thrust-table", path.to_str().unwrap()],
            place,
            reason,
        );
    }
}

#[test]
fn diff_models_names_the_changed_terms() {
    let o = launcher(&["diff-models", "paper", "complete"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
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
    assert!(out.contains("M[2][2]") && !out.lines().any(|l| l.starts_with("differs  M[2][2]")));
}

#[test]
fn report_writes_every_figure_and_the_findings() {
    let dir = std::env::temp_dir().join(format!("launcher-report-{}", std::process::id()));
    let o = launcher(&["report", "--out", dir.to_str().unwrap(), "--model", "paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        md.contains("| Four engines leave the ramp about 15 % sooner than three"),
        "{md}"
    );
    for n in 4..=16 {
        let found = std::fs::read_dir(&dir).unwrap().flatten().any(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with(&format!("fig{n:02}-"))
                && e.path().extension().is_some_and(|x| x == "png")
        });
        assert!(found, "figure {n} missing");
    }
    let png = std::fs::read(dir.join("fig04-rocket-travel.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000);
    let svg = std::fs::read_to_string(dir.join("fig04-rocket-travel.svg")).unwrap();
    assert!(svg.contains("time t [s]") && svg.contains("3 engines"));
}

#[test]
fn sweep_writes_one_row_per_case() {
    let dir = std::env::temp_dir().join(format!("launcher-sweep-{}", std::process::id()));
    let o = launcher(&[
        "sweep",
        "--vary",
        "rocket_mass=274,450,600",
        "--vary",
        "engines=3:4:2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 7, "{csv}");
    assert!(rows[0].starts_with("rocket_mass,engines,release_time_s,exit_time_s"));
    assert!(rows[1].starts_with("274,3,") && rows[6].starts_with("600,4,"));
    refused(
        &[
            "sweep",
            "--vary",
            "rocket_mass=1:2:0",
            "--out",
            dir.to_str().unwrap(),
        ],
        "--vary",
        "count",
    );
    refused(
        &[
            "sweep",
            "--vary",
            "colour=1,2",
            "--out",
            dir.to_str().unwrap(),
        ],
        "colour",
        "unknown key",
    );
}
