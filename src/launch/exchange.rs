//! A launch as a system of first-order equations in time for another tool: an importer that
//! integrates it itself (an FMI Model Exchange) or asks it to step (Co-Simulation).
//!
//! The state is x = (q, q̇) in time t; its derivative is (q̇, q̈) with q̈ from M q̈ = f in the
//! current mode (held: ξ̈2 = 0). Event indicators watch the release, the exit, a slide back to
//! the pivot and each support's compression; at an event the mode changes as in a launch
//! (`Context::mode_after`, the same rule) and the exit ends the simulation, so both
//! interfaces stop where `launcher simulate` does. The supports stay on the paper's bilateral
//! springs; a compression that reaches zero is recorded as the lift-off, as a launch reports
//! it. Directional derivatives come from the derived Jacobians, not differences. Co-Simulation
//! steps with DOPRI5 in s = √t, the launch's own variable, locating events inside a step.

use serde::{Deserialize, Serialize};

use super::context::{Context, Event, Mode, State};
use super::loads::load_values;
use super::rest::static_state;
use super::roles::Roles;
use crate::case::thrust::Units;
use crate::case::{Case, ModelCase, Thrust};
use crate::error::Error;
use crate::model::{registry, Functions, ModelInfo, Prepared, Visitor};
use crate::numerics::events::locate;
use crate::numerics::integrator::{Integrator, Method, Options};
use crate::numerics::linalg::{cholesky, cholesky_solve};
use crate::numerics::vector::Phase;

/// What an exchange records of a launch's events.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Events {
    /// The release [s].
    pub release_time_s: Option<f64>,
    /// The exit [s].
    pub exit_time_s: Option<f64>,
    /// The rocket's speed along the ramp at the exit [m/s].
    pub exit_speed_m_s: Option<f64>,
    /// The first time a support's compression reached zero [s].
    pub lift_off_time_s: Option<f64>,
}

/// Everything that makes an exchange's state: what an FMU saves and restores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub t: f64,
    pub x: Vec<f64>,
    pub held: bool,
    pub held_again: bool,
    pub contact: Vec<bool>,
    pub thrust_input: Option<f64>,
    pub events: Events,
    pub terminated: bool,
}

/// A launch as equations in time, for any model.
pub trait System: Send {
    /// The number of event indicators.
    fn indicator_count(&self) -> usize;
    /// What each indicator watches.
    fn indicator_names(&self) -> Vec<String>;
    /// The state and everything the exchange keeps.
    fn snapshot(&self) -> Snapshot;
    /// Restore a snapshot.
    fn restore(&mut self, snapshot: &Snapshot) -> Result<(), Error>;
    /// Set the time and the state.
    fn set(&mut self, t: f64, x: &[f64]);
    /// Drive the thrust from outside (N), or from the case's thrust with `None`.
    fn set_thrust(&mut self, thrust: Option<f64>);
    /// dx/dt at the current time and state.
    fn derivatives(&self) -> Vec<f64>;
    /// The event indicators: each changes sign at its event.
    fn indicators(&self) -> Vec<f64>;
    /// Handle the events at the current state: the new mode (and state, where the rocket is
    /// held again); true when the launch has ended.
    fn handle_events(&mut self) -> bool;
    /// The model's outputs then its loads (observed quantities).
    fn outputs(&self) -> Vec<f64>;
    /// The thrust acting now [N].
    fn thrust(&self) -> f64;
    /// The directional derivatives of (dx/dt, outputs) along dx and a thrust change.
    fn directional(&self, dx: &[f64], dthrust: f64) -> (Vec<f64>, Vec<f64>);
    /// Step from the current time to `t_end` with the tool's integrator, stopping at the
    /// exit; returns the time reached.
    fn step_to(&mut self, t_end: f64, rtol: f64) -> Result<f64, Error>;
}

/// The exchange of a model for a case, started at rest.
pub fn system(case: &Case, model: &'static ModelInfo) -> Result<Box<dyn System>, Error> {
    let case = case.for_model(model)?;
    struct Make(ModelCase);
    impl Visitor for Make {
        type Output = Result<Box<dyn System>, Error>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            Ok(Box::new(Exchange::new(model, self.0)?))
        }
    }
    registry::visit(model.name, Make(case))?
}

