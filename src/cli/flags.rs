//! The library names its settings as `rtol`, `t_max`, `output_step` (what Python calls them
//! too); the command line shows each as its flag, `--rtol`, `--t-max`, `--output-step`. One
//! place turns the one into the other: the flags are clap's own, so a renamed flag cannot be
//! missed.

use std::collections::BTreeSet;

use clap::CommandFactory;

use super::args::Cli;

/// Every long flag of every command, without its dashes.
fn long_flags() -> BTreeSet<String> {
    let command = Cli::command();
    let mut flags = BTreeSet::new();
    let mut add = |c: &clap::Command| {
        for a in c.get_arguments() {
            if let Some(long) = a.get_long() {
                flags.insert(long.to_string());
            }
        }
    };
    add(&command);
    for sub in command.get_subcommands() {
        add(sub);
    }
    flags
}

/// The flag of a setting's name (`t_max` → `--t-max`), if the command line has it.
pub fn flag(name: &str) -> Option<String> {
    let dashed = name.replace('_', "-");
    long_flags()
        .contains(&dashed)
        .then(|| format!("--{dashed}"))
}

/// A library message for the command line: each `setting` in backticks that is a flag
/// becomes that flag; other quoted words stay as they are.
pub fn present(text: &str) -> String {
    let flags = long_flags();
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find('`') {
        let after = &rest[start + 1..];
        let Some(end) = after.find('`') else {
            break;
        };
        let name = &after[..end];
        let dashed = name.replace('_', "-");
        out.push_str(&rest[..start]);
        if !name.is_empty() && flags.contains(&dashed) {
            out.push_str("--");
            out.push_str(&dashed);
        } else {
            out.push_str(&rest[start..start + end + 2]);
        }
        rest = &after[end + 1..];
    }
    out.push_str(rest);
    out
}
