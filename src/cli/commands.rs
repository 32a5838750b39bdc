//! What each command does: read the inputs, call the library, write the outputs.

use std::io::IsTerminal;
use std::process::ExitCode;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::args::*;
use super::config::{run_table, RunOption};
use launcher::case::values::unused_note;
use launcher::error::Error;
use launcher::launch::rest::rest_inputs;
use launcher::launch::{simulate_keeping_partial, Launch};
use launcher::model::dynamic::equations;
use launcher::model::registry;
use launcher::output::azimuth::azimuth_figures;
use launcher::output::figures::time_histories;
use launcher::output::files::{print, read_text, OutputDir};
use launcher::output::plots::{save, Chart, Curve, Scale};
use launcher::output::polar::save_polar;
use launcher::output::quantities::{summary_quantities, Verdict, PLOTS, VERDICTS};
use launcher::output::resumable::{self, Opened, Table};
use launcher::output::tables::{complete_rows, csv_line, series_csv, summary_header, summary_row};
use launcher::output::text::summary_text;
use launcher::studies::sweep::{Sweep, Vary};
use launcher::Case;

/// Print the note on keys the model does not use, if any.
pub(super) fn note_unused(case: &Case, model: &'static launcher::model::ModelInfo) {
    if let Ok(mc) = case.for_model(model) {
        if let Some(note) = unused_note(&mc.resolved) {
            eprintln!("{}", super::flags::present(&note));
        }
    }
}

/// On Ctrl-C, say how many cases of a long run are kept in `file` and how to go on, then
/// stop (exit code 130).
pub(super) fn interrupted_note(
    kept: &std::sync::Arc<std::sync::atomic::AtomicU64>,
    total: u64,
    file: &std::path::Path,
    command: &str,
) {
    let (kept, file, command) = (
        kept.clone(),
        file.display().to_string(),
        command.to_string(),
    );
    // Only the first handler of a process is set; a second run in one process has none.
    let _ = ctrlc::set_handler(move || {
        let n = kept.load(std::sync::atomic::Ordering::SeqCst);
        eprintln!(
            "\ninterrupted: {n} of {total} cases are kept in {file}; run the same `{command}` with --resume to go on"
        );
        std::process::exit(130);
    });
}

/// A progress bar on standard error when it is a terminal (hidden otherwise, so that logs
/// and pipes stay clean).
pub(super) fn progress_bar(total: u64, template: &str) -> ProgressBar {
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(ProgressStyle::with_template(template).expect("a valid template"));
    bar
}

/// The launcher file of a case for a model, with the `[run]` table of the options it was run
/// with (`run`; the model and the thrust table added), so that `--config` alone reruns it;
/// without a run (`params`), the keys alone.
pub(super) fn launcher_file(
    case: &Case,
    a: &CaseArgs,
    model: &'static launcher::model::ModelInfo,
    run: Option<&[RunOption]>,
) -> Result<String, Error> {
    let mc = case.for_model(model)?;
    let mut text = case.values.to_toml(&mc.resolved);
    let mut options: Vec<RunOption> = vec![("model", Some(model.name.to_string()))];
    if let Some(p) = &a.thrust_table {
        text.push_str(&format!(
            "# thrust: the table {} (copied beside this file as thrust.csv)\n",
            p.display()
        ));
        options.push(("thrust-table", Some("thrust.csv".into())));
    }
    if let Some(run) = run {
        options.extend(run.iter().cloned());
        text.push_str(&run_table(&options));
    }
    Ok(text)
}

/// Write what describes a case into an output folder: `launcher.toml` (with the `[run]`
/// options) and the thrust table.
pub(super) fn write_case(
    dir: &OutputDir,
    case: &Case,
    a: &CaseArgs,
    model: &'static launcher::model::ModelInfo,
    run: &[RunOption],
) -> Result<(), Error> {
    dir.write(
        "launcher.toml",
        launcher_file(case, a, model, Some(run))?.as_bytes(),
    )?;
    if let Some(p) = &a.thrust_table {
        let table = launcher::output::files::read_text(p)?;
        dir.write("thrust.csv", table.as_bytes())?;
    }
    Ok(())
}

