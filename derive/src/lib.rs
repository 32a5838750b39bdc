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

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The command that regenerates `generated/`.
pub const REGENERATE: &str = "cargo run -p launcher-derive -- write";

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

/// Derive, emit and list one model.
pub fn generate(statement: models::Statement) -> Result<Generated, String> {
    let start = std::time::Instant::now();
    let model = statement()?;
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
    Ok(Generated {
        coordinates: model.coordinates.len(),
        files: vec![
            (format!("{name}.rs"), code),
            (format!("{name}.txt"), listing.clone()),
            (format!("{name}.tex"), latex),
            (format!("{name}.derivatives.txt"), derivatives),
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

/// Every generated file: each model's, the registry `mod.rs` and the `STAMP` of the sources.
pub struct Output {
    /// Each model's files and diagnostics.
    pub models: Vec<Generated>,
    /// (file name, content) of the registry and the stamp.
    pub shared: Vec<(String, String)>,
}

impl Output {
    /// Every (file name, content) pair.
    pub fn files(&self) -> impl Iterator<Item = &(String, String)> {
        self.models
            .iter()
            .flat_map(|g| &g.files)
            .chain(&self.shared)
    }
}

/// Generate every model with the current sources' stamp.
pub fn generate_all() -> Result<Output, String> {
    let models = models::all()
        .into_iter()
        .map(generate)
        .collect::<Result<Vec<_>, _>>()?;
    let names: Vec<(String, usize)> = models
        .iter()
        .map(|g| (g.name.clone(), g.coordinates))
        .collect();
    let stamp = stamp::stamp(&workspace_root());
    let shared = vec![
        ("mod.rs".to_string(), codegen::registry(&names, REGENERATE)?),
        (stamp::STAMP_FILE.to_string(), format!("{stamp}\n")),
    ];
    Ok(Output { models, shared })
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
