//! The paper's studies (one key varied at a time on the reference launcher, as in its figures
//! 4–16) and its findings as data: each finding with the rule that judges it, read by the
//! report and by the tests. Nothing here is tuned to agree: a disagreement is reported as one.

use rayon::prelude::*;

use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, Launch, Settings};
use crate::model::{registry, ModelInfo};

/// A one-key study of the paper.
pub struct Study {
    /// The key varied.
    pub key: &'static str,
    /// Its values.
    pub values: &'static [f64],
    /// The legend of a value.
    pub label: fn(f64) -> String,
}

/// The paper's studies, by key.
pub static STUDIES: &[Study] = &[
    Study {
        key: "engines",
        values: &[3.0, 4.0],
        label: |v| format!("{v} engines"),
    },
    Study {
        key: "rocket_mass",
        values: &[274.0, 450.0, 600.0],
        label: |v| format!("m5 = {v} kg"),
    },
    Study {
        key: "ramp_length",
        values: &[3.5, 5.0, 6.3, 8.0, 10.0],
        label: |v| format!("l10 = {v} m"),
    },
    Study {
        key: "elevation_deg",
        values: &[15.0, 30.0, 45.0, 60.0, 75.0],
        label: |v| format!("α = {v}°"),
    },
    Study {
        key: "friction",
        values: &[0.0, 0.05, 0.1, 0.2],
        label: |v| format!("μ = {v}"),
    },
];

/// The launches of every study for one model, and of the one-degree model.
pub struct Studies {
    /// The model.
    pub model: &'static ModelInfo,
    /// (key, value, launch) of every study.
    pub runs: Vec<(&'static str, f64, Launch)>,
    /// The one-degree model's launches for the engine study.
    pub rigid: Vec<(f64, Launch)>,
    /// The base case.
    pub base: Case,
}

impl Studies {
    /// The launch of a study at a value.
    pub fn at(&self, key: &str, value: f64) -> &Launch {
        self.runs
            .iter()
            .find(|(k, v, _)| *k == key && *v == value)
            .map(|(_, _, l)| l)
            .unwrap_or_else(|| panic!("no study of {key} at {value}"))
    }

