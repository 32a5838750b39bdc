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

/// The generated models (`generated/mod.rs`, compiled in the `launcher-models` crate):
/// `MODELS` and `visit`.
pub use launcher_models::generated;
