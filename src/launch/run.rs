//! One launch of any launcher model: the resting state, the hold on the ramp, the release, the
//! slide and the exit, with supports that stay on the ground (bilateral springs, as in the
//! paper) or can leave it and land again (unilateral), every event located on the
//! integrator's dense output and then landed on exactly with one more Runge–Kutta step.
//!
//! The independent variable is s = √t. The paper's thrust fits contain √t, whose slope is
//! infinite at t = 0; in s they are polynomials and the equations are smooth, so the start
//! costs a handful of steps instead of thousands (dy/ds = 2s · dy/dt).

use super::context::{Context, Event, Mode, Outputs, State};
use super::extremes::{interior, scan, Place, Watch};
use super::loads::{Probe, MOMENT_FIELD};
use super::rest::{blame, implausibility, implausible_error, rest_inputs, static_state};
use super::roles::Roles;
use super::series::{columns, record, unit_key};
use super::statics;
use super::summary::{ContactChange, Diagram, Extremes, Launch, LiftOff, Series, Summary, AT_EXIT};
use super::trace::{Item, Trace};
use super::{no_launch, AfterLiftOff, Outcome, Settings};
use crate::case::ModelCase;
use crate::error::{Error, Failure};
use crate::model::Functions;
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::{Counters, Integrator, Method, Options, Step, StepError};
use crate::numerics::vector::{Phase, Vector};

/// Simulate one launch of a model; with a trace, record what its sensitivities need. The
/// launcher starts at rest, or (in a salvo) in the motion `start` that the previous rocket
/// left it in, with this rocket held at the pivot.
pub fn simulate<const N: usize>(
    model: Functions<N>,
    case: &ModelCase,
    settings: &Settings,
    trace: Option<&mut Trace<N>>,
    start: Option<&Phase<N>>,
) -> Outcome {
    settings.check().map_err(no_launch)?;
    let roles = Roles::of(model.info).map_err(no_launch)?;
    let pre = (model.prepare)(&case.resolved.parameters);
    let ctx: Context<N> = Context::new(model, case, &roles, &pre).map_err(no_launch)?;
    let mut run = Run::start(case, settings, &ctx, trace, start).map_err(no_launch)?;
    let ended = run.integrate();
    run.finish(ended)
}

/// What a launch does after a step.
pub enum Next {
    /// Take the next step.
    Step,
    /// The mode changed: start a new integration from [`Run::segment`].
    Restart,
    /// The launch ended (or failed).
    Done(Result<(), Error>),
}

/// What a launch asks of its integrator besides the steps: a step's continuous extension,
/// exact steps to an event, single evaluations, and the work done.
pub trait StepOps<Y: Vector> {
    /// Complete the continuous extension of the step just taken.
    fn densify(&mut self, step: &mut Step<Y>);
    /// The state at `step.x0 + h` by one step of the method from the step's start, with
    /// DOPRI5's stages.
    fn exact_step(&mut self, step: &Step<Y>, h: f64) -> (Y, Option<[Y; 6]>);
    /// f(x, y).
    fn rate(&mut self, x: f64, y: &Y) -> Y;
    /// The work done since the segment began.
    fn counters(&self) -> Counters;
}

impl<Y: Vector, F: FnMut(f64, &Y) -> Y> StepOps<Y> for Integrator<Y, F> {
    fn densify(&mut self, step: &mut Step<Y>) {
        Integrator::densify(self, step)
    }
    fn exact_step(&mut self, step: &Step<Y>, h: f64) -> (Y, Option<[Y; 6]>) {
        Integrator::exact_step(self, step, h)
    }
    fn rate(&mut self, x: f64, y: &Y) -> Y {
        Integrator::rate(self, x, y)
    }
    fn counters(&self) -> Counters {
        Integrator::counters(self)
    }
}

/// One launch in progress: everything its steps update, so that an integrator of one launch
/// or of several in lanes can drive it step by step.
pub struct Run<'c, 't, const N: usize> {
    case: &'c ModelCase,
    settings: &'c Settings,
    ctx: &'c Context<'c, N>,
    trace: Option<&'t mut Trace<N>>,
    summary: Summary,
    series: Series,
    inside: Watch,
    outside: Watch,
    mode: Mode,
    lifted: Option<f64>,
    /// The index the next trace item gets (counted with or without a trace).
    item: usize,
    next_output: usize,
    counters: Counters,
    /// Where the current segment starts (s, state).
    s: f64,
    y: Phase<N>,
    /// The events of the current segment's mode, and the outputs at the last step's end.
    events: Vec<(Event, Direction)>,
    ends: Option<(f64, Outputs)>,
    /// Events in a row that changed the mode where the segment started.
    stalled: usize,
    /// The integration's method, options and end.
    pub method: Method,
    pub options: Options,
    pub s_max: f64,
}

