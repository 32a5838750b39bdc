//! The equations every generated model implements, generic over the scalar type. Uses only
//! `std` and its sibling modules (see `real.rs`).

use super::{ModelInfo, Real};

/// How many input slots a call carries; a model reads the first of them.
pub const MAX_INPUTS: usize = 8;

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
    /// The observed quantities (loads), in the order of `INFO.observed`.
    fn observed<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// The observed quantities' rates, which read the accelerations `a`.
    fn observed_rates<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        a: &[T; N],
        out: &mut [T],
    );
    /// The quantities that read the accelerations `a`, in the order of `INFO.accelerated`.
    fn accelerated<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        a: &[T; N],
        out: &mut [T],
    );
    /// Every field's values at its stations, field after field (`INFO.fields`).
    fn field_values<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// The positions of the stations, from the parameters.
    fn field_positions(p: &[f64], out: &mut [f64]);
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
    /// ∂o/∂q then ∂o/∂q̇ (2N columns) of the observed quantities, a row each.
    fn observed_jacobian<T: Real>(
        pre: &Self::Prepared<T>,
        q: &[T; N],
        v: &[T; N],
        u: &[T; MAX_INPUTS],
        out: &mut [T],
    );
    /// ∂o/∂p (`INFO.parameters.len()` columns) of the observed quantities, a row each.
    fn observed_parameter_jacobian<T: Real>(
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
