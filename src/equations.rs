//! The generated equations of motion, compiled from `generated/`, behind one interface.
//!
//! Every model is offered in the launcher's four coordinates [ξ0, ξ1, ξ2, ξ3]: the
//! one-degree-of-freedom model freezes ξ0, ξ1, ξ3 at zero (a rigid launcher).

use nalgebra::{Matrix4, Vector4};

use crate::parameters::Launcher;

/// Code generated from `derive/src/models/paper.rs`.
#[path = "../generated/paper.rs"]
#[rustfmt::skip] // emitted by the derivation, formatted by prettyplease
pub mod paper;

/// Code generated from `derive/src/models/complete.rs`.
#[path = "../generated/complete.rs"]
#[rustfmt::skip] // emitted by the derivation, formatted by prettyplease
pub mod complete;

/// Code generated from `derive/src/models/one_dof.rs`.
#[path = "../generated/one_dof.rs"]
#[rustfmt::skip] // emitted by the derivation, formatted by prettyplease
pub mod one_dof;

/// The generated `Parameters` of a four-coordinate launcher model: the keys every launcher
/// model shares (`derive/src/models/geometry.rs`), then the model's own.
macro_rules! launcher_parameters {
    ($model:ident, $l:expr, $alpha:expr, $($own:ident: $value:expr),*) => {
        $model::Parameters {
            gravity: $l.gravity,
            chassis_mass: $l.chassis_mass,
            stabilizer_mass: $l.stabilizer_mass,
            turret_mass: $l.turret_mass,
            carriage_mass: $l.carriage_mass,
            ramp_mass_per_length: $l.ramp_mass_per_length,
            rocket_mass: $l.rocket_mass,
            ground_stiffness: $l.ground_stiffness,
            girder_stiffness: $l.girder_stiffness,
            girder_arm: $l.girder_arm,
            ramp_modulus: $l.ramp_modulus,
            ramp_area_moment: $l.ramp_area_moment,
            friction: $l.friction,
            elevation: $alpha,
            pivot_x: $l.pivot_x,
            pivot_z: $l.pivot_z,
            turret_x: $l.turret_x,
            turret_z: $l.turret_z,
            carriage_z: $l.carriage_z,
            support_a: $l.support_a,
            support_d: $l.support_d,
            cm_height: $l.cm_height,
            ramp_support: $l.ramp_support,
            ramp_length: $l.ramp_length,
            $($own: $value),*
        }
    };
}

/// Which model to simulate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// The paper's four-degree-of-freedom model, as MODEL.md states it.
    Paper,
    /// The paper model with the corrections of docs/audit.md.
    Complete,
    /// The paper's one-degree-of-freedom model: rocket on a rigid ramp.
    OneDof,
}

impl ModelKind {
    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Paper => "paper",
            ModelKind::Complete => "complete",
            ModelKind::OneDof => "one-dof",
        }
    }
}

/// A model's equations with their per-launch values prepared.
#[derive(Clone, Debug)]
pub enum Equations {
    /// The paper model.
    Paper(paper::Prepared),
    /// The complete model.
    Complete(complete::Prepared),
    /// The one-degree-of-freedom model.
    OneDof(one_dof::Prepared),
}

/// Inputs u = [thrust F_p, sliding (1) or held (0)].
pub type Inputs = [f64; 2];

impl Equations {
    /// Prepare a model for a launcher (parameter-only work, once per launch).
    pub fn new(kind: ModelKind, l: &Launcher) -> Equations {
        let alpha = l.elevation_deg.to_radians();
        match kind {
            ModelKind::Paper => Equations::Paper(paper::Prepared::new(&launcher_parameters!(
                paper,
                l,
                alpha,
                ramp_rotary_inertia: l.ramp_rotary_inertia()
            ))),
            ModelKind::Complete => {
                Equations::Complete(complete::Prepared::new(&launcher_parameters!(
                    complete,
                    l,
                    alpha,
                    chassis_pitch_inertia: l.chassis_pitch_inertia()
                )))
            }
            ModelKind::OneDof => Equations::OneDof(one_dof::Prepared::new(&one_dof::Parameters {
                gravity: l.gravity,
                rocket_mass: l.rocket_mass,
                friction: l.friction,
                elevation: alpha,
            })),
        }
    }

