//! Which derived terms differ between two models: each energy term, T, V, M_ij, f_i and Q_i,
//! read from the listings every model carries (no symbolica at run time), with their values
//! at one state so that the size of each change shows.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::case::Case;
use crate::error::Error;
use crate::launch::rest::{rest_inputs, static_state};
use crate::model::{registry, Model, ModelInfo, Visitor};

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

/// The numbers of a model's terms at one state: the first model's resting state, the rocket
/// part-way up and sliding, by coordinate key.
struct Numbers<'a> {
    case: &'a Case,
    state: &'a BTreeMap<String, (f64, f64)>,
}

impl Visitor for Numbers<'_> {
    type Output = Result<BTreeMap<String, f64>, Error>;
    fn visit<const N: usize, M: Model<N>>(self) -> Self::Output {
        let info = M::INFO;
        let resolved = self.case.for_model(info)?.resolved;
        let pre = M::prepare::<f64>(&resolved.parameters);
        let mut q = [0.0; N];
        let mut v = [0.0; N];
        for (i, c) in info.coordinates.iter().enumerate() {
            if let Some(&(a, b)) = self.state.get(c.key) {
                q[i] = a;
                v[i] = b;
            }
        }
        let mut u = rest_inputs(info);
        if let Some(k) = info.input("thrust") {
            u[k] = crate::case::Thrust::paper_fit(3)?.at(0.1);
        }
        if let Some(k) = info.input("sliding") {
            u[k] = 1.0;
        }
        let (m, f) = M::dynamics(&pre, &q, &v, &u);
        let forces = M::forces(&pre, &q, &v, &u);
        let [t, pot, d] = M::energies(&pre, &q, &v, &u);
        let mut out = BTreeMap::new();
        out.insert("T".to_string(), t);
        out.insert("V".to_string(), pot);
        out.insert("D".to_string(), d);
        for i in 0..N {
            out.insert(format!("f[{i}]"), f[i]);
            out.insert(format!("Q[{i}]"), forces[i]);
            for j in 0..N {
                out.insert(format!("M[{i}][{j}]"), m[i][j]);
            }
        }
        Ok(out)
    }
}

/// The state the terms are evaluated at: `a`'s resting state, ξ2 = 3 m, some velocities.
struct State<'a> {
    case: &'a Case,
}

impl Visitor for State<'_> {
    type Output = Result<BTreeMap<String, (f64, f64)>, Error>;
    fn visit<const N: usize, M: Model<N>>(self) -> Self::Output {
        let info = M::INFO;
        let resolved = self.case.for_model(info)?.resolved;
        let pre = M::prepare::<f64>(&resolved.parameters);
        let travel = info.coordinate("xi2");
        let q = static_state::<N, M>(&pre, travel).map_err(|reason| Error::Implausible {
            reason,
            keys: vec![],
        })?;
        let rates = [("xi0", 0.01), ("xi1", -0.005), ("xi2", 40.0), ("xi3", 0.05)];
        let mut out = BTreeMap::new();
        for (i, c) in info.coordinates.iter().enumerate() {
            let rate = rates
                .iter()
                .find(|(k, _)| *k == c.key)
                .map_or(0.0, |r| r.1);
            let value = if Some(i) == travel { 3.0 } else { q[i] };
            out.insert(c.key.to_string(), (value, rate));
        }
        Ok(out)
    }
}

/// A readable report of the terms that differ between two models.
pub fn diff(
    a: &'static ModelInfo,
    b: &'static ModelInfo,
    case: &Case,
    expressions: bool,
) -> Result<String, Error> {
    let (ta, tb) = (terms(a.listing), terms(b.listing));
    let state = registry::visit(a.name, State { case })??;
    let na = registry::visit(a.name, Numbers { case, state: &state })??;
    let nb = registry::visit(b.name, Numbers { case, state: &state })??;
    let same_coordinates = a.coordinates.len() == b.coordinates.len()
        && a.coordinates
            .iter()
            .zip(b.coordinates)
            .all(|(x, y)| x.key == y.key);
    let value = |n: &BTreeMap<String, f64>, name: &str| -> Option<f64> {
        if name.starts_with("T") || name.starts_with("V") || name.starts_with("D") {
            return n.get(&name[..1]).copied();
        }
        if !same_coordinates {
            return None;
        }
        n.get(name).copied()
    };
    let mut o = String::new();
    let _ = writeln!(o, "Derived terms of the {} and {} models", a.name, b.name);
    let described: Vec<String> = state
        .iter()
        .map(|(k, (q, v))| format!("{k} = {q:.4e} ({v} /s)"))
        .collect();
    let _ = writeln!(
        o,
        "(values at {}; thrust of the 3-engine fit at 0.1 s, sliding)\n",
        described.join(", ")
    );
    let (mut same, mut changed) = (vec![], 0);
    for (name, expr) in &ta {
        match tb.iter().find(|(n, _)| n == name) {
            Some((_, other)) if other == expr => same.push(name.clone()),
            Some((_, other)) => {
                changed += 1;
                match (value(&na, name), value(&nb, name)) {
                    (Some(x), Some(y)) => {
                        let _ = writeln!(o, "differs  {name:<60} {x:>16.6e} → {y:>16.6e}");
                    }
                    _ => {
                        let _ = writeln!(o, "differs  {name}");
                    }
                }
                if expressions {
                    let _ = writeln!(o, "    {}: {expr}\n    {}: {other}\n", a.name, b.name);
                }
            }
            None => {
                changed += 1;
                let _ = writeln!(o, "only in {:<8} {name}", a.name);
                if expressions {
                    let _ = writeln!(o, "    {expr}\n");
                }
            }
        }
    }
    for (name, expr) in &tb {
        if !ta.iter().any(|(n, _)| n == name) {
            changed += 1;
            let _ = writeln!(o, "only in {:<8} {name}", b.name);
            if expressions {
                let _ = writeln!(o, "    {expr}\n");
            }
        }
    }
    let _ = writeln!(
        o,
        "\n{changed} terms differ; {} are the same: {}",
        same.len(),
        same.join(", ")
    );
    if !expressions {
        let _ = writeln!(o, "(--expressions prints both forms of every term that differs)");
    }
    Ok(o)
}
