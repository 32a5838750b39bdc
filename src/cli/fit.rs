//! `launcher fit`: keys fitted to a measured record.

use std::process::ExitCode;

use super::args::FitArgs;
use super::commands::{note_unused, write_case};
use launcher::error::Error;
use launcher::output::files::{print, OutputDir};
use launcher::studies::fit::{fit, Problem};

/// `fit`.
pub fn fit_command(a: FitArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    let settings = a.solver.settings(None);
    settings.check()?;
    let (record, what) = a.record.load()?;
    let weights = a
        .weights
        .iter()
        .map(|w| {
            let (name, value) = w.split_once('=').ok_or_else(|| {
                Error::usage("--weights", format!("--weights {w}: write CHANNEL=WEIGHT"))
            })?;
            let value: f64 = value.trim().parse().map_err(|_| {
                Error::usage(
                    "--weights",
                    format!("--weights {w}: {value:?} is not a number"),
                )
            })?;
            Ok((name.trim().to_string(), value))
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    let found = fit(&Problem {
        case: &case,
        model,
        settings: &settings,
        record: &record,
        keys: &a.keys,
        weights: &weights,
        max_iterations: a.max_iterations,
    })?;
    let json = launcher::output::fit::json(&found);
    let text = super::flags::present(&launcher::output::fit::text(&found, &what));
    if let Some(dir) = &dir {
        let mut fitted = case.clone();
        for e in &found.estimates {
            fitted = fitted.with(&e.key, e.value)?;
        }
        write_case(dir, &fitted, &a.case, model, &a.solver.run_options())?;
        dir.write("fit.json", json.as_bytes())?;
        dir.write("fit.txt", text.as_bytes())?;
        launcher::output::fit::figures(dir, &found, &record)?;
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
