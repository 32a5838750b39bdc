//! Lagrange's equations of the second kind with a Rayleigh dissipation function,
//! symbolically (paper (1)):
//!
//!   d/dt ∂T/∂q̇_i − ∂T/∂q_i + ∂V/∂q_i + ∂D/∂q̇_i = Q_i,
//!
//! written as M(q) q̈ = f(q, q̇, u) with M_ij = ∂²T/∂q̇_i∂q̇_j and
//! f_i = Q_i − ∂D/∂q̇_i + ∂T/∂q_i − ∂V/∂q_i − Σ_k ∂²T/∂q̇_i∂q_k · q̇_k.
//! Coordinates and velocities are independent symbols; d/dt is the chain rule. Kinetic
//! terms stated as masses carried by points (`Model::kinetic_of_points`) enter in Kane's form
//! instead, through named Jacobians and convective accelerations (`kane_shares`).
//!
//! Beside M and f it derives what linearisation and sensitivities need: the stiffness
//! K = ∂²V/∂q², the damping C = ∂²D/∂q̇², and the Jacobians of the residual
//! r = f − M a (a the accelerations, independent symbols) with respect to q, q̇, the inputs
//! and every parameter.

use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::parse;

use symbolica::symbol;

use crate::model::{DefaultValue, Intermediate, Model, Term};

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
    /// The dissipation terms, expanded.
    pub dissipation_terms: Vec<DerivedTerm>,
    /// T.
    pub kinetic: Atom,
    /// V.
    pub potential: Atom,
    /// D, the Rayleigh dissipation function.
    pub dissipation: Atom,
    /// Q_i, the generalised forces of the point forces.
    pub forces: Vec<Atom>,
    /// M_ij.
    pub mass: Vec<Vec<Atom>>,
    /// f_i.
    pub rhs: Vec<Atom>,
    /// The quantities read by name, in evaluation order: the model's named ones (read by the
    /// quantities of the accelerations), then the carried masses' Jacobians and convective
    /// accelerations (read by M and f).
    pub intermediates: Vec<Intermediate>,
    /// K_ij = ∂²V/∂q_i∂q_j.
    pub stiffness: Vec<Vec<Atom>>,
    /// C_ij = ∂²D/∂q̇_i∂q̇_j.
    pub damping: Vec<Vec<Atom>>,
    /// The model's named outputs, simplified.
    pub outputs: Vec<DerivedTerm>,
    /// Their time derivatives.
    pub output_rates: Vec<Atom>,
    /// The observed quantities, simplified.
    pub observed: Vec<DerivedTerm>,
    /// Their time derivatives, which read the accelerations a_j.
    pub observed_rates: Vec<Atom>,
    /// The quantities that read the accelerations, simplified.
    pub accelerated: Vec<DerivedTerm>,
    /// ∂o/∂q of the observed quantities (rows).
    pub observed_q: Vec<Vec<Atom>>,
    /// ∂o/∂q̇ of the observed quantities.
    pub observed_v: Vec<Vec<Atom>>,
    /// ∂o/∂p_k of the observed quantities (shorthands expanded), where sensitivities are derived.
    pub observed_p: Vec<Vec<Atom>>,
    /// Every field's station values, field by field, simplified.
    pub field_values: Vec<Atom>,
    /// Their positions, expressions of the parameters.
    pub field_positions: Vec<Atom>,
    /// The acceleration symbols a_j of the residual r = f − M a.
    pub accelerations: Vec<Symbol>,
    /// ∂r_i/∂q_j, row-major.
    pub residual_q: Vec<Vec<Atom>>,
    /// ∂r_i/∂q̇_j.
    pub residual_v: Vec<Vec<Atom>>,
    /// ∂r_i/∂u_k for every input.
    pub residual_u: Vec<Vec<Atom>>,
    /// The residual r = f − M a.
    pub residual: Vec<Atom>,
    /// ∂r_i/∂p_k for every parameter (shorthands expanded), through the coefficients of the
    /// state monomials (`emit::parameter_derivatives`).
    pub residual_p: Vec<Vec<Atom>>,
    /// ∂o/∂q of the outputs then of their rates (rows).
    pub output_q: Vec<Vec<Atom>>,
    /// ∂o/∂q̇ of the outputs then of their rates.
    pub output_v: Vec<Vec<Atom>>,
    /// ∂o/∂p_k of the outputs then of their rates (shorthands expanded).
    pub output_p: Vec<Vec<Atom>>,
    /// The derived defaults: (parameter index, expression, ∂/∂p_k for every parameter).
    pub defaults: Vec<(usize, Atom, Vec<Atom>)>,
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

