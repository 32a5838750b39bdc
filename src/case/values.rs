//! What the user set: values by key from a launcher file and `KEY=VALUE` overrides, and
//! their resolution against one model (its defaults, derived values and admissible ranges).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::keys::{all_keys, describe, model_keys, models_with, CASE_KEYS};
use crate::error::Error;
use crate::model::{Bound, Default, ModelInfo, ParameterInfo};

/// The table of a launcher file that holds the options a run was made with.
pub const RUN_TABLE: &str = "run";

/// The values a user set, by key, each with where it came from.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Values {
    set: BTreeMap<String, (f64, String)>,
}

/// A user's values resolved for one model: every parameter of the model in its order,
/// derived defaults filled in, and the case keys.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    /// The model.
    pub model: &'static ModelInfo,
    /// Its parameters, in the order of `model.parameters`.
    pub parameters: Vec<f64>,
    /// Which of them the user set (the rest are defaults or derived).
    pub given: Vec<bool>,
    /// `engines`.
    pub engines: f64,
    /// `allowable_tip_deflection` [m].
    pub allowable_tip_deflection: f64,
    /// `ramp_allowable_stress` [Pa].
    pub ramp_allowable_stress: f64,
    /// `thrust_scale`.
    pub thrust_scale: f64,
    /// Keys the user set that this model does not use (known to other models).
    pub unused: Vec<String>,
    /// Keys the user set that this case does not use, each with why.
    pub ignored: Vec<String>,
    /// Values the user set far outside the range a real launcher's lies in, each with why.
    pub implausible: Vec<String>,
}

impl Resolved {
    /// What the verdicts judge against.
    pub fn allowables(&self) -> crate::launch::Allowables {
        crate::launch::Allowables {
            allowable_tip_deflection_m: self.allowable_tip_deflection,
            ramp_allowable_stress_pa: self.ramp_allowable_stress,
        }
    }

    /// A parameter or case value by key.
    pub fn get(&self, key: &str) -> Option<f64> {
        match key {
            "engines" => Some(self.engines),
            "allowable_tip_deflection" => Some(self.allowable_tip_deflection),
            "ramp_allowable_stress" => Some(self.ramp_allowable_stress),
            "thrust_scale" => Some(self.thrust_scale),
            k => self.model.parameter(k).map(|i| self.parameters[i]),
        }
    }
}

fn bad(key: &str, reason: impl Into<String>) -> Error {
    Error::Parameter {
        key: key.to_string(),
        reason: reason.into(),
    }
}

/// An unknown key: the nearest known key, if one is near, and every known key.
pub fn unknown(key: &str) -> Error {
    let keys = all_keys();
    let nearest = keys
        .iter()
        .map(|k| (strsim::jaro_winkler(key, k), k))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .filter(|(score, _)| *score > 0.85)
        .map(|(_, k)| format!("did you mean `{k}`? "))
        .unwrap_or_default();
    bad(
        key,
        format!("unknown key; {nearest}known keys: {}", keys.join(", ")),
    )
}

/// The line of a launcher file on which `key` is set, if it can be found.
fn line_of(text: &str, key: &str) -> Option<usize> {
    text.lines().position(|line| {
        line.trim_start()
            .strip_prefix(key)
            .is_some_and(|rest| rest.trim_start().starts_with('='))
    })
}

/// Shortest text that reads back as the same number.
pub fn number(v: f64) -> String {
    let plain = format!("{v}");
    let sci = format!("{v:e}");
    if plain.len() <= sci.len() + 2 {
        if plain.contains('.') || plain.contains("inf") || plain.contains("NaN") {
            plain
        } else {
            format!("{plain}.0")
        }
    } else {
        sci
    }
}

impl Values {
    /// Nothing set: the reference launcher.
    pub fn new() -> Values {
        Values::default()
    }

