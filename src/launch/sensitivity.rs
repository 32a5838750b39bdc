//! Exact sensitivities of a launch's outcomes to every parameter key, in one pass.
//!
//! The launch runs once with a trace (`trace.rs`); the trace is then replayed with the
//! variational equations of M q̈ = f, differentiating each accepted Runge–Kutta step
//! internally (`numerics::dopri5::tangent_step`) with the derived Jacobians of the
//! residual r = f − M q̈:
//!
//!   M ∂q̈/∂p = ∂r/∂q · ∂q/∂p + ∂r/∂q̇ · ∂q̇/∂p + ∂r/∂p + ∂r/∂u · ∂u/∂p.
//!
//! - The resting state moves with the parameters: K ∂q0/∂p = ∂f/∂p on the free coordinates.
//! - An event at s_e, where g(s, y, p) = 0, moves by ds_e/dp = −(∇g·S + ∂g/∂p)/(∇g·F + ∂g/∂s)
//!   (implicit differentiation; S = ∂y/∂p, F = dy/ds), and a change of mode there makes S
//!   jump: S⁺ = R(S⁻ + F⁻ ds_e/dp) − F⁺ ds_e/dp (R the reset of the travel when the rocket is
//!   held again, F⁻ and F⁺ the rates before and after).
//! - An outcome read at an event is differentiated with the event's motion; an extreme at a
//!   rate's zero inside a step by the envelope theorem (its value moves through the state
//!   only), its time by implicit differentiation of that zero.
//! - Derivatives are total, as the user sets a key: a derived default (such as
//!   `ramp_rotary_inertia`) follows the keys it derives from, through `default_jacobian`.
//!
//! The result is the derivative of the same discrete solution, so it agrees with central
//! differences of whole launches to the integration error.

use super::context::{Context, Event, Mode, State};
use super::extremes::{Place, Reached, Watch};
use super::loads::{Extreme, LOAD_OUTCOMES};
use super::rest::rest_inputs;
use super::roles::Roles;
use super::run;
use super::trace::{Item, Trace};
use super::Settings;
use crate::case::ModelCase;
use crate::error::{Error, Failure};
use crate::model::{Default, Functions, ModelInfo};
use crate::numerics::dopri5::{exact_step, tangent_step, TangentWork};
use crate::numerics::integrator::Step;
use crate::numerics::linalg::{cholesky, cholesky_solve, solve_spd};
use crate::numerics::vector::{Phase, Vector};

/// The outcomes whose derivatives are reported, by summary key, with what they are.
pub const OUTCOMES: &[(&str, &str)] = &[
    ("release_time_s", "time of release [s]"),
    ("exit_time_s", "time the rocket leaves the ramp [s]"),
    (
        "exit_speed_m_s",
        "rocket speed along the ramp at exit [m/s]",
    ),
    (
        "tip_deflection_at_exit_m",
        "ramp-tip deflection at exit [m]",
    ),
    (
        "tip_velocity_at_exit_m_s",
        "ramp-tip velocity at exit [m/s]",
    ),
    (
        "min_ground_compression_a_m",
        "smallest ground compression under support A [m]",
    ),
    (
        "min_ground_compression_d_m",
        "smallest ground compression under support D [m]",
    ),
    (
        "max_abs_tip_deflection_m",
        "largest |ramp-tip deflection| [m]",
    ),
    (
        "min_ground_compression_a_time_s",
        "time of the smallest compression under A [s]",
    ),
    (
        "min_ground_compression_d_time_s",
        "time of the smallest compression under D [s]",
    ),
    (
        "max_abs_tip_deflection_time_s",
        "time of the largest |tip deflection| [s]",
    ),
];

/// One outcome: its value and its derivative with respect to every key.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Outcome {
    /// Its summary key.
    pub key: String,
    /// Its value.
    pub value: f64,
    /// d(outcome)/d(key), in the order of [`Sensitivities::parameters`].
    pub derivatives: Vec<f64>,
    /// (p/y)·dy/dp, none where y or p is zero.
    pub elasticities: Vec<Option<f64>>,
    /// Where it is read, and how it is differentiated.
    pub at: String,
}

/// The sensitivities of one launch.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Sensitivities {
    /// The model.
    pub model: String,
    /// The keys, in column order: the model's parameters, then `thrust_scale`.
    pub parameters: Vec<String>,
    /// Their values.
    pub values: Vec<f64>,
    /// The outcomes the launch has.
    pub outcomes: Vec<Outcome>,
    /// Right-hand-side evaluations of the launch.
    pub launch_evaluations: usize,
    /// Jacobian evaluations of the replay.
    pub jacobian_evaluations: usize,
}

