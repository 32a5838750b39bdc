//! How a mechanical model is stated: generalised coordinates, named parameters with their
//! units, defaults and admissible ranges, time-varying inputs, points in the plane, energy
//! terms, a Rayleigh dissipation function, generalised forces and named outputs.
//!
//! Nothing here knows about launchers: a model file in `models/` fills a [`Model`] and the
//! Lagrange engine (`lagrange.rs`) turns it into equations of motion.

use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::symbol;

/// A generalised coordinate q_i with its velocity symbol q̇_i.
#[derive(Clone)]
pub struct Coordinate {
    /// Identifier used in generated code and listings (`xi0`).
    pub key: String,
    /// LaTeX notation (`\xi_0`).
    pub latex: String,
    /// What the coordinate is.
    pub description: String,
    /// Its unit (`m`, `rad`).
    pub unit: String,
    /// The symbol of the coordinate.
    pub q: Symbol,
    /// The symbol of its time derivative, treated as independent of `q`.
    pub v: Symbol,
    /// The largest |q| for which the model's small-motion assumptions hold, as an expression
    /// of the parameters; `None` when the coordinate is not small (a travel).
    pub small_motion: Option<Atom>,
}

/// A bound of a parameter's admissible range.
#[derive(Clone, Debug, PartialEq)]
pub enum Bound {
    /// No bound.
    None,
    /// The value must be above (or below) this number, excluded.
    Exclusive(f64),
    /// The value must be at least (or at most) this number.
    Inclusive(f64),
    /// The value must be below (or above) another parameter's value, excluded.
    Key(String),
}

/// Where a parameter's value comes from when the user does not give one.
#[derive(Clone)]
pub enum DefaultValue {
    /// A number (the reference design).
    Value(f64),
    /// An expression of other parameters, evaluated after they are known.
    Derived(Atom),
}

/// A parameter the runtime supplies once per launch.
#[derive(Clone)]
pub struct Parameter {
    /// Field name in the generated code, and the key users set.
    pub key: String,
    /// The symbol used in the derived expressions.
    pub symbol: Symbol,
    /// LaTeX notation.
    pub latex: String,
    /// Meaning.
    pub description: String,
    /// Unit (`kg`, `N/m`, `-` for none).
    pub unit: String,
    /// The reference value, or how it is derived.
    pub default: DefaultValue,
    /// Whether the default is an assumption (the source gives no value).
    pub assumed: bool,
    /// Lower bound of the admissible range.
    pub min: Bound,
    /// Upper bound of the admissible range.
    pub max: Bound,
    /// The range a real launcher's value lies in (values far outside are warned of).
    pub plausible: Option<(f64, f64)>,
}

/// A shorthand symbol standing for an expression of parameters (a weight `G1 = m1 g`).
/// Listings keep the shorthand; the emitter substitutes its definition.
#[derive(Clone)]
pub struct Shorthand {
    /// The symbol.
    pub symbol: Symbol,
    /// LaTeX notation.
    pub latex: String,
    /// Its definition in terms of parameters and earlier shorthands.
    pub definition: Atom,
    /// Meaning.
    pub description: String,
}

/// A time-varying quantity the runtime supplies at every evaluation (a force, a switch).
#[derive(Clone)]
pub struct Input {
    /// Identifier in generated code.
    pub key: String,
    /// The symbol.
    pub symbol: Symbol,
    /// LaTeX notation.
    pub latex: String,
    /// Meaning and unit.
    pub description: String,
    /// Its value when the runtime does not set it.
    pub default: f64,
}

/// u = max(0, q − offset): the positive part of a coordinate past a point, for shape
/// functions that are polynomials on each side of it (a beam over a support). Energies may
/// hold u^k; the engine differentiates through u with ∂u/∂q = h, the step h = [q > offset]
/// (a symbol of its own, whose derivative, a Dirac pulse at one point, no emitted quantity
/// needs), and simplifies u^k h = u^k (k ≥ 1), h² = h.
#[derive(Clone)]
pub struct PlusVariable {
    /// The symbol standing for u.
    pub symbol: Symbol,
    /// The symbol standing for the step h = [q > offset].
    pub step: Symbol,
    /// The coordinate it follows.
    pub coordinate: Symbol,
    /// The point past which it is positive, an expression of parameters.
    pub offset: Atom,
}

/// A function of one coordinate stood for by a symbol of its own (the ramp's shape functions
/// at the rocket's position), so that expressions stay products of a few such symbols
/// instead of expanded polynomials. Its derivative is an expression of other symbols (the
/// next function of a chain); the derivation checks it against the definition.
#[derive(Clone)]
pub struct Auxiliary {
    /// The symbol standing for the function's value.
    pub symbol: Symbol,
    /// The coordinate it is a function of.
    pub coordinate: Symbol,
    /// Its value, an expression of the coordinate, the parameters and plus variables.
    pub definition: Atom,
    /// Its derivative along the coordinate, an expression that may hold other auxiliaries;
    /// `None` where no derived quantity needs it (differentiating it is then refused).
    pub derivative: Option<Atom>,
    /// What it is.
    pub description: String,
}

