//! A record's channels as a launch predicts them, with their exact derivatives with respect
//! to chosen keys: what a fit of the model to measured records needs (`studies::fit`).
//!
//! The launch runs once with a trace; the trace is replayed with the variational equations
//! (`sensitivity.rs`), the tangent columns carried across every event, and at each sample time
//! one exact Runge–Kutta step from the start of the step that holds it gives the state and,
//! differentiated inside, its columns S = ∂y/∂p. A channel is then read at the sample with its
//! derivative:
//!
//! - a coordinate or its rate: the column's entry;
//! - an output, its rate, or an observed quantity (a load): the derived Jacobians in the state
//!   and in the parameters;
//! - an output's acceleration, G(y, p)·(q̇, q̈) with G the output rates' rows of the output
//!   Jacobian: G·(∂q̇, ∂q̈) with ∂q̈ from the variational equations, plus the change of G itself
//!   along (S, ∂p), which needs second derivatives of the outputs the models do not derive; it
//!   is taken by a central difference of the derived G at the sample (no extra launch; it is
//!   of the order of the outputs' curvature times the motion, a small part).

use super::context::{Context, Mode, State};
use super::loads::load_values;
use super::roles::Roles;
use super::run;
use super::sensitivity::{chain_matrix, Replay, Row, Source};
use super::series::{columns, output_accelerations, state_columns};
use super::trace::{Item, Trace};
use super::Settings;
use crate::case::ModelCase;
use crate::error::Error;
use crate::model::{Functions, ModelInfo, Prepared};
use crate::numerics::dopri5::{exact_step, tangent_step, TangentWork};
use crate::numerics::vector::Phase;

/// What a channel of a record is, in the model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Channel {
    /// A coordinate.
    Coordinate(usize),
    /// A coordinate's rate.
    CoordinateRate(usize),
    /// An output.
    Output(usize),
    /// An output's rate.
    OutputRate(usize),
    /// An output's acceleration.
    OutputAcceleration(usize),
    /// An observed quantity (a load).
    Observed(usize),
}

/// The channel of a series column name, if it is one a fit can use. The names are the
/// series' own (`series::columns`): time, the coordinates, their rates, the outputs, their
/// rates and accelerations (`state_columns`), then the observed quantities.
pub fn channel(info: &ModelInfo, roles: &Roles, name: &str) -> Option<Channel> {
    let (n, o) = (info.coordinates.len(), info.outputs.len());
    let state = state_columns(info).len();
    let index = columns(info, roles).iter().position(|c| c.key == name)?;
    let k = index.checked_sub(1)?;
    Some(match k {
        k if k < n => Channel::Coordinate(k),
        k if k < 2 * n => Channel::CoordinateRate(k - n),
        k if k < 2 * n + o => Channel::Output(k - 2 * n),
        k if k < 2 * n + 2 * o => Channel::OutputRate(k - 2 * n - o),
        k if k < 2 * n + 3 * o => Channel::OutputAcceleration(k - 2 * n - 2 * o),
        _ if index < state + info.observed.len() => Channel::Observed(index - state),
        _ => return None,
    })
}

/// The names of every channel a fit can use, for errors.
pub fn channel_names(info: &ModelInfo, roles: &Roles) -> Vec<String> {
    columns(info, roles)
        .into_iter()
        .map(|c| c.key)
        .filter(|name| channel(info, roles, name).is_some())
        .collect()
}

/// The channels at the samples, with their derivatives.
#[derive(Clone, Debug)]
pub struct Predicted {
    /// values[channel][sample].
    pub values: Vec<Vec<f64>>,
    /// derivatives[channel][sample][key], in the order the keys were asked for.
    pub derivatives: Vec<Vec<Vec<f64>>>,
}

