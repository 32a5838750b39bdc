//! The stamps that tie each generated model to the sources it was derived from.
//!
//! Shared, by `#[path]`, between the derivation (which records the stamps in one file,
//! `generated/STAMP`, so that the code files change only when the code does) and the
//! models crate's `models/build.rs` (which recomputes them; the runtime refuses a stale model). It uses only
//! `std`, so that build script stays free of symbolica.
//!
//! A model's stamp covers what its generated files depend on and nothing else: the engine
//! (every file of `derive/src` outside `models/` but the command line and `stats`), the
//! crate's manifest (symbolica's version), its model file and the model files that one uses
//! (`crate::models::geometry`), transitively. White space and comments are left out, so
//! that `cargo fmt` or a fixed comment does not make anything stale.

use std::path::{Path, PathBuf};

/// The file in `generated/` that records each model's stamp.
pub const STAMP_FILE: &str = "STAMP";

/// Files of `derive/src` that shape no generated file: the command line and `stats`.
const NOT_OUTPUT: [&str; 2] = ["main.rs", "stats.rs"];

/// The folder of the model files, relative to the workspace root.
const MODELS_DIR: &str = "derive/src/models";

/// One model as recorded in `generated/STAMP`: a line `name coordinates source stamp`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Recorded {
    /// The model's name (`complete_4`).
    pub name: String,
    /// Its number of generalised coordinates (the registry needs it).
    pub coordinates: usize,
    /// Its model file, relative to the workspace root.
    pub source: String,
    /// The stamp of its sources when it was generated.
    pub stamp: String,
}

impl Recorded {
    /// The line of `generated/STAMP`.
    pub fn line(&self) -> String {
        format!(
            "{} {} {} {}",
            self.name, self.coordinates, self.source, self.stamp
        )
    }
}

/// The engine's files, relative to the workspace root: they shape every model's output.
pub fn engine_files(workspace: &Path) -> Vec<PathBuf> {
    let mut files = vec![PathBuf::from("derive/Cargo.toml")];
    let src = workspace.join("derive/src");
    for entry in std::fs::read_dir(&src).into_iter().flatten().flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.extension().is_some_and(|e| e == "rs")
            && !NOT_OUTPUT.contains(&name.to_string_lossy().as_ref())
        {
            if let Ok(rel) = path.strip_prefix(workspace) {
                files.push(rel.to_path_buf());
            }
        }
    }
    files.sort();
    files
}

/// A model file and the model files it uses (`crate::models::NAME` or `super::NAME`),
/// transitively, relative to the workspace root and sorted.
pub fn model_files(workspace: &Path, source: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = vec![];
    let mut todo = vec![PathBuf::from(source)];
    while let Some(file) = todo.pop() {
        if files.contains(&file) {
            continue;
        }
        let text = std::fs::read_to_string(workspace.join(&file)).unwrap_or_default();
        for used in used_models(&strip_comments(&text)) {
            let path = PathBuf::from(format!("{MODELS_DIR}/{used}.rs"));
            if workspace.join(&path).is_file() {
                todo.push(path);
            }
        }
        files.push(file);
    }
    files.sort();
    files
}

/// The model modules a file names, as `crate::models::NAME` or `super::NAME`.
fn used_models(text: &str) -> Vec<String> {
    let mut out = vec![];
    for prefix in ["crate::models::", "super::"] {
        let mut rest = text;
        while let Some(i) = rest.find(prefix) {
            rest = &rest[i + prefix.len()..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() && !out.contains(&name) {
                out.push(name);
            }
        }
    }
    out
}

/// The stamp of the model stated in `source`: FNV-1a over the paths and normalised contents
/// of the engine's files and of the model's files, as hex.
pub fn model_stamp(workspace: &Path, source: &str) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for b in bytes {
            hash ^= u64::from(*b);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    let mut files = engine_files(workspace);
    files.extend(model_files(workspace, source));
    for rel in files {
        let text = std::fs::read_to_string(workspace.join(&rel)).unwrap_or_default();
        feed(rel.to_string_lossy().replace('\\', "/").as_bytes());
        feed(&[0]);
        feed(normalised(&text).as_bytes());
        feed(&[0]);
    }
    format!("{hash:016x}")
}

/// Every file any model's stamp reads: what `models/build.rs` watches.
pub fn watched_files(workspace: &Path) -> Vec<PathBuf> {
    let mut files = engine_files(workspace);
    let dir = workspace.join(MODELS_DIR);
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if let Ok(rel) = entry.path().strip_prefix(workspace) {
            files.push(rel.to_path_buf());
        }
    }
    files.sort();
    files
}

