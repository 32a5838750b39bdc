//! A Monte Carlo run in its folder, resumable, for the command line and Python alike.
//!
//! `run.json` holds everything that decides the rows (the description) and the design point
//! of importance sampling; a resume goes on only with the same description, appending to
//! `cases.csv` after its last whole row (a kill loses at most the block being launched). The
//! summary is always computed from `cases.csv` as written, so a resumed run ends with the same
//! files as an uninterrupted one.

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use super::files::{read_text, OutputDir};
use super::montecarlo::{convergence, histograms, summary, summary_text, Layout};
use super::quantities::summary_quantities;
use super::resumable::{self, Opened, Table};
use crate::error::Error;
use crate::studies::criteria::{Criterion, EVENTS};
use crate::studies::montecarlo::{
    design_point, DesignPoint, Estimate, FailedRuns, MonteCarlo, Sampling, Tally, MAX_CASES,
};

/// The most cases launched between two appends to `cases.csv` (each block also lasts about
/// half a second at most: what a kill can lose).
const BLOCK: u64 = 1 << 16;

/// Where and how a run is kept.
pub struct Folder<'a> {
    /// The folder.
    pub out: &'a Path,
    /// Go on with the run in it (a new one when there is none).
    pub resume: bool,
    /// Replace an earlier run's results.
    pub overwrite: bool,
    /// What else decides the rows beyond the run itself (the launcher file, the thrust
    /// table), compared on a resume.
    pub described_by: Value,
    /// Writes what describes the case (`launcher.toml`) into a new run's folder.
    pub write_case: &'a (dyn Fn(&OutputDir) -> Result<(), Error> + Sync),
}

