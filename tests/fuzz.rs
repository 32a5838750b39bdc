//! A seeded fuzz of the files a user gives: launcher files (keys, values, types, comments,
//! duplicates), thrust tables (headers, units, order, gaps, steps) and records for `identify`
//! (missing channels, gaps, NaN, decreasing time). Whatever the input: no panic, an exit code
//! of 0, 1 or 2, no NaN or infinity in what a successful run prints, and a refusal that names
//! what it is about (a key, a line, a column or the file). Bounded: a fixed number of cases
//! from fixed seeds, so that a failure is reproducible from its seed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// SplitMix64: a small, well-mixed stream, enough to draw inputs reproducibly.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    /// A number as a user might write it: plausible, zero, negative, tiny, huge or not one.
    fn number(&mut self, typical: f64) -> String {
        match self.below(10) {
            0 => "0".into(),
            1 => format!("{}", -typical),
            2 => format!("{:e}", typical * 1e-9),
            3 => format!("{:e}", typical * 1e12),
            4 => self
                .pick(&["nan", "inf", "-inf", "\"heavy\"", "true", "[1, 2]", "1e400"])
                .to_string(),
            _ => format!("{}", typical * (0.5 + (self.below(1000) as f64) / 1000.0)),
        }
    }
}

/// Keys of the reference launcher with a typical value each (and a few that are not keys).
const KEYS: &[(&str, f64)] = &[
    ("rocket_mass", 274.0),
    ("ramp_length", 6.3),
    ("ramp_support", 2.6),
    ("elevation_deg", 45.0),
    ("friction", 0.05),
    ("ground_stiffness", 3e7),
    ("girder_stiffness", 3e7),
    ("ramp_modulus", 2.1e11),
    ("pivot_x", -0.2),
    ("pivot_z", 1.5),
    ("turret_x", -0.5),
    ("cm_height", 1.0),
    ("support_a", 2.8),
    ("support_d", 2.4),
    ("gravity", 9.81),
    ("engines", 3.0),
    ("thrust_scale", 1.0),
    ("ground_damping", 5e4),
    ("rocket_weight", 3.0),
    ("ramp_lenght", 6.3),
];

fn launcher(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs")
}