fn grid(rows: usize, cols: usize, mut f: impl FnMut(usize, usize) -> Atom) -> Vec<Vec<Atom>> {
    (0..rows)
        .map(|i| (0..cols).map(|j| f(i, j)).collect())
        .collect()
}

/// Apply Lagrange's equations to a model.
pub fn derive(model: &Model) -> Result<Derived, String> {
    let clock = std::time::Instant::now();
    let verbose = std::env::var_os("LAUNCHER_DERIVE_VERBOSE").is_some();
    let lap = |what: &str| {
        if verbose {
            eprintln!("  {:>8.2} s  {what}", clock.elapsed().as_secs_f64());
        }
    };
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
    let dissipation_terms = expand_terms(&model.dissipation);
    let sum = |terms: &[DerivedTerm]| {
        simplify(&terms.iter().fold(Atom::num(0), |acc, t| acc + &t.expanded))
    };
    let kinetic = sum(&kinetic_terms);
    let potential = sum(&potential_terms);
    let dissipation = sum(&dissipation_terms);
    lap("energies");

    let coords = &model.coordinates;
    let n = coords.len();
    let partial = |e: &Atom, i: usize| model.partial(e, coords[i].q);
    // Grids of partial derivatives, the first refusal reported.
    let try_grid = |rows: usize, cols: usize, f: &dyn Fn(usize, usize) -> Result<Atom, String>| {
        (0..rows)
            .map(|i| (0..cols).map(|j| f(i, j)).collect::<Result<Vec<_>, _>>())
            .collect::<Result<Vec<_>, String>>()
    };
    let forces: Vec<Atom> = (0..n)
        .map(|i| {
            let q = model.forces.iter().fold(Atom::num(0), |acc, f| {
                // The virtual work F · ∂r/∂q_i, component by component (plane or space).
                let work = f
                    .force
                    .iter()
                    .zip(&f.point)
                    .fold(Atom::num(0), |w, (fc, rc)| {
                        w + fc * partial(rc, i).expect("positions hold no bare step")
                    });
                let work = f
                    .material
                    .iter()
                    .fold(work, |w, (s, at)| w.replace(Atom::var(*s)).with(at.clone()));
                acc + work
            });
            simplify(&q)
        })
        .collect();

    let momenta: Vec<Atom> = coords.iter().map(|c| kinetic.derivative(c.v)).collect();
    if model.sensitivities && !model.carried.is_empty() {
        return Err(
            "sensitivities are not derived through the intermediates of carried masses".into(),
        );
    }
    // The terms not stated as carried masses go through ∂T/∂q and d/dt ∂T/∂q̇; the carried
    // ones come in Kane's form.
    let (free_kinetic, free_momenta) = if model.carried.is_empty() {
        (kinetic.clone(), momenta)
    } else {
        let carried: Vec<usize> = model.carried.iter().map(|c| c.term).collect();
        let free = kinetic_terms
            .iter()
            .enumerate()
            .filter(|(k, _)| !carried.contains(k))
            .fold(Atom::num(0), |acc, (_, t)| acc + &t.expanded);
        let free = simplify(&free);
        let momenta = coords.iter().map(|c| free.derivative(c.v)).collect();
        (free, momenta)
    };
    named_only_where_read(model)?;
    let (kane_intermediates, kane) = kane_shares(model)?;
    let intermediates: Vec<Intermediate> = model
        .named
        .iter()
        .cloned()
        .chain(kane_intermediates)
        .collect();
    let mass = grid(n, n, |i, j| {
        simplify(&(free_momenta[i].derivative(coords[j].v) + &kane.mass[i][j]))
    });
    let rhs: Vec<Atom> = (0..n)
        .map(|i| {
            let mut convective = Atom::num(0);
            for k in 0..n {
                convective += partial(&free_momenta[i], k)? * Atom::var(coords[k].v);
            }
            Ok(simplify(
                &(&forces[i] - dissipation.derivative(coords[i].v) + partial(&free_kinetic, i)?
                    - partial(&potential, i)?
                    - convective
                    - &kane.rhs[i]),
            ))
        })
        .collect::<Result<_, String>>()?;
    lap("M and f");
    let gradient: Vec<Atom> = (0..n)
        .map(|i| partial(&potential, i))
        .collect::<Result<_, _>>()?;
    let stiffness = try_grid(n, n, &|i, j| Ok(simplify(&partial(&gradient[i], j)?)))?;
    let damping = grid(n, n, |i, j| {
        simplify(&dissipation.derivative(coords[i].v).derivative(coords[j].v))
    });

    lap("K and C");
    let outputs = expanded_quantities(&model.outputs);
    lap("outputs expanded");
    let observed_terms = expanded_quantities(&model.observed);
    let stations = model.fields.iter().flat_map(|f| &f.stations);
    let field_values = stations.clone().map(|(_, v)| simplify(v)).collect();
    let field_positions = stations.map(|(x, _)| simplify(x)).collect();
    lap("observed and fields");
    let output_rates: Vec<Atom> = outputs
        .iter()
        .map(|o| {
            let r = simplify(&model.rate(&o.expanded));
            lap(&o.term.label);
            r
        })
        .collect();

    // The residual r = f − M a and its Jacobians.
    let accelerations: Vec<Symbol> = (0..n).map(crate::model::acceleration_symbol).collect();
    let residual: Vec<Atom> = (0..n)
        .map(|i| {
            (0..n).fold(rhs[i].clone(), |acc, j| {
                acc - &mass[i][j] * Atom::var(accelerations[j])
            })
        })
        .collect();
    // The observed quantities may read q̇: their rates ∂o/∂q q̇ + ∂o/∂q̇ q̈ read the accelerations.
    let observed_rates = observed_terms
        .iter()
        .map(|o| model.time_derivative(&o.expanded).map(|r| simplify(&r)))
        .collect::<Result<Vec<_>, _>>()?;
    let accelerated = expanded_quantities(&model.accelerated);
    lap("observed rates, quantities of the accelerations");
    // The Jacobians, where the model asks for sensitivities.
    let rows = if model.sensitivities { n } else { 0 };
    let residual_q = try_grid(rows, n, &|i, j| Ok(simplify(&partial(&residual[i], j)?)))?;
    let residual_v = grid(rows, n, |i, j| {
        simplify(&residual[i].derivative(coords[j].v))
    });
    lap("dr/dq, dr/dv");
    let residual_u = grid(rows, model.inputs.len(), |i, k| {
        simplify(&residual[i].derivative(model.inputs[k].symbol))
    });
    if model.sensitivities && model.motions.len() != model.parameters.len() {
        return Err(
            "the parameter motions are not declared (Model::declare_parameter_motions)".into(),
        );
    }
    let motions = &model.motions;
    let residual_p = residual
        .iter()
        .take(rows)
        .map(|r| crate::emit::parameter_derivatives(model, motions, r))
        .collect::<Result<Vec<_>, _>>()?;
    lap("dr/dp");
    // The outputs' Jacobians, for outcomes read at events and extremes.
    // The outputs' Jacobians in the state, for every model (the state-space form of a
    // linearisation reads them); in the parameters, for outcomes read at events and extremes.
    let observed: Vec<&Atom> = outputs
        .iter()
        .map(|o| &o.expanded)
        .chain(output_rates.iter())
        .collect();
    let output_q = observed
        .iter()
        .map(|o| {
            (0..n)
                .map(|j| Ok(simplify(&partial(o, j)?)))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    let output_v = observed
        .iter()
        .map(|o| {
            (0..n)
                .map(|j| simplify(&o.derivative(coords[j].v)))
                .collect()
        })
        .collect();
    let output_p = observed
        .iter()
        .filter(|_| model.sensitivities)
        .map(|o| crate::emit::parameter_derivatives(model, motions, o))
        .collect::<Result<Vec<_>, _>>()?;
    lap("do/dq, do/ddq, do/dp");
    // The observed quantities' Jacobians, for the sensitivities of their extremes.
    let observed_q = observed_terms
        .iter()
        .map(|o| {
            (0..n)
                .map(|j| Ok(simplify(&partial(&o.expanded, j)?)))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    let observed_v = observed_terms
        .iter()
        .map(|o| {
            (0..n)
                .map(|j| simplify(&o.expanded.derivative(coords[j].v)))
                .collect()
        })
        .collect();
    let observed_p = observed_terms
        .iter()
        .filter(|_| model.sensitivities)
        .map(|o| crate::emit::parameter_derivatives(model, motions, &o.expanded))
        .collect::<Result<Vec<_>, _>>()?;
    lap("observed: d/dq, d/ddq, d/dp");
    let defaults = model
        .parameters
        .iter()
        .enumerate()
        .filter_map(|(i, p)| match &p.default {
            DefaultValue::Derived(e) => Some((i, e.clone())),
            DefaultValue::Value(_) => None,
        })
        .map(|(i, e)| {
            let e = simplify(&model.expand_shorthands(&e));
            let d = model
                .parameters
                .iter()
                .map(|p| simplify(&e.derivative(p.symbol)))
                .collect();
            (i, e, d)
        })
        .collect();

    let mut coincidences: Vec<CoincidenceResult> = model
        .coincidences
        .iter()
        .map(|c| CoincidenceResult {
            label: c.label.clone(),
            conditions: (c.first.0.clone(), c.second.0.clone()),
            // Rational functions of the lengths need a common denominator to cancel.
            difference: simplify(&(&c.first.1 - &c.second.1)).together(),
        })
        .collect();
    // Each auxiliary function's stated derivative against the derivative of its definition.
    let definitions = |e: &Atom| {
        model.auxiliaries.iter().fold(e.clone(), |acc, a| {
            acc.replace(Atom::var(a.symbol)).with(a.definition.clone())
        })
    };
    for a in &model.auxiliaries {
        let Some(derivative) = &a.derivative else {
            continue;
        };
        let computed = model.partial(&a.definition, a.coordinate)?;
        let stated = definitions(derivative);
        let difference = model
            .simplify_steps(&simplify(&(computed - stated)))
            .together();
        coincidences.push(CoincidenceResult {
            label: format!(
                "d/d{} {}",
                a.coordinate.get_stripped_name(),
                a.symbol.get_stripped_name()
            ),
            conditions: (
                "stated derivative".into(),
                "derivative of the definition".into(),
            ),
            difference,
        });
    }

    Ok(Derived {
        kinetic_terms,
        potential_terms,
        dissipation_terms,
        kinetic,
        potential,
        dissipation,
        forces,
        mass,
        rhs,
        intermediates,
        stiffness,
        damping,
        outputs,
        output_rates,
        observed: observed_terms,
        observed_rates,
        accelerated,
        observed_q,
        observed_v,
        observed_p,
        field_values,
        field_positions,
        accelerations,
        residual,
        residual_q,
        residual_v,
        residual_u,
        residual_p,
        output_q,
        output_v,
        output_p,
        defaults,
        coincidences,
    })
}

/// Refuse a named quantity (`Model::name`) anywhere but in the quantities of the
/// accelerations and the fields' values: the engine differentiates everything else, and a
/// named symbol has no derivative.
fn named_only_where_read(model: &Model) -> Result<(), String> {
    let stated = model
        .kinetic
        .iter()
        .chain(&model.potential)
        .chain(&model.dissipation)
        .map(|t| (t.label.as_str(), &t.expr))
        .chain(
            model
                .outputs
                .iter()
                .chain(&model.observed)
                .map(|o| (o.term.label.as_str(), &o.term.expr)),
        )
        .chain(model.forces.iter().flat_map(|f| {
            f.force
                .iter()
                .chain(&f.point)
                .map(move |e| (f.label.as_str(), e))
        }))
        .chain(
            model
                .fields
                .iter()
                .flat_map(|f| f.stations.iter().map(move |(x, _)| (f.key.as_str(), x))),
        );
    for (label, e) in stated {
        if let Some(n) = model.named.iter().find(|n| e.contains_symbol(n.symbol)) {
            return Err(format!(
                "{label} holds the named quantity {}, which only the quantities of the accelerations may read",
                n.symbol.get_stripped_name()
            ));
        }
    }
    Ok(())
}

/// The carried masses' share of M and f.
struct KaneShares {
    /// Σ_ij W_ij J_ik·J_jl, added to M_kl.
    mass: Vec<Vec<Atom>>,
    /// Σ_i J_ik·H_i, subtracted from f_k.
    rhs: Vec<Atom>,
}

/// The carried masses' share of the equations in Kane's form: for each set of points with
/// T = ½ Σ_ij W_ij ṙ_i·ṙ_j, d/dt ∂T/∂q̇_k − ∂T/∂q_k = Σ_ij W_ij J_ik·(J_j q̈ + h_j) with
/// J_ik = ∂r_i/∂q_k and h_j = Σ_l ∂ṙ_j/∂q_l q̇_l (the terms in ∂²r/∂q_k∂q_l cancel, the
/// mixed partial derivatives being equal). Each h_j and J_ik of more than one term and, for
/// more than one point, each such H_i = Σ_j W_ij h_j is an intermediate symbol.
fn kane_shares(model: &Model) -> Result<(Vec<Intermediate>, KaneShares), String> {
    let n = model.coordinates.len();
    let mut intermediates = vec![];
    let mut shares = KaneShares {
        mass: vec![vec![Atom::num(0); n]; n],
        rhs: vec![Atom::num(0); n],
    };
    let name = |what: &str, set: &str, point: usize, c: usize, dims: usize| {
        let axis = if dims == 3 {
            ["x", "y", "z"][c]
        } else {
            ["x", "z"][c]
        };
        let set: String = set.chars().filter(|c| c.is_ascii_alphanumeric()).collect();
        format!("{what}_{set}_{point}_{axis}")
    };
    let mut named = |key: String, definition: Atom, description: String| {
        let long = matches!(definition.as_view(), symbolica::atom::AtomView::Add(_));
        if !long {
            return definition;
        }
        let symbol = symbol!(&key);
        intermediates.push(Intermediate {
            symbol,
            definition,
            description,
        });
        Atom::var(symbol)
    };
    for set in &model.carried {
        let label = &model.kinetic[set.term].label;
        let mut jacobians = vec![];
        let mut exact_jacobians: Vec<Vec<Vec<Atom>>> = vec![];
        let mut accelerations = vec![];
        for (p, point) in set.points.iter().enumerate() {
            let dims = point.len();
            let mut rows = vec![];
            let mut exact_rows = vec![];
            let mut h = vec![];
            for (c, r) in point.iter().enumerate() {
                let exact = (0..n)
                    .map(|k| {
                        model
                            .partial(r, model.coordinates[k].q)
                            .map(|e| simplify(&e))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                let velocity = exact
                    .iter()
                    .zip(&model.coordinates)
                    .fold(Atom::num(0), |acc, (j, co)| acc + j * Atom::var(co.v));
                let convective = simplify(&model.rate(&velocity));
                h.push(named(
                    name("convective", label, p, c, dims),
                    convective,
                    format!(
                        "convective acceleration of point {p} of {label}, component {}",
                        c + 1
                    ),
                ));
                let row = exact
                    .iter()
                    .cloned()
                    .zip(&model.coordinates)
                    .map(|(j, co)| {
                        named(
                            format!("{}_{}", name("jacobian", label, p, c, dims), co.key),
                            j,
                            format!("d/d{} of point {p} of {label}, component {}", co.key, c + 1),
                        )
                    })
                    .collect::<Vec<_>>();
                rows.push(row);
                exact_rows.push(exact);
            }
            jacobians.push(rows);
            exact_jacobians.push(exact_rows);
            accelerations.push(h);
        }
        let single = set.points.len() == 1;
        for (i, rows) in jacobians.iter().enumerate() {
            for (c, row) in rows.iter().enumerate() {
                // H_i = Σ_j W_ij h_j, named when it sums more than one point's.
                let weighted = accelerations
                    .iter()
                    .enumerate()
                    .fold(Atom::num(0), |acc, (j, h)| acc + &set.weights[i][j] * &h[c]);
                let weighted = if single {
                    weighted
                } else {
                    named(
                        name("inertia", label, i, c, rows.len()),
                        weighted,
                        format!(
                            "weighted convective acceleration at point {i} of {label}, component {}",
                            c + 1
                        ),
                    )
                };
                for (k, jk) in row.iter().enumerate() {
                    shares.rhs[k] += jk * &weighted;
                }
            }
        }
        // W_ij J_ik·J_jl, each product written out where that is no longer than the named
        // entries' (unit vectors' products cancel: n·n = 1, n·w = 0).
        let columns = |point: &[Vec<Atom>], k: usize| point.iter().any(|r| r[k] != Atom::num(0));
        for (i, (exact_i, named_i)) in exact_jacobians.iter().zip(&jacobians).enumerate() {
            for (j, (exact_j, named_j)) in exact_jacobians.iter().zip(&jacobians).enumerate() {
                let w = &set.weights[i][j];
                if *w == Atom::num(0) {
                    continue;
                }
                for k in (0..n).filter(|&k| columns(exact_i, k)) {
                    for l in (0..n).filter(|&l| columns(exact_j, l)) {
                        let dot = |rows_i: &[Vec<Atom>], rows_j: &[Vec<Atom>]| {
                            rows_i
                                .iter()
                                .zip(rows_j)
                                .fold(Atom::num(0), |acc, (a, b)| acc + &a[k] * &b[l])
                        };
                        let written = simplify(&dot(exact_i, exact_j));
                        let by_name = dot(named_i, named_j).expand();
                        let product = if term_count(&written) <= term_count(&by_name) {
                            written
                        } else {
                            by_name
                        };
                        shares.mass[k][l] += w * product;
                    }
                }
            }
        }
    }
    Ok((intermediates, shares))
}

/// The number of terms of an expanded expression.
fn term_count(e: &Atom) -> usize {
    match e.as_view() {
        symbolica::atom::AtomView::Add(a) => a.iter().count(),
        _ if *e == Atom::num(0) => 0,
        _ => 1,
    }
}

/// A model's named quantities (outputs, observed ones, quantities of the accelerations), each
/// with its expression expanded.
fn expanded_quantities(quantities: &[crate::model::Output]) -> Vec<DerivedTerm> {
    quantities
        .iter()
        .map(|o| DerivedTerm {
            term: o.term.clone(),
            expanded: simplify(&o.term.expr),
        })
        .collect()
}
