//! The stamp that ties generated code to the sources it was derived from.
//!
//! Shared, by `#[path]`, between the derivation (which writes the stamp into one file,
//! `generated/STAMP`, so that the code files change only when the code does) and the
//! runtime's `build.rs` (which recomputes it and refuses a stale `generated/`). It uses only
//! `std`, so `build.rs` stays free of symbolica.

use std::path::{Path, PathBuf};

/// The files, relative to the workspace root, whose content determines the generated code.
pub fn stamped_files(workspace: &Path) -> Vec<PathBuf> {
    let mut files = vec![PathBuf::from("derive/Cargo.toml")];
    let mut stack = vec![workspace.join("derive/src")];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                if let Ok(rel) = path.strip_prefix(workspace) {
                    files.push(rel.to_path_buf());
                }
            }
        }
    }
    files.sort();
    files
}

/// FNV-1a over the stamped files' paths and contents, as hex. White space, and the commas
/// rustfmt adds or removes before a closing bracket, are left out, so that reformatting
/// (`cargo fmt`) does not make the generated code stale.
pub fn stamp(workspace: &Path) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for b in bytes {
            hash ^= u64::from(*b);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for rel in stamped_files(workspace) {
        let text = std::fs::read_to_string(workspace.join(&rel)).unwrap_or_default();
        feed(rel.to_string_lossy().replace('\\', "/").as_bytes());
        feed(&[0]);
        feed(normalised(&text).as_bytes());
        feed(&[0]);
    }
    format!("{hash:016x}")
}

/// The text without white space and without trailing commas before `)`, `]` or `}`.
fn normalised(text: &str) -> String {
    let compact: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
    let mut out = String::with_capacity(compact.len());
    for (i, c) in compact.iter().enumerate() {
        let closing = compact
            .get(i + 1)
            .is_some_and(|n| matches!(n, ')' | ']' | '}'));
        if !(*c == ',' && closing) {
            out.push(*c);
        }
    }
    out
}

/// The file in `generated/` that holds the stamp of the sources it was generated from.
pub const STAMP_FILE: &str = "STAMP";

/// The stamp recorded in `generated/STAMP`, if there is one.
pub fn recorded(workspace: &Path) -> Option<String> {
    std::fs::read_to_string(workspace.join("generated").join(STAMP_FILE))
        .ok()
        .map(|s| s.trim().to_string())
}
