//! The paper's studies, the counterparts of its figures 4 to 16, and a Markdown report with
//! the summary tables and each finding the paper states beside this tool's number.
//!
//! Nothing here is tuned to agree: each finding is judged by a rule written next to it, and a
//! disagreement is reported as such.

use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;

use crate::case::Case;
use crate::equations::ModelKind;
use crate::error::Error;
use crate::launch::{simulate, Launch, Sample, Settings};
use crate::output::write_file;
use crate::plots::{save, Chart, Curve};

/// A one-key study of the paper.
struct Study {
    key: &'static str,
    values: &'static [f64],
    label: fn(f64) -> String,
}

const ENGINES: Study = Study {
    key: "engines",
    values: &[3.0, 4.0],
    label: |v| format!("{v} engines"),
};
const MASS: Study = Study {
    key: "rocket_mass",
    values: &[274.0, 450.0, 600.0],
    label: |v| format!("m5 = {v} kg"),
};
const LENGTH: Study = Study {
    key: "ramp_length",
    values: &[3.5, 5.0, 6.3, 8.0, 10.0],
    label: |v| format!("l10 = {v} m"),
};
const ELEVATION: Study = Study {
    key: "elevation_deg",
    values: &[15.0, 30.0, 45.0, 60.0, 75.0],
    label: |v| format!("α = {v}°"),
};
const FRICTION: Study = Study {
    key: "friction",
    values: &[0.0, 0.05, 0.1, 0.2],
    label: |v| format!("μ = {v}"),
};

/// The launches of one study for one model.
struct Results {
    labels: Vec<String>,
    launches: Vec<Launch>,
}

fn settings(model: ModelKind) -> Settings {
    Settings {
        model,
        output_step: Some(1e-4),
        ..Settings::default()
    }
}

