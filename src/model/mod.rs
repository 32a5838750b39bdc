//! The interface every generated model implements, and the registry of the generated models.
//!
//! A model is one module of `generated/` (emitted by `derive/` from a model file): its
//! description ([`ModelInfo`]: coordinates, parameters with units, defaults and ranges,
//! inputs, outputs) and its equations ([`Model`]: M(q) q̈ = f(q, q̇, u), energies, stiffness,
//! damping, outputs and the Jacobians for sensitivities), generic over the scalar type.
//! The runtime reaches a model by name through [`registry`]; nothing in `src/` names one.

pub mod dynamic;
mod equations;
mod info;
mod real;
pub mod registry;

pub use equations::{Model, MAX_INPUTS};
pub use info::*;
pub use real::Real;

/// The generated models (`generated/mod.rs`): `MODELS` and `visit`.
#[path = "../../generated/mod.rs"]
#[rustfmt::skip]
pub mod generated;

/// Something to do with a model whose type is known only by name: the registry calls
/// `visit` with the concrete model.
pub trait Visitor {
    /// What it returns.
    type Output;
    /// Do it with model `M` of `N` coordinates.
    fn visit<const N: usize, M: Model<N>>(self) -> Self::Output;
}
