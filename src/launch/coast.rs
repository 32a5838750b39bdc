//! The launcher between two rockets of a salvo: a model without a sliding rocket (the same
//! energies as the launch's, less the rocket's own), carried on from the state the departing
//! rocket left it in, and integrated in time until the next ignition. No thrust acts; the
//! supports stay on the paper's bilateral springs, and a compression that falls below zero is
//! reported as a lift-off, with what follows flagged as outside the model.

use super::context::Mode;
use super::extremes::{extreme_inside, minimum_inside, Place, Watch};
use super::loads::{
    accelerated_values, load_rates, load_values, moment_peak, Probe, Rates, Sample,
};
use super::rest::rest_inputs;
use super::series::{output_accelerations, state_columns};
use super::settle::{self, Settle};
use super::summary::{Column, Extremes, LiftOff, Series};
use crate::error::{Error, Failure};
use crate::model::{registry, Functions, ModelInfo, Prepared, MAX_INPUTS};
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::{Counters, Integrator, Method, Options, Step};
use crate::numerics::linalg::solve_spd;
use crate::numerics::vector::Phase;

/// What the launcher did between two rockets.
#[derive(Clone, Debug, PartialEq)]
pub struct Coast {
    /// The time series (absolute times), if one was asked for.
    pub series: Series,
    /// The extremes over the stretch (absolute times).
    pub extremes: Extremes,
    /// The first time a support's compression fell to zero.
    pub lift_off: Option<LiftOff>,
    /// Where the motion was found settled and the coast stopped (before its end): from then
    /// on no watched quantity could pass the extremes it had reached (`settle.rs`).
    pub settled_at_s: Option<f64>,
    /// The state at the end: coordinates, then rates.
    pub final_state: Vec<f64>,
    /// Integrator work.
    pub counters: Counters,
}

/// The columns of a coast's series: the model's state columns, the energy, and the tip's sag
/// (as a launch's series has it) where the model has a tip.
pub fn columns_of(info: &ModelInfo) -> Vec<Column> {
    let mut c = state_columns(info);
    c.push(Column {
        key: "energy_j".into(),
        description: "T + V [J]".into(),
    });
    if info.outputs.iter().any(|o| o.key == "tip_deflection") {
        c.push(super::series::sag_column());
    }
    c
}

/// Integrate a model (no rocket) from `start` (q then q̇) at time `t0` to `t1`, sampling the
/// series on the grid k · `output_step` of absolute time; with a settling margin, stop early
/// once the motion has settled (`settle.rs`).
#[allow(clippy::too_many_arguments)]
pub fn coast<const N: usize>(
    model: &Functions<N>,
    parameters: &[f64],
    start: &[f64],
    (t0, t1): (f64, f64),
    (method, rtol, atol): (Method, f64, f64),
    output_step: Option<f64>,
    settle_margin: Option<f64>,
) -> Result<Coast, Error> {
    let stretch = Stretch::new(model, parameters);
    let watched =
        |y: &Phase<N>| settle::watched(model, &stretch.pre, &stretch.u, y, &stretch.rate(y).v);
    let mut settle = settle_margin
        .and_then(|margin| Settle::new(model, &stretch.pre, &stretch.u, &watched, margin));
    let mut settled_at_s = None;
    let mut y = Phase {
        q: std::array::from_fn(|i| start[i]),
        v: std::array::from_fn(|i| start[N + i]),
    };
    let mut series = Series {
        columns: if output_step.is_some() {
            columns_of(model.info)
        } else {
            vec![]
        },
        rows: vec![],
    };
    let observed = |_: f64, y: &Phase<N>, rate: Option<&Phase<N>>| stretch.loads(y, rate);
    let rates = |_: f64, y: &Phase<N>| stretch.load_rates(y);
    let peak = |t: f64, y: &Phase<N>, a: &[f64; N]| {
        moment_peak(
            model,
            &stretch.pre,
            &stretch.positions,
            (y, &stretch.u, a),
            t,
        )
    };
    let probe = Probe {
        observed: &observed,
        rates: &rates,
        accelerated: &|_, y: &Phase<N>, rate: Option<&Phase<N>>| stretch.accelerated(y, rate),
        peak: &peak,
        time: |t| t,
    };
    let mut watch = Watch::new(stretch.supports.len(), model.info);
    let start = stretch.loads(&y, None);
    watch.loads.offer(&start.values, t0, Place::Rest);
    watch.loads.offer_peak(peak(t0, &y, &start.accelerations));
    let mut lift_off: Option<LiftOff> = None;
    // The outputs at the current step's start: the last step's end.
    let mut oa = stretch.outputs(&y);
    stretch.offer_ends(&mut watch, t0, &oa);
    let mut counters = Counters::default();
    let mut next = output_step.map(|dt| (t0 / dt).floor() as i64 + 1);
    if t1 > t0 {
        let options = Options {
            rtol,
            atol,
            max_step: 0.01,
            max_steps: 2_000_000,
        };
        let fail = |failure: Failure, t: f64, reason: String| Error::Integration {
            failure,
            time: t,
            step: None,
            reason: format!("between rockets: {reason}"),
        };
        let rate = |_t: f64, y: &Phase<N>| stretch.rate(y);
        let mut integrator = Integrator::new(method, rate, t0, y, t1, options)
            .map_err(|e| fail(e.failure, t0, e.to_string()))?;
        if let Some(settle) = &mut settle {
            settle.offer(&watched(&y));
        }
        loop {
            let mut step: Step<Phase<N>> = integrator
                .step(t1)
                .map_err(|e| fail(e.failure, integrator.x(), e.to_string()))?;
            // Everything inside the step is read on its continuous extension.
            integrator.densify(&mut step);
            let ob = stretch.outputs(&step.y1);
            stretch.scan(&step, (&oa, &ob), &mut watch, &mut lift_off);
            stretch.offer_ends(&mut watch, step.x1, &ob);
            let (x1, y1) = (step.x1, step.y1);
            watch
                .loads
                .scan(&probe, &mut step, &mut |_| {}, (0, x1, &y1), &STEADY, 1e-15);
            if let (Some(dt), Some(k)) = (output_step, next.as_mut()) {
                while (*k as f64) * dt <= step.x1 {
                    let t = *k as f64 * dt;
                    series.rows.push(stretch.row(t, &step.at(t)));
                    *k += 1;
                }
            }
            y = step.y1;
            oa = ob;
            if step.x1 >= t1 {
                break;
            }
            if let Some(settle) = &mut settle {
                // The step's end derivative gives the accelerations there: no solve.
                settle.offer(&settle::watched(
                    model,
                    &stretch.pre,
                    &stretch.u,
                    &y,
                    &step.f1.v,
                ));
                if settle.settled(&y) {
                    settled_at_s = Some(step.x1);
                    break;
                }
            }
        }
        counters = integrator.counters();
    }
    Ok(Coast {
        series,
        extremes: stretch.extremes(&watch),
        lift_off,
        settled_at_s,
        final_state: y.q.iter().chain(&y.v).copied().collect(),
        counters,
    })
}

