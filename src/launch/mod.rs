//! One launch: hold, release, slide and exit, with the stability verdicts.

pub mod channels;
pub mod coast;
mod context;
pub mod exchange;
mod extremes;
pub mod loads;
pub mod rest;
pub mod roles;
mod run;
pub mod sensitivity;
mod series;
mod settle;
pub mod statics;
pub mod summary;
mod trace;

pub use context::{Context, Mode};
pub use summary::{
    AfterExit, Allowables, Column, ContactChange, Diagram, Extremes, Launch, LiftOff, Loads,
    Series, Summary,
};

use crate::case::Case;
use crate::error::Error;
use crate::model::{registry, Functions, ModelInfo, Visitor};
use crate::numerics::integrator::Method;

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

impl AfterLiftOff {
    /// Every choice, by its name.
    pub const ALL: [(&'static str, AfterLiftOff); 2] = [
        ("stop", AfterLiftOff::Stop),
        ("continue", AfterLiftOff::Continue),
    ];

    /// The choice's name.
    pub fn name(self) -> &'static str {
        by_value(&AfterLiftOff::ALL, self)
    }
}

impl std::str::FromStr for AfterLiftOff {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        by_name(&AfterLiftOff::ALL, s, "after-lift-off choice")
    }
}

impl ContactModel {
    /// Every contact model, by its name.
    pub const ALL: [(&'static str, ContactModel); 2] = [
        ("bilateral", ContactModel::Bilateral),
        ("unilateral", ContactModel::Unilateral),
    ];

    /// The contact model's name.
    pub fn name(self) -> &'static str {
        by_value(&ContactModel::ALL, self)
    }
}

impl std::str::FromStr for ContactModel {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        by_name(&ContactModel::ALL, s, "contact model")
    }
}

/// A choice from its table by name (any case), or why not, naming the choices.
fn by_name<T: Copy>(all: &[(&'static str, T)], s: &str, what: &str) -> Result<T, String> {
    all.iter()
        .find(|(name, _)| name.eq_ignore_ascii_case(s))
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<_> = all.iter().map(|(n, _)| *n).collect();
            format!("unknown {what} {s:?}: one of {}", names.join(", "))
        })
}

/// A choice's name from its table.
fn by_value<T: Copy + PartialEq>(all: &[(&'static str, T)], v: T) -> &'static str {
    all.iter()
        .find(|(_, x)| *x == v)
        .map_or("", |(name, _)| name)
}

/// The smallest relative tolerance the arithmetic can honour: a step's round-off is a few
/// machine epsilons (2.2e-16) per stage.
pub const MIN_RTOL: f64 = 1e-14;

/// The most rows a series may hold (about 2 GB of numbers at 30 columns).
pub const MAX_SAMPLES: f64 = 1e7;

/// How to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The Runge–Kutta method.
    pub method: Method,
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
    /// Follow the launcher's free motion for at most this long after the exit [s] (0: the
    /// launch ends at the exit). Needs a model with a launcher-only twin.
    pub after_exit_s: f64,
    /// Stop following it once it has settled: when its energy bound, times this margin, can
    /// no longer take any watched quantity past the extremes it has reached (`settle.rs`);
    /// 0 follows it to `after_exit_s`.
    pub settle_margin: f64,
}

impl std::default::Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::default(),
            rtol: 1e-9,
            atol: 1e-11,
            output_step: None,
            t_max: 5.0,
            after_lift_off: AfterLiftOff::Continue,
            contact: ContactModel::Bilateral,
            max_contact_changes: 1000,
            max_steps: 200_000,
            allow_implausible: false,
            after_exit_s: 0.0,
            settle_margin: 1.25,
        }
    }
}