struct Exchange<const N: usize> {
    model: Functions<N>,
    case: ModelCase,
    roles: Roles,
    /// The case's parameters prepared once: every call's context borrows them.
    pre: Prepared,
    /// A thrust of 1 N at every time: an outside thrust F acts as F times it.
    unit: Thrust,
    t: f64,
    x: State<N>,
    mode: Mode,
    thrust_input: Option<f64>,
    events: Events,
    terminated: bool,
}

impl<const N: usize> Exchange<N> {
    fn new(model: Functions<N>, case: ModelCase) -> Result<Self, Error> {
        let roles = Roles::of(model.info)?;
        let pre = (model.prepare)(&case.resolved.parameters);
        let (x, mode) = {
            let ctx = Context::new(model, &case, &roles, &pre)?;
            let q = static_state(&model, ctx.pre, Some(roles.travel)).map_err(|reason| {
                Error::Implausible {
                    reason,
                    keys: vec![],
                }
            })?;
            (Phase { q, v: [0.0; N] }, ctx.initial_mode())
        };
        Ok(Exchange {
            model,
            case,
            roles,
            pre,
            unit: Thrust::Table(vec![(0.0, 1.0), (1e9, 1.0)], Units::default()),
            t: 0.0,
            x,
            mode,
            thrust_input: None,
            events: Events::default(),
            terminated: false,
        })
    }

    /// The context of the case, with the outside thrust if one drives it.
    fn context(&self) -> Context<'_, N> {
        let mut ctx = Context::new(self.model, &self.case, &self.roles, &self.pre)
            .expect("the case made a context when the exchange started");
        if let Some(f) = self.thrust_input {
            ctx.thrust = &self.unit;
            ctx.thrust_scale = f;
        }
        ctx
    }

    /// The indicators at (s, y) in the current mode: release (or re-release), exit, slide
    /// back, then each support's compression. One that cannot happen in the mode is +1.
    fn indicators_at(&self, ctx: &Context<N>, s: f64, y: &State<N>) -> Vec<f64> {
        let mode = &self.mode;
        let mut z = vec![1.0; self.indicator_count()];
        if mode.held {
            let e = if mode.held_again {
                Event::Rerelease
            } else {
                Event::Release
            };
            // Rising through zero releases: the indicator is its negative's sign-flipped
            // margin, so that every indicator fires on becoming negative.
            z[0] = -ctx.g(e, s, y, mode);
        } else {
            z[1] = -ctx.g(Event::Exit, s, y, mode);
            // Offset by a nanometre: at the release ξ2 is exactly 0 and must not read as a
            // crossing.
            z[2] = ctx.g(Event::SlideBack, s, y, mode) + 1e-9;
        }
        if self.events.lift_off_time_s.is_none() {
            let out = ctx.outputs(s, y, mode);
            for (k, support) in self.roles.supports.iter().enumerate() {
                z[3 + k] = out[support.output];
            }
        }
        z
    }

    /// Apply the event whose indicator is negative at (s, y): true at the exit.
    fn apply(&mut self, s: f64) -> bool {
        let t = s * s;
        let travel = self.roles.travel;
        let (z, mode) = {
            let ctx = self.context();
            let z = self.indicators_at(&ctx, s, &self.x);
            let mode = match (self.mode.held, self.mode.held_again) {
                _ if z[1] <= 0.0 || (z[0] > 0.0 && z[2] > 0.0) => self.mode.clone(),
                (true, false) => ctx.mode_after(Event::Release, s, &self.x, &self.mode),
                (true, true) => ctx.mode_after(Event::Rerelease, s, &self.x, &self.mode),
                (false, _) => ctx.mode_after(Event::SlideBack, s, &self.x, &self.mode),
            };
            (z, mode)
        };
        if self.events.lift_off_time_s.is_none() && z[3..].iter().any(|z| *z <= 0.0) {
            self.events.lift_off_time_s = Some(t);
        }
        if z[1] <= 0.0 {
            self.events.exit_time_s = Some(t);
            self.events.exit_speed_m_s = Some(self.x.v[travel]);
            return true;
        }
        if !mode.held && self.events.release_time_s.is_none() {
            self.events.release_time_s = Some(t);
        }
        if mode.held {
            self.x.q[travel] = 0.0;
            self.x.v[travel] = 0.0;
        }
        self.mode = mode;
        false
    }
}

