//! `launcher._native`: the library's commands for Python. Every function takes the case as
//! an options dict (model, parameters, thrust table, solver settings), releases the GIL while
//! it launches, and returns what the command line prints: JSON text, CSV text or arrays, so
//! that a Python result and a CLI result of the same case hold the same numbers. The
//! `launcher` package wraps these in numpy and pandas.

// The Python signatures are flat keyword lists, as Python callers write them.
#![allow(clippy::too_many_arguments)]

use numpy::PyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;

use launcher::case::keys::{describe, model_keys};
use launcher::error::Error;
use launcher::launch::Settings;
use launcher::model::{registry, Default, ModelInfo};
use launcher::output::montecarlo::{summary, Layout};
use launcher::output::montecarlo_run::{run_in_folder, Folder};
use launcher::output::quantities::summary_quantities;
use launcher::output::tables::{csv_line, summary_header, summary_row};
use launcher::studies::criteria::{criterion, criterion_names};
use launcher::studies::distributions::{Correlation, Sampler, Uncertain};
use launcher::studies::montecarlo::{design_point, DesignPoint, FailedRuns, MonteCarlo};
use launcher::{simulate, Case};

/// A library error as Python's ValueError, with the command line's message.
fn value_error(e: Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// What every call takes: the model, the thrust table's text, and every other keyword of
/// the call by name: a solver option of [`SOLVER_OPTIONS`], else a key of the case.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct Options {
    model: String,
    thrust_csv: Option<String>,
    keywords: Vec<(String, Keyword)>,
}

/// A keyword's value as Python gave it.
#[derive(FromPyObject)]
enum Keyword {
    Flag(bool),
    Whole(i64),
    Number(f64),
    Text(String),
    Other(Py<PyAny>),
}

impl Keyword {
    /// The value as Python shows it.
    fn shown(&self) -> String {
        match self {
            Keyword::Flag(b) => if *b { "True" } else { "False" }.into(),
            Keyword::Whole(n) => n.to_string(),
            Keyword::Number(x) => x.to_string(),
            Keyword::Text(t) => format!("'{t}'"),
            Keyword::Other(o) => Python::attach(|py| {
                o.bind(py)
                    .repr()
                    .map_or_else(|_| "the value".into(), |r| r.to_string())
            }),
        }
    }

    fn number(&self, name: &str) -> Result<f64, Error> {
        match self {
            Keyword::Whole(n) => Ok(*n as f64),
            Keyword::Number(x) => Ok(*x),
            _ => Err(Error::usage(
                name,
                format!("`{name}`: {} is not a number", self.shown()),
            )),
        }
    }

    fn text(&self, name: &str) -> Result<&str, Error> {
        match self {
            Keyword::Text(t) => Ok(t),
            _ => Err(Error::usage(
                name,
                format!("`{name}`: expected a name (a string)"),
            )),
        }
    }

    /// One of a setting's named choices (a method, a contact model), parsed by its table.
    fn choice<T: std::str::FromStr<Err = String>>(&self, name: &str) -> Result<T, Error> {
        self.text(name)?
            .parse()
            .map_err(|reason| Error::usage(name, format!("{name}: {reason}")))
    }

    fn flag(&self, name: &str) -> Result<bool, Error> {
        match self {
            Keyword::Flag(b) => Ok(*b),
            _ => Err(Error::usage(
                name,
                format!("`{name}`: expected True or False"),
            )),
        }
    }
}

/// A call's model choice and solver settings, as the keywords set them.
struct Solver {
    ramp_modes: Option<usize>,
    settings: Settings,
}

/// Sets one solver option from its keyword.
type SetOption = fn(&mut Solver, &str, &Keyword) -> Result<(), Error>;