/// Write a launch's files into a folder.
fn write_launch(dir: &OutputDir, launch: &Launch, plot: bool) -> Result<Vec<String>, Error> {
    let mut written = vec![];
    let json = launcher::output::json::pretty(&launch.summary);
    dir.write("summary.json", json.as_bytes())?;
    dir.write("summary.txt", summary_text(&launch.summary).as_bytes())?;
    dir.write("series.csv", series_csv(&launch.series)?.as_bytes())?;
    written
        .extend(["summary.json", "summary.txt", "series.csv", "launcher.toml"].map(String::from));
    if plot {
        for (name, chart) in time_histories(launch) {
            let stem = format!("launch-{name}");
            for f in [format!("{stem}.svg"), format!("{stem}.png")] {
                dir.claim(&f)?;
            }
            written.extend(save(&dir.path().join(stem), &chart)?);
        }
    }
    Ok(written)
}

/// The options of a `simulate` for its launcher file's `[run]` table.
fn simulate_run(a: &SimulateArgs) -> Vec<RunOption> {
    let mut run = a.solver.run_options();
    run.push(("output-step", Some(format!("{:e}", a.output_step))));
    run
}

/// The options of a `modes` for its launcher file's `[run]` table.
fn modes_run(a: &ModesArgs) -> Vec<RunOption> {
    let mut run = vec![];
    if let Some(x) = a.at_travel {
        run.push(("at-travel", Some(format!("{x:e}"))));
    }
    if let Some(n) = a.travel_scan {
        run.push(("travel-scan", Some(n.to_string())));
    }
    run
}

/// `simulate`.
pub fn simulate_command(a: SimulateArgs) -> Result<ExitCode, Error> {
    // The verdicts `--strict` gates on, read before anything runs.
    let gate = a.strict.as_deref().map(strict_gate).transpose()?;
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let output_step = a.out.as_ref().map(|_| a.output_step);
    let settings = a.solver.settings(output_step);
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    let launch = match simulate_keeping_partial(&case, model, &settings, None) {
        Ok(l) => l,
        Err((e, Some(partial))) => {
            // Nothing lost: the launch up to where it stopped.
            if let Some(dir) = &dir {
                write_case(dir, &case, &a.case, model, &simulate_run(&a))?;
                write_launch(dir, &partial, a.plot)?;
                eprintln!("wrote the partial launch to {}", dir.path().display());
            }
            return Err(e);
        }
        Err((e, None)) => return Err(e),
    };
    if let Some(dir) = &dir {
        write_case(dir, &case, &a.case, model, &simulate_run(&a))?;
        write_launch(dir, &launch, a.plot)?;
    }
    let verification = if a.verify {
        let settings = launcher::Settings {
            output_step: None,
            ..settings.clone()
        };
        let v = launcher::studies::verify::verify(&case, model, &settings)?;
        if let Some(dir) = &dir {
            let json = launcher::output::json::pretty(&v);
            dir.write("verification.json", json.as_bytes())?;
        }
        Some(v)
    } else {
        None
    };
    if a.json {
        let json = match &verification {
            // The summary's object with the verification beside its keys.
            Some(v) => {
                let mut object = serde_json::to_value(&launch.summary).unwrap_or_default();
                object["verification"] = serde_json::to_value(v).unwrap_or_default();
                launcher::output::json::pretty(&object)
            }
            None => launcher::output::json::pretty(&launch.summary),
        };
        print(&format!("{json}\n"))?;
    } else {
        print(&summary_text(&launch.summary))?;
        if let Some(v) = &verification {
            print(&format!(
                "\n{}",
                launcher::output::text::verification_text(v)
            ))?;
        }
        if let Some(dir) = &dir {
            print(&format!("wrote {}\n", dir.path().display()))?;
        }
    }
    if gate.is_some_and(|g| g.iter().any(|v| (v.read)(&launch.summary) == Some(false))) {
        return Ok(ExitCode::from(3));
    }
    Ok(ExitCode::SUCCESS)
}