/// How the symbols standing for functions of the parameters move with one parameter
/// (`Model::parameter_motions`).
pub struct Motion {
    /// The parameter.
    pub parameter: Symbol,
    /// Each auxiliary that moves, with its derivative.
    pub auxiliaries: Vec<(Symbol, Atom)>,
    /// Each plus variable whose offset moves: u, its step h, and ∂u/∂p.
    pub plus: Vec<(Symbol, Symbol, Atom)>,
}

/// One labelled term of an energy, of a dissipation function or of an output.
#[derive(Clone)]
pub struct Term {
    /// Name of the term (`Ep1`).
    pub label: String,
    /// Where it comes from (`paper (6)`).
    pub source: String,
    /// What it represents.
    pub description: String,
    /// The expression.
    pub expr: Atom,
}

/// A named output of the state, with its unit.
#[derive(Clone)]
pub struct Output {
    /// The term (its label is the output's key).
    pub term: Term,
    /// Unit.
    pub unit: String,
}

/// A quantity along a body (a beam's bending moment), sampled at stations: each station's
/// position, an expression of the parameters, and its value, an expression of the state and
/// the accelerations (which may read the named quantities, `Model::name`).
#[derive(Clone)]
pub struct Field {
    /// Its key (`ramp_bending_moment`).
    pub key: String,
    /// Unit of its values.
    pub unit: String,
    /// Unit of the positions.
    pub position_unit: String,
    /// Where it comes from.
    pub source: String,
    /// What it is.
    pub description: String,
    /// (position, value) of each station, in order along the body.
    pub stations: Vec<(Atom, Atom)>,
}

/// A force applied at a point; it contributes Q_i = F · ∂R/∂q_i (virtual work).
#[derive(Clone)]
pub struct PointForce {
    /// Name of the force.
    pub label: String,
    /// Where it comes from.
    pub source: String,
    /// What it represents.
    pub description: String,
    /// The force vector's components.
    pub force: Vec<Atom>,
    /// The components of the position of its point of application (as many as the force's).
    pub point: Vec<Atom>,
    /// For a point of a deformable body: the symbols of its material coordinate, held fixed
    /// while the virtual displacement is taken, then set to these values (a contact point
    /// that moves over the body, such as the ramp under the rocket).
    pub material: Vec<(Symbol, Atom)>,
}

/// Masses carried by points r_i(q) of a body, stated as a term of the kinetic energy
/// T = ½ Σ_ij W_ij ṙ_i·ṙ_j (a point mass: one point and W = m; a deformable body: the vectors
/// of a basis of its deflected shape and the weights W_ij = ∫ρ g_i g_j of its functions).
/// Stated so, their share of f comes in Kane's form −Σ_i J_iᵀ Σ_j W_ij h_j, with
/// J_i = ∂r_i/∂q and the convective accelerations h_j = Σ_kl ∂²r_j/∂q_k∂q_l q̇_k q̇_l named
/// once (`Intermediate`), and their share of M as Σ_ij W_ij J_iᵀJ_j: the same equations as
/// d/dt ∂T/∂q̇ − ∂T/∂q, without the expanded products of two velocities that make a
/// fast-moving point's terms long.
#[derive(Clone)]
pub struct CarriedMasses {
    /// The index of its term in `Model::kinetic`.
    pub term: usize,
    /// The points' components, point by point (plane or space).
    pub points: Vec<Vec<Atom>>,
    /// W_ij, symmetric, a row per point.
    pub weights: Vec<Vec<Atom>>,
}

/// A quantity of the state that the derivation names once and the equations read by its
/// symbol (a carried point's Jacobian or convective acceleration), evaluated before them.
#[derive(Clone)]
pub struct Intermediate {
    /// The symbol standing for it.
    pub symbol: Symbol,
    /// Its value: an expression of the state, the parameters, the plus variables, the
    /// auxiliary functions and earlier intermediates.
    pub definition: Atom,
    /// What it is.
    pub description: String,
}

/// Two expressions claimed equal (two regimes of a piecewise term); the engine decides.
#[derive(Clone)]
pub struct Coincidence {
    /// What is compared.
    pub label: String,
    /// The first form and the condition under which it holds.
    pub first: (String, Atom),
    /// The second form and its condition.
    pub second: (String, Atom),
}

