//! `launcher`: the command line of the dynamic-stability tool.
//!
//! Exit codes: 0 success; 1 an error (bad input, a launch that cannot be simulated, a file
//! that cannot be written); 2 a malformed command line; 3 with `--strict`, a verdict failed.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use cli::args::{Cli, Command};
use cli::commands::*;

fn main() -> ExitCode {
    // A launcher file's `[run]` options, for those the command line does not give.
    let args = match cli::config::with_run(std::env::args_os().collect()) {
        Ok(args) => args,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let cli = Cli::parse_from(args);
    let json = match &cli.command {
        Command::Simulate(a) => a.json,
        Command::Modes(a) => a.json,
        Command::Sensitivity(a) => a.json,
        Command::Montecarlo(a) => a.json,
        Command::Limit(a) => a.json,
        Command::Salvo(a) => a.json,
        _ => false,
    };
    let result = match cli.command {
        Command::Simulate(a) => simulate_command(a),
        Command::Eval(a) => eval_command(a),
        Command::Params(a) => params_command(a),
        Command::Sweep(a) => sweep_command(a),
        Command::Report(a) => report_command(a),
        Command::DiffModels(a) => diff_command(a),
        Command::Modes(a) => modes_command(a),
        Command::Sensitivity(a) => sensitivity_command(a),
        Command::Montecarlo(a) => cli::uncertainty::montecarlo_command(a),
        Command::Limit(a) => cli::uncertainty::limit_command(a),
        Command::Salvo(a) => cli::salvo::salvo_command(a),
        Command::Models => models_command(),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            use std::io::Write as _;
            // Reporting must not panic on a closed or full stream.
            let _ = writeln!(std::io::stderr(), "error: {e}");
            if json {
                let v = serde_json::json!({ "error": e.to_json() });
                let text = serde_json::to_string_pretty(&v).unwrap_or_default();
                let _ = writeln!(std::io::stdout(), "{text}");
            }
            ExitCode::FAILURE
        }
    }
}
