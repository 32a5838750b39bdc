//! `montecarlo` and `limit`: read the inputs, run the study, write its files.
//!
//! A Monte Carlo run is described by `run.json` (everything that decides its rows, and the
//! design point of importance sampling); `--resume` goes on only with the same description,
//! appending to `cases.csv` after its last complete row. The summary is always computed from
//! `cases.csv` as written, so a resumed run ends with the same summary as an uninterrupted one.

use std::io::Write as _;
use std::process::ExitCode;

use serde_json::{json, Value};

use super::args::{LimitArgs, MonteCarloArgs};
use super::commands::{interrupted_note, launcher_file, note_unused, progress_bar, write_case};
use launcher::case::keys::{check_used, describe};
use launcher::error::Error;
use launcher::output::files::{print, read_text, OutputDir};
use launcher::output::montecarlo::{convergence, histograms, summary, summary_text, Layout};
use launcher::output::plots::{save, Chart, Curve, Mark};
use launcher::studies::criteria::{criterion, criterion_names, Criterion, EVENTS};
use launcher::studies::distributions::{self, Correlation, Sampler, Uncertain};
use launcher::studies::limit::{parse_range, LimitSearch};
use launcher::studies::montecarlo::{
    design_point, DesignPoint, MonteCarlo, Sampling, Tally, MAX_CASES,
};

/// Cases launched between two appends to `cases.csv` (what a kill can lose).
const BLOCK: u64 = 256;

fn find_criterion(name: &str, option: &str) -> Result<&'static Criterion, Error> {
    criterion(name).ok_or_else(|| {
        Error::usage(
            option,
            format!(
                "{option} {name}: unknown criterion; known: {}",
                criterion_names().join(", ")
            ),
        )
    })
}