/// Rust text without comments (`//…` to the end of the line, `/* … */`), string and
/// character literals kept as they are.
fn strip_comments(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c == 'r' && matches!(next, Some('"') | Some('#')) && !ident_before(&chars, i) {
            // A raw string r"…" or r#"…"#: copied whole.
            let start = i;
            let mut j = i + 1;
            let mut hashes = 0;
            while chars.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if chars.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            'raw: while j < chars.len() {
                if chars[j] == '"' && (0..hashes).all(|k| chars.get(j + 1 + k) == Some(&'#')) {
                    j += 1 + hashes;
                    break 'raw;
                }
                j += 1;
            }
            out.extend(&chars[start..j.min(chars.len())]);
            i = j;
        } else if c == '"' {
            let start = i;
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.extend(&chars[start..i.min(chars.len())]);
        } else if c == '\'' {
            // A character literal ('"', '\'') or a lifetime ('a): copy a literal whole.
            let literal_end = if next == Some('\\') {
                (i + 3..chars.len().min(i + 12)).find(|&j| chars[j] == '\'')
            } else if chars.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            let end = literal_end.map_or(i + 1, |e| e + 1);
            out.extend(&chars[i..end.min(chars.len())]);
            i = end;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn ident_before(chars: &[char], i: usize) -> bool {
    i > 0 && (chars[i - 1].is_ascii_alphanumeric() || chars[i - 1] == '_')
}

/// The text without comments, without white space and without trailing commas before `)`,
/// `]` or `}`.
fn normalised(text: &str) -> String {
    let compact: Vec<char> = strip_comments(text)
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect();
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

/// The models recorded in `generated/STAMP`, in registry order (empty without the file).
pub fn recorded(workspace: &Path) -> Vec<Recorded> {
    let text =
        std::fs::read_to_string(workspace.join("generated").join(STAMP_FILE)).unwrap_or_default();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            match f.as_slice() {
                [name, n, source, stamp] => Some(Recorded {
                    name: name.to_string(),
                    coordinates: n.parse().ok()?,
                    source: source.to_string(),
                    stamp: stamp.to_string(),
                }),
                _ => None,
            }
        })
        .collect()
}

/// The text of `generated/STAMP` for these models.
pub fn stamp_file(models: &[Recorded]) -> String {
    let mut out = String::from(
        "# Each generated model: name, coordinates, model file, stamp of its sources (derive/src/stamp.rs).\n",
    );
    for m in models {
        out.push_str(&m.line());
        out.push('\n');
    }
    out
}

/// The recorded models whose sources changed since they were generated, with the stamp
/// their sources give now.
pub fn stale(workspace: &Path) -> Vec<(Recorded, String)> {
    recorded(workspace)
        .into_iter()
        .filter_map(|r| {
            let now = model_stamp(workspace, &r.source);
            (now != r.stamp).then_some((r, now))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_go_and_strings_stay() {
        let text = "let a = \"// kept\"; // gone\nlet b = '\"'; /* gone /* nested */ */ let c = r#\"/* kept */\"#;";
        let stripped = strip_comments(text);
        assert!(stripped.contains("\"// kept\""));
        assert!(stripped.contains("r#\"/* kept */\"#"));
        assert!(stripped.contains("'\"'"));
        assert!(!stripped.contains("gone"));
    }

    #[test]
    fn a_comment_or_reformat_keeps_the_normal_form_and_code_does_not() {
        let code = "fn f(x: f64) -> f64 {\n    x * 2.0 // double\n}\n";
        let reformatted = "fn f(x: f64) -> f64 { /* twice */ x * 2.0 }";
        let changed = "fn f(x: f64) -> f64 { x * 3.0 }";
        assert_eq!(normalised(code), normalised(reformatted));
        assert_ne!(normalised(code), normalised(changed));
    }

    #[test]
    fn used_model_modules_are_found() {
        let text = "use crate::models::geometry::{declare, At};\nuse super::shapes;";
        assert_eq!(used_models(text), vec!["geometry", "shapes"]);
    }
}