/// What the run is doing, for a progress display.
pub enum Progress<'a> {
    /// The folder is open; `cases.csv` will hold the rows.
    Opened { how: Opened, cases: &'a Path },
    /// Searching the design point of importance sampling.
    DesignPoint(&'static Criterion),
    /// `done` of the cases are in `cases.csv`; the estimate of the event the sampling is for.
    Cases {
        done: u64,
        estimate: Option<(&'static str, Estimate)>,
    },
}

/// A finished run.
pub struct Finished {
    /// `summary.json`'s content.
    pub summary: Value,
    /// `summary.txt`'s content.
    pub text: String,
    /// The folder.
    pub dir: PathBuf,
    /// The cases launched by this call, and those kept from an earlier run.
    pub launched: u64,
    pub earlier: u64,
}

/// Launch cases `0..n` of `run` into `folder`, around the design point of `importance` when
/// given; `progress` hears how it goes. Errs, after writing the files, when no case ran.
pub fn run_in_folder(
    run: &MonteCarlo<'_>,
    n: u64,
    importance: Option<&'static Criterion>,
    failed_runs: FailedRuns,
    folder: &Folder<'_>,
    progress: &mut dyn FnMut(Progress<'_>),
) -> Result<Finished, Error> {
    if n == 0 || n > MAX_CASES {
        return Err(Error::usage(
            "n",
            format!("`n` must lie in [1, {MAX_CASES}] (got {n})"),
        ));
    }
    let description = description(run, importance, &folder.described_by);
    let (dir, how) = resumable::open(
        folder.out,
        "run.json",
        "cases.csv",
        folder.resume,
        folder.overwrite,
    )?;
    let cases = dir.path().join("cases.csv");
    progress(Progress::Opened { how, cases: &cases });
    let design = match how {
        Opened::Resumed => stored_design(&dir, &description)?,
        Opened::Afresh | Opened::NothingToResume => {
            (folder.write_case)(&dir)?;
            let design = match importance {
                Some(c) => {
                    progress(Progress::DesignPoint(c));
                    Some(design_point(run, c)?)
                }
                None => None,
            };
            let stored = json!({ "description": description, "design_point": design });
            dir.write("run.json", super::json::pretty(&stored).as_bytes())?;
            design
        }
    };
    let layout = Layout {
        keys: run.sampler.keys.iter().map(|k| k.key.clone()).collect(),
        sampling: Sampling::of(design.as_ref())?,
        failed_runs,
        quantities: summary_quantities(run.model),
    };
    let run = MonteCarlo {
        shift: design.as_ref().map(|d| d.scores.as_slice()),
        ..*run
    };

    let (mut table, mut live) = if how == Opened::Resumed && cases.exists() {
        let (table, kept) = Table::reopen(&dir, "cases.csv", |t, p| layout.complete_rows(t, p))?;
        if table.rows > n {
            return Err(Error::usage(
                "n",
                format!(
                    "`n` {n} is fewer than the {} cases already in {}",
                    table.rows,
                    cases.display()
                ),
            ));
        }
        let live = layout.tally(&kept, u64::MAX)?;
        (table, live)
    } else {
        let table = Table::create(&dir, "cases.csv", &layout.header())?;
        (table, Tally::new(layout.sampling, 0, u64::MAX, failed_runs))
    };
    let earlier = table.rows;
    // The event the sampling estimates: under importance sampling the criterion's own.
    let shown = match layout.sampling {
        Sampling::Importance { event, .. } => event,
        Sampling::Plain => EVENTS.len() - 1,
    };
    progress(Progress::Cases {
        done: earlier,
        estimate: None,
    });
    run.run(earlier..n, BLOCK, |block| {
        let mut rows = String::new();
        for d in &block {
            rows.push_str(&layout.row(d));
            let events: Option<Vec<bool>> = d
                .result
                .as_ref()
                .ok()
                .map(|l| EVENTS.iter().map(|e| (e.happened)(&l.summary)).collect());
            live.add(d.weight, events.as_deref(), &[]);
        }
        table.append(&rows, block.len() as u64)?;
        progress(Progress::Cases {
            done: table.rows,
            estimate: live
                .estimates()
                .into_iter()
                .nth(shown)
                .flatten()
                .map(|e| (EVENTS[shown].key, e)),
        });
        Ok(())
    })?;

    // The summary, from cases.csv as written.
    table.finish()?;
    let text = read_text(&cases)?;
    let tally = layout.tally(&text, (n / 200).max(1))?;
    let summary = summary(
        n,
        run.model.name,
        run.sampler,
        design.as_ref(),
        &layout,
        &tally,
    );
    let summary_txt = summary_text(&summary, &layout, &tally, design.as_ref());
    dir.write("summary.json", super::json::pretty(&summary).as_bytes())?;
    dir.write("summary.txt", summary_txt.as_bytes())?;
    if design.is_none() {
        histograms(&dir, &layout, &tally)?;
    }
    convergence(&dir, &tally)?;
    if tally.counted() == 0 {
        // The files are written (nothing lost), but there is no probability to report.
        let reasons: Vec<String> = tally
            .reasons
            .iter()
            .map(|(r, n)| format!("{n} × {r}"))
            .collect();
        return Err(Error::NothingRan {
            reason: format!(
                "none of the {} cases could run, so there is no probability to report ({}); the cases are in {}",
                tally.cases,
                reasons.join("; "),
                cases.display()
            ),
        });
    }
    Ok(Finished {
        summary,
        text: summary_txt,
        dir: dir.path().to_path_buf(),
        launched: n - earlier,
        earlier,
    })
}

/// Everything that decides the rows (`n` may grow on a resume).
fn description(
    run: &MonteCarlo<'_>,
    importance: Option<&'static Criterion>,
    described_by: &Value,
) -> Value {
    let mut d = json!({
        "tool": env!("CARGO_PKG_VERSION"),
        "model": run.model.name,
        "distributions": run.sampler.keys.iter()
            .map(|k| json!({ "key": k.key, "distribution": k.distribution.text() }))
            .collect::<Vec<_>>(),
        "correlations": run.sampler.correlations.iter()
            .map(|c| json!({ "keys": [c.first, c.second], "rho": c.rho }))
            .collect::<Vec<_>>(),
        "seed": run.sampler.seed,
        "importance": importance.map(|c| c.key),
        "settings": format!("{:?}", run.settings),
    });
    if let (Some(d), Some(more)) = (d.as_object_mut(), described_by.as_object()) {
        d.extend(more.clone());
    }
    d
}

/// The design point of the run in `dir`, refused when the run was started otherwise.
fn stored_design(dir: &OutputDir, description: &Value) -> Result<Option<DesignPoint>, Error> {
    let run_file = dir.path().join("run.json");
    let bad = |reason: String| Error::File {
        path: run_file.display().to_string(),
        reason,
    };
    let stored: Value =
        serde_json::from_str(&read_text(&run_file)?).map_err(|e| bad(e.to_string()))?;
    if stored["description"] != *description {
        let differs = description
            .as_object()
            .into_iter()
            .flatten()
            .filter(|(k, v)| &stored["description"][k.as_str()] != *v)
            .map(|(k, _)| k.as_str())
            .collect::<Vec<_>>()
            .join(", ");
        return Err(resumable::differs(dir.path(), &differs));
    }
    serde_json::from_value(stored["design_point"].clone())
        .map_err(|e| bad(format!("design_point: {e}")))
}
