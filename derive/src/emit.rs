//! From derived expressions to straight-line Rust.
//!
//! Each emitted function is one symbolica evaluator (common subexpressions eliminated, Horner
//! schemes) over the inputs [parameters, q, q̇, inputs]. Its instruction list is split: every
//! instruction whose operands depend on parameters only is hoisted into `Prepared::new`, run
//! once per launch; the rest becomes the per-call body. Nothing here knows about launchers.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use symbolica::atom::{Atom, AtomCore, AtomView};
use symbolica::evaluate::{Instruction, Slot};

use crate::model::Model;

/// One function to emit: a name, a doc line, and its named outputs.
pub struct Function {
    /// Rust name.
    pub name: String,
    /// What it computes.
    pub doc: String,
    /// (label, expression) per output, in order.
    pub outputs: Vec<(String, Atom)>,
}

/// Operation counts of one emitted function.
#[derive(Clone, Debug, Default)]
pub struct Cost {
    /// Arithmetic operations in the expression trees, before any elimination.
    pub tree_ops: usize,
    /// Operations after common-subexpression elimination, all evaluated per call.
    pub optimised_ops: usize,
    /// Of those, the ones that depend on the state: what a call costs.
    pub per_call_ops: usize,
    /// The ones that depend on parameters only, hoisted to once per launch.
    pub per_launch_ops: usize,
}

/// An emitted function: code for its per-launch part, its per-call part, and a listing.
pub struct Emitted {
    /// The function's name.
    pub name: String,
    /// Number of outputs.
    pub outputs: usize,
    /// Number of hoisted values.
    pub hoisted: usize,
    /// Statements of the per-launch part (fill `c` from `p`).
    pub prepare: TokenStream,
    /// The function item.
    pub function: TokenStream,
    /// Operation counts.
    pub cost: Cost,
    /// The optimised instruction list, one instruction per line.
    pub instructions: String,
}

/// Where a value lives while the instruction list is split.
#[derive(Clone, Copy)]
enum Value {
    /// Computed once per launch, at this index of the hoisted array.
    Hoisted(usize),
    /// A per-call temporary or output slot.
    Local,
}

/// Substitute every shorthand by its definition (last first: later ones may use earlier ones).
pub fn expand_shorthands(model: &Model, e: &Atom) -> Atom {
    let mut out = e.clone();
    for s in model.shorthands.iter().rev() {
        out = out.replace(Atom::var(s.symbol)).with(s.definition.clone());
    }
    out
}

/// Arithmetic operations in an expression tree.
pub fn tree_ops(e: AtomView) -> usize {
    match e {
        AtomView::Num(_) | AtomView::Var(_) => 0,
        AtomView::Add(a) => a.iter().map(tree_ops).sum::<usize>() + a.get_nargs().saturating_sub(1),
        AtomView::Mul(m) => m.iter().map(tree_ops).sum::<usize>() + m.get_nargs().saturating_sub(1),
        AtomView::Pow(p) => {
            let (b, x) = p.get_base_exp();
            tree_ops(b) + tree_ops(x) + 1
        }
        AtomView::Fun(f) => f.iter().map(tree_ops).sum::<usize>() + 1,
    }
}

fn instruction_ops(i: &Instruction) -> usize {
    match i {
        Instruction::Add(_, a, _) | Instruction::Mul(_, a, _) => a.len().saturating_sub(1),
        Instruction::Pow(..) | Instruction::Powf(..) | Instruction::Fun(..) => 1,
        _ => 0,
    }
}

