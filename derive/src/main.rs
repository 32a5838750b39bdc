//! `launcher-derive`: regenerate `generated/` from the model files, or check it is fresh.
//!
//!   cargo run --release -p launcher-derive -- write          # re-derive the models whose sources changed
//!   cargo run --release -p launcher-derive -- write --all    # re-derive every model
//!   cargo run --release -p launcher-derive -- write complete_4  # only it (others stay as stamped)
//!   cargo run --release -p launcher-derive -- check [MODEL…] # derive, compare byte for byte
//!   cargo run --release -p launcher-derive -- stats [MODEL…] # times, sizes and costs per model

use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand};
use launcher_derive::{
    generate, generate_models, models, stats, with_symbolica, workspace_root, write_one, Output,
    Selection, REGENERATE,
};

/// Derive the launcher models' equations with symbolica and write them to generated/.
#[derive(Parser)]
#[command(name = "launcher-derive")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Re-derive the models whose sources changed (the default), the named ones, or all.
    Write {
        /// Re-derive every model.
        #[arg(long, conflicts_with = "models")]
        all: bool,
        /// Re-derive only these models; the others keep their recorded stamps.
        models: Vec<String>,
    },
    /// Derive every model (or the named ones) and compare with generated/ byte for byte
    /// (exit 1 if stale).
    Check {
        /// Only these models.
        models: Vec<String>,
    },
    /// Derive one model in this process and write its files to DIR (what `write` and
    /// `check` run for each model, one process per model).
    #[command(hide = true)]
    One {
        model: String,
        dir: std::path::PathBuf,
    },
    /// Derivation, emission and compile time, lines and operations per call, per model.
    Stats {
        /// Skip compiling each model's generated code.
        #[arg(long)]
        no_compile: bool,
        /// Only these models.
        models: Vec<String>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let command = cli.command.unwrap_or(Command::Write {
        all: false,
        models: vec![],
    });
    let (selection, write) = match command {
        Command::Stats { no_compile, models } => return stats::run(&models, !no_compile),
        Command::One { model, dir } => return one(&model, &dir),
        Command::Check { models } if models.is_empty() => (Selection::All, false),
        Command::Check { models } => (Selection::Named(models), false),
        Command::Write { all: true, .. } => (Selection::All, true),
        Command::Write { models, .. } if models.is_empty() => (Selection::Stale, true),
        Command::Write { models, .. } => (Selection::Named(models), true),
    };
    let start = Instant::now();
    let exe = match std::env::current_exe() {
        Ok(exe) => exe,
        Err(e) => {
            eprintln!("error: cannot find this program to run it per model: {e}");
            return ExitCode::FAILURE;
        }
    };
    // Each model in a process of its own; this one never runs symbolica.
    match generate_models(selection, &exe) {
        Ok(output) => sync(&output, write, start.elapsed().as_secs_f64()),
        Err(e) => {
            eprintln!("error: derivation failed: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Derive one model and write its files for the process that started this one.
fn one(name: &str, dir: &std::path::Path) -> ExitCode {
    let entry = match models::select(&[name.to_string()]) {
        Ok(mut found) => found.remove(0),
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    match with_symbolica(|| generate(&entry)).and_then(|g| write_one(&g, dir)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Write (or, checking, compare) every file of the run, and remove the files no model
/// produces any more.
fn sync(output: &Output, write: bool, seconds: f64) -> ExitCode {
    let dir = workspace_root().join("generated");
    let mut stale = vec![];
    for (file, content) in output.files() {
        let path = dir.join(file);
        let current = std::fs::read_to_string(&path).unwrap_or_default();
        if current == *content {
            continue;
        }
        if write {
            if let Err(e) =
                std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, content))
            {
                eprintln!("error: cannot write {}: {e}", path.display());
                return ExitCode::FAILURE;
            }
            println!("wrote generated/{file}");
        } else {
            stale.push(format!("generated/{file}"));
        }
    }
    // Files no model produces any more (known only when every model was derived or kept).
    for entry in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !output.produced.contains(&name) {
            if write {
                let _ = std::fs::remove_file(entry.path());
                println!("removed generated/{name}");
            } else {
                stale.push(format!("generated/{name} (no model produces it)"));
            }
        }
    }
    let derived: Vec<&str> = output.models.iter().map(|g| g.name.as_str()).collect();
    if write {
        println!(
            "derived {} model(s) in {seconds:.2} s{}{}",
            derived.len(),
            if derived.is_empty() { "" } else { ": " },
            derived.join(", ")
        );
        return ExitCode::SUCCESS;
    }
    if stale.is_empty() {
        println!(
            "generated/ is fresh ({} models derived and compared, {seconds:.2} s)",
            derived.len()
        );
        ExitCode::SUCCESS
    } else {
        eprintln!("error: generated/ is stale:");
        for s in &stale {
            eprintln!("  {s}");
        }
        eprintln!("run `{REGENERATE}` and commit the result");
        ExitCode::FAILURE
    }
}
