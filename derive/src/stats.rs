//! `launcher-derive -- stats`: what each model costs to derive, to emit, to compile and to
//! evaluate. The compile time is measured by compiling the model's generated file alone, as the
//! models crate compiles it (its entry points are not generic, so all of it is compiled), with
//! that crate's optimisation, against the models' interface (`models/src/model/`, std only).

use std::path::Path;
use std::process::{Command, ExitCode};
use std::time::Instant;

use crate::{generate, models, with_symbolica, workspace_root, Generated};

/// Run `stats` on the named models (all if none), compiling each model's code if asked.
pub fn run(wanted: &[String], compile: bool) -> ExitCode {
    let entries = match models::select(wanted) {
        Ok(entries) => entries,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let start = Instant::now();
    let derived = with_symbolica(|| entries.iter().map(generate).collect::<Result<Vec<_>, _>>());
    let derived = match derived {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: derivation failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    let total = start.elapsed().as_secs_f64();
    println!(
        "{:18} {:>5} {:>9} {:>9} {:>10} {:>7} {:>12} {:>13}",
        "model",
        "coord",
        "derive s",
        "emit s",
        "compile s",
        "lines",
        "ops per call",
        "ops per launch"
    );
    let mut failures = 0;
    for g in &derived {
        let compiled = if compile {
            match compile_seconds(&workspace_root(), g) {
                Ok(s) => format!("{s:.1}"),
                Err(e) => {
                    failures += 1;
                    eprintln!("error: compiling {}: {e}", g.name);
                    "failed".into()
                }
            }
        } else {
            "-".into()
        };
        let per_call: usize = g.costs.iter().map(|(_, c)| c.per_call_ops).sum();
        let per_launch: usize = g.costs.iter().map(|(_, c)| c.per_launch_ops).sum();
        println!(
            "{:18} {:>5} {:>9.2} {:>9.2} {:>10} {:>7} {:>12} {:>13}",
            g.name,
            g.coordinates,
            g.derive_seconds,
            g.emit_seconds,
            compiled,
            g.files[0].1.lines().count(),
            per_call,
            per_launch
        );
    }
    println!("\noperations per function (per call after CSE; the right-hand side is `dynamics`):");
    for g in &derived {
        let parts: Vec<String> = g
            .costs
            .iter()
            .map(|(f, c)| format!("{f} {}", c.per_call_ops))
            .collect();
        println!("  {:18} {}", g.name, parts.join(", "));
        for (label, same) in &g.coincidences {
            let verdict = if *same { "coincide" } else { "differ" };
            println!("  {:18} {label}: regimes {verdict}", "");
        }
    }
    println!(
        "\nderivation, emission and listing of {} model(s): {total:.2} s",
        derived.len()
    );
    if failures > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// Compile a model's generated code alone at the models crate's `-C opt-level=2`; the wall
/// time [s].
fn compile_seconds(root: &Path, g: &Generated) -> Result<f64, String> {
    let dir = root.join("target/derive-stats").join(&g.name);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    // The code and the files it includes (its listing).
    for (f, content) in &g.files {
        std::fs::write(dir.join(f), content).map_err(|e| e.to_string())?;
    }
    let code = dir.join(&g.files[0].0);
    let model_dir = root.join("models/src/model");
    let lib = format!(
        r#"#![allow(dead_code, clippy::all)]
pub mod model {{
    #[path = "{dir}/real.rs"]
    mod real;
    pub use real::Real;
    #[path = "{dir}/info.rs"]
    mod info;
    pub use info::*;
    #[path = "{dir}/equations.rs"]
    mod equations;
    pub use equations::*;
}}
#[path = "{code}"]
pub mod generated;
"#,
        dir = model_dir.display(),
        code = code.display()
    );
    let lib_path = dir.join("lib.rs");
    std::fs::write(&lib_path, lib).map_err(|e| e.to_string())?;
    let start = Instant::now();
    let out = Command::new("rustc")
        .args(["--edition", "2021", "--crate-type", "lib", "--crate-name"])
        .arg(format!("stats_{}", g.name))
        .args(["-C", "opt-level=2", "--emit", "link", "--out-dir"])
        .arg(&dir)
        .arg(&lib_path)
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let seconds = start.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    Ok(seconds)
}