impl Sensitivities {
    /// An outcome by key.
    pub fn outcome(&self, key: &str) -> Option<&Outcome> {
        self.outcomes.iter().find(|o| o.key == key)
    }
    /// The derivative of an outcome with respect to a key.
    pub fn derivative(&self, outcome: &str, key: &str) -> Option<f64> {
        let k = self.parameters.iter().position(|p| p == key)?;
        Some(self.outcome(outcome)?.derivatives[k])
    }
}

/// What the extra terms of a tangent column are.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Source {
    /// Column c < P: parameter c; column P: the thrust scale.
    Parameters,
    /// ∂/∂s of the inputs (the thrust's slope).
    Time,
    /// None: a direction of the state only.
    State,
}

/// The replay: the context and the Jacobians' work space.
pub(super) struct Replay<'a, const N: usize> {
    ctx: &'a Context<'a, N>,
    /// Model parameters (the thrust scale is column P).
    np: usize,
    /// What each tangent column differentiates by: a model parameter (< P) or the thrust
    /// scale (P).
    keys: Vec<usize>,
    jp: Vec<f64>,
    ju: Vec<f64>,
    oj: Vec<f64>,
    op: Vec<f64>,
    /// The observed quantities' Jacobians in the state and in the parameters.
    bj: Vec<f64>,
    bp: Vec<f64>,
    /// ∂q̈ of each column, reused by every stage.
    da: Vec<[f64; N]>,
    pub(super) jacobians: usize,
    pub(super) singular: bool,
}

/// An event's crossing, as the columns see it.
pub(super) struct Crossing<const N: usize> {
    /// ds_e/dp per column.
    pub ds: Vec<f64>,
    /// The columns of the state at the event, moving with it: S + F ds_e/dp.
    pub total: Vec<State<N>>,
}

impl<'a, const N: usize> Replay<'a, N> {
    /// A replay of the columns `keys` (model parameters < P, the thrust scale P).
    pub(super) fn new(ctx: &'a Context<'a, N>, keys: Vec<usize>) -> Self {
        let info = ctx.model.info;
        let np = info.parameters.len();
        let no = 2 * info.outputs.len();
        Replay {
            ctx,
            np,
            keys,
            jp: vec![0.0; N * np],
            ju: vec![0.0; N * info.inputs.len()],
            oj: vec![0.0; no * 2 * N],
            op: vec![0.0; no * np],
            bj: vec![0.0; info.observed.len() * 2 * N],
            bp: vec![0.0; info.observed.len() * np],
            da: vec![],
            jacobians: 0,
            singular: false,
        }
    }

    /// The context it replays in.
    pub(super) fn context(&self) -> &'a Context<'a, N> {
        self.ctx
    }

    /// ∂q̈ along each column: the state direction dy plus the column's source.
    pub(super) fn accelerations(
        &mut self,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        dy: &[State<N>],
        source: Source,
        out: &mut [[f64; N]],
    ) {
        let ctx = self.ctx;
        let (m, f) = ctx.system(s, y, mode);
        let Some(l) = cholesky(&m) else {
            self.singular = true;
            out.iter_mut().for_each(|o| *o = [f64::NAN; N]);
            return;
        };
        let a = cholesky_solve(&l, &f);
        let u = ctx.inputs(s, mode);
        let (jq, jv) = (self.ctx.model.jacobians)(ctx.pre, &y.q, &y.v, &u, &a);
        self.jacobians += 1;
        let nu = self.ctx.model.info.inputs.len();
        if source == Source::Parameters {
            (self.ctx.model.parameter_jacobian)(ctx.pre, &y.q, &y.v, &u, &a, &mut self.jp);
        }
        if source != Source::State {
            (self.ctx.model.input_jacobian)(ctx.pre, &y.q, &y.v, &u, &a, &mut self.ju);
        }
        let thrust = ctx.roles.thrust;
        // ∂u_thrust along the extra direction.
        let du = match source {
            Source::Parameters => ctx.thrust.at_sqrt_time(s),
            Source::Time => ctx.thrust_scale * ctx.thrust.slope_in_sqrt_time(s),
            Source::State => 0.0,
        };
        let travel = ctx.roles.travel;
        for (c, (d, o)) in dy.iter().zip(out.iter_mut()).enumerate() {
            let mut rhs = [0.0; N];
            for i in 0..N {
                let mut r = 0.0;
                for j in 0..N {
                    r += jq[i][j] * d.q[j] + jv[i][j] * d.v[j];
                }
                r += match source {
                    Source::Parameters if self.keys[c] < self.np => {
                        self.jp[i * self.np + self.keys[c]]
                    }
                    Source::Parameters | Source::Time => self.ju[i * nu + thrust] * du,
                    Source::State => 0.0,
                };
                rhs[i] = r;
            }
            if mode.held {
                rhs[travel] = 0.0;
            }
            *o = cholesky_solve(&l, &rhs);
        }
    }

