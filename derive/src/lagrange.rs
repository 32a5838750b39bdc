//! Lagrange's equations of the second kind, symbolically (paper (1)):
//!
//!   d/dt ∂T/∂q̇_i − ∂T/∂q_i + ∂V/∂q_i = Q_i,
//!
//! written as M(q) q̈ = f(q, q̇, t) with M_ij = ∂²T/∂q̇_i∂q̇_j and
//! f_i = Q_i + ∂T/∂q_i − ∂V/∂q_i − Σ_k ∂²T/∂q̇_i∂q_k · q̇_k.
//! Coordinates and velocities are independent symbols; d/dt is the chain rule.

use symbolica::atom::{Atom, AtomCore};
use symbolica::parse;

use crate::model::{Model, Term};

/// A term of the model after expansion, beside its statement.
pub struct DerivedTerm {
    /// The stated term.
    pub term: Term,
    /// Its expanded, simplified form.
    pub expanded: Atom,
}

/// The outcome of a claim that two forms coincide.
pub struct CoincidenceResult {
    /// What was compared.
    pub label: String,
    /// The two conditions.
    pub conditions: (String, String),
    /// The simplified difference first − second; zero when they coincide.
    pub difference: Atom,
}

impl CoincidenceResult {
    /// Whether the two forms are the same expression.
    pub fn coincides(&self) -> bool {
        self.difference == Atom::num(0)
    }
}

/// Everything derived from a model.
pub struct Derived {
    /// The kinetic energy terms, expanded.
    pub kinetic_terms: Vec<DerivedTerm>,
    /// The potential energy terms, expanded.
    pub potential_terms: Vec<DerivedTerm>,
    /// T.
    pub kinetic: Atom,
    /// V.
    pub potential: Atom,
    /// Q_i, the generalised non-conservative forces.
    pub forces: Vec<Atom>,
    /// M_ij.
    pub mass: Vec<Vec<Atom>>,
    /// f_i.
    pub rhs: Vec<Atom>,
    /// K_ij = ∂²V/∂q_i∂q_j, for Newton's method on the static equilibrium.
    pub stiffness: Vec<Vec<Atom>>,
    /// The model's named outputs, simplified.
    pub outputs: Vec<DerivedTerm>,
    /// Claims of coincidence, decided.
    pub coincidences: Vec<CoincidenceResult>,
}

/// Expand and apply cos²x = 1 − sin²x, so that identities such as |e|² = 1 cancel.
pub fn simplify(e: &Atom) -> Atom {
    let expanded = e.expand();
    expanded
        .replace(parse!("cos(x_)^2"))
        .with(parse!("1 - sin(x_)^2"))
        .expand()
}

/// Apply Lagrange's equations to a model.
pub fn derive(model: &Model) -> Derived {
    let expand_terms = |terms: &[Term]| -> Vec<DerivedTerm> {
        terms
            .iter()
            .map(|t| DerivedTerm {
                term: t.clone(),
                expanded: simplify(&t.expr),
            })
            .collect()
    };
    let kinetic_terms = expand_terms(&model.kinetic);
    let potential_terms = expand_terms(&model.potential);
    let sum = |terms: &[DerivedTerm]| {
        simplify(&terms.iter().fold(Atom::num(0), |acc, t| acc + &t.expanded))
    };
    let kinetic = sum(&kinetic_terms);
    let potential = sum(&potential_terms);

    let coords = &model.coordinates;
    let forces: Vec<Atom> = coords
        .iter()
        .map(|c| {
            let q = model.forces.iter().fold(Atom::num(0), |acc, f| {
                let work = f.force.dot(&f.point.derivative(c.q));
                let work = match &f.material {
                    Some((s, at)) => work.replace(Atom::var(*s)).with(at.clone()),
                    None => work,
                };
                acc + work
            });
            simplify(&q)
        })
        .collect();

    let momenta: Vec<Atom> = coords.iter().map(|c| kinetic.derivative(c.v)).collect();
    let mass: Vec<Vec<Atom>> = momenta
        .iter()
        .map(|p| {
            coords
                .iter()
                .map(|c| simplify(&p.derivative(c.v)))
                .collect()
        })
        .collect();
    let rhs: Vec<Atom> = coords
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let convective = coords.iter().fold(Atom::num(0), |acc, k| {
                acc + momenta[i].derivative(k.q) * Atom::var(k.v)
            });
            simplify(
                &(&forces[i] + kinetic.derivative(c.q) - potential.derivative(c.q) - convective),
            )
        })
        .collect();
    let stiffness: Vec<Vec<Atom>> = coords
        .iter()
        .map(|a| {
            let grad = potential.derivative(a.q);
            coords
                .iter()
                .map(|b| simplify(&grad.derivative(b.q)))
                .collect()
        })
        .collect();

    let outputs = expand_terms(&model.outputs);
    let coincidences = model
        .coincidences
        .iter()
        .map(|c| CoincidenceResult {
            label: c.label.clone(),
            conditions: (c.first.0.clone(), c.second.0.clone()),
            // Rational functions of the lengths need a common denominator to cancel.
            difference: simplify(&(&c.first.1 - &c.second.1)).together(),
        })
        .collect();

    Derived {
        kinetic_terms,
        potential_terms,
        kinetic,
        potential,
        forces,
        mass,
        rhs,
        stiffness,
        outputs,
        coincidences,
    }
}
