//! `montecarlo` and `limit`: read the inputs, run the study, write its files (a Monte Carlo
//! run's folder, and how it resumes, is `output::montecarlo_run`'s).

use std::process::ExitCode;

use serde_json::json;

use super::args::{LimitArgs, MonteCarloArgs};
use super::commands::{interrupted_note, launcher_file, note_unused, progress_bar, write_case};
use launcher::case::keys::{check_used, describe};
use launcher::error::Error;
use launcher::output::files::{print, read_text, OutputDir};
use launcher::output::montecarlo_run::{run_in_folder, Folder, Progress};
use launcher::output::plots::{save, Chart, Curve, Mark};
use launcher::output::resumable::Opened;
use launcher::studies::criteria::{criterion, criterion_names, Criterion};
use launcher::studies::distributions::{self, Correlation, Sampler, Uncertain};
use launcher::studies::limit::{parse_range, LimitSearch};
use launcher::studies::montecarlo::MonteCarlo;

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
    let run = MonteCarlo {
        base: &case,
        model,
        settings: &settings,
        sampler: &sampler,
        shift: None,
    };
    let folder = Folder {
        out: &a.out,
        resume: a.resume,
        overwrite: a.overwrite,
        described_by: json!({
            "launcher": launcher_file(&case, &a.case, model, Some(&a.solver.run_options()))?,
            "thrust_table": thrust_table,
        }),
        write_case: &|dir| write_case(dir, &case, &a.case, model, &a.solver.run_options()),
    };
    let kept = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(0));
    let bar = progress_bar(
        a.n,
        "{bar:30} {pos}/{len} cases, {per_sec}, eta {eta}  {msg}",
    );
    let start = std::time::Instant::now();
    let finished = run_in_folder(
        &run,
        a.n,
        importance,
        a.failed_runs,
        &folder,
        &mut |p| match p {
            Progress::Opened { how, cases } => {
                if how == Opened::NothingToResume {
                    eprintln!(
                        "note: no earlier run in {}: starting afresh",
                        a.out.display()
                    );
                }
                interrupted_note(&kept, a.n, cases, "montecarlo");
            }
            Progress::DesignPoint(c) => eprintln!("searching the design point of `{}` ...", c.key),
            Progress::Cases { done, estimate } => {
                kept.store(done, std::sync::atomic::Ordering::SeqCst);
                bar.set_position(done);
                if let Some((event, e)) = estimate {
                    bar.set_message(format!(
                        "P({event}) ≈ {:.2e} [{:.2e}, {:.2e}]",
                        e.estimate, e.ci95[0], e.ci95[1]
                    ));
                }
            }
        },
    );
    bar.finish_and_clear();
    let finished = finished?;
    let elapsed = start.elapsed().as_secs_f64();
    let speed = format!(
        "{} launches in {elapsed:.2} s ({:.0} per second){}",
        finished.launched,
        finished.launched as f64 / elapsed.max(1e-9),
        if finished.earlier > 0 {
            format!(", after {} from the earlier run", finished.earlier)
        } else {
            String::new()
        }
    );
    if a.json {
        print(&format!(
            "{}\n",
            launcher::output::json::pretty(&finished.summary)
        ))?;
        eprintln!("{speed}");
    } else {
        print(&finished.text)?;
        print(&format!("{speed}; wrote {}\n", finished.dir.display()))?;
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
