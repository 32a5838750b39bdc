//! From derived expressions to straight-line Rust that reads like its derivation.
//!
//! Every expression of the state is first written as Σ r κ_k m_k: monomials m_k of the
//! state atoms (coordinates, velocities, inputs, accelerations and the functions of them,
//! such as sin β) with coefficients κ_k of the parameters alone (and rationals r). The κ_k of
//! a model are computed once per launch in one evaluator; the monomials in one evaluator per
//! function (common subexpressions eliminated, Horner schemes over the state atoms).
//!
//! Each instruction list becomes a graph of values, each named by a hash of its operation
//! and its operands' names (hash-consing): a value that did not change keeps its name when
//! the model changes, so a one-term change rewrites the few lines on the path from that term
//! to the outputs. Values of parameters alone are hoisted into `Prepared`, shared by every
//! function; the rest are `let` bindings, each bound once, emitted output by output in
//! dependency order. The code is generic over the scalar type, so one file serves `f64` and
//! SIMD lanes. Nothing here knows about launchers.

use std::collections::{BTreeMap, HashMap, HashSet};

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use symbolica::atom::{Atom, AtomCore, AtomView, Symbol};
use symbolica::evaluate::{Instruction, Slot};
use symbolica::symbol;

use crate::model::{Intermediate, Model};

/// Hex digits of a value's name: 40 bits, so that a collision among a few thousand values
/// is a one-in-a-hundred-million event (and is detected, not ignored).
const NAME_DIGITS: usize = 10;

/// What a function takes besides the prepared values.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Arguments {
    /// q, q̇ and the inputs u.
    State,
    /// q, q̇, u and the accelerations a.
    StateAndAccelerations,
    /// The raw parameters only (`f64`), for values needed before preparing.
    Parameters,
}

/// One function to emit: a name, a doc line, its arguments and its named outputs.
pub struct Function {
    /// Rust name.
    pub name: String,
    /// What it computes.
    pub doc: String,
    /// What it takes.
    pub arguments: Arguments,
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

/// An emitted function: its code, its cost and its instruction listing.
pub struct Emitted {
    /// The function's name.
    pub name: String,
    /// Number of outputs.
    pub outputs: usize,
    /// The function item.
    pub function: TokenStream,
    /// Operation counts.
    pub cost: Cost,
    /// The optimised instruction list, one instruction per line.
    pub instructions: String,
}

/// A value of the graph.
#[derive(Clone, Debug)]
enum Node {
    /// A parameter, by index.
    Parameter(usize),
    /// An input of the call (q, q̇, u, a or a plus variable), by its Rust name.
    Argument(String),
    /// A constant.
    Constant(f64),
    /// An operation on other values.
    Op(Op, Vec<usize>),
    /// A value of the parameters under a name of its own (a coefficient κ, named by where it
    /// is used, so that a change of its value leaves the code that reads it unchanged).
    Alias(String, usize),
}

#[derive(Clone, Debug, PartialEq)]
enum Op {
    Add,
    Mul,
    Pow(i64),
    Sqrt,
    Fun(String),
}

/// What an evaluator input stands for in the graph.
#[derive(Clone)]
pub enum Leaf {
    /// A parameter, by index.
    Parameter(usize),
    /// A call argument, by its Rust name.
    Argument(String),
    /// A value already in the graph (a coefficient κ).
    Value(usize),
}

/// Where a value is rendered.
#[derive(Clone, Copy, PartialEq)]
enum Context {
    /// Inside a per-call function (`pre.` for hoisted values).
    Call,
    /// Inside `Prepared::new` (hoisted values are locals).
    Prepare,
    /// Inside a function of the raw parameters (`f64`).
    Parameters,
}

/// The graph of every value of a model's functions, shared so that hoisted values are too.
pub struct Graph {
    parameter_keys: Vec<String>,
    nodes: Vec<Node>,
    names: Vec<String>,
    by_key: HashMap<String, usize>,
    by_name: HashMap<String, String>,
    /// Whether a value depends on parameters and constants only.
    is_static: Vec<bool>,
}

fn fnv(text: &str) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

impl Graph {
    /// An empty graph over a model's parameters.
    pub fn new(model: &Model) -> Graph {
        Graph {
            parameter_keys: model.parameters.iter().map(|p| p.key.clone()).collect(),
            nodes: vec![],
            names: vec![],
            by_key: HashMap::new(),
            by_name: HashMap::new(),
            is_static: vec![],
        }
    }

