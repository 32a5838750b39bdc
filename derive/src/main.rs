//! `launcher-derive`: regenerate `generated/` from the model files, or check it is fresh.
//!
//!   cargo run -p launcher-derive -- write   # derive every model and write generated/
//!   cargo run -p launcher-derive -- check   # derive and compare byte for byte; exit 1 if stale
//!   cargo run -p launcher-derive -- stats   # timings and operation counts

use std::process::ExitCode;
use std::time::Instant;

use launcher_derive::{generate_all, with_symbolica, workspace_root, REGENERATE};

fn main() -> ExitCode {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "write".into());
    if !matches!(mode.as_str(), "write" | "check" | "stats") {
        eprintln!("usage: launcher-derive [write|check|stats]");
        return ExitCode::from(2);
    }
    let start = Instant::now();
    let generated = match with_symbolica(generate_all) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: derivation failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    let elapsed = start.elapsed();
    let dir = workspace_root().join("generated");
    let mut stale = vec![];
    for (name, g) in &generated {
        for (file, content) in &g.files {
            let path = dir.join(file);
            let current = std::fs::read_to_string(&path).unwrap_or_default();
            if current == *content {
                continue;
            }
            match mode.as_str() {
                "write" => {
                    if let Err(e) =
                        std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, content))
                    {
                        eprintln!("error: cannot write {}: {e}", path.display());
                        return ExitCode::FAILURE;
                    }
                    println!("wrote generated/{file}");
                }
                _ => stale.push(format!("generated/{file} (model {name})")),
            }
        }
        if mode == "stats" {
            println!(
                "model {name}: derived, emitted and listed in {:.2} s",
                g.seconds
            );
            for (f, c) in &g.costs {
                println!(
                    "  {f:20} tree ops {:6}  after CSE {:5}  per call {:5}  per launch {:5}",
                    c.tree_ops, c.optimised_ops, c.per_call_ops, c.per_launch_ops
                );
            }
            let c = &g.rhs_cost;
            println!(
                "  {:20} tree ops {:6}  after CSE {:5}  per call {:5}  per launch {:5}",
                "(f alone)", c.tree_ops, c.optimised_ops, c.per_call_ops, c.per_launch_ops
            );
            for (label, same) in &g.coincidences {
                println!(
                    "  {label}: regimes {}",
                    if *same { "coincide" } else { "differ" }
                );
            }
        }
    }
    if mode == "stats" {
        println!(
            "derivation, emission and listing of all models: {:.2} s",
            elapsed.as_secs_f64()
        );
    }
    if mode == "check" && !stale.is_empty() {
        eprintln!("error: generated/ is stale:");
        for s in &stale {
            eprintln!("  {s}");
        }
        eprintln!("run `{REGENERATE}` and commit the result");
        return ExitCode::FAILURE;
    }
    if mode == "check" {
        println!(
            "generated/ is fresh ({} models, {:.2} s)",
            generated.len(),
            elapsed.as_secs_f64()
        );
    }
    ExitCode::SUCCESS
}