/// `verify`: the launch, again tighter and richer; each outcome's change, the verdicts that
/// held, the moment at rest against the statics, and a line for a report.
pub fn verify_command(a: VerifyArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let v = launcher::studies::verify::verify(&case, model, &a.solver.settings(None))?;
    if a.json {
        print(&format!("{}\n", launcher::output::json::pretty(&v)))?;
    } else {
        print(&launcher::output::text::verification_text(&v))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The verdicts `--strict` gates on: every one (`all`), or those it names; a name that is no
/// verdict is a malformed command line.
fn strict_gate(gate: &str) -> Result<Vec<&'static Verdict>, Error> {
    if gate == "all" {
        return Ok(VERDICTS.iter().collect());
    }
    gate.split(',')
        .map(str::trim)
        .map(|name| {
            VERDICTS.iter().find(|v| v.key == name).ok_or_else(|| {
                let known: Vec<&str> = VERDICTS.iter().map(|v| v.key).collect();
                Error::malformed(
                    "--strict",
                    format!(
                        "--strict={gate}: `{name}` is not a verdict; the verdicts are {}",
                        known.join(", ")
                    ),
                )
            })
        })
        .collect()
}

/// `eval`: M, f, q̈, T, V and D at one state.
pub fn eval_command(a: EvalArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    let mc = case.for_model(model)?;
    let names: Vec<String> = model
        .coordinates
        .iter()
        .map(|c| c.key.to_string())
        .chain(model.coordinates.iter().map(|c| format!("d{}", c.key)))
        .chain(["t".to_string()])
        .collect();
    let entries: Vec<&str> = a.state.split(',').map(str::trim).collect();
    if entries.len() != names.len() {
        return Err(Error::usage(
            "--state",
            format!(
                "--state takes {} numbers {} for the {} model; got {}",
                names.len(),
                names.join(","),
                model.name,
                entries.len()
            ),
        ));
    }
    let mut values = vec![];
    for (e, name) in entries.iter().zip(&names) {
        let v: f64 = e.parse().map_err(|_| {
            Error::usage(
                "--state",
                format!("--state: {name} = `{e}` is not a number"),
            )
        })?;
        if !v.is_finite() {
            return Err(Error::usage(
                "--state",
                format!("--state: {name} = {e} is not finite"),
            ));
        }
        values.push(v);
    }
    let t = values[values.len() - 1];
    if t < 0.0 {
        return Err(Error::usage(
            "--state",
            format!("--state: t = {t} s is before ignition (t ≥ 0)"),
        ));
    }
    if let (Some(i), Some(l)) = (model.coordinate("xi2"), mc.resolved.get("ramp_length")) {
        if !(0.0..=l).contains(&values[i]) {
            return Err(Error::usage(
                "--state",
                format!(
                    "--state: xi2 = {} m is off the ramp [0, ramp_length = {l}]",
                    values[i]
                ),
            ));
        }
    }
    // Through the model as one object (`model::dynamic`): the lib holds its code, so this
    // binary compiles none of the models again.
    let info = model;
    let eq = equations(info.name, &mc.resolved.parameters)?;
    let n = info.coordinates.len();
    let (q, v, t) = (&values[..n], &values[n..2 * n], values[2 * n]);
    let mut u = rest_inputs(info)[..info.inputs.len()].to_vec();
    let thrust = mc.resolved.thrust_scale * mc.thrust.at(t);
    if let Some(k) = info.input("thrust") {
        u[k] = thrust;
    }
    let sliding = info.coordinate("xi2").is_some_and(|i| v[i] > 0.0);
    if let Some(k) = info.input("sliding") {
        u[k] = if sliding { 1.0 } else { 0.0 };
    }
    let (m, f) = eq.dynamics(q, v, &u);
    let acc = nalgebra::DMatrix::from_fn(n, n, |i, j| m[i][j])
        .cholesky()
        .map(|l| l.solve(&nalgebra::DVector::from_column_slice(&f)))
        .ok_or_else(|| Error::Implausible {
            reason: "the mass matrix is not positive definite at this state".into(),
            keys: vec![],
        })?;
    let [kinetic, potential, dissipation] = eq.energies(q, v, &u);
    let out = eq.outputs(q, v, &u);
    let outputs: serde_json::Map<String, serde_json::Value> = info
        .outputs
        .iter()
        .zip(&out)
        .map(|(o, x)| (o.key.to_string(), serde_json::json!(x)))
        .collect();
    let out = serde_json::json!({
        "model": info.name,
        "coordinates": info.coordinates.iter().map(|c| c.key).collect::<Vec<_>>(),
        "thrust_n": thrust,
        "sliding": sliding,
        "mass_matrix": m,
        "rhs": f,
        "accelerations": acc.iter().copied().collect::<Vec<f64>>(),
        "kinetic_energy_j": kinetic,
        "potential_energy_j": potential,
        "dissipation_w": dissipation,
        "outputs": outputs,
    });
    let _ = a.json;
    print(&format!("{}\n", launcher::output::json::pretty(&out)))?;
    Ok(ExitCode::SUCCESS)
}

/// `params`.
pub fn params_command(a: ParamsArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    print(&launcher_file(&case, &a.case, model, None)?)?;
    Ok(ExitCode::SUCCESS)
}

/// The file of a sweep's folder that holds its grid, compared on a resume.
const GRID_FILE: &str = "grid.csv";

/// A sweep's grid: each varied key, then its values in full (a line each).
fn grid_text(varies: &[Vary]) -> String {
    varies
        .iter()
        .map(|v| {
            let values: Vec<String> = v.values.iter().map(|x| format!("{x:?}")).collect();
            format!("{},{}\n", v.key, values.join(","))
        })
        .collect()
}

/// The most curves a sweep figure draws; more cases are thinned evenly, and the title says so.
const MAX_CURVES: usize = 200;

/// `sweep`.
pub fn sweep_command(a: SweepArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let varies = a
        .vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()?;
    let want_series = a.series || a.plot;
    let settings = a.solver.settings(want_series.then_some(a.output_step));
    let sweep = Sweep {
        base: &case,
        varies: &varies,
        model,
        settings: &settings,
    };
    let total = sweep.check()?;
    settings.check()?;
    case.for_model(model)?;
    let keys: Vec<String> = varies.iter().map(|v| v.key.clone()).collect();
    let quantities = summary_quantities(model);
    let header = summary_header(&quantities, &keys);
    let run_options = a.solver.run_options();
    let wanted = launcher_file(&case, &a.case, model, Some(&run_options))?;
    let grid = grid_text(&varies);
    let (dir, how) = resumable::open(
        &a.out,
        "launcher.toml",
        "summary.csv",
        a.resume,
        a.overwrite,
    )?;
    let mut table = match how {
        Opened::Resumed => {
            // The same case and options as the run it goes on with, or refused.
            if read_text(&a.out.join("launcher.toml"))? != wanted {
                return Err(resumable::differs(
                    &a.out,
                    "its case or options (its launcher.toml)",
                ));
            }
            // The rows are cases of the grid: the same grid, or the rows would mix two.
            let grid_file = a.out.join(GRID_FILE);
            if std::fs::read_to_string(&grid_file).ok().as_deref() != Some(grid.as_str()) {
                return Err(resumable::differs(
                    &a.out,
                    &format!(
                        "its grid of varied values ({GRID_FILE}; this run's: {})",
                        a.vary.join(" ")
                    ),
                ));
            }
            Table::reopen(&dir, "summary.csv", |text, path| {
                complete_rows(text, &header, path, "--vary keys")
            })?
            .0
        }
        Opened::Afresh | Opened::NothingToResume => {
            if how == Opened::NothingToResume {
                eprintln!(
                    "note: no earlier sweep in {}: starting afresh",
                    a.out.display()
                );
            }
            write_case(&dir, &case, &a.case, model, &run_options)?;
            dir.write(GRID_FILE, grid.as_bytes())?;
            Table::create(&dir, "summary.csv", &header)?
        }
    };
    let done = table.rows.min(total);
    // Ctrl-C: say what is kept and how to go on.
    let kept = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(done));
    interrupted_note(&kept, total, table.path(), "sweep");
    let bar = progress_bar(total, "{bar:40} {pos}/{len} launches, {per_sec}, eta {eta}");
    let every = (total as usize).div_ceil(MAX_CURVES).max(1) as u64;
    let mut curves: Vec<(u64, f64, Launch)> = vec![];
    let mut failed = 0u64;
    let start = std::time::Instant::now();
    // Each launch's series is held until its block is written.
    let most = if want_series { 64 } else { 1 << 16 };
    bar.set_position(done);
    let mut rows = String::new();
    sweep.run((done, most), |i, point, result, block_ends| {
        let values: Vec<f64> = point.iter().map(|p| p.1).collect();
        rows.push_str(&csv_line(&summary_row(
            &quantities,
            i as usize,
            &values,
            result.as_ref().map(|l| &l.summary),
        )));
        match result {
            Ok(launch) => {
                if a.series {
                    dir.write(
                        &format!("case-{i:05}.csv"),
                        series_csv(&launch.series)?.as_bytes(),
                    )?;
                }
                if a.plot && i % every == 0 {
                    curves.push((i, point[0].1, launch));
                }
            }
            Err(_) => failed += 1,
        }
        // Whole blocks on disk (each about half a second of launches): what a kill keeps.
        if block_ends {
            let count = (i + 1) - table.rows;
            table.append(&rows, count)?;
            rows.clear();
            kept.store(i + 1, std::sync::atomic::Ordering::SeqCst);
        }
        bar.inc(1);
        Ok(())
    })?;
    let summary_path = table.path().to_path_buf();
    table.finish()?;
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();
    if a.plot {
        sweep_figures(&dir, &varies, &curves, total, every)?;
        // A sweep of one angle: each support's margin and force around the launcher.
        let unit = launcher::case::keys::describe(&varies[0].key).map(|d| d.unit);
        if varies.len() == 1 && unit == Some("deg") {
            let table = read_text(&summary_path)?;
            for (stem, chart) in azimuth_figures(&table, &varies[0].key)? {
                for f in [format!("{stem}.svg"), format!("{stem}.png")] {
                    dir.claim(&f)?;
                }
                save_polar(&dir.path().join(stem), &chart)?;
            }
        }
    }
    let earlier = if done > 0 {
        format!(" after the {done} of the earlier run")
    } else {
        String::new()
    };
    print(&format!(
        "{} launches in {elapsed:.3} s{earlier} ({failed} failed, see the error column); wrote {}\n",
        total - done,
        summary_path.display()
    ))?;
    Ok(ExitCode::SUCCESS)
}