    /// dk = ∂F/∂y·dy + ∂F/∂p for the rate F = 2s (q̇, q̈), column by column.
    pub(super) fn stage(
        &mut self,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        dy: &[State<N>],
        dk: &mut [State<N>],
    ) {
        let mut da = std::mem::take(&mut self.da);
        da.resize(dy.len(), [0.0; N]);
        self.accelerations(s, y, mode, dy, Source::Parameters, &mut da);
        let k = 2.0 * s;
        for ((d, a), out) in dy.iter().zip(&da).zip(dk.iter_mut()) {
            *out = Phase {
                q: std::array::from_fn(|i| d.v[i] * k),
                v: std::array::from_fn(|i| a[i] * k),
            };
        }
        self.da = da;
    }

    /// Output `row` (an output, or an output's rate) along each column.
    pub(super) fn output(
        &mut self,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        row: Row,
        dy: &[State<N>],
        with_parameters: bool,
    ) -> Vec<f64> {
        let ctx = self.ctx;
        let u = ctx.inputs(s, mode);
        let (jacobian, parameters, row) = match row {
            Row::Output(row) => {
                (self.ctx.model.output_jacobian)(ctx.pre, &y.q, &y.v, &u, &mut self.oj);
                if with_parameters {
                    (self.ctx.model.output_parameter_jacobian)(
                        ctx.pre,
                        &y.q,
                        &y.v,
                        &u,
                        &mut self.op,
                    );
                }
                (&self.oj, &self.op, row)
            }
            Row::Observed(row) => {
                (self.ctx.model.observed_jacobian)(ctx.pre, &y.q, &y.v, &u, &mut self.bj);
                if with_parameters {
                    (self.ctx.model.observed_parameter_jacobian)(
                        ctx.pre,
                        &y.q,
                        &y.v,
                        &u,
                        &mut self.bp,
                    );
                }
                (&self.bj, &self.bp, row)
            }
        };
        let g = &jacobian[row * 2 * N..(row + 1) * 2 * N];
        dy.iter()
            .enumerate()
            .map(|(c, d)| {
                let mut r = 0.0;
                for j in 0..N {
                    r += g[j] * d.q[j] + g[N + j] * d.v[j];
                }
                if with_parameters && self.keys[c] < self.np {
                    r += parameters[row * self.np + self.keys[c]];
                }
                r
            })
            .collect()
    }

    /// ∂q0/∂p at rest: K ∂q0/∂p = ∂f/∂p on every coordinate but the travel.
    pub(super) fn rest(&mut self, q0: &[f64; N]) -> Vec<State<N>> {
        let ctx = self.ctx;
        let u = rest_inputs(self.ctx.model.info);
        let v = [0.0; N];
        let travel = ctx.roles.travel;
        let mut k = (self.ctx.model.stiffness)(ctx.pre, q0, &v, &u);
        for j in 0..N {
            k[travel][j] = 0.0;
            k[j][travel] = 0.0;
        }
        k[travel][travel] = 1.0;
        (self.ctx.model.parameter_jacobian)(ctx.pre, q0, &v, &u, &[0.0; N], &mut self.jp);
        self.jacobians += 1;
        let mut columns = vec![<State<N> as Vector>::zero(); self.keys.len()];
        for (&c, column) in self.keys.iter().zip(columns.iter_mut()) {
            if c == self.np {
                continue;
            }
            let mut rhs: [f64; N] = std::array::from_fn(|i| self.jp[i * self.np + c]);
            rhs[travel] = 0.0;
            column.q = solve_spd(&k, &rhs).unwrap_or([f64::NAN; N]);
        }
        columns
    }

