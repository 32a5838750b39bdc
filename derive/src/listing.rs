//! Human-readable listings of everything derived, in plain text and in LaTeX, so that an
//! engineer can audit each term against its source.

use symbolica::atom::{Atom, AtomCore};
use symbolica::printer::PrintOptions;

use crate::emit::Emitted;
use crate::lagrange::Derived;
use crate::model::Model;

/// Plain-text printing of an expression.
pub fn text(e: &Atom) -> String {
    let opts = PrintOptions {
        hide_all_namespaces: true,
        color_namespace: false,
        ..PrintOptions::file()
    };
    format!("{}", e.printer(opts))
}

/// LaTeX printing of an expression.
pub fn latex(e: &Atom) -> String {
    let opts = PrintOptions {
        hide_all_namespaces: true,
        ..PrintOptions::latex()
    };
    format!("{}", e.printer(opts))
}

/// What a listing is printed with.
struct Style {
    heading: fn(&str) -> String,
    item: fn(&str, &str) -> String,
    expr: fn(&Atom) -> String,
}

fn listing(model: &Model, d: &Derived, emitted: &[Emitted], header: &str, s: &Style) -> String {
    let mut o = String::new();
    let mut push = |line: String| {
        o.push_str(&line);
        o.push('\n');
    };
    push(header.to_string());
    push((s.heading)("Coordinates"));
    for c in &model.coordinates {
        push((s.item)(
            &format!("{} (velocity d{})", c.key, c.key),
            &c.description,
        ));
    }
    push((s.heading)("Parameters"));
    for p in &model.parameters {
        push((s.item)(
            &format!("{} = {}", p.symbol.get_stripped_name(), p.key),
            &p.description,
        ));
    }
    if !model.shorthands.is_empty() {
        push((s.heading)("Shorthands"));
        for sh in &model.shorthands {
            push((s.item)(
                &format!(
                    "{} = {}",
                    sh.symbol.get_stripped_name(),
                    text(&sh.definition)
                ),
                &sh.description,
            ));
        }
    }
    push((s.heading)("Inputs"));
    for u in &model.inputs {
        push((s.item)(&u.key, &u.description));
    }
    if !model.plus_variables.is_empty() || !model.auxiliaries.is_empty() {
        push((s.heading)(
            "Positive parts and auxiliary functions of the coordinates",
        ));
        for p in &model.plus_variables {
            let (u, q) = (
                p.symbol.get_stripped_name(),
                p.coordinate.get_stripped_name(),
            );
            push((s.item)(
                u,
                &format!(
                    "max(0, {q} - {}); its step [{q} > {}] is {}",
                    text(&p.offset),
                    text(&p.offset),
                    p.step.get_stripped_name()
                ),
            ));
        }
        for a in &model.auxiliaries {
            push((s.item)(
                &format!(
                    "{} (of {})",
                    a.symbol.get_stripped_name(),
                    a.coordinate.get_stripped_name()
                ),
                &a.description,
            ));
            push((s.expr)(&a.definition));
            if let Some(d) = &a.derivative {
                push((s.item)(
                    &format!(
                        "d/d{} {}",
                        a.coordinate.get_stripped_name(),
                        a.symbol.get_stripped_name()
                    ),
                    "stated derivative",
                ));
                push((s.expr)(d));
            }
        }
    }
    push((s.heading)(
        "Kinetic energy terms, as stated and integrated",
    ));
    for t in &d.kinetic_terms {
        push((s.item)(
            &format!("{} [{}]", t.term.label, t.term.source),
            &t.term.description,
        ));
        push((s.expr)(&t.expanded));
    }
    push((s.heading)(
        "Potential energy terms, as stated and integrated",
    ));
    for t in &d.potential_terms {
        push((s.item)(
            &format!("{} [{}]", t.term.label, t.term.source),
            &t.term.description,
        ));
        push((s.expr)(&t.expanded));
    }
    if !d.dissipation_terms.is_empty() {
        push((s.heading)("Dissipation terms, as stated and integrated"));
        for t in &d.dissipation_terms {
            push((s.item)(
                &format!("{} [{}]", t.term.label, t.term.source),
                &t.term.description,
            ));
            push((s.expr)(&t.expanded));
        }
    }
    if !d.coincidences.is_empty() {
        push((s.heading)("Forms compared symbolically"));
        for c in &d.coincidences {
            let verdict = if c.coincides() {
                "the same expression (difference expands to 0)"
            } else {
                "different expressions; difference:"
            };
            push((s.item)(
                &c.label,
                &format!("{} versus {}: {verdict}", c.conditions.0, c.conditions.1),
            ));
            if !c.coincides() {
                push((s.expr)(&c.difference));
            }
        }
    }
    push((s.heading)("T, kinetic energy"));
    push((s.expr)(&d.kinetic));
    push((s.heading)("V, potential energy"));
    push((s.expr)(&d.potential));
    if !d.dissipation_terms.is_empty() {
        push((s.heading)("D, Rayleigh dissipation function"));
        push((s.expr)(&d.dissipation));
    }
    let keys: Vec<&str> = model.coordinates.iter().map(|c| c.key.as_str()).collect();
    push((s.heading)("Q_i, generalised non-conservative forces"));
    for (i, q) in d.forces.iter().enumerate() {
        push((s.item)(&format!("Q[{i}]"), &format!("along {}", keys[i])));
        push((s.expr)(q));
    }
    push((s.heading)("M_ij, mass matrix (symmetric; upper triangle)"));
    for (i, row) in d.mass.iter().enumerate() {
        for (j, m) in row.iter().enumerate().skip(i) {
            push((s.item)(
                &format!("M[{i}][{j}]"),
                &format!("d2T/dd{}dd{}", keys[i], keys[j]),
            ));
            push((s.expr)(m));
        }
    }
    if !d.intermediates.is_empty() {
        push((s.heading)(
            "Named intermediates: the model's, and the carried masses' Jacobians and convective accelerations (Kane's form)",
        ));
        for im in &d.intermediates {
            push((s.item)(im.symbol.get_stripped_name(), &im.description));
            push((s.expr)(&im.definition));
        }
    }
    push((s.heading)("f_i, right-hand side (M q'' = f)"));
    for (i, f) in d.rhs.iter().enumerate() {
        push((s.item)(
            &format!("f[{i}]"),
            &format!("equation of {}", keys[i]),
        ));
        push((s.expr)(f));
    }
    if !d.outputs.is_empty() {
        push((s.heading)("Outputs and their rates"));
        for (t, rate) in d.outputs.iter().zip(&d.output_rates) {
            push((s.item)(
                &format!("{} [{}]", t.term.label, t.term.source),
                &t.term.description,
            ));
            push((s.expr)(&t.expanded));
            push((s.item)(&format!("d/dt {}", t.term.label), "its rate"));
            push((s.expr)(rate));
        }
    }
    if !d.observed.is_empty() {
        push((s.heading)(
            "Observed quantities and their rates (a_j: the accelerations)",
        ));
        for (t, rate) in d.observed.iter().zip(&d.observed_rates) {
            push((s.item)(
                &format!("{} [{}]", t.term.label, t.term.source),
                &t.term.description,
            ));
            push((s.expr)(&t.expanded));
            push((s.item)(&format!("d/dt {}", t.term.label), "its rate"));
            push((s.expr)(rate));
        }
    }
    if !d.accelerated.is_empty() {
        push((s.heading)(
            "Quantities of the accelerations (a_j: the accelerations)",
        ));
        for t in &d.accelerated {
            push((s.item)(
                &format!("{} [{}]", t.term.label, t.term.source),
                &t.term.description,
            ));
            push((s.expr)(&t.expanded));
        }
    }
    let mut station = 0;
    for f in &model.fields {
        push((s.heading)(&format!(
            "Field {} [{}]: {}",
            f.key, f.source, f.description
        )));
        for k in 0..f.stations.len() {
            push((s.item)(&format!("{}[{k}]", f.key), "at"));
            push((s.expr)(&d.field_positions[station]));
            push((s.item)(&format!("{}[{k}]", f.key), "value"));
            push((s.expr)(&d.field_values[station]));
            station += 1;
        }
    }
    push((s.heading)("Cost of the emitted functions (operations)"));
    for e in emitted {
        push((s.item)(
            &e.name,
            &format!(
                "{} in the expression trees; {} after common-subexpression elimination, of which {} per call and {} once per launch",
                e.cost.tree_ops, e.cost.optimised_ops, e.cost.per_call_ops, e.cost.per_launch_ops
            ),
        ));
    }
    o
}

