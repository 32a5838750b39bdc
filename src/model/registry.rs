//! Finding a generated model by name, or by family and variant (`complete` with 4 ramp shape
//! functions is `complete_4`).

use super::generated;
use super::{Functions, Model, ModelInfo, Visitor};
use crate::error::Error;

/// Every model's description, in registry order.
pub fn models() -> &'static [&'static ModelInfo] {
    generated::MODELS
}

/// The models whose model file changed after they were generated (`models/build.rs`).
const STALE: &str = launcher_models::STALE_MODELS;

/// A model, unless it is stale.
fn fresh(model: &'static ModelInfo) -> Result<&'static ModelInfo, Error> {
    if STALE.split(',').any(|s| s == model.name) {
        return Err(Error::usage(
            "model",
            format!(
                "`model` {}: generated/{}.rs is stale (its sources, {} or the derivation engine, changed since it was generated); regenerate it with `cargo run --release -p launcher-derive -- write` (or `-- write {}`)",
                model.name, model.name, model.source, model.name
            ),
        ));
    }
    Ok(model)
}

/// The description of a model by name.
pub fn info(name: &str) -> Result<&'static ModelInfo, Error> {
    models()
        .iter()
        .find(|m| m.name == name)
        .copied()
        .ok_or_else(|| unknown(name))
        .and_then(fresh)
}

/// The name of the model of a family with a given variant: `("complete", 4)` → `complete_4`.
pub fn resolve(family: &str, variant: Option<usize>) -> Result<&'static ModelInfo, Error> {
    let name = family.replace('-', "_");
    let in_family: Vec<&&ModelInfo> = models().iter().filter(|m| m.family == name).collect();
    if in_family.is_empty() {
        // A full name (`complete_4`) is fine too.
        return match variant {
            None => info(&name),
            Some(_) => Err(unknown(family)),
        };
    }
    let want = variant.unwrap_or(1);
    in_family
        .iter()
        .find(|m| m.variant == want)
        .map(|m| **m)
        .ok_or_else(|| {
            let have: Vec<String> = in_family.iter().map(|m| m.variant.to_string()).collect();
            Error::usage(
                "ramp_modes",
                format!(
                    "`ramp_modes` {want}: model {family} has no variant with {want} ramp shape functions (it has {})",
                    have.join(", ")
                ),
            )
        })
        .and_then(fresh)
}

/// Run a visitor with the model called `name`.
pub fn visit<V: Visitor>(name: &str, visitor: V) -> Result<V::Output, Error> {
    /// The generated registry's visitor, which knows the model's type, handing the runtime's
    /// visitor the model's functions: only this line is compiled once per model.
    struct Typed<V>(V);
    impl<V: Visitor> launcher_models::model::Visitor for Typed<V> {
        type Output = V::Output;
        fn visit<const N: usize, M: Model<N>>(self) -> Self::Output {
            self.0.visit(Functions::of::<M>())
        }
    }
    generated::visit(name, Typed(visitor)).ok_or_else(|| unknown(name))
}

fn unknown(name: &str) -> Error {
    // Each family once, in registry order (a family's variants need not be adjacent).
    let mut families: Vec<&str> = vec![];
    for m in models() {
        if !families.contains(&m.family) {
            families.push(m.family);
        }
    }
    Error::usage(
        "model",
        format!(
            "`model` {name}: unknown model; the models are {} (see `launcher models`)",
            families.join(", ")
        ),
    )
}

/// A model's function filling in its derived defaults.
pub fn derived_defaults(name: &str) -> Result<fn(&mut [f64], &[bool]), Error> {
    struct Defaults;
    impl Visitor for Defaults {
        type Output = fn(&mut [f64], &[bool]);
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            model.derived_defaults
        }
    }
    visit(name, Defaults)
}
