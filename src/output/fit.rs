//! A fit's results for people, for scripts and as figures.

use serde_json::{json, Map, Value};

use super::files::OutputDir;
use super::plots::{save, Chart, Curve};
use crate::error::Error;
use crate::studies::fit::Fit;
use crate::studies::record::Record;

/// The fit as one JSON object: `estimates`, `std_errors`, `ci95` (per key; null where the
/// record cannot determine a key), `correlation` (in the order of `keys`),
/// `condition_number`, `unidentifiable`, `residual_rms` (per channel), `iterations`,
/// `launches`, and beside them what each channel's residuals say.
pub fn json(fit: &Fit) -> String {
    let by_key = |f: &dyn Fn(&crate::studies::fit::Estimate) -> Value| -> Map<String, Value> {
        fit.estimates
            .iter()
            .map(|e| (e.key.clone(), f(e)))
            .collect()
    };
    let value = json!({
        "model": fit.model,
        "samples": fit.samples,
        "keys": fit.estimates.iter().map(|e| &e.key).collect::<Vec<_>>(),
        "start": by_key(&|e| json!(e.start)),
        "estimates": by_key(&|e| json!(e.value)),
        "std_errors": by_key(&|e| json!(e.std_error)),
        "ci95": by_key(&|e| json!(e.ci95)),
        "fitted_as": by_key(&|e| json!(e.fitted_as)),
        "correlation": fit.correlation,
        "condition_number": fit.condition_number,
        "unidentifiable": fit.unidentifiable.iter().map(|c| json!({
            "direction": c.direction.iter().map(|(k, v)| (k.clone(), json!(v))).collect::<Map<_, _>>(),
            "std_error": c.std_error,
        })).collect::<Vec<_>>(),
        "residual_rms": fit.channels.iter().map(|c| (c.channel.clone(), json!(c.residual_rms))).collect::<Map<_, _>>(),
        "channels": fit.channels,
        "within_noise": fit.within_noise,
        "iterations": fit.iterations,
        "launches": fit.launches,
        "converged": fit.converged,
        "stopped": fit.stopped,
    });
    super::json::pretty(&value)
}