/// The symbol a_j of the j-th coordinate's acceleration.
pub fn acceleration_symbol(j: usize) -> Symbol {
    symbol!(&format!("a{j}"))
}

/// A point or vector in the plane of motion.
#[derive(Clone)]
pub struct Vec2 {
    /// Horizontal component.
    pub x: Atom,
    /// Vertical component.
    pub z: Atom,
}

impl Vec2 {
    /// A vector from its components.
    pub fn new(x: Atom, z: Atom) -> Self {
        Vec2 { x, z }
    }
    /// The sum of two vectors.
    pub fn plus(&self, other: &Vec2) -> Vec2 {
        Vec2::new(&self.x + &other.x, &self.z + &other.z)
    }
    /// The vector scaled by an expression.
    pub fn scaled(&self, k: &Atom) -> Vec2 {
        Vec2::new(&self.x * k, &self.z * k)
    }
    /// The scalar product.
    pub fn dot(&self, other: &Vec2) -> Atom {
        &self.x * &other.x + &self.z * &other.z
    }
    /// The difference of two vectors.
    pub fn minus(&self, other: &Vec2) -> Vec2 {
        Vec2::new(&self.x - &other.x, &self.z - &other.z)
    }
    /// The plane cross product x1 z2 − z1 x2 (a moment, counter-clockwise in x–z positive).
    pub fn cross(&self, other: &Vec2) -> Atom {
        &self.x * &other.z - &self.z * &other.x
    }
}

/// A point or vector in space: x, y horizontal, z vertical.
#[derive(Clone)]
pub struct Vec3 {
    pub x: Atom,
    pub y: Atom,
    pub z: Atom,
}

impl Vec3 {
    /// A vector from its components.
    pub fn new(x: Atom, y: Atom, z: Atom) -> Self {
        Vec3 { x, y, z }
    }
    /// The sum of two vectors.
    pub fn plus(&self, other: &Vec3) -> Vec3 {
        Vec3::new(&self.x + &other.x, &self.y + &other.y, &self.z + &other.z)
    }
    /// The difference of two vectors.
    pub fn minus(&self, other: &Vec3) -> Vec3 {
        Vec3::new(&self.x - &other.x, &self.y - &other.y, &self.z - &other.z)
    }
    /// The vector scaled by an expression.
    pub fn scaled(&self, k: &Atom) -> Vec3 {
        Vec3::new(&self.x * k, &self.y * k, &self.z * k)
    }
    /// The scalar product.
    pub fn dot(&self, other: &Vec3) -> Atom {
        &self.x * &other.x + &self.y * &other.y + &self.z * &other.z
    }
    /// The vector product.
    pub fn cross(&self, o: &Vec3) -> Vec3 {
        Vec3::new(
            &self.y * &o.z - &self.z * &o.y,
            &self.z * &o.x - &self.x * &o.z,
            &self.x * &o.y - &self.y * &o.x,
        )
    }
}

/// The components of a point or a vector, plane or space, for the virtual work of a force.
pub trait Components {
    /// The components, in a fixed order.
    fn components(&self) -> Vec<Atom>;
}

impl Components for Vec2 {
    fn components(&self) -> Vec<Atom> {
        vec![self.x.clone(), self.z.clone()]
    }
}

impl Components for Vec3 {
    fn components(&self) -> Vec<Atom> {
        vec![self.x.clone(), self.y.clone(), self.z.clone()]
    }
}

/// A complete model statement.
pub struct Model {
    /// Module name of the generated code (`paper`), also the name users select.
    pub name: String,
    /// The family it belongs to (`complete` for every ramp-mode count of that model).
    pub family: String,
    /// The variant within its family (the number of ramp shape functions), 1 if none.
    pub variant: usize,
    /// One-line title for listings.
    pub title: String,
    /// The model file it is stated in, relative to the workspace root.
    pub source_file: String,
    /// Generalised coordinates, in order.
    pub coordinates: Vec<Coordinate>,
    /// Parameters supplied once per launch.
    pub parameters: Vec<Parameter>,
    /// Shorthands for parameter expressions.
    pub shorthands: Vec<Shorthand>,
    /// Time-varying inputs.
    pub inputs: Vec<Input>,
    /// Positive parts of coordinates used by piecewise shape functions.
    pub plus_variables: Vec<PlusVariable>,
    /// Functions of one coordinate stood for by symbols, in declaration order.
    pub auxiliaries: Vec<Auxiliary>,
    /// Terms of the kinetic energy.
    pub kinetic: Vec<Term>,
    /// The kinetic terms stated as masses carried by points (their share of f in Kane's form).
    pub carried: Vec<CarriedMasses>,
    /// Quantities named once for the quantities of the accelerations, in declaration order
    /// (values only: nothing the engine differentiates may hold them).
    pub named: Vec<Intermediate>,
    /// Terms of the potential energy.
    pub potential: Vec<Term>,
    /// Terms of the Rayleigh dissipation function D(q, q̇), quadratic in q̇.
    pub dissipation: Vec<Term>,
    /// Non-conservative point forces.
    pub forces: Vec<PointForce>,
    /// Named outputs of the state (criteria, positions).
    pub outputs: Vec<Output>,
    /// Named quantities of the state and its rates (loads: a dashpot's force reads q̇), whose
    /// rates read the accelerations q̈.
    pub observed: Vec<Output>,
    /// Named quantities that read the accelerations q̈ as well (a reaction from a body's
    /// momentum balance, an acceleration): values only, neither rates nor Jacobians.
    pub accelerated: Vec<Output>,
    /// Quantities along a body, sampled at stations.
    pub fields: Vec<Field>,
    /// Claims of equal forms to establish symbolically.
    pub coincidences: Vec<Coincidence>,
    /// Whether to derive the Jacobians of the residual for sensitivities (they are most of
    /// the emitted code; a model used only between launches does without).
    pub sensitivities: bool,
    /// How the parameter-dependent symbols move with each parameter (declared by
    /// `declare_parameter_motions`, for sensitivities).
    pub motions: Vec<Motion>,
}