const EVENT_TOL: f64 = 1e-15;

/// The most events in a row that change the mode without the launch moving on.
const MOST_STALLED: usize = 20;

impl<'c, 't, const N: usize> Run<'c, 't, N> {
    /// The launch set up at its start: the resting state (refused if outside the model), the
    /// summary and watches empty, held at the pivot (or released at once).
    pub fn start(
        case: &'c ModelCase,
        settings: &'c Settings,
        ctx: &'c Context<'c, N>,
        mut trace: Option<&'t mut Trace<N>>,
        start: Option<&Phase<N>>,
    ) -> Result<Self, Error> {
        let model = &ctx.model;
        let info = model.info;
        let roles = ctx.roles;
        let r = &case.resolved;
        let key = |k: &str| r.get(k);
        // The resting state, and whether the model can describe it.
        let travel = roles.travel;
        let q0 =
            static_state(model, ctx.pre, Some(travel)).map_err(|reason| Error::Implausible {
                reason,
                keys: vec![],
            })?;
        let mut y = Phase { q: q0, v: [0.0; N] };
        let mut mode = ctx.initial_mode();
        let rest_outputs = ctx.outputs(0.0, &y, &mode);
        let start_outputs = match start {
            Some(start) => {
                y = *start;
                y.q[travel] = 0.0;
                y.v[travel] = 0.0;
                ctx.outputs(0.0, &y, &mode)
            }
            None => rest_outputs,
        };
        let compressions: Vec<(String, f64)> = roles
            .supports
            .iter()
            .map(|s| (s.name.clone(), rest_outputs[s.output]))
            .collect();
        let mut warnings = r.implausible.clone();
        if let Some(reason) = implausibility(model, &r.parameters, &q0, &compressions) {
            if settings.allow_implausible {
                warnings.push(reason);
            } else {
                // Blame the parameters that move the offending quantity most.
                let mut limits = [0.0; N];
                (model.small_motion)(&r.parameters, &mut limits);
                let worst = (0..N).filter(|&i| limits[i] > 0.0).max_by(|&a, &b| {
                    (q0[a].abs() / limits[a]).total_cmp(&(q0[b].abs() / limits[b]))
                });
                let support = roles
                    .supports
                    .iter()
                    .zip(&compressions)
                    .find(|(_, c)| c.1 < 0.0)
                    .map(|(s, _)| s.output);
                let blamed = match (support, worst) {
                    (Some(output), _) => blame(model, &r.parameters, Some(travel), &|pre, q| {
                        let mut out = vec![0.0; 2 * model.info.outputs.len()];
                        (model.outputs)(pre, q, &[0.0; N], &rest_inputs(model.info), &mut out);
                        out[output]
                    }),
                    (None, Some(i)) => blame(model, &r.parameters, Some(travel), &|_, q| q[i]),
                    _ => vec![],
                };
                return Err(implausible_error(reason, &blamed));
            }
        }
        let mut static_state = std::collections::BTreeMap::new();
        for (i, c) in info.coordinates.iter().enumerate() {
            if i != travel {
                static_state.insert(format!("{}_{}", c.key, c.unit), q0[i]);
            }
        }
        for (o, v) in info.outputs.iter().zip(&rest_outputs) {
            if !o.key.starts_with("rocket_") {
                static_state.insert(format!("{}_{}", o.key, o.unit), *v);
            }
        }
        let rest = Phase { q: q0, v: [0.0; N] };
        let rest_observed = ctx.observed_at_rest(&rest, &mode);
        let rest_moment = ctx.field_at_rest(MOMENT_FIELD, &rest, &mode);
        let n = info.observed.len();
        let loads_at_rest = rest_observed[..n].iter().chain(&rest_observed[2 * n..]);
        for (o, v) in info.loads().zip(loads_at_rest) {
            static_state.insert(format!("{}_{}", o.key, unit_key(o.unit)), *v);
        }
        let pitch = ctx.pitch.map_or(0.0, |i| q0[i]);
        if let (Some(&moment), Some(hand)) = (
            static_state.get("ramp_bending_moment_at_support_n_m"),
            statics::moment_over_support(&key, pitch),
        ) {
            warnings.extend(statics::unconverged_moment(info, moment, hand));
        }

        let mut summary = Summary {
            model: info.name.to_string(),
            thrust: if r.thrust_scale == 1.0 {
                case.thrust.describe()
            } else {
                format!("{} x {}", case.thrust.describe(), r.thrust_scale)
            },
            rocket_mass_kg: key("rocket_mass"),
            release_time_s: None,
            exit_time_s: None,
            exit_speed_m_s: None,
            tip_deflection_at_exit_m: None,
            tip_velocity_at_exit_m_s: None,
            ramp_angle_at_exit_rad: None,
            ramp_rate_at_exit_rad_s: None,
            at_exit: AT_EXIT.iter().map(|a| (a.key.to_string(), None)).collect(),
            extremes: Extremes::default(),
            allowables: r.allowables(),
            stable: None,
            ramp_within_allowable: None,
            tip_rising_at_exit: None,
            ramp_stress_within_allowable: None,
            static_state,
            ramp_bending_moment_diagram: rest_moment.map(|(at, values)| Diagram {
                position_m: at.to_vec(),
                at_rest_n_m: values.clone(),
                at_peak_n_m: values,
                peak_time_s: 0.0,
            }),
            lift_off: None,
            outside_model_after_s: None,
            outside_model: None,
            after_exit: None,
            stable_after_exit: None,
            ramp_within_allowable_after_exit: None,
            ramp_stress_within_allowable_after_exit: None,
            contact_changes: vec![],
            ended_by: "exit".into(),
            tip_deflection_sign_changes_s: vec![],
            thrust_clamped_from_s: None,
            thrust_beyond_range_after_s: None,
            warnings,
            counters: Counters::default(),
        };
        let mut inside = Watch::new(roles.supports.len(), info);
        let outside = Watch::new(roles.supports.len(), info);
        // The loads before ignition (thrust zero) and at its first instant, t = 0.
        inside.loads.offer(&rest_observed, 0.0, Place::Rest);
        let start = ctx.observed_from(0.0, &y, &mode, None);
        inside.loads.offer(&start.values, 0.0, Place::Rest);
        inside
            .loads
            .offer_peak(ctx.moment_peak(0.0, &y, &mode, &start.accelerations));
        for (k, support) in roles.supports.iter().enumerate() {
            inside.offer_support(k, start_outputs[support.output], 0.0, Place::Rest);
        }
        if let Some(i) = roles.tip {
            inside.offer_tip(start_outputs[i], 0.0, Place::Rest);
        }
        let series = Series {
            columns: if settings.output_step.is_some() {
                columns(info, roles)
            } else {
                vec![]
            },
            rows: vec![],
        };
        let next_output = 0usize;
        let lifted: Option<f64> = None;

        let s_max = settings.t_max.sqrt();
        let options = Options {
            rtol: settings.rtol,
            atol: settings.atol,
            max_step: 0.02,
            max_steps: settings.max_steps,
        };
        // The sensitivities differentiate DOPRI5's steps (`tangent_step`), so a traced launch
        // integrates with it whatever the settings say.
        let method = if trace.is_some() {
            Method::Dopri5
        } else {
            settings.method
        };
        let counters = Counters::default();
        let s = 0.0;
        // A thrust that already overcomes weight and friction at ignition releases at once.
        if ctx.release_margin(0.0, &y) >= 0.0 {
            mode.held = false;
            summary.release_time_s = Some(0.0);
        }

        if let Some(trace) = trace.as_deref_mut() {
            trace.rest = Some(q0);
            trace.initial = Some(mode.clone());
        }
        // The index the next trace item gets (counted with or without a trace).
        let item = 0usize;

        let events = ctx.events(&mode, settings.contact, lifted.is_some());
        Ok(Run {
            case,
            settings,
            ctx,
            trace,
            summary,
            series,
            inside,
            outside,
            mode,
            lifted,
            item,
            next_output,
            counters,
            s,
            y,
            events,
            ends: None,
            stalled: 0,
            method,
            options,
            s_max,
        })
    }