/// The channels of a launch at the times `t` (ascending), each with its derivatives with
/// respect to the keys `keys` (indices into the model's parameters, the model's parameter
/// count for `thrust_scale`), total as the user sets them (a derived default follows).
pub fn predict<const N: usize>(
    model: Functions<N>,
    case: &ModelCase,
    settings: &Settings,
    t: &[f64],
    channels: &[Channel],
    keys: &[usize],
) -> Result<Predicted, Error> {
    let info = model.info;
    let np = info.parameters.len();
    let mut trace = Trace::<N>::default();
    let launch =
        run::simulate(model, case, settings, Some(&mut trace), None).map_err(|(e, _)| e)?;
    let roles = Roles::of(info)?;
    let pre = (model.prepare)(&case.resolved.parameters);
    let ctx = Context::new(model, case, &roles, &pre)?;
    // Only the columns the asked keys reach, through the derived defaults.
    let chain = chain_matrix(&model, &case.resolved.parameters, &case.resolved.given);
    let raw: Vec<usize> = (0..=np)
        .filter(|&c| keys.iter().any(|&k| chain[c][k] != 0.0))
        .collect();
    let mut replay = Replay::new(&ctx, raw.clone());
    let mut reader = Reader {
        model: &model,
        shifts: shifts(&model, case, &raw),
        values: vec![Vec::with_capacity(t.len()); channels.len()],
        raw: vec![Vec::with_capacity(t.len()); channels.len()],
    };
    let q0 = trace
        .rest
        .expect("a traced launch records its resting state");
    let mut mode = trace.initial.clone().expect("and its initial mode");
    let mut columns = replay.rest(&q0);
    let s_of: Vec<f64> = t.iter().map(|t| t.sqrt()).collect();
    let mut next = 0;
    let rest = Phase { q: q0, v: [0.0; N] };
    while next < t.len() && s_of[next] == 0.0 {
        reader.read(&mut replay, 0.0, &rest, &mode, &columns, channels);
        next += 1;
    }
    let mut work = TangentWork::default();
    for item in &trace.items {
        if next == t.len() {
            break;
        }
        // The stretch of the item: from x0 over h, in the item's mode.
        let (x0, h, y0, f0) = match item {
            Item::Step(step) => (step.x0, step.x1 - step.x0, &step.y0, &step.f0),
            Item::Event { x0, h, y0, k, .. } => (*x0, *h, y0, &k[0]),
        };
        while next < t.len() && s_of[next] <= x0 + h {
            let to = s_of[next] - x0;
            let mut rate = |x: f64, y: &State<N>| ctx.rate(x, y, &mode);
            let (y, k) = exact_step(&mut rate, x0, y0, f0, to);
            let mut at = columns.clone();
            tangent_step(x0, to, y0, &k, &mut at, &mut work, |x, y, dy, dk| {
                replay.stage(x, y, &mode, dy, dk)
            });
            reader.read(&mut replay, s_of[next], &y, &mode, &at, channels);
            next += 1;
        }
        match item {
            Item::Step(step) => tangent_step(
                step.x0,
                h,
                &step.y0,
                step.dopri5_stages()
                    .expect("a traced launch integrates with DOPRI5"),
                &mut columns,
                &mut work,
                |x, y, dy, dk| replay.stage(x, y, &mode, dy, dk),
            ),
            Item::Event {
                y,
                event,
                after,
                ends,
                k,
                ..
            } => {
                tangent_step(x0, h, y0, k, &mut columns, &mut work, |x, y, dy, dk| {
                    replay.stage(x, y, &mode, dy, dk)
                });
                if *ends {
                    break;
                }
                let s = x0 + h;
                let crossing = replay.cross(case, *event, s, y, &mode, &columns)?;
                replay.jump(s, y, after, &crossing.total, &crossing.ds, &mut columns);
                mode = after.clone();
            }
        }
    }
    let exit_time_s = launch.summary.exit_time_s;
    if next < t.len() {
        let end = trace.items.last().map_or(0.0, |item| match item {
            Item::Step(step) => step.x1 * step.x1,
            Item::Event { x0, h, .. } => (x0 + h) * (x0 + h),
        });
        return Err(Error::usage(
            "record",
            format!(
                "the record runs to t = {:.6} s, past the end of the launch at t = {end:.6} s{}; the fit compares the launch on the ramp (select the record's part with `to`)",
                t[t.len() - 1],
                if exit_time_s.is_some() { " (the exit)" } else { "" }
            ),
        ));
    }
    if replay.singular || ctx.singular.get().is_some() {
        return Err(Error::usage(
            "case",
            "the mass matrix is not positive definite along the launch",
        ));
    }
    // To the keys as the user sets them.
    let derivatives = reader
        .raw
        .iter()
        .map(|samples| {
            samples
                .iter()
                .map(|d| {
                    keys.iter()
                        .map(|&k| raw.iter().zip(d).map(|(&c, d)| d * chain[c][k]).sum())
                        .collect()
                })
                .collect()
        })
        .collect();
    Ok(Predicted {
        values: reader.values,
        derivatives,
    })
}

/// How a column moves the parameters for the central difference of the outputs' G: the step
/// and the parameters prepared a step either side (none for the thrust scale, which G does
/// not read). Once per prediction, not per sample.
struct Shift {
    eps: f64,
    prepared: Option<[Prepared; 2]>,
}

/// The shift of each column `keys` (a model parameter < P, the thrust scale P): 1e-6 of the
/// key's value (1e-6 in its unit where the key is zero).
fn shifts<const N: usize>(model: &Functions<N>, case: &ModelCase, keys: &[usize]) -> Vec<Shift> {
    let parameters = &case.resolved.parameters;
    keys.iter()
        .map(|&k| {
            let value = parameters
                .get(k)
                .copied()
                .unwrap_or(case.resolved.thrust_scale);
            let eps = 1e-6 * if value != 0.0 { value.abs() } else { 1.0 };
            let prepared = (k < parameters.len()).then(|| {
                [1.0, -1.0].map(|sign| {
                    let mut p = parameters.clone();
                    p[k] += sign * eps;
                    (model.prepare)(&p)
                })
            });
            Shift { eps, prepared }
        })
        .collect()
}

