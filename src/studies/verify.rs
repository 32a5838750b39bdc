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
    /// The largest relative change of a headline outcome, both comparisons.
    pub converged_to: f64,
    /// Its key.
    pub worst: String,
    /// The verdicts that came out otherwise in one of the other launches.
    pub verdicts_changed: Vec<String>,
    /// The moment at rest against the statics, where the model has it.
    pub statics: Option<StaticsCheck>,
}

/// Run the launch as asked, tighter and richer, and compare.
pub fn verify(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
) -> Result<Verification, Error> {
    let base = simulate(case, model, settings)?.summary;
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
        statics: statics_check(case, model, &base)?,
    })
}

/// The same family with up to two more shape functions, if it has more.
fn richer(model: &'static ModelInfo) -> Option<&'static ModelInfo> {
    (1..=MORE_SHAPE_FUNCTIONS)
        .rev()
        .find_map(|more| registry::resolve(model.family, Some(model.variant + more)).ok())
        .filter(|m| m.name != model.name && m.family == model.family)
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