    fn intern(&mut self, node: Node) -> Result<usize, String> {
        // A sum or product of hoisted and per-call values: hoist the static part as a value
        // of its own, so that it is computed once per launch.
        if let Node::Op(op @ (Op::Add | Op::Mul), args) = &node {
            let (fixed, moving): (Vec<usize>, Vec<usize>) =
                args.iter().partition(|&&a| self.is_static[a]);
            if fixed.len() >= 2 && !moving.is_empty() {
                let hoisted = self.intern(Node::Op(op.clone(), fixed))?;
                let mut rest = vec![hoisted];
                rest.extend(moving);
                return self.intern(Node::Op(op.clone(), rest));
            }
        }
        let (key, is_static) = match &node {
            Node::Parameter(i) => (format!("p:{}", self.parameter_keys[*i]), true),
            Node::Argument(a) => (format!("a:{a}"), false),
            Node::Constant(c) => (format!("c:{:016x}", c.to_bits()), true),
            Node::Alias(name, v) => (format!("n:{name}"), self.is_static[*v]),
            Node::Op(op, args) => {
                let mut names: Vec<&str> = args.iter().map(|&a| self.names[a].as_str()).collect();
                if matches!(op, Op::Add | Op::Mul) {
                    names.sort_unstable();
                }
                (
                    format!("{op:?}({})", names.join(",")),
                    args.iter().all(|&a| self.is_static[a]),
                )
            }
        };
        if let Some(&id) = self.by_key.get(&key) {
            return Ok(id);
        }
        let name = match &node {
            Node::Parameter(i) => self.parameter_keys[*i].clone(),
            Node::Argument(a) => a.clone(),
            Node::Constant(_) => key.clone(),
            Node::Alias(name, _) => name.clone(),
            Node::Op(..) => {
                let hex = format!("{:016x}", fnv(&key));
                let prefix = if is_static { "h" } else { "t" };
                format!("{prefix}_{}", &hex[..NAME_DIGITS])
            }
        };
        if let Some(other) = self.by_name.insert(name.clone(), key.clone()) {
            if other != key {
                return Err(format!(
                    "two values share the name {name}: lengthen NAME_DIGITS in emit.rs"
                ));
            }
        }
        let node = match node {
            // Canonical operand order, so that the emitted text follows the name.
            Node::Op(op, mut args) if matches!(op, Op::Add | Op::Mul) => {
                args.sort_by(|&a, &b| self.names[a].cmp(&self.names[b]));
                Node::Op(op, args)
            }
            other => other,
        };
        let id = self.nodes.len();
        self.nodes.push(node);
        self.names.push(name);
        self.is_static.push(is_static);
        self.by_key.insert(key, id);
        Ok(id)
    }

    /// Build the optimised evaluator of `exprs` over `inputs`, add its values to the graph;
    /// the output values and the instruction listing.
    pub fn add_evaluator(
        &mut self,
        name: &str,
        exprs: &[Atom],
        inputs: &[(Atom, Leaf)],
    ) -> Result<(Vec<usize>, String), String> {
        if exprs.is_empty() {
            return Ok((vec![], String::new()));
        }
        let atoms: Vec<Atom> = inputs.iter().map(|(a, _)| a.clone()).collect();
        let evaluator = Atom::evaluator_multiple(exprs, &atoms)
            .cores(1)
            .build()
            .map_err(|e| format!("{name}: building the evaluator failed: {e}"))?
            .map_coeff(&|c| c.re.to_f64());
        let exported = evaluator.export_instructions();
        // Each slot holds the value last written to it.
        let mut temp: Vec<Option<usize>> = vec![None; exported.temporary_count];
        let mut out: Vec<Option<usize>> = vec![None; exported.output_count];
        let mut listing = String::new();
        let leaf = |g: &mut Graph, s: &Slot, temp: &[Option<usize>], out: &[Option<usize>]| match s
        {
            Slot::Param(i) => match &inputs[*i].1 {
                Leaf::Parameter(k) => g.intern(Node::Parameter(*k)),
                Leaf::Argument(a) => g.intern(Node::Argument(a.clone())),
                Leaf::Value(v) => Ok(*v),
            },
            Slot::Const(i) => g.intern(Node::Constant(exported.constants[*i])),
            Slot::Temp(i) => {
                temp[*i].ok_or_else(|| format!("{name}: temporary read before written"))
            }
            Slot::Out(i) => out[*i].ok_or_else(|| format!("{name}: output read before written")),
        };
        for instr in &exported.instructions {
            listing.push_str(&format!("{instr}\n"));
            let (target, value) = match instr {
                Instruction::Add(o, a, _) | Instruction::Mul(o, a, _) => {
                    let args = a
                        .iter()
                        .map(|s| leaf(self, s, &temp, &out))
                        .collect::<Result<Vec<_>, _>>()?;
                    let op = if matches!(instr, Instruction::Add(..)) {
                        Op::Add
                    } else {
                        Op::Mul
                    };
                    (*o, self.intern(Node::Op(op, args))?)
                }
                Instruction::Pow(o, b, e, _) => {
                    let b = leaf(self, b, &temp, &out)?;
                    (*o, self.intern(Node::Op(Op::Pow(*e), vec![b]))?)
                }
                Instruction::Powf(o, b, e, _) => {
                    let base = leaf(self, b, &temp, &out)?;
                    let exponent = leaf(self, e, &temp, &out)?;
                    match self.nodes[exponent] {
                        Node::Constant(0.5) => (*o, self.intern(Node::Op(Op::Sqrt, vec![base]))?),
                        _ => {
                            return Err(format!(
                                "{name}: only square roots are supported ({instr})"
                            ))
                        }
                    }
                }
                Instruction::Fun(o, call, _) => {
                    let f = call.0.get_name();
                    let f = f.rsplit("::").next().unwrap_or(f);
                    let op = match f {
                        "sin" | "cos" | "exp" => Op::Fun(f.to_string()),
                        "sqrt" => Op::Sqrt,
                        "log" | "ln" => Op::Fun("ln".to_string()),
                        other => return Err(format!("{name}: unsupported function {other}")),
                    };
                    let a = leaf(self, &call.2[0], &temp, &out)?;
                    (*o, self.intern(Node::Op(op, vec![a]))?)
                }
                Instruction::Assign(o, v) => (*o, leaf(self, v, &temp, &out)?),
                other => return Err(format!("{name}: unsupported instruction {other}")),
            };
            match target {
                Slot::Temp(i) => temp[i] = Some(value),
                Slot::Out(i) => out[i] = Some(value),
                _ => return Err(format!("{name}: instruction writes a read-only slot")),
            }
        }
        let outputs = out
            .iter()
            .map(|o| o.ok_or_else(|| format!("{name}: an output is never written")))
            .collect::<Result<_, _>>()?;
        Ok((outputs, listing))
    }

