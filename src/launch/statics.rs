//! The rigid-ramp statics a launch's loads at rest are checked against: the ramp's bending
//! moment over its support is that of its own weight on the overhang beyond it, a cantilever.
//! A model whose moment is its shape functions' curvature (the paper's) gets it far too small
//! with few of them (one shape function bends the ramp with one curvature along its whole
//! length); the launch then says so. The complete and spatial models' moments come from the
//! loads on the ramp and are the statics at rest for any number of them.

use crate::model::ModelInfo;

/// How far a model's static moment may stray from the statics before the launch warns.
pub const MOMENT_TOLERANCE: f64 = 0.05;

/// The shape functions from which the curvature's moments converge (the quartic holds the
/// overhang's exact deflection; measured: 0.1 % at N = 4 on the reference and the 300 mm
/// launchers), and from which the complete model's peak in a launch is within 0.2 %.
pub const CONVERGED_SHAPE_FUNCTIONS: usize = 4;

/// M over the support at rest by statics [N m]: −q a²/2, q = ρA g cos β the ramp's weight per
/// length across it at its resting pitch β, a = ramp_length − ramp_support the overhang.
pub fn moment_over_support(key: &dyn Fn(&str) -> Option<f64>, pitch: f64) -> Option<f64> {
    let beta = key("elevation_deg")?.to_radians() - pitch;
    let q = key("ramp_mass_per_length")? * key("gravity")? * beta.cos();
    let a = key("ramp_length")? - key("ramp_support")?;
    (a > 0.0).then(|| -q * a * a / 2.0)
}

/// A warning when the model's moment over the support at rest (`moment`) is off the statics
/// (`statics`) by more than [`MOMENT_TOLERANCE`], naming the model to use.
pub fn unconverged_moment(info: &ModelInfo, moment: f64, statics: f64) -> Option<String> {
    let ratio = moment / statics;
    if !ratio.is_finite() || (ratio - 1.0).abs() <= MOMENT_TOLERANCE {
        return None;
    }
    let n = info.variant;
    let plural = if n == 1 { "" } else { "s" };
    let instead = match info.family {
        "complete" | "spatial" => format!(
            "{CONVERGED_SHAPE_FUNCTIONS} or more (`ramp_modes` {CONVERGED_SHAPE_FUNCTIONS}, the model {}_{CONVERGED_SHAPE_FUNCTIONS})",
            info.family
        ),
        _ => format!(
            "the model complete, whose moments come from the loads on the ramp (complete_{CONVERGED_SHAPE_FUNCTIONS} for a peak within 0.2 % of converged)"
        ),
    };
    Some(format!(
        "the ramp's bending moment over its support at rest is {:.2} kN m where the statics of its overhang give {:.2} kN m ({:.0} % of it): with {n} shape function{plural} the bending moments, the stress and its verdict are not converged; use {instead}",
        moment / 1e3,
        statics / 1e3,
        100.0 * ratio
    ))
}
