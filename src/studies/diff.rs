//! Which derived terms differ between two models: each energy term, T, V, M_ij, f_i and Q_i,
//! read from the listings every model carries (no symbolica at run time), with their values
//! at one state so that the size of each change shows.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::case::Case;
use crate::error::Error;
use crate::launch::rest::{rest_inputs, resting_state};
use crate::model::dynamic::equations;
use crate::model::ModelInfo;

/// (name, expression) of every derived term in a listing, in order.
pub fn terms(listing: &str) -> Vec<(String, String)> {
    let mut out = vec![];
    let mut heading = String::new();
    let mut name: Option<String> = None;
    for line in listing.lines() {
        if let Some(h) = line.strip_prefix("== ").and_then(|l| l.strip_suffix(" ==")) {
            heading = h.to_string();
            name = match h {
                h if h.starts_with("T,") => Some("T".into()),
                h if h.starts_with("V,") => Some("V".into()),
                h if h.starts_with("D,") => Some("D".into()),
                _ => None,
            };
        } else if let Some(expr) = line.strip_prefix("  ") {
            if let Some(n) = name.take() {
                out.push((n, expr.to_string()));
            }
        } else if !line.is_empty()
            && (heading.starts_with("Kinetic")
                || heading.starts_with("Potential")
                || heading.starts_with("Dissipation"))
        {
            name = Some(line.to_string());
        } else if let Some((n, _)) = line.split_once(": ") {
            if n.starts_with("M[") || n.starts_with("f[") || n.starts_with("Q[") {
                name = Some(n.to_string());
            }
        }
    }
    out
}

/// The numbers of every term of a model at the given states (coordinates and rates by key).
fn numbers(
    model: &'static ModelInfo,
    case: &Case,
    states: &[BTreeMap<String, (f64, f64)>],
) -> Result<Vec<BTreeMap<String, f64>>, Error> {
    let resolved = case.for_model(model)?.resolved;
    let eq = equations(model.name, &resolved.parameters)?;
    let n = model.coordinates.len();
    let mut u = rest_inputs(model).to_vec();
    if let Some(k) = model.input("thrust") {
        u[k] = crate::case::Thrust::paper_fit(3)?.at(0.1);
    }
    if let Some(k) = model.input("sliding") {
        u[k] = 1.0;
    }
    let mut out = vec![];
    for state in states {
        let mut q = vec![0.0; n];
        let mut v = vec![0.0; n];
        for (i, c) in model.coordinates.iter().enumerate() {
            if let Some(&(a, b)) = state.get(c.key) {
                q[i] = a;
                v[i] = b;
            }
        }
        let (m, f) = eq.dynamics(&q, &v, &u);
        let forces = eq.forces(&q, &v, &u);
        let [t, pot, d] = eq.energies(&q, &v, &u);
        let mut values = BTreeMap::new();
        values.insert("T".to_string(), t);
        values.insert("V".to_string(), pot);
        values.insert("D".to_string(), d);
        for (term, value) in model.terms.iter().zip(eq.terms(&q, &v, &u)) {
            values.insert(term_name(term), value);
        }
        for i in 0..n {
            values.insert(format!("f[{i}]"), f[i]);
            values.insert(format!("Q[{i}]"), forces[i]);
            for j in i..n {
                values.insert(format!("M[{i}][{j}]"), m[i][j]);
            }
        }
        out.push(values);
    }
    Ok(out)
}

/// A term's name in the listings: `Ep1 [paper (6)]: ground deformation ...`.
fn term_name(t: &crate::model::TermInfo) -> String {
    format!("{} [{}]: {}", t.label, t.source, t.description)
}

/// Three states to compare at: the first model's resting state with the rocket part-way up
/// (below and above the elevating cylinder) and sliding, with some velocities.
fn states(
    model: &'static ModelInfo,
    case: &Case,
) -> Result<Vec<BTreeMap<String, (f64, f64)>>, Error> {
    let resolved = case.for_model(model)?.resolved;
    let q = resting_state(model.name, &resolved.parameters)?;
    let rates = [("xi0", 0.01), ("xi1", -0.005), ("xi2", 40.0), ("xi3", 0.05)];
    let mut out = vec![];
    for (k, travel) in [3.0, 1.2, 5.5].into_iter().enumerate() {
        let scale = 1.0 + 0.7 * k as f64;
        let mut state = BTreeMap::new();
        for (i, c) in model.coordinates.iter().enumerate() {
            let rate = rates
                .iter()
                .find(|(key, _)| *key == c.key)
                .map_or(0.02, |r| r.1);
            let value = if c.key == "xi2" { travel } else { q[i] * scale };
            state.insert(c.key.to_string(), (value, rate * scale));
        }
        out.push(state);
    }
    Ok(out)
}

/// Whether two values agree to rounding.
fn same(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-10 * x.abs().max(y.abs()).max(1e-12)
}