/// The solver options by their Python keyword: the one list of them (`solver_options()`
/// gives Python the names).
const SOLVER_OPTIONS: &[(&str, SetOption)] = &[
    ("ramp_modes", |s, name, k| {
        let n = k.number(name)?;
        if n < 1.0 || n.fract() != 0.0 {
            return Err(Error::usage(
                name,
                format!("`{name}` must be a whole number ≥ 1 (got {n})"),
            ));
        }
        s.ramp_modes = Some(n as usize);
        Ok(())
    }),
    ("method", |s, name, k| {
        s.settings.method = k.choice(name)?;
        Ok(())
    }),
    ("rtol", |s, name, k| {
        s.settings.rtol = k.number(name)?;
        Ok(())
    }),
    ("atol", |s, name, k| {
        s.settings.atol = k.number(name)?;
        Ok(())
    }),
    ("t_max", |s, name, k| {
        s.settings.t_max = k.number(name)?;
        Ok(())
    }),
    ("contact", |s, name, k| {
        s.settings.contact = k.choice(name)?;
        Ok(())
    }),
    ("after_lift_off", |s, name, k| {
        s.settings.after_lift_off = k.choice(name)?;
        Ok(())
    }),
    ("allow_implausible", |s, name, k| {
        s.settings.allow_implausible = k.flag(name)?;
        Ok(())
    }),
    ("after_exit", |s, name, k| {
        s.settings.after_exit_s = k.number(name)?;
        Ok(())
    }),
    ("settle_margin", |s, name, k| {
        s.settings.settle_margin = k.number(name)?;
        Ok(())
    }),
];

/// The resolved inputs of a call.
struct Inputs {
    case: Case,
    model: &'static ModelInfo,
    settings: Settings,
}

impl Options {
    fn inputs(&self, output_step: Option<f64>) -> Result<Inputs, Error> {
        let mut solver = Solver {
            ramp_modes: None,
            settings: Settings {
                output_step,
                ..Settings::default()
            },
        };
        let mut params = vec![];
        for (name, value) in &self.keywords {
            match SOLVER_OPTIONS.iter().find(|(n, _)| n == name) {
                Some((_, set)) => set(&mut solver, name, value)?,
                None => params.push((name, value)),
            }
        }
        let model = registry::resolve(&self.model, solver.ramp_modes)?;
        let mut case = Case::from_texts(None, &[], self.thrust_csv.as_deref())?;
        for (key, value) in params {
            let v = value.number(key).map_err(|_| {
                Error::usage(
                    key,
                    format!("parameter `{key}`: {} is not a number", value.shown()),
                )
            })?;
            case = case.with(key, v)?;
        }
        let settings = solver.settings;
        settings.check()?;
        case.for_model(model)?;
        Ok(Inputs {
            case,
            model,
            settings,
        })
    }
}

fn series_array<'py>(
    py: Python<'py>,
    series: &launcher::launch::Series,
) -> (Vec<String>, Bound<'py, PyArray2<f64>>) {
    let columns = series.columns.iter().map(|c| c.key.clone()).collect();
    let rows = if series.rows.is_empty() {
        PyArray2::zeros(py, [0, series.columns.len()], false)
    } else {
        PyArray2::from_vec2(py, &series.rows).expect("rows of equal length")
    };
    (columns, rows)
}

/// One launch: (the summary as JSON, the series' column keys, the series as rows).
#[pyfunction]
#[pyo3(signature = (options, output_step))]
fn simulate_case<'py>(
    py: Python<'py>,
    options: Options,
    output_step: Option<f64>,
) -> PyResult<(String, Vec<String>, Bound<'py, PyArray2<f64>>)> {
    let inputs = options.inputs(output_step).map_err(value_error)?;
    let launch = py
        .detach(|| simulate(&inputs.case, inputs.model, &inputs.settings))
        .map_err(value_error)?;
    let summary = serde_json::to_string(&launch.summary).expect("a summary serialises");
    let (columns, rows) = series_array(py, &launch.series);
    Ok((summary, columns, rows))
}