/// Families of curves coloured by the first varied key.
fn sweep_figures(
    dir: &OutputDir,
    varies: &[Vary],
    curves: &[(u64, f64, Launch)],
    total: u64,
    every: u64,
) -> Result<(), Error> {
    let first = &varies[0];
    let (lo, hi) = first
        .values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let unit = launcher::case::keys::describe(&first.key).map_or("-", |d| d.unit);
    // The colours show the first varied key only: say so, and where the others are.
    let others: Vec<&str> = varies[1..].iter().map(|v| v.key.as_str()).collect();
    let also = if others.is_empty() {
        String::new()
    } else {
        format!(" (also varied: {})", others.join(", "))
    };
    let subset = if every > 1 {
        format!("every {every}th of {total} cases")
    } else {
        format!("all {total} cases")
    };
    for plot in PLOTS {
        // A figure per line of a plot (under A, under D): one colour scale cannot tell them apart.
        for line in plot.lines {
            let drawn: Vec<Curve> = curves
                .iter()
                .filter_map(|(i, value, launch)| {
                    let points = launch.series.pairs(line.column)?;
                    Some(Curve {
                        label: format!("case {i}"),
                        points: points.iter().map(|(t, v)| (*t, v * plot.scale)).collect(),
                        shade: Some(if hi > lo {
                            (value - lo) / (hi - lo)
                        } else {
                            0.5
                        }),
                    })
                })
                .collect();
            if drawn.is_empty() {
                continue;
            }
            let (title, stem) = if plot.lines.len() > 1 {
                let slug = line.legend.to_lowercase().replace(' ', "-");
                (
                    format!("{}, {}", plot.title, line.legend),
                    format!("sweep-{}-{slug}", plot.name),
                )
            } else {
                (plot.title.to_string(), format!("sweep-{}", plot.name))
            };
            let mut chart = Chart::new(
                &format!("{title}: {subset}, coloured by {}{also}", first.key),
                "time t [s]",
                plot.y_label,
                drawn,
            );
            chart.include_zero = plot.include_zero;
            chart.scale = Some(Scale {
                label: format!("{} [{unit}]", first.key),
                min: lo,
                max: hi,
            });
            for f in [format!("{stem}.svg"), format!("{stem}.png")] {
                dir.claim(&f)?;
            }
            save(&dir.path().join(stem), &chart)?;
        }
    }
    Ok(())
}

