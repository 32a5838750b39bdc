//! One launch of any launcher model: the resting state, the hold on the ramp, the release, the
//! slide and the exit, with supports that stay on the ground (bilateral springs, as in the
//! paper) or can leave it and land again (unilateral), every event located on the
//! integrator's dense output and then landed on exactly with one more Runge–Kutta step.
//!
//! The independent variable is s = √t. The paper's thrust fits contain √t, whose slope is
//! infinite at t = 0; in s they are polynomials and the equations are smooth, so the start
//! costs a handful of steps instead of thousands (dy/ds = 2s · dy/dt).

use std::cell::Cell;

use super::rest::{blame, implausibility, implausible_error, rest_inputs, static_state};
use super::roles::Roles;
use super::summary::{Column, ContactChange, Extremes, Launch, LiftOff, Series, Summary};
use super::{AfterLiftOff, ContactModel, Settings};
use crate::case::{ModelCase, Thrust};
use crate::error::{Error, Failure};
use crate::model::{Model, MAX_INPUTS};
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::{exact_step, Counters, Dopri5, Options, Step};
use crate::numerics::linalg::solve_spd;
use crate::numerics::vector::Phase;

/// Where the rocket is held or slides, and which supports touch the ground.
#[derive(Clone, Debug, PartialEq)]
struct Mode {
    /// Held at the pivot (before release, or after sliding back).
    held: bool,
    /// Held after sliding back (released again by its free acceleration, not the thrust).
    held_again: bool,
    /// Each support: touching the ground.
    contact: Vec<bool>,
}

/// The events that change the mode or end the launch.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Event {
    /// The thrust overcomes weight and friction: F_p ≥ G5 (sin β + μ cos β).
    Release,
    /// After sliding back, the rocket's free acceleration turns positive.
    Rerelease,
    /// The rocket slides back to the pivot.
    SlideBack,
    /// The rocket leaves the ramp: ξ2 = l10.
    Exit,
    /// A support's compression reaches zero (first lift-off, bilateral springs).
    LiftOff(usize),
    /// A support leaves the ground (unilateral).
    Leave(usize),
    /// A support lands (unilateral).
    Land(usize),
}

/// The per-launch context: prepared equations and what the events need.
struct Context<'a, const N: usize, M: Model<N>> {
    pre: M::Prepared<f64>,
    roles: &'a Roles,
    thrust: &'a Thrust,
    thrust_scale: f64,
    rocket_weight: f64,
    friction: f64,
    elevation: f64,
    pitch: Option<usize>,
    ramp_length: f64,
    /// Set to the time at which M was found not positive definite.
    singular: Cell<Option<f64>>,
}

type State<const N: usize> = Phase<N>;

/// The most outputs a launcher model has.
const MAX_OUTPUTS: usize = 16;

/// Outputs then their rates.
type Outputs = [f64; 2 * MAX_OUTPUTS];

