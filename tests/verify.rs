//! `launcher verify`: the launch again at a tolerance 100× tighter and with two more shape
//! functions, each outcome's change, the verdicts, and the moment at rest against the
//! statics, for any launcher.

use launcher::model::registry;
use launcher::studies::verify::{verify, Verification};
use launcher::{Case, Settings};

fn check<'a>(v: &'a Verification, key: &str) -> &'a launcher::studies::verify::Check {
    v.checks
        .iter()
        .find(|c| c.key == key)
        .unwrap_or_else(|| panic!("no check of {key}"))
}

/// `complete_4` against `complete_6` and itself 100× tighter: the headline is the largest
/// change of a headline outcome; the peak moment moves by what the convergence table of
/// `tests/loads.rs` says (0.16 %); the tolerance moves the exit time by far less; the moment at
/// rest is the statics; no verdict changes. The paper model has no richer model and its moment
/// at rest misses the statics by 91 %.
#[test]
fn a_verification_says_how_far_each_outcome_is_converged() {
    let v = verify(
        &Case::reference(),
        registry::info("complete_4").unwrap(),
        &Settings::default(),
    )
    .unwrap();
    assert_eq!(v.richer_model.as_deref(), Some("complete_6"));
    let largest = v
        .checks
        .iter()
        .filter(|c| c.headline)
        .flat_map(|c| [c.tolerance, c.shape_functions])
        .flatten()
        .fold(0.0, f64::max);
    assert_eq!(v.converged_to, largest);
    assert!(
        v.converged_to > 0.0 && v.converged_to < 0.05,
        "{}",
        v.converged_to
    );
    let peak = check(&v, "max_abs_ramp_bending_moment_n_m");
    let e = peak.shape_functions.unwrap();
    assert!(
        (e - 0.0016).abs() < 3e-4,
        "peak moment against complete_6: {e}"
    );
    let exit = check(&v, "exit_time_s");
    assert!(exit.tolerance.unwrap() < 1e-8, "{:?}", exit.tolerance);
    assert!(!check(&v, "max_abs_ramp_bending_moment_time_s").headline);
    let statics = v.statics.as_ref().unwrap();
    assert!(statics.error < 1e-9, "{statics:?}");
    assert!(v.verdicts_changed.is_empty(), "{:?}", v.verdicts_changed);
    // The energy balance closes (a wrong term of M or f would break it).
    let energy = v.energy.as_ref().unwrap();
    assert!(energy.error < 1e-10 && energy.work_j > 1e5, "{energy:?}");

    let paper = verify(
        &Case::reference(),
        registry::info("paper").unwrap(),
        &Settings::default(),
    )
    .unwrap();
    assert!(paper.richer_model.is_none());
    assert!(paper.checks.iter().all(|c| c.shape_functions.is_none()));
    let e = paper.statics.as_ref().unwrap().error;
    assert!(
        (e - 0.907).abs() < 0.01,
        "paper's moment at rest off the statics by {e}"
    );
    // Its headline is that distance, not its tolerance's tiny changes.
    assert_eq!(paper.converged_to, e);
    assert_eq!(paper.worst, launcher::studies::verify::STATICS_KEY);
    // The spatial family has 1 and 4 shape functions: spatial is checked against spatial_4.
    let spatial = verify(
        &Case::reference(),
        registry::info("spatial").unwrap(),
        &Settings::default(),
    )
    .unwrap();
    assert_eq!(spatial.richer_model.as_deref(), Some("spatial_4"));
}

/// The command line: text with the report's line, and the same as JSON.
#[test]
fn the_verify_command_prints_a_line_for_a_report() {
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_launcher"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let text = run(&["verify", "--model", "complete", "--ramp-modes", "2"]);
    assert!(text.contains("with the model complete_4"), "{text}");
    assert!(text.contains("converged to "), "{text}");
    assert!(text.contains("verdicts: every one the same"), "{text}");
    let json: serde_json::Value = serde_json::from_str(&run(&[
        "verify",
        "--model",
        "complete",
        "--ramp-modes",
        "2",
        "--json",
    ]))
    .unwrap();
    assert_eq!(json["richer_model"], "complete_4");
    assert!(json["converged_to"].as_f64().unwrap() > 0.0);
    assert!(json["checks"].as_array().unwrap().len() > 20);
    // `simulate --verify`: the summary with the same verification beside its keys.
    let both: serde_json::Value = serde_json::from_str(&run(&[
        "simulate",
        "--model",
        "complete",
        "--ramp-modes",
        "2",
        "--verify",
        "--json",
    ]))
    .unwrap();
    assert!(both["exit_time_s"].is_number());
    assert_eq!(both["verification"]["converged_to"], json["converged_to"]);
}
