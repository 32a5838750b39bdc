//! A linearisation as tools and people read it: the modes in words, the state-space
//! matrices as CSV with named rows and columns, and the frequencies along the travel as a
//! table and a figure.

use super::files::OutputDir;
use super::plots::{save, Chart, Curve};
use super::tables::csv_line;
use crate::error::Error;
use crate::model::ModelInfo;
use crate::studies::modes::{Linearisation, StateSpace};

/// The modes as JSON ({`coordinates`, `frequencies_hz`, `modes`, `dominant`, `damped_modes`,
/// `static_state`, `at_travel_m`}), with the travel scan if one was made.
pub fn modes_json(lin: &Linearisation, scan: Option<&[(f64, Vec<f64>)]>) -> String {
    let mut json = serde_json::to_value(&lin.modes).expect("modes serialise");
    if let Some(scan) = scan {
        json["travel_scan"] = serde_json::json!(scan
            .iter()
            .map(|(x, f)| serde_json::json!({ "xi2_m": x, "frequencies_hz": f }))
            .collect::<Vec<_>>());
    }
    crate::output::json::pretty(&json)
}

/// The modes in words: a line per undamped mode with its frequency and dominant coordinate,
/// then, with damping, the damped system's modes.
pub fn modes_text(lin: &Linearisation, model: &ModelInfo) -> String {
    let m = &lin.modes;
    let mut o = match m.at_travel_m {
        Some(x) => format!(
            "Natural modes of the {} model, rocket held at xi2 = {x} m:\n",
            m.model
        ),
        None => format!("Natural modes of the {} model:\n", m.model),
    };
    o.push_str(" mode   frequency [Hz]   dominant coordinate\n");
    let describe = |key: &str| {
        model
            .coordinate(key)
            .map_or("", |c| model.coordinates[c].description)
    };
    for (i, f) in m.frequencies_hz.iter().enumerate() {
        let key = &m.dominant[i];
        o.push_str(&format!(
            " {:>4}   {:>14.6}   {key} ({})\n",
            i + 1,
            f,
            describe(key)
        ));
    }
    if m.damped_modes.is_empty() {
        o.push_str("(no damping: these are the modes of the launcher)\n");
        return o;
    }
    o.push_str("\nWith damping (the damped system's own modes):\n");
    o.push_str(
        "              damped [Hz]   natural [Hz]   damping ratio   decay rates [1/s]   dominant\n",
    );
    for d in &m.damped_modes {
        let number =
            |x: Option<f64>, digits: usize| x.map_or("-".into(), |x| format!("{x:.digits$}"));
        let rates: Vec<String> = d
            .decay_rates_per_s
            .iter()
            .map(|r| format!("{r:.4e}"))
            .collect();
        o.push_str(&format!(
            "  {:<11} {:>12.6}   {:>12}   {:>13}   {:>17}   {}\n",
            d.kind,
            d.damped_frequency_hz,
            number(d.natural_frequency_hz, 6),
            number(d.damping_ratio, 4),
            rates.join(", "),
            d.dominant
        ));
    }
    o
}

/// A matrix as CSV: a header naming the columns, each row led by its name.
fn matrix_csv(rows: &[String], columns: &[String], values: &[Vec<f64>]) -> String {
    let mut header = vec![String::new()];
    header.extend(columns.iter().cloned());
    let mut out = csv_line(&header);
    for (name, row) in rows.iter().zip(values) {
        let mut line = vec![name.clone()];
        line.extend(row.iter().map(|v| format!("{v:e}")));
        out.push_str(&csv_line(&line));
    }
    out
}

/// Write `A.csv`, `B.csv`, `C.csv` and `D.csv`; returns the files.
pub fn write_state_space(dir: &OutputDir, s: &StateSpace) -> Result<Vec<String>, Error> {
    let derivative: Vec<String> = s.states.iter().map(|x| format!("d/dt {x}")).collect();
    for (name, rows, columns, values) in [
        ("A.csv", &derivative, &s.states, &s.a),
        ("B.csv", &derivative, &s.inputs, &s.b),
        ("C.csv", &s.outputs, &s.states, &s.c),
        ("D.csv", &s.outputs, &s.inputs, &s.d),
    ] {
        dir.write(name, matrix_csv(rows, columns, values).as_bytes())?;
    }
    Ok(["A.csv", "B.csv", "C.csv", "D.csv"]
        .map(String::from)
        .to_vec())
}

/// The frequencies along the travel as CSV: travel, then one column per mode.
pub fn scan_csv(scan: &[(f64, Vec<f64>)]) -> String {
    let modes = scan.first().map_or(0, |s| s.1.len());
    let mut header = vec!["xi2_m".to_string()];
    header.extend((1..=modes).map(|i| format!("f{i}_hz")));
    let mut out = csv_line(&header);
    for (x, f) in scan {
        let mut row = vec![format!("{x:e}")];
        row.extend(f.iter().map(|v| format!("{v:e}")));
        out.push_str(&csv_line(&row));
    }
    out
}

/// The frequencies along the travel, one curve per mode, each relative to its value with the
/// rocket at the pivot so that modes from 6 Hz to 450 Hz share one axis; the legend gives that
/// value (`travel-scan.svg`, `.png`; the CSV has the frequencies themselves).
pub fn scan_figure(dir: &OutputDir, model: &str, scan: &[(f64, Vec<f64>)]) -> Result<(), Error> {
    let modes = scan.first().map_or(0, |s| s.1.len());
    let curves = (0..modes)
        .map(|j| {
            let at_pivot = scan[0].1[j];
            Curve {
                label: format!("mode {} ({at_pivot:.2} Hz at 0)", j + 1),
                points: scan.iter().map(|(x, f)| (*x, f[j] / at_pivot)).collect(),
                shade: None,
            }
        })
        .collect();
    let chart = Chart::new(
        &format!("{model}: natural frequencies with the rocket held along the ramp"),
        "rocket travel xi2 [m]",
        "frequency / frequency with the rocket at the pivot [-]",
        curves,
    );
    for f in ["travel-scan.svg", "travel-scan.png"] {
        dir.claim(f)?;
    }
    save(&dir.path().join("travel-scan"), &chart)?;
    Ok(())
}
