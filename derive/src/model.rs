//! How a mechanical model is stated: generalised coordinates, named parameters, time-varying
//! inputs, points in the plane, energy terms and generalised forces.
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
    /// What the coordinate is, with its unit.
    pub description: String,
    /// The symbol of the coordinate.
    pub q: Symbol,
    /// The symbol of its time derivative, treated as independent of `q`.
    pub v: Symbol,
}

/// A parameter the runtime supplies once per launch.
#[derive(Clone)]
pub struct Parameter {
    /// Field name in the generated `Parameters` struct.
    pub key: String,
    /// The symbol used in the derived expressions.
    pub symbol: Symbol,
    /// LaTeX notation.
    pub latex: String,
    /// Meaning and unit.
    pub description: String,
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

/// A time-varying quantity the runtime supplies at every evaluation (a thrust, a switch).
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
}

/// One labelled term of an energy or of a generalised force, with its source.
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

/// A force applied at a point; it contributes Q_i = F · ∂R/∂q_i (paper (21)).
#[derive(Clone)]
pub struct PointForce {
    /// Name of the force.
    pub label: String,
    /// Where it comes from.
    pub source: String,
    /// What it represents.
    pub description: String,
    /// The force vector.
    pub force: Vec2,
    /// The position of its point of application.
    pub point: Vec2,
    /// For a point of a deformable body: its material coordinate, held fixed while the
    /// virtual displacement is taken, then set to this value (a contact point that moves
    /// over the body, such as the ramp under the rocket).
    pub material: Option<(Symbol, Atom)>,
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
    /// The component-wise partial derivative.
    pub fn derivative(&self, s: Symbol) -> Vec2 {
        Vec2::new(self.x.derivative(s), self.z.derivative(s))
    }
}

/// A complete model statement.
pub struct Model {
    /// Module name of the generated code (`paper`).
    pub name: String,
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
    /// Terms of the kinetic energy.
    pub kinetic: Vec<Term>,
    /// Terms of the potential energy.
    pub potential: Vec<Term>,
    /// Non-conservative forces.
    pub forces: Vec<PointForce>,
    /// Further named outputs of the state (criteria).
    pub outputs: Vec<Term>,
    /// Claims of equal forms to establish symbolically.
    pub coincidences: Vec<Coincidence>,
}

impl Model {
    /// An empty model.
    pub fn new(name: &str, title: &str, source_file: &str) -> Self {
        Model {
            name: name.into(),
            title: title.into(),
            source_file: source_file.into(),
            coordinates: vec![],
            parameters: vec![],
            shorthands: vec![],
            inputs: vec![],
            kinetic: vec![],
            potential: vec![],
            forces: vec![],
            outputs: vec![],
            coincidences: vec![],
        }
    }

    /// Declare a generalised coordinate; returns (q, q̇) as expressions.
    pub fn coordinate(&mut self, key: &str, latex: &str, description: &str) -> (Atom, Atom) {
        let q = symbol!(key);
        let v = symbol!(&format!("d{key}"));
        self.coordinates.push(Coordinate {
            key: key.into(),
            latex: latex.into(),
            description: description.into(),
            q,
            v,
        });
        (Atom::var(q), Atom::var(v))
    }

    /// Declare a parameter: `key` names the runtime field, `name` the symbol in equations.
    pub fn parameter(&mut self, key: &str, name: &str, latex: &str, description: &str) -> Atom {
        let symbol = symbol!(name);
        self.parameters.push(Parameter {
            key: key.into(),
            symbol,
            latex: latex.into(),
            description: description.into(),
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

    /// Declare a time-varying input.
    pub fn input(&mut self, key: &str, latex: &str, description: &str) -> Atom {
        let symbol = symbol!(key);
        self.inputs.push(Input {
            key: key.into(),
            symbol,
            latex: latex.into(),
            description: description.into(),
        });
        Atom::var(symbol)
    }

    /// The exact time derivative of a position, by the chain rule over the coordinates.
    pub fn velocity(&self, r: &Vec2) -> Vec2 {
        let mut out = Vec2::new(Atom::num(0), Atom::num(0));
        for c in &self.coordinates {
            out = out.plus(&r.derivative(c.q).scaled(&Atom::var(c.v)));
        }
        out
    }

    /// The time derivative of a scalar expression of the coordinates.
    pub fn rate(&self, e: &Atom) -> Atom {
        let mut out = Atom::num(0);
        for c in &self.coordinates {
            out += e.derivative(c.q) * Atom::var(c.v);
        }
        out
    }

    /// Add a kinetic energy term.
    pub fn kinetic(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.kinetic.push(term(label, source, description, expr));
    }

    /// Add a potential energy term.
    pub fn potential(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.potential.push(term(label, source, description, expr));
    }

    /// Add a force acting at a point.
    pub fn force(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        force: Vec2,
        point: Vec2,
    ) {
        self.push_force(label, source, description, force, point, None);
    }

    /// Add a force acting on the material point `symbol` of a body, located at `value`.
    #[allow(clippy::too_many_arguments)]
    pub fn force_on_material_point(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        force: Vec2,
        point: Vec2,
        symbol: Symbol,
        value: Atom,
    ) {
        self.push_force(
            label,
            source,
            description,
            force,
            point,
            Some((symbol, value)),
        );
    }

    fn push_force(
        &mut self,
        label: &str,
        source: &str,
        description: &str,
        force: Vec2,
        point: Vec2,
        material: Option<(Symbol, Atom)>,
    ) {
        self.forces.push(PointForce {
            label: label.into(),
            source: source.into(),
            description: description.into(),
            force,
            point,
            material,
        });
    }

    /// Add a named output of the state.
    pub fn output(&mut self, label: &str, source: &str, description: &str, expr: Atom) {
        self.outputs.push(term(label, source, description, expr));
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

fn term(label: &str, source: &str, description: &str, expr: Atom) -> Term {
    Term {
        label: label.into(),
        source: source.into(),
        description: description.into(),
        expr,
    }
}