    /// Where the next segment starts: s, the state and the mode (whose rate it integrates);
    /// resets what the segment's steps share.
    pub fn segment(&mut self) -> (f64, Phase<N>, Mode) {
        self.events = self
            .ctx
            .events(&self.mode, self.settings.contact, self.lifted.is_some());
        self.ends = None;
        (self.s, self.y, self.mode.clone())
    }

    /// An integration error: the integrator failed at s = `x` with step `h` (if it got so far).
    pub fn failed(&mut self, e: StepError, h: Option<f64>, counters: Counters) -> Error {
        self.counters += counters;
        integration_error(
            self.ctx,
            e.failure,
            e.x * e.x,
            h.map(|h| h.abs() * 2.0 * e.x),
            e.to_string(),
        )
    }

    /// Integrate the launch to its end, one segment (mode) at a time.
    fn integrate(&mut self) -> Result<(), Error> {
        loop {
            let (s, y, mode) = self.segment();
            let ctx = self.ctx;
            let f = move |s: f64, y: &State<N>| ctx.rate(s, y, &mode);
            let mut integrator = Integrator::new(self.method, f, s, y, self.s_max, self.options)
                .map_err(|e| integration_error(ctx, e.failure, s * s, None, e.to_string()))?;
            loop {
                let mut step = match integrator.step(self.s_max) {
                    Ok(step) => step,
                    Err(e) => {
                        let e = StepError {
                            x: integrator.x(),
                            ..e
                        };
                        return Err(self.failed(e, Some(integrator.h()), integrator.counters()));
                    }
                };
                match self.on_step(&mut step, &mut integrator) {
                    Next::Step => {}
                    Next::Restart => break,
                    Next::Done(ended) => return ended,
                }
            }
        }
    }

