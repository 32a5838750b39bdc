//! The stability criteria as margins, and the failure events whose probabilities a Monte Carlo
//! run estimates: one table each, looked up by name.
//!
//! A margin is a continuous number that is ≥ 0 exactly when its verdict passes, so that a root
//! finder can locate where a verdict flips and an importance sampler can aim at it. The
//! margins read the whole launch, the stretch after a lift-off (outside the model) included:
//! past the flip they must go on falling, not stop at zero.

use crate::launch::{Extremes, Summary};

/// A stability criterion and its margin.
pub struct Criterion {
    /// Its name (the verdict's key in the summary).
    pub key: &'static str,
    /// What the margin is.
    pub margin_label: &'static str,
    /// The margin's unit.
    pub unit: &'static str,
    /// The margin of a launch (against the allowables it was judged by), if the model has
    /// the quantities.
    pub margin: fn(&Summary) -> Option<f64>,
}

/// Both parts of a launch: inside the model and, after a lift-off, outside it.
fn parts(s: &Summary) -> impl Iterator<Item = &Extremes> {
    std::iter::once(&s.extremes).chain(s.outside_model.as_ref())
}

fn smallest(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    values.flatten().reduce(f64::min)
}

/// The criteria, by the name of their verdict.
pub static CRITERIA: &[Criterion] = &[
    Criterion {
        key: "stable",
        margin_label: "smallest ground compression under A or D, min Δ",
        unit: "m",
        margin: |s| {
            smallest(
                parts(s).flat_map(|e| [e.min_ground_compression_a_m, e.min_ground_compression_d_m]),
            )
        },
    },
    Criterion {
        key: "ramp_within_allowable",
        margin_label: "allowable tip deflection − max |η(l10)|",
        unit: "m",
        margin: |s| {
            let largest = parts(s)
                .filter_map(|e| e.max_abs_tip_deflection_m)
                .reduce(f64::max)?;
            Some(s.allowables.allowable_tip_deflection_m - largest)
        },
    },
    Criterion {
        key: "tip_rising_at_exit",
        margin_label: "tip velocity at exit, dη(l10)/dt",
        unit: "m/s",
        margin: |s| s.tip_velocity_at_exit_m_s,
    },
    Criterion {
        key: "ramp_stress_within_allowable",
        margin_label: "allowable ramp stress − max |M| / W along the ramp",
        unit: "Pa",
        margin: |s| {
            let largest = parts(s)
                .filter_map(|e| e.loads.get("max_ramp_bending_stress_pa"))
                .reduce(f64::max)?;
            Some(s.allowables.ramp_allowable_stress_pa - largest)
        },
    },
];

/// A criterion by name.
pub fn criterion(key: &str) -> Option<&'static Criterion> {
    CRITERIA.iter().find(|c| c.key == key)
}

/// The names of the criteria, for messages.
pub fn criterion_names() -> Vec<&'static str> {
    CRITERIA.iter().map(|c| c.key).collect()
}

/// A failure event of a launch.
pub struct Event {
    /// Its key in `summary.json`.
    pub key: &'static str,
    /// What it means.
    pub description: &'static str,
    /// Whether a launch shows it.
    pub happened: fn(&Summary) -> bool,
    /// The criterion whose failure it is, if it is one criterion's (importance sampling
    /// around that criterion's design point estimates this event alone).
    pub criterion: Option<&'static str>,
}

/// The events whose probabilities are estimated.
pub static EVENTS: &[Event] = &[
    Event {
        key: "lift_off",
        description: "a support leaves the ground (the launcher's stability fails)",
        happened: |s| s.lift_off.is_some() || s.stable == Some(false),
        criterion: Some("stable"),
    },
    Event {
        key: "tip_exceeds_allowable",
        description: "the ramp's tip deflects beyond the allowable (the ramp's stability fails)",
        happened: |s| s.ramp_within_allowable == Some(false),
        criterion: Some("ramp_within_allowable"),
    },
    Event {
        key: "stress_exceeds_allowable",
        description: "the ramp's largest bending stress exceeds the allowable stress",
        happened: |s| s.ramp_stress_within_allowable == Some(false),
        criterion: Some("ramp_stress_within_allowable"),
    },
    Event {
        key: "tip_falling_at_exit",
        description:
            "the ramp's tip is not rising as the rocket leaves (the range criterion fails)",
        happened: |s| s.tip_rising_at_exit == Some(false),
        criterion: Some("tip_rising_at_exit"),
    },
    Event {
        key: "unstable",
        description: "either stability criterion fails: lift-off or tip beyond the allowable",
        happened: |s| s.stable == Some(false) || s.ramp_within_allowable == Some(false),
        criterion: None,
    },
    Event {
        key: "any_verdict_fails",
        description: "any verdict fails, the range criterion (tip rising at exit) included",
        happened: |s| s.any_verdict_fails(),
        criterion: None,
    },
];