impl Model {
    /// An empty model.
    pub fn new(name: &str, title: &str, source_file: &str) -> Self {
        Model {
            name: name.into(),
            family: name.into(),
            variant: 1,
            title: title.into(),
            source_file: source_file.into(),
            coordinates: vec![],
            parameters: vec![],
            shorthands: vec![],
            inputs: vec![],
            plus_variables: vec![],
            auxiliaries: vec![],
            kinetic: vec![],
            carried: vec![],
            named: vec![],
            potential: vec![],
            dissipation: vec![],
            forces: vec![],
            outputs: vec![],
            observed: vec![],
            accelerated: vec![],
            fields: vec![],
            coincidences: vec![],
            sensitivities: true,
            motions: vec![],
        }
    }

    /// Declare a generalised coordinate; returns (q, q̇) as expressions.
    pub fn coordinate(
        &mut self,
        key: &str,
        latex: &str,
        description: &str,
        unit: &str,
        small_motion: Option<Atom>,
    ) -> (Atom, Atom) {
        let q = symbol!(key);
        let v = symbol!(&format!("d{key}"));
        self.coordinates.push(Coordinate {
            key: key.into(),
            latex: latex.into(),
            description: description.into(),
            unit: unit.into(),
            q,
            v,
            small_motion,
        });
        (Atom::var(q), Atom::var(v))
    }

    /// Declare a parameter: `key` names the runtime field, `name` the symbol in equations.
    pub fn parameter(&mut self, spec: ParameterSpec) -> Atom {
        let symbol = symbol!(spec.symbol);
        self.parameters.push(Parameter {
            key: spec.key.into(),
            symbol,
            latex: spec.latex.into(),
            description: spec.description.into(),
            unit: spec.unit.into(),
            default: spec.default,
            assumed: spec.assumed,
            min: spec.min,
            max: spec.max,
            plausible: spec.plausible,
        });
        Atom::var(symbol)
    }

    /// Declare a shorthand symbol for an expression of parameters.
    pub fn shorthand(
        &mut self,
        name: &str,
        latex: &str,
        definition: Atom,
        description: &str,
    ) -> Atom {
        let symbol = symbol!(name);
        self.shorthands.push(Shorthand {
            symbol,
            latex: latex.into(),
            definition,
            description: description.into(),
        });
        Atom::var(symbol)
    }

    /// Declare a time-varying input with the value it takes when not set.
    pub fn input(&mut self, key: &str, latex: &str, description: &str, default: f64) -> Atom {
        let symbol = symbol!(key);
        self.inputs.push(Input {
            key: key.into(),
            symbol,
            latex: latex.into(),
            description: description.into(),
            default,
        });
        Atom::var(symbol)
    }

    /// Declare u = max(0, coordinate − offset); returns u as an expression.
    pub fn plus_variable(&mut self, name: &str, coordinate: &Atom, offset: Atom) -> Atom {
        let symbol = symbol!(name);
        let step = symbol!(&format!("{name}_step"));
        let coordinate = self
            .coordinates
            .iter()
            .find(|c| Atom::var(c.q) == *coordinate)
            .map(|c| c.q)
            .expect("a plus variable follows a declared coordinate");
        self.plus_variables.push(PlusVariable {
            symbol,
            step,
            coordinate,
            offset,
        });
        Atom::var(symbol)
    }