impl Settings {
    /// Refuse settings that cannot work, naming the option.
    pub fn check(&self) -> Result<(), Error> {
        if !(self.rtol >= MIN_RTOL && self.rtol < 1.0) {
            return Err(Error::usage(
                "rtol",
                format!(
                    "`rtol` must lie in [{MIN_RTOL:e}, 1) (got {:e}): below {MIN_RTOL:e} the round-off of one step (a few times 2.2e-16 per stage) exceeds the tolerance",
                    self.rtol
                ),
            ));
        }
        if !(self.atol > 0.0 && self.atol.is_finite()) {
            return Err(Error::usage(
                "atol",
                format!(
                    "`atol` must be a positive finite number (got {})",
                    self.atol
                ),
            ));
        }
        if !(self.t_max > 0.0 && self.t_max.is_finite()) {
            return Err(Error::usage(
                "t_max",
                format!(
                    "`t_max` must be a positive finite time in seconds (got {})",
                    self.t_max
                ),
            ));
        }
        if !(self.after_exit_s >= 0.0 && self.after_exit_s.is_finite()) {
            return Err(Error::usage(
                "after_exit",
                format!(
                    "`after_exit` must be a time in seconds, 0 or more (got {})",
                    self.after_exit_s
                ),
            ));
        }
        if !(self.settle_margin >= 0.0 && self.settle_margin.is_finite()) {
            return Err(Error::usage(
                "settle_margin",
                format!(
                    "`settle_margin` must be a factor, 0 or more (got {})",
                    self.settle_margin
                ),
            ));
        }
        if let Some(dt) = self.output_step {
            if !(dt > 0.0 && dt.is_finite()) {
                return Err(Error::usage(
                    "output_step",
                    format!("`output_step` must be a positive finite time in seconds (got {dt})"),
                ));
            }
            let rows = self.t_max / dt;
            if rows > MAX_SAMPLES {
                return Err(Error::usage(
                    "output_step",
                    format!(
                        "`output_step` {dt} s over `t_max` {} s would record up to {rows:.3e} rows; at most {MAX_SAMPLES:e}: use a larger step or a smaller `t_max`",
                        self.t_max
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Simulate one launch of a case with a model, from rest.
pub fn simulate(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<Launch, Error> {
    simulate_from(case, model, settings, None)
}

/// Refuse `after_exit_s` where a result covers the launch to the exit only, naming it.
fn not_after_exit(settings: &Settings, what: &str) -> Result<(), Error> {
    if settings.after_exit_s > 0.0 {
        return Err(Error::usage(
            "after_exit",
            format!(
                "`after_exit`: {what} cover the launch to the exit; the free motion after it is not carried through them yet (leave `after_exit` at 0)"
            ),
        ));
    }
    Ok(())
}

/// The launcher's free motion after the exit, for `settings.after_exit_s`, from the state the
/// rocket left it in: its extremes and verdicts into the summary, its rows onto the series
/// (columns the free model lacks, the rocket's, as NaN). A launch that did not end at the
/// exit, or a model without a launcher-only twin, is said in the warnings.
fn follow_after_exit(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    launch: &mut Launch,
) -> Result<(), Error> {
    let s = &mut launch.summary;
    let Some(t_exit) = s.exit_time_s.filter(|_| s.ended_by == "exit") else {
        s.warnings.push(format!(
            "the free motion after the exit was not followed: the launch ended by {}",
            s.ended_by
        ));
        return Ok(());
    };
    let free = match coast::free_twin(model) {
        Ok(free) => free,
        Err(e) => {
            s.warnings.push(format!(
                "the free motion after the exit was not followed: {e}"
            ));
            return Ok(());
        }
    };
    let start = coast::carry(model, &launch.final_state, free);
    let until = t_exit + settings.after_exit_s;
    let settle = (settings.settle_margin > 0.0).then_some(settings.settle_margin);
    let c = coast_from(case, free, settings, &start, (t_exit, until), settle)?;
    let e = &c.extremes;
    let allowables = &s.allowables;
    let stress = e.loads.get(loads::PEAK.stress);
    s.stable_after_exit = Some(
        c.lift_off.is_none()
            && [e.min_ground_compression_a_m, e.min_ground_compression_d_m]
                .iter()
                .flatten()
                .all(|&d| d >= 0.0),
    );
    s.ramp_within_allowable_after_exit = e
        .max_abs_tip_deflection_m
        .map(|m| m <= allowables.allowable_tip_deflection_m);
    s.ramp_stress_within_allowable_after_exit =
        stress.map(|m| m <= allowables.ramp_allowable_stress_pa);
    s.after_exit = Some(AfterExit {
        free_model: free.name.to_string(),
        until_s: c.settled_at_s.unwrap_or(until),
        settled: c.settled_at_s.is_some(),
        extremes: c.extremes.clone(),
        lift_off: c.lift_off.clone(),
    });
    s.counters += c.counters;
    if settings.output_step.is_some() {
        let series = &mut launch.series;
        let index: Vec<Option<usize>> = series
            .columns
            .iter()
            .map(|col| c.series.column(&col.key))
            .collect();
        let last = series.rows.last().map_or(f64::NEG_INFINITY, |r| r[0]);
        for row in c.series.rows.iter().filter(|r| r[0] > last) {
            series.rows.push(
                index
                    .iter()
                    .map(|i| i.map_or(f64::NAN, |i| row[i]))
                    .collect(),
            );
        }
    }
    Ok(())
}

/// The sensitivities of a launch's outcomes to every parameter key (see [`sensitivity`]).
pub fn sensitivities(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<sensitivity::Sensitivities, Error> {
    not_after_exit(settings, "the sensitivities")?;
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        case: &'a crate::case::ModelCase,
        settings: &'a Settings,
    }
    impl Visitor for Run<'_> {
        type Output = Result<sensitivity::Sensitivities, Error>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            sensitivity::sensitivities(model, self.case, self.settings)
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

/// A record's channels as a launch predicts them at the times `t`, with their exact
/// derivatives with respect to `keys` (see [`channels`]). Channels are series column names.
pub fn predict(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    t: &[f64],
    channels: &[String],
    keys: &[String],
) -> Result<channels::Predicted, Error> {
    not_after_exit(settings, "a fit's prediction")?;
    let roles = roles::Roles::of(model)?;
    let resolved: Vec<channels::Channel> = channels
        .iter()
        .map(|name| {
            channels::channel(model, &roles, name).ok_or_else(|| {
                Error::usage(
                    "channels",
                    format!(
                        "channel {name}: model {} has no such channel; a record may hold {}",
                        model.name,
                        channels::channel_names(model, &roles).join(", ")
                    ),
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let np = model.parameters.len();
    let indices: Vec<usize> = keys
        .iter()
        .map(|key| match (key.as_str(), model.parameter(key)) {
            ("thrust_scale", _) => Ok(np),
            (_, Some(k)) => Ok(k),
            _ => Err(Error::usage(
                "fit",
                format!("`fit` {key}: model {} has no such key", model.name),
            )),
        })
        .collect::<Result<_, _>>()?;
    if let Some(k) = t.iter().position(|t| !(t.is_finite() && *t >= 0.0)) {
        return Err(Error::usage(
            "record",
            format!(
                "the record's time {} (sample {}) is not a time from ignition, t >= 0",
                t[k],
                k + 1
            ),
        ));
    }
    if let Some(k) = t.windows(2).position(|w| w[1] < w[0]) {
        return Err(Error::usage(
            "record",
            format!(
                "the record's times must not decrease: t = {} s after t = {} s (sample {})",
                t[k + 1],
                t[k],
                k + 2
            ),
        ));
    }
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        case: &'a crate::case::ModelCase,
        settings: &'a Settings,
        t: &'a [f64],
        channels: &'a [channels::Channel],
        keys: &'a [usize],
    }
    impl Visitor for Run<'_> {
        type Output = Result<channels::Predicted, Error>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            channels::predict(
                model,
                self.case,
                self.settings,
                self.t,
                self.channels,
                self.keys,
            )
        }
    }
    registry::visit(
        model.name,
        Run {
            case: &model_case,
            settings,
            t,
            channels: &resolved,
            keys: &indices,
        },
    )?
}

/// The state of a model as a phase: q then q̇, `2N` numbers.
fn phase<const N: usize>(state: &[f64]) -> crate::numerics::vector::Phase<N> {
    crate::numerics::vector::Phase {
        q: std::array::from_fn(|i| state[i]),
        v: std::array::from_fn(|i| state[N + i]),
    }
}

fn check_state(model: &ModelInfo, state: &[f64]) -> Result<(), Error> {
    let n = 2 * model.coordinates.len();
    if state.len() != n || state.iter().any(|v| !v.is_finite()) {
        return Err(Error::usage(
            "state",
            format!(
                "a state of the {} model is {n} finite numbers (q then q-dot), got {}",
                model.name,
                state.len()
            ),
        ));
    }
    Ok(())
}

/// A launch, or why it failed with the launch up to where it stopped when the rocket never
/// left the ramp (what `simulate --out` keeps: nothing lost).
pub type Outcome = Result<Launch, (Error, Option<Box<Launch>>)>;

/// An error before any launch ran: nothing partial to keep.
pub fn no_launch(e: Error) -> (Error, Option<Box<Launch>>) {
    (e, None)
}

/// Simulate one launch of a case, the launcher starting in the motion `start` (q then q̇ in
/// the model's order; the rocket held at the pivot) instead of at rest: a salvo's next rocket.
pub fn simulate_from(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    start: Option<&[f64]>,
) -> Result<Launch, Error> {
    simulate_keeping_partial(case, model, settings, start).map_err(|(e, _)| e)
}

/// As [`simulate_from`], keeping the launch up to where it stopped when the rocket did not
/// leave the ramp.
pub fn simulate_keeping_partial(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    start: Option<&[f64]>,
) -> Outcome {
    if let Some(s) = start {
        check_state(model, s).map_err(no_launch)?;
    }
    let model_case = case.for_model(model).map_err(no_launch)?;
    struct Run<'a> {
        case: &'a crate::case::ModelCase,
        settings: &'a Settings,
        start: Option<&'a [f64]>,
    }
    impl Visitor for Run<'_> {
        type Output = Outcome;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            let start = self.start.map(phase::<N>);
            run::simulate(model, self.case, self.settings, None, start.as_ref())
        }
    }
    let launch = registry::visit(
        model.name,
        Run {
            case: &model_case,
            settings,
            start,
        },
    )
    .map_err(no_launch)?;
    let mut launch = launch?;
    if settings.after_exit_s > 0.0 {
        follow_after_exit(case, model, settings, &mut launch).map_err(no_launch)?;
    }
    Ok(launch)
}

/// The launcher without a rocket (a model without `xi2`) from `start` at `t0` to `t1`.
pub fn coast_from(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    start: &[f64],
    span: (f64, f64),
    settle_margin: Option<f64>,
) -> Result<coast::Coast, Error> {
    check_state(model, start)?;
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        parameters: &'a [f64],
        settings: &'a Settings,
        start: &'a [f64],
        span: (f64, f64),
        settle_margin: Option<f64>,
    }
    impl Visitor for Run<'_> {
        type Output = Result<coast::Coast, Error>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            coast::coast(
                &model,
                self.parameters,
                self.start,
                self.span,
                (self.settings.method, self.settings.rtol, self.settings.atol),
                self.settings.output_step,
                self.settle_margin,
            )
        }
    }
    registry::visit(
        model.name,
        Run {
            parameters: &model_case.resolved.parameters,
            settings,
            start,
            span,
            settle_margin,
        },
    )?
}

/// What a model gives at one state: T, V, D and each output with its rate.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Kinetic energy T [J].
    pub kinetic: f64,
    /// Potential energy V [J].
    pub potential: f64,
    /// The dissipation function D [W].
    pub dissipation: f64,
    /// Each output: key, value, rate.
    pub outputs: Vec<(String, f64, f64)>,
}

impl Evaluation {
    /// An output's value and rate, by key.
    pub fn output(&self, key: &str) -> Option<(f64, f64)> {
        self.outputs.iter().find(|o| o.0 == key).map(|o| (o.1, o.2))
    }
}

/// A model at a state (the rocket sliding if the model has one, the supports on the ground):
/// for energy balances across the phases of a salvo.
pub fn evaluate_at(
    case: &Case,
    model: &'static ModelInfo,
    state: &[f64],
) -> Result<Evaluation, Error> {
    check_state(model, state)?;
    let model_case = case.for_model(model)?;
    struct Run<'a> {
        parameters: &'a [f64],
        state: &'a [f64],
    }
    impl Visitor for Run<'_> {
        type Output = Evaluation;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            let pre = (model.prepare)(self.parameters);
            let y = phase::<N>(self.state);
            let u = rest::rest_inputs(model.info);
            let [kinetic, potential, dissipation] = (model.energies)(&pre, &y.q, &y.v, &u);
            let n = model.info.outputs.len();
            let mut out = vec![0.0; 2 * n];
            (model.outputs)(&pre, &y.q, &y.v, &u, &mut out);
            Evaluation {
                kinetic,
                potential,
                dissipation,
                outputs: model
                    .info
                    .outputs
                    .iter()
                    .enumerate()
                    .map(|(i, o)| (o.key.to_string(), out[i], out[n + i]))
                    .collect(),
            }
        }
    }
    registry::visit(
        model.name,
        Run {
            parameters: &model_case.resolved.parameters,
            state,
        },
    )
}