    /// Take in one accepted step: outputs, events, samples, extremes; land on the first event
    /// and change the mode, or end the launch.
    pub fn on_step(&mut self, step: &mut Step<Phase<N>>, ops: &mut impl StepOps<Phase<N>>) -> Next {
        // The outputs at the step's ends, once: the start's are the last step's end.
        let o0 = match self.ends.take() {
            Some((x, o)) if x == step.x0 => o,
            _ => self.ctx.outputs(step.x0, &step.y0, &self.mode),
        };
        let o1 = self.ctx.outputs(step.x1, &step.y1, &self.mode);
        self.ends = Some((step.x1, o1));
        // Land on the first event before anything is read of the step, so that the samples,
        // the extremes and the event itself all end at the landed state.
        let landed = self
            .first_event(step, ops, (&o0, &o1))
            .map(|(located, event)| self.land(step, ops, located, event));
        let end = match &landed {
            None => End {
                s: step.x1,
                y: step.y1,
                outputs: o1,
            },
            Some(l) => l.end,
        };
        self.sample(step, ops, end.s, (&o0, &o1));
        self.observe(step, ops, &end, &o0);
        match landed {
            None => self.step_taken(step, ops),
            Some(landed) => self.on_event(step, ops, landed),
        }
    }

    /// Land exactly on the event located at `located` in the step, with one more Runge–Kutta
    /// step from the step's start.
    fn land(
        &self,
        step: &Step<Phase<N>>,
        ops: &mut impl StepOps<Phase<N>>,
        located: f64,
        event: Event,
    ) -> Landed<N> {
        let (s, y, stages) = land(ops, step, located, &|x, y: &State<N>| {
            self.ctx.g(event, x, y, &self.mode)
        });
        Landed {
            event,
            end: End {
                s,
                y,
                outputs: self.ctx.outputs(s, &y, &self.mode),
            },
            stages,
        }
    }

    /// The first event inside the step that changes the mode or ends the launch, located.
    fn first_event(
        &self,
        step: &mut Step<Phase<N>>,
        ops: &mut impl StepOps<Phase<N>>,
        (o0, o1): (&Outputs, &Outputs),
    ) -> Option<(f64, Event)> {
        let mut first: Option<(f64, Event)> = None;
        for &(event, direction) in &self.events {
            let g = |x: f64, y: &State<N>| self.ctx.g(event, x, y, &self.mode);
            let g0 = self
                .ctx
                .g_with(event, step.x0, &step.y0, &self.mode, Some(o0));
            let g1 = self
                .ctx
                .g_with(event, step.x1, &step.y1, &self.mode, Some(o1));
            if direction.crosses(g0, g1) {
                ops.densify(step);
                let at = locate(step, g, g0, (step.x1, g1), EVENT_TOL);
                if first.is_none_or(|(x, _)| at < x) {
                    first = Some((at, event));
                }
            }
        }
        first
    }

    /// The series' samples up to `s_end`, this part of the step.
    fn sample(
        &mut self,
        step: &mut Step<Phase<N>>,
        ops: &mut impl StepOps<Phase<N>>,
        s_end: f64,
        (o0, o1): (&Outputs, &Outputs),
    ) {
        // The continuous extension (three more evaluations with DOP853) only where
        // something inside the step is sampled or located.
        let sampled = self
            .settings
            .output_step
            .is_some_and(|dt| (self.next_output as f64 * dt).sqrt() <= s_end);
        if sampled || interior(self.ctx, (o0, o1)) {
            ops.densify(step);
        }
        if let Some(dt) = self.settings.output_step {
            while (self.next_output as f64 * dt).sqrt() <= s_end {
                let t = self.next_output as f64 * dt;
                let in_model = self.lifted.is_none_or(|l| t <= l);
                record(
                    self.ctx,
                    &mut self.series,
                    t,
                    &step.at(t.sqrt()),
                    &self.mode,
                    in_model,
                );
                self.next_output += 1;
            }
        }
    }