    /// Declare a function of `coordinate` stood for by the symbol `name`, with its value and
    /// its derivative along the coordinate; returns the symbol as an expression.
    pub fn auxiliary(
        &mut self,
        name: &str,
        coordinate: &Atom,
        definition: Atom,
        derivative: Option<Atom>,
        description: &str,
    ) -> Atom {
        let symbol = symbol!(name);
        let coordinate = self
            .coordinates
            .iter()
            .find(|c| Atom::var(c.q) == *coordinate)
            .map(|c| c.q)
            .expect("an auxiliary function follows a declared coordinate");
        self.auxiliaries.push(Auxiliary {
            symbol,
            coordinate,
            definition,
            derivative,
            description: description.into(),
        });
        Atom::var(symbol)
    }

    /// ∂e/∂q for a coordinate symbol, through the plus variables and auxiliary functions that
    /// follow it. Refuses an expression holding a bare step h, whose derivative would be a
    /// Dirac pulse.
    pub fn partial(&self, e: &Atom, q: Symbol) -> Result<Atom, String> {
        let mut out = e.derivative(q);
        for a in self.auxiliaries.iter().filter(|a| a.coordinate == q) {
            if e.contains_symbol(a.symbol) {
                let d = a.derivative.as_ref().ok_or_else(|| {
                    format!(
                        "{} is differentiated, but its derivative is not declared",
                        a.symbol.get_stripped_name()
                    )
                })?;
                out += e.derivative(a.symbol) * d;
            }
        }
        let mut through = false;
        let mut follows = false;
        for p in self.plus_variables.iter().filter(|p| p.coordinate == q) {
            if e.contains_symbol(p.step) && self.simplify_steps(e).contains_symbol(p.step) {
                return Err(format!(
                    "an expression holding the step {} is differentiated by {}: its derivative would be a Dirac pulse",
                    p.step.get_stripped_name(),
                    q.get_stripped_name()
                ));
            }
            out += e.derivative(p.symbol) * Atom::var(p.step);
            // Only a derivative that holds u or h needs their rules (on a large expression
            // without them the pass is a costly no-op).
            through |= out.contains_symbol(p.symbol) || out.contains_symbol(p.step);
            follows = true;
        }
        Ok(if through {
            self.simplify_steps(&out)
        } else if follows {
            out.expand()
        } else {
            out
        })
    }

    /// Substitute every shorthand by its definition (last first: later ones may use earlier
    /// ones).
    pub fn expand_shorthands(&self, e: &Atom) -> Atom {
        let mut out = e.clone();
        for s in self.shorthands.iter().rev() {
            out = out.replace(Atom::var(s.symbol)).with(s.definition.clone());
        }
        out
    }

    /// How the symbols that stand for functions of the parameters too move with each
    /// parameter: for every parameter (in order), each auxiliary whose definition moves
    /// with it and each plus variable u = (q − offset)₊ whose offset does (∂u/∂p = −h
    /// ∂offset/∂p). An auxiliary's motion ∂a/∂p (through the auxiliaries and plus variables
    /// its definition holds as well; shorthands expanded) is itself an auxiliary, declared
    /// here as `<a>_d_<p>`: the parameter Jacobians stay products of a few symbols instead
    /// of holding the expanded rational functions, which are large and whose written form
    /// is not canonical. Called once per model, before deriving, so that differentiating
    /// many monomials reads a table and the emitter evaluates the new auxiliaries with the
    /// others.
    pub fn declare_parameter_motions(&mut self) -> Result<(), String> {
        let declared = self.auxiliaries.len();
        let mut motions = vec![];
        let mut new_auxiliaries = vec![];
        for p in &self.parameters {
            let mut plus = vec![];
            for v in &self.plus_variables {
                let offset = self.expand_shorthands(&v.offset).derivative(p.symbol);
                if offset != Atom::num(0) {
                    plus.push((
                        v.symbol,
                        v.step,
                        Atom::var(v.step) * (Atom::num(0) - offset),
                    ));
                }
            }
            // ∂a/∂p as an expression (for the chain through later auxiliaries) and as the
            // symbol that stands for it.
            let mut moved_by: Vec<(Symbol, Atom)> = vec![];
            let mut moving: Vec<(Symbol, Atom)> = vec![];
            for (i, a) in self.auxiliaries[..declared].iter().enumerate() {
                let definition = self.expand_shorthands(&a.definition);
                if let Some(later) = self.auxiliaries[i..declared]
                    .iter()
                    .find(|b| definition.contains_symbol(b.symbol))
                {
                    return Err(format!(
                        "auxiliary {} is defined through {}, declared at or after it",
                        a.symbol.get_stripped_name(),
                        later.symbol.get_stripped_name()
                    ));
                }
                let mut moved = definition.derivative(p.symbol);
                for (b, db) in &moved_by {
                    if definition.contains_symbol(*b) {
                        moved += definition.derivative(*b) * db;
                    }
                }
                for (u, _, du) in &plus {
                    if definition.contains_symbol(*u) {
                        moved += definition.derivative(*u) * du;
                    }
                }
                let moved = self.simplify_steps(&moved);
                if moved == Atom::num(0) {
                    continue;
                }
                let name = format!(
                    "{}_d_{}",
                    a.symbol.get_stripped_name(),
                    p.symbol.get_stripped_name()
                );
                let s = symbol!(&name);
                new_auxiliaries.push(Auxiliary {
                    symbol: s,
                    coordinate: a.coordinate,
                    definition: moved.clone(),
                    derivative: None,
                    description: format!(
                        "d({})/d{}, for the parameter Jacobians",
                        a.symbol.get_stripped_name(),
                        p.key
                    ),
                });
                moved_by.push((a.symbol, moved));
                moving.push((a.symbol, Atom::var(s)));
            }
            motions.push(Motion {
                parameter: p.symbol,
                auxiliaries: moving,
                plus,
            });
        }
        self.auxiliaries.extend(new_auxiliaries);
        self.motions = motions;
        Ok(())
    }