fn folder() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("launcher-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What every run must satisfy; `names` are the words a refusal may name its subject by.
fn judge(what: &str, o: &Output, names: &[&str]) -> i32 {
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(!err.contains("panicked"), "{what}: panicked: {err}");
    let code = o.status.code();
    if std::env::var_os("FUZZ_SHOW").is_some() {
        eprintln!("--- {what}\n=> {code:?} {err}");
    }
    assert!(matches!(code, Some(0..=2)), "{what}: exit {code:?}: {err}");
    if code == Some(0) {
        for bad in ["NaN", "inf"] {
            let shown = out
                .split(|c: char| !c.is_alphanumeric())
                .any(|w| w == bad || w == "-inf" || w == "Infinity");
            assert!(!shown, "{what}: {bad} in the output:\n{out}");
        }
    } else {
        assert!(
            names.iter().any(|n| err.contains(n)),
            "{what}: the refusal names none of {names:?}: {err}"
        );
    }
    code.unwrap_or(-1)
}

/// The fuzz reached both sides: runs that succeeded and runs that were refused.
fn both_seen(codes: &[i32]) {
    let ok = codes.iter().filter(|&&c| c == 0).count();
    assert!(ok > 0 && ok < codes.len(), "exit codes {codes:?}");
    eprintln!("{ok} of {} ran, the rest refused", codes.len());
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn launcher_files_never_panic_and_refusals_name_the_key() {
    let dir = folder();
    let mut codes = vec![];
    for seed in 0..60u64 {
        let mut d = Draw(seed);
        let mut text = String::from("# a launcher file of the fuzz\n");
        let mut names: Vec<&str> = vec!["launcher.toml", "line"];
        for _ in 0..1 + d.below(5) {
            let (key, typical) = *d.pick(KEYS);
            names.push(key);
            let value = d.number(typical);
            text.push_str(&format!("{key} = {value}"));
            if d.chance(0.3) {
                text.push_str("  # a comment");
            }
            text.push('\n');
            if d.chance(0.1) {
                // The same key twice (TOML refuses it, by line).
                text.push_str(&format!("{key} = {value}\n"));
            }
        }
        if d.chance(0.1) {
            text.push_str("not toml at all = = \n");
        }
        let file = write(&dir, "launcher.toml", &text);
        let model = *d.pick(&["paper", "complete", "complete_2"]);
        let o = launcher(&[
            "simulate",
            "--model",
            model,
            "--json",
            "--config",
            file.to_str().unwrap(),
        ]);
        codes.push(judge(
            &format!("seed {seed}, {model}, file:\n{text}"),
            &o,
            &names,
        ));
    }
    both_seen(&codes);
}

#[test]
fn thrust_tables_never_panic_and_refusals_name_the_line_or_the_table() {
    let dir = folder();
    let mut codes = vec![];
    let headers = [
        "",
        "t,F\n",
        "t [ms],F [kN]\n",
        "t_s,thrust_n\n",
        "time,force\n",
        "t [min],F [N]\n",
        "t,F,G\n",
    ];
    for seed in 0..60u64 {
        let mut d = Draw(1000 + seed);
        let header = *d.pick(&headers);
        let ms = header.contains("ms");
        let kn = header.contains("kN");
        let mut text = header.to_string();
        let mut t = if d.chance(0.3) { 0.05 } else { 0.0 };
        for _ in 0..d.below(8) {
            let f = match d.below(6) {
                0 => 0.0,
                1 => -1000.0,
                2 => 30.0,
                _ => 20000.0 + d.below(40000) as f64,
            };
            let (tt, ff) = (if ms { t * 1e3 } else { t }, if kn { f * 1e-3 } else { f });
            match d.below(12) {
                0 => text.push_str(&format!("{tt},\n")),
                1 => text.push_str(&format!("{tt};{ff}\n")),
                2 => text.push('\n'),
                3 => text.push_str(&format!("{tt},{ff},1\n")),
                _ => text.push_str(&format!("{tt},{ff}\n")),
            }
            // Steps forward, a step of thrust (same time), or back in time.
            t += match d.below(8) {
                0 => 0.0,
                1 => -0.02,
                _ => 0.01 + 0.1 * d.below(4) as f64,
            };
        }
        let file = write(&dir, "thrust.csv", &text);
        let o = launcher(&[
            "simulate",
            "--json",
            "--thrust-table",
            file.to_str().unwrap(),
        ]);
        let names = ["thrust.csv", "line", "thrust", "rocket"];
        codes.push(judge(&format!("seed {seed}, table:\n{text}"), &o, &names));
    }
    both_seen(&codes);
}

#[test]
fn records_never_panic_and_refusals_name_the_column_or_the_record() {
    let dir = folder();
    let mut codes = vec![];
    for seed in 0..40u64 {
        let mut d = Draw(2000 + seed);
        let channels = 1 + d.below(3);
        let mut text = String::from("t_s");
        for c in 0..channels {
            text.push_str(&format!(",c{c} [m]"));
        }
        if d.chance(0.1) {
            text = String::from("time,c0");
        }
        text.push('\n');
        // One defect a record, at one row, or none (half the records are clean).
        let n = if d.chance(0.1) {
            d.below(30)
        } else {
            200 + d.below(600)
        };
        let defect = if d.chance(0.5) { 0 } else { 1 + d.below(5) };
        let at = d.below(n.max(1));
        let mut t = 0.0f64;
        for k in 0..n {
            t += match (defect, k == at) {
                (1, true) => -1e-3,
                (2, true) => 5e-3,
                _ => 1e-3,
            };
            text.push_str(&format!("{t}"));
            for c in 0..channels {
                let w = 2.0 * std::f64::consts::PI * (3.0 + 4.0 * c as f64);
                let v = (-0.1 * t).exp() * (w * t).cos();
                match (defect, k == at) {
                    (3, true) => text.push_str(",NaN"),
                    (4, true) => text.push(','),
                    (5, true) => text.push_str(",abc"),
                    _ => text.push_str(&format!(",{v}")),
                }
            }
            text.push('\n');
        }
        let file = write(&dir, "record.csv", &text);
        let path = file.to_str().unwrap();
        let o = launcher(&["identify", "--data", path, "--json"]);
        let names = ["record", "t_s", "line", "column", "channel", "samples"];
        codes.push(judge(&format!("seed {seed}: identify"), &o, &names));
    }
    both_seen(&codes);
}