    /// An event at (s, y) reached in `mode`: how it moves with each column, and the columns
    /// of the state there moving with it.
    pub(super) fn cross(
        &mut self,
        case: &ModelCase,
        event: Event,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        columns: &[State<N>],
    ) -> Result<Crossing<N>, Error> {
        let before = self.ctx.rate(s, y, mode);
        // An event at ignition (a rocket released at once that slides back at once) stays
        // there: the launch cannot start earlier. Elsewhere its motion needs a crossing with a
        // rate.
        let ds = if s == 0.0 {
            vec![0.0; columns.len()]
        } else {
            self.event_motion(case, event, s, y, mode, columns, &before)
        };
        if ds.iter().any(|d| !d.is_finite()) {
            return Err(Error::Integration {
                failure: Failure::NonFinite,
                time: s * s,
                step: None,
                reason: format!(
                    "the {} at t = {:.9} s is a touch, not a crossing (its event function has no rate there), so its motion with the keys is not defined",
                    event_name(event, self.ctx.roles),
                    s * s
                ),
            });
        }
        // y(s_e(p); p): the state at the event, moving with it.
        let total = columns
            .iter()
            .zip(&ds)
            .map(|(c, d)| *c + before * *d)
            .collect();
        Ok(Crossing { ds, total })
    }

    /// The jump of the columns where the mode changes to `after` at an event at (s, y):
    /// S⁺ = R(S⁻ + F⁻ ds_e/dp) − F⁺ ds_e/dp, from the moving columns `total`.
    pub(super) fn jump(
        &self,
        s: f64,
        y: &State<N>,
        after: &Mode,
        total: &[State<N>],
        ds: &[f64],
        columns: &mut [State<N>],
    ) {
        let travel = self.ctx.roles.travel;
        let mut y_after = *y;
        if after.held {
            y_after.q[travel] = 0.0;
            y_after.v[travel] = 0.0;
        }
        let after_rate = self.ctx.rate(s, &y_after, after);
        for (column, (moving, d)) in columns.iter_mut().zip(total.iter().zip(ds)) {
            let mut next = *moving - after_rate * *d;
            if after.held {
                next.q[travel] = 0.0;
                next.v[travel] = 0.0;
            }
            *column = next;
        }
    }

    /// ds_e/dp of an event at (s, y) reached in a mode with rate F.
    fn event_motion(
        &mut self,
        case: &ModelCase,
        event: Event,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        columns: &[State<N>],
        rate: &State<N>,
    ) -> Vec<f64> {
        let ctx = self.ctx;
        let info = self.ctx.model.info;
        let travel = ctx.roles.travel;
        let (numerators, denominator): (Vec<f64>, f64) = match event {
            Event::Exit | Event::SlideBack => {
                let length = info.parameter("ramp_length");
                let n = columns
                    .iter()
                    .zip(&self.keys)
                    .map(|(d, &c)| {
                        let exit = event == Event::Exit && Some(c) == length;
                        d.q[travel] - if exit { 1.0 } else { 0.0 }
                    })
                    .collect();
                (n, rate.q[travel])
            }
            Event::Release => {
                // g = F_p − m g (sin β + μ cos β), β = elevation − ξ1.
                let r = &case.resolved;
                let (mass, gravity) = (
                    r.get("rocket_mass").unwrap_or(0.0),
                    r.get("gravity").unwrap_or(0.0),
                );
                let beta = ctx.elevation - ctx.pitch.map_or(0.0, |i| y.q[i]);
                let (sin, cos) = beta.sin_cos();
                let mu = ctx.friction;
                let weight = ctx.rocket_weight;
                let along = sin + mu * cos;
                // ∂g/∂ξ1 = W (cos β − μ sin β).
                let tilt = weight * (cos - mu * sin);
                let mut partial = vec![0.0; self.np + 1];
                let mut set = |key: &str, value: f64| {
                    if let Some(k) = info.parameter(key) {
                        partial[k] = value;
                    }
                };
                set("rocket_mass", -gravity * along);
                set("gravity", -mass * along);
                set("friction", -weight * cos);
                set("elevation_deg", -tilt * std::f64::consts::PI / 180.0);
                partial[self.np] = ctx.thrust.at_sqrt_time(s);
                let pitch = |d: &State<N>| ctx.pitch.map_or(0.0, |i| tilt * d.q[i]);
                let n = columns
                    .iter()
                    .zip(&self.keys)
                    .map(|(d, &c)| pitch(d) + partial[c])
                    .collect();
                let slope = ctx.thrust_scale * ctx.thrust.slope_in_sqrt_time(s);
                (n, pitch(rate) + slope)
            }
            Event::Rerelease => {
                // g = the rocket's free acceleration along the ramp.
                let sliding = Mode {
                    held: false,
                    held_again: false,
                    ..mode.clone()
                };
                let mut da = vec![[0.0; N]; columns.len()];
                self.accelerations(s, y, &sliding, columns, Source::Parameters, &mut da);
                let mut dt = [[0.0; N]];
                self.accelerations(s, y, &sliding, &[*rate], Source::Time, &mut dt);
                (da.iter().map(|a| a[travel]).collect(), dt[0][travel])
            }
            Event::LiftOff(k) | Event::Leave(k) | Event::Land(k) => {
                let row = ctx.roles.supports[k].output;
                let n = self.output(s, y, mode, Row::Output(row), columns, true);
                let d = self.output(s, y, mode, Row::Output(row), &[*rate], false)[0];
                (n, d)
            }
        };
        numerators.iter().map(|n| -n / denominator).collect()
    }
}

