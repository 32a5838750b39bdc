//! Sensitivities as tools and people read them: JSON with rows = outcomes and columns =
//! keys, CSV tables, a ranking in words, and a tornado chart of elasticities per outcome.

use serde::Serialize;

use super::files::OutputDir;
use super::plots::{save_bars, Bars};
use super::tables::csv_line;
use crate::error::Error;
use crate::launch::sensitivity::{outcomes, Outcome, Sensitivities};

/// The JSON form: every outcome against every key.
#[derive(Serialize)]
struct Table<'a> {
    model: &'a str,
    /// The keys, in column order.
    parameters: &'a [String],
    /// Their values.
    values: &'a [f64],
    /// The outcomes, in row order.
    outcomes: Vec<&'a str>,
    /// Their values.
    outcome_values: Vec<f64>,
    /// Where each is read, and how it is differentiated.
    read_at: Vec<&'a str>,
    /// d(outcome)/d(key): rows = outcomes, columns = parameters.
    derivatives: Vec<&'a [f64]>,
    /// (p/y)·dy/dp, null where p or y is zero.
    elasticities: Vec<&'a [Option<f64>]>,
    /// Right-hand-side evaluations of the launch, and Jacobian evaluations of the replay.
    launch_evaluations: usize,
    jacobian_evaluations: usize,
}

/// The sensitivities as one JSON object.
pub fn json(s: &Sensitivities) -> String {
    let table = Table {
        model: &s.model,
        parameters: &s.parameters,
        values: &s.values,
        outcomes: s.outcomes.iter().map(|o| o.key.as_str()).collect(),
        outcome_values: s.outcomes.iter().map(|o| o.value).collect(),
        read_at: s.outcomes.iter().map(|o| o.at.as_str()).collect(),
        derivatives: s
            .outcomes
            .iter()
            .map(|o| o.derivatives.as_slice())
            .collect(),
        elasticities: s
            .outcomes
            .iter()
            .map(|o| o.elasticities.as_slice())
            .collect(),
        launch_evaluations: s.launch_evaluations,
        jacobian_evaluations: s.jacobian_evaluations,
    };
    crate::output::json::pretty(&table)
}

/// One CSV table, a row per outcome: the outcome, its value, then one column per key
/// (the derivatives, or the elasticities with empty cells where they are undefined).
pub fn csv(s: &Sensitivities, elasticities: bool) -> String {
    let mut header = vec!["outcome".to_string(), "value".to_string()];
    header.extend(s.parameters.iter().cloned());
    let mut out = csv_line(&header);
    for o in &s.outcomes {
        let mut row = vec![o.key.clone(), format!("{:e}", o.value)];
        if elasticities {
            row.extend(
                o.elasticities
                    .iter()
                    .map(|e| e.map(|e| format!("{e:e}")).unwrap_or_default()),
            );
        } else {
            row.extend(o.derivatives.iter().map(|d| format!("{d:e}")));
        }
        out.push_str(&csv_line(&row));
    }
    out
}

/// What an outcome is, from the table of outcomes.
fn described(key: &str) -> &'static str {
    outcomes()
        .find(|(k, _)| *k == key)
        .map_or("", |(_, what)| what)
}

/// The keys that move an outcome most, by |elasticity|: (key, elasticity, derivative).
pub fn ranking<'a>(s: &'a Sensitivities, o: &Outcome, most: usize) -> Vec<(&'a str, f64, f64)> {
    let mut ranked: Vec<(&str, f64, f64)> = s
        .parameters
        .iter()
        .zip(o.elasticities.iter().zip(&o.derivatives))
        .filter_map(|(k, (e, d))| e.map(|e| (k.as_str(), e, *d)))
        .filter(|(_, e, _)| *e != 0.0)
        .collect();
    ranked.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    ranked.truncate(most);
    ranked
}

/// The summary in words: each outcome, where it is read, and the keys that move it most.
pub fn text(s: &Sensitivities, most: usize) -> String {
    let mut o = format!(
        "Sensitivities of a launch ({} model): {} outcomes against {} keys, in one launch \
         ({} evaluations) and its replay ({} Jacobian evaluations).\n\
         Elasticity e = (p/y)·dy/dp: 1 % more of the key moves the outcome by e %.\n\n",
        s.model,
        s.outcomes.len(),
        s.parameters.len(),
        s.launch_evaluations,
        s.jacobian_evaluations
    );
    for outcome in &s.outcomes {
        o.push_str(&format!(
            "{} = {:.6e}  ({}; {})\n",
            outcome.key,
            outcome.value,
            described(&outcome.key),
            outcome.at
        ));
        let ranked = ranking(s, outcome, most);
        if ranked.is_empty() {
            o.push_str("  moved by no key at first order\n");
        }
        for (key, e, d) in ranked {
            o.push_str(&format!("  {key:28} e = {e:+.4}   dy/dp = {d:+.4e}\n"));
        }
    }
    o
}

/// The most bars a tornado chart draws.
const MAX_BARS: usize = 15;

/// One tornado chart per outcome (`tornado-OUTCOME.svg`, `.png`); returns the files.
pub fn tornado_charts(dir: &OutputDir, s: &Sensitivities) -> Result<Vec<String>, Error> {
    let mut written = vec![];
    for outcome in &s.outcomes {
        let ranked = ranking(s, outcome, MAX_BARS);
        if ranked.is_empty() {
            continue;
        }
        let chart = Bars {
            title: format!(
                "{} = {:.4e}: the {} keys that move it most",
                outcome.key,
                outcome.value,
                ranked.len()
            ),
            x_label: "elasticity (p/y)·dy/dp".into(),
            bars: ranked.iter().map(|(k, e, _)| (k.to_string(), *e)).collect(),
        };
        let stem = format!("tornado-{}", outcome.key);
        for f in [format!("{stem}.svg"), format!("{stem}.png")] {
            dir.claim(&f)?;
        }
        written.extend(save_bars(&dir.path().join(stem), &chart)?);
    }
    Ok(written)
}
