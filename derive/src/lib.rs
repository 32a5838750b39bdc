//! Build-time derivation of equations of motion: models stated with symbolica, Lagrange's
//! equations applied symbolically, and the result emitted as Rust into `generated/`.
//!
//! Everything here runs symbolica; nothing here is a dependency of the runtime. symbolica
//! allows one thread per user at a time: [`with_symbolica`] serialises this crate's own use.

// Index loops read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod codegen;
pub mod emit;
pub mod integrate;
pub mod lagrange;
pub mod listing;
pub mod model;
pub mod models;
pub mod stamp;
pub mod stats;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The command that regenerates `generated/`.
pub const REGENERATE: &str = "cargo run --release -p launcher-derive -- write";

/// The files generated for one model, by file name, with the derivation's diagnostics.
pub struct Generated {
    /// The model's name.
    pub name: String,
    /// Its number of coordinates.
    pub coordinates: usize,
    /// (file name in `generated/`, content).
    pub files: Vec<(String, String)>,
    /// The optimised instruction lists (snapshot layer 2).
    pub instructions: String,
    /// The plain-text listing (snapshot layer 1).
    pub listing: String,
    /// Operation counts per emitted function.
    pub costs: Vec<(String, emit::Cost)>,
    /// Whether every claimed coincidence holds.
    pub coincidences: Vec<(String, bool)>,
    /// Wall time of stating the model and deriving its terms [s].
    pub derive_seconds: f64,
    /// Wall time of emitting and listing it [s].
    pub emit_seconds: f64,
}

/// The workspace root (the parent of this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("derive/ has a parent")
        .to_path_buf()
}

/// The files `generate` writes for a model, by name: code, listing, LaTeX, derivatives.
pub fn model_file_names(name: &str) -> [String; 4] {
    [
        format!("{name}.rs"),
        format!("{name}.txt"),
        format!("{name}.tex"),
        format!("{name}.derivatives.txt"),
    ]
}

/// Derive, emit and list one model.
pub fn generate(entry: &models::Entry) -> Result<Generated, String> {
    let start = std::time::Instant::now();
    let mut model = (entry.statement)()?;
    if model.name != entry.name || model.source_file != entry.source {
        return Err(format!(
            "the entry {} ({}) states the model {} ({}): fix derive/src/models/mod.rs",
            entry.name, entry.source, model.name, model.source_file
        ));
    }
    if model.sensitivities {
        model
            .declare_parameter_motions()
            .map_err(|e| format!("{}: {e}", model.name))?;
    }
    let derived = lagrange::derive(&model).map_err(|e| format!("{}: {e}", model.name))?;
    for c in &derived.coincidences {
        if !c.coincides() {
            // Both regimes would have to be emitted with a runtime switch; no model needs it yet.
            return Err(format!(
                "{}: the regimes {} and {} differ ({}); emitting both is not implemented",
                c.label,
                c.conditions.0,
                c.conditions.1,
                listing::text(&c.difference)
            ));
        }
    }
    let derive_seconds = start.elapsed().as_secs_f64();
    if std::env::var_os("LAUNCHER_DERIVE_VERBOSE").is_some() {
        eprintln!("{}: derived in {derive_seconds:.2} s", model.name);
    }
    let (emitted, prepared) = codegen::emit_all(&model, &derived)?;
    let header = format!(
        "{}\nGenerated from {} by `{REGENERATE}`. Do not edit.",
        model.title, model.source_file
    );
    let listing = listing::text_listing(&model, &derived, &emitted, &header);
    let latex = listing::latex_listing(&model, &derived, &emitted, &header);
    let derivatives = listing::derivatives_listing(&model, &derived, &header);
    let code = codegen::module(&model, &emitted, &prepared, REGENERATE)?;
    let name = model.name.clone();
    let [rs, txt, tex, der] = model_file_names(&name);
    Ok(Generated {
        coordinates: model.coordinates.len(),
        files: vec![
            (rs, code),
            (txt, listing.clone()),
            (tex, latex),
            (der, derivatives),
        ],
        instructions: listing::instructions(&emitted),
        listing,
        costs: emitted
            .iter()
            .map(|e| (e.name.clone(), e.cost.clone()))
            .collect(),
        coincidences: derived
            .coincidences
            .iter()
            .map(|c| (c.label.clone(), c.coincides()))
            .collect(),
        derive_seconds,
        emit_seconds: start.elapsed().as_secs_f64() - derive_seconds,
        name,
    })
}