/// The fit in words and tables.
pub fn text(fit: &Fit, data: &str) -> String {
    let channels = fit.channels.len();
    let mut o = format!(
        "Fit of the {} model to {data}: {} key{} from {channels} channel{} x {} samples; {} launch{} ({} iteration{}), {} ({}).\n\n",
        fit.model,
        fit.estimates.len(),
        if fit.estimates.len() == 1 { "" } else { "s" },
        if channels == 1 { "" } else { "s" },
        fit.samples,
        fit.launches,
        if fit.launches == 1 { "" } else { "es" },
        fit.iterations,
        if fit.iterations == 1 { "" } else { "s" },
        if fit.converged { "converged" } else { "NOT converged" },
        fit.stopped
    );
    let width = fit
        .estimates
        .iter()
        .map(|e| e.key.len())
        .max()
        .unwrap_or(3)
        .max(3);
    o.push_str(&format!(
        "  {:<width$}  {:>12}  {:>12}  {:>22}  {:>27}\n",
        "key", "start", "estimate", "std error", "95 % interval"
    ));
    for e in &fit.estimates {
        let (sd, ci) = match (e.std_error, e.ci95) {
            (Some(sd), Some([lo, hi])) => (
                format!("{sd:.3e} ({:.2} %)", 100.0 * sd / e.value.abs()),
                format!("[{lo:.5e}, {hi:.5e}]"),
            ),
            _ => ("not identifiable".into(), "-".into()),
        };
        o.push_str(&format!(
            "  {:<width$}  {:>12.5e}  {:>12.5e}  {sd:>22}  {ci:>27}\n",
            e.key, e.start, e.value
        ));
    }
    for e in &fit.estimates {
        if let Some(end) = &e.at_bound {
            o.push_str(&format!(
                "  {} ended at {end}: the record pushes it further, so its estimate is that end, not a best fit; start it nearer (`set` {}=VALUE) or fix it\n",
                e.key, e.key
            ));
        }
    }
    if fit.estimates.len() > 1 {
        o.push_str("\nCorrelation of the estimates:\n");
        for (e, row) in fit.estimates.iter().zip(&fit.correlation) {
            o.push_str(&format!("  {:<width$}", e.key));
            for r in row {
                match r {
                    Some(r) => o.push_str(&format!("  {r:>+6.3}")),
                    None => o.push_str(&format!("  {:>6}", "-")),
                }
            }
            o.push('\n');
        }
    }
    o.push_str(&format!(
        "\nCondition number of the Fisher information (in the fitted variables, ln p or p/start): {:.4e}\n",
        fit.condition_number
    ));
    if fit.unidentifiable.is_empty() {
        o.push_str("The record determines every combination of the keys.\n");
    } else {
        o.push_str(
            "The record cannot tell these combinations apart (directions in ln p or p/start):\n",
        );
        for c in &fit.unidentifiable {
            let terms: Vec<String> = c
                .direction
                .iter()
                .map(|(k, v)| format!("{v:+.4} {k}"))
                .collect();
            let sd = if c.std_error.is_finite() {
                format!("standard error {:.3e}", c.std_error)
            } else {
                "no information at all".into()
            };
            o.push_str(&format!("  {}  ({sd})\n", terms.join(" ")));
        }
        o.push_str("  Fix some of these keys, or add a record that moves them differently.\n");
    }
    let width = fit
        .channels
        .iter()
        .map(|c| c.channel.len())
        .max()
        .unwrap_or(7)
        .max(7);
    o.push_str(&format!(
        "\nResiduals by channel (the record's noise from its second differences; white residuals have a lag-one autocorrelation below 4/sqrt(n)):\n  {:<width$}  {:>11}  {:>11}  {:>15}  verdict\n",
        "channel", "RMS", "noise", "autocorrelation"
    ));
    for c in &fit.channels {
        o.push_str(&format!(
            "  {:<width$}  {:>11.4e}  {:>11.4e}  {:>6.3} ({:.3})  {}\n",
            c.channel,
            c.residual_rms,
            c.noise_estimate,
            c.residual_autocorrelation,
            c.autocorrelation_limit,
            if c.within_noise {
                "within the noise"
            } else {
                "MISFIT: structure the model does not reproduce"
            }
        ));
    }
    for c in fit.channels.iter().filter(|c| !c.resolved) {
        o.push_str(&format!(
            "\nWARNING: the record's steps do not resolve {}: its second differences are {:.0} % of its spread (aliased high modes, or noise above a fifth of the signal). Its residuals look white whatever the keys, so the fit may have stopped in one of many local minima: sample faster, filter, or fit a displacement or a strain instead.\n",
            c.channel,
            100.0 * c.noise_estimate / c.spread.max(f64::MIN_POSITIVE)
        ));
    }
    if !fit.within_noise {
        o.push_str("\nThe model misses part of the record: the estimates are the best this model can do, and the intervals above, which assume white residuals, are too narrow.\n");
    }
    o
}

/// The figures: each channel's record against the fit, and every channel's residuals in
/// units of its noise. Returns the files written.
pub fn figures(dir: &OutputDir, fit: &Fit, record: &Record) -> Result<Vec<String>, Error> {
    let mut written = vec![];
    let mut residuals = vec![];
    for (c, (name, data)) in record.channels.iter().enumerate() {
        let fitted = &fit.fitted[c];
        let pairs = |v: &[f64]| record.t.iter().copied().zip(v.iter().copied()).collect();
        let chart = Chart::new(
            &format!(
                "{name}: the record and the {} model fitted to it",
                fit.model
            ),
            "t [s]",
            name,
            vec![
                Curve {
                    label: "record".into(),
                    points: pairs(data),
                    shade: None,
                },
                Curve {
                    label: "fit".into(),
                    points: pairs(fitted),
                    shade: None,
                },
            ],
        );
        let stem = format!("fit-{name}");
        for f in [format!("{stem}.svg"), format!("{stem}.png")] {
            dir.claim(&f)?;
        }
        written.extend(save(&dir.path().join(stem), &chart)?);
        let w = fit.channels[c].weight;
        residuals.push(Curve {
            label: name.clone(),
            points: record
                .t
                .iter()
                .zip(data.iter().zip(fitted))
                .map(|(t, (d, f))| (*t, w * (d - f)))
                .collect(),
            shade: None,
        });
    }
    let chart = Chart::new(
        "Residuals, record minus fit, in units of each channel's noise",
        "t [s]",
        "residual / noise [-]",
        residuals,
    );
    for f in ["residuals.svg", "residuals.png"] {
        dir.claim(f)?;
    }
    written.extend(save(&dir.path().join("residuals"), &chart)?);
    Ok(written)
}