    /// M(q) and f(q, q̇, u) with M q̈ = f.
    #[inline]
    pub fn dynamics(
        &self,
        q: &[f64; 4],
        dq: &[f64; 4],
        u: &Inputs,
    ) -> (Matrix4<f64>, Vector4<f64>) {
        match self {
            Equations::Paper(pre) => split(&paper::dynamics(pre, q, dq, u)),
            Equations::Complete(pre) => split(&complete::dynamics(pre, q, dq, u)),
            Equations::OneDof(pre) => {
                let o = one_dof::dynamics(pre, &[q[2]], &[dq[2]], u);
                (
                    Matrix4::from_diagonal(&Vector4::new(1.0, 1.0, o[0], 1.0)),
                    Vector4::new(0.0, 0.0, o[1], 0.0),
                )
            }
        }
    }

    /// Kinetic and potential energy [J].
    pub fn energies(&self, q: &[f64; 4], dq: &[f64; 4]) -> (f64, f64) {
        let o = match self {
            Equations::Paper(pre) => paper::energies(pre, q, dq, &[0.0, 0.0]),
            Equations::Complete(pre) => complete::energies(pre, q, dq, &[0.0, 0.0]),
            Equations::OneDof(pre) => one_dof::energies(pre, &[q[2]], &[dq[2]], &[0.0, 0.0]),
        };
        (o[0], o[1])
    }

    /// Generalised non-conservative forces Q.
    pub fn generalised_forces(&self, q: &[f64; 4], dq: &[f64; 4], u: &Inputs) -> Vector4<f64> {
        match self {
            Equations::Paper(pre) => Vector4::from(paper::generalised_forces(pre, q, dq, u)),
            Equations::Complete(pre) => Vector4::from(complete::generalised_forces(pre, q, dq, u)),
            Equations::OneDof(pre) => {
                let o = one_dof::generalised_forces(pre, &[q[2]], &[dq[2]], u);
                Vector4::new(0.0, 0.0, o[0], 0.0)
            }
        }
    }

    /// ∂²V/∂q∂q (identity on frozen coordinates).
    pub fn stiffness(&self, q: &[f64; 4]) -> Matrix4<f64> {
        match self {
            Equations::Paper(pre) => {
                Matrix4::from_row_slice(&paper::stiffness(pre, q, &[0.0; 4], &[0.0, 0.0]))
            }
            Equations::Complete(pre) => {
                Matrix4::from_row_slice(&complete::stiffness(pre, q, &[0.0; 4], &[0.0, 0.0]))
            }
            Equations::OneDof(_) => Matrix4::identity(),
        }
    }

    /// Ground compression under A and D [m] (zero for a rigid launcher).
    #[inline]
    pub fn ground_compression(&self, q: &[f64; 4]) -> (f64, f64) {
        match self {
            Equations::Paper(pre) => {
                let o = paper::outputs(pre, q, &[0.0; 4], &[0.0, 0.0]);
                (o[0], o[1])
            }
            Equations::Complete(pre) => {
                let o = complete::outputs(pre, q, &[0.0; 4], &[0.0, 0.0]);
                (o[0], o[1])
            }
            Equations::OneDof(_) => (0.0, 0.0),
        }
    }
}

/// M (row-major, first 16) and f (last 4) of a four-coordinate model's `dynamics`.
#[inline]
fn split(o: &[f64; 20]) -> (Matrix4<f64>, Vector4<f64>) {
    (
        Matrix4::from_row_slice(&o[..16]),
        Vector4::new(o[16], o[17], o[18], o[19]),
    )
}