    /// `Prepared`: the hoisted values the functions read (its fields) and the statements of
    /// `Prepared::new` computing them, in dependency order.
    pub fn prepare(&self, used: &HashSet<usize>) -> (Vec<Ident>, Vec<TokenStream>) {
        let mut order = vec![];
        let mut seen = HashSet::new();
        let mut roots: Vec<usize> = used.iter().copied().collect();
        roots.sort_by(|&a, &b| self.names[a].cmp(&self.names[b]));
        let hoisted = |g: &Graph, n: usize| {
            g.is_static[n] && matches!(g.nodes[n], Node::Op(..) | Node::Alias(..))
        };
        for &r in &roots {
            self.post_order(r, &mut seen, &mut order, &hoisted);
        }
        let body = order
            .iter()
            .map(|&n| {
                let name = format_ident!("{}", self.names[n]);
                let e = match &self.nodes[n] {
                    Node::Alias(_, v) => self.reference(*v, Context::Prepare),
                    _ => self.expression(n, Context::Prepare),
                };
                quote!(let #name = #e;)
            })
            .collect();
        let fields = roots
            .iter()
            .map(|&n| format_ident!("{}", self.names[n]))
            .collect();
        (fields, body)
    }

    /// Depth-first post-order of the values under `n` that `keep` selects.
    fn post_order(
        &self,
        n: usize,
        seen: &mut HashSet<usize>,
        order: &mut Vec<usize>,
        keep: &dyn Fn(&Graph, usize) -> bool,
    ) {
        if !keep(self, n) || !seen.insert(n) {
            return;
        }
        match &self.nodes[n] {
            Node::Op(_, args) => {
                for &a in args {
                    self.post_order(a, seen, order, keep);
                }
            }
            Node::Alias(_, v) => self.post_order(*v, seen, order, keep),
            _ => {}
        }
        order.push(n);
    }

    /// x when value `n` is −x (a product with −1).
    fn negation(&self, n: usize) -> Option<usize> {
        match &self.nodes[n] {
            Node::Op(Op::Mul, m) if m.len() == 2 => match (&self.nodes[m[0]], &self.nodes[m[1]]) {
                (Node::Constant(k), _) if *k == -1.0 => Some(m[1]),
                (_, Node::Constant(k)) if *k == -1.0 => Some(m[0]),
                _ => None,
            },
            _ => None,
        }
    }

    /// Whether value `n` is a negation written inline where it is used (`a - x`, `-x`)
    /// rather than bound to a name of its own.
    fn inline_negation(&self, n: usize, context: Context) -> Option<usize> {
        let inline = match context {
            Context::Parameters => true,
            Context::Call => !self.is_static[n],
            Context::Prepare => false,
        };
        self.negation(n).filter(|_| inline)
    }

    /// The leaves (arguments, parameters) the values under the outputs read in a context.
    fn leaves_read(&self, outputs: &[usize], context: Context) -> HashSet<usize> {
        let mut stack: Vec<usize> = outputs.to_vec();
        let mut seen = HashSet::new();
        let mut leaves = HashSet::new();
        while let Some(n) = stack.pop() {
            if !seen.insert(n) {
                continue;
            }
            match &self.nodes[n] {
                Node::Op(_, args) if context == Context::Parameters || !self.is_static[n] => {
                    stack.extend(args)
                }
                Node::Argument(_) | Node::Parameter(_) => {
                    leaves.insert(n);
                }
                _ => {}
            }
        }
        leaves
    }

    /// How a value is referred to in a context.
    fn reference(&self, n: usize, context: Context) -> TokenStream {
        if let Some(x) = self.inline_negation(n, context) {
            let x = self.reference(x, context);
            return quote!((-#x));
        }
        match &self.nodes[n] {
            Node::Constant(c) => constant(*c, context),
            Node::Parameter(_) | Node::Op(..) | Node::Alias(..) if self.is_static[n] => {
                let name = format_ident!("{}", self.names[n]);
                match context {
                    Context::Call => quote!(pre.#name),
                    Context::Prepare | Context::Parameters => quote!(#name),
                }
            }
            _ => {
                let name = format_ident!("{}", self.names[n]);
                quote!(#name)
            }
        }
    }

    /// The right-hand side computing value `n` from its operands.
    fn expression(&self, n: usize, context: Context) -> TokenStream {
        let r = |id: usize| self.reference(id, context);
        let Node::Op(op, args) = &self.nodes[n] else {
            return r(n);
        };
        match op {
            Op::Add => {
                let mut plus = vec![];
                let mut minus = vec![];
                for &a in args {
                    match self.inline_negation(a, context) {
                        Some(x) => minus.push(r(x)),
                        None => plus.push(r(a)),
                    }
                }
                let first = if plus.is_empty() {
                    let m = minus.remove(0);
                    quote!(-#m)
                } else {
                    let p = plus.remove(0);
                    quote!(#p)
                };
                let plus = plus.into_iter().map(|p| quote!(+ #p));
                let minus = minus.into_iter().map(|m| quote!(- #m));
                quote!(#first #(#plus)* #(#minus)*)
            }
            Op::Mul => {
                let minus_one = args
                    .iter()
                    .position(|&a| matches!(self.nodes[a], Node::Constant(k) if k == -1.0));
                let factors: Vec<TokenStream> = args
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| Some(*i) != minus_one)
                    .map(|(_, &a)| r(a))
                    .collect();
                let mut it = factors.into_iter();
                let first = it.next().unwrap_or_else(|| quote!(T::c(1.0)));
                let product = it.fold(first, |acc, x| quote!(#acc * #x));
                if minus_one.is_some() {
                    quote!(-(#product))
                } else {
                    product
                }
            }
            Op::Pow(e) => {
                let b = r(args[0]);
                match *e {
                    -1 => quote!(#b.recip()),
                    2 => quote!(#b * #b),
                    3 => quote!(#b * #b * #b),
                    -2 => quote!((#b * #b).recip()),
                    e => {
                        let e = Literal::i32_unsuffixed(e as i32);
                        quote!(#b.powi(#e))
                    }
                }
            }
            Op::Sqrt => {
                let b = r(args[0]);
                quote!(#b.sqrt())
            }
            Op::Fun(name) => {
                let a = r(args[0]);
                let method = Ident::new(name, Span::call_site());
                quote!(#a.#method())
            }
        }
    }

    fn op_count(&self, n: usize) -> usize {
        match &self.nodes[n] {
            Node::Op(Op::Add | Op::Mul, a) => a.len().saturating_sub(1),
            Node::Op(..) => 1,
            _ => 0,
        }
    }
}

fn constant(c: f64, context: Context) -> TokenStream {
    let lit = Literal::f64_unsuffixed(c.abs());
    let value = if c < 0.0 { quote!(-#lit) } else { quote!(#lit) };
    match context {
        Context::Parameters => quote!((#value)),
        _ => quote!(T::c(#value)),
    }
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

/// A label as a Rust name, where it is one: `tip_deflection`; `d/dt tip_deflection` →
/// `rate_of_tip_deflection`.
fn binding_name(label: &str) -> Option<String> {
    let name = match label.strip_prefix("d/dt ") {
        Some(rest) => format!("rate_of_{rest}"),
        None => label.to_string(),
    };
    let is_name = name.starts_with(|c: char| c.is_ascii_lowercase())
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    // Not a keyword (`type`, `move`): those are not names.
    (is_name && syn::parse_str::<syn::Ident>(&name).is_ok()).then_some(name)
}

/// The symbols of the state a model's functions take: q, q̇, u, a, plus variables and steps,
/// each with its Rust name.
pub fn state_symbols(model: &Model) -> Vec<(Symbol, String)> {
    let mut out: Vec<(Symbol, String)> = vec![];
    out.extend(model.coordinates.iter().map(|c| (c.q, c.key.clone())));
    out.extend(
        model
            .coordinates
            .iter()
            .map(|c| (c.v, format!("d{}", c.key))),
    );
    out.extend(model.inputs.iter().map(|u| (u.symbol, u.key.clone())));
    out.extend((0..model.coordinates.len()).map(|j| (symbol!(&format!("a{j}")), format!("a{j}"))));
    for p in &model.plus_variables {
        out.push((p.symbol, p.symbol.get_stripped_name().to_string()));
    }
    for p in &model.plus_variables {
        out.push((p.step, p.step.get_stripped_name().to_string()));
    }
    out
}

/// The functions of the state inside an expression (sin β, cos β), each once.
fn state_functions(e: AtomView, state: &[Symbol], out: &mut Vec<Atom>) {
    match e {
        AtomView::Fun(f) => {
            let a = e.to_owned();
            if state.iter().any(|s| a.contains_symbol(*s)) {
                if !out.contains(&a) {
                    out.push(a);
                }
            } else {
                for x in f.iter() {
                    state_functions(x, state, out);
                }
            }
        }
        AtomView::Add(a) => a.iter().for_each(|x| state_functions(x, state, out)),
        AtomView::Mul(m) => m.iter().for_each(|x| state_functions(x, state, out)),
        AtomView::Pow(p) => {
            let (b, x) = p.get_base_exp();
            state_functions(b, state, out);
            state_functions(x, state, out);
        }
        _ => {}
    }
}

/// A coefficient (an expression of the parameters) as one fraction in lowest terms, with
/// numerator and denominator expanded: one written form for every way of arriving at it.
pub fn canonical(c: &Atom) -> Atom {
    if matches!(c.as_view(), AtomView::Num(_) | AtomView::Var(_)) {
        return c.clone();
    }
    c.together().cancel()
}

/// The coefficients κ of a model: expressions of the parameters alone, each computed once
/// per launch, by which the state monomials of every function are multiplied. Each is named
/// by where it is used (the function's output and the monomial), so that a model change that
/// alters a coefficient's value rewrites its line in `Prepared::new`, not the code that reads
/// it.
pub struct Coefficients {
    state: Vec<Symbol>,
    /// The κ expressions (shorthands expanded).
    pub values: Vec<Atom>,
    /// Their Rust names (`k_<hash of the place>`).
    pub names: Vec<String>,
    index: HashMap<String, usize>,
    /// The symbol standing for each κ in the per-call expressions.
    pub symbols: Vec<Symbol>,
}

impl Coefficients {
    /// No coefficients yet; the state is the model's and the intermediates' symbols.
    pub fn new(model: &Model, intermediates: &[Intermediate]) -> Coefficients {
        let mut state: Vec<Symbol> = state_symbols(model).into_iter().map(|(s, _)| s).collect();
        state.extend(model.auxiliaries.iter().map(|a| a.symbol));
        state.extend(intermediates.iter().map(|i| i.symbol));
        Coefficients {
            state,
            values: vec![],
            names: vec![],
            index: HashMap::new(),
            symbols: vec![],
        }
    }

    /// `e` as (monomial of the state, coefficient of the parameters) pairs.
    pub fn terms(&self, model: &Model, e: &Atom) -> Result<Vec<(Atom, Atom)>, String> {
        let e = model.expand_shorthands(e).expand();
        let mut atoms: Vec<Atom> = self
            .state
            .iter()
            .filter(|s| e.contains_symbol(**s))
            .map(|s| Atom::var(*s))
            .collect();
        let mut functions = vec![];
        state_functions(e.as_view(), &self.state, &mut functions);
        atoms.extend(functions);
        if atoms.is_empty() {
            return Ok(if e == Atom::num(0) {
                vec![]
            } else {
                vec![(Atom::num(1), e)]
            });
        }
        // Each coefficient in one canonical form (a single fraction in lowest terms): the
        // same rational function of the parameters can come out of the expansion as
        // different sums of fractions, and the emitted code must not depend on which.
        let terms: Vec<(Atom, Atom)> = e
            .coefficient_list::<u8>(&atoms)
            .into_iter()
            .map(|(m, c)| (m, canonical(&c)))
            .collect();
        for (_, c) in &terms {
            if self.state.iter().any(|s| c.contains_symbol(*s)) {
                return Err(format!("a coefficient holds the state: {c}"));
            }
        }
        Ok(terms)
    }

    /// The symbol of the coefficient of `monomial` at `place`.
    fn kappa(&mut self, place: &str, monomial: &Atom, c: &Atom) -> Atom {
        let key = format!("{place}|{monomial}");
        let k = match self.index.get(&key) {
            Some(&k) => k,
            None => {
                let k = self.values.len();
                let hex = format!("{:016x}", fnv(&key));
                let name = format!("k_{}", &hex[..NAME_DIGITS]);
                self.values.push(c.clone());
                self.symbols
                    .push(symbol!(&format!("launcher_kappa_{}", &hex[..NAME_DIGITS])));
                self.names.push(name);
                self.index.insert(key, k);
                k
            }
        };
        Atom::var(self.symbols[k])
    }

    /// `e`, used at `place` (a function's output), rewritten as Σ κ m over state monomials m.
    pub fn separate(&mut self, model: &Model, place: &str, e: &Atom) -> Result<Atom, String> {
        let mut out = Atom::num(0);
        for (monomial, c) in self.terms(model, e)? {
            if let AtomView::Num(_) = c.as_view() {
                out += c * monomial;
            } else {
                out += self.kappa(place, &monomial, &c) * monomial;
            }
        }
        Ok(out)
    }
}

/// ∂e/∂p for every parameter p, through the coefficients: for e = Σ κ_k(p) m_k(state),
/// ∂e/∂p = Σ ∂κ_k/∂p m_k + κ_k ∂m_k/∂p, so only the small parameter expressions and the
/// monomials are differentiated; a monomial moves with p where it holds p (inside a state
/// function) and through its auxiliaries and plus variables (`motions`, from
/// `Model::declare_parameter_motions`).
pub fn parameter_derivatives(
    model: &Model,
    motions: &[crate::model::Motion],
    e: &Atom,
) -> Result<Vec<Atom>, String> {
    let coefficients = Coefficients::new(model, &[]);
    let terms = coefficients.terms(model, e)?;
    motions
        .iter()
        .map(|motion| {
            let mut acc = Atom::num(0);
            let mut implicit = false;
            for (m, c) in &terms {
                acc += c.derivative(motion.parameter).expand() * m;
                // A state function can hold the parameter itself (sin(ξ1 − α), α the
                // elevation): its explicit dependence.
                if m.contains_symbol(motion.parameter) {
                    acc += c * m.derivative(motion.parameter);
                    implicit = true;
                }
                if motion.auxiliaries.is_empty() && motion.plus.is_empty() {
                    continue;
                }
                let moved = model.implicit_parameter_partial(m, motion)?;
                if moved != Atom::num(0) {
                    acc += c * moved;
                    implicit = true;
                }
            }
            Ok(if implicit {
                model.simplify_steps(&acc)
            } else {
                acc
            })
        })
        .collect()
}

/// A model's functions emitted over one graph: their code and the hoisted values they read.
pub struct Emission {
    /// Each function's code and cost.
    pub functions: Vec<Emitted>,
    /// `Prepared` (parameters by name and hoisted values) with its constructor.
    pub prepared: TokenStream,
}

/// Emit every function of a model: separate the state functions into coefficients and
/// monomials, evaluate the coefficients once per launch, and emit each function, the
/// intermediates its expressions read evaluated before them.
pub fn emit_functions(
    model: &Model,
    intermediates: &[Intermediate],
    functions: &[Function],
) -> Result<Emission, String> {
    let mut graph = Graph::new(model);
    let mut coefficients = Coefficients::new(model, intermediates);
    let state = state_symbols(model);
    let params: Vec<(Atom, Leaf)> = model
        .parameters
        .iter()
        .enumerate()
        .map(|(i, p)| (Atom::var(p.symbol), Leaf::Parameter(i)))
        .collect();
    // The per-call functions' expressions as Σ r κ m.
    let mut separated: Vec<Vec<Atom>> = vec![];
    for f in functions {
        let exprs = if f.arguments == Arguments::Parameters {
            f.outputs
                .iter()
                .map(|(_, e)| model.expand_shorthands(e))
                .collect()
        } else {
            f.outputs
                .iter()
                .map(|(label, e)| coefficients.separate(model, &format!("{}/{label}", f.name), e))
                .collect::<Result<Vec<_>, _>>()?
        };
        if std::env::var_os("LAUNCHER_DERIVE_VERBOSE").is_some() {
            let terms: Vec<usize> = f
                .outputs
                .iter()
                .map(|(_, e)| coefficients.terms(model, e).map(|t| t.len()).unwrap_or(0))
                .collect();
            eprintln!(
                "  {}: {} state monomials {:?}",
                f.name,
                terms.iter().sum::<usize>(),
                &terms
            );
        }
        separated.push(exprs);
    }
    // The auxiliary functions' values, from the arguments.
    let auxiliaries = model
        .auxiliaries
        .iter()
        .map(|a| {
            let place = format!("auxiliary/{}", a.symbol.get_stripped_name());
            coefficients.separate(model, &place, &a.definition)
        })
        .collect::<Result<Vec<_>, _>>()?;
    // The intermediates, by levels: each after the ones its definition reads.
    let mut levels: Vec<usize> = vec![];
    for (k, im) in intermediates.iter().enumerate() {
        let level = intermediates[..k]
            .iter()
            .zip(&levels)
            .filter(|(earlier, _)| im.definition.contains_symbol(earlier.symbol))
            .map(|(_, l)| l + 1)
            .max()
            .unwrap_or(0);
        levels.push(level);
    }
    let intermediate_values = intermediates
        .iter()
        .map(|im| {
            let place = format!("intermediate/{}", im.symbol.get_stripped_name());
            coefficients.separate(model, &place, &im.definition)
        })
        .collect::<Result<Vec<_>, _>>()?;
    if std::env::var_os("LAUNCHER_DERIVE_VERBOSE").is_some() && !intermediates.is_empty() {
        let terms = |e: &Atom| coefficients.terms(model, e).map_or(0, |t| t.len());
        let mut by_kind: BTreeMap<&str, (usize, usize)> = BTreeMap::new();
        for im in intermediates {
            let name = im.symbol.get_stripped_name();
            let kind = by_kind
                .entry(name.split('_').next().unwrap_or(name))
                .or_default();
            kind.0 += 1;
            kind.1 += terms(&im.definition);
        }
        eprintln!("  intermediates (count, state monomials): {by_kind:?}");
    }
    // The coefficients, once per launch, in one evaluator, each under its name.
    let (kappa_values, _) = graph.add_evaluator("coefficients", &coefficients.values, &params)?;
    let kappa_values = coefficients
        .names
        .iter()
        .zip(kappa_values)
        .map(|(name, v)| graph.intern(Node::Alias(name.clone(), v)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut call_inputs = params.clone();
    call_inputs.extend(
        state
            .iter()
            .map(|(s, name)| (Atom::var(*s), Leaf::Argument(name.clone()))),
    );
    call_inputs.extend(
        coefficients
            .symbols
            .iter()
            .zip(&kappa_values)
            .map(|(s, &v)| (Atom::var(*s), Leaf::Value(v))),
    );
    let (aux_values, _) = graph.add_evaluator("auxiliaries", &auxiliaries, &call_inputs)?;
    call_inputs.extend(
        model
            .auxiliaries
            .iter()
            .zip(&aux_values)
            .map(|(a, &v)| (Atom::var(a.symbol), Leaf::Value(v))),
    );
    for level in 0..levels.iter().max().map_or(0, |l| l + 1) {
        let members: Vec<usize> = (0..intermediates.len())
            .filter(|&k| levels[k] == level)
            .collect();
        let exprs: Vec<Atom> = members
            .iter()
            .map(|&k| intermediate_values[k].clone())
            .collect();
        let (values, _) =
            graph.add_evaluator(&format!("intermediates {level}"), &exprs, &call_inputs)?;
        call_inputs.extend(
            members
                .iter()
                .zip(values)
                .map(|(&k, v)| (Atom::var(intermediates[k].symbol), Leaf::Value(v))),
        );
    }
    let mut hoisted = HashSet::new();
    let mut emitted = vec![];
    for (f, exprs) in functions.iter().zip(&separated) {
        let tree = f
            .outputs
            .iter()
            .map(|(_, e)| tree_ops(model.expand_shorthands(e).as_view()))
            .sum();
        let inputs = if f.arguments == Arguments::Parameters {
            &params
        } else {
            &call_inputs
        };
        let (outputs, listing) = graph.add_evaluator(&f.name, exprs, inputs)?;
        emitted.push(render_function(
            model,
            &graph,
            &mut hoisted,
            f,
            &outputs,
            listing,
            tree,
        )?);
    }
    let (names, body) = graph.prepare(&hoisted);
    let keys: Vec<_> = model
        .parameters
        .iter()
        .map(|p| format_ident!("{}", p.key))
        .collect();
    let indices = (0..keys.len()).map(Literal::usize_unsuffixed);
    let doc = format!(
        "Everything that depends on the parameters only: the parameters by name and {} values computed once per launch.",
        names.len()
    );
    let described = model
        .parameters
        .iter()
        .map(|p| format!("{} [{}].", p.description, p.unit));
    let count = Literal::usize_unsuffixed(keys.len() + names.len());
    // Clone, Copy and Debug by hand: derived, they would go field by field (thousands of
    // fields in the larger models), which costs compile time for nothing.
    let prepared = quote! {
        #[doc = #doc]
        pub struct Prepared<T> {
            #(#[doc = #described] pub #keys: T,)*
            #(pub #names: T,)*
        }

        impl<T: Copy> Clone for Prepared<T> {
            fn clone(&self) -> Self {
                *self
            }
        }

        impl<T: Copy> Copy for Prepared<T> {}

        impl<T> std::fmt::Debug for Prepared<T> {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "Prepared {{ {} values }}", #count)
            }
        }

        impl<T: Real> Prepared<T> {
            /// Evaluate the parameter-only values, from the parameters in the order of `INFO`.
            pub fn new(p: &[T]) -> Self {
                #(let #keys = p[#indices];)*
                #(#body)*
                Prepared { #(#keys,)* #(#names,)* }
            }
        }
    };
    Ok(Emission {
        functions: emitted,
        prepared,
    })
}

/// The code of one function from its output values.
fn render_function(
    model: &Model,
    graph: &Graph,
    hoisted: &mut HashSet<usize>,
    f: &Function,
    outputs: &[usize],
    listing: String,
    tree: usize,
) -> Result<Emitted, String> {
    let context = match f.arguments {
        Arguments::Parameters => Context::Parameters,
        _ => Context::Call,
    };
    // Per call: the non-hoisted values in dependency order, output by output.
    let keep_local = |g: &Graph, n: usize| -> bool {
        matches!(g.nodes[n], Node::Op(..)) && (context == Context::Parameters || !g.is_static[n])
    };
    let mut order = vec![];
    let mut seen = HashSet::new();
    for &o in outputs {
        graph.post_order(o, &mut seen, &mut order, &keep_local);
    }
    // Negations are written inline where they are used.
    order.retain(|&n| graph.inline_negation(n, context).is_none());
    let mut cost = Cost {
        tree_ops: tree,
        ..Cost::default()
    };
    if context == Context::Call {
        // The hoisted values this function reads, and what they cost once per launch.
        let is_hoisted = |g: &Graph, n: usize| {
            g.is_static[n] && matches!(g.nodes[n], Node::Op(..) | Node::Alias(..))
        };
        let mut roots = vec![];
        let mut seen_root = HashSet::new();
        let mut stack: Vec<usize> = outputs.to_vec();
        while let Some(n) = stack.pop() {
            if !seen_root.insert(n) {
                continue;
            }
            if is_hoisted(graph, n) {
                roots.push(n);
            } else if let Node::Op(_, args) = &graph.nodes[n] {
                stack.extend(args);
            }
        }
        let mut below = vec![];
        let mut seen_below = HashSet::new();
        for &s in &roots {
            hoisted.insert(s);
            graph.post_order(s, &mut seen_below, &mut below, &is_hoisted);
        }
        cost.per_launch_ops = below.iter().map(|&n| graph.op_count(n)).sum();
    }
    cost.per_call_ops = order.iter().map(|&n| graph.op_count(n)).sum();
    cost.optimised_ops = cost.per_call_ops + cost.per_launch_ops;

    // sin and cos of the same argument as one `sin_cos`.
    let mut trig: BTreeMap<usize, [Option<usize>; 2]> = BTreeMap::new();
    for &n in &order {
        if let Node::Op(Op::Fun(name), args) = &graph.nodes[n] {
            let slot = match name.as_str() {
                "sin" => 0,
                "cos" => 1,
                _ => continue,
            };
            trig.entry(args[0]).or_default()[slot] = Some(n);
        }
    }
    let pairs: HashMap<usize, (usize, usize, usize)> = trig
        .iter()
        .filter_map(|(&x, p)| match p {
            [Some(s), Some(c)] => Some((x, *s, *c)),
            _ => None,
        })
        .flat_map(|(x, s, c)| [(s, (x, s, c)), (c, (x, s, c))])
        .collect();
    let mut body = vec![];
    let mut done = HashSet::new();
    for &n in &order {
        if !done.insert(n) {
            continue;
        }
        if let Some(&(x, s, c)) = pairs.get(&n) {
            done.insert(s);
            done.insert(c);
            let (s, c) = (
                format_ident!("{}", graph.names[s]),
                format_ident!("{}", graph.names[c]),
            );
            let x = graph.reference(x, context);
            body.push(quote!(let (#s, #c) = #x.sin_cos();));
            continue;
        }
        let name = format_ident!("{}", graph.names[n]);
        let e = graph.expression(n, context);
        body.push(quote!(let #name = #e;));
    }
    // The results by name where the label is one, so that the code reads as the model is
    // stated (`let tip_deflection = …`); the rest by index, as the doc lists them.
    let reserved: HashSet<String> = state_symbols(model)
        .into_iter()
        .map(|(_, name)| name)
        .chain(model.parameters.iter().map(|p| p.key.clone()))
        .chain(["pre", "q", "v", "u", "a", "p"].map(String::from))
        .collect();
    let mut named = HashSet::new();
    let mut bound = vec![];
    let results: Vec<TokenStream> = f
        .outputs
        .iter()
        .zip(outputs)
        .map(|((label, _), &o)| {
            let reference = graph.reference(o, context);
            let name = binding_name(label).filter(|n| {
                context != Context::Parameters
                    && !reserved.contains(n)
                    && !n.starts_with("t_")
                    && !n.starts_with("k_")
                    && named.insert(n.clone())
            });
            match name {
                Some(n) => {
                    let ident = format_ident!("{n}");
                    bound.push(quote!(let #ident = #reference;));
                    quote!(#ident)
                }
                None => reference,
            }
        })
        .collect();

    // The arguments this function reads, bound by name.
    let leaves = graph.leaves_read(outputs, context);
    let mut prologue = vec![];
    let n = model.coordinates.len();
    let nu = model.inputs.len();
    for (j, (_, name)) in state_symbols(model).iter().enumerate() {
        let read = leaves
            .iter()
            .any(|&a| matches!(&graph.nodes[a], Node::Argument(x) if x == name));
        if !read {
            continue;
        }
        let ident = format_ident!("{name}");
        let index = |k: usize| Literal::usize_unsuffixed(k);
        let source = if j < n {
            let i = index(j);
            quote!(q[#i])
        } else if j < 2 * n {
            let i = index(j - n);
            quote!(v[#i])
        } else if j < 2 * n + nu {
            let i = index(j - 2 * n);
            quote!(u[#i])
        } else if j < 3 * n + nu {
            let i = index(j - 2 * n - nu);
            quote!(a[#i])
        } else {
            let k = j - 3 * n - nu;
            let n_plus = model.plus_variables.len();
            let p = &model.plus_variables[k % n_plus];
            let i = model
                .coordinates
                .iter()
                .position(|c| c.q == p.coordinate)
                .ok_or("plus variable of an unknown coordinate")?;
            let i = index(i);
            let offset = offset_tokens(model, &p.offset)?;
            if k < n_plus {
                quote!((q[#i] - #offset).max(T::c(0.0)))
            } else {
                quote!((q[#i] - #offset).step())
            }
        };
        prologue.push(quote!(let #ident = #source;));
    }
    if context == Context::Parameters {
        for (k, key) in model.parameters.iter().map(|p| &p.key).enumerate() {
            let used = leaves
                .iter()
                .any(|&m| matches!(graph.nodes[m], Node::Parameter(i) if i == k));
            if used {
                let ident = format_ident!("{key}");
                let i = Literal::usize_unsuffixed(k);
                prologue.push(quote!(let #ident = p[#i];));
            }
        }
    }

    let name = format_ident!("{}", f.name);
    let n_out = Literal::usize_unsuffixed(outputs.len());
    let mut doc = vec![
        f.doc.clone(),
        String::new(),
        "Outputs, by index:".to_string(),
    ];
    for (i, (label, _)) in f.outputs.iter().enumerate() {
        doc.push(format!("- `{i}`: {label}"));
    }
    doc.push(String::new());
    doc.push(match context {
        Context::Parameters => format!("Total ops: {}.", cost.per_call_ops),
        _ => format!(
            "Total ops: {} per call ({} hoisted to `Prepared::new`; {} in the expression trees before elimination).",
            cost.per_call_ops, cost.per_launch_ops, cost.tree_ops
        ),
    });
    let doc = doc.iter().map(|d| quote!(#[doc = #d]));
    let function = match f.arguments {
        Arguments::Parameters => quote! {
            #(#doc)*
            pub fn #name(p: &[f64; NP]) -> [f64; #n_out] {
                #(#prologue)*
                #(#body)*
                #(#bound)*
                [#(#results),*]
            }
        },
        // Not `#[inline(always)]`: each function is compiled once per scalar type, not once
        // per call site, which halves the runtime's build; a call costs nothing next to a body
        // of hundreds of operations (measured: the same launches per second).
        Arguments::State => quote! {
            #(#doc)*
            pub fn #name<T: Real>(pre: &Prepared<T>, q: &[T; N], v: &[T; N], u: &[T; NU]) -> [T; #n_out] {
                #(#prologue)*
                #(#body)*
                #(#bound)*
                [#(#results),*]
            }
        },
        Arguments::StateAndAccelerations => quote! {
            #(#doc)*
            pub fn #name<T: Real>(pre: &Prepared<T>, q: &[T; N], v: &[T; N], u: &[T; NU], a: &[T; N]) -> [T; #n_out] {
                #(#prologue)*
                #(#body)*
                #(#bound)*
                [#(#results),*]
            }
        },
    };
    Ok(Emitted {
        name: f.name.clone(),
        outputs: outputs.len(),
        function,
        cost,
        instructions: listing,
    })
}

/// A plus variable's offset as code: a parameter, or a sum of parameters with rational
/// coefficients (a station at a fixed fraction between two points of a body) and a constant.
fn offset_tokens(model: &Model, offset: &Atom) -> Result<TokenStream, String> {
    let refuse = || {
        format!("a plus variable's offset must be a parameter or a rational combination of parameters, not {offset}")
    };
    let offset = model.expand_shorthands(offset).expand();
    if let Some(p) = model
        .parameters
        .iter()
        .find(|p| Atom::var(p.symbol) == offset)
    {
        let key = format_ident!("{}", p.key);
        return Ok(quote!(pre.#key));
    }
    let mut constant = offset.clone();
    let mut terms = vec![];
    for p in &model.parameters {
        let c = offset.derivative(p.symbol);
        if c.is_zero() {
            continue;
        }
        let c = rational(&c).ok_or_else(refuse)?;
        let key = format_ident!("{}", p.key);
        let c = constant_tokens(c);
        terms.push(quote!(pre.#key * #c));
        constant = constant.replace(Atom::var(p.symbol)).with(Atom::num(0));
    }
    let c0 = rational(&constant).ok_or_else(refuse)?;
    if c0 != 0.0 || terms.is_empty() {
        let c0 = constant_tokens(c0);
        terms.push(c0);
    }
    Ok(quote!((#(#terms)+*)))
}

/// A rational number's value, if `e` is one.
fn rational(e: &Atom) -> Option<f64> {
    let AtomView::Num(_) = e.as_view() else {
        return None;
    };
    let text = e.to_string();
    match text.split_once('/') {
        Some((n, d)) => Some(n.parse::<f64>().ok()? / d.parse::<f64>().ok()?),
        None => text.parse().ok(),
    }
}

/// A constant of the generic scalar.
fn constant_tokens(c: f64) -> TokenStream {
    constant(c, Context::Call)
}