    /// Extremes, loads and sign changes over the step up to its `end` (observers, not
    /// events).
    fn observe(
        &mut self,
        step: &mut Step<Phase<N>>,
        ops: &mut impl StepOps<Phase<N>>,
        end: &End<N>,
        o0: &Outputs,
    ) {
        let watch = if self.lifted.is_some() {
            &mut self.outside
        } else {
            &mut self.inside
        };
        scan(
            self.ctx,
            step,
            self.item,
            (end.s, &end.outputs),
            &self.mode,
            o0,
            watch,
            &mut self.summary.tip_deflection_sign_changes_s,
            EVENT_TOL,
        );
        let (ctx, mode) = (self.ctx, &self.mode);
        let probe = Probe {
            observed: &|x, y, rate| ctx.observed_from(x, y, mode, rate),
            rates: &|x, y| ctx.observed_rates(x, y, mode),
            accelerated: &|x, y, rate| ctx.accelerated(x, y, mode, rate),
            peak: &|x, y, a| ctx.moment_peak(x, y, mode, a),
            time: |s| s * s,
        };
        watch.loads.scan(
            &probe,
            step,
            &mut |s| ops.densify(s),
            (self.item, end.s, &end.y),
            mode,
            EVENT_TOL,
        );
    }

    /// A step taken whole: traced, and the launch given up past t_max.
    fn step_taken(&mut self, step: &Step<Phase<N>>, ops: &mut impl StepOps<Phase<N>>) -> Next {
        let travel = self.ctx.roles.travel;
        if let Some(trace) = self.trace.as_deref_mut() {
            trace.items.push(Item::Step(*step));
        }
        self.item += 1;
        if step.x1 >= self.s_max {
            self.counters += ops.counters();
            let reason = match self.summary.release_time_s {
                None => {
                    let mut why = "the thrust never overcomes G5(sin β + μ cos β): the rocket is never released".to_string();
                    // A table read in newtons whose thrust is a thousandth of the weight's
                    // order was most likely written in kN.
                    let peak = self.ctx.thrust.newton_table_peak().map(|p| p * self.ctx.thrust_scale);
                    if let Some(peak) = peak.filter(|&p| p > 0.0 && p * 1000.0 > self.ctx.rocket_weight && p < self.ctx.rocket_weight) {
                        why.push_str(&format!(
                            "; the table's largest thrust is {peak} N against the rocket's weight of {:.0} N: if it is in kN, say so in its header (`t [s], F [kN]`)",
                            self.ctx.rocket_weight
                        ));
                    }
                    why
                }
                Some(r) if self.mode.held => format!(
                    "the rocket was released at t = {r:.6} s, then slid back to the pivot, where the latch holds it: the thrust no longer overcomes G5(sin β + μ cos β) by t_max = {} s",
                    self.settings.t_max
                ),
                Some(_) => format!(
                    "the rocket has not left the ramp by t_max = {} s",
                    self.settings.t_max
                ),
            };
            self.y = step.y1;
            return Next::Done(Err(Error::NoExit {
                reason: stall_reason(&reason, self.settings.t_max, &self.y, travel),
            }));
        }
        Next::Step
    }