impl<const N: usize> System for Exchange<N> {
    fn indicator_count(&self) -> usize {
        3 + self.roles.supports.len()
    }

    fn indicator_names(&self) -> Vec<String> {
        let mut names: Vec<String> = ["release", "exit", "slide_back"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        for s in &self.roles.supports {
            names.push(format!("compression_{}", s.name.to_lowercase()));
        }
        names
    }

    fn snapshot(&self) -> Snapshot {
        Snapshot {
            t: self.t,
            x: self.x.q.iter().chain(&self.x.v).copied().collect(),
            held: self.mode.held,
            held_again: self.mode.held_again,
            contact: self.mode.contact.clone(),
            thrust_input: self.thrust_input,
            events: self.events.clone(),
            terminated: self.terminated,
        }
    }

    fn restore(&mut self, s: &Snapshot) -> Result<(), Error> {
        if s.x.len() != 2 * N || s.contact.len() != self.roles.supports.len() {
            return Err(Error::usage(
                "state",
                format!(
                    "a saved state of another model (its state has {} numbers, this model's {})",
                    s.x.len(),
                    2 * N
                ),
            ));
        }
        self.set(s.t, &s.x);
        self.mode = Mode {
            held: s.held,
            held_again: s.held_again,
            contact: s.contact.clone(),
        };
        self.thrust_input = s.thrust_input;
        self.events = s.events.clone();
        self.terminated = s.terminated;
        Ok(())
    }

    fn set(&mut self, t: f64, x: &[f64]) {
        self.t = t;
        self.x = Phase {
            q: std::array::from_fn(|i| x[i]),
            v: std::array::from_fn(|i| x[N + i]),
        };
    }

    fn set_thrust(&mut self, thrust: Option<f64>) {
        self.thrust_input = thrust;
    }

    fn derivatives(&self) -> Vec<f64> {
        let ctx = self.context();
        let a = ctx
            .accelerations(self.t.max(0.0).sqrt(), &self.x, &self.mode)
            .unwrap_or([f64::NAN; N]);
        self.x.v.iter().chain(&a).copied().collect()
    }

    fn indicators(&self) -> Vec<f64> {
        let ctx = self.context();
        self.indicators_at(&ctx, self.t.max(0.0).sqrt(), &self.x)
    }

    fn handle_events(&mut self) -> bool {
        let ends = self.apply(self.t.max(0.0).sqrt());
        self.terminated |= ends;
        ends
    }

    fn outputs(&self) -> Vec<f64> {
        let ctx = self.context();
        let s = self.t.max(0.0).sqrt();
        let n_out = self.model.info.outputs.len();
        let n_obs = self.model.info.observed.len();
        let out = ctx.outputs(s, &self.x, &self.mode);
        let u = ctx.inputs(s, &self.mode);
        let a = ctx
            .accelerations(s, &self.x, &self.mode)
            .unwrap_or([f64::NAN; N]);
        let loads = load_values(&self.model, ctx.pre, &self.x, &u, &a);
        out[..n_out]
            .iter()
            .chain(&loads[..n_obs])
            .copied()
            .collect()
    }

    fn thrust(&self) -> f64 {
        let ctx = self.context();
        ctx.inputs(self.t.max(0.0).sqrt(), &self.mode)[self.roles.thrust]
    }

    fn directional(&self, dx: &[f64], dthrust: f64) -> (Vec<f64>, Vec<f64>) {
        let ctx = self.context();
        let model = &self.model;
        let info = model.info;
        let s = self.t.max(0.0).sqrt();
        let (y, mode) = (&self.x, &self.mode);
        let u = ctx.inputs(s, mode);
        let (m, f) = ctx.system(s, y, mode);
        let nan = (
            vec![f64::NAN; 2 * N],
            vec![f64::NAN; info.outputs.len() + info.observed.len()],
        );
        let Some(l) = cholesky(&m) else {
            return nan;
        };
        let a = cholesky_solve(&l, &f);
        // M ∂q̈ = ∂r/∂q dq + ∂r/∂q̇ dq̇ + ∂r/∂u du, r = f − M q̈ at q̈ held.
        let (jq, jv) = (model.jacobians)(ctx.pre, &y.q, &y.v, &u, &a);
        let nu = info.inputs.len();
        let mut ju = vec![0.0; N * nu];
        (model.input_jacobian)(ctx.pre, &y.q, &y.v, &u, &a, &mut ju);
        let thrust = self.roles.thrust;
        let mut rhs = [0.0; N];
        for i in 0..N {
            rhs[i] = (0..N)
                .map(|j| jq[i][j] * dx[j] + jv[i][j] * dx[N + j])
                .sum::<f64>()
                + ju[i * nu + thrust] * dthrust;
        }
        if mode.held {
            rhs[self.roles.travel] = 0.0;
        }
        let da = cholesky_solve(&l, &rhs);
        let derivatives = dx[N..].iter().chain(&da).copied().collect();
        // The outputs and loads read (q, q̇) and the inputs only as their contacts jump.
        let (n_out, n_obs) = (info.outputs.len(), info.observed.len());
        let mut oj = vec![0.0; 2 * n_out * 2 * N];
        (model.output_jacobian)(ctx.pre, &y.q, &y.v, &u, &mut oj);
        let mut bj = vec![0.0; n_obs * 2 * N];
        (model.observed_jacobian)(ctx.pre, &y.q, &y.v, &u, &mut bj);
        let along = |row: &[f64]| -> f64 { (0..2 * N).map(|j| row[j] * dx[j]).sum() };
        let outputs = oj
            .chunks(2 * N)
            .take(n_out)
            .chain(bj.chunks(2 * N))
            .map(along)
            .collect();
        (derivatives, outputs)
    }

    fn step_to(&mut self, t_end: f64, rtol: f64) -> Result<f64, Error> {
        let s_end = t_end.max(0.0).sqrt();
        let options = Options {
            rtol,
            atol: rtol * 1e-3,
            ..Options::default()
        };
        let failed = |e: crate::numerics::integrator::StepError| Error::Integration {
            failure: e.failure,
            time: e.x * e.x,
            step: Some(e.h),
            reason: e.to_string(),
        };
        let mut s = self.t.max(0.0).sqrt();
        // An event already due (a rocket released at ignition) is handled before stepping.
        while !self.terminated && self.indicators().iter().any(|z| *z <= 0.0) {
            if self.handle_events() {
                return Ok(self.t);
            }
        }
        while s < s_end && !self.terminated {
            // One stretch in the current mode, to the end or to the first event.
            let (reached, y, event) = {
                let ctx = self.context();
                let mode = self.mode.clone();
                let rate = |x: f64, y: &State<N>| ctx.rate(x, y, &mode);
                let mut integrator =
                    Integrator::new(Method::Dopri5, rate, s, self.x, s_end, options)
                        .map_err(failed)?;
                let (mut x, mut y) = (s, self.x);
                let mut z0 = self.indicators_at(&ctx, x, &y);
                let mut event = false;
                while x < s_end {
                    let mut step = integrator.step(s_end).map_err(failed)?;
                    integrator.densify(&mut step);
                    let z1 = self.indicators_at(&ctx, step.x1, &step.y1);
                    // The earliest indicator to turn negative inside the step.
                    let mut first: Option<f64> = None;
                    for k in 0..z1.len() {
                        if z0[k] > 0.0 && z1[k] <= 0.0 {
                            let g = |x: f64, y: &State<N>| self.indicators_at(&ctx, x, y)[k];
                            let tol = 1e-15 * step.x1.max(1.0);
                            let at = locate(&step, g, z0[k], (step.x1, z1[k]), tol);
                            first = Some(first.map_or(at, |f: f64| f.min(at)));
                        }
                    }
                    if let Some(at) = first {
                        (x, y, event) = (at, step.at(at), true);
                        break;
                    }
                    (x, y, z0) = (step.x1, step.y1, z1);
                }
                (x, y, event)
            };
            s = reached;
            self.x = y;
            self.t = s * s;
            if event && self.handle_events() {
                return Ok(self.t);
            }
        }
        Ok(self.t)
    }
}