    /// How a monomial of the state (u^k h^j in each plus variable, simplified) moves with
    /// a parameter through the symbols of `motion`; the explicit dependence on the
    /// parameter is not included, and the result is not simplified.
    pub fn implicit_parameter_partial(&self, e: &Atom, motion: &Motion) -> Result<Atom, String> {
        let mut out = Atom::num(0);
        for (a, moved) in &motion.auxiliaries {
            if e.contains_symbol(*a) {
                out += e.derivative(*a) * moved;
            }
        }
        for (u, step, moved) in &motion.plus {
            if !e.contains_symbol(*u) && !e.contains_symbol(*step) {
                continue;
            }
            // A monomial is u^k h^j (simplified): with k = 0 it is the step itself.
            if e.contains_symbol(*step) && !e.contains_symbol(*u) {
                return Err(format!(
                    "an expression holding the step {} is differentiated by {}: its derivative would be a Dirac pulse",
                    step.get_stripped_name(),
                    motion.parameter.get_stripped_name()
                ));
            }
            out += e.derivative(*u) * moved;
        }
        // Left unsimplified: the caller simplifies the sum once.
        Ok(out)
    }

    /// Apply u^k h = u^k (k ≥ 1) and h^j = h for every plus variable u and its step h, and
    /// q = u + offset in every term holding u (where u > 0): a unique form, in which equal
    /// expressions are equal atoms.
    pub fn simplify_steps(&self, e: &Atom) -> Atom {
        let mut out = e.expand();
        for p in &self.plus_variables {
            // A plus variable the expression does not hold leaves it as it is.
            if !out.contains_symbol(p.symbol) && !out.contains_symbol(p.step) {
                continue;
            }
            let (u, h) = (Atom::var(p.symbol), Atom::var(p.step));
            let table = exponent_table(&u, &h);
            let mut sum = Atom::num(0);
            for (monomial, coefficient) in out.coefficient_list::<u8>(&[u.clone(), h.clone()]) {
                let (k, j) = exponents(&table, &monomial);
                let kept = match (k, j) {
                    (_, 0) => monomial,
                    (0, _) => h.clone(),
                    (k, _) => u.pow(Atom::num(k as i64)),
                };
                let coefficient = if k >= 1 {
                    coefficient
                        .replace(Atom::var(p.coordinate))
                        .with(&u + &p.offset)
                } else {
                    coefficient
                };
                sum += coefficient * kept;
            }
            out = sum.expand();
        }
        out
    }

    /// The exact time derivative of a position, by the chain rule over the coordinates.
    pub fn velocity(&self, r: &Vec2) -> Vec2 {
        Vec2::new(self.rate(&r.x), self.rate(&r.z))
    }

    /// The exact time derivative of a position in space.
    pub fn velocity3(&self, r: &Vec3) -> Vec3 {
        Vec3::new(self.rate(&r.x), self.rate(&r.y), self.rate(&r.z))
    }

    /// The time derivative of a scalar expression of the coordinates.
    pub fn rate(&self, e: &Atom) -> Atom {
        let mut out = Atom::num(0);
        for c in &self.coordinates {
            let d = self
                .partial(e, c.q)
                .expect("positions hold no bare step: their shape functions are smooth");
            out += d * Atom::var(c.v);
        }
        out
    }

    /// The acceleration q̈_j of the j-th coordinate, as the symbol a_j the residual r = f − M a
    /// and the emitted functions of the accelerations read.
    pub fn acceleration(&self, j: usize) -> Atom {
        Atom::var(acceleration_symbol(j))
    }

