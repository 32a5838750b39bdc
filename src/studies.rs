//! Parameter studies: every combination of the varied keys, launched in parallel.

use std::path::Path;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, Launch, Settings};
use crate::output::{write_file, write_series};

/// One varied key and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// The launcher key.
    pub key: String,
    /// Its values, in order.
    pub values: Vec<f64>,
}

impl Vary {
    /// Parse `KEY=V1,V2,...` or `KEY=START:STOP:COUNT` (COUNT values, ends included).
    pub fn parse(text: &str) -> Result<Vary, Error> {
        let bad = |reason: String| Error::Usage(format!("--vary {text}: {reason}"));
        let (key, spec) = text
            .split_once('=')
            .ok_or_else(|| bad("expected KEY=V1,V2,... or KEY=START:STOP:COUNT".into()))?;
        let key = key.trim().to_string();
        crate::parameters::Launcher::default().get(&key)?;
        let number = |s: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("`{s}` is not a finite number")))
        };
        let values = if spec.contains(':') {
            let parts: Vec<&str> = spec.split(':').collect();
            if parts.len() != 3 {
                return Err(bad("a range is START:STOP:COUNT".into()));
            }
            let (start, stop) = (number(parts[0])?, number(parts[1])?);
            let count: usize = parts[2]
                .trim()
                .parse()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(|| bad(format!("`{}` is not a count of at least 1", parts[2])))?;
            if count == 1 {
                vec![start]
            } else {
                // Rounded to 12 significant digits: 0.3, not 0.30000000000000004.
                (0..count)
                    .map(|i| start + (stop - start) * i as f64 / (count - 1) as f64)
                    .map(|v| format!("{v:.11e}").parse().unwrap_or(v))
                    .collect()
            }
        } else {
            spec.split(',').map(number).collect::<Result<Vec<_>, _>>()?
        };
        if values.is_empty() {
            return Err(bad("no values".into()));
        }
        Ok(Vary { key, values })
    }
}

/// One case of a study: the values it sets and the launch (or why there is none).
pub struct Outcome {
    /// (key, value) per varied key.
    pub point: Vec<(String, f64)>,
    /// The launch or its error.
    pub result: Result<Launch, Error>,
}

/// Every combination of the varied values, the first key varying slowest.
pub fn combinations(varies: &[Vary]) -> Vec<Vec<(String, f64)>> {
    let mut out: Vec<Vec<(String, f64)>> = vec![vec![]];
    for v in varies {
        out = out
            .into_iter()
            .flat_map(|p| {
                v.values.iter().map(move |&x| {
                    let mut q = p.clone();
                    q.push((v.key.clone(), x));
                    q
                })
            })
            .collect();
    }
    out
}

/// Launch every combination in parallel; a progress bar is drawn on a terminal only.
pub fn run(base: &Case, varies: &[Vary], settings: &Settings, progress: bool) -> Vec<Outcome> {
    let points = combinations(varies);
    let bar = if progress {
        ProgressBar::with_draw_target(Some(points.len() as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} launches, {per_sec}, eta {eta}")
            .expect("a valid template"),
    );
    let outcomes = points
        .into_par_iter()
        .map(|point| {
            let result = point
                .iter()
                .try_fold(base.clone(), |case, (k, v)| case.with(k, *v))
                .and_then(|case| simulate(&case.launcher, &case.thrust, settings));
            bar.inc(1);
            Outcome { point, result }
        })
        .collect();
    bar.finish_and_clear();
    outcomes
}

/// The summary columns of a study's CSV.
const COLUMNS: [&str; 14] = [
    "release_time_s",
    "exit_time_s",
    "exit_speed_m_s",
    "tip_deflection_at_exit_m",
    "tip_velocity_at_exit_m_s",
    "min_ground_compression_a_m",
    "min_ground_compression_a_time_s",
    "min_ground_compression_d_m",
    "min_ground_compression_d_time_s",
    "max_abs_tip_deflection_m",
    "stable",
    "ramp_within_allowable",
    "tip_rising_at_exit",
    "lift_off_time_s",
];

/// Write one row of summary per case to `DIR/summary.csv`, and each series if asked.
pub fn write(dir: &Path, varies: &[Vary], outcomes: &[Outcome], series: bool) -> Result<(), Error> {
    let mut csv = String::new();
    let mut header: Vec<String> = varies.iter().map(|v| v.key.clone()).collect();
    header.extend(COLUMNS.iter().map(|c| c.to_string()));
    header.push("error".into());
    csv.push_str(&header.join(","));
    csv.push('\n');
    let num = |v: Option<f64>| v.map(|x| format!("{x:e}")).unwrap_or_default();
    for (i, o) in outcomes.iter().enumerate() {
        let mut row: Vec<String> = o.point.iter().map(|(_, v)| format!("{v}")).collect();
        match &o.result {
            Ok(l) => {
                let s = &l.summary;
                row.extend([
                    num(s.release_time_s),
                    num(s.exit_time_s),
                    num(s.exit_speed_m_s),
                    num(s.tip_deflection_at_exit_m),
                    num(s.tip_velocity_at_exit_m_s),
                    num(Some(s.min_ground_compression_a_m)),
                    num(Some(s.min_ground_compression_a_time_s)),
                    num(Some(s.min_ground_compression_d_m)),
                    num(Some(s.min_ground_compression_d_time_s)),
                    num(Some(s.max_abs_tip_deflection_m)),
                    s.stable.to_string(),
                    s.ramp_within_allowable.to_string(),
                    s.tip_rising_at_exit.to_string(),
                    num(s.lift_off.map(|l| l.time_s)),
                    String::new(),
                ]);
                if series {
                    write_series(
                        &dir.join(format!("case-{i:05}.csv")),
                        &l.series,
                        s.outside_model_after_s,
                    )?;
                }
            }
            Err(e) => {
                row.extend(std::iter::repeat_n(String::new(), COLUMNS.len()));
                row.push(format!("\"{}\"", e.to_string().replace('"', "'")));
            }
        }
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    write_file(&dir.join("summary.csv"), &csv)
}

/// Families of curves over the first varied key: ξ2, Δ_A, Δ_D, sag and ξ̇3 against time.
pub fn plot(dir: &Path, first: &Vary, outcomes: &[Outcome]) -> Result<(), Error> {
    use crate::plots::{save, Chart, Curve};
    type Pick = fn(&crate::launch::Sample) -> f64;
    let quantities: [(&str, &str, Pick); 5] = [
        ("rocket-travel", "ξ2 [m]", |p| p.q[2]),
        ("ground-compression-a", "Δ_A [mm]", |p| p.delta_a * 1e3),
        ("ground-compression-d", "Δ_D [mm]", |p| p.delta_d * 1e3),
        ("tip-deflection", "sag −ξ3 [mm]", |p| -p.q[3] * 1e3),
        ("tip-velocity", "ξ̇3 [m/s]", |p| p.dq[3]),
    ];
    for (name, label, pick) in quantities {
        let curves = outcomes
            .iter()
            .filter_map(|o| {
                let l = o.result.as_ref().ok()?;
                let what: Vec<String> = o.point.iter().map(|(k, v)| format!("{k} = {v}")).collect();
                Some(Curve {
                    label: what.join(", "),
                    points: l.series.iter().map(|p| (p.t, pick(p))).collect(),
                })
            })
            .take(12)
            .collect();
        let chart = Chart {
            title: format!("{label} over {}", first.key),
            x_label: "time t [s]".into(),
            y_label: label.into(),
            curves,
        };
        save(&dir.join(format!("sweep-{name}")), &chart)?;
    }
    Ok(())
}