impl<const N: usize, M: Model<N>> Context<'_, N, M> {
    /// The input slots at time t = s² in a mode.
    #[inline]
    fn inputs(&self, s: f64, mode: &Mode) -> [f64; MAX_INPUTS] {
        let mut u = rest_inputs(M::INFO);
        u[self.roles.thrust] = self.thrust_scale * self.thrust.at_sqrt_time(s);
        if let Some(k) = self.roles.sliding {
            u[k] = if mode.held { 0.0 } else { 1.0 };
        }
        for (support, &on) in self.roles.supports.iter().zip(&mode.contact) {
            if let Some(k) = support.input {
                u[k] = if on { 1.0 } else { 0.0 };
            }
        }
        u
    }

    /// q̈ in a mode (the travel's row replaced by ξ̈2 = 0 while held).
    #[inline]
    fn accelerations(&self, s: f64, y: &State<N>, mode: &Mode) -> Option<[f64; N]> {
        let u = self.inputs(s, mode);
        let (mut m, mut f) = M::dynamics(&self.pre, &y.q, &y.v, &u);
        if mode.held {
            let t = self.roles.travel;
            for j in 0..N {
                m[t][j] = 0.0;
                m[j][t] = 0.0;
            }
            m[t][t] = 1.0;
            f[t] = 0.0;
        }
        solve_spd(&m, &f)
    }

    /// dy/ds in a mode.
    #[inline]
    fn rate(&self, s: f64, y: &State<N>, mode: &Mode) -> State<N> {
        let k = 2.0 * s;
        match self.accelerations(s, y, mode) {
            Some(a) => Phase {
                q: std::array::from_fn(|i| y.v[i] * k),
                v: std::array::from_fn(|i| a[i] * k),
            },
            None => {
                if self.singular.get().is_none() {
                    self.singular.set(Some(s * s));
                }
                Phase {
                    q: [f64::NAN; N],
                    v: [f64::NAN; N],
                }
            }
        }
    }

    /// The outputs and their rates at a state (the first 2 × INFO.outputs.len() slots).
    #[inline]
    fn outputs(&self, s: f64, y: &State<N>, mode: &Mode) -> Outputs {
        let mut out = [0.0; 2 * MAX_OUTPUTS];
        M::outputs(&self.pre, &y.q, &y.v, &self.inputs(s, mode), &mut out);
        out
    }

    /// F_p − G5(sin β + μ cos β): positive once the thrust can move the rocket.
    fn release_margin(&self, s: f64, y: &State<N>) -> f64 {
        let beta = self.elevation - self.pitch.map_or(0.0, |i| y.q[i]);
        self.thrust_scale * self.thrust.at_sqrt_time(s)
            - self.rocket_weight * (beta.sin() + self.friction * beta.cos())
    }

    /// The events that can happen in a mode, with the direction that triggers each.
    fn events(&self, mode: &Mode, contact: ContactModel, lifted: bool) -> Vec<(Event, Direction)> {
        let mut out = vec![];
        if mode.held {
            let e = if mode.held_again {
                Event::Rerelease
            } else {
                Event::Release
            };
            out.push((e, Direction::Rising));
        } else {
            out.push((Event::Exit, Direction::Rising));
            out.push((Event::SlideBack, Direction::Falling));
        }
        for (k, &on) in mode.contact.iter().enumerate() {
            match (contact, on) {
                (ContactModel::Bilateral, _) if !lifted => {
                    out.push((Event::LiftOff(k), Direction::Falling))
                }
                (ContactModel::Unilateral, true) => out.push((Event::Leave(k), Direction::Falling)),
                (ContactModel::Unilateral, false) => out.push((Event::Land(k), Direction::Rising)),
                _ => {}
            }
        }
        out
    }

    /// The event function, zero at the event.
    fn g(&self, event: Event, s: f64, y: &State<N>, mode: &Mode) -> f64 {
        self.g_with(event, s, y, mode, None)
    }

    /// The event function, with the state's outputs when they are at hand.
    fn g_with(
        &self,
        event: Event,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        outputs: Option<&Outputs>,
    ) -> f64 {
        let travel = self.roles.travel;
        match event {
            Event::Release => self.release_margin(s, y),
            Event::Rerelease => {
                let sliding = Mode {
                    held: false,
                    held_again: false,
                    ..mode.clone()
                };
                self.accelerations(s, y, &sliding)
                    .map_or(f64::NAN, |a| a[travel])
            }
            Event::SlideBack => y.q[travel],
            Event::Exit => y.q[travel] - self.ramp_length,
            Event::LiftOff(k) | Event::Leave(k) | Event::Land(k) => {
                let i = self.roles.supports[k].output;
                match outputs {
                    Some(o) => o[i],
                    None => self.outputs(s, y, mode)[i],
                }
            }
        }
    }
}

/// Running extremes of a stretch of the launch.
#[derive(Clone, Debug, Default)]
struct Watch {
    min_support: Vec<Option<(f64, f64)>>,
    max_tip: Option<(f64, f64)>,
}

