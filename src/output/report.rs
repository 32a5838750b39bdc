//! The report: every study of the paper for each model, the counterparts of its figures 4–16,
//! summary tables, and each finding of the paper beside this tool's number and verdict.

use std::fmt::Write as _;

use super::files::OutputDir;
use super::plots::{save, Chart, Curve};
use crate::case::Case;
use crate::error::Error;
use crate::launch::Launch;
use crate::model::ModelInfo;
use crate::studies::beam::convergence;
use crate::studies::paper::{run, travel_error, Judgement, Studies, FINDINGS, STUDIES};

/// The damping of a "damped" report entry: about 5 % of critical on the chassis' heave on the
/// ground, and 2 % on the ramp's first bending mode (β_r = 2ζ/ω1 at 10 Hz).
pub const DAMPED: &[(&str, f64)] = &[
    ("ground_damping", 5e4),
    ("girder_damping", 5e4),
    ("ramp_damping", 6.4e-4),
];

/// One column of the report: a model, the case it is run on, and its label.
pub struct Entry {
    /// The model.
    pub model: &'static ModelInfo,
    /// The case (the user's, with the entry's own values).
    pub case: Case,
    /// How the report names it.
    pub label: String,
}

impl Entry {
    /// A report entry from `NAME` or `NAME+damped` (the dashpots of [`DAMPED`]).
    pub fn parse(text: &str, case: &Case) -> Result<Entry, Error> {
        let (name, damped) = match text.strip_suffix("+damped") {
            Some(n) => (n, true),
            None => (text, false),
        };
        let model = crate::model::registry::resolve(name, None)?;
        let mut case = case.clone();
        let mut label = model.name.to_string();
        if damped {
            for (k, v) in DAMPED {
                case = case.with(k, *v)?;
            }
            label.push_str(" with damping");
        }
        Ok(Entry { model, case, label })
    }

    fn suffix(&self) -> String {
        let base = suffix(self.model);
        if self.label.ends_with("with damping") {
            format!("{base}-damped")
        } else {
            base
        }
    }
}

/// A figure of the paper: number, file name, caption, the study and the series column drawn.
struct Figure {
    number: u32,
    name: &'static str,
    caption: &'static str,
    study: &'static str,
    columns: &'static [&'static str],
    y_label: &'static str,
    scale: f64,
    include_zero: bool,
}

/// The paper's figures 4, 6–16 (figure 5, the one-degree model's error, is drawn apart).
static FIGURES: &[Figure] = &[
    Figure {
        number: 4,
        name: "rocket-travel",
        caption: "rocket travel, 3 and 4 engines",
        study: "engines",
        columns: &["xi2_m"],
        y_label: "travel ξ2 [m]",
        scale: 1.0,
        include_zero: true,
    },
    Figure {
        number: 6,
        name: "ground-compression",
        caption: "ground compression under A and D",
        study: "engines",
        columns: &["ground_compression_a_m", "ground_compression_d_m"],
        y_label: "compression under A and D [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 7,
        name: "tip-deflection",
        caption: "sag of the ramp tip",
        study: "engines",
        columns: &["sag_m"],
        y_label: "sag of the tip, −ξ3 [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 8,
        name: "tip-velocity",
        caption: "velocity of the tip deflection",
        study: "engines",
        columns: &["tip_deflection_rate_m_s"],
        y_label: "dξ3/dt [m/s]",
        scale: 1.0,
        include_zero: true,
    },
    Figure {
        number: 9,
        name: "tip-velocity-ramp-length",
        caption: "tip velocity for ramp lengths",
        study: "ramp_length",
        columns: &["tip_deflection_rate_m_s"],
        y_label: "dξ3/dt [m/s]",
        scale: 1.0,
        include_zero: true,
    },
    Figure {
        number: 10,
        name: "tip-deflection-ramp-length",
        caption: "tip sag for ramp lengths",
        study: "ramp_length",
        columns: &["sag_m"],
        y_label: "sag of the tip, −ξ3 [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 11,
        name: "ground-compression-a-ramp-length",
        caption: "ground compression under A for ramp lengths",
        study: "ramp_length",
        columns: &["ground_compression_a_m"],
        y_label: "compression under A [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 12,
        name: "rocket-travel-mass",
        caption: "rocket travel for rocket masses",
        study: "rocket_mass",
        columns: &["xi2_m"],
        y_label: "travel ξ2 [m]",
        scale: 1.0,
        include_zero: true,
    },
    Figure {
        number: 13,
        name: "ground-compression-a-mass",
        caption: "ground compression under A for rocket masses",
        study: "rocket_mass",
        columns: &["ground_compression_a_m"],
        y_label: "compression under A [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 14,
        name: "tip-deflection-mass",
        caption: "tip sag for rocket masses",
        study: "rocket_mass",
        columns: &["sag_m"],
        y_label: "sag of the tip, −ξ3 [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 15,
        name: "ground-compression-a-elevation",
        caption: "ground compression under A for elevation angles",
        study: "elevation_deg",
        columns: &["ground_compression_a_m"],
        y_label: "compression under A [mm]",
        scale: 1e3,
        include_zero: true,
    },
    Figure {
        number: 16,
        name: "tip-deflection-elevation",
        caption: "tip sag for elevation angles",
        study: "elevation_deg",
        columns: &["sag_m"],
        y_label: "sag of the tip, −ξ3 [mm]",
        scale: 1e3,
        include_zero: true,
    },
];

