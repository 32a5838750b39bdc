//! Answers that carry their own verification: the same launch again at a tolerance 100×
//! tighter and with two more shape functions, how far each outcome moved, whether every
//! verdict held, and the bending moment at rest against the statics of the ramp's overhang.
//! What it says is about the user's own launcher, not the reference one.

use serde::Serialize;

use crate::case::Case;
use crate::error::Error;
use crate::launch::summary::VERDICTS;
use crate::launch::{simulate, statics, Settings, Summary};
use crate::model::{registry, ModelInfo};

/// How much tighter the second launch's tolerances are.
pub const TIGHTER: f64 = 0.01;
/// The headline's name for the moment at rest against the statics.
pub const STATICS_KEY: &str = "the moment over the cylinder at rest against the statics";
/// How many more shape functions the third launch has (fewer where the family ends sooner).
pub const MORE_SHAPE_FUNCTIONS: usize = 2;

/// One outcome of the launch and how far it moved.
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    /// The summary's key.
    pub key: String,
    /// Its value in the launch as asked.
    pub value: f64,
    /// |change| / |value| at the tighter tolerance.
    pub tolerance: Option<f64>,
    /// |change| / |value| with more shape functions (None without a richer model).
    pub shape_functions: Option<f64>,
    /// Whether it counts towards the headline: a value, not a time or a place, and not so
    /// small that its relative change says nothing.
    pub headline: bool,
}

/// The bending moment over the cylinder at rest against the statics of the overhang.
#[derive(Clone, Debug, Serialize)]
pub struct StaticsCheck {
    /// The model's [N m].
    pub model_n_m: f64,
    /// −ρA g cos β (l10 − l9)²/2 at the resting pitch [N m].
    pub statics_n_m: f64,
    /// |model / statics − 1|.
    pub error: f64,
}

/// The energy balance of the launch on the ramp: T + V changes by the work of the point
/// forces less what the dashpots dissipate, ∫ (Q·q̇ − 2D) dt, over a series every
/// `ENERGY_STEP` (Simpson's rule; the hold's latch does no work).
#[derive(Clone, Debug, Serialize)]
pub struct EnergyCheck {
    /// ΔE − ∫ (Q·q̇ − 2D) dt [J].
    pub residual_j: f64,
    /// ∫ |Q·q̇| dt + ∫ 2D dt, the scale [J].
    pub work_j: f64,
    /// |residual| / work.
    pub error: f64,
}

/// The series step of the energy balance [s].
pub const ENERGY_STEP: f64 = 1e-5;

/// The verification of one launch.
#[derive(Clone, Debug, Serialize)]
pub struct Verification {
    /// The model verified.
    pub model: String,
    /// The richer model it was compared with, if its family has one.
    pub richer_model: Option<String>,
    /// The tolerances of the tighter launch.
    pub tighter_rtol: f64,
    pub tighter_atol: f64,
    /// Every numeric outcome of the summary.
    pub checks: Vec<Check>,
    /// The largest relative change of a headline outcome, both comparisons, or the moment at
    /// rest's distance from the statics where that is larger.
    pub converged_to: f64,
    /// Its key.
    pub worst: String,
    /// The verdicts that came out otherwise in one of the other launches.
    pub verdicts_changed: Vec<String>,
    /// The moment at rest against the statics, where the model has it.
    pub statics: Option<StaticsCheck>,
    /// The energy balance to the exit, where the model has energies.
    pub energy: Option<EnergyCheck>,
}