/// The supports stay in contact and nothing is held between rockets.
const STEADY: Mode = Mode {
    held: false,
    held_again: false,
    contact: vec![],
};

/// A model between rockets: its prepared parameters, its inputs at rest, and the outputs
/// its extremes are taken of.
struct Stretch<'a, const N: usize> {
    model: &'a Functions<N>,
    parameters: &'a [f64],
    pre: Prepared,
    u: [f64; MAX_INPUTS],
    /// Each support's name and output.
    supports: Vec<(String, usize)>,
    /// The tip deflection's output.
    tip: Option<usize>,
    /// The stations of the bending moment along the ramp.
    positions: Vec<f64>,
}

impl<'a, const N: usize> Stretch<'a, N> {
    fn new(model: &'a Functions<N>, parameters: &'a [f64]) -> Self {
        let info = model.info;
        let supports = info
            .outputs
            .iter()
            .enumerate()
            .filter_map(|(i, o)| {
                o.key
                    .strip_prefix("ground_compression_")
                    .map(|s| (s.to_uppercase(), i))
            })
            .collect();
        let mut positions = vec![0.0; info.stations()];
        (model.field_positions)(parameters, &mut positions);
        Stretch {
            model,
            parameters,
            pre: (model.prepare)(parameters),
            u: rest_inputs(info),
            supports,
            tip: info.outputs.iter().position(|o| o.key == "tip_deflection"),
            positions,
        }
    }

    /// The outputs, then their rates.
    fn outputs(&self, y: &Phase<N>) -> Vec<f64> {
        let mut out = vec![0.0; 2 * self.model.info.outputs.len()];
        (self.model.outputs)(&self.pre, &y.q, &y.v, &self.u, &mut out);
        out
    }

    /// The state's rate (NaN where M is singular, which the integrator refuses).
    fn rate(&self, y: &Phase<N>) -> Phase<N> {
        let (m, f) = (self.model.dynamics)(&self.pre, &y.q, &y.v, &self.u);
        match solve_spd(&m, &f) {
            Some(a) => Phase { q: y.v, v: a },
            None => Phase {
                q: [f64::NAN; N],
                v: [f64::NAN; N],
            },
        }
    }

    /// The observed quantities, their rates and the quantities of the accelerations, with
    /// the accelerations: from the state's rate in time when it is given, else solved for.
    fn loads(&self, y: &Phase<N>, rate: Option<&Phase<N>>) -> Sample<N> {
        let a = rate.map_or_else(|| self.rate(y).v, |r| r.v);
        Sample {
            values: load_values(self.model, &self.pre, y, &self.u, &a),
            accelerations: a,
        }
    }