/// `report`.
pub fn report_command(a: ReportArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let entries = a
        .models
        .iter()
        .map(|m| launcher::output::report::Entry::parse(m, &case))
        .collect::<Result<Vec<_>, _>>()?;
    let start = std::time::Instant::now();
    let dir = OutputDir::create(&a.out)?;
    let reports = launcher::output::report::write_report(&dir, &case, &entries)?;
    for (label, findings) in &reports {
        // Only what the model can judge counts: a finding it cannot judge is no failure.
        let agree = findings.iter().filter(|f| f.agrees == Some(true)).count();
        let judged = findings.iter().filter(|f| f.agrees.is_some()).count();
        let unjudged = findings.len() - judged;
        let not_judged = if unjudged > 0 {
            format!(" ({unjudged} not judged: the model lacks what they need)")
        } else {
            String::new()
        };
        print(&format!(
            "{label}: {agree} of {judged} findings of the paper reproduced{not_judged}\n"
        ))?;
    }
    print(&format!(
        "wrote {}/report.md and its figures in {:.1} s\n",
        a.out.display(),
        start.elapsed().as_secs_f64()
    ))?;
    Ok(ExitCode::SUCCESS)
}

/// `diff-models`.
pub fn diff_command(a: DiffArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let (first, second) = (
        registry::resolve(&a.first, None)?,
        registry::resolve(&a.second, None)?,
    );
    print(&launcher::studies::diff::diff(
        first,
        second,
        &case,
        a.expressions,
    )?)?;
    Ok(ExitCode::SUCCESS)
}