/// Run the launch as asked, tighter and richer, and compare.
pub fn verify(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<Verification, Error> {
    // The launch as asked, with a fine series for its energy balance (the series is read off
    // the steps' continuous extension: the steps are the same).
    let base = simulate(
        case,
        model,
        &Settings {
            output_step: Some(ENERGY_STEP),
            ..settings.clone()
        },
    )?;
    let energy = energy_check(&base);
    let base = base.summary;
    let tight_settings = Settings {
        rtol: settings.rtol * TIGHTER,
        atol: settings.atol * TIGHTER,
        ..settings.clone()
    };
    let tight = simulate(case, model, &tight_settings)?.summary;
    let richer_model = richer(model);
    let richer = match richer_model {
        Some(m) => Some(simulate(case, m, settings)?.summary),
        None => None,
    };
    let values = |s: &Summary| -> Vec<(String, f64)> {
        let json = serde_json::to_value(s).unwrap_or_default();
        let mut out = vec![];
        if let Some(map) = json.as_object() {
            for (k, v) in map {
                if let Some(x) = v.as_f64() {
                    out.push((k.clone(), x));
                }
            }
        }
        out
    };
    let (tight_values, richer_values) = (values(&tight), richer.as_ref().map(&values));
    let find =
        |list: &[(String, f64)], key: &str| list.iter().find(|(k, _)| k == key).map(|(_, v)| *v);
    let mut checks = vec![];
    for (key, value) in values(&base) {
        let change = |other: Option<f64>| other.map(|o| relative(value, o));
        checks.push(Check {
            headline: headline(&key, value),
            tolerance: change(find(&tight_values, &key)),
            shape_functions: richer_values.as_ref().and_then(|r| change(find(r, &key))),
            key,
            value,
        });
    }
    let (mut converged_to, mut worst) = (0.0, String::new());
    for c in checks.iter().filter(|c| c.headline) {
        for e in [c.tolerance, c.shape_functions].into_iter().flatten() {
            if e > converged_to {
                (converged_to, worst) = (e, c.key.clone());
            }
        }
    }
    // The moment at rest is an answer too: its distance from the statics counts.
    let statics = statics_check(case, model, &base)?;
    if let Some(s) = statics.as_ref().filter(|s| s.error > converged_to) {
        (converged_to, worst) = (s.error, STATICS_KEY.to_string());
    }
    let verdicts_changed = VERDICTS
        .iter()
        .filter(|v| {
            let asked = (v.read)(&base);
            (v.read)(&tight) != asked || richer.as_ref().is_some_and(|r| (v.read)(r) != asked)
        })
        .map(|v| v.key.to_string())
        .collect();
    Ok(Verification {
        model: model.name.to_string(),
        richer_model: richer_model.map(|m| m.name.to_string()),
        tighter_rtol: tight_settings.rtol,
        tighter_atol: tight_settings.atol,
        checks,
        converged_to,
        worst,
        verdicts_changed,
        statics,
        energy,
    })
}

/// The energy balance over the series' rows on the ramp (to the exit).
fn energy_check(launch: &crate::launch::Launch) -> Option<EnergyCheck> {
    let s = &launch.series;
    let (e, p, d) = (
        s.column("energy_j")?,
        s.column("input_power_w")?,
        s.column("dissipated_power_w")?,
    );
    let exit = launch.summary.exit_time_s.unwrap_or(f64::INFINITY);
    // Evenly spaced rows only (events add rows between), up to the exit.
    let rows: Vec<&Vec<f64>> = s.rows.iter().filter(|r| r[0] <= exit).collect();
    let mut evenly: Vec<&Vec<f64>> = vec![];
    for r in rows {
        let on_grid = (r[0] / ENERGY_STEP - (r[0] / ENERGY_STEP).round()).abs() < 1e-6;
        if on_grid && evenly.last().is_none_or(|l| r[0] > l[0]) {
            evenly.push(r);
        }
    }
    if evenly.len() < 3 {
        return None;
    }
    // An odd number of rows for Simpson's rule.
    if evenly.len().is_multiple_of(2) {
        evenly.pop();
    }
    let h = ENERGY_STEP;
    let (mut work, mut scale) = (0.0, 0.0);
    for k in (0..evenly.len() - 2).step_by(2) {
        let f = |r: &Vec<f64>| r[p] - r[d];
        let g = |r: &Vec<f64>| r[p].abs() + r[d].abs();
        let (a, b, c) = (evenly[k], evenly[k + 1], evenly[k + 2]);
        work += h / 3.0 * (f(a) + 4.0 * f(b) + f(c));
        scale += h / 3.0 * (g(a) + 4.0 * g(b) + g(c));
    }
    let (first, last) = (evenly[0], evenly[evenly.len() - 1]);
    let residual = last[e] - first[e] - work;
    Some(EnergyCheck {
        residual_j: residual,
        work_j: scale,
        error: if scale > 0.0 {
            residual.abs() / scale
        } else {
            0.0
        },
    })
}

/// The same family with two more shape functions, or else the fewest more it has (the
/// spatial family: 1 and 4), if it has more.
fn richer(model: &'static ModelInfo) -> Option<&'static ModelInfo> {
    let more: Vec<&'static ModelInfo> = registry::models()
        .iter()
        .copied()
        .filter(|m| m.family == model.family && m.variant > model.variant)
        .collect();
    let wanted = model.variant + MORE_SHAPE_FUNCTIONS;
    more.iter()
        .find(|m| m.variant == wanted)
        .or_else(|| more.iter().min_by_key(|m| m.variant))
        .copied()
}

/// |a − b| / |a| (0 where both are 0).
fn relative(a: f64, b: f64) -> f64 {
    let scale = a.abs().max(b.abs());
    if scale == 0.0 {
        0.0
    } else {
        (a - b).abs() / scale
    }
}

/// Whether an outcome counts towards the headline: a value (not the time or the place of an
/// extreme, which move a lot for a flat one) above the floor of its unit.
fn headline(key: &str, value: f64) -> bool {
    let extreme = key.starts_with("max_") || key.starts_with("min_");
    if (extreme && (key.ends_with("_time_s") || key.ends_with("_at_m")))
        || key.ends_with("_after_s")
    {
        return false;
    }
    // The unit is the key's suffix; the longest that matches.
    let floors = [
        ("_n_m", 1.0),
        ("_m_s", 1e-6),
        ("_rad_s", 1e-9),
        ("_pa", 1e3),
        ("_kg", 1e-6),
        ("_rad", 1e-9),
        ("_n", 1.0),
        ("_m", 1e-6),
        ("_s", 1e-9),
    ];
    floors
        .iter()
        .find(|(suffix, _)| key.ends_with(suffix))
        .is_some_and(|(_, floor)| value.abs() > *floor)
}

/// The moment over the cylinder at rest against the overhang's statics.
fn statics_check(
    case: &Case,
    model: &'static ModelInfo,
    base: &Summary,
) -> Result<Option<StaticsCheck>, Error> {
    let resolved = case.for_model(model)?.resolved;
    let key = |k: &str| resolved.get(k);
    let pitch = base.static_state.get("xi1_rad").copied().unwrap_or(0.0);
    let moment = base
        .static_state
        .get("ramp_bending_moment_at_support_n_m")
        .copied();
    Ok(moment
        .zip(statics::moment_over_support(&key, pitch))
        .map(|(m, s)| StaticsCheck {
            model_n_m: m,
            statics_n_m: s,
            error: (m / s - 1.0).abs(),
        }))
}