/// Launch many cases in parallel: `columns` names the keys, each row of `values` one case
/// (NaN: the base value). Returns the sweep's CSV table, case indices from `first_index`.
#[pyfunction]
#[pyo3(signature = (options, columns, values, first_index))]
fn sweep_cases(
    py: Python<'_>,
    options: Options,
    columns: Vec<String>,
    values: Vec<Vec<f64>>,
    first_index: u64,
) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    for k in &columns {
        if describe(k).is_none() {
            return Err(value_error(Error::Parameter {
                key: k.clone(),
                reason: "unknown key (a column of the cases)".into(),
            }));
        }
        // A key the model ignores would make every case the same launch.
        launcher::case::keys::check_used(k, inputs.model).map_err(value_error)?;
    }
    let quantities = summary_quantities(inputs.model);
    let text = py.detach(|| {
        let rows: Vec<String> = values
            .par_iter()
            .enumerate()
            .map(|(i, row)| {
                let result = columns
                    .iter()
                    .zip(row)
                    .filter(|(_, v)| !v.is_nan())
                    .try_fold(inputs.case.clone(), |c, (k, v)| c.with(k, *v))
                    .and_then(|c| simulate(&c, inputs.model, &inputs.settings));
                csv_line(&summary_row(
                    &quantities,
                    first_index as usize + i,
                    row,
                    result.as_ref().map(|l| &l.summary),
                ))
            })
            .collect();
        let mut text = csv_line(&summary_header(&quantities, &columns));
        for r in rows {
            text.push_str(&r);
        }
        text
    });
    Ok(text)
}

/// Every key of a model with its value for the case, unit, meaning and whether it is derived.
#[pyfunction]
#[pyo3(signature = (options,))]
fn parameters(options: Options) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    let mc = inputs.case.for_model(inputs.model).map_err(value_error)?;
    let rows: Vec<serde_json::Value> = model_keys(inputs.model)
        .iter()
        .map(|p| {
            serde_json::json!({
                "key": p.key,
                "value": mc.resolved.get(p.key),
                "unit": p.unit,
                "description": p.description,
                "derived": matches!(p.default, Default::Derived(_)) && inputs.case.values.get(p.key).is_none(),
            })
        })
        .collect();
    Ok(serde_json::to_string(&rows).expect("serialises"))
}

/// The natural modes as the `modes --json` command prints them.
#[pyfunction]
#[pyo3(signature = (options, at_travel, travel_scan))]
fn modes(
    py: Python<'_>,
    options: Options,
    at_travel: Option<f64>,
    travel_scan: Option<usize>,
) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    py.detach(|| {
        let lin = launcher::studies::modes::linearise(&inputs.case, inputs.model, at_travel)?;
        let scan = travel_scan
            .map(|n| launcher::studies::modes::travel_scan(&inputs.case, inputs.model, n))
            .transpose()?;
        Ok(launcher::output::modes::modes_json(&lin, scan.as_deref()))
    })
    .map_err(value_error)
}

/// A record from its times and channels, every channel as long as the times.
fn record_of(
    t: Vec<f64>,
    channels: Vec<(String, Vec<f64>)>,
) -> PyResult<launcher::studies::record::Record> {
    if let Some((name, v)) = channels.iter().find(|(_, v)| v.len() != t.len()) {
        return Err(PyValueError::new_err(format!(
            "channel {name} has {} samples, t_s {}",
            v.len(),
            t.len()
        )));
    }
    Ok(launcher::studies::record::Record { t, channels })
}

/// The modes in a record, as the `identify --json` command prints them.
#[pyfunction]
#[pyo3(signature = (t, channels, selected, start, end, order))]
fn identify(
    py: Python<'_>,
    t: Vec<f64>,
    channels: Vec<(String, Vec<f64>)>,
    selected: Vec<String>,
    start: Option<f64>,
    end: Option<f64>,
    order: Option<usize>,
) -> PyResult<String> {
    use launcher::studies::identify::identify;
    let record = record_of(t, channels)?;
    py.detach(|| {
        let record = record.select(&selected, start, end)?;
        identify(&record, order).map(|found| launcher::output::json::pretty(&found))
    })
    .map_err(value_error)
}

/// A fit to a record, as the `fit --json` command prints it.
#[pyfunction]
#[pyo3(signature = (options, t, channels, keys, weights, start, end, max_iterations))]
#[allow(clippy::too_many_arguments)]
fn fit(
    py: Python<'_>,
    options: Options,
    t: Vec<f64>,
    channels: Vec<(String, Vec<f64>)>,
    keys: Vec<String>,
    weights: Vec<(String, f64)>,
    start: Option<f64>,
    end: Option<f64>,
    max_iterations: usize,
) -> PyResult<String> {
    use launcher::studies::fit::{fit, Problem};
    let record = record_of(t, channels)?;
    let inputs = options.inputs(None).map_err(value_error)?;
    py.detach(|| {
        let record = record.select(&[], start, end)?;
        fit(&Problem {
            case: &inputs.case,
            model: inputs.model,
            settings: &inputs.settings,
            record: &record,
            keys: &keys,
            weights: &weights,
            max_iterations,
        })
        .map(|found| launcher::output::fit::json(&found))
    })
    .map_err(value_error)
}

