//! The interface every generated model implements: its description ([`ModelInfo`]:
//! coordinates, parameters with units, defaults and ranges, inputs, outputs) and its equations
//! ([`Model`]: M(q) q̈ = f(q, q̇, u), energies, stiffness, damping, outputs and the Jacobians
//! for sensitivities). The generated code names it `crate::model`.

mod equations;
mod functions;
mod info;
mod real;

pub use equations::{Model, Prepared, MAX_INPUTS};
pub use functions::Functions;
pub use info::*;
pub use real::Real;

/// Something to do with a model whose type is known only by name: the registry calls
/// `visit` with the concrete model.
pub trait Visitor {
    /// What it returns.
    type Output;
    /// Do it with model `M` of `N` coordinates.
    fn visit<const N: usize, M: Model<N>>(self) -> Self::Output;
}