/// What a derivation run produced: the models it derived, and the registry `mod.rs` and
/// `STAMP` for every model (derived now or kept from an earlier run).
pub struct Output {
    /// Each derived model's files and diagnostics.
    pub models: Vec<Generated>,
    /// (file name, content) of the registry and the stamps.
    pub shared: Vec<(String, String)>,
    /// Every file a model produces, derived now or kept.
    pub produced: Vec<String>,
}

impl Output {
    /// Every (file name, content) pair of this run.
    pub fn files(&self) -> impl Iterator<Item = &(String, String)> {
        self.models
            .iter()
            .flat_map(|g| &g.files)
            .chain(&self.shared)
    }
}

/// Derive one model in a process of its own, started from the `launcher-derive` binary `exe`
/// (`exe one NAME DIR` writes what `write_one` writes, read back here): nothing of one
/// derivation (the order symbols were first registered in, which orders printed terms) reaches
/// another, so the same sources give the same bytes whatever else is derived. The calling
/// process must not hold symbolica meanwhile.
pub fn generate_in_own_process(exe: &Path, entry: &models::Entry) -> Result<Generated, String> {
    let dir = workspace_root().join("target/derive-one").join(&entry.name);
    let _ = std::fs::remove_dir_all(&dir);
    let out = std::process::Command::new(exe)
        .arg("one")
        .arg(&entry.name)
        .arg(&dir)
        .env("SYMBOLICA_HIDE_BANNER", "1")
        .output()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{}: {}",
            entry.name,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let read = |f: &str| {
        std::fs::read_to_string(dir.join(f)).map_err(|e| format!("{}: {f}: {e}", entry.name))
    };
    let mut g = Generated {
        name: entry.name.clone(),
        coordinates: 0,
        files: vec![],
        instructions: read("instructions")?,
        listing: String::new(),
        costs: vec![],
        coincidences: vec![],
        derive_seconds: 0.0,
        emit_seconds: 0.0,
    };
    for f in model_file_names(&entry.name) {
        let content = read(&f)?;
        g.files.push((f, content));
    }
    g.listing = g.files[1].1.clone();
    for line in read("meta")?.lines() {
        let (key, value) = line.split_once(' ').unwrap_or((line, ""));
        let bad = || format!("{}: bad meta line {line:?}", entry.name);
        match key {
            "coordinates" => g.coordinates = value.parse().map_err(|_| bad())?,
            "derive_seconds" => g.derive_seconds = value.parse().map_err(|_| bad())?,
            "emit_seconds" => g.emit_seconds = value.parse().map_err(|_| bad())?,
            "coincides" | "differs" => g.coincidences.push((value.to_string(), key == "coincides")),
            _ => return Err(bad()),
        }
    }
    Ok(g)
}

/// Write what `generate_in_own_process` reads: a model's files, instructions and metadata.
pub fn write_one(g: &Generated, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let mut meta = format!(
        "coordinates {}\nderive_seconds {}\nemit_seconds {}\n",
        g.coordinates, g.derive_seconds, g.emit_seconds
    );
    for (label, same) in &g.coincidences {
        meta.push_str(&format!(
            "{} {label}\n",
            if *same { "coincides" } else { "differs" }
        ));
    }
    let mut files = g.files.clone();
    files.push(("instructions".into(), g.instructions.clone()));
    files.push(("meta".into(), meta));
    for (f, content) in files {
        std::fs::write(dir.join(&f), content).map_err(|e| format!("{f}: {e}"))?;
    }
    Ok(())
}

