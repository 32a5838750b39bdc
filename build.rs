//! Guards the link between the model files in `derive/` and the code in `generated/`.
//!
//! `generated/STAMP` holds the stamp of the derivation sources the generated files came
//! from. When the sources no longer match, the build stops with the command that
//! regenerates, or, with `LAUNCHER_REGENERATE=1`, runs that command itself (which runs
//! symbolica: see README). An ordinary build never runs symbolica.

#[path = "derive/src/stamp.rs"]
mod stamp;

use std::path::Path;
use std::process::Command;

const REGENERATE: &str = "cargo run -p launcher-derive -- write";

fn fresh(root: &Path, want: &str) -> bool {
    stamp::recorded(root).as_deref() == Some(want) && root.join("generated/mod.rs").exists()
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
    if fresh(root, &want) {
        return;
    }
    if std::env::var("LAUNCHER_REGENERATE").as_deref() == Ok("1") {
        // A separate target directory: the outer build holds the lock on `target/`.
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
            Ok(s) if s.success() && fresh(root, &want) => return,
            Ok(s) => panic!("regeneration failed ({s}); run `{REGENERATE}` by hand to see why"),
            Err(e) => panic!("could not run cargo to regenerate: {e}"),
        }
    }
    panic!(
        "\n\ngenerated/ is stale: the model or derivation sources in derive/ changed since it was generated\n\
         (generated/STAMP holds {}, the sources give {want}).\n\
         Regenerate (runs symbolica; see README for its licence) and commit the result:\n\n    {REGENERATE}\n\n\
         or build with LAUNCHER_REGENERATE=1 to regenerate automatically.\n",
        stamp::recorded(root).unwrap_or_else(|| "nothing".into())
    );
}
