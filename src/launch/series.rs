//! A launch's time series: its columns, named from the model's coordinates and outputs, and
//! one row of them at a state.

use super::context::{Context, Mode, State};
use super::loads::load_values;
use super::roles::Roles;
use super::summary::{Column, Series};
use crate::model::{Functions, ModelInfo, Prepared, MAX_INPUTS};
use crate::numerics::vector::Phase;

/// A unit as part of a key: `m/s` → `m_s`, `N m` → `n_m`, `kg m^2` → `kg_m2`.
pub fn unit_key(unit: &str) -> String {
    unit.to_lowercase()
        .replace(['/', ' '], "_")
        .replace('^', "")
}

/// The columns every series of a model starts with: time, coordinates, rates, outputs,
/// their rates and their accelerations.
pub fn state_columns(info: &ModelInfo) -> Vec<Column> {
    let mut c = vec![Column {
        key: "t_s".into(),
        description: "time [s]".into(),
    }];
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
    for o in info.outputs {
        c.push(Column {
            key: format!("{}_acceleration_{}_s2", o.key, unit_key(o.unit)),
            description: format!("acceleration of {} [{}/s^2]", o.description, o.unit),
        });
    }
    c
}

/// The columns of a model's time series.
pub fn columns(info: &ModelInfo, roles: &Roles) -> Vec<Column> {
    let mut c = state_columns(info);
    for o in info.observed {
        c.push(Column {
            key: format!("{}_{}", o.key, unit_key(o.unit)),
            description: format!("{} [{}]", o.description, o.unit),
        });
    }
    for o in info.observed {
        c.push(Column {
            key: format!("{}_rate_{}_s", o.key, unit_key(o.unit)),
            description: format!("rate of {} [{}/s]", o.description, o.unit),
        });
    }
    for o in info.accelerated {
        c.push(Column {
            key: format!("{}_{}", o.key, unit_key(o.unit)),
            description: format!("{} [{}]", o.description, o.unit),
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
        c.push(sag_column());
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

/// Append the row of time t (state y in a mode) to a series.
pub fn record<const N: usize>(
    ctx: &Context<N>,
    series: &mut Series,
    t: f64,
    y: &State<N>,
    mode: &Mode,
    in_model: bool,
) {
    let model = &ctx.model;
    let s = t.sqrt();
    let out = ctx.outputs(s, y, mode);
    let mut row = Vec::with_capacity(series.columns.len());
    row.push(t);
    row.extend_from_slice(&y.q);
    row.extend_from_slice(&y.v);
    row.extend_from_slice(&out[..2 * model.info.outputs.len()]);
    let u = ctx.inputs(s, mode);
    // The accelerations once, for the outputs' and for the loads.
    let a = ctx.accelerations(s, y, mode).unwrap_or([f64::NAN; N]);
    row.extend(output_accelerations(model, ctx.pre, y, &u, &a));
    row.extend(load_values(model, ctx.pre, y, &u, &a));
    row.push(ctx.thrust_scale * ctx.thrust.at(t));
    let [kinetic, potential, dissipation] = (model.energies)(ctx.pre, &y.q, &y.v, &u);
    let forces = (model.forces)(ctx.pre, &y.q, &y.v, &u);
    let power: f64 = forces.iter().zip(&y.v).map(|(f, v)| f * v).sum();
    row.extend([kinetic + potential, power, 2.0 * dissipation]);
    if let Some(i) = ctx.roles.tip {
        row.push(-out[i]);
    }
    row.push(if mode.held { 0.0 } else { 1.0 });
    row.extend(mode.contact.iter().map(|&c| if c { 1.0 } else { 0.0 }));
    row.push(if in_model { 1.0 } else { 0.0 });
    series.rows.push(row);
}

/// Each output's acceleration d²o/dt² at a state with accelerations `a`: the rows of the
/// outputs' rates in the output Jacobian, applied to (q̇, q̈). (An output's rate reads no
/// input, so no input's rate enters; the contacts' inputs only jump.)
pub fn output_accelerations<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    y: &Phase<N>,
    u: &[f64; MAX_INPUTS],
    a: &[f64; N],
) -> Vec<f64> {
    let n = model.info.outputs.len();
    let mut jacobian = vec![0.0; 2 * n * 2 * N];
    (model.output_jacobian)(pre, &y.q, &y.v, u, &mut jacobian);
    jacobian
        .chunks(2 * N)
        .skip(n)
        .map(|row| (0..N).map(|j| row[j] * y.v[j] + row[N + j] * a[j]).sum())
        .collect()
}

/// The column of the ramp tip's sag, −η(l10), in a launch's and a coast's series.
pub fn sag_column() -> Column {
    Column {
        key: "sag_m".into(),
        description: "sag of the ramp tip, -eta(l10) [m]".into(),
    }
}