/// A readable report of the terms that differ between two models, compared by value at
/// three states (a term whose expression is written differently but is the same function is
/// the same), with both expressions from the listings on request.
pub fn diff(
    a: &'static ModelInfo,
    b: &'static ModelInfo,
    case: &Case,
    expressions: bool,
) -> Result<String, Error> {
    let states = states(a, case)?;
    let (na, nb) = (numbers(a, case, &states)?, numbers(b, case, &states)?);
    let (ta, tb) = (terms(a.listing), terms(b.listing));
    let expression = |t: &[(String, String)], name: &str| {
        t.iter()
            .find(|(n, _)| n == name)
            .map(|(_, e)| e.clone())
            .unwrap_or_default()
    };
    let same_coordinates = a.coordinates.len() == b.coordinates.len()
        && a.coordinates
            .iter()
            .zip(b.coordinates)
            .all(|(x, y)| x.key == y.key);
    let comparable = |name: &str| {
        same_coordinates
            || !(name.starts_with("M[") || name.starts_with("f[") || name.starts_with("Q["))
    };
    // Terms in listing order: the energy terms, then T, V, D, then the matrix entries.
    let order = |info: &ModelInfo, n: &BTreeMap<String, f64>| -> Vec<String> {
        let mut names: Vec<String> = info.terms.iter().map(term_name).collect();
        names.extend(["T", "V", "D"].map(String::from));
        let mut rest: Vec<String> = n
            .keys()
            .filter(|k| k.starts_with("M[") || k.starts_with("Q[") || k.starts_with("f["))
            .cloned()
            .collect();
        rest.sort_by_key(|k| (k.chars().next(), k.len(), k.clone()));
        names.extend(rest);
        names
    };
    let mut o = String::new();
    let _ = writeln!(o, "Derived terms of the {} and {} models", a.name, b.name);
    let shown: Vec<String> = states[0]
        .iter()
        .map(|(k, (q, v))| format!("{k} = {q:.4e} ({v} /s)"))
        .collect();
    let _ = writeln!(
        o,
        "(compared by value at three states; shown at {}; thrust of the 3-engine fit at 0.1 s, sliding)\n",
        shown.join(", ")
    );
    let (mut same_terms, mut changed) = (vec![], 0);
    for name in order(a, &na[0]) {
        if !comparable(&name) {
            continue;
        }
        match (na[0].get(&name), nb[0].get(&name)) {
            (Some(&x), Some(&y)) => {
                let agree = na.iter().zip(&nb).all(|(p, q)| same(p[&name], q[&name]));
                if agree {
                    same_terms.push(name.clone());
                    continue;
                }
                changed += 1;
                let _ = writeln!(o, "differs  {name:<60} {x:>16.6e} → {y:>16.6e}");
                if expressions {
                    let _ = writeln!(
                        o,
                        "    {}: {}\n    {}: {}\n",
                        a.name,
                        expression(&ta, &name),
                        b.name,
                        expression(&tb, &name)
                    );
                }
            }
            (Some(_), None) => {
                changed += 1;
                let _ = writeln!(o, "only in {:<8} {name}", a.name);
                if expressions {
                    let _ = writeln!(o, "    {}\n", expression(&ta, &name));
                }
            }
            _ => {}
        }
    }
    for name in order(b, &nb[0]) {
        if comparable(&name) && !na[0].contains_key(&name) {
            changed += 1;
            let _ = writeln!(o, "only in {:<8} {name}", b.name);
            if expressions {
                let _ = writeln!(o, "    {}\n", expression(&tb, &name));
            }
        }
    }
    if !same_coordinates {
        let _ = writeln!(
            o,
            "(the models' coordinates differ: M, f and Q are not compared entry by entry)"
        );
    }
    // Coordinates one model has and the other lacks: the states compared hold them at zero,
    // so terms that agree there agree only on the states both models share.
    let only = |x: &ModelInfo, y: &ModelInfo| -> Vec<&str> {
        x.coordinates
            .iter()
            .filter(|c| y.coordinate(c.key).is_none())
            .map(|c| c.key)
            .collect()
    };
    let extra: Vec<String> = [(a, only(a, b)), (b, only(b, a))]
        .iter()
        .filter(|(_, keys)| !keys.is_empty())
        .map(|(m, keys)| format!("{} (only in {})", keys.join(", "), m.name))
        .collect();
    let verb = |n: usize| if n == 1 { "is" } else { "are" };
    let agree = if extra.is_empty() {
        format!("{} {} the same", same_terms.len(), verb(same_terms.len()))
    } else {
        format!(
            "{} agree where {} {} zero, the states both models have; they are not compared beyond them",
            same_terms.len(),
            extra.join(" and "),
            verb(2)
        )
    };
    let _ = writeln!(
        o,
        "\n{changed} term{} differ{}; {agree}: {}",
        if changed == 1 { "" } else { "s" },
        if changed == 1 { "s" } else { "" },
        same_terms.join(", ")
    );
    if !expressions {
        let _ = writeln!(
            o,
            "(`expressions` prints both forms of every term that differs)"
        );
    }
    Ok(o)
}
