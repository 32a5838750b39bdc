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
            eprintln!("error: {}", cli::flags::present(&e.to_string()));
            return ExitCode::FAILURE;
        }
    };
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        // A malformed command line (exit 2); with --json also as a JSON error object.
        Err(e) if e.use_stderr() && args.iter().any(|a| a == "--json") => {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or_default();
            let message = first.strip_prefix("error: ").unwrap_or(first);
            let key = e
                .get(clap::error::ContextKind::InvalidArg)
                .map(|v| v.to_string());
            let v = serde_json::json!({ "error": {
                "kind": "usage", "message": message, "key": key, "text": text,
            }});
            println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
            let _ = e.print();
            return ExitCode::from(2);
        }
        Err(e) => e.exit(),
    };
    let json = match &cli.command {
        Command::Simulate(a) => a.json,
        Command::Verify(a) => a.json,
        Command::Modes(a) => a.json,
        Command::Sensitivity(a) => a.json,
        Command::Montecarlo(a) => a.json,
        Command::Limit(a) => a.json,
        Command::Salvo(a) => a.json,
        Command::Identify(a) => a.json,
        Command::Fit(a) => a.json,
        _ => false,
    };
    let result = match cli.command {
        Command::Simulate(a) => simulate_command(a),
        Command::Verify(a) => verify_command(a),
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
        Command::Identify(a) => identify_command(a),
        Command::Fit(a) => cli::fit::fit_command(a),
        Command::Fmu(a) => cli::fmu::fmu_command(a),
        Command::Models => models_command(),
    };
    match result {
        Ok(code) => code,
        // The reader went away (`| head`): nothing more to say, to anyone.
        Err(launcher::Error::File { path, reason })
            if path == "standard output" && reason.contains("Broken pipe") =>
        {
            ExitCode::from(141)
        }
        Err(e) => {
            use std::io::Write as _;
            // Reporting must not panic on a closed or full stream.
            let _ = writeln!(
                std::io::stderr(),
                "error: {}",
                cli::flags::present(&e.to_string())
            );
            if json {
                let mut error = e.to_json();
                error["message"] = serde_json::json!(cli::flags::present(&e.to_string()));
                if let Some(flag) = error["key"].as_str().and_then(cli::flags::flag) {
                    error["key"] = serde_json::json!(flag);
                }
                let v = serde_json::json!({ "error": error });
                let text = serde_json::to_string_pretty(&v).unwrap_or_default();
                let _ = writeln!(std::io::stdout(), "{text}");
            }
            match e {
                launcher::Error::Malformed { .. } => ExitCode::from(2),
                _ => ExitCode::FAILURE,
            }
        }
    }
}
