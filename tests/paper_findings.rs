//! The paper's reported findings (docs/model.md, "What the paper reports"), judged by the
//! rules of the findings table (`studies::paper::FINDINGS`, the same table the report reads)
//! on the reference launcher. The reference launcher's values are assumed (the paper gives
//! none), so each rule says how closely a finding is expected to carry over; the expected
//! verdicts below are this tool's, model by model, and a change of any is a change of result.

use launcher::model::registry;
use launcher::studies::paper::{run, FINDINGS};
use launcher::Case;

fn check(model: &str, expected: &[(&str, bool)]) {
    let st = run(&Case::reference(), registry::info(model).unwrap()).unwrap();
    assert_eq!(
        expected.len(),
        FINDINGS.len(),
        "every finding has an expected verdict"
    );
    for f in FINDINGS {
        let j = (f.judge)(&st);
        let want = expected.iter().find(|(k, _)| *k == f.key).map(|(_, v)| *v);
        println!(
            "{model}: {:<24} {:<5} {}",
            f.key,
            format!("{:?}", j.agrees),
            j.measured
        );
        assert_eq!(j.agrees, want, "{model}: {} — {}", f.claim, j.measured);
    }
}

#[test]
fn the_paper_model_reproduces_12_of_17_findings() {
    check(
        "paper",
        &[
            ("four_engines_sooner", true),
            ("one_dof_travel", true),
            ("mass_450_longer", true),
            ("mass_600_longer", true),
            ("reference_stable", true),
            ("engines_ground", true),
            ("mass_deformations", false),
            ("friction_small", true),
            ("length_lowers_a", false),
            ("length_raises_tip", true),
            ("ten_metres_exceeds", true),
            ("elevation_lowers_a", false),
            ("elevation_raises_tip", true),
            ("elevation_motion", true),
            ("exit_deflection_engines", false),
            ("exit_velocity_engines", true),
            ("tip_sign_change", false),
        ],
    );
}

#[test]
fn the_complete_model_reproduces_13_of_17_findings() {
    check(
        "complete",
        &[
            ("four_engines_sooner", true),
            ("one_dof_travel", true),
            ("mass_450_longer", true),
            ("mass_600_longer", true),
            ("reference_stable", true),
            ("engines_ground", true),
            ("mass_deformations", false),
            ("friction_small", true),
            ("length_lowers_a", false),
            ("length_raises_tip", true),
            ("ten_metres_exceeds", true),
            ("elevation_lowers_a", true),
            ("elevation_raises_tip", true),
            ("elevation_motion", true),
            ("exit_deflection_engines", true),
            ("exit_velocity_engines", false),
            ("tip_sign_change", false),
        ],
    );
}