    /// Land exactly on the event located at `located` in the step, and change the mode or end
    /// the launch.
    fn on_event(
        &mut self,
        step: &Step<Phase<N>>,
        ops: &mut impl StepOps<Phase<N>>,
        landed: Landed<N>,
    ) -> Next {
        let roles = self.ctx.roles;
        let travel = roles.travel;
        let n_out = self.ctx.model.info.outputs.len();
        let (
            event,
            End {
                s: s_event,
                y: y_event,
                outputs: out,
            },
        ) = (landed.event, landed.end);
        let released = self.summary.release_time_s.is_some();
        self.counters += ops.counters();
        let t_event = s_event * s_event;
        match event {
            Event::Exit => {
                self.summary.exit_time_s = Some(t_event);
                self.summary.exit_speed_m_s = Some(y_event.v[travel]);
                if let Some(i) = roles.tip {
                    self.summary.tip_deflection_at_exit_m = Some(out[i]);
                    self.summary.tip_velocity_at_exit_m_s = Some(out[n_out + i]);
                    self.summary.tip_rising_at_exit = Some(out[n_out + i] >= 0.0);
                }
                if let Some(i) = roles.tip_direction {
                    self.summary.ramp_angle_at_exit_rad = Some(out[i]);
                    self.summary.ramp_rate_at_exit_rad_s = Some(out[n_out + i]);
                }
                for (a, i) in AT_EXIT.iter().zip(&roles.at_exit) {
                    if let Some(i) = i {
                        let value = out[if a.rate { n_out + i } else { *i }];
                        self.summary.at_exit.insert(a.key.to_string(), Some(value));
                    }
                }
                if self.settings.output_step.is_some()
                    && self.series.rows.last().is_none_or(|r| r[0] < t_event)
                {
                    record(
                        self.ctx,
                        &mut self.series,
                        t_event,
                        &y_event,
                        &self.mode,
                        self.lifted.is_none(),
                    );
                }
                self.trace_event(step, &landed, Effect::Ends);
                self.y = y_event;
                return Next::Done(Ok(()));
            }
            Event::LiftOff(k) => {
                self.summary.lift_off = Some(LiftOff {
                    time_s: t_event,
                    support: roles.supports[k].name.clone(),
                });
                self.inside.offer_support(
                    k,
                    0.0f64.min(out[roles.supports[k].output]),
                    t_event,
                    Place::End { item: self.item },
                );
                if self.settings.after_lift_off == AfterLiftOff::Stop {
                    self.summary.ended_by = "lift-off".into();
                    if self.settings.output_step.is_some() {
                        record(
                            self.ctx,
                            &mut self.series,
                            t_event,
                            &y_event,
                            &self.mode,
                            true,
                        );
                    }
                    self.trace_event(step, &landed, Effect::Ends);
                    self.y = y_event;
                    return Next::Done(Ok(()));
                }
                self.lifted = Some(t_event);
                self.summary.outside_model_after_s = Some(t_event);
            }
            Event::Leave(k) | Event::Land(k) => {
                let on = matches!(event, Event::Land(_));
                self.mode = self.ctx.mode_after(event, s_event, &y_event, &self.mode);
                if !on && self.summary.lift_off.is_none() {
                    self.summary.lift_off = Some(LiftOff {
                        time_s: t_event,
                        support: roles.supports[k].name.clone(),
                    });
                }
                self.summary.contact_changes.push(ContactChange {
                    time_s: t_event,
                    support: roles.supports[k].name.clone(),
                    in_contact: on,
                });
                if self.summary.contact_changes.len() > self.settings.max_contact_changes {
                    return Next::Done(Err(Error::Integration {
                            failure: Failure::TooManyContactChanges,
                            time: t_event,
                            step: None,
                            reason: format!(
                                "the supports changed contact more than {} times (chattering); raise `max_contact_changes` or add ground_damping",
                                self.settings.max_contact_changes
                            ),
                        }));
                }
            }
            Event::Release | Event::Rerelease => {
                self.mode = self.ctx.mode_after(event, s_event, &y_event, &self.mode);
                if !self.mode.held && self.summary.release_time_s.is_none() {
                    self.summary.release_time_s = Some(t_event);
                }
            }
            Event::SlideBack => {
                self.mode = self.ctx.mode_after(event, s_event, &y_event, &self.mode);
            }
        }
        let releases = !released && self.summary.release_time_s.is_some();
        self.trace_event(step, &landed, Effect::GoesOn { releases });
        self.item += 1;
        self.y = y_event;
        // The next stretch starts from the event's state, reset where the rocket is held.
        self.inside.loads.forget_ends();
        self.outside.loads.forget_ends();
        if self.mode.held {
            self.y.q[travel] = 0.0;
            self.y.v[travel] = 0.0;
        }
        self.stalled = if s_event > self.s {
            0
        } else {
            self.stalled + 1
        };
        if self.stalled > MOST_STALLED {
            return Next::Done(Err(Error::Integration {
                failure: Failure::Stalled,
                time: t_event,
                step: None,
                reason: format!(
                    "events changed the mode {MOST_STALLED} times at one instant without the launch moving on (the last: {event:?}); is the thrust discontinuous there?"
                ),
            }));
        }
        self.s = s_event;
        Next::Restart
    }

    /// Record an event on the trace, if the launch is traced, with the mode after it.
    fn trace_event(&mut self, step: &Step<Phase<N>>, landed: &Landed<N>, effect: Effect) {
        if let Some(trace) = self.trace.as_deref_mut() {
            trace
                .items
                .push(event_item(step, landed, &self.mode, effect));
        }
    }

