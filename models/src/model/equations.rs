//! The equations every generated model implements, at `f64`. Uses only `std` and its sibling
//! modules (see `real.rs`).

use std::any::Any;

use super::ModelInfo;

/// How many input slots a call carries; a model reads the first of them.
pub const MAX_INPUTS: usize = 8;

/// A model's parameters and every value of the parameters alone, computed once per launch
/// ([`Model::prepare`]) and handed back to each of its equations.
///
/// Opaque on purpose: its holder's code does not depend on what a model prepares (each
/// model's own `Prepared` struct, whose fields change whenever its equations are
/// regenerated), so a regenerated model recompiles the models crate and not the runtime.
pub struct Prepared(Box<dyn Any + Send + Sync>);

impl Prepared {
    /// Wrap a model's own prepared values.
    pub fn new<P: Any + Send + Sync>(values: P) -> Self {
        Prepared(Box::new(values))
    }

    /// The model's own prepared values. Panics if they are another model's: the runtime
    /// hands a model only what that model prepared.
    pub fn get<P: Any>(&self) -> &P {
        self.0
            .downcast_ref()
            .expect("prepared parameters handed to the model that prepared them")
    }
}

impl std::fmt::Debug for Prepared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Prepared { .. }")
    }
}

/// The equations of a model with N coordinates, at `f64`.
///
/// These are the entry points a generated model exports ready-made: not generic, so that a
/// crate that calls them links the code the models crate compiled instead of compiling it
/// again (generic code is instantiated in the crate that uses it). The generated functions
/// behind them are generic over [`super::Real`], so another scalar can be added to the
/// models crate without touching the generated files.
///
/// Inputs are `MAX_INPUTS` slots, the model reading the first `INFO.inputs.len()`; outputs
/// written to slices are `INFO.outputs.len()` values then their rates; Jacobians are
/// row-major by equation.
pub trait Model<const N: usize>: Copy + Send + Sync + 'static + std::default::Default {
    /// What the model is.
    const INFO: &'static ModelInfo;
    /// Prepare a launch from the parameters in the order of `INFO.parameters`.
    fn prepare(p: &[f64]) -> Prepared;
    /// M(q) and f(q, q̇, u), with M q̈ = f.
    fn dynamics(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
    ) -> ([[f64; N]; N], [f64; N]);
    /// Kinetic energy T, potential energy V and the Rayleigh dissipation function D.
    fn energies(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [f64; 3];
    /// Each stated term of T, V and D, in the order of `INFO.terms`.
    fn terms(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]);
    /// The generalised forces of the point forces (dissipation excluded).
    fn forces(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [f64; N];
    /// K = ∂²V/∂q².
    fn stiffness(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
    ) -> [[f64; N]; N];
    /// C = ∂²D/∂q̇².
    fn damping(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [[f64; N]; N];
    /// The named outputs, then their rates.
    fn outputs(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]);
    /// The observed quantities (loads), in the order of `INFO.observed`.
    fn observed(pre: &Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]);
    /// The observed quantities' rates, which read the accelerations `a`.
    fn observed_rates(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
        out: &mut [f64],
    );
    /// The quantities that read the accelerations `a`, in the order of `INFO.accelerated`.
    fn accelerated(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
        out: &mut [f64],
    );
    /// Every field's values at its stations, field after field (`INFO.fields`), which may
    /// read the accelerations `a`.
    fn field_values(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
        out: &mut [f64],
    );
    /// The positions of the stations, from the parameters.
    fn field_positions(p: &[f64], out: &mut [f64]);
    /// ∂r/∂q and ∂r/∂q̇ of the residual r = f − M a.
    fn jacobians(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N]);
    /// ∂r/∂u, N rows of `INFO.inputs.len()`.
    fn input_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
        out: &mut [f64],
    );
    /// ∂r/∂p, N rows of `INFO.parameters.len()`.
    fn parameter_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        a: &[f64; N],
        out: &mut [f64],
    );
    /// ∂o/∂q then ∂o/∂q̇ (2N columns), a row per output then per output rate.
    fn output_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        out: &mut [f64],
    );
    /// ∂o/∂q then ∂o/∂q̇ (2N columns) of the observed quantities, a row each.
    fn observed_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        out: &mut [f64],
    );
    /// ∂o/∂p (`INFO.parameters.len()` columns) of the observed quantities, a row each.
    fn observed_parameter_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        out: &mut [f64],
    );
    /// ∂o/∂p (`INFO.parameters.len()` columns), a row per output then per output rate.
    fn output_parameter_jacobian(
        pre: &Prepared,
        q: &[f64; N],
        v: &[f64; N],
        u: &[f64; MAX_INPUTS],
        out: &mut [f64],
    );
    /// Fill in the derived defaults of the parameters not `given`.
    fn derived_defaults(p: &mut [f64], given: &[bool]);
    /// ∂(derived default)/∂(parameter), a row per derived parameter.
    fn default_jacobian(p: &[f64], out: &mut [f64]);
    /// The largest |q_i| of the model's small-motion assumptions (negative: none).
    fn small_motion(p: &[f64], out: &mut [f64]);
}