impl Watch {
    fn new(supports: usize) -> Watch {
        Watch {
            min_support: vec![None; supports],
            max_tip: None,
        }
    }
    fn offer_support(&mut self, k: usize, value: f64, t: f64) {
        if self.min_support[k].is_none_or(|(v, _)| value < v) {
            self.min_support[k] = Some((value, t));
        }
    }
    fn offer_tip(&mut self, value: f64, t: f64) {
        let a = value.abs();
        if self.max_tip.is_none_or(|(v, _)| a > v) {
            self.max_tip = Some((a, t));
        }
    }
    fn extremes(&self, roles: &Roles) -> Extremes {
        let find = |name: &str| {
            roles
                .supports
                .iter()
                .position(|s| s.name == name)
                .and_then(|k| self.min_support[k])
        };
        let (a, d) = (find("A"), find("D"));
        Extremes {
            min_ground_compression_a_m: a.map(|x| x.0),
            min_ground_compression_a_time_s: a.map(|x| x.1),
            min_ground_compression_d_m: d.map(|x| x.0),
            min_ground_compression_d_time_s: d.map(|x| x.1),
            max_abs_tip_deflection_m: self.max_tip.map(|x| x.0),
            max_abs_tip_deflection_time_s: self.max_tip.map(|x| x.1),
        }
    }
}

/// The columns of a model's time series.
fn columns<const N: usize, M: Model<N>>(roles: &Roles) -> Vec<Column> {
    let info = M::INFO;
    let mut c = vec![Column {
        key: "t_s".into(),
        description: "time [s]".into(),
    }];
    let unit_key = |u: &str| u.replace('/', "_").replace('^', "");
    for x in info.coordinates {
        c.push(Column {
            key: format!("{}_{}", x.key, unit_key(x.unit)),
            description: format!("{} [{}]", x.description, x.unit),
        });
    }
    for x in info.coordinates {
        c.push(Column {
            key: format!("d{}_{}_s", x.key, unit_key(x.unit)),
            description: format!("rate of {} [{}/s]", x.description, x.unit),
        });
    }
    for o in info.outputs {
        c.push(Column {
            key: format!("{}_{}", o.key, unit_key(o.unit)),
            description: format!("{} [{}]", o.description, o.unit),
        });
    }
    for o in info.outputs {
        c.push(Column {
            key: format!("{}_rate_{}_s", o.key, unit_key(o.unit)),
            description: format!("rate of {} [{}/s]", o.description, o.unit),
        });
    }
    c.push(Column {
        key: "thrust_n".into(),
        description: "thrust [N]".into(),
    });
    for (key, description) in [
        ("energy_j", "T + V [J]"),
        ("input_power_w", "power of the point forces Q·dq/dt [W]"),
        ("dissipated_power_w", "power the dashpots dissipate, 2D [W]"),
    ] {
        c.push(Column {
            key: key.into(),
            description: description.into(),
        });
    }
    if roles.tip.is_some() {
        c.push(Column {
            key: "sag_m".into(),
            description: "sag of the ramp tip, -eta(l10) [m]".into(),
        });
    }
    c.push(Column {
        key: "sliding".into(),
        description: "1 while the rocket slides, 0 while held".into(),
    });
    for s in &roles.supports {
        c.push(Column {
            key: format!("contact_{}", s.name.to_lowercase()),
            description: format!("1 while support {} touches the ground", s.name),
        });
    }
    c.push(Column {
        key: "in_model".into(),
        description: "1 while the results are inside the model (0 after a bilateral lift-off)"
            .into(),
    });
    c
}