/// `modes`.
pub fn modes_command(a: ModesArgs) -> Result<ExitCode, Error> {
    use launcher::output::modes::{
        modes_json, modes_text, scan_csv, scan_figure, write_state_space,
    };
    use launcher::studies::modes::{linearise, travel_scan};
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let lin = linearise(&case, model, a.at_travel)?;
    let scan = match a.travel_scan {
        Some(n) => Some(travel_scan(&case, model, n)?),
        None => None,
    };
    // The folder only once there is something to write into it.
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    let json = modes_json(&lin, scan.as_deref());
    if let Some(dir) = &dir {
        write_case(dir, &case, &a.case, model, &modes_run(&a))?;
        dir.write("modes.json", json.as_bytes())?;
        let ss = launcher::output::json::pretty(&lin.state_space);
        dir.write("state_space.json", ss.as_bytes())?;
        write_state_space(dir, &lin.state_space)?;
        dir.write("modes.txt", modes_text(&lin, model).as_bytes())?;
        if let Some(scan) = &scan {
            dir.write("travel_scan.csv", scan_csv(scan).as_bytes())?;
            scan_figure(dir, model.name, scan)?;
        }
    }
    if a.json {
        print(&format!("{json}\n"))?;
    } else {
        print(&modes_text(&lin, model))?;
        if let Some(scan) = &scan {
            print("\nFrequencies [Hz] with the rocket held along the ramp:\n")?;
            print(&scan_csv(scan))?;
        }
        if let Some(dir) = &dir {
            print(&format!("wrote {}\n", dir.path().display()))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `identify`.
pub fn identify_command(a: IdentifyArgs) -> Result<ExitCode, Error> {
    use launcher::studies::identify::identify;
    let (record, _) = a.record.load()?;
    let found = identify(&record, a.order)?;
    let json = launcher::output::json::pretty(&found);
    let text = identify_text(&found, &a.record.data);
    if let Some(path) = &a.out {
        use launcher::output::plots::{save, Chart, Curve, Mark};
        let dir = OutputDir::create(path)?;
        dir.write("identify.json", json.as_bytes())?;
        dir.write("identify.txt", text.as_bytes())?;
        let points = found
            .singular_values
            .iter()
            .enumerate()
            .filter(|(_, s)| **s > 0.0)
            .map(|(k, s)| ((k + 1) as f64, s.log10()))
            .collect();
        let chart = Chart {
            events: vec![Mark {
                at: found.order as f64 + 0.5,
                label: format!("order {}", found.order),
            }],
            ..Chart::new(
                "Singular values of the record's Hankel matrix: the modes above the drop, noise below",
                "index k",
                "log10(singular value k / the first)",
                vec![Curve {
                    label: "singular values".into(),
                    points,
                    shade: None,
                }],
            )
        };
        for f in ["singular-values.svg", "singular-values.png"] {
            dir.claim(f)?;
        }
        save(&dir.path().join("singular-values"), &chart)?;
    }
    if a.json {
        print(&format!("{json}\n"))?;
    } else {
        print(&text)?;
        if let Some(path) = &a.out {
            print(&format!("wrote {}\n", path.display()))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// What `identify` prints.
fn identify_text(
    found: &launcher::studies::identify::Identification,
    data: &std::path::Path,
) -> String {
    let mut out = format!(
        "{} samples every {:.4e} s of {} ({}); order {} (singular values, relative: {})\n\n",
        found.samples,
        found.step_s,
        data.display(),
        found.channels.join(", "),
        found.order,
        found
            .singular_values
            .iter()
            .take(found.order + 2)
            .map(|s| format!("{s:.2e}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    if found.off_grid_rows_left_out > 0 {
        out.push_str(&format!(
            "note: {} rows between the evenly spaced samples (a series' event rows) were left out\n\n",
            found.off_grid_rows_left_out
        ));
    }
    out.push_str("  damped f [Hz]   natural f [Hz]   damping ratio   share\n");
    for m in &found.modes {
        out.push_str(&format!(
            "  {:>13.5}   {:>14.5}   {:>13.5}   {:>5.3}\n",
            m.damped_frequency_hz, m.natural_frequency_hz, m.damping_ratio, m.share
        ));
    }
    if found.modes.is_empty() {
        out.push_str("  (no oscillating mode: try a larger --order)\n");
    }
    out
}

/// `sensitivity`.
pub fn sensitivity_command(a: SensitivityArgs) -> Result<ExitCode, Error> {
    use launcher::output::sensitivity::{csv, json, text, tornado_charts};
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let settings = a.solver.settings(None);
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    let s = launcher::launch::sensitivities(&case, model, &settings)?;
    if let Some(dir) = &dir {
        write_case(dir, &case, &a.case, model, &a.solver.run_options())?;
        dir.write("sensitivity.json", json(&s).as_bytes())?;
        dir.write("derivatives.csv", csv(&s, false).as_bytes())?;
        dir.write("elasticities.csv", csv(&s, true).as_bytes())?;
        dir.write("sensitivity.txt", text(&s, a.top).as_bytes())?;
        tornado_charts(dir, &s)?;
    }
    if a.json {
        print(&format!("{}\n", json(&s)))?;
    } else {
        print(&text(&s, a.top))?;
        if let Some(dir) = &dir {
            print(&format!("wrote {}\n", dir.path().display()))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `models`.
pub fn models_command() -> Result<ExitCode, Error> {
    let mut o =
        String::from("model              family         variant  coordinates  parameters  title\n");
    for m in registry::models() {
        o.push_str(&format!(
            "{:<18} {:<14} {:>7}  {:>11}  {:>10}  {}\n",
            m.name,
            m.family,
            m.variant,
            m.coordinates.len(),
            m.parameters.len(),
            m.title
        ));
    }
    o.push_str("(--model takes a name or a family; --ramp-modes picks a family's variant)\n");
    print(&o)?;
    Ok(ExitCode::SUCCESS)
}