    /// The launches of a study, in the order of its values.
    pub fn of(&self, key: &str) -> Vec<(f64, &Launch)> {
        self.runs
            .iter()
            .filter(|(k, _, _)| *k == key)
            .map(|(_, v, l)| (*v, l))
            .collect()
    }
}

/// Settings of the studies: the default tolerances, a series at 0.1 ms.
pub fn settings() -> Settings {
    Settings {
        output_step: Some(1e-4),
        ..Settings::default()
    }
}

/// Run every study for a model from a base case.
pub fn run(base: &Case, model: &'static ModelInfo) -> Result<Studies, Error> {
    let jobs: Vec<(&'static str, f64)> = STUDIES
        .iter()
        .flat_map(|s| s.values.iter().map(move |&v| (s.key, v)))
        .collect();
    let settings = settings();
    let runs = jobs
        .par_iter()
        .map(|&(key, value)| {
            let case = base.with(key, value)?;
            Ok((key, value, simulate(&case, model, &settings)?))
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let one_dof = registry::info("one_dof")?;
    let rigid = [3.0, 4.0]
        .par_iter()
        .map(|&e| Ok((e, simulate(&base.with("engines", e)?, one_dof, &settings)?)))
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(Studies {
        model,
        runs,
        rigid,
        base: base.clone(),
    })
}

/// 100·(ξ2 of the one-degree model − ξ2 of the model)/ξ2 of the model at common instants,
/// where ξ2 ≥ 1 % of l10 (near the release both are near zero).
pub fn travel_error(model: &Launch, rigid: &Launch, ramp_length: f64) -> Vec<(f64, f64)> {
    let (Some(a), Some(b)) = (model.series.pairs("xi2_m"), rigid.series.pairs("xi2_m")) else {
        return vec![];
    };
    a.iter()
        .zip(&b)
        .filter(|(p, q)| p.0 == q.0 && p.1 >= 0.01 * ramp_length && q.1 <= ramp_length)
        .map(|(p, q)| (p.0, 100.0 * (q.1 - p.1) / p.1))
        .collect()
}

/// This tool's number for a finding, in words, and whether it meets the finding's rule
/// (None: the model cannot judge it).
pub struct Judgement {
    /// The number, in words.
    pub measured: String,
    /// Whether it agrees.
    pub agrees: Option<bool>,
}

/// One finding of the paper.
pub struct Finding {
    /// A short key, for tests.
    pub key: &'static str,
    /// The study whose launches it compares (empty: the base launch alone).
    pub compares: &'static str,
    /// What the paper says.
    pub claim: &'static str,
    /// The rule applied.
    pub rule: &'static str,
    /// How to judge it from the studies.
    pub judge: fn(&Studies) -> Judgement,
}

impl Finding {
    /// The finding judged on the studies, or why it does not apply to their launcher: the
    /// engine count changes nothing when a thrust table gives the thrust.
    pub fn judge_on(&self, st: &Studies) -> Judgement {
        if self.compares == "engines" && st.base.thrust_table.is_some() {
            return Judgement {
                measured: "does not apply: a thrust table gives the thrust of all engines together"
                    .into(),
                agrees: None,
            };
        }
        (self.judge)(st)
    }
}

fn exit(l: &Launch) -> f64 {
    l.summary.exit_time_s.unwrap_or(f64::NAN)
}
fn min_a(l: &Launch) -> Option<f64> {
    l.summary.extremes.min_ground_compression_a_m
}
fn max_tip(l: &Launch) -> Option<f64> {
    l.summary.extremes.max_abs_tip_deflection_m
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
fn all(values: Vec<Option<f64>>) -> Option<Vec<f64>> {
    values.into_iter().collect()
}
fn judged(measured: String, agrees: bool) -> Judgement {
    Judgement {
        measured,
        agrees: Some(agrees),
    }
}
fn not_judged(what: &str) -> Judgement {
    Judgement {
        measured: format!("the model has no {what}"),
        agrees: None,
    }
}
fn static_a(st: &Studies) -> Option<f64> {
    st.at("engines", 3.0)
        .summary
        .static_state
        .get("ground_compression_a_m")
        .copied()
}

/// The paper's findings with their rules.
pub static FINDINGS: &[Finding] = &[
    Finding {
        key: "four_engines_sooner",
        compares: "engines",
        claim: "Four engines leave the ramp about 15 % sooner than three (Fig. 4)",
        rule: "10 % to 20 %",
        judge: |st| {
            let (three, four) = (exit(st.at("engines", 3.0)), exit(st.at("engines", 4.0)));
            let sooner = 1.0 - four / three;
            judged(
                format!("{:.2} % sooner ({four:.6} s vs {three:.6} s)", 100.0 * sooner),
                (0.10..=0.20).contains(&sooner),
            )
        },
    },
    Finding {
        key: "one_dof_travel",
        compares: "",
        claim: "The one-degree model differs from the four-degree one by under 0.5 % in rocket travel (Fig. 5)",
        rule: "under 0.5 %",
        judge: |st| {
            let ramp = st
                .base
                .values
                .get("ramp_length")
                .unwrap_or(6.3);
            let worst = st
                .rigid
                .iter()
                .flat_map(|(e, r)| travel_error(st.at("engines", *e), r, ramp))
                .map(|p| p.1.abs())
                .fold(0.0, f64::max);
            judged(
                format!("at most {worst:.4} % where ξ2 ≥ 1 % of l10"),
                worst < 0.5,
            )
        },
    },
    Finding {
        key: "mass_450_longer",
        compares: "rocket_mass",
        claim: "A 450 kg rocket takes 27 % longer to leave the ramp than 274 kg (Fig. 12)",
        rule: "27 % ± 2 points",
        judge: |st| {
            let longer = exit(st.at("rocket_mass", 450.0)) / exit(st.at("rocket_mass", 274.0)) - 1.0;
            judged(
                format!("{:.2} % longer", 100.0 * longer),
                (longer - 0.27).abs() <= 0.02,
            )
        },
    },
    Finding {
        key: "mass_600_longer",
        compares: "rocket_mass",
        claim: "A 600 kg rocket takes 47 % longer (Fig. 12)",
        rule: "47 % ± 2 points",
        judge: |st| {
            let longer = exit(st.at("rocket_mass", 600.0)) / exit(st.at("rocket_mass", 274.0)) - 1.0;
            judged(
                format!("{:.2} % longer", 100.0 * longer),
                (longer - 0.47).abs() <= 0.02,
            )
        },
    },
    Finding {
        key: "reference_stable",
        compares: "",
        claim: "Both supports stay in contact for 274 kg: the launcher is stable (Fig. 6)",
        rule: "both minima ≥ 0",
        judge: |st| {
            let s = &st.at("engines", 3.0).summary;
            match (s.extremes.min_ground_compression_a_m, s.extremes.min_ground_compression_d_m) {
                (Some(a), Some(d)) => judged(
                    format!("min Δ_A = {:.4} mm, min Δ_D = {:.4} mm", a * 1e3, d * 1e3),
                    s.stable == Some(true),
                ),
                _ => not_judged("supports"),
            }
        },
    },
    Finding {
        key: "engines_ground",
        compares: "engines",
        claim: "Three versus four engines barely change the ground deflection (Fig. 6)",
        rule: "under 5 % of the static Δ_A",
        judge: |st| match (min_a(st.at("engines", 3.0)), min_a(st.at("engines", 4.0)), static_a(st)) {
            (Some(a3), Some(a4), Some(s)) => {
                let change = (a4 - a3).abs() / s;
                judged(
                    format!("min Δ_A changes by {:.2} % of its static value", 100.0 * change),
                    change < 0.05,
                )
            }
            _ => not_judged("supports"),
        },
    },
    Finding {
        key: "mass_deformations",
        compares: "rocket_mass",
        claim: "Rocket mass barely changes the deformations (Figs. 13, 14)",
        rule: "both under 10 %",
        judge: |st| {
            let (l274, l600) = (st.at("rocket_mass", 274.0), st.at("rocket_mass", 600.0));
            match (min_a(l274), min_a(l600), max_tip(l274), max_tip(l600), static_a(st)) {
                (Some(a0), Some(a1), Some(t0), Some(t1), Some(s)) => {
                    let (da, dt) = ((a1 - a0).abs() / s, (t1 - t0).abs() / t0);
                    judged(
                        format!(
                            "274 → 600 kg: min Δ_A changes by {:.2} % of its static value, max |ξ3| by {:.1} %",
                            100.0 * da,
                            100.0 * dt
                        ),
                        da < 0.10 && dt < 0.10,
                    )
                }
                _ => not_judged("supports or ramp deflection"),
            }
        },
    },
    Finding {
        key: "friction_small",
        compares: "friction",
        claim: "Friction barely changes the dynamic behaviour",
        rule: "both under 5 %",
        judge: |st| {
            let (f0, f2) = (st.at("friction", 0.0), st.at("friction", 0.2));
            let de = (exit(f2) / exit(f0) - 1.0).abs();
            match (min_a(f0), min_a(f2), static_a(st)) {
                (Some(a0), Some(a2), Some(s)) => {
                    let da = (a2 - a0).abs() / s;
                    judged(
                        format!(
                            "μ 0 → 0.2: exit time changes by {:.2} %, min Δ_A by {:.2} % of its static value",
                            100.0 * de,
                            100.0 * da
                        ),
                        de < 0.05 && da < 0.05,
                    )
                }
                _ => not_judged("supports"),
            }
        },
    },
    Finding {
        key: "length_lowers_a",
        compares: "ramp_length",
        claim: "A longer ramp lowers the deflection under A (Fig. 11)",
        rule: "decreasing with l10",
        judge: |st| match all(st.of("ramp_length").iter().map(|(_, l)| min_a(l)).collect()) {
            Some(v) => judged(format!("min Δ_A for l10 = 3.5…10 m: {} mm", mm(&v)), monotonic(&v, false)),
            None => not_judged("supports"),
        },
    },
    Finding {
        key: "length_raises_tip",
        compares: "ramp_length",
        claim: "A longer ramp raises the tip deflection (Fig. 10)",
        rule: "increasing with l10",
        judge: |st| match all(st.of("ramp_length").iter().map(|(_, l)| max_tip(l)).collect()) {
            Some(v) => judged(format!("max |ξ3| for l10 = 3.5…10 m: {} mm", mm(&v)), monotonic(&v, true)),
            None => not_judged("ramp deflection"),
        },
    },
    Finding {
        key: "ten_metres_exceeds",
        compares: "ramp_length",
        claim: "At l10 = 10 m the tip deflection exceeds allowable values",
        rule: "max |ξ3| > allowable_tip_deflection",
        judge: |st| {
            let s = &st.at("ramp_length", 10.0).summary;
            let allowable = st.base.values.get("allowable_tip_deflection").unwrap_or(0.006);
            match (s.extremes.max_abs_tip_deflection_m, s.ramp_within_allowable) {
                (Some(m), Some(within)) => judged(
                    format!("max |ξ3| = {:.3} mm against the assumed {:.1} mm", m * 1e3, allowable * 1e3),
                    !within,
                ),
                _ => not_judged("ramp deflection"),
            }
        },
    },
    Finding {
        key: "elevation_lowers_a",
        compares: "elevation_deg",
        claim: "A lower elevation lowers the deflection under A (Fig. 15)",
        rule: "increasing with α",
        judge: |st| match all(st.of("elevation_deg").iter().map(|(_, l)| min_a(l)).collect()) {
            Some(v) => judged(format!("min Δ_A for α = 15…75°: {} mm", mm(&v)), monotonic(&v, true)),
            None => not_judged("supports"),
        },
    },
    Finding {
        key: "elevation_raises_tip",
        compares: "elevation_deg",
        claim: "A lower elevation raises the tip deflection (Fig. 16)",
        rule: "decreasing with α",
        judge: |st| match all(st.of("elevation_deg").iter().map(|(_, l)| max_tip(l)).collect()) {
            Some(v) => judged(format!("max |ξ3| for α = 15…75°: {} mm", mm(&v)), monotonic(&v, false)),
            None => not_judged("ramp deflection"),
        },
    },
    Finding {
        key: "elevation_motion",
        compares: "elevation_deg",
        claim: "The elevation barely changes the rocket's motion along the ramp",
        rule: "spread under 5 %",
        judge: |st| {
            let exits: Vec<f64> = st.of("elevation_deg").iter().map(|(_, l)| exit(l)).collect();
            let spread = (exits.iter().cloned().fold(f64::MIN, f64::max)
                - exits.iter().cloned().fold(f64::MAX, f64::min))
                / exit(st.at("engines", 3.0));
            judged(
                format!("exit times for α = 15…75° spread over {:.2} % of the 45° value", 100.0 * spread),
                spread < 0.05,
            )
        },
    },
    Finding {
        key: "exit_deflection_engines",
        compares: "engines",
        claim: "At exit the tip deflection is smaller with three engines than with four (Fig. 7)",
        rule: "|ξ3|(3) < |ξ3|(4)",
        judge: |st| {
            let tip = |e: f64| st.at("engines", e).summary.tip_deflection_at_exit_m;
            match (tip(3.0), tip(4.0)) {
                (Some(a), Some(b)) => judged(
                    format!("|ξ3| at exit: {:.4} mm (3) vs {:.4} mm (4)", a.abs() * 1e3, b.abs() * 1e3),
                    a.abs() < b.abs(),
                ),
                _ => not_judged("ramp deflection"),
            }
        },
    },
    Finding {
        key: "exit_velocity_engines",
        compares: "engines",
        claim: "At exit the tip deflection velocity is larger with three engines than with four (Fig. 8)",
        rule: "|dξ3/dt|(3) > |dξ3/dt|(4)",
        judge: |st| {
            let rate = |e: f64| st.at("engines", e).summary.tip_velocity_at_exit_m_s;
            match (rate(3.0), rate(4.0)) {
                (Some(a), Some(b)) => judged(
                    format!("|dξ3/dt| at exit: {:.5} m/s (3) vs {:.5} m/s (4)", a.abs(), b.abs()),
                    a.abs() > b.abs(),
                ),
                _ => not_judged("ramp deflection"),
            }
        },
    },
    Finding {
        key: "tip_sign_change",
        compares: "",
        claim: "The tip deflection changes sign after about 0.06 s (Fig. 7)",
        rule: "a sign change between 0.03 s and 0.12 s",
        judge: |st| {
            let s = &st.at("engines", 3.0).summary;
            let Some(exit_tip) = s.tip_deflection_at_exit_m else {
                return not_judged("ramp deflection");
            };
            match s.tip_deflection_sign_changes_s.first() {
                Some(t) => judged(format!("ξ3 first changes sign at {t:.4} s"), (0.03..=0.12).contains(t)),
                None => judged(
                    format!(
                        "ξ3 keeps its sign (from {:.4} mm at rest to {:.4} mm at exit)",
                        s.static_state.get("tip_deflection_m").copied().unwrap_or(f64::NAN) * 1e3,
                        exit_tip * 1e3
                    ),
                    false,
                ),
            }
        },
    },
];
