//! Assembles one model's generated Rust module: its description (`INFO`: coordinates,
//! parameters with units, defaults and ranges, inputs, outputs), the once-per-launch
//! `Prepared` values, one function per derived quantity, and the implementation of the
//! runtime's model interface; and the registry of every model.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use symbolica::atom::Atom;

use crate::emit::{emit_functions, Arguments, Emitted, Function};
use crate::lagrange::Derived;
use crate::listing::text;
use crate::model::{Bound, DefaultValue, Model};

/// Where the generated code finds the runtime's model interface.
const RUNTIME: &str = "crate::model";

/// The upper triangle of a symmetric matrix, row by row, with labels.
fn upper(m: &[Vec<Atom>], label: &dyn Fn(usize, usize) -> String) -> Vec<(String, Atom)> {
    let mut out = vec![];
    for (i, row) in m.iter().enumerate() {
        for (j, e) in row.iter().enumerate().skip(i) {
            out.push((label(i, j), e.clone()));
        }
    }
    out
}

fn full(m: &[Vec<Atom>], label: &dyn Fn(usize, usize) -> String) -> Vec<(String, Atom)> {
    let mut out = vec![];
    for (i, row) in m.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            out.push((label(i, j), e.clone()));
        }
    }
    out
}

/// The functions every model gets, from what was derived.
pub fn functions(model: &Model, d: &Derived) -> Vec<Function> {
    let keys: Vec<&str> = model.coordinates.iter().map(|c| c.key.as_str()).collect();
    let inputs: Vec<&str> = model.inputs.iter().map(|u| u.key.as_str()).collect();
    let params: Vec<&str> = model.parameters.iter().map(|p| p.key.as_str()).collect();
    let mut dynamics = upper(&d.mass, &|i, j| {
        format!("M[{i}][{j}] (row {}, column {})", keys[i], keys[j])
    });
    for (i, f) in d.rhs.iter().enumerate() {
        dynamics.push((format!("f[{i}] (equation of {})", keys[i]), f.clone()));
    }
    let mut outputs: Vec<(String, Atom)> = d
        .outputs
        .iter()
        .map(|o| (o.term.label.clone(), o.expanded.clone()))
        .collect();
    outputs.extend(
        d.outputs
            .iter()
            .zip(&d.output_rates)
            .map(|(o, r)| (format!("d/dt {}", o.term.label), r.clone())),
    );
    let observed_values = d
        .observed
        .iter()
        .map(|o| (o.term.label.clone(), o.expanded.clone()))
        .collect();
    let observed_rates = d
        .observed
        .iter()
        .zip(&d.observed_rates)
        .map(|(o, r)| (format!("d/dt {}", o.term.label), r.clone()))
        .collect();
    let accelerated_values = d
        .accelerated
        .iter()
        .map(|o| (o.term.label.clone(), o.expanded.clone()))
        .collect();
    let station_labels: Vec<String> = model
        .fields
        .iter()
        .flat_map(|f| (0..f.stations.len()).map(move |k| format!("{}[{k}]", f.key)))
        .collect();
    let field_values = station_labels
        .iter()
        .zip(&d.field_values)
        .map(|(l, e)| (l.clone(), e.clone()))
        .collect();
    let field_positions = station_labels
        .iter()
        .zip(&d.field_positions)
        .map(|(l, e)| (format!("position of {l}"), e.clone()))
        .collect();
    let mut jacobians = full(&d.residual_q, &|i, j| format!("dr[{i}]/d{}", keys[j]));
    jacobians.extend(full(&d.residual_v, &|i, j| {
        format!("dr[{i}]/dd{}", keys[j])
    }));
    let observed: Vec<String> = d
        .outputs
        .iter()
        .map(|o| o.term.label.clone())
        .chain(d.outputs.iter().map(|o| format!("d/dt {}", o.term.label)))
        .collect();
    let mut output_jacobian = vec![];
    for (r, (dq, dv)) in d.output_q.iter().zip(&d.output_v).enumerate() {
        for (j, e) in dq.iter().enumerate() {
            output_jacobian.push((format!("d({})/d{}", observed[r], keys[j]), e.clone()));
        }
        for (j, e) in dv.iter().enumerate() {
            output_jacobian.push((format!("d({})/dd{}", observed[r], keys[j]), e.clone()));
        }
    }
    let observed_keys: Vec<&str> = d.observed.iter().map(|o| o.term.label.as_str()).collect();
    let mut observed_jacobian = vec![];
    for (r, (dq, dv)) in d.observed_q.iter().zip(&d.observed_v).enumerate() {
        for (j, e) in dq.iter().enumerate() {
            observed_jacobian.push((format!("d({})/d{}", observed_keys[r], keys[j]), e.clone()));
        }
        for (j, e) in dv.iter().enumerate() {
            observed_jacobian.push((format!("d({})/dd{}", observed_keys[r], keys[j]), e.clone()));
        }
    }
    let observed_parameter_jacobian = full(&d.observed_p, &|r, k| {
        format!("d({})/d{}", observed_keys[r], params[k])
    });
    let output_parameter_jacobian = full(&d.output_p, &|r, k| {
        format!("d({})/d{}", observed[r], params[k])
    });
    let defaults: Vec<(String, Atom)> = d
        .defaults
        .iter()
        .map(|(i, e, _)| (params[*i].to_string(), e.clone()))
        .collect();
    let mut default_jacobian = vec![];
    for (i, _, row) in &d.defaults {
        for (k, e) in row.iter().enumerate() {
            default_jacobian.push((format!("d{}/d{}", params[*i], params[k]), e.clone()));
        }
    }
    let small_motion = model
        .coordinates
        .iter()
        .map(|c| {
            let e = c.small_motion.clone().unwrap_or(Atom::num(-1));
            (format!("|{}| limit (-1: none)", c.key), e)
        })
        .collect();
    let sensitive =
        |outputs: Vec<(String, Atom)>| if model.sensitivities { outputs } else { vec![] };
    let f = |name: &str, doc: &str, arguments, outputs| Function {
        name: name.into(),
        doc: doc.into(),
        arguments,
        outputs,
    };
    vec![
        f(
            "dynamics",
            "Mass matrix M(q) (upper triangle, row by row), then right-hand side f(q, q̇, u), with M q̈ = f.",
            Arguments::State,
            dynamics,
        ),
        f(
            "energies",
            "Kinetic energy T, potential energy V and the Rayleigh dissipation function D.",
            Arguments::State,
            vec![
                ("T".into(), d.kinetic.clone()),
                ("V".into(), d.potential.clone()),
                ("D".into(), d.dissipation.clone()),
            ],
        ),
        f(
            "terms",
            "Each term of T, V and D as stated, in the order of `INFO.terms`.",
            Arguments::State,
            d.kinetic_terms
                .iter()
                .chain(&d.potential_terms)
                .chain(&d.dissipation_terms)
                .map(|t| (format!("{} [{}]: {}", t.term.label, t.term.source, t.term.description), t.expanded.clone()))
                .collect(),
        ),
        f(
            "forces",
            "Generalised forces Q_i of the point forces (dissipation excluded).",
            Arguments::State,
            d.forces
                .iter()
                .enumerate()
                .map(|(i, q)| (format!("Q[{i}] (along {})", keys[i]), q.clone()))
                .collect(),
        ),
        f(
            "stiffness",
            "K = d2V/dq dq (upper triangle): Newton's matrix for the static state, and the stiffness of the modes.",
            Arguments::State,
            upper(&d.stiffness, &|i, j| format!("K[{i}][{j}] = d2V/d{}d{}", keys[i], keys[j])),
        ),
        f(
            "damping",
            "C = d2D/ddq ddq (upper triangle): the damping matrix of the modes.",
            Arguments::State,
            upper(&d.damping, &|i, j| format!("C[{i}][{j}]", )),
        ),
        f(
            "outputs",
            "The model's named outputs, then their time derivatives.",
            Arguments::State,
            outputs,
        ),
        f(
            "observed",
            "The model's observed quantities (loads), which may read the rates q̇.",
            Arguments::State,
            observed_values,
        ),
        f(
            "observed_rates",
            "The observed quantities' time derivatives, which read the accelerations.",
            Arguments::StateAndAccelerations,
            observed_rates,
        ),
        f(
            "accelerated",
            "The quantities that read the accelerations (reactions from momentum balances).",
            Arguments::StateAndAccelerations,
            accelerated_values,
        ),
        f(
            "field_values",
            "The values of every field at its stations, field by field.",
            Arguments::StateAndAccelerations,
            field_values,
        ),
        f(
            "field_positions",
            "The positions of every field's stations, field by field.",
            Arguments::Parameters,
            field_positions,
        ),
        f(
            "jacobians",
            "dr/dq then dr/ddq (row-major) of the residual r = f - M a.",
            Arguments::StateAndAccelerations,
            sensitive(jacobians),
        ),
        f(
            "input_jacobian",
            "dr/du (row-major: equation, input) of the residual r = f - M a.",
            Arguments::StateAndAccelerations,
            sensitive(full(&d.residual_u, &|i, k| format!("dr[{i}]/d{}", inputs[k]))),
        ),
        f(
            "parameter_jacobian",
            "dr/dp (row-major: equation, parameter) of the residual r = f - M a.",
            Arguments::StateAndAccelerations,
            sensitive(full(&d.residual_p, &|i, k| format!("dr[{i}]/d{}", params[k]))),
        ),
        f(
            "output_jacobian",
            "d(output)/dq then d(output)/ddq, a row per output then per output rate.",
            Arguments::State,
            output_jacobian,
        ),
        f(
            "output_parameter_jacobian",
            "d(output)/dp, a row per output then per output rate.",
            Arguments::State,
            sensitive(output_parameter_jacobian),
        ),
        f(
            "observed_jacobian",
            "d(observed)/dq then d(observed)/ddq, a row per observed quantity.",
            Arguments::State,
            observed_jacobian,
        ),
        f(
            "observed_parameter_jacobian",
            "d(observed)/dp, a row per observed quantity.",
            Arguments::State,
            sensitive(observed_parameter_jacobian),
        ),
        f(
            "derived_defaults",
            "The derived defaults, in the order of the derived parameters.",
            Arguments::Parameters,
            defaults,
        ),
        f(
            "default_jacobian",
            "d(derived default)/d(parameter), row by derived parameter.",
            Arguments::Parameters,
            default_jacobian,
        ),
        f(
            "small_motion",
            "The largest |q_i| of the model's small-motion assumptions (-1: no limit).",
            Arguments::Parameters,
            small_motion,
        ),
    ]
}