    /// The value set for a key, if any.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.set.get(key).map(|(v, _)| *v)
    }

    /// The keys set, in order.
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.set.keys().map(String::as_str)
    }

    /// Set a key that some model or the case knows.
    pub fn set(&mut self, key: &str, value: f64, origin: &str) -> Result<(), Error> {
        if describe(key).is_none() {
            return Err(unknown(key));
        }
        self.set
            .insert(key.to_string(), (value, origin.to_string()));
        Ok(())
    }

    /// The same values with one key changed.
    pub fn with(&self, key: &str, value: f64) -> Result<Values, Error> {
        let mut v = self.clone();
        v.set(key, value, "study")?;
        Ok(v)
    }

    /// Apply a `KEY=VALUE` override.
    pub fn apply(&mut self, assignment: &str) -> Result<(), Error> {
        // What cannot be read as KEY=NUMBER is a malformed command line (exit code 2).
        let malformed = |key: &str, why: String| {
            Error::malformed("set", format!("`set` {}: {why}", key.trim()))
        };
        let (key, value) = assignment
            .split_once('=')
            .ok_or_else(|| malformed(assignment, "expected KEY=VALUE".into()))?;
        let (key, value) = (key.trim(), value.trim());
        if value.is_empty() {
            return Err(malformed(key, "missing value".into()));
        }
        let v: f64 = value
            .parse()
            .map_err(|_| malformed(key, format!("`{value}` is not a number")))?;
        self.set(key, v, "set")
    }

    /// Read a launcher file: `key = number` lines. `file` names it in messages.
    pub fn from_toml(text: &str, file: &str) -> Result<Values, Error> {
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            Error::Toml {
                file: file.to_string(),
                line,
                reason: e.message().to_string(),
            }
        })?;
        let mut values = Values::new();
        for (key, value) in &table {
            // The options a run was made with, which the command line reads (not a key).
            if key == RUN_TABLE && value.is_table() {
                continue;
            }
            let v = match value {
                toml::Value::Float(f) => *f,
                toml::Value::Integer(i) => *i as f64,
                other => {
                    return Err(bad(
                        key,
                        format!("expected a number, found {} (in {file})", other.type_str()),
                    ))
                }
            };
            let place = match line_of(text, key) {
                Some(i) => format!("{file}, line {}", i + 1),
                None => file.to_string(),
            };
            values.set(key, v, file).map_err(|e| match e {
                Error::Parameter { key, reason } => Error::Parameter {
                    key,
                    reason: format!("{reason} (in {place})"),
                },
                other => other,
            })?;
        }
        Ok(values)
    }

    /// Resolve for a model: defaults, derived values, ranges. `has_table` lifts the
    /// 3-or-4 rule on `engines`.
    pub fn resolve(
        &self,
        model: &'static ModelInfo,
        derive: fn(&mut [f64], &[bool]),
        has_table: bool,
    ) -> Result<Resolved, Error> {
        let n = model.parameters.len();
        let mut parameters = vec![f64::NAN; n];
        let mut given = vec![false; n];
        for (i, p) in model.parameters.iter().enumerate() {
            if let Some(v) = self.get(p.key) {
                parameters[i] = v;
                given[i] = true;
            } else if let Default::Value(v) = p.default {
                parameters[i] = v;
            }
        }
        // Check what is given before deriving from it: each value's own range first, then
        // the bounds by other keys (so that `ramp_length = 0` is blamed on itself).
        let known =
            |i: usize, p: &ParameterInfo| given[i] || matches!(p.default, Default::Value(_));
        for pass in [false, true] {
            for (i, p) in model.parameters.iter().enumerate() {
                if known(i, p) {
                    let other = |k: &str| {
                        if pass {
                            model.parameter(k).map(|j| parameters[j])
                        } else {
                            None
                        }
                    };
                    check(p, parameters[i], &other)?;
                }
            }
        }
        derive(&mut parameters, &given);
        for (i, p) in model.parameters.iter().enumerate() {
            if !given[i] {
                check(p, parameters[i], &|k| {
                    model.parameter(k).map(|j| parameters[j])
                })
                .map_err(|e| derived_error(model, p, &parameters, e))?;
            }
        }
        let case = |key: &str| -> Result<f64, Error> {
            let info = CASE_KEYS.iter().find(|k| k.key == key).expect("a case key");
            let v = self.get(key).unwrap_or(match info.default {
                Default::Value(v) => v,
                Default::Derived(_) => f64::NAN,
            });
            check(info, v, &|_| None)?;
            Ok(v)
        };
        let engines = case("engines")?;
        if !has_table && engines != 3.0 && engines != 4.0 {
            return Err(bad(
                "engines",
                format!("must be 3 or 4 unless a thrust table is given (got {engines})"),
            ));
        }
        let mut ignored = vec![];
        if has_table && self.get("engines").is_some() {
            ignored.push(format!(
                "engines = {engines} is not used: the thrust table gives the thrust of all engines together"
            ));
        }
        let unused = self
            .keys()
            .filter(|k| model.parameter(k).is_none() && !CASE_KEYS.iter().any(|c| c.key == *k))
            .map(String::from)
            .collect();
        let given_values = model
            .parameters
            .iter()
            .zip(&parameters)
            .zip(&given)
            .filter(|(_, &g)| g)
            .map(|((p, &v), _)| (p, v))
            .chain(
                CASE_KEYS
                    .iter()
                    .filter_map(|c| self.get(c.key).map(|v| (c, v))),
            );
        let mut implausible: Vec<String> = given_values
            .filter_map(|(p, v)| implausibility(p, v))
            .collect();
        // The geometry as a whole: refused if it cannot be built, warned about if unusual.
        let value = |k: &str| model.parameter(k).map(|j| parameters[j]);
        for f in super::geometry::findings(&value) {
            if f.refuse {
                return Err(bad(f.key, f.reason));
            }
            implausible.push(f.reason);
        }
        implausible.extend(super::geometry::short_overhang(&value, model.variant));
        Ok(Resolved {
            model,
            parameters,
            given,
            engines,
            allowable_tip_deflection: case("allowable_tip_deflection")?,
            ramp_allowable_stress: case("ramp_allowable_stress")?,
            thrust_scale: case("thrust_scale")?,
            unused,
            ignored,
            implausible,
        })
    }

    /// A launcher file for a model with every key: what the user set as values, the rest
    /// as the reference values, derived ones commented out so that they stay derived.
    pub fn to_toml(&self, resolved: &Resolved) -> String {
        let mut s = format!(
            "# Launcher parameters for the {} model (SI units; elevation in degrees).\n\
             # Derived values are commented out: they follow the keys they derive from.\n",
            resolved.model.name
        );
        for info in model_keys(resolved.model) {
            let value = resolved.get(info.key).unwrap_or(f64::NAN);
            let set = self.get(info.key).is_some();
            let note = match info.default {
                Default::Derived(formula) if !set => {
                    let _ = writeln!(
                        s,
                        "# {} = {}  # [{}] derived: {formula}; {}",
                        info.key,
                        number(value),
                        info.unit,
                        info.description
                    );
                    continue;
                }
                _ if info.assumed => " (assumed)",
                _ => "",
            };
            let _ = writeln!(
                s,
                "{} = {}  # [{}] {}{note}",
                info.key,
                number(value),
                info.unit,
                info.description
            );
        }
        s
    }
}

