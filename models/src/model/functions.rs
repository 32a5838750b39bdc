//! A model's entry points as values: what the runtime holds instead of the model's type.
//!
//! Code generic over a model's type is compiled once per model; code that holds a
//! [`Functions`] is compiled once per number of coordinates, which several models share. The
//! calls go through function pointers, a cost lost in that of the equations they call.

use super::{Model, ModelInfo, Prepared, MAX_INPUTS};

/// The input slots of a call.
type Inputs = [f64; MAX_INPUTS];
/// An equation of the state: (prepared, q, q̇, u).
type OfState<const N: usize, R> = fn(&Prepared, &[f64; N], &[f64; N], &Inputs) -> R;
/// An equation of the state writing into a slice.
type IntoSlice<const N: usize> = fn(&Prepared, &[f64; N], &[f64; N], &Inputs, &mut [f64]);
/// An equation of the state and the accelerations, writing into a slice.
type WithAccelerations<const N: usize> =
    fn(&Prepared, &[f64; N], &[f64; N], &Inputs, &[f64; N], &mut [f64]);

/// ∂r/∂q and ∂r/∂q̇ at the state and the accelerations.
type Jacobians<const N: usize> =
    fn(&Prepared, &[f64; N], &[f64; N], &Inputs, &[f64; N]) -> ([[f64; N]; N], [[f64; N]; N]);

/// The methods of [`Model`] for one model of N coordinates, each documented there.
#[derive(Clone, Copy)]
pub struct Functions<const N: usize> {
    pub info: &'static ModelInfo,
    pub prepare: fn(&[f64]) -> Prepared,
    pub dynamics: OfState<N, ([[f64; N]; N], [f64; N])>,
    pub energies: OfState<N, [f64; 3]>,
    pub terms: IntoSlice<N>,
    pub forces: OfState<N, [f64; N]>,
    pub stiffness: OfState<N, [[f64; N]; N]>,
    pub damping: OfState<N, [[f64; N]; N]>,
    pub outputs: IntoSlice<N>,
    pub observed: IntoSlice<N>,
    pub observed_rates: WithAccelerations<N>,
    pub accelerated: WithAccelerations<N>,
    pub field_values: WithAccelerations<N>,
    pub field_positions: fn(&[f64], &mut [f64]),
    pub jacobians: Jacobians<N>,
    pub input_jacobian: WithAccelerations<N>,
    pub parameter_jacobian: WithAccelerations<N>,
    pub output_jacobian: IntoSlice<N>,
    pub observed_jacobian: IntoSlice<N>,
    pub observed_parameter_jacobian: IntoSlice<N>,
    pub output_parameter_jacobian: IntoSlice<N>,
    pub derived_defaults: fn(&mut [f64], &[bool]),
    pub default_jacobian: fn(&[f64], &mut [f64]),
    pub small_motion: fn(&[f64], &mut [f64]),
}

impl<const N: usize> Functions<N> {
    /// The entry points of model `M`.
    pub fn of<M: Model<N>>() -> Self {
        Functions {
            info: M::INFO,
            prepare: M::prepare,
            dynamics: M::dynamics,
            energies: M::energies,
            terms: M::terms,
            forces: M::forces,
            stiffness: M::stiffness,
            damping: M::damping,
            outputs: M::outputs,
            observed: M::observed,
            observed_rates: M::observed_rates,
            accelerated: M::accelerated,
            field_values: M::field_values,
            field_positions: M::field_positions,
            jacobians: M::jacobians,
            input_jacobian: M::input_jacobian,
            parameter_jacobian: M::parameter_jacobian,
            output_jacobian: M::output_jacobian,
            observed_jacobian: M::observed_jacobian,
            observed_parameter_jacobian: M::observed_parameter_jacobian,
            output_parameter_jacobian: M::output_parameter_jacobian,
            derived_defaults: M::derived_defaults,
            default_jacobian: M::default_jacobian,
            small_motion: M::small_motion,
        }
    }
}
