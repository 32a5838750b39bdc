//! The launcher between two rockets of a salvo: a model without a sliding rocket (the same
//! energies as the launch's, less the rocket's own), carried on from the state the departing
//! rocket left it in, and integrated in time until the next ignition. No thrust acts; the
//! supports stay on the paper's bilateral springs, and a compression that falls below zero is
//! reported as a lift-off, with what follows flagged as outside the model.

use super::context::Mode;
use super::extremes::Place;
use super::loads::{load_values, peak_along, LoadWatch, Peak, Probe, MOMENT_FIELD};
use super::rest::rest_inputs;
use super::series::{output_accelerations, state_columns};
use super::summary::{Column, Extremes, LiftOff, Series};
use crate::error::{Error, Failure};
use crate::model::{Functions, ModelInfo};
use crate::numerics::dopri5::Dopri5;
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::{Counters, Options, Step};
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
/// series on the grid k · `output_step` of absolute time.
pub fn coast<const N: usize>(
    model: &Functions<N>,
    parameters: &[f64],
    start: &[f64],
    (t0, t1): (f64, f64),
    rtol: f64,
    atol: f64,
    output_step: Option<f64>,
) -> Result<Coast, Error> {
    let info = model.info;
    let pre = (model.prepare)(parameters);
    let u = rest_inputs(info);
    let n_out = info.outputs.len();
    let outputs = |y: &Phase<N>| {
        let mut out = vec![0.0; 2 * n_out];
        (model.outputs)(&pre, &y.q, &y.v, &u, &mut out);
        out
    };
    let index = |key: &str| info.outputs.iter().position(|o| o.key == key);
    let supports: Vec<(String, usize)> = info
        .outputs
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            o.key
                .strip_prefix("ground_compression_")
                .map(|s| (s.to_uppercase(), i))
        })
        .collect();
    let tip = index("tip_deflection");
    let mut y = Phase {
        q: std::array::from_fn(|i| start[i]),
        v: std::array::from_fn(|i| start[N + i]),
    };
    let rate = |_t: f64, y: &Phase<N>| -> Phase<N> {
        let (m, f) = (model.dynamics)(&pre, &y.q, &y.v, &u);
        match solve_spd(&m, &f) {
            Some(a) => Phase { q: y.v, v: a },
            None => Phase {
                q: [f64::NAN; N],
                v: [f64::NAN; N],
            },
        }
    };
    let mut series = Series {
        columns: if output_step.is_some() {
            columns_of(model.info)
        } else {
            vec![]
        },
        rows: vec![],
    };
    let record = |series: &mut Series, t: f64, y: &Phase<N>| {
        let mut row = vec![t];
        row.extend_from_slice(&y.q);
        row.extend_from_slice(&y.v);
        let out = outputs(y);
        row.extend_from_slice(&out);
        row.extend(output_accelerations(model, &pre, y, &u, &rate(t, y).v));
        let [kinetic, potential, _] = (model.energies)(&pre, &y.q, &y.v, &u);
        row.push(kinetic + potential);
        if let Some(i) = tip {
            row.push(-out[i]);
        }
        series.rows.push(row);
    };
    // The smallest compression of each support and the largest |tip|, with their times.
    let mut lows: Vec<(f64, f64)> = vec![(f64::INFINITY, t0); supports.len()];
    let mut high: (f64, f64) = (0.0, t0);
    let mut lift_off: Option<LiftOff> = None;
    let offer = |lows: &mut Vec<(f64, f64)>, high: &mut (f64, f64), t: f64, o: &[f64]| {
        for (k, (_, i)) in supports.iter().enumerate() {
            if o[*i] < lows[k].0 {
                lows[k] = (o[*i], t);
            }
        }
        if let Some(i) = tip {
            if o[i].abs() > high.0.abs() {
                *high = (o[i], t);
            }
        }
    };
    // The loads: the observed quantities and their rates (which read the accelerations),
    // and the bending moment's peak along the ramp.
    let observed = |_: f64, y: &Phase<N>| load_values(model, &pre, y, &u, &rate(0.0, y).v);
    let mut positions = vec![0.0; info.stations()];
    (model.field_positions)(parameters, &mut positions);
    let peak = |_: f64, y: &Phase<N>| {
        let (first, field) = info.field(MOMENT_FIELD)?;
        let mut all = vec![0.0; info.stations()];
        (model.field_values)(&pre, &y.q, &y.v, &u, &mut all);
        let range = first..first + field.stations;
        let values = all[range.clone()].to_vec();
        peak_along(&positions[range], &values).map(|(at, value)| Peak {
            value,
            at,
            t: 0.0,
            stations: values,
        })
    };
    let with_time = |t: f64, p: Option<Peak>| p.map(|p| Peak { t, ..p });
    let probe = Probe {
        observed: &observed,
        peak: &|t, y| with_time(t, peak(t, y)),
        time: |t| t,
    };
    let steady = Mode {
        held: false,
        held_again: false,
        contact: vec![],
    };
    let mut loads = LoadWatch::new(info);
    loads.offer(&observed(t0, &y), t0, Place::Rest);
    loads.offer_peak(with_time(t0, peak(t0, &y)));
    // The outputs at the current step's start: the last step's end.
    let mut oa = outputs(&y);
    offer(&mut lows, &mut high, t0, &oa);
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
        let mut integrator = Dopri5::new(rate, t0, y, t1, options)
            .map_err(|e| fail(e.failure, t0, e.to_string()))?;
        loop {
            let step: Step<Phase<N>> = integrator
                .step(t1)
                .map_err(|e| fail(e.failure, integrator.x(), e.to_string()))?;
            let ob = outputs(&step.y1);
            // Extremes where a rate changes sign inside the step, located on the dense output.
            for (k, (name, i)) in supports.iter().enumerate() {
                let rate_of = |_: f64, y: &Phase<N>| outputs(y)[n_out + i];
                if Direction::Rising.crosses(oa[n_out + i], ob[n_out + i]) {
                    let x = locate(
                        &step,
                        rate_of,
                        oa[n_out + i],
                        (step.x1, ob[n_out + i]),
                        1e-15,
                    );
                    let value = outputs(&step.at(x))[*i];
                    if value < lows[k].0 {
                        lows[k] = (value, x);
                    }
                }
                if lift_off.is_none() && Direction::Falling.crosses(oa[*i], ob[*i]) {
                    let g = |_: f64, y: &Phase<N>| outputs(y)[*i];
                    let x = locate(&step, g, oa[*i], (step.x1, ob[*i]), 1e-15);
                    lift_off = Some(LiftOff {
                        time_s: x,
                        support: name.clone(),
                    });
                }
            }
            if let Some(i) = tip {
                let rate_of = |_: f64, y: &Phase<N>| outputs(y)[n_out + i];
                if oa[n_out + i] * ob[n_out + i] < 0.0 {
                    let x = locate(
                        &step,
                        rate_of,
                        oa[n_out + i],
                        (step.x1, ob[n_out + i]),
                        1e-15,
                    );
                    let value = outputs(&step.at(x))[i];
                    if value.abs() > high.0.abs() {
                        high = (value, x);
                    }
                }
            }
            offer(&mut lows, &mut high, step.x1, &ob);
            let (mut step, x1) = (step, step.x1);
            loads.scan(&probe, &mut step, &mut |_| {}, (0, x1), &steady, 1e-15);
            if let (Some(dt), Some(k)) = (output_step, next.as_mut()) {
                while (*k as f64) * dt <= step.x1 {
                    let t = *k as f64 * dt;
                    record(&mut series, t, &step.at(t));
                    *k += 1;
                }
            }
            y = step.y1;
            oa = ob;
            if step.x1 >= t1 {
                break;
            }
        }
        counters = integrator.counters;
    }
    let compression = |name: &str| {
        supports
            .iter()
            .position(|(n, _)| n == name)
            .map(|k| lows[k])
    };
    let extremes = Extremes {
        min_ground_compression_a_m: compression("A").map(|l| l.0),
        min_ground_compression_a_time_s: compression("A").map(|l| l.1),
        min_ground_compression_d_m: compression("D").map(|l| l.0),
        min_ground_compression_d_time_s: compression("D").map(|l| l.1),
        max_abs_tip_deflection_m: tip.map(|_| high.0.abs()),
        max_abs_tip_deflection_time_s: tip.map(|_| high.1),
        loads: loads.loads(
            info,
            info.parameter("ramp_section_modulus")
                .map(|i| parameters[i]),
        ),
    };
    Ok(Coast {
        series,
        extremes,
        lift_off,
        final_state: y.q.iter().chain(&y.v).copied().collect(),
        counters,
    })
}
