//! The state of a launch the equations see: the mode (held or sliding, which supports touch
//! the ground), the events that change it, and the per-launch context that turns a model's
//! equations into the right-hand side dy/ds and the event functions.

use super::loads::{
    accelerated_values, field_at, load_rates, load_values, moment_peak, Peak, Rates, Sample,
};
use super::rest::rest_inputs;
use super::roles::Roles;
use super::ContactModel;
use crate::case::{ModelCase, Thrust};
use crate::error::Error;
use crate::model::{Functions, Prepared, MAX_INPUTS};
use crate::numerics::events::Direction;
use crate::numerics::linalg::solve_spd;
use crate::numerics::vector::Phase;
use std::cell::Cell;

/// Where the rocket is held or slides, and which supports touch the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// Held at the pivot (before release, or after sliding back).
    pub held: bool,
    /// Held after sliding back (released again by its free acceleration, not the thrust).
    pub held_again: bool,
    /// Each support: touching the ground.
    pub contact: Vec<bool>,
}

/// The events that change the mode or end the launch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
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
pub struct Context<'a, const N: usize> {
    /// The model's equations.
    pub model: Functions<N>,
    /// Its prepared parameters (the caller prepares them, once per case).
    pub pre: &'a Prepared,
    pub roles: &'a Roles,
    pub thrust: &'a Thrust,
    pub thrust_scale: f64,
    pub rocket_weight: f64,
    pub friction: f64,
    pub elevation: f64,
    pub pitch: Option<usize>,
    pub ramp_length: f64,
    /// The case's parameters, in the model's order.
    pub parameters: &'a [f64],
    /// The positions of the stations of the model's fields.
    pub field_positions: Vec<f64>,
    /// The inputs at rest (each input's default), the base of every evaluation's.
    rest: [f64; MAX_INPUTS],
    /// Set to the time at which M was found not positive definite.
    pub singular: Cell<Option<f64>>,
}

pub type State<const N: usize> = Phase<N>;

/// The most outputs a launcher model has.
pub const MAX_OUTPUTS: usize = 16;

/// Outputs then their rates.
pub type Outputs = [f64; 2 * MAX_OUTPUTS];

impl<'a, const N: usize> Context<'a, N> {
    /// The context of a launch of a case whose parameters `pre` holds prepared; refused for a
    /// model that lacks what a launch needs.
    pub fn new(
        model: Functions<N>,
        case: &'a ModelCase,
        roles: &'a Roles,
        pre: &'a Prepared,
    ) -> Result<Self, Error> {
        let info = model.info;
        let r = &case.resolved;
        let key = |k: &str| r.get(k);
        let rocket_mass = key("rocket_mass").unwrap_or(f64::NAN);
        let ctx = Context {
            model,
            pre,
            roles,
            thrust: &case.thrust,
            thrust_scale: r.thrust_scale,
            rocket_weight: rocket_mass * key("gravity").unwrap_or(f64::NAN),
            friction: key("friction").unwrap_or(0.0),
            elevation: key("elevation_deg").unwrap_or(f64::NAN).to_radians(),
            pitch: info.coordinate("xi1"),
            ramp_length: key("ramp_length").unwrap_or(f64::NAN),
            parameters: &r.parameters,
            field_positions: {
                let mut at = vec![0.0; info.stations()];
                (model.field_positions)(&r.parameters, &mut at);
                at
            },
            rest: rest_inputs(info),
            singular: Cell::new(None),
        };
        if !ctx.ramp_length.is_finite() || !ctx.rocket_weight.is_finite() {
            return Err(Error::usage(
                "model",
                format!(
                    "model {} cannot simulate a launch: it lacks rocket_mass, gravity or ramp_length",
                    info.name
                ),
            ));
        }
        Ok(ctx)
    }