    /// The quantities of the accelerations alone at a state, from its rate in time when it
    /// is given.
    fn accelerated(&self, y: &Phase<N>, rate: Option<&Phase<N>>) -> Vec<f64> {
        let a = rate.map_or_else(|| self.rate(y).v, |r| r.v);
        accelerated_values(self.model, &self.pre, y, &self.u, &a)
    }

    /// The rates of the observed quantities alone at a state.
    fn load_rates(&self, y: &Phase<N>) -> Rates {
        load_rates(self.model, &self.pre, y, &self.u, &self.rate(y).v)
    }

    /// A row of the series at time t.
    fn row(&self, t: f64, y: &Phase<N>) -> Vec<f64> {
        let mut row = vec![t];
        row.extend_from_slice(&y.q);
        row.extend_from_slice(&y.v);
        let out = self.outputs(y);
        row.extend_from_slice(&out);
        row.extend(output_accelerations(
            self.model,
            &self.pre,
            y,
            &self.u,
            &self.rate(y).v,
        ));
        let [kinetic, potential, _] = (self.model.energies)(&self.pre, &y.q, &y.v, &self.u);
        row.push(kinetic + potential);
        if let Some(i) = self.tip {
            row.push(-out[i]);
        }
        row
    }

    /// The supports' compressions and the tip at a step's end.
    fn offer_ends(&self, watch: &mut Watch, t: f64, o: &[f64]) {
        for (k, (_, i)) in self.supports.iter().enumerate() {
            watch.offer_support(k, o[*i], t, Place::Rest);
        }
        if let Some(i) = self.tip {
            watch.offer_tip(o[i], t, Place::Rest);
        }
    }

    /// Inside a step whose ends have outputs `oa` and `ob`: the supports' minima and the
    /// tip's extremes where their rates change sign, and the first lift-off, located on the
    /// dense output.
    fn scan(
        &self,
        step: &Step<Phase<N>>,
        (oa, ob): (&[f64], &[f64]),
        watch: &mut Watch,
        lift_off: &mut Option<LiftOff>,
    ) {
        let n_out = self.model.info.outputs.len();
        let at = |x: f64, i: usize| self.outputs(&step.at(x))[i];
        let locate_zero = |i: usize| {
            let g = |_: f64, y: &Phase<N>| self.outputs(y)[i];
            locate(step, g, oa[i], (step.x1, ob[i]), 1e-15)
        };
        for (k, (name, i)) in self.supports.iter().enumerate() {
            if minimum_inside(oa[n_out + i], ob[n_out + i]) {
                let x = locate_zero(n_out + i);
                watch.offer_support(k, at(x, *i), x, Place::Rest);
            }
            if lift_off.is_none() && Direction::Falling.crosses(oa[*i], ob[*i]) {
                *lift_off = Some(LiftOff {
                    time_s: locate_zero(*i),
                    support: name.clone(),
                });
            }
        }
        if let Some(i) = self.tip {
            if extreme_inside(oa[n_out + i], ob[n_out + i]) {
                let x = locate_zero(n_out + i);
                watch.offer_tip(at(x, i), x, Place::Rest);
            }
        }
    }

    /// The extremes for the summary.
    fn extremes(&self, watch: &Watch) -> Extremes {
        let info = self.model.info;
        Extremes {
            loads: watch.loads.loads(
                info,
                info.parameter("ramp_section_modulus")
                    .map(|i| self.parameters[i]),
            ),
            ..watch.extremes_by(self.supports.iter().map(|(name, _)| name.as_str()))
        }
    }
}

/// The model a launch model's launcher uses between rockets: its family's `…_free` twin.
pub fn free_twin(model: &'static ModelInfo) -> Result<&'static ModelInfo, Error> {
    if model.coordinate("xi2").is_none() {
        return Err(Error::usage(
            "model",
            format!(
                "{} has no sliding rocket (it is the launcher between rockets): a salvo and the free motion after the exit start from a launch model, use `model` complete (any `ramp_modes`)",
                model.name
            ),
        ));
    }
    let family = format!("{}_free", model.family);
    registry::models()
        .iter()
        .find(|m| m.family == family && m.variant == model.variant)
        .copied()
        .ok_or_else(|| {
            Error::usage(
                "model",
                format!(
                    "a salvo and the free motion after the exit need a model with a launcher-only twin ({family}); {} has none: use `model` complete (any `ramp_modes`)",
                    model.name
                ),
            )
        })
}

/// Carry a state from one model to another by coordinate name; coordinates the source lacks
/// (the rocket's travel) start at zero.
pub fn carry(from: &ModelInfo, state: &[f64], to: &ModelInfo) -> Vec<f64> {
    let (n_from, n_to) = (from.coordinates.len(), to.coordinates.len());
    let mut out = vec![0.0; 2 * n_to];
    for (j, c) in to.coordinates.iter().enumerate() {
        if let Some(i) = from.coordinate(c.key) {
            out[j] = state[i];
            out[n_to + j] = state[n_from + i];
        }
    }
    out
}