/// `montecarlo`.
pub fn montecarlo_command(a: MonteCarloArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let (mut keys, mut correlations) = (vec![], vec![]);
    if let Some(p) = &a.distributions {
        let (k, c) = distributions::from_toml(&read_text(p)?, &p.display().to_string())?;
        keys.extend(k);
        correlations.extend(c);
    }
    for d in &a.dist {
        keys.push(Uncertain::parse(d)?);
    }
    for c in &a.correlate {
        correlations.push(Correlation::parse(c)?);
    }
    for k in &keys {
        check_used(&k.key, model)?;
    }
    let sampler = Sampler::new(keys, correlations, a.seed)?;
    if a.n == 0 || a.n > MAX_CASES {
        return Err(Error::usage(
            "--n",
            format!("--n must lie in [1, {MAX_CASES}] (got {})", a.n),
        ));
    }
    let settings = a.solver.settings(None);
    settings.check()?;
    case.for_model(model)?;
    let importance = a
        .importance
        .as_deref()
        .map(|c| find_criterion(c, "--importance"))
        .transpose()?;
    let thrust_table = match &a.case.thrust_table {
        Some(p) => Some(read_text(p)?),
        None => None,
    };
    // Everything that decides the rows; --n may grow on a resume.
    let description = json!({
        "tool": env!("CARGO_PKG_VERSION"),
        "model": model.name,
        "distributions": sampler.keys.iter()
            .map(|k| json!({ "key": k.key, "distribution": k.distribution.text() }))
            .collect::<Vec<_>>(),
        "correlations": sampler.correlations.iter()
            .map(|c| json!({ "keys": [c.first, c.second], "rho": c.rho }))
            .collect::<Vec<_>>(),
        "seed": a.seed,
        "importance": importance.map(|c| c.key),
        "settings": format!("{settings:?}"),
        "launcher": launcher_file(&case, &a.case, model, Some(&a.solver.run_options()))?,
        "thrust_table": thrust_table,
    });
    let plain = MonteCarlo {
        base: &case,
        model,
        settings: &settings,
        sampler: &sampler,
        shift: None,
    };
    let run_file = a.out.join("run.json");
    let resuming = a.resume && run_file.exists();
    if a.resume && !resuming {
        eprintln!(
            "note: no earlier run in {}: starting afresh",
            a.out.display()
        );
    }
    let (dir, design) = if resuming {
        let dir = OutputDir::resume(&a.out)?;
        let stored: Value =
            serde_json::from_str(&read_text(&run_file)?).map_err(|e| Error::File {
                path: run_file.display().to_string(),
                reason: e.to_string(),
            })?;
        if stored["description"] != description {
            let differs = description
                .as_object()
                .into_iter()
                .flatten()
                .filter(|(k, v)| &stored["description"][k.as_str()] != *v)
                .map(|(k, _)| k.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            return Err(Error::usage(
                "--resume",
                format!(
                    "--resume: the run in {} differs in {differs}; give the same options, or start afresh without --resume",
                    a.out.display()
                ),
            ));
        }
        let design: Option<DesignPoint> = serde_json::from_value(stored["design_point"].clone())
            .map_err(|e| Error::File {
                path: run_file.display().to_string(),
                reason: format!("design_point: {e}"),
            })?;
        (dir, design)
    } else {
        let dir = OutputDir::create_run(&a.out, "cases.csv", a.overwrite)?;
        write_case(&dir, &case, &a.case, model, &a.solver.run_options())?;
        let design = match importance {
            Some(c) => {
                eprintln!("searching the design point of `{}` ...", c.key);
                Some(design_point(&plain, c)?)
            }
            None => None,
        };
        let run = json!({ "description": description, "design_point": design });
        dir.write("run.json", launcher::output::json::pretty(&run).as_bytes())?;
        (dir, design)
    };
    let layout = Layout {
        keys: sampler.keys.iter().map(|k| k.key.clone()).collect(),
        sampling: Sampling::of(design.as_ref())?,
        failed_runs: a.failed_runs,
    };
    let run = MonteCarlo {
        shift: design.as_ref().map(|d| d.scores.as_slice()),
        ..plain
    };

    // cases.csv: cut a torn last line off an earlier run's, or start it with the header.
    let path = dir.claim("cases.csv")?;
    let file_error = |e: std::io::Error| Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    let mut live = Tally::new(layout.sampling, 0, u64::MAX, layout.failed_runs);
    let done = if resuming && path.exists() {
        let text = read_text(&path)?;
        let (rows, length) = layout.complete_rows(&text, &path.display().to_string())?;
        if rows > a.n {
            return Err(Error::usage(
                "--n",
                format!(
                    "--n {} is fewer than the {rows} cases already in {}",
                    a.n,
                    path.display()
                ),
            ));
        }
        std::fs::OpenOptions::new()
            .write(true)
            .open(&path)
            .and_then(|f| f.set_len(length as u64))
            .map_err(file_error)?;
        live = layout.tally(&text[..length], u64::MAX)?;
        rows
    } else {
        std::fs::write(&path, launcher::output::tables::csv_line(&layout.header()))
            .map_err(file_error)?;
        0
    };
    let mut file = std::fs::OpenOptions::new()
        .append(true)
        .open(&path)
        .map_err(file_error)?;
    let kept = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(done));
    interrupted_note(&kept, a.n, &path, "montecarlo");
    let bar = progress_bar(
        a.n,
        "{bar:30} {pos}/{len} cases, {per_sec}, eta {eta}  {msg}",
    );
    bar.set_position(done);
    let start = std::time::Instant::now();
    run.run(done..a.n, BLOCK, |block| {
        let mut text = String::new();
        for d in &block {
            text.push_str(&layout.row(d));
            let events: Option<Vec<bool>> = d
                .result
                .as_ref()
                .ok()
                .map(|l| EVENTS.iter().map(|e| (e.happened)(&l.summary)).collect());
            live.add(d.weight, events.as_deref(), &[]);
        }
        // One write per block: a kill leaves whole blocks and at most one torn line.
        file.write_all(text.as_bytes()).map_err(file_error)?;
        if let Some(last) = block.last() {
            kept.store(last.index + 1, std::sync::atomic::Ordering::SeqCst);
        }
        bar.inc(block.len() as u64);
        // The event the sampling estimates: under importance sampling the criterion's own.
        let shown = match layout.sampling {
            Sampling::Importance { event, .. } => event,
            Sampling::Plain => EVENTS.len() - 1,
        };
        if let Some(e) = &live.estimates()[shown] {
            bar.set_message(format!(
                "P({}) ≈ {:.2e} [{:.2e}, {:.2e}]",
                EVENTS[shown].key, e.estimate, e.ci95[0], e.ci95[1]
            ));
        }
        Ok(())
    })?;
    file.sync_all().map_err(file_error)?;
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();

    // The summary, from cases.csv as written.
    let text = read_text(&path)?;
    let tally = layout.tally(&text, (a.n / 200).max(1))?;
    let summary = summary(a.n, model.name, &sampler, design.as_ref(), &layout, &tally);
    let summary_json = launcher::output::json::pretty(&summary);
    let text_summary = summary_text(&summary, &layout, &tally, design.as_ref());
    dir.write("summary.json", summary_json.as_bytes())?;
    dir.write("summary.txt", text_summary.as_bytes())?;
    if design.is_none() {
        histograms(&dir, &layout, &tally)?;
    }
    convergence(&dir, &tally)?;
    let launched = a.n - done;
    let speed = format!(
        "{launched} launches in {elapsed:.2} s ({:.0} per second){}",
        launched as f64 / elapsed.max(1e-9),
        if done > 0 {
            format!(", after {done} from the earlier run")
        } else {
            String::new()
        }
    );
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
                dir.path().join("cases.csv").display()
            ),
        });
    }
    if a.json {
        print(&format!("{summary_json}\n"))?;
        eprintln!("{speed}");
    } else {
        print(&text_summary)?;
        print(&format!("{speed}; wrote {}\n", dir.path().display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// `limit`.
pub fn limit_command(a: LimitArgs) -> Result<ExitCode, Error> {
    let (key, range) = parse_range(&a.vary)?;
    let criterion = find_criterion(&a.criterion, "--criterion")?;
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    check_used(&key, model)?;
    let settings = a.solver.settings(None);
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    let search = LimitSearch {
        base: &case,
        model,
        settings: &settings,
        key: &key,
        range,
        criterion,
        grid: a.grid,
        log: a.log,
    };
    let limit = search.run(1e-9)?;
    let unit = describe(&key).map_or("", |d| d.unit);
    let json = launcher::output::json::pretty(&limit);
    let mut text = format!(
        "{key} in [{}, {}] {unit}, criterion `{}` (margin: {} [{}])\n",
        range.0, range.1, criterion.key, criterion.margin_label, criterion.unit
    );
    let margin = |m: Option<f64>| m.map_or("(launch failed)".into(), |m| format!("{m:.6e}"));
    text.push_str(&format!(
        "margin at {key} = {}: {}; at {}: {}\n",
        range.0,
        margin(limit.margin_at_lo),
        range.1,
        margin(limit.margin_at_hi)
    ));
    let ran = limit.grid.iter().filter(|g| g.1.is_some()).count();
    let verdict = if limit.grid.iter().find_map(|g| g.1).unwrap_or(0.0) >= 0.0 {
        "passes"
    } else {
        "fails"
    };
    if limit.flips.is_empty() && ran == limit.grid.len() {
        text.push_str(&format!(
            "no flip of `{}` in the range: it {verdict} throughout\n",
            criterion.key
        ));
    } else if limit.flips.is_empty() && ran > 0 {
        text.push_str(&format!(
            "no flip of `{}` where the launches ran: it {verdict} at the {ran} of {} grid points that ran\n",
            criterion.key,
            limit.grid.len()
        ));
    }
    // Ten significant digits: a grid value as the user would write it (0.12, not 0.11999…).
    let value = |x: f64| {
        format!("{x:.9e}")
            .parse::<f64>()
            .map_or(x.to_string(), |r| r.to_string())
    };
    let in_unit = if unit == "-" {
        String::new()
    } else {
        format!(" {unit}")
    };
    for (from, to) in &limit.unknown {
        text.push_str(&format!(
            "margin unknown for {key} in [{}, {}]{in_unit}: the launches there failed, so a flip there cannot be found\n",
            value(*from),
            value(*to)
        ));
    }
    for f in &limit.flips {
        text.push_str(&format!(
            "flip at {key} = {:.9e} {unit}: `{}` fails {} it (margin there {:.2e} {}, {} launches to refine)\n",
            f.value, criterion.key, f.fails, f.margin, criterion.unit, f.launches
        ));
    }
    let failed = limit.grid.iter().filter(|g| g.2.is_some()).count();
    if failed > 0 {
        let first = limit.grid.iter().find(|g| g.2.is_some()).expect("counted");
        text.push_str(&format!(
            "{failed} of {} grid points could not be launched (first at {key} = {}: {})\n",
            limit.grid.len(),
            first.0,
            first.2.as_deref().unwrap_or_default()
        ));
    }
    if let Some(dir) = &dir {
        write_case(dir, &case, &a.case, model, &a.solver.run_options())?;
        dir.write("limit.json", json.as_bytes())?;
        let mut csv = format!("{key},margin_{},error\n", criterion.key);
        for (x, m, e) in &limit.grid {
            csv.push_str(&launcher::output::tables::csv_line(&[
                x.to_string(),
                m.map(|m| m.to_string()).unwrap_or_default(),
                e.clone().unwrap_or_default(),
            ]));
        }
        dir.write("margin.csv", csv.as_bytes())?;
        // On a log grid, against log10 of the key, so that the points are evenly spread.
        let axis = |x: f64| if a.log { x.log10() } else { x };
        let mut points: Vec<(f64, f64)> = limit
            .grid
            .iter()
            .filter_map(|(x, m, _)| m.map(|m| (axis(*x), m)))
            .chain(limit.flips.iter().map(|f| (axis(f.value), f.margin)))
            .collect();
        points.sort_by(|p, q| p.0.total_cmp(&q.0));
        let x_label = if a.log && unit == "-" {
            format!("log10 {key}")
        } else if a.log {
            format!("log10 {key} [log10 {unit}]")
        } else {
            format!("{key} [{unit}]")
        };
        let mut chart = Chart::new(
            &format!("margin of `{}` against {key}", criterion.key),
            &x_label,
            &format!("{} [{}]", criterion.margin_label, criterion.unit),
            vec![Curve {
                label: "margin".into(),
                points,
                shade: None,
            }],
        );
        chart.include_zero = true;
        chart.limits.push(Mark {
            at: 0.0,
            label: "verdict flips".into(),
        });
        chart.events = limit
            .flips
            .iter()
            .map(|f| Mark {
                at: axis(f.value),
                label: format!("{:.5}", f.value),
            })
            .collect();
        // The points whose launch failed, where the curve has a gap.
        for (i, (x, _, _)) in limit.grid.iter().filter(|g| g.1.is_none()).enumerate() {
            chart.events.push(Mark {
                at: axis(*x),
                label: if i == 0 {
                    "launch failed".into()
                } else {
                    String::new()
                },
            });
        }
        for f in ["margin.svg", "margin.png"] {
            dir.claim(f)?;
        }
        save(&dir.path().join("margin"), &chart)?;
    }
    if a.json {
        print(&format!("{json}\n"))?;
    } else {
        print(&text)?;
        if let Some(dir) = &dir {
            print(&format!("wrote {}\n", dir.path().display()))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}