    /// The mode at ignition: held at the pivot, every support on the ground.
    pub fn initial_mode(&self) -> Mode {
        Mode {
            held: true,
            held_again: false,
            contact: vec![true; self.roles.supports.len()],
        }
    }
    /// The input slots at time t = s² in a mode.
    #[inline]
    pub fn inputs(&self, s: f64, mode: &Mode) -> [f64; MAX_INPUTS] {
        let mut u = self.rest;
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
    pub fn accelerations(&self, s: f64, y: &State<N>, mode: &Mode) -> Option<[f64; N]> {
        let (m, f) = self.system(s, y, mode);
        solve_spd(&m, &f)
    }

    /// M and f of M q̈ = f in a mode: while held, the travel's row and column are the
    /// identity's and its right-hand side zero, so that ξ̈2 = 0.
    #[inline]
    pub fn system(&self, s: f64, y: &State<N>, mode: &Mode) -> ([[f64; N]; N], [f64; N]) {
        self.system_with(&self.inputs(s, mode), y, mode)
    }

    /// M and f of M q̈ = f in a mode, with the inputs given.
    #[inline]
    fn system_with(
        &self,
        u: &[f64; MAX_INPUTS],
        y: &State<N>,
        mode: &Mode,
    ) -> ([[f64; N]; N], [f64; N]) {
        let (mut m, mut f) = (self.model.dynamics)(self.pre, &y.q, &y.v, u);
        if mode.held {
            let t = self.roles.travel;
            for j in 0..N {
                m[t][j] = 0.0;
                m[j][t] = 0.0;
            }
            m[t][t] = 1.0;
            f[t] = 0.0;
        }
        (m, f)
    }

    /// dy/ds in a mode.
    #[inline]
    pub fn rate(&self, s: f64, y: &State<N>, mode: &Mode) -> State<N> {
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
    pub fn outputs(&self, s: f64, y: &State<N>, mode: &Mode) -> Outputs {
        let mut out = [0.0; 2 * MAX_OUTPUTS];
        (self.model.outputs)(self.pre, &y.q, &y.v, &self.inputs(s, mode), &mut out);
        out
    }

    /// The observed quantities, their rates, then the quantities of the accelerations at a
    /// state (the last two read the accelerations), with the accelerations: from dy/ds at the
    /// state when it is given (the integrator's derivative at a step's end: no second solve
    /// of M q̈ = f), else solved for.
    pub fn observed_from(
        &self,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        rate: Option<&State<N>>,
    ) -> Sample<N> {
        let u = self.inputs(s, mode);
        let a = self.accelerations_from(s, &u, y, mode, rate);
        Sample {
            values: load_values(&self.model, self.pre, y, &u, &a),
            accelerations: a,
        }
    }

    /// q̈ from dy/ds at the state when it is given (q̈ = (dv/ds) / 2s), else solved for.
    #[inline]
    fn accelerations_from(
        &self,
        s: f64,
        u: &[f64; MAX_INPUTS],
        y: &State<N>,
        mode: &Mode,
        rate: Option<&State<N>>,
    ) -> [f64; N] {
        match rate {
            Some(rate) if s > 0.0 && rate.v.iter().all(|r| r.is_finite()) => {
                let k = 2.0 * s;
                std::array::from_fn(|i| rate.v[i] / k)
            }
            _ => self.loads_accelerations(u, y, mode),
        }
    }

    /// The rates of the observed quantities alone at a state (`load_rates`).
    pub fn observed_rates(&self, s: f64, y: &State<N>, mode: &Mode) -> Rates {
        let u = self.inputs(s, mode);
        load_rates(
            &self.model,
            self.pre,
            y,
            &u,
            &self.loads_accelerations(&u, y, mode),
        )
    }

    /// The quantities of the accelerations alone at a state, q̈ from dy/ds when it is given
    /// (as `observed_from`), else solved for.
    pub fn accelerated(
        &self,
        s: f64,
        y: &State<N>,
        mode: &Mode,
        rate: Option<&State<N>>,
    ) -> Vec<f64> {
        let u = self.inputs(s, mode);
        let a = self.accelerations_from(s, &u, y, mode, rate);
        accelerated_values(&self.model, self.pre, y, &u, &a)
    }

    /// The observed quantities as `Context::observed` gives them, before ignition: the thrust
    /// zero (the static loads).
    pub fn observed_at_rest(&self, y: &State<N>, mode: &Mode) -> Vec<f64> {
        let mut u = self.inputs(0.0, mode);
        u[self.roles.thrust] = 0.0;
        self.observed_with(&u, y, mode)
    }

    fn observed_with(&self, u: &[f64; MAX_INPUTS], y: &State<N>, mode: &Mode) -> Vec<f64> {
        load_values(
            &self.model,
            self.pre,
            y,
            u,
            &self.loads_accelerations(u, y, mode),
        )
    }

    /// q̈ for the loads that read it: NaN where M is singular (the loads then say so).
    fn loads_accelerations(&self, u: &[f64; MAX_INPUTS], y: &State<N>, mode: &Mode) -> [f64; N] {
        let (m, f) = self.system_with(u, y, mode);
        solve_spd(&m, &f).unwrap_or([f64::NAN; N])
    }

    /// A field's stations at a state before ignition, the thrust zero (the static field):
    /// (positions, values), if the model has the field.
    pub fn field_at_rest(
        &self,
        key: &str,
        y: &State<N>,
        mode: &Mode,
    ) -> Option<(&[f64], Vec<f64>)> {
        let mut u = self.inputs(0.0, mode);
        u[self.roles.thrust] = 0.0;
        let a = self.loads_accelerations(&u, y, mode);
        field_at(
            &self.model,
            self.pre,
            &self.field_positions,
            key,
            (y, &u, &a),
        )
    }

    /// The bending moment's largest magnitude along the ramp at a state and its
    /// accelerations, with where (time t = s²).
    pub fn moment_peak(&self, s: f64, y: &State<N>, mode: &Mode, a: &[f64; N]) -> Option<Peak> {
        let u = self.inputs(s, mode);
        moment_peak(
            &self.model,
            self.pre,
            &self.field_positions,
            (y, &u, a),
            s * s,
        )
    }

    /// F_p − G5(sin β + μ cos β): positive once the thrust can move the rocket.
    pub fn release_margin(&self, s: f64, y: &State<N>) -> f64 {
        let beta = self.elevation - self.pitch.map_or(0.0, |i| y.q[i]);
        self.thrust_scale * self.thrust.at_sqrt_time(s)
            - self.rocket_weight * (beta.sin() + self.friction * beta.cos())
    }

    /// The events that can happen in a mode, with the direction that triggers each.
    pub fn events(
        &self,
        mode: &Mode,
        contact: ContactModel,
        lifted: bool,
    ) -> Vec<(Event, Direction)> {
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

    /// The mode after an event at (s, y) in `mode`: the rule every integration of a launch
    /// follows. A release while the launcher's own motion still presses the rocket back (its
    /// free acceleration negative) keeps it held until that turns, decided here, not by
    /// whether a dip of 1e-15 m behind the pivot is resolved by the tolerance. (The exit and
    /// a bilateral lift-off change no mode: the caller ends or records them.)
    pub fn mode_after(&self, event: Event, s: f64, y: &State<N>, mode: &Mode) -> Mode {
        let mut after = mode.clone();
        match event {
            Event::Leave(k) | Event::Land(k) => after.contact[k] = matches!(event, Event::Land(_)),
            Event::Release | Event::Rerelease => {
                let pressed_back =
                    event == Event::Release && self.g(Event::Rerelease, s, y, mode) < 0.0;
                if pressed_back {
                    after.held_again = true;
                } else {
                    after.held = false;
                    after.held_again = false;
                }
            }
            Event::SlideBack => {
                after.held = true;
                after.held_again = true;
            }
            Event::Exit | Event::LiftOff(_) => {}
        }
        after
    }

    /// The event function, zero at the event.
    pub fn g(&self, event: Event, s: f64, y: &State<N>, mode: &Mode) -> f64 {
        self.g_with(event, s, y, mode, None)
    }

    /// The event function, with the state's outputs when they are at hand.
    pub fn g_with(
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
