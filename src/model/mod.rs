//! The interface every generated model implements, and the registry of the generated models.
//!
//! A model is one module of `generated/` (emitted by `derive/` from a model file): its
//! description ([`ModelInfo`]: coordinates, parameters with units, defaults and ranges,
//! inputs, outputs) and its equations ([`Model`]: M(q) q̈ = f(q, q̇, u), energies, stiffness,
//! damping, outputs and the Jacobians for sensitivities). Both live in the `launcher-models`
//! crate (`models/`), which compiles the generated code apart from the runtime.
//! The runtime reaches a model by name through [`registry`]; nothing in `src/` names one.

pub mod dynamic;
pub mod registry;

pub use launcher_models::model::*;

/// Something to do with a model known by name: [`registry::visit`] hands it the model's
/// functions. Generic over the number of coordinates only, so that what it does is compiled
/// once per number of coordinates, not once per model (several models share one). It
/// shadows the generated registry's `Visitor`, which is generic over the model's type.
pub trait Visitor {
    /// What it returns.
    type Output;
    /// Do it with a model of `N` coordinates.
    fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output;
}

/// The generated models (`generated/mod.rs`, compiled in the `launcher-models` crate):
/// `MODELS` and `visit`.
pub use launcher_models::generated;
