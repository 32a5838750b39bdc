//! The keys a user can set: every parameter of every generated model (from the models' own
//! lists) and the keys of a launch case that are not model parameters. One table each,
//! looked up by name.

use crate::error::Error;
use crate::model::registry::models;
use crate::model::{Bound, Default, ModelInfo, ParameterInfo};

/// The keys of a launch that are not parameters of the equations.
pub static CASE_KEYS: &[ParameterInfo] = &[
    ParameterInfo {
        key: "engines",
        symbol: "-",
        description: "number of engines, 3 or 4: selects the paper's thrust fit (any count with a thrust table)",
        unit: "-",
        default: Default::Value(3.0),
        assumed: false,
        min: Bound::Exclusive(0.0),
        max: Bound::None,
        plausible: Some((1.0, 16.0)),
    },
    ParameterInfo {
        key: "allowable_tip_deflection",
        symbol: "-",
        description: "allowable ramp-tip deflection |eta(l10)| (the ramp criterion)",
        unit: "m",
        default: Default::Value(0.006),
        assumed: true,
        min: Bound::Exclusive(0.0),
        max: Bound::None,
        plausible: Some((1e-4, 0.5)),
    },
    ParameterInfo {
        key: "ramp_allowable_stress",
        symbol: "-",
        description: "allowable bending stress of the ramp (the ramp-stress criterion: max |M| / W)",
        unit: "Pa",
        default: Default::Value(2.35e8),
        assumed: true,
        min: Bound::Exclusive(0.0),
        max: Bound::None,
        plausible: Some((1e7, 2e9)),
    },
    ParameterInfo {
        key: "thrust_scale",
        symbol: "-",
        description: "factor on the thrust history (round-to-round scatter of the motor)",
        unit: "-",
        default: Default::Value(1.0),
        assumed: false,
        min: Bound::Exclusive(0.0),
        max: Bound::None,
        plausible: Some((0.2, 5.0)),
    },
];

/// The description of a key, from the case keys or the first model that has it.
pub fn describe(key: &str) -> Option<&'static ParameterInfo> {
    CASE_KEYS.iter().find(|k| k.key == key).or_else(|| {
        models()
            .iter()
            .flat_map(|m| m.parameters.iter())
            .find(|p| p.key == key)
    })
}

/// Every key any model or the case knows, in a stable order (case keys last).
pub fn all_keys() -> Vec<&'static str> {
    let mut keys: Vec<&'static str> = vec![];
    for m in models() {
        for p in m.parameters {
            if !keys.contains(&p.key) {
                keys.push(p.key);
            }
        }
    }
    keys.extend(CASE_KEYS.iter().map(|k| k.key));
    keys
}

/// The keys of one model, then the case keys.
pub fn model_keys(model: &ModelInfo) -> Vec<&'static ParameterInfo> {
    model.parameters.iter().chain(CASE_KEYS.iter()).collect()
}

/// The models that have a parameter, by name.
pub fn models_with(key: &str) -> Vec<&'static str> {
    models()
        .iter()
        .filter(|m| m.parameter(key).is_some())
        .map(|m| m.name)
        .collect()
}

/// Refuse a key the model does not use (a study that varies it would change nothing).
pub fn check_used(key: &str, model: &ModelInfo) -> Result<(), Error> {
    if model.parameter(key).is_some() || CASE_KEYS.iter().any(|k| k.key == key) {
        Ok(())
    } else {
        Err(Error::Parameter {
            key: key.to_string(),
            reason: format!("the {} model does not use this key", model.name),
        })
    }
}
