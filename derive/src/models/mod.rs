//! The models this project derives. Each is one file; adding a model is adding a file and an
//! entry to [`all`].

pub mod complete;
pub mod geometry;
pub mod one_dof;
pub mod paper;
pub mod spatial;

use crate::model::Model;
use geometry::Layout;

/// A model file's entry point.
pub type Statement = Box<dyn Fn() -> Result<Model, String> + Send + Sync>;

/// One model to derive: known by name and file before it is stated, so that a model whose
/// sources did not change is not derived again (its stamp covers `source` and what it uses).
pub struct Entry {
    /// The model's name; the statement must give a model of this name.
    pub name: String,
    /// The model file, relative to the workspace root.
    pub source: &'static str,
    /// States the model.
    pub statement: Statement,
}

impl Entry {
    fn new(
        name: impl Into<String>,
        source: &'static str,
        statement: impl Fn() -> Result<Model, String> + Send + Sync + 'static,
    ) -> Entry {
        Entry {
            name: name.into(),
            source,
            statement: Box::new(statement),
        }
    }
}

/// Every model, in the order of the registry.
pub fn all() -> Vec<Entry> {
    const PAPER: &str = "derive/src/models/paper.rs";
    const COMPLETE: &str = "derive/src/models/complete.rs";
    const ONE_DOF: &str = "derive/src/models/one_dof.rs";
    const SPATIAL: &str = "derive/src/models/spatial.rs";
    let mut models = vec![Entry::new("paper", PAPER, paper::model)];
    // The complete model with 1 to 6 ramp shape functions, with and without the rocket.
    for rocket in [true, false] {
        for ramp_modes in 1..=6 {
            let layout = Layout {
                rocket,
                ramp_modes,
                rocket_symbols: true,
            };
            models.push(Entry::new(complete::name(layout), COMPLETE, move || {
                complete::model(layout)
            }));
        }
    }
    models.push(Entry::new("one_dof", ONE_DOF, one_dof::model));
    // The launcher in space with one and with four shape functions in each plane, and the
    // launcher between rockets of each (for salvos).
    for ramp_modes in [1, 4] {
        for rocket in [true, false] {
            models.push(Entry::new(
                spatial::name(ramp_modes, rocket),
                SPATIAL,
                move || spatial::model(ramp_modes, rocket),
            ));
        }
    }
    models
}

/// The models called `names` (every model if none), in registry order; an unknown name is
/// refused with the list of known ones.
pub fn select(names: &[String]) -> Result<Vec<Entry>, String> {
    let entries = all();
    if let Some(unknown) = names
        .iter()
        .find(|n| !entries.iter().any(|e| &e.name == *n))
    {
        let known: Vec<&str> = entries.iter().map(|e| e.name.as_str()).collect();
        return Err(format!(
            "unknown model {unknown}; the models are {}",
            known.join(", ")
        ));
    }
    Ok(entries
        .into_iter()
        .filter(|e| names.is_empty() || names.contains(&e.name))
        .collect())
}
