//! The interface every generated model implements, and the registry of the generated models.
//!
//! A model is one module of `generated/` (emitted by `derive/` from a model file): its
//! description ([`ModelInfo`]: coordinates, parameters with units, defaults and ranges,
//! inputs, outputs) and its equations ([`Model`]: M(q) q̈ = f(q, q̇, u), energies, stiffness,
//! damping, outputs and the Jacobians for sensitivities), generic over the scalar type.
//! The runtime reaches a model by name through [`registry`]; nothing in `src/` names one.

pub mod dynamic;
mod real;
pub mod registry;

pub use real::Real;

/// The generated models (`generated/mod.rs`): `MODELS` and `visit`.
#[path = "../../generated/mod.rs"]
#[rustfmt::skip]
pub mod generated;

/// How many input slots a call carries; a model reads the first of them.
pub const MAX_INPUTS: usize = 8;

/// A bound of a parameter's admissible range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No bound.
    None,
    /// The value must be beyond this number, which is excluded.
    Exclusive(f64),
    /// The value may reach this number.
    Inclusive(f64),
    /// The value must be below another parameter's value.
    Key(&'static str),
}

/// Where a parameter's value comes from when the user gives none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Default {
    /// The reference design's value.
    Value(f64),
    /// Derived from other parameters; the formula, for people.
    Derived(&'static str),
}

/// A generalised coordinate.
#[derive(Debug)]
pub struct CoordinateInfo {
    /// Its key (`xi0`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit.
    pub unit: &'static str,
}

/// A parameter of a model.
#[derive(Debug)]
pub struct ParameterInfo {
    /// The key users set.
    pub key: &'static str,
    /// Its symbol in the derived equations.
    pub symbol: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit (`-` for none).
    pub unit: &'static str,
    /// Its reference value or derivation.
    pub default: Default,
    /// Whether the reference value is an assumption (the source gives none).
    pub assumed: bool,
    /// Lower bound.
    pub min: Bound,
    /// Upper bound.
    pub max: Bound,
}

/// A time-varying input of a model.
#[derive(Debug)]
pub struct InputInfo {
    /// Its key (`thrust`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its value when the runtime does not set it.
    pub default: f64,
}

/// A named output of the state.
#[derive(Debug)]
pub struct OutputInfo {
    /// Its key (`ground_compression_a`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit.
    pub unit: &'static str,
}

/// A stated term of an energy or of the dissipation function.
#[derive(Debug)]
pub struct TermInfo {
    /// `kinetic`, `potential` or `dissipation`.
    pub kind: &'static str,
    /// Its label (`Ep1`).
    pub label: &'static str,
    /// Where it comes from (`paper (6)`).
    pub source: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// What a model is.
#[derive(Debug)]
pub struct ModelInfo {
    /// Its name (`complete_4`).
    pub name: &'static str,
    /// Its family (`complete`).
    pub family: &'static str,
    /// Its variant within the family (the number of ramp shape functions).
    pub variant: usize,
    /// One line for people.
    pub title: &'static str,
    /// The model file it was derived from.
    pub source: &'static str,
    /// Its coordinates, in order.
    pub coordinates: &'static [CoordinateInfo],
    /// Its parameters, in the order `Model::prepare` takes them.
    pub parameters: &'static [ParameterInfo],
    /// Its inputs, in the order of the input slots.
    pub inputs: &'static [InputInfo],
    /// Its outputs, in order; `Model::outputs` gives them, then their rates.
    pub outputs: &'static [OutputInfo],
    /// Its stated energy and dissipation terms, in the order of `Model::terms`.
    pub terms: &'static [TermInfo],
    /// Whether the Jacobians for sensitivities were derived.
    pub sensitivities: bool,
    /// The plain-text listing of every derived term.
    pub listing: &'static str,
}

/// Models are equal when they are the same model.
impl PartialEq for ModelInfo {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl ModelInfo {
    /// The index of a coordinate by key.
    pub fn coordinate(&self, key: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.key == key)
    }
    /// The index of a parameter by key.
    pub fn parameter(&self, key: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.key == key)
    }
    /// The index of an input by key.
    pub fn input(&self, key: &str) -> Option<usize> {
        self.inputs.iter().position(|u| u.key == key)
    }
    /// The index of an output by key.
    pub fn output(&self, key: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o.key == key)
    }
}

/// The equations of a model with N coordinates, generic over the scalar type.
///
/// Inputs are `MAX_INPUTS` slots, the model reading the first `INFO.inputs.len()`; outputs
/// written to slices are `INFO.outputs.len()` values then their rates; Jacobians are
/// row-major by equation.
pub trait Model<const N: usize>: Copy + Send + Sync + 'static + std::default::Default {
    /// What the model is.
    const INFO: &'static ModelInfo;
    /// The parameters and every value of the parameters alone, computed once per launch.
    type Prepared<T: Real>: Clone + Copy + Send + Sync + std::fmt::Debug;
    /// Prepare a launch from the parameters in the order of `INFO.parameters`.
    fn prepare<T: Real>(p: &[T]) -> Self::Prepared<T>;
    /// M(q) and f(q, q̇, u), with M q̈ = f.
    fn dynamics<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
    ) -> ([[T; N]; N], [T; N]);
    /// Kinetic energy T, potential energy V and the Rayleigh dissipation function D.
    fn energies<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
    ) -> [T; 3];
    /// Each stated term of T, V and D, in the order of `INFO.terms`.
    fn terms<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// The generalised forces of the point forces (dissipation excluded).
    fn forces<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
    ) -> [T; N];
    /// K = ∂²V/∂q².
    fn stiffness<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
    ) -> [[T; N]; N];
    /// C = ∂²D/∂q̇².
    fn damping<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
    ) -> [[T; N]; N];
    /// The named outputs, then their rates.
    fn outputs<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// ∂r/∂q and ∂r/∂q̇ of the residual r = f − M a.
    fn jacobians<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        a: &[T; N],
    ) -> ([[T; N]; N], [[T; N]; N]);
    /// ∂r/∂u, N rows of `INFO.inputs.len()`.
    fn input_jacobian<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        a: &[T; N],
        out: &mut [T],
    );
    /// ∂r/∂p, N rows of `INFO.parameters.len()`.
    fn parameter_jacobian<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        a: &[T; N],
        out: &mut [T],
    );
    /// ∂o/∂q then ∂o/∂q̇ (2N columns), a row per output then per output rate.
    fn output_jacobian<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// ∂o/∂p (`INFO.parameters.len()` columns), a row per output then per output rate.
    fn output_parameter_jacobian<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// Fill in the derived defaults of the parameters not `given`.
    fn derived_defaults(p: &mut [f64], given: &[bool]);
    /// ∂(derived default)/∂(parameter), a row per derived parameter.
    fn default_jacobian(p: &[f64], out: &mut [f64]);
    /// The largest |q_i| of the model's small-motion assumptions (negative: none).
    fn small_motion(p: &[f64], out: &mut [f64]);
}

/// Something to do with a model whose type is known only by name: the registry calls
/// `visit` with the concrete model.
pub trait Visitor {
    /// What it returns.
    type Output;
    /// Do it with model `M` of `N` coordinates.
    fn visit<const N: usize, M: Model<N>>(self) -> Self::Output;
}
