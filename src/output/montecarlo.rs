//! The files of a Monte Carlo run: `cases.csv`, one row per case appended as the run goes
//! (read back to resume and to summarise, so that a resumed run ends with the same summary as
//! an uninterrupted one), `summary.json`, the text summary, histograms and the convergence
//! plot.
//!
//! CSV rather than Parquet: the rows are appended a block at a time and a killed run leaves at
//! most one torn line at the end, which a resume cuts off; every tool reads it, and the
//! numbers are written in shortest round-trip form, so nothing is lost in the text.

use std::collections::BTreeMap;

use serde_json::{json, Value};

use super::files::OutputDir;
use super::plots::{save, save_histogram, Chart, Curve, Histogram, Mark};
use super::quantities::{cell, Quantity, VERDICTS};
use super::tables::{complete_rows, csv_line};
use crate::error::Error;
use crate::studies::criteria::{CRITERIA, EVENTS};
use crate::studies::distributions::Sampler;
use crate::studies::montecarlo::{
    DesignPoint, Drawn, Estimate, FailedRuns, Sampling, Tally, QUANTILES,
};

/// The columns of `cases.csv`.
pub struct Layout {
    /// The uncertain keys.
    pub keys: Vec<String>,
    /// How the cases are drawn (importance sampling weights them).
    pub sampling: Sampling,
    /// How the cases that cannot run count.
    pub failed_runs: FailedRuns,
    /// The summary's numbers of the model (`quantities::summary_quantities`).
    pub quantities: Vec<Quantity>,
}

fn margin_column(key: &str) -> String {
    format!("margin_{key}")
}

impl Layout {
    /// The header.
    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["case".to_string()];
        if self.sampling.weighted() {
            h.push("weight".into());
        }
        h.extend(self.keys.iter().cloned());
        h.extend(self.quantities.iter().map(|q| q.key.to_string()));
        h.extend(VERDICTS.iter().map(|v| v.key.to_string()));
        h.extend(CRITERIA.iter().map(|c| margin_column(c.key)));
        h.extend(EVENTS.iter().map(|e| e.key.to_string()));
        h.push("error".into());
        h
    }

    /// The outcomes whose quantiles are reported: the summary's numbers and the margins.
    pub fn outcomes(&self) -> Vec<String> {
        self.quantities
            .iter()
            .map(|q| q.key.to_string())
            .chain(CRITERIA.iter().map(|c| margin_column(c.key)))
            .collect()
    }

    /// The CSV line of a case.
    pub fn row(&self, d: &Drawn) -> String {
        let mut row = vec![d.index.to_string()];
        if self.sampling.weighted() {
            row.push(cell(Some(d.weight)));
        }
        row.extend(d.values.iter().map(|v| cell(Some(*v))));
        let blank = self.quantities.len() + VERDICTS.len() + CRITERIA.len() + EVENTS.len();
        match &d.result {
            Ok(l) => {
                let s = &l.summary;
                row.extend(self.quantities.iter().map(|q| cell(q.value(s))));
                row.extend(VERDICTS.iter().map(|v| match (v.read)(s) {
                    Some(b) => b.to_string(),
                    None => String::new(),
                }));
                row.extend(CRITERIA.iter().map(|c| cell((c.margin)(s))));
                row.extend(EVENTS.iter().map(|e| (e.happened)(s).to_string()));
                row.push(String::new());
            }
            Err(e) => {
                row.extend(std::iter::repeat_n(String::new(), blank));
                // One line per case, always: a resume counts lines.
                row.push(e.to_string().replace(['\n', '\r'], " "));
            }
        }
        csv_line(&row)
    }

    /// Check the text of an earlier run's `cases.csv` (see [`complete_rows`]).
    pub fn complete_rows(&self, text: &str, path: &str) -> Result<(u64, usize), Error> {
        complete_rows(text, &self.header(), path, "`dist`, `importance` and model")
    }

    /// Tally a complete `cases.csv`.
    pub fn tally(&self, text: &str, every: u64) -> Result<Tally, Error> {
        let bad = |e: csv::Error| Error::File {
            path: "cases.csv".into(),
            reason: e.to_string(),
        };
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let header: Vec<String> = reader
            .headers()
            .map_err(bad)?
            .iter()
            .map(String::from)
            .collect();
        let at = |k: &str| header.iter().position(|h| h == k);
        let weight = at("weight");
        let error = at("error").unwrap_or(header.len() - 1);
        let events: Vec<usize> = EVENTS.iter().filter_map(|e| at(e.key)).collect();
        let outcomes: Vec<usize> = self.outcomes().iter().filter_map(|k| at(k)).collect();
        let mut tally = Tally::new(self.sampling, outcomes.len(), every, self.failed_runs);
        for record in reader.records() {
            let r = record.map_err(bad)?;
            let w = weight
                .and_then(|i| r.get(i)?.parse::<f64>().ok())
                .unwrap_or(1.0);
            let values: Vec<Option<f64>> = outcomes
                .iter()
                .map(|&i| r.get(i).and_then(|v| v.parse().ok()))
                .collect();
            if let Some(e) = r.get(error).filter(|e| !e.is_empty()) {
                tally.add_failed(w, e);
            } else {
                let flags: Vec<bool> = events.iter().map(|&i| r.get(i) == Some("true")).collect();
                tally.add(w, Some(&flags), &values);
            }
        }
        Ok(tally)
    }
}