    /// The time derivative of an expression of q and q̇: ∂e/∂q q̇ + ∂e/∂q̇ q̈ (the
    /// accelerations as `Model::acceleration`).
    pub fn time_derivative(&self, e: &Atom) -> Result<Atom, String> {
        let mut out = Atom::num(0);
        for (j, c) in self.coordinates.iter().enumerate() {
            out +=
                self.partial(e, c.q)? * Atom::var(c.v) + e.derivative(c.v) * self.acceleration(j);
        }
        Ok(out)
    }

    /// Add a kinetic energy term.
    pub fn kinetic(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.kinetic.push(term(label, source, description, expr));
    }

    /// Add a kinetic energy term of masses carried by points: T = ½ Σ_ij W_ij ṙ_i·ṙ_j
    /// (`CarriedMasses`), `weights` symmetric with a row per point.
    pub fn kinetic_of_points<V: Components>(
        &mut self,
        (label, source, description): (&str, &str, &str),
        points: &[V],
        weights: Vec<Vec<Atom>>,
    ) {
        let points: Vec<Vec<Atom>> = points.iter().map(|p| p.components()).collect();
        let rates: Vec<Vec<Atom>> = points
            .iter()
            .map(|p| p.iter().map(|c| self.rate(c)).collect())
            .collect();
        let dot = |a: &[Atom], b: &[Atom]| {
            a.iter()
                .zip(b)
                .fold(Atom::num(0), |acc, (x, y)| acc + x * y)
        };
        // Each unordered pair once: W_ii/2 |ṙ_i|², W_ij ṙ_i·ṙ_j for i < j.
        let mut t = Atom::num(0);
        for (i, ri) in rates.iter().enumerate() {
            t += &weights[i][i] * dot(ri, ri) / Atom::num(2);
            for (j, rj) in rates.iter().enumerate().skip(i + 1) {
                t += &weights[i][j] * dot(ri, rj);
            }
        }
        self.carried.push(CarriedMasses {
            term: self.kinetic.len(),
            points,
            weights,
        });
        self.kinetic(label, source, description, t);
    }

    /// Name a quantity of the state and the accelerations once, for the quantities of the
    /// accelerations to read (`observe_accelerated`); returns its symbol. Its definition may
    /// hold earlier named quantities.
    pub fn name(&mut self, key: &str, definition: Atom, description: &str) -> Atom {
        let symbol = symbol!(key);
        self.named.push(Intermediate {
            symbol,
            definition,
            description: description.into(),
        });
        Atom::var(symbol)
    }

    /// The acceleration of a point, J q̈ + h, with each component of its convective part
    /// h = Σ_k ∂ṙ/∂q_k q̇_k named `<key>_convective_<axis>` and each component as a whole
    /// `<key>_<axis>` (`Model::name`).
    pub fn named_acceleration3(&mut self, key: &str, r: &Vec3) -> Vec3 {
        let v = self.velocity3(r);
        let mut out = vec![];
        for (axis, c) in ["x", "y", "z"].iter().zip([&v.x, &v.y, &v.z]) {
            let convective = crate::lagrange::simplify(&self.rate(c));
            let mut a = self.name(
                &format!("{key}_convective_{axis}"),
                convective,
                &format!("convective acceleration of {key} along {axis}"),
            );
            for (j, co) in self.coordinates.iter().enumerate() {
                a += c.derivative(co.v) * self.acceleration(j);
            }
            out.push(self.name(
                &format!("{key}_{axis}"),
                a,
                &format!("acceleration of {key} along {axis}"),
            ));
        }
        let [x, y, z]: [Atom; 3] = out.try_into().expect("three components");
        Vec3::new(x, y, z)
    }

    /// Add a potential energy term.
    pub fn potential(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.potential.push(term(label, source, description, expr));
    }

    /// Add a term of the Rayleigh dissipation function (Q_i = −∂D/∂q̇_i).
    pub fn dissipation(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.dissipation
            .push(term(label, source, description, expr));
    }

    /// Add a force acting at a point (in the plane or in space).
    pub fn force<V: Components>(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        force: V,
        point: V,
    ) {
        self.push_force(label, source, description, (force, point), vec![]);
    }

    /// Add a force acting on a material point of a body, whose material coordinate symbols
    /// take the given values once the virtual displacement is taken.
    pub fn force_on_material_point<V: Components>(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        (force, point): (V, V),
        material: Vec<(Symbol, Atom)>,
    ) {
        self.push_force(label, source, description, (force, point), material);
    }

    fn push_force<V: Components>(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        (force, point): (V, V),
        material: Vec<(Symbol, Atom)>,
    ) {
        self.forces.push(PointForce {
            label: label.into(),
            source: source.into(),
            description: description.into(),
            force: force.components(),
            point: point.components(),
            material,
        });
    }