/// The sensitivities as the `sensitivity --json` command prints them.
#[pyfunction]
#[pyo3(signature = (options,))]
fn sensitivity(py: Python<'_>, options: Options) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    py.detach(|| launcher::launch::sensitivities(&inputs.case, inputs.model, &inputs.settings))
        .map(|s| launcher::output::sensitivity::json(&s))
        .map_err(value_error)
}

/// The verification of a launch, as the `verify --json` command prints it.
#[pyfunction]
#[pyo3(signature = (options,))]
fn verify(py: Python<'_>, options: Options) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    py.detach(|| launcher::studies::verify::verify(&inputs.case, inputs.model, &inputs.settings))
        .map(|v| launcher::output::json::pretty(&v))
        .map_err(value_error)
}

/// Where a verdict flips, as the `limit --json` command prints it.
#[pyfunction]
#[pyo3(signature = (options, key, lo, hi, criterion_name, grid, log))]
fn limit(
    py: Python<'_>,
    options: Options,
    key: String,
    lo: f64,
    hi: f64,
    criterion_name: String,
    grid: usize,
    log: bool,
) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    let (key, range) =
        launcher::studies::limit::parse_range(&format!("{key}={lo}:{hi}")).map_err(value_error)?;
    let criterion = find_criterion(&criterion_name)?;
    py.detach(|| {
        launcher::studies::limit::LimitSearch {
            base: &inputs.case,
            model: inputs.model,
            settings: &inputs.settings,
            key: &key,
            range,
            criterion,
            grid,
            log,
        }
        .run(1e-9)
    })
    .map(|l| serde_json::to_string(&l).expect("serialises"))
    .map_err(value_error)
}

fn find_criterion(name: &str) -> PyResult<&'static launcher::studies::criteria::Criterion> {
    criterion(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "criterion {name:?}: unknown; known: {}",
            criterion_names().join(", ")
        ))
    })
}