/// The quantiles of each outcome with values: {outcome: {p01, …}}.
pub fn quantiles(layout: &Layout, tally: &Tally) -> BTreeMap<String, BTreeMap<String, f64>> {
    let mut out = BTreeMap::new();
    for (key, values) in layout.outcomes().iter().zip(&tally.outcomes) {
        if values.is_empty() {
            continue;
        }
        let mut sorted = values.clone();
        sorted.sort_by(f64::total_cmp);
        let q = QUANTILES
            .iter()
            .map(|(name, p)| {
                (
                    name.to_string(),
                    crate::studies::montecarlo::quantile(&sorted, *p),
                )
            })
            .collect();
        out.insert(key.clone(), q);
    }
    out
}

/// The probabilities: {event: {estimate, ci95, failures}, or null where the sampling does not
/// estimate the event}.
pub fn probabilities(tally: &Tally) -> BTreeMap<String, Option<Estimate>> {
    EVENTS
        .iter()
        .zip(tally.estimates())
        .map(|(e, est)| (e.key.to_string(), est))
        .collect()
}

/// A probability for people: `2.1e-3 [1.8e-3, 2.5e-3] (42 of 20000)`.
pub fn estimate_text(e: &Estimate) -> String {
    format!(
        "{:.3e}  95 % [{:.3e}, {:.3e}]  ({} failing cases)",
        e.estimate, e.ci95[0], e.ci95[1], e.failures
    )
}

/// Histograms of the outcomes with values, with the 5 %, 50 % and 95 % quantiles marked
/// (unweighted runs only: a weighted sample's histogram is not the outcome's distribution).
pub fn histograms(dir: &OutputDir, layout: &Layout, tally: &Tally) -> Result<(), Error> {
    let q = quantiles(layout, tally);
    for (key, values) in layout.outcomes().iter().zip(&tally.outcomes) {
        let Some(qs) = q.get(key) else { continue };
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        let bins = 40usize;
        let width = if hi > lo {
            (hi - lo) / bins as f64
        } else {
            1.0
        };
        let mut counts = vec![0u64; bins];
        for v in values {
            let i = (((v - lo) / width) as usize).min(bins - 1);
            counts[i] += 1;
        }
        let chart = Histogram {
            title: format!("{key}: {} cases", values.len()),
            x_label: key.clone(),
            bins: counts
                .iter()
                .enumerate()
                .map(|(i, c)| (lo + width * i as f64, lo + width * (i + 1) as f64, *c))
                .collect(),
            marks: ["p05", "p50", "p95"]
                .iter()
                .map(|n| Mark {
                    at: qs[*n],
                    label: n.to_string(),
                })
                .collect(),
        };
        let stem = format!("histogram-{key}");
        for f in [format!("{stem}.svg"), format!("{stem}.png")] {
            dir.claim(&f)?;
        }
        save_histogram(&dir.path().join(stem), &chart)?;
    }
    Ok(())
}

/// The running estimate of each event's probability with its 95 % interval, against the
/// cases: one chart per event the sampling estimates (`convergence-EVENT`), each on its own
/// scale.
pub fn convergence(dir: &OutputDir, tally: &Tally) -> Result<(), Error> {
    for (i, e) in EVENTS.iter().enumerate() {
        let at = |f: &dyn Fn(&Estimate) -> f64| -> Vec<(f64, f64)> {
            tally
                .running
                .iter()
                .filter_map(|r| r.estimates[i].as_ref().map(|x| (r.cases as f64, f(x))))
                .filter(|p| p.1.is_finite())
                .collect()
        };
        if at(&|x| x.estimate).is_empty() {
            continue;
        }
        let curves = vec![
            Curve {
                label: "estimate".into(),
                points: at(&|x| x.estimate),
                shade: None,
            },
            Curve {
                label: "95 % upper bound".into(),
                points: at(&|x| x.ci95[1]),
                shade: None,
            },
            Curve {
                label: "95 % lower bound".into(),
                points: at(&|x| x.ci95[0]),
                shade: None,
            },
        ];
        let mut chart = Chart::new(
            &format!("P({}): running estimate", e.key),
            "cases",
            "probability",
            curves,
        );
        chart.include_zero = true;
        let stem = format!("convergence-{}", e.key);
        for f in [format!("{stem}.svg"), format!("{stem}.png")] {
            dir.claim(&f)?;
        }
        save(&dir.path().join(stem), &chart)?;
    }
    Ok(())
}