    /// Add a named output of the state.
    pub fn output(&mut self, key: &str, unit: &str, source: &str, description: &str, expr: Atom) {
        self.outputs.push(Output {
            term: term(key, source, description, expr),
            unit: unit.into(),
        });
    }

    /// Add a named quantity of the state and its rates (its rate reads the accelerations).
    pub fn observe(&mut self, key: &str, unit: &str, source: &str, description: &str, expr: Atom) {
        self.observed.push(Output {
            term: term(key, source, description, expr),
            unit: unit.into(),
        });
    }

    /// Add a named quantity that reads the accelerations (`Model::acceleration`, as
    /// `Model::time_derivative` writes them): a value of the state and its accelerations.
    pub fn observe_accelerated(
        &mut self,
        key: &str,
        unit: &str,
        source: &str,
        description: &str,
        expr: Atom,
    ) {
        self.accelerated.push(Output {
            term: term(key, source, description, expr),
            unit: unit.into(),
        });
    }

    /// Add a quantity along a body, given at stations (position, value).
    pub fn field(&mut self, field: Field) {
        self.fields.push(field);
    }

    /// Claim two forms equal; the derivation establishes whether they are.
    pub fn coincide(&mut self, label: &str, first: (&str, Atom), second: (&str, Atom)) {
        self.coincidences.push(Coincidence {
            label: label.into(),
            first: (first.0.into(), first.1),
            second: (second.0.into(), second.1),
        });
    }
}

/// The declaration of one parameter (see [`Model::parameter`]).
pub struct ParameterSpec {
    /// The key users set, and the generated field name.
    pub key: &'static str,
    /// The symbol in the equations.
    pub symbol: &'static str,
    /// LaTeX notation.
    pub latex: &'static str,
    /// Meaning.
    pub description: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Reference value or derivation.
    pub default: DefaultValue,
    /// Whether the reference value is an assumption.
    pub assumed: bool,
    /// Lower bound.
    pub min: Bound,
    /// Upper bound.
    pub max: Bound,
    /// The range a real launcher's value lies in: a value given far outside it is most likely
    /// in another unit (tonnes for kilograms, radians for degrees), and is warned of.
    pub plausible: Option<(f64, f64)>,
}

impl ParameterSpec {
    /// A parameter that must be positive, with a reference value.
    pub fn positive(
        key: &'static str,
        symbol: &'static str,
        latex: &'static str,
        unit: &'static str,
        value: f64,
        description: &'static str,
    ) -> Self {
        ParameterSpec {
            key,
            symbol,
            latex,
            description,
            unit,
            default: DefaultValue::Value(value),
            assumed: true,
            min: Bound::Exclusive(0.0),
            max: Bound::None,
            plausible: None,
        }
    }
    /// The same with the range a real launcher's value lies in.
    pub fn plausible(mut self, low: f64, high: f64) -> Self {
        self.plausible = Some((low, high));
        self
    }
    /// The same with another lower bound.
    pub fn at_least(mut self, min: f64) -> Self {
        self.min = Bound::Inclusive(min);
        self
    }
    /// The same without bounds (an offset).
    pub fn any(mut self) -> Self {
        self.min = Bound::None;
        self
    }
    /// The same, bounded above (excluded).
    pub fn below(mut self, max: Bound) -> Self {
        self.max = max;
        self
    }
    /// The same with a value derived from other parameters unless given.
    pub fn derived(mut self, expr: Atom) -> Self {
        self.default = DefaultValue::Derived(expr);
        self.assumed = false;
        self
    }
    /// The same, with a value the source states (not assumed).
    pub fn stated(mut self) -> Self {
        self.assumed = false;
        self
    }
}

/// Every monomial u^k h^j of interest, with its exponents.
fn exponent_table(u: &Atom, h: &Atom) -> Vec<(Atom, (u32, u32))> {
    let mut table = vec![];
    for k in 0..=40u32 {
        for j in 0..=4u32 {
            let m = u.pow(Atom::num(k as i64)) * h.pow(Atom::num(j as i64));
            table.push((m, (k, j)));
        }
    }
    table
}

/// The exponents (k, j) of a monomial u^k h^j.
fn exponents(table: &[(Atom, (u32, u32))], monomial: &Atom) -> (u32, u32) {
    table
        .iter()
        .find(|(m, _)| m == monomial)
        .map(|(_, e)| *e)
        .unwrap_or_else(|| panic!("{monomial} is not a monomial of a plus variable and its step"))
}

fn term(label: &str, source: &str, description: &str, expr: Atom) -> Term {
    Term {
        label: label.into(),
        source: source.into(),
        description: description.into(),
        expr,
    }
}
