//! The code's layers, checked on its sources: the command line's flags are the command line's
//! own. The library names a setting as `rtol` or `t_max` (what Python calls it too), and only
//! `src/cli/` and `src/main.rs` turn it into `--rtol` or `--t-max` (`cli::flags::present`).

use std::path::Path;

fn sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn nothing_below_the_command_line_names_a_flag() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = vec![];
    sources(&root.join("src"), &mut files);
    let mut found = vec![];
    for file in &files {
        let relative = file.strip_prefix(root).unwrap();
        if relative.starts_with("src/cli") || relative == Path::new("src/main.rs") {
            continue;
        }
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.trim_start();
            // Comments may say what a user types; a cargo command line is not ours.
            if code.starts_with("//") || line.contains("cargo ") {
                continue;
            }
            let bytes = line.as_bytes();
            let flag = (0..bytes.len().saturating_sub(2)).any(|i| {
                bytes[i] == b'-'
                    && bytes[i + 1] == b'-'
                    && bytes[i + 2].is_ascii_lowercase()
                    && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric() && bytes[i - 1] != b'-')
            });
            if flag {
                found.push(format!("{}:{}: {}", relative.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "flags named below src/cli/ (name the setting in backticks, `t_max`, instead):\n{}",
        found.join("\n")
    );
}

/// The generated code carries the names the model statement gives: each output and each
/// observed quantity is bound by its key (and its rate as `rate_of_KEY`) before it is
/// returned, not only listed by index in the doc.
#[test]
fn the_generated_code_names_each_output_and_load_by_its_key() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for info in launcher::model::registry::models() {
        let path = root.join("generated").join(format!("{}.rs", info.name));
        let text = std::fs::read_to_string(&path).unwrap();
        let keys = info
            .outputs
            .iter()
            .map(|o| o.key)
            .chain(info.observed.iter().map(|o| o.key));
        for key in keys {
            for name in [key.to_string(), format!("rate_of_{key}")] {
                assert!(
                    text.contains(&format!("    let {name} = ")),
                    "{}: `{name}` is not bound by name",
                    path.display()
                );
            }
        }
    }
}