/// Which models to derive.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Selection {
    /// Every model (the freshness test, `-- check`, `-- write --all`).
    All,
    /// The models whose stamp or files do not match `generated/` (`-- write`).
    Stale,
    /// These models, whatever their stamps (`-- write complete_4`): the others keep their
    /// recorded stamps, so a model left stale stays marked stale.
    Named(Vec<String>),
}

/// Derive the selected models, and the registry and stamps of all of them.
/// Each is derived in a process of its own (`generate_in_own_process`), one at a time.
pub fn generate_models(selection: Selection, exe: &Path) -> Result<Output, String> {
    let root = workspace_root();
    let recorded = stamp::recorded(&root);
    if let Selection::Named(names) = &selection {
        models::select(names)?;
    }
    let entries = models::all();
    let mut models = vec![];
    let mut stamps = vec![];
    let mut produced = vec![];
    for entry in &entries {
        let now = stamp::model_stamp(&root, entry.source);
        let on_disk = model_file_names(&entry.name)
            .iter()
            .all(|f| root.join("generated").join(f).is_file());
        let record = recorded
            .iter()
            .find(|r| r.name == entry.name && r.source == entry.source)
            .filter(|_| on_disk);
        let derive = match (&selection, record) {
            (_, None) | (Selection::All, _) => true,
            (Selection::Stale, Some(r)) => r.stamp != now,
            (Selection::Named(names), Some(_)) => names.contains(&entry.name),
        };
        let stamp = match record {
            Some(r) if !derive => r.clone(),
            _ => {
                let g = generate_in_own_process(exe, entry)?;
                let coordinates = g.coordinates;
                models.push(g);
                stamp::Recorded {
                    name: entry.name.clone(),
                    coordinates,
                    source: entry.source.to_string(),
                    stamp: now,
                }
            }
        };
        produced.extend(model_file_names(&entry.name));
        stamps.push(stamp);
    }
    let names: Vec<(String, usize)> = stamps
        .iter()
        .map(|r| (r.name.clone(), r.coordinates))
        .collect();
    let shared = vec![
        ("mod.rs".to_string(), codegen::registry(&names, REGENERATE)?),
        (stamp::STAMP_FILE.to_string(), stamp::stamp_file(&stamps)),
    ];
    produced.extend(shared.iter().map(|(f, _)| f.clone()));
    Ok(Output {
        models,
        shared,
        produced,
    })
}

/// Derive every model, each in a process of its own started from `exe`.
pub fn generate_all(exe: &Path) -> Result<Output, String> {
    generate_models(Selection::All, exe)
}

static SYMBOLICA: Mutex<()> = Mutex::new(());

/// Run symbolica work so that no two pieces of this process's work overlap: an in-process
/// mutex, then a lock file the project owns (against a second process of ours), and the work
/// on one scoped thread joined before both are released. It serialises the project's own use
/// of symbolica; it does not lift symbolica's licence limit, which stays one thread per user.
pub fn with_symbolica<T: Send>(work: impl FnOnce() -> T + Send) -> T {
    let _guard = SYMBOLICA.lock().unwrap_or_else(|e| e.into_inner());
    let dir = workspace_root().join("target");
    let _ = std::fs::create_dir_all(&dir);
    let file = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.join("symbolica.lock"));
    if let Ok(f) = &file {
        let _ = f.lock();
    }
    // Symbolica recurses deeply on large expressions: give the thread a large stack.
    let result = std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(512 << 20)
            .spawn_scoped(s, work)
            .expect("spawn the symbolica thread")
            .join()
    });
    if let Ok(f) = &file {
        let _ = f.unlock();
    }
    match result {
        Ok(v) => v,
        Err(panic) => std::panic::resume_unwind(panic),
    }
}