/// Build the optimised evaluator of a function and emit it.
pub fn emit_function(model: &Model, f: &Function) -> Result<Emitted, String> {
    let n_params = model.parameters.len();
    let n = model.coordinates.len();
    let mut inputs: Vec<Atom> = model
        .parameters
        .iter()
        .map(|p| Atom::var(p.symbol))
        .collect();
    inputs.extend(model.coordinates.iter().map(|c| Atom::var(c.q)));
    inputs.extend(model.coordinates.iter().map(|c| Atom::var(c.v)));
    inputs.extend(model.inputs.iter().map(|u| Atom::var(u.symbol)));

    let exprs: Vec<Atom> = f
        .outputs
        .iter()
        .map(|(_, e)| expand_shorthands(model, e))
        .collect();
    let tree: usize = exprs.iter().map(|e| tree_ops(e.as_view())).sum();

    let evaluator = Atom::evaluator_multiple(&exprs, &inputs)
        .cores(1)
        .build()
        .map_err(|e| format!("{}: building the evaluator failed: {e}", f.name))?
        .map_coeff(&|c| c.re.to_f64());
    let exported = evaluator.export_instructions();

    let constant = |i: usize| -> TokenStream { float(exported.constants[i]) };
    // Per-launch and per-call statements, and where each slot's current value lives.
    let mut prepare = Vec::<TokenStream>::new();
    let mut body = Vec::<TokenStream>::new();
    let mut temp = vec![Value::Local; exported.temporary_count];
    let mut out = vec![Value::Local; exported.output_count];
    let mut hoisted = 0usize;
    let mut cost = Cost {
        tree_ops: tree,
        ..Cost::default()
    };
    let mut listing = String::new();

    for instr in &exported.instructions {
        listing.push_str(&format!("{instr}\n"));
        let (target, operands): (Slot, Vec<Slot>) = match instr {
            Instruction::Add(o, a, _) | Instruction::Mul(o, a, _) => (*o, a.clone()),
            Instruction::Pow(o, b, _, _) => (*o, vec![*b]),
            Instruction::Powf(o, b, e, _) => (*o, vec![*b, *e]),
            Instruction::Fun(o, call, _) => (*o, call.2.clone()),
            Instruction::Assign(o, v) => (*o, vec![*v]),
            other => return Err(format!("{}: unsupported instruction {other}", f.name)),
        };
        let location = |s: &Slot| -> Option<usize> {
            // Some(k): hoisted value k; None: per-call. Parameters and constants are static.
            match s {
                Slot::Param(i) if *i < n_params => Some(usize::MAX),
                Slot::Param(_) => None,
                Slot::Const(_) => Some(usize::MAX),
                Slot::Temp(i) => match temp[*i] {
                    Value::Hoisted(k) => Some(k),
                    Value::Local => None,
                },
                Slot::Out(i) => match out[*i] {
                    Value::Hoisted(k) => Some(k),
                    Value::Local => None,
                },
            }
        };
        let is_static = operands.iter().all(|s| location(s).is_some());
        // Render an operand for the per-launch part (`p`, `c`) or the per-call part.
        let render = |s: &Slot, in_prepare: bool| -> TokenStream {
            match s {
                Slot::Param(i) if *i < n_params => {
                    let i = Literal::usize_unsuffixed(*i);
                    if in_prepare {
                        quote!(p[#i])
                    } else {
                        quote!(pre.p[#i])
                    }
                }
                Slot::Param(i) => {
                    let j = i - n_params;
                    let (arr, k) = if j < n {
                        (quote!(q), j)
                    } else if j < 2 * n {
                        (quote!(dq), j - n)
                    } else {
                        (quote!(u), j - 2 * n)
                    };
                    let k = Literal::usize_unsuffixed(k);
                    quote!(#arr[#k])
                }
                Slot::Const(i) => constant(*i),
                Slot::Temp(_) | Slot::Out(_) => match location(s) {
                    Some(k) => {
                        let k = Literal::usize_unsuffixed(k);
                        let field = format_ident!("{}", f.name);
                        if in_prepare {
                            quote!(c[#k])
                        } else {
                            quote!(pre.#field[#k])
                        }
                    }
                    None => local(s),
                },
            }
        };
        let expression = |in_prepare: bool| -> Result<TokenStream, String> {
            let r = |s: &Slot| render(s, in_prepare);
            Ok(match instr {
                Instruction::Add(_, a, _) => {
                    let terms = a.iter().map(r);
                    quote!(#(#terms)+*)
                }
                Instruction::Mul(_, a, _) => {
                    // quote's `#(..)**` would read as a repetition followed by `*`.
                    let mut factors = a.iter().map(r);
                    let first = factors.next().unwrap_or_else(|| quote!(1.0));
                    factors.fold(first, |acc, x| quote!(#acc * #x))
                }
                Instruction::Pow(_, b, e, _) => {
                    let b = r(b);
                    match *e {
                        -1 => quote!(1.0 / #b),
                        2 => quote!(#b * #b),
                        e => {
                            let e = Literal::i32_unsuffixed(e as i32);
                            quote!((#b).powi(#e))
                        }
                    }
                }
                Instruction::Powf(_, b, e, _) => {
                    let (b, e) = (r(b), r(e));
                    quote!((#b).powf(#e))
                }
                Instruction::Fun(_, call, _) => {
                    let name = call.0.get_name();
                    let name = name.rsplit("::").next().unwrap_or(name);
                    let method = match name {
                        "sin" | "cos" | "exp" | "sqrt" | "ln" | "log" | "tan" => {
                            Ident::new(if name == "log" { "ln" } else { name }, Span::call_site())
                        }
                        other => return Err(format!("{}: unsupported function {other}", f.name)),
                    };
                    let a = r(&call.2[0]);
                    quote!((#a).#method())
                }
                Instruction::Assign(_, v) => r(v),
                _ => unreachable!("filtered above"),
            })
        };

        if is_static {
            let k = hoisted;
            hoisted += 1;
            let e = expression(true)?;
            let k_lit = Literal::usize_unsuffixed(k);
            prepare.push(quote!(c[#k_lit] = #e;));
            cost.per_launch_ops += instruction_ops(instr);
            match target {
                Slot::Temp(i) => temp[i] = Value::Hoisted(k),
                Slot::Out(i) => out[i] = Value::Hoisted(k),
                _ => return Err(format!("{}: instruction writes a read-only slot", f.name)),
            }
        } else {
            let e = expression(false)?;
            let t = local(&target);
            body.push(quote!(#t = #e;));
            cost.per_call_ops += instruction_ops(instr);
            match target {
                Slot::Temp(i) => temp[i] = Value::Local,
                Slot::Out(i) => out[i] = Value::Local,
                _ => return Err(format!("{}: instruction writes a read-only slot", f.name)),
            }
        }
    }
    cost.optimised_ops = cost.per_call_ops + cost.per_launch_ops;
    // Outputs whose final value was hoisted are copied from the prepared array.
    let field = format_ident!("{}", f.name);
    for (i, v) in out.iter().enumerate() {
        if let Value::Hoisted(k) = v {
            let (i, k) = (Literal::usize_unsuffixed(i), Literal::usize_unsuffixed(*k));
            body.push(quote!(out[#i] = pre.#field[#k];));
        }
    }

    let name = format_ident!("{}", f.name);
    let n_out = Literal::usize_unsuffixed(exported.output_count);
    let n_temp = Literal::usize_unsuffixed(exported.temporary_count.max(1));
    let mut doc = vec![
        f.doc.clone(),
        String::new(),
        "Outputs, by index:".to_string(),
    ];
    for (i, (label, _)) in f.outputs.iter().enumerate() {
        doc.push(format!("- `{i}`: {label}"));
    }
    doc.push(String::new());
    doc.push(format!(
        "Total ops: {} per call ({} hoisted to `Prepared::new`; {} in the expression trees before elimination).",
        cost.per_call_ops, cost.per_launch_ops, cost.tree_ops
    ));
    let doc = doc.iter().map(|d| quote!(#[doc = #d]));
    let function = quote! {
        #(#doc)*
        #[inline]
        pub fn #name(pre: &Prepared, q: &[f64; N], dq: &[f64; N], u: &[f64; NU]) -> [f64; #n_out] {
            let _ = (q, dq, u);
            let mut t = [0.0f64; #n_temp];
            let mut out = [0.0f64; #n_out];
            #(#body)*
            let _ = &mut t;
            out
        }
    };
    let n_hoisted = Literal::usize_unsuffixed(hoisted.max(1));
    let prepare = quote! {
        #field: {
            let mut c = [0.0f64; #n_hoisted];
            #(#prepare)*
            c
        },
    };
    Ok(Emitted {
        name: f.name.clone(),
        outputs: exported.output_count,
        hoisted: hoisted.max(1),
        prepare,
        function,
        cost,
        instructions: listing,
    })
}

fn local(s: &Slot) -> TokenStream {
    match s {
        Slot::Temp(i) => {
            let i = Literal::usize_unsuffixed(*i);
            quote!(t[#i])
        }
        Slot::Out(i) => {
            let i = Literal::usize_unsuffixed(*i);
            quote!(out[#i])
        }
        _ => unreachable!("only temporaries and outputs are written"),
    }
}

/// A float literal; negative values as a minus and a positive literal.
fn float(x: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(x.abs());
    if x < 0.0 {
        quote!((-#lit))
    } else {
        quote!(#lit)
    }
}
