//! `launcher-derive`: regenerate `generated/` from the model files, or check it is fresh.
//!
//!   cargo run -p launcher-derive -- write   # derive every model and write generated/
//!   cargo run -p launcher-derive -- check   # derive and compare byte for byte; exit 1 if stale
//!   cargo run -p launcher-derive -- stats   # derivation time and size per model

use std::collections::BTreeSet;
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
    let produced: BTreeSet<&str> = generated.files().map(|(f, _)| f.as_str()).collect();
    for (file, content) in generated.files() {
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
            _ => stale.push(format!("generated/{file}")),
        }
    }
    // Files no model produces any more.
    for entry in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !produced.contains(name.as_str()) {
            match mode.as_str() {
                "write" => {
                    let _ = std::fs::remove_file(entry.path());
                    println!("removed generated/{name}");
                }
                _ => stale.push(format!("generated/{name} (no model produces it)")),
            }
        }
    }
    if mode == "stats" {
        for g in &generated.models {
            let code = &g.files[0].1;
            println!(
                "model {:18} {} coordinates: derived in {:.2} s, emitted and listed in {:.2} s; generated code {} lines",
                g.name,
                g.coordinates,
                g.derive_seconds,
                g.emit_seconds,
                code.lines().count()
            );
            for (f, c) in &g.costs {
                println!(
                    "  {f:20} tree ops {:7}  after CSE {:6}  per call {:6}  per launch {:5}",
                    c.tree_ops, c.optimised_ops, c.per_call_ops, c.per_launch_ops
                );
            }
            for (label, same) in &g.coincidences {
                let verdict = if *same { "coincide" } else { "differ" };
                println!("  {label}: regimes {verdict}");
            }
        }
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
            generated.models.len(),
            elapsed.as_secs_f64()
        );
    }
    ExitCode::SUCCESS
}