    /// The launch's result once it has ended (`ended`) or failed: extremes, verdicts and the
    /// thrust's range, the partial launch of a rocket that never left.
    pub fn finish(self, ended: Result<(), Error>) -> Outcome {
        let Run {
            case,
            ctx,
            trace,
            mut summary,
            series,
            inside,
            outside,
            lifted,
            counters,
            y,
            ..
        } = self;
        let roles = ctx.roles;
        let r = &case.resolved;
        summary.counters = counters;
        let section_modulus = r.get("ramp_section_modulus");
        let mut in_model = inside.extremes(roles);
        in_model.loads = inside.loads.loads(ctx.model.info, section_modulus);
        if let (Some(d), Some(p)) = (
            &mut summary.ramp_bending_moment_diagram,
            &inside.loads.moment,
        ) {
            d.at_peak_n_m = p.stations.clone();
            d.peak_time_s = p.t;
        }
        if let Some(trace) = trace {
            trace.extremes = inside.clone();
        }
        summary.extremes = in_model;
        if lifted.is_some() {
            let mut after = outside.extremes(roles);
            after.loads = outside.loads.loads(ctx.model.info, section_modulus);
            summary.outside_model = Some(after);
        }
        let t_end = summary
            .exit_time_s
            .or(summary.lift_off.as_ref().map(|l| l.time_s));
        if let Some(t_end) = t_end {
            summary.thrust_clamped_from_s = case.thrust.clamped_from(t_end);
            let valid = case.thrust.valid_until();
            if t_end > valid {
                summary.thrust_beyond_range_after_s = Some(valid);
                summary.warnings.push(format!(
                    "the launch lasts {t_end:.3} s, past the {valid} s the thrust history describes ({}): {}",
                    case.thrust.describe(),
                    case.thrust.after_end()
                ));
            }
        }
        verdicts(&mut summary, roles);
        match ended {
            Ok(()) => {
                check_finite(&summary).map_err(|e| (e, None))?;
                Ok(Launch {
                    summary,
                    series,
                    final_state: y.q.iter().chain(&y.v).copied().collect(),
                })
            }
            Err(e @ Error::NoExit { .. }) => {
                summary.ended_by = "no exit".into();
                let partial = Launch {
                    summary,
                    series,
                    final_state: y.q.iter().chain(&y.v).copied().collect(),
                };
                Err((e, Some(Box::new(partial))))
            }
            Err(e) => Err((e, None)),
        }
    }
}

/// Where a rocket that did not leave the ramp was.
fn stall_reason<const N: usize>(reason: &str, t: f64, y: &Phase<N>, travel: usize) -> String {
    format!(
        "{reason}: at t = {t} s the rocket is at ξ2 = {:.6} m, moving at {:.6} m/s",
        y.q[travel], y.v[travel]
    )
}

fn integration_error<const N: usize>(
    ctx: &Context<N>,
    failure: Failure,
    time: f64,
    step: Option<f64>,
    reason: String,
) -> Error {
    match ctx.singular.get() {
        Some(t) => Error::Integration {
            failure: Failure::SingularMassMatrix,
            time: t,
            step,
            reason: format!("the mass matrix is not positive definite at t = {t:.9} s"),
        },
        None => Error::Integration {
            failure,
            time,
            step,
            reason,
        },
    }
}

/// The event's position and state to full accuracy: from the step's start, one exact
/// Runge–Kutta step to the located position, then Newton on g with its slope from the dense
/// output (a few steps more, once per event; the interpolant alone is an order less accurate).
/// With DOPRI5, also the landing step's stages (for the sensitivities).
fn land<const N: usize>(
    integrator: &mut impl StepOps<Phase<N>>,
    step: &Step<Phase<N>>,
    located: f64,
    g: &dyn Fn(f64, &Phase<N>) -> f64,
) -> (f64, Phase<N>, Option<[Phase<N>; 6]>) {
    let mut x = located;
    let h = step.x1 - step.x0;
    let at_start = (step.x0, step.y0, step.dopri5_stages().copied());
    let mut kept = at_start;
    // Newton's corrections assume g smooth. Where g jumps (a thrust table's step) they would
    // cross back to the side before the event, where it has not happened: the mode after it
    // would be decided there and undo it, again and again. So a correction is kept only on
    // the located side, or where its residual is far below the first (as a smooth g gives).
    let mut first: Option<f64> = None;
    for _ in 0..3 {
        if x <= step.x0 {
            break;
        }
        let (y, k) = integrator.exact_step(step, x - step.x0);
        let value = g(x, &y);
        let reference = *first.get_or_insert(value);
        let on_side =
            |v: f64| (v >= 0.0) == (reference >= 0.0) || v.abs() <= 1e-6 * reference.abs();
        if !on_side(value) {
            break;
        }
        kept = (x, y, k);
        let d = 1e-6 * h;
        let slope = (g(x + d, &step.at(x + d)) - g(x - d, &step.at(x - d))) / (2.0 * d);
        if !(slope.is_finite() && slope != 0.0 && value.is_finite()) {
            break;
        }
        let dx = value / slope;
        // Without stages to keep (DOP853), a correction this small is one Euler step from
        // the exact state, its error (dx/h)² ≤ 1e-16 of the state's scale, instead of
        // another full step.
        if k.is_none() && dx.abs() <= 1e-8 * h.abs() && x - dx > step.x0 {
            let f = integrator.rate(x, &y);
            let polished = (x - dx, y - f * dx, None);
            if on_side(g(polished.0, &polished.1)) {
                kept = polished;
            }
            break;
        }
        let next = (x - dx).clamp(step.x0, step.x1);
        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs() {
            break;
        }
        x = next;
    }
    kept
}

