//! Guards the link between the model files in `derive/` and the code in `generated/`.
//!
//! `generated/STAMP` records, for each generated model, the stamp of the sources it came
//! from (its model file, the model files that one uses, the engine). When a model's sources
//! no longer match, the build warns, naming the stale models and the command that regenerates
//! them, and the runtime refuses to run them (`LAUNCHER_STALE_MODELS`); with
//! `LAUNCHER_REGENERATE=1` the build runs that command itself (which runs symbolica: see
//! README). An ordinary build never runs symbolica; this check only hashes a few files.

#[path = "../derive/src/stamp.rs"]
#[allow(dead_code)]
mod stamp;

use std::path::Path;
use std::process::Command;

const REGENERATE: &str = "cargo run --release -p launcher-derive -- write";

fn main() {
    // The workspace: this crate is `models/` in it.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("models/ lies in the workspace");
    println!("cargo:rerun-if-changed=../generated/STAMP");
    println!("cargo:rerun-if-changed=../derive/src");
    println!("cargo:rerun-if-changed=../derive/src/models");
    println!("cargo:rerun-if-env-changed=LAUNCHER_REGENERATE");
    for file in stamp::watched_files(root) {
        println!("cargo:rerun-if-changed={}", root.join(file).display());
    }
    if stamp::recorded(root).is_empty() {
        panic!("\n\ngenerated/STAMP is missing or empty: run `{REGENERATE}`\n");
    }
    let mut stale = stamp::stale(root);
    if !stale.is_empty() && std::env::var("LAUNCHER_REGENERATE").as_deref() == Ok("1") {
        // A target folder of its own: the outer build holds the lock on `target/`. (This
        // builds symbolica once more; the README's `-- write` shares `target/` instead.)
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .current_dir(root)
            .args([
                "run",
                "--release",
                "-p",
                "launcher-derive",
                "--target-dir",
                "target/derive",
                "--",
                "write",
            ])
            .env("SYMBOLICA_HIDE_BANNER", "1")
            .env_remove("CARGO_TARGET_DIR")
            .status();
        match status {
            Ok(s) if s.success() => stale = stamp::stale(root),
            Ok(s) => panic!("regeneration failed ({s}); run `{REGENERATE}` by hand to see why"),
            Err(e) => panic!("could not run cargo to regenerate: {e}"),
        }
    }
    // A stale model still compiles (so that the model being worked on can be regenerated
    // alone and tried at once), but the runtime refuses to run it, naming this command; the
    // freshness test fails until every model is regenerated.
    for (r, now) in &stale {
        println!(
            "cargo:warning=generated/{}.rs is stale: its sources changed ({}, the model files it uses or the engine in derive/src; stamp {} recorded, {now} now); the tool refuses this model until `{REGENERATE}`",
            r.name, r.source, r.stamp
        );
    }
    let names: Vec<&str> = stale.iter().map(|(r, _)| r.name.as_str()).collect();
    println!("cargo:rustc-env=LAUNCHER_STALE_MODELS={}", names.join(","));
}
