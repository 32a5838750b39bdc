//! The `[run]` table of a launcher file: the options a run was made with (model, solver,
//! contact, thrust table, …), so that `--config launcher.toml` alone reruns it. A command
//! writes the table from its own options (`run_table`); reading it turns each entry into the
//! option of the same name, unless the command line gives that option itself (`with_run`).

use std::ffi::OsString;
use std::path::Path;

use clap::CommandFactory;

use super::args::Cli;
use launcher::error::Error;
use launcher::output::files::read_text;

use launcher::case::values::RUN_TABLE as RUN;

/// An option of a run: its long name (without `--`) and its value (None: a flag that is set).
pub type RunOption = (&'static str, Option<String>);

/// The `[run]` table of options, in TOML.
pub fn run_table(options: &[RunOption]) -> String {
    let mut s = format!(
        "\n# How this was run: `--config` applies these options unless the command line gives them.\n[{RUN}]\n"
    );
    for (name, value) in options {
        let key = name.replace('-', "_");
        let value = match value {
            None => "true".to_string(),
            Some(v) if v.parse::<f64>().is_ok_and(f64::is_finite) => v.clone(),
            Some(v) => format!("{v:?}"),
        };
        s.push_str(&format!("{key} = {value}\n"));
    }
    s
}

/// The command line with the options of the `[run]` table of its `--config` file added
/// (those it does not give itself and its command takes); unchanged without one.
pub fn with_run(args: Vec<OsString>) -> Result<Vec<OsString>, Error> {
    let text: Vec<String> = args
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let config = text.iter().enumerate().find_map(|(i, a)| {
        a.strip_prefix("--config=").map(String::from).or_else(|| {
            (a == "--config")
                .then(|| text.get(i + 1).cloned())
                .flatten()
        })
    });
    let (Some(config), Some(name)) = (config, text.get(1)) else {
        return Ok(args);
    };
    let Some(command) = Cli::command().find_subcommand(name).cloned() else {
        return Ok(args);
    };
    let path = Path::new(&config);
    let table: toml::Table = match read_text(path)?.parse() {
        Ok(t) => t,
        // The case's own reading reports a malformed file, with its line.
        Err(_) => return Ok(args),
    };
    let Some(toml::Value::Table(run)) = table.get(RUN) else {
        return Ok(args);
    };
    let given = |long: &str| {
        text.iter()
            .any(|a| a == &format!("--{long}") || a.starts_with(&format!("--{long}=")))
    };
    let mut added: Vec<OsString> = vec![];
    let all = Cli::command();
    for (key, value) in run {
        let long = key.replace('_', "-");
        let bad = |why: &str| Error::Toml {
            file: config.clone(),
            line: None,
            reason: format!("[{RUN}] {key}: {why}"),
        };
        let option_of = |c: &clap::Command| {
            c.get_arguments()
                .any(|a| a.get_long() == Some(long.as_str()))
        };
        // An option of another command is fine (its file reruns that one); of none, a mistake.
        if !all.get_subcommands().any(option_of) {
            return Err(bad("not an option of any command"));
        }
        // The series step only with a folder to write the series into.
        let needs_out = long == "output-step" && !given("out");
        if !option_of(&command) || given(&long) || needs_out {
            continue;
        }
        match value {
            toml::Value::Boolean(true) => added.push(format!("--{long}").into()),
            toml::Value::Boolean(false) => {}
            toml::Value::String(s) => {
                // A file named in the table is relative to the launcher file's folder.
                let v = if long == "thrust-table" {
                    path.parent()
                        .unwrap_or(Path::new(""))
                        .join(s)
                        .display()
                        .to_string()
                } else {
                    s.clone()
                };
                added.push(format!("--{long}={v}").into());
            }
            toml::Value::Integer(i) => added.push(format!("--{long}={i}").into()),
            toml::Value::Float(f) => added.push(format!("--{long}={f:e}").into()),
            _ => return Err(bad("expected a string, a number or true/false")),
        }
    }
    let mut out = args;
    let rest = out.split_off(2);
    out.extend(added);
    out.extend(rest);
    Ok(out)
}
