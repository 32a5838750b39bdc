//! Assembles one model's generated Rust module: constants, the `Parameters` struct, the
//! once-per-launch `Prepared` values, and one function per emitted quantity.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::emit::{emit_function, Emitted, Function};
use crate::lagrange::Derived;
use crate::model::Model;

/// The functions every model gets, from what was derived.
pub fn functions(model: &Model, d: &Derived) -> Vec<Function> {
    let keys: Vec<&str> = model.coordinates.iter().map(|c| c.key.as_str()).collect();
    let mut dynamics = vec![];
    for (i, row) in d.mass.iter().enumerate() {
        for (j, m) in row.iter().enumerate() {
            dynamics.push((
                format!("M[{i}][{j}] (row {}, column {})", keys[i], keys[j]),
                m.clone(),
            ));
        }
    }
    for (i, f) in d.rhs.iter().enumerate() {
        dynamics.push((format!("f[{i}] (equation of {})", keys[i]), f.clone()));
    }
    let mut stiffness = vec![];
    for (i, row) in d.stiffness.iter().enumerate() {
        for (j, k) in row.iter().enumerate() {
            stiffness.push((
                format!("K[{i}][{j}] = d2V/d{}d{}", keys[i], keys[j]),
                k.clone(),
            ));
        }
    }
    let mut fs = vec![
        Function {
            name: "dynamics".into(),
            doc: "Mass matrix M(q), row-major, then right-hand side f(q, q̇, u), with M q̈ = f.".into(),
            outputs: dynamics,
        },
        Function {
            name: "energies".into(),
            doc: "Kinetic energy T and potential energy V.".into(),
            outputs: vec![("T".into(), d.kinetic.clone()), ("V".into(), d.potential.clone())],
        },
        Function {
            name: "generalised_forces".into(),
            doc: "Generalised non-conservative forces Q_i.".into(),
            outputs: d
                .forces
                .iter()
                .enumerate()
                .map(|(i, q)| (format!("Q[{i}] (along {})", keys[i]), q.clone()))
                .collect(),
        },
        Function {
            name: "stiffness".into(),
            doc: "Hessian of the potential energy, row-major: Newton's matrix for the static equilibrium.".into(),
            outputs: stiffness,
        },
    ];
    if !d.outputs.is_empty() {
        fs.push(Function {
            name: "outputs".into(),
            doc: "The model's named outputs of the state.".into(),
            outputs: d
                .outputs
                .iter()
                .map(|o| (o.term.label.clone(), o.expanded.clone()))
                .collect(),
        });
    }
    fs
}

/// The generated module's source text, formatted, with its header.
pub fn module(
    model: &Model,
    emitted: &[Emitted],
    stamp: &str,
    command: &str,
) -> Result<String, String> {
    let n = Literal::usize_unsuffixed(model.coordinates.len());
    let nu = Literal::usize_unsuffixed(model.inputs.len());
    let np = Literal::usize_unsuffixed(model.parameters.len());
    let coords = model.coordinates.iter().map(|c| c.key.as_str());
    let inputs = model.inputs.iter().map(|u| u.key.as_str());
    let keys = model.parameters.iter().map(|p| p.key.as_str());
    let fields: Vec<_> = model
        .parameters
        .iter()
        .map(|p| format_ident!("{}", p.key))
        .collect();
    let field_docs = model.parameters.iter().map(|p| {
        format!(
            "{} (symbol `{}`).",
            p.description,
            p.symbol.get_stripped_name()
        )
    });
    let outputs: Vec<String> = model.outputs.iter().map(|o| o.label.clone()).collect();
    let n_outputs = Literal::usize_unsuffixed(outputs.len());

    let prepared_fields = emitted.iter().map(|e| {
        let name = format_ident!("{}", e.name);
        let k = Literal::usize_unsuffixed(e.hoisted);
        quote!(#name: [f64; #k],)
    });
    let prepares = emitted.iter().map(|e| &e.prepare);
    let functions = emitted.iter().map(|e| &e.function);
    let outputs_fn: TokenStream = if model.outputs.is_empty() {
        quote! {
            /// This model has no named outputs.
            #[inline]
            pub fn outputs(_pre: &Prepared, _q: &[f64; N], _dq: &[f64; N], _u: &[f64; NU]) -> [f64; 0] {
                []
            }
        }
    } else {
        quote!()
    };
    let title = format!(" {}", model.title);
    let from = format!(
        " Generated from `{}` by `{command}`; do not edit: edit the model and regenerate.",
        model.source_file
    );
    let tokens = quote! {
        #![doc = #title]
        #![doc = ""]
        #![doc = #from]
        #![allow(clippy::all, clippy::pedantic, unused_parens, unused_mut, unused_assignments)]

        /// The stamp of the derivation sources this file was generated from.
        pub const STAMP: &str = #stamp;
        /// Number of generalised coordinates.
        pub const N: usize = #n;
        /// Number of time-varying inputs.
        pub const NU: usize = #nu;
        /// Number of parameters.
        pub const NP: usize = #np;
        /// Generalised coordinates, in order.
        pub const COORDINATES: [&str; N] = [#(#coords),*];
        /// Inputs `u`, in order.
        pub const INPUTS: [&str; NU] = [#(#inputs),*];
        /// Parameter keys, in the order of `Parameters::to_array`.
        pub const PARAMETERS: [&str; NP] = [#(#keys),*];
        /// Names of the values returned by `outputs`.
        pub const OUTPUTS: [&str; #n_outputs] = [#(#outputs),*];

        /// The parameters of the model, SI units.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Parameters {
            #(#[doc = #field_docs] pub #fields: f64,)*
        }

        impl Parameters {
            /// The parameters in the order of `PARAMETERS`.
            pub fn to_array(&self) -> [f64; NP] {
                [#(self.#fields),*]
            }
        }

        /// Everything that depends on the parameters only, computed once per launch.
        #[derive(Clone, Debug)]
        pub struct Prepared {
            /// The parameters in the order of `PARAMETERS`.
            pub p: [f64; NP],
            #(#prepared_fields)*
        }

        impl Prepared {
            /// Evaluate the parameter-only subexpressions of every function.
            pub fn new(parameters: &Parameters) -> Self {
                let p = parameters.to_array();
                Prepared {
                    #(#prepares)*
                    p,
                }
            }
        }

        #(#functions)*
        #outputs_fn
    };
    let file: syn::File = syn::parse2(tokens.clone()).map_err(|e| {
        let _ = std::fs::write("/tmp/bad_tokens.rs", tokens.to_string());
        format!("emitted code does not parse: {e}")
    })?;
    let body = prettyplease::unparse(&file);
    Ok(format!(
        "// @generated by `{command}` from {}. Do not edit.\n// stamp: {stamp}\n\n{body}",
        model.source_file
    ))
}

/// Emit every function of a model.
pub fn emit_all(model: &Model, d: &Derived) -> Result<Vec<Emitted>, String> {
    functions(model, d)
        .iter()
        .map(|f| emit_function(model, f))
        .collect()
}