fn sampler(
    distributions: &[(String, String)],
    correlations: &[(String, String, f64)],
    seed: u64,
    model: &ModelInfo,
) -> PyResult<Sampler> {
    let keys = distributions
        .iter()
        .map(|(k, d)| {
            let u = Uncertain::new(k, d)?;
            launcher::case::keys::check_used(k, model)?;
            Ok(u)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(value_error)?;
    let correlations = correlations
        .iter()
        .map(|(a, b, rho)| Correlation::new(a, b, *rho))
        .collect::<Result<Vec<_>, _>>()
        .map_err(value_error)?;
    Sampler::new(keys, correlations, seed).map_err(value_error)
}

/// The design point of a criterion for importance sampling, as JSON.
#[pyfunction]
#[pyo3(signature = (options, distributions, correlations, seed, criterion_name))]
fn montecarlo_design(
    py: Python<'_>,
    options: Options,
    distributions: Vec<(String, String)>,
    correlations: Vec<(String, String, f64)>,
    seed: u64,
    criterion_name: String,
) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    let sampler = sampler(&distributions, &correlations, seed, inputs.model)?;
    let criterion = find_criterion(&criterion_name)?;
    let run = MonteCarlo {
        base: &inputs.case,
        model: inputs.model,
        settings: &inputs.settings,
        sampler: &sampler,
        shift: None,
    };
    py.detach(|| design_point(&run, criterion))
        .map(|d| serde_json::to_string(&d).expect("serialises"))
        .map_err(value_error)
}

fn design(json: Option<&str>) -> PyResult<Option<DesignPoint>> {
    json.map(|j| {
        serde_json::from_str(j)
            .map_err(|e| PyValueError::new_err(format!("design point: not valid JSON ({e})")))
    })
    .transpose()
}

fn failed_runs_of(name: &str) -> PyResult<FailedRuns> {
    name.parse().map_err(|reason| {
        value_error(Error::usage(
            "failed_runs",
            format!("failed_runs: {reason}"),
        ))
    })
}

/// The inputs of a Monte Carlo call: the case, the sampler, the design point, the columns.
fn plan(
    options: &Options,
    distributions: &[(String, String)],
    correlations: &[(String, String, f64)],
    seed: u64,
    design_json: Option<&str>,
    failed_runs: &str,
) -> PyResult<(Inputs, Sampler, Option<DesignPoint>, Layout)> {
    let inputs = options.inputs(None).map_err(value_error)?;
    let sampler = sampler(distributions, correlations, seed, inputs.model)?;
    let design = design(design_json)?;
    let layout = Layout {
        keys: sampler.keys.iter().map(|k| k.key.clone()).collect(),
        sampling: launcher::studies::montecarlo::Sampling::of(design.as_ref())
            .map_err(value_error)?,
        failed_runs: failed_runs_of(failed_runs)?,
        quantities: summary_quantities(inputs.model),
    };
    Ok((inputs, sampler, design, layout))
}

/// Cases `start..end` of a Monte Carlo run: the header and rows of `cases.csv`.
#[pyfunction]
#[pyo3(signature = (options, distributions, correlations, seed, design_json, start, end))]
fn montecarlo_cases(
    py: Python<'_>,
    options: Options,
    distributions: Vec<(String, String)>,
    correlations: Vec<(String, String, f64)>,
    seed: u64,
    design_json: Option<String>,
    start: u64,
    end: u64,
) -> PyResult<String> {
    let (inputs, sampler, design, layout) = plan(
        &options,
        &distributions,
        &correlations,
        seed,
        design_json.as_deref(),
        "exclude", // the rows do not depend on how failed runs count
    )?;
    let run = MonteCarlo {
        base: &inputs.case,
        model: inputs.model,
        settings: &inputs.settings,
        sampler: &sampler,
        shift: design.as_ref().map(|d| d.scores.as_slice()),
    };
    let text = py.detach(|| {
        let mut text = csv_line(&layout.header());
        run.run(start..end.max(start), 1024, |block| {
            for d in &block {
                text.push_str(&layout.row(d));
            }
            Ok(())
        })
        .map(|_| text)
    });
    text.map_err(value_error)
}

/// The summary of a Monte Carlo run from its complete `cases.csv` text, as JSON.
#[pyfunction]
#[pyo3(signature = (options, distributions, correlations, seed, design_json, cases_csv, n, failed_runs = String::from("exclude")))]
fn montecarlo_summary(
    options: Options,
    distributions: Vec<(String, String)>,
    correlations: Vec<(String, String, f64)>,
    seed: u64,
    design_json: Option<String>,
    cases_csv: String,
    n: u64,
    failed_runs: String,
) -> PyResult<String> {
    let (inputs, sampler, design, layout) = plan(
        &options,
        &distributions,
        &correlations,
        seed,
        design_json.as_deref(),
        &failed_runs,
    )?;
    let tally = layout
        .tally(&cases_csv, (n / 200).max(1))
        .map_err(value_error)?;
    let s = summary(
        n,
        inputs.model.name,
        &sampler,
        design.as_ref(),
        &layout,
        &tally,
    );
    Ok(serde_json::to_string(&s).expect("serialises"))
}

/// A Monte Carlo run of `n` cases kept in the folder `out`, resumable (the CLI's
/// `montecarlo --out`: `run.json`, `cases.csv`, `summary.json`, the figures); `resume` goes on
/// with the run in it. Returns `summary.json`'s content.
#[pyfunction]
#[pyo3(signature = (options, distributions, correlations, seed, importance, failed_runs, n, out, resume, overwrite))]
fn montecarlo_in_folder(
    py: Python<'_>,
    options: Options,
    distributions: Vec<(String, String)>,
    correlations: Vec<(String, String, f64)>,
    seed: u64,
    importance: Option<String>,
    failed_runs: String,
    n: u64,
    out: std::path::PathBuf,
    resume: bool,
    overwrite: bool,
) -> PyResult<String> {
    let inputs = options.inputs(None).map_err(value_error)?;
    let sampler = sampler(&distributions, &correlations, seed, inputs.model)?;
    let importance = importance.as_deref().map(find_criterion).transpose()?;
    let failed_runs = failed_runs_of(&failed_runs)?;
    let resolved = inputs
        .case
        .for_model(inputs.model)
        .map_err(value_error)?
        .resolved;
    let launcher_toml = format!(
        "# model: {}\n{}",
        inputs.model.name,
        inputs.case.values.to_toml(&resolved)
    );
    let write_case = |dir: &launcher::output::files::OutputDir| {
        dir.write("launcher.toml", launcher_toml.as_bytes())?;
        if let Some(t) = &options.thrust_csv {
            dir.write("thrust.csv", t.as_bytes())?;
        }
        Ok(())
    };
    let folder = Folder {
        out: &out,
        resume,
        overwrite,
        described_by: serde_json::json!({
            "launcher": launcher_toml,
            "thrust_table": options.thrust_csv,
        }),
        write_case: &write_case,
    };
    let run = MonteCarlo {
        base: &inputs.case,
        model: inputs.model,
        settings: &inputs.settings,
        sampler: &sampler,
        shift: None,
    };
    py.detach(|| run_in_folder(&run, n, importance, failed_runs, &folder, &mut |_| {}))
        .map(|f| serde_json::to_string(&f.summary).expect("serialises"))
        .map_err(value_error)
}

/// A salvo: rockets (mass, thrust factor, ignition time) fired one after another, each from
/// its tube (lateral, vertical offsets) if `tubes` are given; returns (the CLI's `salvo
/// --json`, the series' column keys, the series as rows).
#[pyfunction]
#[pyo3(signature = (options, rockets, end_at, after_last, output_step, tubes=None))]
fn salvo<'py>(
    py: Python<'py>,
    options: Options,
    rockets: Vec<(f64, f64, f64)>,
    end_at: Option<f64>,
    after_last: f64,
    output_step: Option<f64>,
    tubes: Option<Vec<(f64, f64)>>,
) -> PyResult<(String, Vec<String>, Bound<'py, PyArray2<f64>>)> {
    use launcher::studies::salvo::{salvo, End, Rocket};
    let inputs = options.inputs(output_step).map_err(value_error)?;
    if let Some(t) = &tubes {
        if t.len() != rockets.len() {
            return Err(PyValueError::new_err(format!(
                "tubes gives {} tubes for {} rockets",
                t.len(),
                rockets.len()
            )));
        }
    }
    let rockets: Vec<Rocket> = rockets
        .iter()
        .enumerate()
        .map(|(k, &(mass, thrust_scale, ignition))| Rocket {
            mass,
            thrust_scale,
            ignition,
            tube: tubes.as_ref().map(|t| [t[k].0, t[k].1]),
        })
        .collect();
    let end = end_at.map_or(End::After(after_last), End::At);
    let s = py
        .detach(|| salvo(&inputs.case, inputs.model, &inputs.settings, &rockets, end))
        .map_err(value_error)?;
    let json = serde_json::to_string(&s).expect("serialises");
    let (columns, rows) = series_array(py, &s.series);
    Ok((json, columns, rows))
}