/// Emit every function of a model.
pub fn emit_all(model: &Model, d: &Derived) -> Result<(Vec<Emitted>, TokenStream), String> {
    let emission = emit_functions(model, &d.intermediates, &functions(model, d))?;
    Ok((emission.functions, emission.prepared))
}

fn bound(b: &Bound) -> TokenStream {
    match b {
        Bound::None => quote!(Bound::None),
        Bound::Exclusive(x) => {
            let x = float(*x);
            quote!(Bound::Exclusive(#x))
        }
        Bound::Inclusive(x) => {
            let x = float(*x);
            quote!(Bound::Inclusive(#x))
        }
        Bound::Key(k) => quote!(Bound::Key(#k)),
    }
}

fn float(x: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(x.abs());
    if x < 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// The `INFO` description of a model.
fn info(model: &Model, listing_file: &str) -> TokenStream {
    let coords = model.coordinates.iter().map(|c| {
        let (key, description, unit) = (&c.key, &c.description, &c.unit);
        quote!(CoordinateInfo { key: #key, description: #description, unit: #unit })
    });
    let params = model.parameters.iter().map(|p| {
        let (key, symbol, description, unit) = (
            &p.key,
            p.symbol.get_stripped_name(),
            &p.description,
            &p.unit,
        );
        let default = match &p.default {
            DefaultValue::Value(v) => {
                let v = float(*v);
                quote!(Default::Value(#v))
            }
            DefaultValue::Derived(e) => {
                let t = text(e);
                quote!(Default::Derived(#t))
            }
        };
        let assumed = p.assumed;
        let (min, max) = (bound(&p.min), bound(&p.max));
        let plausible = match p.plausible {
            Some((lo, hi)) => {
                let (lo, hi) = (float(lo), float(hi));
                quote!(Some((#lo, #hi)))
            }
            None => quote!(None),
        };
        quote!(ParameterInfo {
            key: #key, symbol: #symbol, description: #description, unit: #unit,
            default: #default, assumed: #assumed, min: #min, max: #max, plausible: #plausible,
        })
    });
    let inputs = model.inputs.iter().map(|u| {
        let (key, description) = (&u.key, &u.description);
        let default = float(u.default);
        quote!(InputInfo { key: #key, description: #description, default: #default })
    });
    let terms = [
        ("kinetic", &model.kinetic),
        ("potential", &model.potential),
        ("dissipation", &model.dissipation),
    ]
    .into_iter()
    .flat_map(|(kind, ts)| ts.iter().map(move |t| (kind, t)))
    .map(|(kind, t)| {
        let (label, source, description) = (&t.label, &t.source, &t.description);
        quote!(TermInfo { kind: #kind, label: #label, source: #source, description: #description })
    });
    let outputs = model.outputs.iter().map(|o| {
        let (key, description, unit) = (&o.term.label, &o.term.description, &o.unit);
        quote!(OutputInfo { key: #key, description: #description, unit: #unit })
    });
    let observed = model.observed.iter().map(|o| {
        let (key, description, unit) = (&o.term.label, &o.term.description, &o.unit);
        quote!(OutputInfo { key: #key, description: #description, unit: #unit })
    });
    let accelerated = model.accelerated.iter().map(|o| {
        let (key, description, unit) = (&o.term.label, &o.term.description, &o.unit);
        quote!(OutputInfo { key: #key, description: #description, unit: #unit })
    });
    let fields = model.fields.iter().map(|f| {
        let (key, description, unit, position_unit) =
            (&f.key, &f.description, &f.unit, &f.position_unit);
        let stations = Literal::usize_unsuffixed(f.stations.len());
        quote!(FieldInfo {
            key: #key, description: #description, unit: #unit,
            position_unit: #position_unit, stations: #stations,
        })
    });
    let (name, family, title, source) =
        (&model.name, &model.family, &model.title, &model.source_file);
    let variant = Literal::usize_unsuffixed(model.variant);
    let sensitivities = model.sensitivities;
    quote! {
        /// What this model is: its coordinates, parameters, inputs and outputs.
        pub static INFO: ModelInfo = ModelInfo {
            name: #name,
            family: #family,
            variant: #variant,
            title: #title,
            source: #source,
            coordinates: &[#(#coords),*],
            parameters: &[#(#params),*],
            inputs: &[#(#inputs),*],
            outputs: &[#(#outputs),*],
            observed: &[#(#observed),*],
            accelerated: &[#(#accelerated),*],
            fields: &[#(#fields),*],
            terms: &[#(#terms),*],
            sensitivities: #sensitivities,
            listing: include_str!(#listing_file),
        };
    }
}

/// The generated module's source text, formatted, with its header.
pub fn module(
    model: &Model,
    emitted: &[Emitted],
    prepared: &TokenStream,
    command: &str,
) -> Result<String, String> {
    let n = model.coordinates.len();
    let (n_lit, nu, np, no) = (
        Literal::usize_unsuffixed(n),
        Literal::usize_unsuffixed(model.inputs.len()),
        Literal::usize_unsuffixed(model.parameters.len()),
        Literal::usize_unsuffixed(model.outputs.len()),
    );
    let derived: Vec<usize> = model
        .parameters
        .iter()
        .enumerate()
        .filter(|(_, p)| matches!(p.default, DefaultValue::Derived(_)))
        .map(|(i, _)| i)
        .collect();
    let n_derived = Literal::usize_unsuffixed(derived.len());
    let derived_lits = derived.iter().map(|&i| Literal::usize_unsuffixed(i));
    let info = info(model, &format!("{}.txt", model.name));
    let runtime: TokenStream = RUNTIME.parse().map_err(|e| format!("{e:?}"))?;
    let functions = emitted.iter().map(|e| &e.function);
    let title = format!(" {}", model.title);
    let from = format!(
        " Generated from `{}` by `{command}`; do not edit: edit the model and regenerate.",
        model.source_file
    );
    // Index tables of the symmetric upper triangles, for the interface.
    let tri: Vec<(usize, usize)> = (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).collect();
    let tri_len = tri.len();
    let sym = |var: TokenStream| {
        let rows = (0..n).map(|i| {
            let cols = (0..n).map(|j| {
                let (a, b) = if i <= j { (i, j) } else { (j, i) };
                let k = tri.iter().position(|&p| p == (a, b)).unwrap_or(0);
                let k = Literal::usize_unsuffixed(k);
                quote!(#var[#k])
            });
            quote!([#(#cols),*])
        });
        quote!([#(#rows),*])
    };
    let m_of_o = sym(quote!(o));
    let f_of_o = (0..n).map(|i| {
        let k = Literal::usize_unsuffixed(tri_len + i);
        quote!(o[#k])
    });
    let rows_of = |offset: usize| {
        let rows = (0..n).map(move |i| {
            let cols = (0..n).map(move |j| {
                let k = Literal::usize_unsuffixed(offset + i * n + j);
                quote!(o[#k])
            });
            quote!([#(#cols),*])
        });
        quote!([#(#rows),*])
    };
    let (jq, jv) = (rows_of(0), rows_of(n * n));
    let sensitivity_methods = if model.sensitivities {
        quote! {
            fn jacobians(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N]) -> ([[f64; N]; N], [[f64; N]; N]) {
                let pre: &Prepared<f64> = pre.get();
                let o = jacobians(pre, q, v, inputs(u), a);
                (#jq, #jv)
            }

            fn input_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = input_jacobian(pre, q, v, inputs(u), a);
                out[..o.len()].copy_from_slice(&o);
            }

            fn parameter_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = parameter_jacobian(pre, q, v, inputs(u), a);
                out[..o.len()].copy_from_slice(&o);
            }

            fn output_parameter_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = output_parameter_jacobian(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            fn observed_parameter_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = observed_parameter_jacobian(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }
        }
    } else {
        let why = format!(
            "{}: no sensitivities are derived (INFO.sensitivities is false)",
            model.name
        );
        quote! {
            fn jacobians(_: &#runtime::Prepared, _: &[f64; N], _: &[f64; N], _: &[f64; MAX_INPUTS], _: &[f64; N]) -> ([[f64; N]; N], [[f64; N]; N]) {
                unreachable!(#why)
            }
            fn input_jacobian(_: &#runtime::Prepared, _: &[f64; N], _: &[f64; N], _: &[f64; MAX_INPUTS], _: &[f64; N], _: &mut [f64]) {
                unreachable!(#why)
            }
            fn parameter_jacobian(_: &#runtime::Prepared, _: &[f64; N], _: &[f64; N], _: &[f64; MAX_INPUTS], _: &[f64; N], _: &mut [f64]) {
                unreachable!(#why)
            }
            fn output_parameter_jacobian(_: &#runtime::Prepared, _: &[f64; N], _: &[f64; N], _: &[f64; MAX_INPUTS], _: &mut [f64]) {
                unreachable!(#why)
            }
            fn observed_parameter_jacobian(_: &#runtime::Prepared, _: &[f64; N], _: &[f64; N], _: &[f64; MAX_INPUTS], _: &mut [f64]) {
                unreachable!(#why)
            }
        }
    };
    let tokens = quote! {
        #![doc = #title]
        #![doc = ""]
        #![doc = #from]
        #![allow(clippy::all, clippy::pedantic, unused_imports, unused_parens, unused_variables, non_snake_case)]

        use #runtime::{Bound, CoordinateInfo, Default, FieldInfo, InputInfo, ModelInfo, OutputInfo, ParameterInfo, Real, TermInfo, MAX_INPUTS};

        /// Number of generalised coordinates.
        pub const N: usize = #n_lit;
        /// Number of time-varying inputs.
        pub const NU: usize = #nu;
        /// Number of parameters.
        pub const NP: usize = #np;
        /// Number of named outputs.
        pub const NO: usize = #no;

        // The model's type and its entry points come first: the runtime inlines the type's
        // derived impls, so their place in the file is part of what the runtime compiles,
        // and up here a regenerated model's new equations do not move them.

        /// The model, as the runtime sees it: ready-made entry points at f64, compiled here.
        #[derive(Clone, Copy, Debug, Default)]
        pub struct Equations;

        impl #runtime::Model<#n_lit> for Equations {
            const INFO: &'static ModelInfo = &INFO;
            fn prepare(p: &[f64]) -> #runtime::Prepared {
                #runtime::Prepared::new(Prepared::<f64>::new(p))
            }

            fn dynamics(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> ([[f64; N]; N], [f64; N]) {
                let pre: &Prepared<f64> = pre.get();
                let o = dynamics(pre, q, v, inputs(u));
                (#m_of_o, [#(#f_of_o),*])
            }

            fn energies(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [f64; 3] {
                let pre: &Prepared<f64> = pre.get();
                energies(pre, q, v, inputs(u))
            }

            fn forces(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [f64; N] {
                let pre: &Prepared<f64> = pre.get();
                forces(pre, q, v, inputs(u))
            }

            fn terms(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = terms(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            fn stiffness(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [[f64; N]; N] {
                let pre: &Prepared<f64> = pre.get();
                let o = stiffness(pre, q, v, inputs(u));
                #m_of_o
            }

            fn damping(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS]) -> [[f64; N]; N] {
                let pre: &Prepared<f64> = pre.get();
                let o = damping(pre, q, v, inputs(u));
                #m_of_o
            }

            fn outputs(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = outputs(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            fn observed(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = observed(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            fn observed_rates(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = observed_rates(pre, q, v, inputs(u), a);
                out[..o.len()].copy_from_slice(&o);
            }

            fn accelerated(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = accelerated(pre, q, v, inputs(u), a);
                out[..o.len()].copy_from_slice(&o);
            }

            fn field_values(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], a: &[f64; N], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = field_values(pre, q, v, inputs(u), a);
                out[..o.len()].copy_from_slice(&o);
            }

            fn field_positions(p: &[f64], out: &mut [f64]) {
                let all: &[f64; NP] = (&p[..NP]).try_into().expect("NP parameters");
                let o = field_positions(all);
                out[..o.len()].copy_from_slice(&o);
            }

            fn observed_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = observed_jacobian(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            fn output_jacobian(pre: &#runtime::Prepared, q: &[f64; N], v: &[f64; N], u: &[f64; MAX_INPUTS], out: &mut [f64]) {
                let pre: &Prepared<f64> = pre.get();
                let o = output_jacobian(pre, q, v, inputs(u));
                out[..o.len()].copy_from_slice(&o);
            }

            #sensitivity_methods

            fn derived_defaults(p: &mut [f64], given: &[bool]) {
                const DERIVED: [usize; #n_derived] = [#(#derived_lits),*];
                let all: &[f64; NP] = (&p[..NP]).try_into().expect("NP parameters");
                let values = derived_defaults(all);
                for (k, &i) in DERIVED.iter().enumerate() {
                    if !given[i] {
                        p[i] = values[k];
                    }
                }
            }

            fn default_jacobian(p: &[f64], out: &mut [f64]) {
                let all: &[f64; NP] = (&p[..NP]).try_into().expect("NP parameters");
                let o = default_jacobian(all);
                out[..o.len()].copy_from_slice(&o);
            }

            fn small_motion(p: &[f64], out: &mut [f64]) {
                let all: &[f64; NP] = (&p[..NP]).try_into().expect("NP parameters");
                let o = small_motion(all);
                out[..o.len()].copy_from_slice(&o);
            }
        }

        /// The model's inputs among the runtime's input slots.
        #[inline(always)]
        fn inputs<T>(u: &[T; MAX_INPUTS]) -> &[T; NU] {
            u[..NU].try_into().expect("NU <= MAX_INPUTS")
        }

        #info

        #prepared

        #(#functions)*
    };
    let file: syn::File = syn::parse2(tokens.clone()).map_err(|e| {
        let _ = std::fs::write(
            std::env::temp_dir().join("bad_tokens.rs"),
            tokens.to_string(),
        );
        format!("emitted code does not parse: {e}")
    })?;
    let body = prettyplease::unparse(&file);
    Ok(format!(
        "// @generated by `{command}` from {}. Do not edit.\n\n{body}",
        model.source_file
    ))
}

/// The registry of every generated model: `generated/mod.rs`.
pub fn registry(models: &[(String, usize)], command: &str) -> Result<String, String> {
    let runtime: TokenStream = RUNTIME.parse().map_err(|e| format!("{e:?}"))?;
    let mods = models.iter().map(|(name, _)| {
        let m = format_ident!("{name}");
        let doc = format!("The `{name}` model.");
        quote!(#[doc = #doc] #[rustfmt::skip] pub mod #m;)
    });
    let infos = models.iter().map(|(name, _)| {
        let m = format_ident!("{name}");
        quote!(&#m::INFO)
    });
    let arms = models.iter().map(|(name, n)| {
        let m = format_ident!("{name}");
        let n = Literal::usize_unsuffixed(*n);
        quote!(#name => Some(visitor.visit::<#n, #m::Equations>()),)
    });
    let tokens = quote! {
        #![doc = " Every generated model, by name."]
        #![allow(clippy::all)]

        #(#mods)*

        /// The description of every model, in the order of `derive/src/models/mod.rs`.
        pub static MODELS: &[&#runtime::ModelInfo] = &[#(#infos),*];

        /// Run `visitor` with the model called `name`, if there is one.
        pub fn visit<V: #runtime::Visitor>(name: &str, visitor: V) -> Option<V::Output> {
            match name {
                #(#arms)*
                _ => None,
            }
        }
    };
    let file: syn::File =
        syn::parse2(tokens).map_err(|e| format!("emitted registry does not parse: {e}"))?;
    Ok(format!(
        "// @generated by `{command}`. Do not edit.\n\n{}",
        prettyplease::unparse(&file)
    ))
}