/// Simulate one launch of model `M`.
pub fn simulate<const N: usize, M: Model<N>>(
    case: &ModelCase,
    settings: &Settings,
) -> Result<Launch, Error> {
    settings.check()?;
    let info = M::INFO;
    let roles = Roles::of(info)?;
    let r = &case.resolved;
    let key = |k: &str| r.get(k);
    let rocket_mass = key("rocket_mass").unwrap_or(f64::NAN);
    let ctx: Context<N, M> = Context {
        pre: M::prepare::<f64>(&r.parameters),
        roles: &roles,
        thrust: &case.thrust,
        thrust_scale: r.thrust_scale,
        rocket_weight: rocket_mass * key("gravity").unwrap_or(f64::NAN),
        friction: key("friction").unwrap_or(0.0),
        elevation: key("elevation_deg").unwrap_or(f64::NAN).to_radians(),
        pitch: info.coordinate("xi1"),
        ramp_length: key("ramp_length").unwrap_or(f64::NAN),
        singular: Cell::new(None),
    };
    if !ctx.ramp_length.is_finite() || !ctx.rocket_weight.is_finite() {
        return Err(Error::usage(
            "--model",
            format!(
                "model {} cannot simulate a launch: it lacks rocket_mass, gravity or ramp_length",
                info.name
            ),
        ));
    }

    // The resting state, and whether the model can describe it.
    let travel = roles.travel;
    let q0 = static_state::<N, M>(&ctx.pre, Some(travel)).map_err(|reason| Error::Implausible {
        reason,
        keys: vec![],
    })?;
    let mut y = Phase { q: q0, v: [0.0; N] };
    let mut mode = Mode {
        held: true,
        held_again: false,
        contact: vec![true; roles.supports.len()],
    };
    let rest_outputs = ctx.outputs(0.0, &y, &mode);
    let compressions: Vec<(String, f64)> = roles
        .supports
        .iter()
        .map(|s| (s.name.clone(), rest_outputs[s.output]))
        .collect();
    let mut warnings = vec![];
    if let Some(reason) = implausibility::<N, M>(&r.parameters, &q0, &compressions) {
        if settings.allow_implausible {
            warnings.push(reason);
        } else {
            // Blame the parameters that move the offending quantity most.
            let mut limits = [0.0; N];
            M::small_motion(&r.parameters, &mut limits);
            let worst = (0..N)
                .filter(|&i| limits[i] > 0.0)
                .max_by(|&a, &b| (q0[a].abs() / limits[a]).total_cmp(&(q0[b].abs() / limits[b])));
            let support = roles
                .supports
                .iter()
                .zip(&compressions)
                .find(|(_, c)| c.1 < 0.0)
                .map(|(s, _)| s.output);
            let blamed = match (support, worst) {
                (Some(output), _) => blame::<N, M>(&r.parameters, Some(travel), &|pre, q| {
                    let mut out = vec![0.0; 2 * M::INFO.outputs.len()];
                    M::outputs(pre, q, &[0.0; N], &rest_inputs(M::INFO), &mut out);
                    out[output]
                }),
                (None, Some(i)) => blame::<N, M>(&r.parameters, Some(travel), &|_, q| q[i]),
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
        extremes: Extremes::default(),
        stable: None,
        ramp_within_allowable: None,
        tip_rising_at_exit: None,
        static_state,
        lift_off: None,
        outside_model_after_s: None,
        outside_model: None,
        contact_changes: vec![],
        ended_by: "exit".into(),
        tip_deflection_sign_changes_s: vec![],
        thrust_clamped_from_s: None,
        thrust_beyond_range_after_s: None,
        warnings,
        counters: Counters::default(),
    };
    let n_out = info.outputs.len();
    let mut inside = Watch::new(roles.supports.len());
    let mut outside = Watch::new(roles.supports.len());
    for (k, (_, d)) in compressions.iter().enumerate() {
        inside.offer_support(k, *d, 0.0);
    }
    if let Some(i) = roles.tip {
        inside.offer_tip(rest_outputs[i], 0.0);
    }
    let mut series = Series {
        columns: if settings.output_step.is_some() {
            columns::<N, M>(&roles)
        } else {
            vec![]
        },
        rows: vec![],
    };
    let mut next_output = 0usize;
    let mut lifted: Option<f64> = None;

    let s_max = settings.t_max.sqrt();
    let options = Options {
        rtol: settings.rtol,
        atol: settings.atol,
        max_step: 0.02,
        max_steps: settings.max_steps,
    };
    let event_tol = 1e-15;
    let mut counters = Counters::default();
    let mut s = 0.0;
    // A thrust that already overcomes weight and friction at ignition releases at once.
    if ctx.release_margin(0.0, &y) >= 0.0 {
        mode.held = false;
        summary.release_time_s = Some(0.0);
    }

    let record = |series: &mut Series, t: f64, y: &State<N>, mode: &Mode, in_model: bool| {
        let s = t.sqrt();
        let out = ctx.outputs(s, y, mode);
        let mut row = Vec::with_capacity(series.columns.len());
        row.push(t);
        row.extend_from_slice(&y.q);
        row.extend_from_slice(&y.v);
        row.extend_from_slice(&out[..2 * M::INFO.outputs.len()]);
        row.push(ctx.thrust_scale * ctx.thrust.at(t));
        let u = ctx.inputs(s, mode);
        let [kinetic, potential, dissipation] = M::energies(&ctx.pre, &y.q, &y.v, &u);
        let forces = M::forces(&ctx.pre, &y.q, &y.v, &u);
        let power: f64 = forces.iter().zip(&y.v).map(|(f, v)| f * v).sum();
        row.extend([kinetic + potential, power, 2.0 * dissipation]);
        if let Some(i) = roles.tip {
            row.push(-out[i]);
        }
        row.push(if mode.held { 0.0 } else { 1.0 });
        row.extend(mode.contact.iter().map(|&c| if c { 1.0 } else { 0.0 }));
        row.push(if in_model { 1.0 } else { 0.0 });
        series.rows.push(row);
    };

    let ended: Result<(), Error> = 'segments: loop {
        let start_mode = mode.clone();
        let mut integrator = {
            let ctx = &ctx;
            let m = start_mode.clone();
            let f = move |s: f64, y: &State<N>| ctx.rate(s, y, &m);
            match Dopri5::new(f, s, y, s_max, options) {
                Ok(i) => i,
                Err(e) => {
                    break 'segments Err(integration_error(
                        &ctx,
                        e.failure,
                        s * s,
                        None,
                        e.to_string(),
                    ))
                }
            }
        };
        let events = ctx.events(&mode, settings.contact, lifted.is_some());
        let mut ends: Option<(f64, Outputs)> = None;
        loop {
            let step = match integrator.step(s_max) {
                Ok(step) => step,
                Err(e) => {
                    counters += integrator.counters;
                    let t = integrator.x().powi(2);
                    let h = Some(integrator.h().abs() * 2.0 * integrator.x());
                    break 'segments Err(integration_error(&ctx, e.failure, t, h, e.to_string()));
                }
            };
            // The outputs at the step's ends, once: the start's are the last step's end.
            let o0 = match ends.take() {
                Some((x, o)) if x == step.x0 => o,
                _ => ctx.outputs(step.x0, &step.y0, &mode),
            };
            let o1 = ctx.outputs(step.x1, &step.y1, &mode);
            ends = Some((step.x1, o1));
            // The first event of the step that changes the mode or ends the launch.
            let mut first: Option<(f64, Event)> = None;
            for &(event, direction) in &events {
                let g = |x: f64, y: &State<N>| ctx.g(event, x, y, &mode);
                let g0 = ctx.g_with(event, step.x0, &step.y0, &mode, Some(&o0));
                let g1 = ctx.g_with(event, step.x1, &step.y1, &mode, Some(&o1));
                if direction.crosses(g0, g1) {
                    let at = locate(&step, g, g0, (step.x1, g1), event_tol);
                    if first.is_none_or(|(x, _)| at < x) {
                        first = Some((at, event));
                    }
                }
            }
            let s_end = first.map_or(step.x1, |e| e.0);
            // Samples of the series up to the end of this part of the step.
            if let Some(dt) = settings.output_step {
                while (next_output as f64 * dt).sqrt() <= s_end {
                    let t = next_output as f64 * dt;
                    let in_model = lifted.is_none_or(|l| t <= l);
                    record(&mut series, t, &step.at(t.sqrt()), &mode, in_model);
                    next_output += 1;
                }
            }
            // Extremes and sign changes (observers, not events).
            let watch = if lifted.is_some() {
                &mut outside
            } else {
                &mut inside
            };
            let o_end = if first.is_none() { Some(&o1) } else { None };
            scan::<N, M>(
                &ctx,
                &step,
                s_end,
                &mode,
                (&o0, o_end),
                watch,
                &mut summary.tip_deflection_sign_changes_s,
                event_tol,
            );
            let Some((located, event)) = first else {
                if step.x1 >= s_max {
                    counters += integrator.counters;
                    let reason = if summary.release_time_s.is_none() {
                        "the thrust never overcomes G5(sin β + μ cos β): the rocket is never released".to_string()
                    } else {
                        format!(
                            "the rocket has not left the ramp by t_max = {} s",
                            settings.t_max
                        )
                    };
                    y = step.y1;
                    break 'segments Err(Error::NoExit {
                        reason: stall_reason(&reason, settings.t_max, &y, travel),
                        partial: Box::new(Launch {
                            summary: summary.clone(),
                            series: std::mem::take(&mut series),
                        }),
                    });
                }
                continue;
            };
            // Land exactly on the event with one more Runge–Kutta step from the step's start.
            let (s_event, y_event) = land(&mut integrator, &step, located, &|x, y: &State<N>| {
                ctx.g(event, x, y, &mode)
            });
            counters += integrator.counters;
            let t_event = s_event * s_event;
            let out = ctx.outputs(s_event, &y_event, &mode);
            match event {
                Event::Exit => {
                    summary.exit_time_s = Some(t_event);
                    summary.exit_speed_m_s = Some(y_event.v[travel]);
                    if let Some(i) = roles.tip {
                        summary.tip_deflection_at_exit_m = Some(out[i]);
                        summary.tip_velocity_at_exit_m_s = Some(out[n_out + i]);
                        summary.tip_rising_at_exit = Some(out[n_out + i] >= 0.0);
                    }
                    if let Some(i) = roles.tip_direction {
                        summary.ramp_angle_at_exit_rad = Some(out[i]);
                        summary.ramp_rate_at_exit_rad_s = Some(out[n_out + i]);
                    }
                    if settings.output_step.is_some()
                        && series.rows.last().is_none_or(|r| r[0] < t_event)
                    {
                        record(&mut series, t_event, &y_event, &mode, lifted.is_none());
                    }
                    break 'segments Ok(());
                }
                Event::LiftOff(k) => {
                    summary.lift_off = Some(LiftOff {
                        time_s: t_event,
                        support: roles.supports[k].name.clone(),
                    });
                    inside.offer_support(k, 0.0f64.min(out[roles.supports[k].output]), t_event);
                    if settings.after_lift_off == AfterLiftOff::Stop {
                        summary.ended_by = "lift-off".into();
                        if settings.output_step.is_some() {
                            record(&mut series, t_event, &y_event, &mode, true);
                        }
                        break 'segments Ok(());
                    }
                    lifted = Some(t_event);
                    summary.outside_model_after_s = Some(t_event);
                }
                Event::Leave(k) | Event::Land(k) => {
                    let on = matches!(event, Event::Land(_));
                    mode.contact[k] = on;
                    if !on && summary.lift_off.is_none() {
                        summary.lift_off = Some(LiftOff {
                            time_s: t_event,
                            support: roles.supports[k].name.clone(),
                        });
                    }
                    summary.contact_changes.push(ContactChange {
                        time_s: t_event,
                        support: roles.supports[k].name.clone(),
                        in_contact: on,
                    });
                    if summary.contact_changes.len() > settings.max_contact_changes {
                        break 'segments Err(Error::Integration {
                            failure: Failure::TooManyContactChanges,
                            time: t_event,
                            step: None,
                            reason: format!(
                                "the supports changed contact more than {} times (chattering); raise --max-contact-changes or add ground_damping",
                                settings.max_contact_changes
                            ),
                        });
                    }
                }
                Event::Release | Event::Rerelease => {
                    // The thrust may overcome weight and friction while the launcher's own
                    // motion still presses the rocket back (its free acceleration negative):
                    // then it stays held until that turns, decided here, not by whether a
                    // dip of 1e-15 m behind the pivot is resolved by the tolerance.
                    let pressed_back = event == Event::Release
                        && ctx.g(Event::Rerelease, s_event, &y_event, &mode) < 0.0;
                    if pressed_back {
                        mode.held_again = true;
                    } else {
                        mode.held = false;
                        mode.held_again = false;
                        if summary.release_time_s.is_none() {
                            summary.release_time_s = Some(t_event);
                        }
                    }
                }
                Event::SlideBack => {
                    mode.held = true;
                    mode.held_again = true;
                }
            }
            y = y_event;
            if mode.held {
                y.q[travel] = 0.0;
                y.v[travel] = 0.0;
            }
            s = s_event;
            continue 'segments;
        }
    };
    summary.counters = counters;
    let in_model = inside.extremes(&roles);
    summary.extremes = in_model;
    if lifted.is_some() {
        summary.outside_model = Some(outside.extremes(&roles));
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
                "the launch lasts {t_end:.3} s, past the {valid} s the thrust history describes ({}): the thrust after it is extrapolated",
                case.thrust.describe()
            ));
        }
    }
    verdicts(&mut summary, &roles, r.allowable_tip_deflection);
    match ended {
        Ok(()) => {
            check_finite(&summary)?;
            Ok(Launch { summary, series })
        }
        Err(Error::NoExit { reason, partial }) => {
            let mut partial = *partial;
            partial.summary = summary;
            partial.summary.ended_by = "no exit".into();
            Err(Error::NoExit {
                reason,
                partial: Box::new(partial),
            })
        }
        Err(e) => Err(e),
    }
}