/// Where a stretch of a step ends: at the step's end, or at an event landed inside it.
#[derive(Clone, Copy)]
struct End<const N: usize> {
    s: f64,
    y: Phase<N>,
    outputs: Outputs,
}

/// An event landed on.
struct Landed<const N: usize> {
    event: Event,
    end: End<N>,
    /// The stages of the exact step from the step's start to it (DOPRI5).
    stages: Option<[Phase<N>; 6]>,
}

/// What an event does to a launch, as its trace records it.
#[derive(Clone, Copy)]
enum Effect {
    /// It ends the launch.
    Ends,
    /// The launch goes on; `releases`: it is the rocket's first release.
    GoesOn { releases: bool },
}

/// The trace's item of an event landed on by a partial step from the step's start.
fn event_item<const N: usize>(
    step: &Step<Phase<N>>,
    landed: &Landed<N>,
    after: &Mode,
    effect: Effect,
) -> Item<N> {
    Item::Event {
        x0: step.x0,
        h: landed.end.s - step.x0,
        y0: step.y0,
        // The trace is recorded with DOPRI5 only (see `simulate`).
        k: landed
            .stages
            .expect("a traced launch integrates with DOPRI5"),
        y: landed.end.y,
        event: landed.event,
        after: after.clone(),
        ends: matches!(effect, Effect::Ends),
        releases: matches!(effect, Effect::GoesOn { releases: true }),
    }
}

/// The verdicts, where the model can judge them.
fn verdicts(s: &mut Summary, roles: &Roles) {
    let e = &s.extremes;
    let allowable = s.allowables.allowable_tip_deflection_m;
    if !roles.supports.is_empty() {
        let compressed = [e.min_ground_compression_a_m, e.min_ground_compression_d_m]
            .iter()
            .flatten()
            .all(|&d| d >= 0.0);
        s.stable = Some(s.lift_off.is_none() && compressed);
    }
    if roles.tip.is_some() {
        s.ramp_within_allowable = e.max_abs_tip_deflection_m.map(|m| m <= allowable);
        let beyond = s
            .outside_model
            .as_ref()
            .and_then(|o| o.max_abs_tip_deflection_m)
            .is_some_and(|m| m > allowable);
        if beyond {
            s.ramp_within_allowable = Some(false);
        }
    }
    let stress = std::iter::once(&s.extremes)
        .chain(s.outside_model.as_ref())
        .filter_map(|e| e.loads.get("max_ramp_bending_stress_pa"))
        .reduce(f64::max);
    s.ramp_stress_within_allowable = stress.map(|m| m <= s.allowables.ramp_allowable_stress_pa);
}

/// Refuse a summary with a non-finite number in it.
fn check_finite(s: &Summary) -> Result<(), Error> {
    let e = &s.extremes;
    let values = [
        s.release_time_s,
        s.exit_time_s,
        s.exit_speed_m_s,
        s.tip_deflection_at_exit_m,
        s.tip_velocity_at_exit_m_s,
        s.ramp_angle_at_exit_rad,
        s.ramp_rate_at_exit_rad_s,
        e.min_ground_compression_a_m,
        e.min_ground_compression_d_m,
        e.max_abs_tip_deflection_m,
    ];
    let finite = values.iter().flatten().all(|v| v.is_finite())
        && s.static_state.values().all(|v| v.is_finite());
    if finite {
        Ok(())
    } else {
        Err(Error::Integration {
            failure: Failure::NonFinite,
            time: s.exit_time_s.unwrap_or(f64::NAN),
            step: None,
            reason: "the result holds a non-finite number".into(),
        })
    }
}
