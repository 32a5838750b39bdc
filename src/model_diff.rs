//! Which derived terms differ between two models: T, V, each M_ij, f_i and Q_i, read from the
//! checked-in listings of `generated/` (no symbolica at run time), with their values at one
//! state so that the size of each change shows.

use std::fmt::Write as _;

use nalgebra::{Matrix4, Vector4};

use crate::equations::{Equations, ModelKind};
use crate::equilibrium::static_state;
use crate::error::Error;
use crate::parameters::Launcher;
use crate::thrust::Thrust;

/// The plain-text listing of a model's derived terms.
pub fn listing(model: ModelKind) -> &'static str {
    match model {
        ModelKind::Paper => include_str!("../generated/paper.txt"),
        ModelKind::Complete => include_str!("../generated/complete.txt"),
        ModelKind::OneDof => include_str!("../generated/one_dof.txt"),
    }
}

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
                _ => None,
            };
        } else if let Some(expr) = line.strip_prefix("  ") {
            if let Some(n) = name.take() {
                out.push((n, expr.to_string()));
            }
        } else if !line.is_empty()
            && (heading.starts_with("Kinetic") || heading.starts_with("Potential"))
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

fn index(name: &str, prefix: &str) -> Option<Vec<usize>> {
    let rest = name.strip_prefix(prefix)?;
    Some(
        rest.split(['[', ']'])
            .filter(|s| !s.is_empty())
            .filter_map(|s| s.parse().ok())
            .collect(),
    )
}

/// M, f, Q and (T, V) of a model at one state.
type Numbers = (Matrix4<f64>, Vector4<f64>, Vector4<f64>, (f64, f64));

/// A readable report of the terms that differ between two models.
pub fn diff(a: ModelKind, b: ModelKind, expressions: bool) -> Result<String, Error> {
    let (ta, tb) = (terms(listing(a)), terms(listing(b)));
    let launcher = Launcher::default();
    let (ea, eb) = (Equations::new(a, &launcher), Equations::new(b, &launcher));
    // One state: the first model's resting state, the rocket part-way up and sliding.
    let mut q = static_state(&ea)?;
    q[2] = 3.0;
    let dq = [0.01, -0.005, 40.0, 0.05];
    let u = [Thrust::paper_fit(3)?.at(0.1), 1.0];
    // Every number of a model at that state, evaluated once.
    let numbers = |e: &Equations| -> Numbers {
        let (m, f) = e.dynamics(&q, &dq, &u);
        (m, f, e.generalised_forces(&q, &dq, &u), e.energies(&q, &dq))
    };
    let (na, nb) = (numbers(&ea), numbers(&eb));
    let value = |(m, f, forces, (t, v)): &Numbers, name: &str| -> Option<f64> {
        match name {
            "T" => Some(*t),
            "V" => Some(*v),
            n if n.starts_with("M[") => index(n, "M").map(|i| m[(i[0], i[1])]),
            n if n.starts_with("f[") => index(n, "f").map(|i| f[i[0]]),
            n if n.starts_with("Q[") => index(n, "Q").map(|i| forces[i[0]]),
            _ => None,
        }
    };
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Derived terms of the {} and {} models",
        a.name(),
        b.name()
    );
    let _ = writeln!(
        o,
        "(values at ξ = [{:.4e}, {:.4e}, {}, {:.4e}], ξ̇ = {dq:?}, F_p = {:.0} N, sliding; reference launcher)\n",
        q[0], q[1], q[2], q[3], u[0]
    );
    let (mut same, mut changed) = (vec![], 0);
    for (name, expr) in &ta {
        match tb.iter().find(|(n, _)| n == name) {
            Some((_, other)) if other == expr => same.push(name.clone()),
            Some((_, other)) => {
                changed += 1;
                match (value(&na, name), value(&nb, name)) {
                    (Some(x), Some(y)) => {
                        let _ = writeln!(o, "differs  {name:<60} {:>16.6e} → {:>16.6e}", x, y);
                    }
                    _ => {
                        let _ = writeln!(o, "differs  {name}");
                    }
                }
                if expressions {
                    let _ = writeln!(o, "    {}: {expr}\n    {}: {other}\n", a.name(), b.name());
                }
            }
            None => {
                changed += 1;
                let _ = writeln!(o, "only in {:<8} {name}", a.name());
                if expressions {
                    let _ = writeln!(o, "    {expr}\n");
                }
            }
        }
    }
    for (name, expr) in &tb {
        if !ta.iter().any(|(n, _)| n == name) {
            changed += 1;
            let _ = writeln!(o, "only in {:<8} {name}", b.name());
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
        let _ = writeln!(
            o,
            "(--expressions prints both forms of every term that differs)"
        );
    }
    Ok(o)
}