fn run_study(study: &Study, model: ModelKind) -> Result<Results, Error> {
    let launches = study
        .values
        .par_iter()
        .map(|&v| {
            let case = Case::reference().with(study.key, v)?;
            simulate(&case.launcher, &case.thrust, &settings(model))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Results {
        labels: study.values.iter().map(|&v| (study.label)(v)).collect(),
        launches,
    })
}

fn curve(label: &str, series: &[Sample], y: impl Fn(&Sample) -> f64) -> Curve {
    Curve {
        label: label.to_string(),
        points: series.iter().map(|p| (p.t, y(p))).collect(),
    }
}

fn family(r: &Results, y: impl Fn(&Sample) -> f64 + Copy) -> Vec<Curve> {
    r.labels
        .iter()
        .zip(&r.launches)
        .map(|(l, launch)| curve(l, &launch.series, y))
        .collect()
}

fn chart(title: &str, y_label: &str, curves: Vec<Curve>) -> Chart {
    Chart {
        title: title.to_string(),
        x_label: "time t [s]".into(),
        y_label: y_label.to_string(),
        curves,
    }
}

/// 100·(ξ2 of the one-degree model − ξ2 of the model)/ξ2 of the model, where ξ2 ≥ 1 % of l10.
fn travel_error(model: &[Sample], one_dof: &[Sample], ramp_length: f64) -> Vec<(f64, f64)> {
    model
        .iter()
        .zip(one_dof)
        .filter(|(a, b)| a.t == b.t && a.q[2] >= 0.01 * ramp_length && b.q[2] <= ramp_length)
        .map(|(a, b)| (a.t, 100.0 * (b.q[2] - a.q[2]) / a.q[2]))
        .collect()
}

/// One finding of the paper, this tool's number, and whether it agrees.
pub struct Finding {
    /// What the paper says.
    pub claim: String,
    /// This tool's number, in words.
    pub measured: String,
    /// The rule applied.
    pub rule: String,
    /// Whether the number meets the rule.
    pub agrees: bool,
}

fn finding(claim: &str, measured: String, rule: &str, agrees: bool) -> Finding {
    Finding {
        claim: claim.into(),
        measured,
        rule: rule.into(),
        agrees,
    }
}

fn exit(l: &Launch) -> f64 {
    l.summary.exit_time_s.unwrap_or(f64::NAN)
}
fn min_a(l: &Launch) -> f64 {
    l.summary.min_ground_compression_a_m
}
fn max_tip(l: &Launch) -> f64 {
    l.summary.max_abs_tip_deflection_m
}
fn monotonic(v: &[f64], increasing: bool) -> bool {
    v.windows(2)
        .all(|w| if increasing { w[1] > w[0] } else { w[1] < w[0] })
}
fn mm(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{:.3}", x * 1e3))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Everything computed for one model.
pub struct ModelReport {
    /// The model.
    pub model: ModelKind,
    /// Its findings.
    pub findings: Vec<Finding>,
    tables: String,
}

fn table(title: &str, r: &Results) -> String {
    let mut o = format!(
        "\n#### {title}\n\n| case | exit time [s] | exit speed [m/s] | min Δ_A [mm] | min Δ_D [mm] | max abs ξ3 [mm] | ξ3 at exit [mm] | ξ̇3 at exit [m/s] | stable | ramp within allowable |\n|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for (label, l) in r.labels.iter().zip(&r.launches) {
        let s = &l.summary;
        let _ = writeln!(
            o,
            "| {label} | {:.6} | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} | {:.5} | {} | {} |",
            exit(l),
            s.exit_speed_m_s.unwrap_or(f64::NAN),
            s.min_ground_compression_a_m * 1e3,
            s.min_ground_compression_d_m * 1e3,
            s.max_abs_tip_deflection_m * 1e3,
            s.tip_deflection_at_exit_m.unwrap_or(f64::NAN) * 1e3,
            s.tip_velocity_at_exit_m_s.unwrap_or(f64::NAN),
            if s.stable { "yes" } else { "**no**" },
            if s.ramp_within_allowable {
                "yes"
            } else {
                "**no**"
            },
        );
    }
    o
}

/// Run every study of the paper for a model; draw its figures into `dir`.
fn model_report(dir: &Path, model: ModelKind) -> Result<ModelReport, Error> {
    let engines = run_study(&ENGINES, model)?;
    let rigid = run_study(&ENGINES, ModelKind::OneDof)?;
    let mass = run_study(&MASS, model)?;
    let length = run_study(&LENGTH, model)?;
    let elevation = run_study(&ELEVATION, model)?;
    let friction = run_study(&FRICTION, model)?;
    let suffix = if model == ModelKind::Paper {
        String::new()
    } else {
        format!("-{}", model.name())
    };
    let name = model.name();
    let fig =
        |n: u32, what: &str, c: Chart| save(&dir.join(format!("fig{n:02}-{what}{suffix}")), &c);
    let ramp = Case::reference().launcher.ramp_length;

    let xi2 = |p: &Sample| p.q[2];
    let sag_mm = |p: &Sample| -p.q[3] * 1e3;
    let tip_rate = |p: &Sample| p.dq[3];
    let da_mm = |p: &Sample| p.delta_a * 1e3;
    fig(
        4,
        "rocket-travel",
        chart(
            &format!("Fig. 4: rocket travel along the ramp ({name} model)"),
            "ξ2 [m]",
            family(&engines, xi2),
        ),
    )?;
    let errors = engines
        .labels
        .iter()
        .zip(engines.launches.iter().zip(&rigid.launches))
        .map(|(l, (a, b))| Curve {
            label: l.clone(),
            points: travel_error(&a.series, &b.series, ramp),
        })
        .collect();
    fig(
        5,
        "one-dof-error",
        chart(
            &format!("Fig. 5: one-degree model error in rocket travel vs the {name} model"),
            "(ξ2,1dof − ξ2)/ξ2 [%]",
            errors,
        ),
    )?;
    let mut ground = family(&engines, da_mm);
    for c in &mut ground {
        c.label = format!("Δ_A, {}", c.label);
    }
    for c in family(&engines, |p| p.delta_d * 1e3) {
        ground.push(Curve {
            label: format!("Δ_D, {}", c.label),
            points: c.points,
        });
    }
    fig(
        6,
        "ground-compression",
        chart(
            &format!("Fig. 6: ground compression under the supports ({name} model)"),
            "Δ [mm]",
            ground,
        ),
    )?;
    fig(
        7,
        "tip-deflection",
        chart(
            &format!("Fig. 7: ramp-tip deflection ({name} model)"),
            "sag −ξ3 [mm]",
            family(&engines, sag_mm),
        ),
    )?;
    fig(
        8,
        "tip-velocity",
        chart(
            &format!("Fig. 8: ramp-tip deflection velocity ({name} model)"),
            "ξ̇3 [m/s]",
            family(&engines, tip_rate),
        ),
    )?;
    fig(
        9,
        "tip-velocity-ramp-length",
        chart(
            &format!("Fig. 9: tip deflection velocity for ramp lengths ({name} model)"),
            "ξ̇3 [m/s]",
            family(&length, tip_rate),
        ),
    )?;
    fig(
        10,
        "tip-deflection-ramp-length",
        chart(
            &format!("Fig. 10: tip deflection for ramp lengths ({name} model)"),
            "sag −ξ3 [mm]",
            family(&length, sag_mm),
        ),
    )?;
    fig(
        11,
        "ground-compression-a-ramp-length",
        chart(
            &format!("Fig. 11: ground compression under A for ramp lengths ({name} model)"),
            "Δ_A [mm]",
            family(&length, da_mm),
        ),
    )?;
    fig(
        12,
        "rocket-travel-mass",
        chart(
            &format!("Fig. 12: rocket travel for rocket masses ({name} model)"),
            "ξ2 [m]",
            family(&mass, xi2),
        ),
    )?;
    fig(
        13,
        "ground-compression-a-mass",
        chart(
            &format!("Fig. 13: ground compression under A for rocket masses ({name} model)"),
            "Δ_A [mm]",
            family(&mass, da_mm),
        ),
    )?;
    fig(
        14,
        "tip-deflection-mass",
        chart(
            &format!("Fig. 14: tip deflection for rocket masses ({name} model)"),
            "sag −ξ3 [mm]",
            family(&mass, sag_mm),
        ),
    )?;
    fig(
        15,
        "ground-compression-a-elevation",
        chart(
            &format!("Fig. 15: ground compression under A for elevation angles ({name} model)"),
            "Δ_A [mm]",
            family(&elevation, da_mm),
        ),
    )?;
    fig(
        16,
        "tip-deflection-elevation",
        chart(
            &format!("Fig. 16: tip deflection for elevation angles ({name} model)"),
            "sag −ξ3 [mm]",
            family(&elevation, sag_mm),
        ),
    )?;

    // The findings, each with its rule.
    let e = &engines.launches;
    let sooner = 1.0 - exit(&e[1]) / exit(&e[0]);
    let worst_error = engines
        .launches
        .iter()
        .zip(&rigid.launches)
        .flat_map(|(a, b)| travel_error(&a.series, &b.series, ramp))
        .map(|p| p.1.abs())
        .fold(0.0, f64::max);
    let m = &mass.launches;
    let longer = |i: usize| exit(&m[i]) / exit(&m[0]) - 1.0;
    let static_a = e[0].summary.static_state.ground_compression_a_m;
    let engine_change = (min_a(&e[1]) - min_a(&e[0])).abs() / static_a;
    let mass_a = (min_a(&m[2]) - min_a(&m[0])).abs() / static_a;
    let mass_tip = (max_tip(&m[2]) - max_tip(&m[0])).abs() / max_tip(&m[0]);
    let f = &friction.launches;
    let friction_exit = (exit(&f[3]) / exit(&f[0]) - 1.0).abs();
    let friction_a = (min_a(&f[3]) - min_a(&f[0])).abs() / static_a;
    let len_a: Vec<f64> = length.launches.iter().map(min_a).collect();
    let len_tip: Vec<f64> = length.launches.iter().map(max_tip).collect();
    let allowable = Case::reference().launcher.allowable_tip_deflection;
    let ten = &length.launches[4].summary;
    let elev_a: Vec<f64> = elevation.launches.iter().map(min_a).collect();
    let elev_tip: Vec<f64> = elevation.launches.iter().map(max_tip).collect();
    let elev_exit: Vec<f64> = elevation.launches.iter().map(exit).collect();
    let elev_spread = (elev_exit.iter().cloned().fold(f64::MIN, f64::max)
        - elev_exit.iter().cloned().fold(f64::MAX, f64::min))
        / exit(&e[0]);
    let stable_274 = e[0].summary.stable;
    let exit_tip = |l: &Launch| l.summary.tip_deflection_at_exit_m.unwrap_or(f64::NAN);
    let exit_rate = |l: &Launch| l.summary.tip_velocity_at_exit_m_s.unwrap_or(f64::NAN);
    let findings = vec![
        finding("Four engines leave the ramp about 15 % sooner than three (Fig. 4)",
            format!("{:.2} % sooner ({:.6} s vs {:.6} s)", 100.0 * sooner, exit(&e[1]), exit(&e[0])),
            "10 % to 20 %", (0.10..=0.20).contains(&sooner)),
        finding("The one-degree model differs from the four-degree one by under 0.5 % in rocket travel (Fig. 5)",
            format!("at most {:.4} % where ξ2 ≥ 1 % of l10", worst_error),
            "under 0.5 %", worst_error < 0.5),
        finding("A 450 kg rocket takes 27 % longer to leave the ramp than 274 kg (Fig. 12)",
            format!("{:.2} % longer", 100.0 * longer(1)), "27 % ± 2 points", (longer(1) - 0.27).abs() <= 0.02),
        finding("A 600 kg rocket takes 47 % longer (Fig. 12)",
            format!("{:.2} % longer", 100.0 * longer(2)), "47 % ± 2 points", (longer(2) - 0.47).abs() <= 0.02),
        finding("Both supports stay in contact for 274 kg: the launcher is stable (Fig. 6)",
            format!("min Δ_A = {:.4} mm, min Δ_D = {:.4} mm", min_a(&e[0]) * 1e3, e[0].summary.min_ground_compression_d_m * 1e3),
            "both minima ≥ 0", stable_274),
        finding("Three versus four engines barely change the ground deflection (Fig. 6)",
            format!("min Δ_A changes by {:.2} % of its static value", 100.0 * engine_change),
            "under 5 % of the static Δ_A", engine_change < 0.05),
        finding("Rocket mass barely changes the deformations (Figs. 13, 14)",
            format!("274 → 600 kg: min Δ_A changes by {:.2} % of its static value, max |ξ3| by {:.1} %", 100.0 * mass_a, 100.0 * mass_tip),
            "both under 10 %", mass_a < 0.10 && mass_tip < 0.10),
        finding("Friction barely changes the dynamic behaviour",
            format!("μ 0 → 0.2: exit time changes by {:.2} %, min Δ_A by {:.2} % of its static value", 100.0 * friction_exit, 100.0 * friction_a),
            "both under 5 %", friction_exit < 0.05 && friction_a < 0.05),
        finding("A longer ramp lowers the deflection under A (Fig. 11)",
            format!("min Δ_A for l10 = 3.5…10 m: {} mm", mm(&len_a)), "decreasing with l10", monotonic(&len_a, false)),
        finding("A longer ramp raises the tip deflection (Fig. 10)",
            format!("max |ξ3| for l10 = 3.5…10 m: {} mm", mm(&len_tip)), "increasing with l10", monotonic(&len_tip, true)),
        finding("At l10 = 10 m the tip deflection exceeds allowable values",
            format!("max |ξ3| = {:.3} mm against the assumed {:.1} mm", ten.max_abs_tip_deflection_m * 1e3, allowable * 1e3),
            "max |ξ3| > allowable_tip_deflection", !ten.ramp_within_allowable),
        finding("A lower elevation lowers the deflection under A (Fig. 15)",
            format!("min Δ_A for α = 15…75°: {} mm", mm(&elev_a)), "increasing with α", monotonic(&elev_a, true)),
        finding("A lower elevation raises the tip deflection (Fig. 16)",
            format!("max |ξ3| for α = 15…75°: {} mm", mm(&elev_tip)), "decreasing with α", monotonic(&elev_tip, false)),
        finding("The elevation barely changes the rocket's motion along the ramp",
            format!("exit times for α = 15…75° spread over {:.2} % of the 45° value", 100.0 * elev_spread),
            "spread under 5 %", elev_spread < 0.05),
        finding("At exit the tip deflection is smaller with three engines than with four (Fig. 7)",
            format!("|ξ3| at exit: {:.4} mm (3) vs {:.4} mm (4)", exit_tip(&e[0]).abs() * 1e3, exit_tip(&e[1]).abs() * 1e3),
            "|ξ3|(3) < |ξ3|(4)", exit_tip(&e[0]).abs() < exit_tip(&e[1]).abs()),
        finding("At exit the tip deflection velocity is larger with three engines than with four (Fig. 8)",
            format!("|ξ̇3| at exit: {:.5} m/s (3) vs {:.5} m/s (4)", exit_rate(&e[0]).abs(), exit_rate(&e[1]).abs()),
            "|ξ̇3|(3) > |ξ̇3|(4)", exit_rate(&e[0]).abs() > exit_rate(&e[1]).abs()),
        finding("The tip deflection changes sign after about 0.06 s (Fig. 7)",
            match e[0].summary.tip_deflection_sign_changes_s.first() {
                Some(t) => format!("ξ3 first changes sign at {t:.4} s"),
                None => format!("ξ3 keeps its sign (from {:.4} mm at rest to {:.4} mm at exit)", e[0].summary.static_state.xi3_m * 1e3, exit_tip(&e[0]) * 1e3),
            },
            "a sign change between 0.03 s and 0.12 s",
            e[0].summary.tip_deflection_sign_changes_s.first().is_some_and(|t| (0.03..=0.12).contains(t))),
    ];
    let mut tables = String::new();
    tables.push_str(&table("Three versus four engines", &engines));
    tables.push_str(&table("Rocket mass", &mass));
    tables.push_str(&table("Ramp length", &length));
    tables.push_str(&table("Elevation angle", &elevation));
    tables.push_str(&table("Friction", &friction));
    tables.push_str(&table(
        "One-degree-of-freedom model (rigid launcher)",
        &rigid,
    ));
    Ok(ModelReport {
        model,
        findings,
        tables,
    })
}

/// Run the studies for each model, draw the figures and write `DIR/report.md`.
pub fn write_report(dir: &Path, models: &[ModelKind]) -> Result<Vec<ModelReport>, Error> {
    let reports = models
        .iter()
        .map(|&m| model_report(dir, m))
        .collect::<Result<Vec<_>, _>>()?;
    let mut md =
        String::from("# Dynamic stability of the reference launcher: the paper's studies\n\n");
    md.push_str(
        "Generated by `launcher report`. The launcher is MODEL.md's reference launcher (assumed \
         values: the paper gives none); the thrust is the paper's fit. Each finding the paper \
         states is judged by the rule beside it; nothing is tuned to agree, and a disagreement \
         is reported as one.\n\n",
    );
    md.push_str("## The paper's findings\n\n| finding (paper) | rule |");
    for r in &reports {
        let _ = write!(md, " {} model | agrees? |", r.model.name());
    }
    md.push_str("\n|---|---|");
    for _ in &reports {
        md.push_str("---|---|");
    }
    md.push('\n');
    for (i, f) in reports[0].findings.iter().enumerate() {
        let cell = |s: &str| s.replace('|', "\\|");
        let _ = write!(md, "| {} | {} |", cell(&f.claim), cell(&f.rule));
        for r in &reports {
            let g = &r.findings[i];
            let _ = write!(
                md,
                " {} | {} |",
                cell(&g.measured),
                if g.agrees { "yes" } else { "**no**" }
            );
        }
        md.push('\n');
    }
    for r in &reports {
        let suffix = if r.model == ModelKind::Paper {
            String::new()
        } else {
            format!("-{}", r.model.name())
        };
        let _ = write!(md, "\n## Figures, {} model\n\n", r.model.name());
        for (n, what, caption) in FIGURES {
            let _ = writeln!(md, "![Fig. {n}: {caption}](fig{n:02}-{what}{suffix}.png)\n");
        }
        let _ = write!(
            md,
            "\n## Summary tables, {} model\n{}",
            r.model.name(),
            r.tables
        );
    }
    write_file(&dir.join("report.md"), &md)?;
    Ok(reports)
}

const FIGURES: [(u32, &str, &str); 13] = [
    (4, "rocket-travel", "rocket travel, 3 and 4 engines"),
    (
        5,
        "one-dof-error",
        "error of the one-degree model in rocket travel",
    ),
    (6, "ground-compression", "ground compression under A and D"),
    (7, "tip-deflection", "ramp-tip deflection"),
    (8, "tip-velocity", "ramp-tip deflection velocity"),
    (
        9,
        "tip-velocity-ramp-length",
        "tip velocity for ramp lengths",
    ),
    (
        10,
        "tip-deflection-ramp-length",
        "tip deflection for ramp lengths",
    ),
    (
        11,
        "ground-compression-a-ramp-length",
        "ground compression under A for ramp lengths",
    ),
    (12, "rocket-travel-mass", "rocket travel for rocket masses"),
    (
        13,
        "ground-compression-a-mass",
        "ground compression under A for rocket masses",
    ),
    (
        14,
        "tip-deflection-mass",
        "tip deflection for rocket masses",
    ),
    (
        15,
        "ground-compression-a-elevation",
        "ground compression under A for elevation angles",
    ),
    (
        16,
        "tip-deflection-elevation",
        "tip deflection for elevation angles",
    ),
];