/// Where a rocket that did not leave the ramp was.
fn stall_reason<const N: usize>(reason: &str, t: f64, y: &Phase<N>, travel: usize) -> String {
    format!(
        "{reason}: at t = {t} s the rocket is at ξ2 = {:.6} m, moving at {:.6} m/s",
        y.q[travel], y.v[travel]
    )
}

fn integration_error<const N: usize, M: Model<N>>(
    ctx: &Context<N, M>,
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
fn land<const N: usize, F: FnMut(f64, &Phase<N>) -> Phase<N>>(
    integrator: &mut Dopri5<Phase<N>, F>,
    step: &Step<Phase<N>>,
    located: f64,
    g: &dyn Fn(f64, &Phase<N>) -> f64,
) -> (f64, Phase<N>) {
    let mut x = located;
    let mut y = step.at(x);
    let h = step.x1 - step.x0;
    for _ in 0..3 {
        if x <= step.x0 {
            return (step.x0, step.y0);
        }
        y = exact_step(integrator.rhs(), step.x0, &step.y0, &step.f0, x - step.x0).0;
        integrator.counters.evaluations += 5;
        let value = g(x, &y);
        let d = 1e-6 * h;
        let slope = (g(x + d, &step.at(x + d)) - g(x - d, &step.at(x - d))) / (2.0 * d);
        if !(slope.is_finite() && slope != 0.0 && value.is_finite()) {
            break;
        }
        let dx = value / slope;
        let next = (x - dx).clamp(step.x0, step.x1);
        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs() {
            break;
        }
        x = next;
    }
    (x, y)
}

/// Extremes of the supports' compressions and of the tip deflection, and the tip's sign
/// changes, over [x0, s_end] of a step: a minimum is where the rate turns positive, located
/// on the dense output like any event.
#[allow(clippy::too_many_arguments)]
fn scan<const N: usize, M: Model<N>>(
    ctx: &Context<N, M>,
    step: &Step<Phase<N>>,
    s_end: f64,
    mode: &Mode,
    (o0, o_end): (&Outputs, Option<&Outputs>),
    watch: &mut Watch,
    sign_changes: &mut Vec<f64>,
    tol: f64,
) {
    let n_out = M::INFO.outputs.len();
    let out = |x: f64, y: &Phase<N>| ctx.outputs(x, y, mode);
    let y_end = step.at(s_end);
    let o1 = match o_end {
        Some(o) => *o,
        None => out(s_end, &y_end),
    };
    let t_of = |x: f64| x * x;
    for (k, support) in ctx.roles.supports.iter().enumerate() {
        let i = support.output;
        watch.offer_support(k, o1[i], t_of(s_end));
        let (r0, r1) = (o0[n_out + i], o1[n_out + i]);
        if r0 < 0.0 && r1 >= 0.0 {
            let x = locate(step, |x, y| out(x, y)[n_out + i], r0, (s_end, r1), tol);
            watch.offer_support(k, out(x, &step.at(x))[i], t_of(x));
        }
    }
    if let Some(i) = ctx.roles.tip {
        let (a0, a1) = (o0[i], o1[i]);
        if (a0 < 0.0) != (a1 < 0.0) && a0 != 0.0 {
            sign_changes.push(t_of(locate(
                step,
                |x, y| out(x, y)[i],
                a0,
                (s_end, a1),
                tol,
            )));
        }
        watch.offer_tip(a1, t_of(s_end));
        let (r0, r1) = (o0[n_out + i], o1[n_out + i]);
        if Direction::Either.crosses(r0, r1) && r0 != 0.0 {
            let x = locate(step, |x, y| out(x, y)[n_out + i], r0, (s_end, r1), tol);
            watch.offer_tip(out(x, &step.at(x))[i], t_of(x));
        }
    }
}

/// The verdicts, where the model can judge them.
fn verdicts(s: &mut Summary, roles: &Roles, allowable: f64) {
    let e = &s.extremes;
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