/// The summary of a run: {`n`, `seed`, `model`, `method`, `completed`, `errors`,
/// `distributions`, `correlations`, `probabilities`, `events`, and `quantiles` (plain
/// sampling) or `design_point` (importance sampling)}.
pub fn summary(
    n: u64,
    model: &str,
    sampler: &Sampler,
    design: Option<&DesignPoint>,
    layout: &Layout,
    tally: &Tally,
) -> Value {
    let mut summary = json!({
        "n": n,
        "seed": sampler.seed,
        "model": model,
        "method": if design.is_some() { "importance" } else { "plain" },
        "completed": tally.cases,
        "errors": tally.errors,
        "failed_runs": tally.failed_runs,
        "counted": tally.counted(),
        "error_reasons": tally.reasons,
        "distributions": sampler.keys.iter()
            .map(|k| (k.key.clone(), json!(k.distribution.text())))
            .collect::<serde_json::Map<_, _>>(),
        "correlations": sampler.correlations.iter()
            .map(|c| json!({ "keys": [c.first, c.second], "rho": c.rho }))
            .collect::<Vec<_>>(),
        "probabilities": probabilities(tally),
        "events": EVENTS.iter()
            .map(|e| (e.key.to_string(), json!(e.description)))
            .collect::<serde_json::Map<_, _>>(),
    });
    if let Some(d) = design {
        summary["design_point"] = json!(d);
    } else {
        summary["quantiles"] = json!(quantiles(layout, tally));
    }
    summary
}

/// The text summary of a Monte Carlo run.
pub fn summary_text(
    summary: &Value,
    layout: &Layout,
    tally: &Tally,
    design: Option<&DesignPoint>,
) -> String {
    let mut o = format!(
        "Monte Carlo: {} cases of the {} model, seed {}, {} sampling ({} launches could not run)\n",
        tally.cases,
        summary["model"].as_str().unwrap_or_default(),
        summary["seed"],
        summary["method"].as_str().unwrap_or_default(),
        tally.errors
    );
    if tally.errors > 0 {
        o.push_str(&format!(
            "  {} (`failed_runs` {}): the probabilities are over {} cases\n",
            match tally.failed_runs {
                FailedRuns::Exclude => "they are left out",
                FailedRuns::Fail => "they count as failing every event",
            },
            tally.failed_runs.name(),
            tally.counted()
        ));
        for (reason, count) in &tally.reasons {
            o.push_str(&format!("  {count} cases: {reason}\n"));
        }
    }
    for (key, d) in summary["distributions"].as_object().into_iter().flatten() {
        o.push_str(&format!("  {key} ~ {}\n", d.as_str().unwrap_or_default()));
    }
    if let Some(d) = design {
        o.push_str(&format!(
            "design point of `{}`: beta = {:.4} ({}), found in {} launches\n",
            d.criterion,
            d.beta,
            layout
                .keys
                .iter()
                .zip(&d.values)
                .map(|(k, v)| format!("{k} = {}", crate::case::values::number(*v)))
                .collect::<Vec<_>>()
                .join(", "),
            d.launches
        ));
    }
    o.push_str("\nprobabilities:\n");
    for (e, est) in EVENTS.iter().zip(tally.estimates()) {
        let text = est.as_ref().map_or_else(
            || "not estimated: importance sampling aims at one criterion's failure".into(),
            estimate_text,
        );
        o.push_str(&format!("  {:<22} {text}\n", e.key));
    }
    if design.is_none() {
        let q = quantiles(layout, tally);
        // The column as wide as the longest key, so that the numbers line up.
        let width = q.keys().map(String::len).max().unwrap_or(0).max(32);
        o.push_str(&format!(
            "\n{:<w$} {:>13} {:>13} {:>13} {:>13} {:>13}\n",
            "quantiles",
            "p01",
            "p05",
            "p50",
            "p95",
            "p99",
            w = width + 2
        ));
        for (key, qs) in &q {
            o.push_str(&format!("  {key:<width$}"));
            for name in ["p01", "p05", "p50", "p95", "p99"] {
                o.push_str(&format!(" {:>13.6e}", qs[name]));
            }
            o.push('\n');
        }
    }
    o
}
