//! One launch: hold, release, slide and exit, with the stability verdicts.

mod context;
mod extremes;
pub mod rest;
pub mod roles;
mod run;
pub mod sensitivity;
mod series;
pub mod summary;
mod trace;

pub use summary::{Column, ContactChange, Extremes, Launch, LiftOff, Series, Summary};

use crate::case::Case;
use crate::error::Error;
use crate::model::{registry, Model, ModelInfo, Visitor};

/// What to do once a support lifts off, with bilateral ground springs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AfterLiftOff {
    /// End the launch at the located lift-off.
    Stop,
    /// Go on to the exit; results past lift-off are outside the model (the linear ground
    /// springs pull the launcher down, which real ground cannot do) and are flagged.
    Continue,
}

/// How the supports meet the ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactModel {
    /// Springs (and dashpots) that push and pull: the paper's model.
    Bilateral,
    /// Springs and dashpots that only push: a support leaves the ground at Δ = 0 and may
    /// land again.
    Unilateral,
}

/// The smallest relative tolerance the arithmetic can honour: a step's round-off is a few
/// machine epsilons (2.2e-16) per stage.
pub const MIN_RTOL: f64 = 1e-14;

/// The most rows a series may hold (about 2 GB of numbers at 30 columns).
pub const MAX_SAMPLES: f64 = 1e7;

/// How to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    pub atol: f64,
    /// Time step of the recorded series [s]; none records no series.
    pub output_step: Option<f64>,
    /// The launch is abandoned if the rocket has not left the ramp by then [s].
    pub t_max: f64,
    /// Behaviour at lift-off with bilateral springs.
    pub after_lift_off: AfterLiftOff,
    /// How the supports meet the ground.
    pub contact: ContactModel,
    /// The most contact changes before the launch is refused as chattering.
    pub max_contact_changes: usize,
    /// The most integration steps.
    pub max_steps: usize,
    /// Go on, with a warning, from a resting state outside the model's range.
    pub allow_implausible: bool,
}

impl std::default::Default for Settings {
    fn default() -> Self {
        Settings {
            rtol: 1e-9,
            atol: 1e-11,
            output_step: None,
            t_max: 5.0,
            after_lift_off: AfterLiftOff::Continue,
            contact: ContactModel::Bilateral,
            max_contact_changes: 1000,
            max_steps: 200_000,
            allow_implausible: false,
        }
    }
}

impl Settings {
    /// Refuse settings that cannot work, naming the option.
    pub fn check(&self) -> Result<(), Error> {
        if !(self.rtol >= MIN_RTOL && self.rtol < 1.0) {
            return Err(Error::usage(
                "--rtol",
                format!(
                    "--rtol must lie in [{MIN_RTOL:e}, 1) (got {:e}): below {MIN_RTOL:e} the round-off of one step (a few times 2.2e-16 per stage) exceeds the tolerance",
                    self.rtol
                ),
            ));
        }
        if !(self.atol > 0.0 && self.atol.is_finite()) {
            return Err(Error::usage(
                "--atol",
                format!(
                    "--atol must be a positive finite number (got {})",
                    self.atol
                ),
            ));
        }
        if !(self.t_max > 0.0 && self.t_max.is_finite()) {
            return Err(Error::usage(
                "--t-max",
                format!(
                    "--t-max must be a positive finite time in seconds (got {})",
                    self.t_max
                ),
            ));
        }
        if let Some(dt) = self.output_step {
            if !(dt > 0.0 && dt.is_finite()) {
                return Err(Error::usage(
                    "--output-step",
                    format!("--output-step must be a positive finite time in seconds (got {dt})"),
                ));
            }
            let rows = self.t_max / dt;
            if rows > MAX_SAMPLES {
                return Err(Error::usage(
                    "--output-step",
                    format!(
                        "--output-step {dt} s over --t-max {} s would record up to {rows:.3e} rows; at most {MAX_SAMPLES:e}: use a larger step or a smaller --t-max",
                        self.t_max
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Simulate one launch of a case with a model.
pub fn simulate(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<Launch, Error> {
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        case: &'a crate::case::ModelCase,
        settings: &'a Settings,
    }
    impl Visitor for Run<'_> {
        type Output = Result<Launch, Error>;
        fn visit<const N: usize, M: Model<N>>(self) -> Self::Output {
            run::simulate::<N, M>(self.case, self.settings, None)
        }
    }
    registry::visit(
        model.name,
        Run {
            case: &model_case,
            settings,
        },
    )?
}

/// The sensitivities of a launch's outcomes to every parameter key (see [`sensitivity`]).
pub fn sensitivities(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<sensitivity::Sensitivities, Error> {
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        case: &'a crate::case::ModelCase,
        settings: &'a Settings,
    }
    impl Visitor for Run<'_> {
        type Output = Result<sensitivity::Sensitivities, Error>;
        fn visit<const N: usize, M: Model<N>>(self) -> Self::Output {
            sensitivity::sensitivities::<N, M>(self.case, self.settings)
        }
    }
    registry::visit(
        model.name,
        Run {
            case: &model_case,
            settings,
        },
    )?
}