/// The plain-text listing.
pub fn text_listing(model: &Model, d: &Derived, emitted: &[Emitted], header: &str) -> String {
    let style = Style {
        heading: |h| format!("\n== {h} =="),
        item: |name, what| format!("\n{name}: {what}"),
        expr: |e| format!("  {}", text(e)),
    };
    listing(model, d, emitted, header, &style)
}

/// The LaTeX listing, a complete document.
pub fn latex_listing(model: &Model, d: &Derived, emitted: &[Emitted], header: &str) -> String {
    let style = Style {
        heading: |h| format!("\n\\section*{{{}}}", escape(h)),
        item: |name, what| format!("\n\\paragraph{{{}}} {}", escape(name), escape(what)),
        expr: |e| format!("\\begin{{dmath*}}\n{}\n\\end{{dmath*}}", latex(e)),
    };
    let body = listing(model, d, emitted, &escape(header), &style);
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath,breqn}}\n\\begin{{document}}\n\\title{{{}}}\n\\maketitle\n{body}\n\\end{{document}}\n",
        escape(&model.title)
    )
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\textbackslash{}")
        .replace('_', "\\_")
        .replace('&', "\\&")
        .replace('%', "\\%")
        .replace('#', "\\#")
        .replace('^', "\\^{}")
}