/// An extreme to differentiate: which outcome, which output row, its sign, where.
struct Request {
    value_outcome: &'static str,
    /// The outcome of its time, where the row's rate is differentiated (outputs, not the
    /// observed quantities, whose rates read the accelerations).
    time_outcome: Option<&'static str>,
    row: Row,
    sign: f64,
    reached: Reached,
}

/// A row of the outputs or of the observed quantities.
#[derive(Clone, Copy)]
pub(super) enum Row {
    Output(usize),
    Observed(usize),
}

/// The sensitivities of a launch of a model.
pub fn sensitivities<const N: usize>(
    model: Functions<N>,
    case: &ModelCase,
    settings: &Settings,
) -> Result<Sensitivities, Error> {
    let info = model.info;
    if !info.sensitivities {
        return Err(Error::usage(
            "model",
            format!(
                "`model`: model {} has no derived Jacobians for sensitivities; these have: {}",
                info.name,
                crate::model::registry::models()
                    .iter()
                    .filter(|m| m.sensitivities)
                    .map(|m| m.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    let mut trace = Trace::<N>::default();
    let launch =
        run::simulate(model, case, settings, Some(&mut trace), None).map_err(|(e, _)| e)?;
    let summary = &launch.summary;
    let roles = Roles::of(info)?;
    let pre = (model.prepare)(&case.resolved.parameters);
    let ctx = Context::new(model, case, &roles, &pre)?;
    let q0 = trace
        .rest
        .expect("a traced launch records its resting state");
    let mut walk = Walk {
        replay: Replay::new(&ctx, (0..=info.parameters.len()).collect()),
        ctx: &ctx,
        case,
        mode: trace.initial.clone().expect("and its initial mode"),
        columns: vec![],
        work: TangentWork::default(),
        raw: vec![],
    };
    let requests = extremes(info, &roles, &trace.extremes);
    walk.rest(&q0, &requests, summary.release_time_s == Some(0.0));
    for (index, item) in trace.items.iter().enumerate() {
        let here = |r: &&Request| match r.reached.place {
            Place::Inside { item, .. } | Place::End { item } => item == index,
            Place::Rest => false,
        };
        let local: Vec<&Request> = requests.iter().filter(here).collect();
        let goes_on = match item {
            Item::Step(step) => {
                walk.step(step, &local);
                true
            }
            Item::Event { .. } => walk.event(item, &local)?,
        };
        if !goes_on {
            break;
        }
    }
    if walk.replay.singular || ctx.singular.get().is_some() {
        return Err(Error::Integration {
            failure: Failure::SingularMassMatrix,
            time: f64::NAN,
            step: None,
            reason: "the mass matrix is not positive definite along the launch".into(),
        });
    }

    let (parameters, values, outcomes) = by_key(&model, case, summary, &walk.raw)?;
    Ok(Sensitivities {
        model: info.name.to_string(),
        parameters,
        values,
        outcomes,
        launch_evaluations: summary.counters.evaluations,
        jacobian_evaluations: walk.replay.jacobians,
    })
}

/// An outcome's raw derivatives (by the model's parameters, then the thrust scale) and how
/// they were found.
type Raw = (&'static str, Vec<f64>, String);

/// The walk along a launch's trace: the tangent columns carried from the resting state step
/// by step, and the raw derivatives of each outcome met on the way.
struct Walk<'a, const N: usize> {
    replay: Replay<'a, N>,
    ctx: &'a Context<'a, N>,
    case: &'a ModelCase,
    /// The mode of the stretch being walked.
    mode: Mode,
    /// ∂y/∂p, one column per key.
    columns: Vec<State<N>>,
    work: TangentWork<State<N>>,
    raw: Vec<Raw>,
}

impl<const N: usize> Walk<'_, N> {
    fn push(&mut self, outcome: &'static str, derivatives: Vec<f64>, how: String) {
        self.raw.push((outcome, derivatives, how));
    }

    /// Zeros for an outcome that does not move with the keys.
    fn zeros(&self) -> Vec<f64> {
        vec![0.0; self.replay.np + 1]
    }

    /// The resting state's columns, and the extremes reached at rest.
    fn rest(&mut self, q0: &[f64; N], requests: &[Request], released_at_ignition: bool) {
        self.columns = self.replay.rest(q0);
        if released_at_ignition {
            let zeros = self.zeros();
            self.push(
                "release_time_s",
                zeros,
                "at ignition: the thrust overcomes weight and friction at once".into(),
            );
        }
        let y_rest = Phase {
            q: *q0,
            v: [0.0; N],
        };
        for r in requests.iter().filter(|r| r.reached.place == Place::Rest) {
            let d = self
                .replay
                .output(0.0, &y_rest, &self.mode, r.row, &self.columns, true);
            self.push(
                r.value_outcome,
                d.iter().map(|x| x * r.sign).collect(),
                "at rest".into(),
            );
            if let Some(time) = r.time_outcome {
                let zeros = self.zeros();
                self.push(time, zeros, "at rest".into());
            }
        }
    }

    /// An extreme at s inside a stretch that starts at (x0, y0) with rate f0: step to it
    /// exactly; its value by the envelope theorem, its time by implicit differentiation of
    /// the rate's zero.
    fn inside(&mut self, (x0, y0, f0): (f64, &State<N>, &State<N>), r: &Request, s: f64) {
        let (ctx, mode) = (self.ctx, &self.mode);
        let mut rate = |x: f64, y: &State<N>| ctx.rate(x, y, mode);
        let (y, k) = exact_step(&mut rate, x0, y0, f0, s - x0);
        let mut at = self.columns.clone();
        let replay = &mut self.replay;
        tangent_step(
            x0,
            s - x0,
            y0,
            &k,
            &mut at,
            &mut self.work,
            |x, y, dy, dk| replay.stage(x, y, mode, dy, dk),
        );
        let value = replay.output(s, &y, mode, r.row, &at, true);
        let t = s * s;
        let how = format!("rate zero at t = {t:.6} s (envelope theorem)");
        let timed = match (r.time_outcome, r.row) {
            (Some(time), Row::Output(row)) => {
                let rate_row = Row::Output(ctx.model.info.outputs.len() + row);
                let n = replay.output(s, &y, mode, rate_row, &at, true);
                let f = ctx.rate(s, &y, mode);
                let d = replay.output(s, &y, mode, rate_row, &[f], false)[0];
                Some((time, n.iter().map(|n| -2.0 * s * n / d).collect()))
            }
            _ => None,
        };
        self.push(
            r.value_outcome,
            value.iter().map(|x| x * r.sign).collect(),
            how.clone(),
        );
        if let Some((time, d)) = timed {
            self.push(time, d, how);
        }
    }

    /// A whole step: its extremes inside, its columns carried to its end, its extremes at
    /// the end (where the rate is zero to the integration error, as inside).
    fn step(&mut self, step: &Step<Phase<N>>, local: &[&Request]) {
        for r in local {
            if let Place::Inside { s, .. } = r.reached.place {
                self.inside((step.x0, &step.y0, &step.f0), r, s);
            }
        }
        let (replay, mode) = (&mut self.replay, &self.mode);
        tangent_step(
            step.x0,
            step.x1 - step.x0,
            &step.y0,
            step.dopri5_stages()
                .expect("a traced launch integrates with DOPRI5"),
            &mut self.columns,
            &mut self.work,
            |x, y, dy, dk| replay.stage(x, y, mode, dy, dk),
        );
        for r in local
            .iter()
            .filter(|r| matches!(r.reached.place, Place::End { .. }))
        {
            let value =
                self.replay
                    .output(step.x1, &step.y1, &self.mode, r.row, &self.columns, true);
            self.push(
                r.value_outcome,
                value.iter().map(|x| x * r.sign).collect(),
                format!("step end at t = {:.6} s", step.x1 * step.x1),
            );
            if let Some(time) = r.time_outcome {
                let zeros = self.zeros();
                self.push(
                    time,
                    zeros,
                    "at a step's end (time not differentiated)".into(),
                );
            }
        }
    }

    /// A traced event: its extremes inside the stretch to it, the columns carried to it, how
    /// it moves with the keys, the outcomes read there, and the columns' jump into the mode
    /// after it. Whether the launch goes on past it.
    fn event(&mut self, item: &Item<N>, local: &[&Request]) -> Result<bool, Error> {
        let Item::Event {
            x0,
            h,
            y0,
            k,
            y,
            event,
            after,
            ends,
            releases,
        } = item
        else {
            return Ok(true);
        };
        for r in local {
            if let Place::Inside { s, .. } = r.reached.place {
                self.inside((*x0, y0, &k[0]), r, s);
            }
        }
        let (replay, mode) = (&mut self.replay, &self.mode);
        tangent_step(
            *x0,
            *h,
            y0,
            k,
            &mut self.columns,
            &mut self.work,
            |x, y, dy, dk| replay.stage(x, y, mode, dy, dk),
        );
        let s = x0 + h;
        let Crossing { ds, total, .. } =
            self.replay
                .cross(self.case, *event, s, y, &self.mode, &self.columns)?;
        let dt: Vec<f64> = ds.iter().map(|d| 2.0 * s * d).collect();
        let t = s * s;
        let roles = self.ctx.roles;
        let name = event_name(*event, roles);
        if *releases {
            self.push(
                "release_time_s",
                dt.clone(),
                format!("{name} at t = {t:.6} s"),
            );
        }
        if *event == Event::Exit {
            let how = format!("exit at t = {t:.6} s");
            self.push("exit_time_s", dt.clone(), how.clone());
            self.push(
                "exit_speed_m_s",
                total.iter().map(|c| c.v[roles.travel]).collect(),
                how.clone(),
            );
            if let Some(i) = roles.tip {
                let n_out = self.ctx.model.info.outputs.len();
                let d = self
                    .replay
                    .output(s, y, &self.mode, Row::Output(i), &total, true);
                self.push("tip_deflection_at_exit_m", d, how.clone());
                let d = self
                    .replay
                    .output(s, y, &self.mode, Row::Output(n_out + i), &total, true);
                self.push("tip_velocity_at_exit_m_s", d, how.clone());
            }
        }
        for r in local
            .iter()
            .filter(|r| matches!(r.reached.place, Place::End { .. }))
        {
            let value = self.replay.output(s, y, &self.mode, r.row, &total, true);
            let how = format!("{name} at t = {t:.6} s");
            self.push(
                r.value_outcome,
                value.iter().map(|x| x * r.sign).collect(),
                how.clone(),
            );
            if let Some(time) = r.time_outcome {
                self.push(time, dt.clone(), how);
            }
        }
        if *ends {
            return Ok(false);
        }
        self.replay
            .jump(s, y, after, &total, &ds, &mut self.columns);
        self.mode = after.clone();
        Ok(true)
    }
}

/// The extremes inside the model to differentiate, and where they were reached.
fn extremes(info: &ModelInfo, roles: &Roles, watch: &Watch) -> Vec<Request> {
    let mut requests = vec![];
    for (name, value, time) in [
        (
            "A",
            "min_ground_compression_a_m",
            "min_ground_compression_a_time_s",
        ),
        (
            "D",
            "min_ground_compression_d_m",
            "min_ground_compression_d_time_s",
        ),
    ] {
        let found = roles.supports.iter().position(|s| s.name == name);
        if let Some(k) = found {
            if let Some(reached) = watch.min_support[k] {
                requests.push(Request {
                    value_outcome: value,
                    time_outcome: Some(time),
                    row: Row::Output(roles.supports[k].output),
                    sign: 1.0,
                    reached,
                });
            }
        }
    }
    if let (Some(i), Some(reached)) = (roles.tip, watch.max_tip) {
        requests.push(Request {
            value_outcome: "max_abs_tip_deflection_m",
            time_outcome: Some("max_abs_tip_deflection_time_s"),
            row: Row::Output(i),
            sign: if reached.value < 0.0 { -1.0 } else { 1.0 },
            reached,
        });
    }
    for outcome in LOAD_OUTCOMES {
        let (Some(i), Some(reached)) = (
            info.observed(&outcome.observed),
            watch.loads.reached(info, outcome),
        ) else {
            continue;
        };
        let absolute = outcome.extreme == Extreme::Absolute && reached.value < 0.0;
        requests.push(Request {
            value_outcome: &outcome.key,
            time_outcome: None,
            row: Row::Observed(i),
            sign: if absolute { -1.0 } else { 1.0 },
            reached,
        });
    }
    requests
}

/// The raw derivatives (by the model's parameters, then the thrust scale) as outcomes by the
/// keys the user sets: the keys, their values and the outcomes.
#[allow(clippy::type_complexity)]
fn by_key<const N: usize>(
    model: &Functions<N>,
    case: &ModelCase,
    summary: &super::summary::Summary,
    raw: &[(&'static str, Vec<f64>, String)],
) -> Result<(Vec<String>, Vec<f64>, Vec<Outcome>), Error> {
    let info = model.info;
    let np = info.parameters.len();
    // Chain to the keys as the user sets them: a derived default follows its keys.
    let chain = chain_matrix(model, &case.resolved.parameters, &case.resolved.given);
    let mut keys: Vec<String> = info.parameters.iter().map(|p| p.key.to_string()).collect();
    keys.push("thrust_scale".into());
    let mut values = case.resolved.parameters.clone();
    values.push(case.resolved.thrust_scale);
    let mut outcomes = vec![];
    // Each outcome's value by its key in the summary's JSON, the one list of its keys.
    let json = serde_json::to_value(summary).expect("a summary serialises");
    for (key, _) in self::outcomes() {
        let Some((_, d, at)) = raw.iter().find(|r| r.0 == key) else {
            continue;
        };
        let Some(value) = json.get(key).and_then(|v| v.as_f64()) else {
            continue;
        };
        let derivatives: Vec<f64> = (0..=np)
            .map(|k| (0..=np).map(|c| d[c] * chain[c][k]).sum())
            .collect();
        if derivatives.iter().any(|d| !d.is_finite()) {
            return Err(Error::Integration {
                failure: Failure::NonFinite,
                time: f64::NAN,
                step: None,
                reason: format!("the derivatives of {key} are not finite ({at})"),
            });
        }
        let elasticities = derivatives
            .iter()
            .zip(&values)
            .map(|(d, p)| (value != 0.0 && *p != 0.0).then(|| d * p / value))
            .collect();
        outcomes.push(Outcome {
            key: key.to_string(),
            value,
            derivatives,
            elasticities,
            at: at.clone(),
        });
    }
    Ok((keys, values, outcomes))
}

/// d(model parameter or thrust scale)/d(key): the identity, plus, for each derived
/// parameter the user did not set, the derivatives of its default (chains followed).
pub(super) fn chain_matrix<const N: usize>(
    model: &Functions<N>,
    p: &[f64],
    given: &[bool],
) -> Vec<Vec<f64>> {
    let info = model.info;
    let np = info.parameters.len();
    let derived: Vec<usize> = (0..np)
        .filter(|&i| matches!(info.parameters[i].default, Default::Derived(_)))
        .collect();
    let mut jacobian = vec![0.0; derived.len() * np];
    (model.default_jacobian)(p, &mut jacobian);
    let mut chain: Vec<Vec<f64>> = (0..=np)
        .map(|i| (0..=np).map(|k| if i == k { 1.0 } else { 0.0 }).collect())
        .collect();
    // T = I + D T, D nilpotent (a derived default depends on others, never on itself).
    for _ in 0..derived.len() {
        let mut next = chain.clone();
        for (row, &i) in derived.iter().enumerate() {
            if given[i] {
                continue;
            }
            for k in 0..=np {
                let through: f64 = (0..np)
                    .filter(|&j| j != i)
                    .map(|j| jacobian[row * np + j] * chain[j][k])
                    .sum();
                next[i][k] = if k == i { 1.0 } else { 0.0 } + through;
            }
        }
        chain = next;
    }
    chain
}

/// Every outcome whose derivatives are reported: (summary key, what it is).
pub fn outcomes() -> impl Iterator<Item = (&'static str, &'static str)> {
    OUTCOMES
        .iter()
        .copied()
        .chain(LOAD_OUTCOMES.iter().map(|o| (&*o.key, &*o.description)))
}

/// An event in words.
fn event_name(event: Event, roles: &Roles) -> String {
    match event {
        Event::Release => "release".into(),
        Event::Rerelease => "release after the launcher stops pressing the rocket back".into(),
        Event::SlideBack => "slide back".into(),
        Event::Exit => "exit".into(),
        Event::LiftOff(k) => format!("lift-off of {}", roles.supports[k].name),
        Event::Leave(k) => format!("{} leaving the ground", roles.supports[k].name),
        Event::Land(k) => format!("{} landing", roles.supports[k].name),
    }
}