/// A derived value out of range names the keys it comes from.
fn derived_error(model: &ModelInfo, p: &ParameterInfo, values: &[f64], e: Error) -> Error {
    let Default::Derived(formula) = p.default else {
        return e;
    };
    let reason = match &e {
        Error::Parameter { reason, .. } => reason.clone(),
        other => other.to_string(),
    };
    let sources: Vec<String> = model
        .parameters
        .iter()
        .zip(values)
        .filter(|(q, _)| {
            formula
                .split(|c: char| !c.is_alphanumeric() && c != '_')
                .any(|w| w == q.symbol)
                && q.key != p.key
        })
        .map(|(q, v)| format!("{} = {}", q.key, number(*v)))
        .collect();
    bad(
        p.key,
        format!(
            "derived as {formula} from {}: {reason}",
            if sources.is_empty() {
                "the other keys".to_string()
            } else {
                sources.join(", ")
            }
        ),
    )
}

/// Whether a value lies in a key's range (`other` gives another key's value).
pub fn check(
    info: &ParameterInfo,
    v: f64,
    other: &dyn Fn(&str) -> Option<f64>,
) -> Result<(), Error> {
    let fail = |reason: String| Err(bad(info.key, format!("{reason} (got {})", number(v))));
    if !v.is_finite() {
        return fail("must be a finite number".into());
    }
    match info.min {
        Bound::Exclusive(lo) if v <= lo => {
            return fail(if lo == 0.0 {
                "must be positive".into()
            } else {
                format!("must be above {lo}")
            })
        }
        Bound::Inclusive(lo) if v < lo => {
            return fail(if lo == 0.0 {
                "must not be negative".into()
            } else {
                format!("must be at least {lo}")
            })
        }
        _ => {}
    }
    match info.max {
        Bound::Exclusive(hi) if v >= hi => {
            let range = match info.min {
                Bound::Exclusive(lo) => format!("must lie inside ({lo}, {hi})"),
                _ => format!("must be below {hi}"),
            };
            return fail(range);
        }
        Bound::Inclusive(hi) if v > hi => return fail(format!("must be at most {hi}")),
        Bound::Key(k) => {
            if let Some(limit) = other(k) {
                if v >= limit {
                    return fail(format!("must lie below {k} = {}", number(limit)));
                }
            }
        }
        _ => {}
    }
    Ok(())
}

/// Why a value given for a key is implausible, if it lies outside the key's plausible range.
fn implausibility(info: &ParameterInfo, v: f64) -> Option<String> {
    let (lo, hi) = info.plausible?;
    if (lo..=hi).contains(&v) {
        return None;
    }
    let unit = if info.unit == "-" {
        String::new()
    } else {
        format!(" {}", info.unit)
    };
    let bound = |x: f64| {
        if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    };
    Some(format!(
        "{} = {}{unit} lies outside the range of a real launcher, {} to {}{unit}: is it in another unit?",
        info.key,
        number(v),
        bound(lo),
        bound(hi)
    ))
}

/// A note for stderr on keys set but not used by a model, and on implausible values.
pub fn unused_note(resolved: &Resolved) -> Option<String> {
    let mut lines: Vec<String> = resolved
        .implausible
        .iter()
        .map(|why| format!("warning: {why}"))
        .chain(resolved.ignored.iter().map(|why| format!("note: {why}")))
        .collect();
    if !resolved.unused.is_empty() {
        let parts: Vec<String> = resolved
            .unused
            .iter()
            .map(|k| format!("{k} (used by {})", models_with(k).join(", ")))
            .collect();
        lines.push(format!(
            "note: the {} model does not use {}",
            resolved.model.name,
            parts.join("; ")
        ));
    }
    (!lines.is_empty()).then(|| lines.join("\n"))
}