/// Reads the channels at a sample, with their derivatives along the replay's columns.
struct Reader<'a, const N: usize> {
    model: &'a Functions<N>,
    /// Per column of the replay.
    shifts: Vec<Shift>,
    values: Vec<Vec<f64>>,
    /// raw[channel][sample][column].
    raw: Vec<Vec<Vec<f64>>>,
}

impl<const N: usize> Reader<'_, N> {
    fn read(
        &mut self,
        replay: &mut Replay<N>,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        columns: &[State<N>],
        channels: &[Channel],
    ) {
        let ctx = replay.context();
        let n_out = self.model.info.outputs.len();
        let u = ctx.inputs(s, mode);
        let a = ctx.accelerations(s, y, mode).unwrap_or([f64::NAN; N]);
        let outputs = ctx.outputs(s, y, mode);
        // What several channels share, once per sample.
        let loads = channels
            .iter()
            .any(|c| matches!(c, Channel::Observed(_)))
            .then(|| load_values(self.model, ctx.pre, y, &u, &a));
        let accelerations = channels
            .iter()
            .any(|c| matches!(c, Channel::OutputAcceleration(_)))
            .then(|| {
                let values = output_accelerations(self.model, ctx.pre, y, &u, &a);
                (values, self.accelerations(replay, s, y, mode, columns, &a))
            });
        for (c, channel) in channels.iter().enumerate() {
            let (value, d) = match *channel {
                Channel::Coordinate(j) => (y.q[j], columns.iter().map(|d| d.q[j]).collect()),
                Channel::CoordinateRate(j) => (y.v[j], columns.iter().map(|d| d.v[j]).collect()),
                Channel::Output(i) => (
                    outputs[i],
                    replay.output(s, y, mode, Row::Output(i), columns, true),
                ),
                Channel::OutputRate(i) => (
                    outputs[n_out + i],
                    replay.output(s, y, mode, Row::Output(n_out + i), columns, true),
                ),
                Channel::Observed(i) => (
                    loads.as_ref().expect("computed for an observed channel")[i],
                    replay.output(s, y, mode, Row::Observed(i), columns, true),
                ),
                Channel::OutputAcceleration(i) => {
                    let (values, derivatives) = accelerations
                        .as_ref()
                        .expect("computed for an acceleration");
                    (values[i], derivatives[i].clone())
                }
            };
            self.values[c].push(value);
            self.raw[c].push(d);
        }
    }

    /// The derivatives of every output's acceleration G(y, p)·(q̇, q̈) along each column,
    /// [output][column].
    fn accelerations(
        &self,
        replay: &mut Replay<N>,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        columns: &[State<N>],
        a: &[f64; N],
    ) -> Vec<Vec<f64>> {
        let model = self.model;
        let n_out = model.info.outputs.len();
        let ctx = replay.context();
        let u = ctx.inputs(s, mode);
        let mut da = vec![[0.0; N]; columns.len()];
        replay.accelerations(s, y, mode, columns, Source::Parameters, &mut da);
        // The output rates' rows of G at (pre, q, q̇).
        let rates = |pre: &Prepared, q: &[f64; N], v: &[f64; N]| -> Vec<f64> {
            let mut jacobian = vec![0.0; 2 * n_out * 2 * N];
            (model.output_jacobian)(pre, q, v, &u, &mut jacobian);
            jacobian.split_off(n_out * 2 * N)
        };
        let apply = |g: &[f64], v: &[f64; N], a: &[f64; N]| -> f64 {
            (0..N).map(|j| g[j] * v[j] + g[N + j] * a[j]).sum()
        };
        let g = rates(ctx.pre, &y.q, &y.v);
        let mut out = vec![Vec::with_capacity(columns.len()); n_out];
        for ((d, da), shift) in columns.iter().zip(&da).zip(&self.shifts) {
            // The change of G itself along (S, ∂p), applied to the sample's (q̇, q̈): a
            // central difference moving the state by eps times its own change per unit of
            // the key.
            let eps = shift.eps;
            let shifted = |k: usize, sign: f64| {
                let q = std::array::from_fn(|j| y.q[j] + sign * eps * d.q[j]);
                let v = std::array::from_fn(|j| y.v[j] + sign * eps * d.v[j]);
                let pre = shift.prepared.as_ref().map_or(ctx.pre, |p| &p[k]);
                rates(pre, &q, &v)
            };
            let (plus, minus) = (shifted(0, 1.0), shifted(1, -1.0));
            for (i, out) in out.iter_mut().enumerate() {
                let row = i * 2 * N..(i + 1) * 2 * N;
                // G·(∂q̇, ∂q̈), exact: G is linear in what it is applied to.
                let exact = apply(&g[row.clone()], &d.v, da);
                let change = (apply(&plus[row.clone()], &y.v, a) - apply(&minus[row], &y.v, a))
                    / (2.0 * eps);
                out.push(exact + change);
            }
        }
        out
    }
}
