//! Guards the link between the model files in `derive/` and the code in `generated/`.
//!
//! Every generated file carries the stamp of the derivation sources it came from. When the
//! sources no longer match, the build stops with the command that regenerates, or, with
//! `LAUNCHER_REGENERATE=1`, runs that command itself (which runs symbolica: see README).
//! An ordinary build never runs symbolica.

#[path = "derive/src/stamp.rs"]
mod stamp;

use std::path::Path;
use std::process::Command;

const REGENERATE: &str = "cargo run -p launcher-derive -- write";

fn stale_files(root: &Path, want: &str) -> Vec<String> {
    let mut stale = vec![];
    let Ok(entries) = std::fs::read_dir(root.join("generated")) else {
        return vec!["generated/ (missing)".into()];
    };
    let mut any = false;
    for entry in entries.flatten() {
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "rs") {
            any = true;
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            if stamp::stamp_in(&text) != Some(want) {
                stale.push(format!("generated/{}", entry.file_name().to_string_lossy()));
            }
        }
    }
    if !any {
        stale.push("generated/*.rs (none found)".into());
    }
    stale.sort();
    stale
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!("cargo:rerun-if-changed=derive/src");
    println!("cargo:rerun-if-changed=derive/Cargo.toml");
    println!("cargo:rerun-if-changed=generated");
    println!("cargo:rerun-if-env-changed=LAUNCHER_REGENERATE");
    for file in stamp::stamped_files(root) {
        println!("cargo:rerun-if-changed={}", file.display());
    }
    let want = stamp::stamp(root);
    let stale = stale_files(root, &want);
    if stale.is_empty() {
        return;
    }
    if std::env::var("LAUNCHER_REGENERATE").as_deref() == Ok("1") {
        // A separate target directory: the outer build holds the lock on `target/`.
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .current_dir(root)
            .args([
                "run",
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
            Ok(s) if s.success() && stale_files(root, &want).is_empty() => return,
            Ok(s) => panic!("regeneration failed ({s}); run `{REGENERATE}` by hand to see why"),
            Err(e) => panic!("could not run cargo to regenerate: {e}"),
        }
    }
    panic!(
        "\n\ngenerated/ is stale: the model or derivation sources in derive/ changed since it was generated.\n\
         Stale: {}\n\
         Regenerate (runs symbolica; see README for its licence) and commit the result:\n\n    {REGENERATE}\n\n\
         or build with LAUNCHER_REGENERATE=1 to regenerate automatically.\n",
        stale.join(", ")
    );
}