fn suffix(model: &ModelInfo) -> String {
    if model.name == "paper" {
        String::new()
    } else {
        format!("-{}", model.name)
    }
}

fn figure_file(dir: &OutputDir, stem: &str, chart: &Chart) -> Result<(), Error> {
    for f in [format!("{stem}.svg"), format!("{stem}.png")] {
        dir.claim(&f)?;
    }
    save(&dir.path().join(stem), chart).map(|_| ())
}

/// Draw a model's figures into the folder.
fn figures(dir: &OutputDir, st: &Studies, entry: &Entry) -> Result<(), Error> {
    let name = entry.label.as_str();
    let sfx = entry.suffix();
    for f in FIGURES {
        let study = STUDIES.iter().find(|s| s.key == f.study).expect("a study");
        let mut curves = vec![];
        for (value, launch) in st.of(f.study) {
            for (k, column) in f.columns.iter().enumerate() {
                let Some(points) = launch.series.pairs(column) else {
                    continue;
                };
                let which = if f.columns.len() > 1 {
                    ["A, ", "D, "][k]
                } else {
                    ""
                };
                curves.push(Curve {
                    label: format!("{which}{}", (study.label)(value)),
                    points: points.iter().map(|(t, v)| (*t, v * f.scale)).collect(),
                    shade: None,
                });
            }
        }
        if curves.is_empty() {
            continue;
        }
        let mut chart = Chart::new(
            &format!("Fig. {}: {} ({name} model)", f.number, f.caption),
            "time t [s]",
            f.y_label,
            curves,
        );
        chart.include_zero = f.include_zero;
        figure_file(dir, &format!("fig{:02}-{}{sfx}", f.number, f.name), &chart)?;
    }
    // Figure 5: the one-degree model's error in rocket travel.
    let ramp = st.base.values.get("ramp_length").unwrap_or(6.3);
    let curves = st
        .rigid
        .iter()
        .map(|(e, rigid)| Curve {
            label: format!("{e} engines"),
            points: travel_error(st.at("engines", *e), rigid, ramp),
            shade: None,
        })
        .collect();
    let chart = Chart::new(
        &format!("Fig. 5: one-degree model's error in rocket travel against the {name} model"),
        "time t [s]",
        "(ξ2 one-degree − ξ2)/ξ2 [%]",
        curves,
    );
    figure_file(dir, &format!("fig05-one-dof-error{sfx}"), &chart)
}

/// A verdict in a table: yes, **no**, or – where the model cannot judge it.
fn yes(v: Option<bool>) -> &'static str {
    match v {
        Some(true) => "yes",
        Some(false) => "**no**",
        None => "–",
    }
}