/// The generated models: name, family, variant, coordinates, title.
#[pyfunction]
fn models() -> String {
    let rows: Vec<serde_json::Value> = registry::models()
        .iter()
        .map(|m| {
            serde_json::json!({
                "name": m.name,
                "family": m.family,
                "variant": m.variant,
                "coordinates": m.coordinates.iter().map(|c| c.key).collect::<Vec<_>>(),
                "title": m.title,
            })
        })
        .collect();
    serde_json::to_string(&rows).expect("serialises")
}

/// The solver options' keywords (the rest of a call's keywords are keys of the case).
#[pyfunction]
fn solver_options() -> Vec<&'static str> {
    SOLVER_OPTIONS.iter().map(|(name, _)| *name).collect()
}

/// The names of the verdicts and of the Monte Carlo events, the boolean columns of a table.
#[pyfunction]
fn flags() -> Vec<&'static str> {
    launcher::output::quantities::VERDICTS
        .iter()
        .map(|v| v.key)
        .chain(launcher::studies::criteria::EVENTS.iter().map(|e| e.key))
        .collect()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_case, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_cases, m)?)?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(limit, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo_design, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo_cases, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo_summary, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo_in_folder, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(salvo, m)?)?;
    m.add_function(wrap_pyfunction!(flags, m)?)?;
    m.add_function(wrap_pyfunction!(solver_options, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
