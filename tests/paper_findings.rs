//! The paper's reported findings (MODEL.md, "What the paper reports"), as tests on the
//! reference launcher. The reference launcher's values are assumed (the paper gives none), so
//! each band below says how closely a finding is expected to carry over, and why.

use launcher::{simulate, Case, ModelKind, Settings};

fn exit_time(case: &Case) -> f64 {
    simulate(&case.launcher, &case.thrust, &Settings::default())
        .unwrap()
        .summary
        .exit_time_s
        .unwrap()
}

#[test]
fn four_engines_leave_the_ramp_about_15_percent_sooner() {
    let three = exit_time(&Case::reference());
    let four = exit_time(&Case::reference().with("engines", 4.0).unwrap());
    let sooner = 1.0 - four / three;
    println!(
        "3 engines {three:.6} s, 4 engines {four:.6} s: {:.2} % sooner",
        100.0 * sooner
    );
    // "About 15 %": the ratio follows from the two thrust fits and the rocket mass, hardly from
    // the assumed launcher. A band of ±5 points reads "about" generously but excludes a wrong
    // fit (four engines with the three-engine fit give 0 %, an unclamped or mis-scaled fit far
    // more than 20 %).
    assert!(
        (0.10..=0.20).contains(&sooner),
        "{:.2} % sooner",
        100.0 * sooner
    );
}

#[test]
fn heavier_rockets_take_27_and_47_percent_longer() {
    let base = exit_time(&Case::reference());
    let longer =
        |m: f64| exit_time(&Case::reference().with("rocket_mass", m).unwrap()) / base - 1.0;
    let (m450, m600) = (longer(450.0), longer(600.0));
    println!(
        "450 kg: {:.2} % longer, 600 kg: {:.2} % longer",
        100.0 * m450,
        100.0 * m600
    );
    // The paper states whole percents; allow ±2 points for its rounding and our launcher.
    assert!((m450 - 0.27).abs() <= 0.02, "450 kg: {:.2} %", 100.0 * m450);
    assert!((m600 - 0.47).abs() <= 0.02, "600 kg: {:.2} %", 100.0 * m600);
}

#[test]
fn one_and_four_degree_models_differ_by_under_half_a_percent_in_travel() {
    let case = Case::reference();
    let run = |model| {
        let settings = Settings {
            model,
            output_step: Some(1e-4),
            ..Settings::default()
        };
        simulate(&case.launcher, &case.thrust, &settings)
            .unwrap()
            .series
    };
    let (four, one) = (run(ModelKind::Paper), run(ModelKind::OneDof));
    let threshold = 0.01 * case.launcher.ramp_length;
    let mut worst = 0.0f64;
    let mut compared = 0;
    // Common output instants (the exit instants, appended last, differ).
    for (a, b) in four.iter().zip(&one).filter(|(a, b)| a.t == b.t) {
        if a.q[2] >= threshold && b.q[2] <= case.launcher.ramp_length {
            worst = worst.max(((b.q[2] - a.q[2]) / a.q[2]).abs());
            compared += 1;
        }
    }
    println!(
        "largest relative difference of ξ2 over {compared} instants: {:.3e}",
        worst
    );
    assert!(compared > 1000);
    assert!(worst < 0.005, "{:.3} %", 100.0 * worst);
}

#[test]
fn the_reference_launch_is_stable() {
    let case = Case::reference();
    let s = simulate(&case.launcher, &case.thrust, &Settings::default())
        .unwrap()
        .summary;
    assert!(s.stable && s.lift_off.is_none());
    assert!(s.min_ground_compression_a_m > 0.0 && s.min_ground_compression_d_m > 0.0);
    // Both engines' ground deflections differ little ("does not differ significantly").
    let four = Case::reference().with("engines", 4.0).unwrap();
    let s4 = simulate(&four.launcher, &four.thrust, &Settings::default())
        .unwrap()
        .summary;
    let change = (s4.min_ground_compression_a_m - s.min_ground_compression_a_m).abs()
        / s.static_state.ground_compression_a_m;
    println!(
        "min Δ_A: 3 engines {:.4} mm, 4 engines {:.4} mm",
        s.min_ground_compression_a_m * 1e3,
        s4.min_ground_compression_a_m * 1e3
    );
    assert!(
        change < 0.05,
        "min Δ_A changes by {:.1} % of its static value",
        100.0 * change
    );
}