/// The design loads of a study's launches (docs/model.md, "Loads").
fn loads_table(title: &str, label: fn(f64) -> String, launches: &[(f64, &Launch)]) -> String {
    let mut o = format!(
        "\n#### {title}: design loads\n\n| case | F_A min–max [kN] | F_D min–max [kN] | max \\|girder\\| [kN] | max cylinder [kN] | max \\|M\\| [kN m] | at λ [m] | max σ [MPa] | stress within allowable |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    let kilo = |v: Option<f64>| v.map_or("–".into(), |x| format!("{:.2}", x * 1e-3));
    for (value, l) in launches {
        let s = &l.summary;
        let get = |k: &str| s.extremes.loads.get(k);
        let _ = writeln!(
            o,
            "| {} | {}–{} | {}–{} | {} | {} | {} | {} | {} | {} |",
            label(*value),
            kilo(get("min_support_force_a_n")),
            kilo(get("max_support_force_a_n")),
            kilo(get("min_support_force_d_n")),
            kilo(get("max_support_force_d_n")),
            kilo(get("max_girder_force_n").map(f64::abs)),
            kilo(get("max_cylinder_force_n")),
            kilo(get("max_abs_ramp_bending_moment_n_m")),
            get("max_abs_ramp_bending_moment_at_m").map_or("–".into(), |x| format!("{x:.2}")),
            get("max_ramp_bending_stress_pa").map_or("–".into(), |x| format!("{:.2}", x * 1e-6)),
            yes(s.ramp_stress_within_allowable),
        );
    }
    o
}

fn table(title: &str, label: fn(f64) -> String, launches: &[(f64, &Launch)]) -> String {
    let mut o = format!(
        "\n#### {title}\n\n| case | exit time [s] | exit speed [m/s] | min Δ_A [mm] | min Δ_D [mm] | max abs ξ3 [mm] | ξ3 at exit [mm] | dξ3/dt at exit [m/s] | stable | ramp within allowable |\n|---|---|---|---|---|---|---|---|---|---|\n"
    );
    let mm = |v: Option<f64>| v.map_or("–".into(), |x| format!("{:.4}", x * 1e3));
    for (value, l) in launches {
        let s = &l.summary;
        let e = &s.extremes;
        let _ = writeln!(
            o,
            "| {} | {:.6} | {:.3} | {} | {} | {} | {} | {} | {} | {} |",
            label(*value),
            s.exit_time_s.unwrap_or(f64::NAN),
            s.exit_speed_m_s.unwrap_or(f64::NAN),
            mm(e.min_ground_compression_a_m),
            mm(e.min_ground_compression_d_m),
            mm(e.max_abs_tip_deflection_m),
            mm(s.tip_deflection_at_exit_m),
            s.tip_velocity_at_exit_m_s
                .map_or("–".into(), |x| format!("{x:.5}")),
            yes(s.stable),
            yes(s.ramp_within_allowable),
        );
    }
    o
}

/// The convergence of the ramp's shape functions to the exact beam: a table and a figure.
fn convergence_section(dir: &OutputDir, case: &Case) -> Result<String, Error> {
    let c = convergence(case)?;
    let [own, tip, span] = c.exact_tips;
    let (f1, f2) = (c.exact_frequencies[0], c.exact_frequencies[1]);
    let mut md = String::from("\n## The ramp against the exact beam\n\n");
    let _ = writeln!(
        md,
        "The complete model's ramp of N shape functions, horizontal on rigid supports, against the exact Euler–Bernoulli beam pinned at the pivot and the cylinder and free at the tip (l10 = {} m, l9 = {} m, EI = {:.4e} N m², ρA = {} kg/m). Exact: own-weight tip deflection {:.4} mm, under the rocket at the tip {:.4} mm, at l9/2 {:+.4} mm; first two frequencies {f1:.4} Hz and {f2:.4} Hz. The last two columns are the reference launch with that model.\n",
        c.beam.length, c.beam.support, c.beam.ei, c.beam.mass_per_length, own * 1e3, tip * 1e3, span * 1e3
    );
    md.push_str("| N | own-weight tip error | tip-load error | span-load error | f1 [Hz] | f1 error | f2 [Hz] | f2 error | exit tip deflection [mm] | exit tip velocity [m/s] |\n|---|---|---|---|---|---|---|---|---|---|\n");
    let e = |a: f64, b: f64| a / b - 1.0;
    let mut sag = vec![];
    let mut first = vec![];
    let mut second = vec![];
    for (r, exit_tip, exit_rate) in &c.rows {
        let g1 = r.frequencies[0];
        let g2 = r.frequencies.get(1).copied();
        let _ = writeln!(
            md,
            "| {} | {:+.2e} | {:+.2e} | {:+.2e} | {g1:.4} | {:+.2e} | {} | {} | {:.4} | {:.5} |",
            r.modes,
            e(r.own_weight_tip, own),
            e(r.tip_load_tip, tip),
            e(r.span_load_tip, span),
            e(g1, f1),
            g2.map_or("–".into(), |g| format!("{g:.3}")),
            g2.map_or("–".into(), |g| format!("{:+.2e}", e(g, f2))),
            exit_tip * 1e3,
            exit_rate
        );
        let log = |x: f64| x.abs().max(1e-16).log10();
        sag.push((r.modes as f64, log(e(r.own_weight_tip, own))));
        first.push((r.modes as f64, log(e(g1, f1))));
        if let Some(g) = g2 {
            second.push((r.modes as f64, log(e(g, f2))));
        }
    }
    let curves = vec![
        Curve {
            label: "own-weight tip sag".into(),
            points: sag,
            shade: None,
        },
        Curve {
            label: "first frequency".into(),
            points: first,
            shade: None,
        },
        Curve {
            label: "second frequency".into(),
            points: second,
            shade: None,
        },
    ];
    let chart = Chart::new(
        "The ramp of N shape functions against the exact beam",
        "shape functions N",
        "log10 |relative error|",
        curves,
    );
    figure_file(dir, "convergence", &chart)?;
    md.push_str("\n![Convergence of the ramp's shape functions](convergence.png)\n");
    Ok(md)
}

/// Run the studies for each entry, draw the figures and write `report.md`; each entry's
/// findings.
pub fn write_report(
    dir: &OutputDir,
    case: &Case,
    entries: &[Entry],
) -> Result<Vec<(String, Vec<Judgement>)>, Error> {
    let studies = entries
        .iter()
        .map(|e| run(&e.case, e.model))
        .collect::<Result<Vec<_>, _>>()?;
    let mut md = String::from("# Dynamic stability of the launcher: the paper's studies\n\n");
    let set: Vec<String> = case
        .values
        .keys()
        .map(|k| format!("{k} = {}", case.values.get(k).unwrap_or(f64::NAN)))
        .collect();
    let values = if set.is_empty() {
        "with no value changed".to_string()
    } else {
        format!("with these values set for this report: {}", set.join(", "))
    };
    let thrust = match &case.thrust_table {
        Some(t) => format!("the thrust table given ({})", t.describe()),
        None => "the paper's fit".to_string(),
    };
    let _ = write!(
        md,
        "Generated by `launcher report`. The launcher is the reference launcher of docs/model.md \
         (assumed values: the paper gives none), {values}; the thrust is {thrust}. Each finding \
         the paper states is judged by the rule beside it; nothing is tuned to agree, and a \
         disagreement is reported as one. A model \"with damping\" has ground_damping = 5e4 \
         N s/m, girder_damping = 5e4 N s/m and ramp_damping = 6.4e-4 s (on the reference \
         launcher about 5 % of critical in heave and 2 % on the ramp's first bending mode; \
         `launcher modes` gives the damping ratios of the launcher reported here). A finding \
         that does not apply to this launcher says so.\n\n"
    );
    md.push_str("## The paper's findings\n\n| finding (paper) | rule |");
    for e in entries {
        let _ = write!(md, " {} | agrees? |", e.label);
    }
    md.push_str("\n|---|---|");
    for _ in entries {
        md.push_str("---|---|");
    }
    md.push('\n');
    let judged: Vec<Vec<Judgement>> = studies
        .iter()
        .map(|st| FINDINGS.iter().map(|f| f.judge_on(st)).collect())
        .collect();
    let cell = |s: &str| s.replace('|', "\\|");
    for (i, f) in FINDINGS.iter().enumerate() {
        let _ = write!(md, "| {} | {} |", cell(f.claim), cell(f.rule));
        for j in &judged {
            let agrees = match j[i].agrees {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "not judged",
            };
            let _ = write!(md, " {} | {agrees} |", cell(&j[i].measured));
        }
        md.push('\n');
    }
    md.push_str(&convergence_section(dir, case)?);
    for (st, entry) in studies.iter().zip(entries) {
        figures(dir, st, entry)?;
        let sfx = entry.suffix();
        let _ = write!(md, "\n## Figures, {}\n\n", entry.label);
        let mut numbered: Vec<(u32, &str, &str)> = FIGURES
            .iter()
            .map(|f| (f.number, f.name, f.caption))
            .collect();
        numbered.push((
            5,
            "one-dof-error",
            "error of the one-degree model in rocket travel",
        ));
        numbered.sort();
        for (n, name, caption) in numbered {
            if dir
                .path()
                .join(format!("fig{n:02}-{name}{sfx}.png"))
                .exists()
            {
                let _ = writeln!(md, "![Fig. {n}: {caption}](fig{n:02}-{name}{sfx}.png)\n");
            }
        }
        let _ = write!(md, "\n## Summary tables, {}\n", entry.label);
        for study in STUDIES {
            md.push_str(&table(study.key, study.label, &st.of(study.key)));
            md.push_str(&loads_table(study.key, study.label, &st.of(study.key)));
        }
        let rigid: Vec<(f64, &Launch)> = st.rigid.iter().map(|(e, l)| (*e, l)).collect();
        md.push_str(&table(
            "One-degree-of-freedom model (rigid launcher), engines",
            |v| format!("{v} engines"),
            &rigid,
        ));
    }
    dir.write("report.md", md.as_bytes())?;
    Ok(entries
        .iter()
        .map(|e| e.label.clone())
        .zip(judged)
        .collect())
}