/// The optimised instruction lists of every function (the second snapshot layer).
pub fn instructions(emitted: &[Emitted]) -> String {
    emitted
        .iter()
        .map(|e| format!("== {} ==\n{}", e.name, e.instructions))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The derivatives for linearisation and sensitivities, in plain text: K, C and the
/// Jacobians of the residual r = f − M a.
pub fn derivatives_listing(model: &Model, d: &Derived, header: &str) -> String {
    let keys: Vec<&str> = model.coordinates.iter().map(|c| c.key.as_str()).collect();
    let mut o = format!("{header}\nDerivatives for linearisation and sensitivities; r = f - M a, a the accelerations a0..a{}.\n", keys.len().saturating_sub(1));
    let mut section = |title: &str, rows: Vec<(String, &Atom)>| {
        o.push_str(&format!("\n== {title} ==\n"));
        for (name, e) in rows {
            if *e != Atom::num(0) {
                o.push_str(&format!("\n{name}:\n  {}\n", text(e)));
            }
        }
    };
    let sym = |m: &[Vec<Atom>], l: &str| -> Vec<(String, Atom)> {
        let mut v = vec![];
        for (i, row) in m.iter().enumerate() {
            for (j, e) in row.iter().enumerate().skip(i) {
                v.push((format!("{l}[{i}][{j}]"), e.clone()));
            }
        }
        v
    };
    let k = sym(&d.stiffness, "K");
    section(
        "K = d2V/dq dq (upper triangle; zero entries omitted)",
        k.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let c = sym(&d.damping, "C");
    section(
        "C = d2D/ddq ddq (upper triangle; zero entries omitted)",
        c.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let rows = |m: &[Vec<Atom>], by: &dyn Fn(usize) -> String| -> Vec<(String, Atom)> {
        let mut v = vec![];
        for (i, row) in m.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                v.push((format!("dr[{i}]/d{}", by(j)), e.clone()));
            }
        }
        v
    };
    let q = rows(&d.residual_q, &|j| keys[j].to_string());
    section("dr/dq", q.iter().map(|(n, e)| (n.clone(), e)).collect());
    let v = rows(&d.residual_v, &|j| format!("d{}", keys[j]));
    section("dr/ddq", v.iter().map(|(n, e)| (n.clone(), e)).collect());
    let u = rows(&d.residual_u, &|j| model.inputs[j].key.clone());
    section("dr/du", u.iter().map(|(n, e)| (n.clone(), e)).collect());
    let p = rows(&d.residual_p, &|j| model.parameters[j].key.clone());
    section(
        "dr/dp (shorthands expanded)",
        p.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let observed: Vec<String> = d
        .outputs
        .iter()
        .map(|o| o.term.label.clone())
        .chain(d.outputs.iter().map(|o| format!("d/dt {}", o.term.label)))
        .collect();
    let by_output = |m: &[Vec<Atom>], by: &dyn Fn(usize) -> String| -> Vec<(String, Atom)> {
        let mut v = vec![];
        for (r, row) in m.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                v.push((format!("d({})/d{}", observed[r], by(j)), e.clone()));
            }
        }
        v
    };
    let oq = by_output(&d.output_q, &|j| keys[j].to_string());
    section(
        "d(output)/dq",
        oq.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let ov = by_output(&d.output_v, &|j| format!("d{}", keys[j]));
    section(
        "d(output)/ddq",
        ov.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let op = by_output(&d.output_p, &|j| model.parameters[j].key.clone());
    section(
        "d(output)/dp (shorthands expanded)",
        op.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let observed_keys: Vec<&str> = d.observed.iter().map(|o| o.term.label.as_str()).collect();
    let by_observed = |m: &[Vec<Atom>], by: &dyn Fn(usize) -> String| -> Vec<(String, Atom)> {
        let mut v = vec![];
        for (r, row) in m.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                v.push((format!("d({})/d{}", observed_keys[r], by(j)), e.clone()));
            }
        }
        v
    };
    let bq = by_observed(&d.observed_q, &|j| keys[j].to_string());
    section(
        "d(observed)/dq",
        bq.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let bv = by_observed(&d.observed_v, &|j| format!("d{}", keys[j]));
    section(
        "d(observed)/ddq",
        bv.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let bp = by_observed(&d.observed_p, &|j| model.parameters[j].key.clone());
    section(
        "d(observed)/dp (shorthands expanded)",
        bp.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    let mut defaults = vec![];
    for (i, e, row) in &d.defaults {
        defaults.push((
            format!("default of {}", model.parameters[*i].key),
            e.clone(),
        ));
        for (k, de) in row.iter().enumerate() {
            defaults.push((
                format!(
                    "d({})/d{}",
                    model.parameters[*i].key, model.parameters[k].key
                ),
                de.clone(),
            ));
        }
    }
    section(
        "Derived defaults and their derivatives",
        defaults.iter().map(|(n, e)| (n.clone(), e)).collect(),
    );
    o
}
