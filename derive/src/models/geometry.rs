//! What the launcher models share: coordinates, parameters (with the reference launcher's
//! values, units and admissible ranges), weights, inputs, the kinematics of docs/model.md
//! (points of the bottom construction, the ramp, the rocket) and the ramp's shape functions.
//! Each model file adds its own energies and forces on top.

use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::{parse, symbol};

use crate::integrate::{integrate, integrate_piecewise, PositivePart};
use crate::model::{Bound, Field, Model, ParameterSpec, Vec2};

/// How a launcher model is built.
#[derive(Clone, Copy)]
pub struct Layout {
    /// Whether the rocket slides on the ramp (coordinate ξ2); without it, the launcher alone.
    pub rocket: bool,
    /// Number of ramp shape functions (1: the paper's elastic line (2)).
    pub ramp_modes: usize,
    /// Whether the shape functions at the rocket's position, φ_k(ξ2) and their derivatives,
    /// are stood for by auxiliary symbols (compact equations) or written out (the paper).
    pub rocket_symbols: bool,
}

/// The launcher's symbols and kinematics.
pub struct Launcher {
    /// ξ0, ξ1 of the bottom construction.
    pub xi0: Atom,
    pub xi1: Atom,
    /// ξ2, the rocket's travel (zero when the model has no rocket).
    pub xi2: Atom,
    /// The ramp's shape amplitudes: ξ3 (the tip deflection), then ξ4, ... (zero at the tip).
    pub ramp: Vec<Atom>,
    /// Their rates.
    pub dramp: Vec<Atom>,
    /// ξ̇0, ξ̇1.
    pub dxi0: Atom,
    pub dxi1: Atom,
    /// Gravitational acceleration.
    pub g: Atom,
    /// Masses [kg]: chassis, stabilizer (each), turret, carriage, rocket; ramp per length.
    pub m1: Atom,
    pub m6: Atom,
    pub m2: Atom,
    pub m3: Atom,
    pub m5: Atom,
    pub rho_a: Atom,
    /// Stiffnesses: ground c, girder cs with arm l5, ramp E·I.
    pub c: Atom,
    pub cs: Atom,
    pub l5: Atom,
    pub e_mod: Atom,
    pub i_y: Atom,
    /// The ramp's section modulus in bending.
    pub w_r: Atom,
    /// Friction coefficient.
    pub mu: Atom,
    /// Lengths of docs/model.md.
    pub l1: Atom,
    pub l2: Atom,
    pub l3: Atom,
    pub l4: Atom,
    pub l6: Atom,
    pub l7: Atom,
    pub l8: Atom,
    pub l9: Atom,
    pub l10: Atom,
    pub l11: Atom,
    /// Weights G1..G6 and the ramp weight per length q4.
    pub g1: Atom,
    pub g2: Atom,
    pub g3: Atom,
    pub g4: Atom,
    pub g5: Atom,
    pub g6: Atom,
    pub q4: Atom,
    /// Inputs: thrust F_p, the sliding switch, and whether A and D touch the ground.
    pub thrust: Atom,
    pub sliding: Atom,
    pub contact_a: Atom,
    pub contact_d: Atom,
    /// Body points C, A, D, E, L and the pivot P.
    pub point_c: Vec2,
    pub point_a: Vec2,
    pub point_d: Vec2,
    pub point_e: Vec2,
    pub point_l: Vec2,
    pub point_p: Vec2,
    /// sin β and cos β, β = α − ξ1; tangent e = (−cos β, sin β), upper normal n = (sin β, cos β).
    pub beta: Atom,
    pub sin_b: Atom,
    pub cos_b: Atom,
    pub tangent: Vec2,
    pub normal: Vec2,
    /// The ramp's length coordinate λ.
    pub lambda: Symbol,
    /// (λ − l9)₊ inside ramp integrands.
    pub lambda_plus: Symbol,
    /// (ξ2 − l9)₊, the rocket past the elevating cylinder (when the shapes need it).
    pub xi2_plus: Option<Atom>,
    /// Number of shape functions.
    pub modes: usize,
    /// φ_k(ξ2) and its first three derivatives along ξ2, as auxiliary symbols, when declared.
    pub rocket_chain: Option<Vec<[Atom; 4]>>,
}

/// A point of the ramp: λ, the rocket's position, or a point given with its positive part.
pub enum At {
    /// The integration variable λ (its positive part is `lambda_past_support`).
    Lambda,
    /// The rocket's position ξ2.
    Rocket,
    /// A point x with p = (x − l9)₊.
    Point(Atom, Atom),
    /// A material point x of the ramp whose shape values are the given symbols.
    Material(Atom, Vec<Atom>),
}

impl Launcher {
    /// The shape functions φ_k at a point, η = Σ ramp_k φ_k. φ1 is the paper's elastic line (2)
    /// with φ1(l10) = 1, so ξ3 is the tip deflection; φ2 = ((λ − l9)₊/(l10 − l9))³ − φ1 lets the
    /// shear force jump at the elevating cylinder, as in the exact beam; φk (k ≥ 3) =
    /// s(s − r)(s − 1) P_(k−3)(2s − 1), s = λ/l10, r = l9/l10, Legendre polynomials for
    /// conditioning. All vanish at the pivot and the cylinder, and all but φ1 at the tip.
    pub fn shapes(&self, at: &At) -> Vec<Atom> {
        if let (At::Rocket, Some(chain)) = (at, &self.rocket_chain) {
            return chain.iter().map(|c| c[0].clone()).collect();
        }
        if let At::Material(_, shapes) = at {
            return shapes.clone();
        }
        let (x, plus) = self.resolve(at);
        let span = &self.l10 * (&self.l10 - &self.l9);
        let phi1 = (&x * &x - &self.l9 * &x) / span;
        let mut out = vec![phi1.clone()];
        if self.modes >= 2 {
            let cube = (&plus / (&self.l10 - &self.l9)).pow(Atom::num(3));
            out.push(cube - &phi1);
        }
        let s = &x / &self.l10;
        let r = &self.l9 / &self.l10;
        let base = &s * (&s - &r) * (&s - Atom::num(1));
        let y = Atom::num(2) * &s - Atom::num(1);
        for k in 3..=self.modes {
            out.push(&base * legendre(k - 3, &y));
        }
        out
    }

    /// A point's position along the ramp and its positive part past l9.
    pub fn resolve(&self, at: &At) -> (Atom, Atom) {
        match at {
            At::Lambda => (self.lam(), Atom::var(self.lambda_plus)),
            At::Rocket => (
                self.xi2.clone(),
                self.xi2_plus.clone().unwrap_or_else(|| Atom::num(0)),
            ),
            At::Point(x, p) => (x.clone(), p.clone()),
            At::Material(x, _) => (x.clone(), Atom::num(0)),
        }
    }

    /// The pivot, λ = 0.
    pub fn pivot(&self) -> At {
        At::Point(Atom::num(0), Atom::num(0))
    }

    /// The tip, λ = l10.
    pub fn tip(&self) -> At {
        At::Point(self.l10.clone(), &self.l10 - &self.l9)
    }

    /// η at a point: Σ ramp_k φ_k.
    pub fn eta(&self, at: &At) -> Atom {
        self.shapes(at)
            .iter()
            .zip(&self.ramp)
            .fold(Atom::num(0), |acc, (phi, a)| acc + phi * a)
    }

    /// η as a function of λ, for integration.
    pub fn eta_lambda(&self) -> Atom {
        self.eta(&At::Lambda)
    }

    /// λ as an expression.
    pub fn lam(&self) -> Atom {
        Atom::var(self.lambda)
    }

    /// The point of the deflected ramp at λ: P + λ e + η(λ) n.
    pub fn ramp_point(&self, at: &At) -> Vec2 {
        let (x, _) = self.resolve(at);
        self.point_p
            .plus(&self.tangent.scaled(&x))
            .plus(&self.normal.scaled(&self.eta(at)))
    }

    /// The rocket S = P + ξ2 e + η(ξ2) n.
    pub fn rocket(&self) -> Vec2 {
        self.ramp_point(&At::Rocket)
    }

    /// ∫ integrand dλ over [lower, upper] of the ramp, with the positive part (λ − l9)₊
    /// resolved at each limit.
    pub fn integrate_ramp(&self, integrand: &Atom, lower: &At, upper: &At) -> Result<Atom, String> {
        if matches!(lower, At::Lambda) || matches!(upper, At::Lambda) {
            return Err("λ is the integration variable, not a limit".into());
        }
        let (lo, plo) = self.resolve(lower);
        let (hi, phi) = self.resolve(upper);
        if self.modes >= 2 {
            integrate_piecewise(
                integrand,
                self.lambda,
                &lo,
                &hi,
                &PositivePart {
                    symbol: self.lambda_plus,
                    offset: self.l9.clone(),
                    at_lower: plo,
                    at_upper: phi,
                },
            )
        } else {
            integrate(integrand, self.lambda, &lo, &hi)
        }
    }
}

/// The Legendre polynomial P_k(y).
pub fn legendre(k: usize, y: &Atom) -> Atom {
    let (mut p0, mut p1) = (Atom::num(1), y.clone());
    if k == 0 {
        return p0;
    }
    for n in 1..k {
        let n = n as i64;
        let p2 = (Atom::num(2 * n + 1) * y * &p1 - Atom::num(n) * &p0) / Atom::num(n + 1);
        p0 = p1;
        p1 = p2.expand();
    }
    p1
}

/// The parameters every launcher model shares, with the reference launcher's values
/// (docs/model.md): one table, read by every model file.
pub fn reference_parameters() -> Vec<ParameterSpec> {
    let p = ParameterSpec::positive;
    vec![
        p(
            "gravity",
            "g",
            "g",
            "m/s^2",
            9.81,
            "gravitational acceleration",
        )
        .plausible(9.0, 10.5)
        .stated(),
        p(
            "chassis_mass",
            "m1",
            "m_1",
            "kg",
            16000.0,
            "bottom construction: chassis, cab, driving aggregates (G1/g)",
        )
        .plausible(1000.0, 100000.0),
        p(
            "stabilizer_mass",
            "m6",
            "m_6",
            "kg",
            400.0,
            "each stabilizer A and D (G6/g)",
        )
        .plausible(10.0, 5000.0),
        p(
            "turret_mass",
            "m2",
            "m_2",
            "kg",
            3000.0,
            "top construction: bearing, elevating and revolving gear (G2/g)",
        )
        .plausible(100.0, 50000.0),
        p(
            "carriage_mass",
            "m3",
            "m_3",
            "kg",
            1500.0,
            "carriage (G3/g)",
        )
        .plausible(50.0, 20000.0),
        p(
            "ramp_mass_per_length",
            "rhoA",
            "\\rho A_r",
            "kg/m",
            200.0,
            "launch ramp, mass per length (q4/g)",
        )
        .plausible(5.0, 5000.0),
        p("rocket_mass", "m5", "m_5", "kg", 274.0, "rocket (G5/g)")
        .plausible(1.0, 10000.0).stated(),
        p(
            "ground_stiffness",
            "c",
            "c",
            "N/m",
            2.0e7,
            "ground stiffness under each support",
        )
        .plausible(100000.0, 10000000000.0),
        p(
            "girder_stiffness",
            "cs",
            "c_s",
            "N/m",
            5.0e7,
            "chassis-stabilizer girder connection",
        )
        .plausible(100000.0, 100000000000.0),
        p("girder_arm", "l5", "l_5", "m", 1.2, "girder arm")
        .plausible(0.05, 10.0),
        p(
            "ramp_modulus",
            "E",
            "E",
            "Pa",
            2.1e11,
            "ramp elasticity modulus",
        )
        .plausible(1000000000.0, 500000000000.0),
        p(
            "ramp_area_moment",
            "Iy",
            "I_{y,r}",
            "m^4",
            1.2e-4,
            "ramp area moment of inertia",
        )
        .plausible(1e-07, 0.1),
        p(
            "ramp_section_modulus",
            "Wr",
            "W_r",
            "m^3",
            8.0e-4,
            "section modulus of the ramp in bending, I/(h/2): the bending stress is M/W (assumed: a box 0.3 m high)",
        )
        .plausible(1e-06, 1.0),
        p(
            "friction",
            "mu",
            "\\mu",
            "-",
            0.05,
            "rocket-ramp friction coefficient",
        )
        .plausible(0.0, 1.0)
        .at_least(0.0),
        p(
            "elevation_deg",
            "alpha_deg",
            "\\alpha",
            "deg",
            45.0,
            "elevation angle of the ramp",
        )
        .plausible(2.0, 89.0)
        .below(Bound::Exclusive(90.0))
        .stated(),
        p(
            "pivot_x",
            "l1",
            "l_1",
            "m",
            -0.2,
            "pivot P offset from C along x",
        )
        .plausible(-20.0, 20.0)
        .any(),
        p("pivot_z", "l7", "l_7", "m", 1.5, "pivot P height above C")
        .plausible(-5.0, 10.0).any(),
        p(
            "turret_x",
            "l2",
            "l_2",
            "m",
            -0.5,
            "top construction E and carriage L offset from C along x",
        )
        .plausible(-20.0, 20.0)
        .any(),
        p("turret_z", "l11", "l_{11}", "m", 0.7, "E height above C")
        .plausible(-5.0, 10.0).any(),
        p("carriage_z", "l8", "l_8", "m", 1.1, "L height above C")
        .plausible(-5.0, 10.0).any(),
        p("support_a", "l3", "l_3", "m", 2.8, "C to support A")
        .plausible(0.2, 20.0),
        p("support_d", "l4", "l_4", "m", 2.4, "C to support D")
        .plausible(0.2, 20.0),
        p("cm_height", "l6", "l_6", "m", 1.2, "C above the ground")
        .plausible(0.1, 10.0),
        p(
            "ramp_support",
            "l9",
            "l_9",
            "m",
            2.5,
            "pivot to the elevating cylinder, along the ramp",
        )
        .plausible(0.1, 40.0)
        .below(Bound::Key("ramp_length".into())),
        p("ramp_length", "l10", "l_{10}", "m", 6.3, "ramp length")
        .plausible(0.5, 40.0).stated(),
    ]
}

/// Declare the reference table's parameter `key` in a model.
pub fn parameter(m: &mut Model, key: &str) -> Atom {
    let spec = reference_parameters()
        .into_iter()
        .find(|p| p.key == key)
        .unwrap_or_else(|| panic!("{key} is not a launcher parameter"));
    m.parameter(spec)
}

/// Declare the shared coordinates, parameters and inputs, and build the kinematics.
pub fn declare(m: &mut Model, layout: Layout) -> Result<Launcher, String> {
    let deg = parse!("pi") / Atom::num(180);
    let mut values = std::collections::HashMap::new();
    for spec in reference_parameters() {
        let key = spec.key;
        // The launcher without a rocket has no rocket to weigh or rub.
        if !layout.rocket && matches!(key, "rocket_mass" | "friction") {
            continue;
        }
        values.insert(key, m.parameter(spec));
    }
    let p = |key: &str| values.get(key).cloned().unwrap_or_else(|| Atom::num(0));
    let (g, m1, m6, m2, m3, rho_a, m5) = (
        p("gravity"),
        p("chassis_mass"),
        p("stabilizer_mass"),
        p("turret_mass"),
        p("carriage_mass"),
        p("ramp_mass_per_length"),
        p("rocket_mass"),
    );
    let (c, cs, l5, e_mod, i_y, mu, elevation) = (
        p("ground_stiffness"),
        p("girder_stiffness"),
        p("girder_arm"),
        p("ramp_modulus"),
        p("ramp_area_moment"),
        p("friction"),
        p("elevation_deg"),
    );
    let w_r = p("ramp_section_modulus");
    let (l1, l7, l2, l11, l8, l3, l4, l6, l9, l10) = (
        p("pivot_x"),
        p("pivot_z"),
        p("turret_x"),
        p("turret_z"),
        p("carriage_z"),
        p("support_a"),
        p("support_d"),
        p("cm_height"),
        p("ramp_support"),
        p("ramp_length"),
    );

    // Coordinates, with the range of their small-motion assumptions.
    let (xi0, dxi0) = m.coordinate(
        "xi0",
        "\\xi_0",
        "heave of C, up positive, from the unloaded configuration",
        "m",
        Some(&l6 / Atom::num(10)),
    );
    let (xi1, dxi1) = m.coordinate(
        "xi1",
        "\\xi_1",
        "pitch of the bottom construction",
        "rad",
        Some(Atom::num(1) / Atom::num(20)),
    );
    let xi2 = if layout.rocket {
        m.coordinate(
            "xi2",
            "\\xi_2",
            "rocket travel along the ramp from the pivot P",
            "m",
            None,
        )
        .0
    } else {
        Atom::num(0)
    };
    let mut ramp = vec![];
    let mut dramp = vec![];
    for k in 0..layout.ramp_modes {
        let key = format!("xi{}", k + 3);
        let (description, latex) = if k == 0 {
            (
                "ramp-tip deflection normal to the ramp, away from the ground".to_string(),
                "\\xi_3".to_string(),
            )
        } else {
            (
                format!(
                    "amplitude of ramp shape function {} (zero at the tip)",
                    k + 1
                ),
                format!("\\xi_{{{}}}", k + 3),
            )
        };
        let (a, da) = m.coordinate(&key, &latex, &description, "m", Some(&l10 / Atom::num(20)));
        ramp.push(a);
        dramp.push(da);
    }
    let xi2_plus = (layout.rocket && layout.ramp_modes >= 2)
        .then(|| m.plus_variable("xi2_past_support", &xi2, l9.clone()));
    let rocket_chain_wanted = layout.rocket && layout.rocket_symbols;

    // Weights, as the paper writes its potential energies.
    let g1 = m.shorthand("G1", "G_1", &m1 * &g, "weight of the bottom construction");
    let g2 = m.shorthand("G2", "G_2", &m2 * &g, "weight of the top construction");
    let g3 = m.shorthand("G3", "G_3", &m3 * &g, "weight of the carriage");
    let q4 = m.shorthand("q4", "q_4", &rho_a * &g, "ramp weight per length");
    let g4 = m.shorthand("G4", "G_4", &q4 * &l10, "ramp weight");
    let g5 = if layout.rocket {
        m.shorthand("G5", "G_5", &m5 * &g, "rocket weight")
    } else {
        Atom::num(0)
    };
    let g6 = m.shorthand("G6", "G_6", &m6 * &g, "weight of each stabilizer");
    let alpha = m.shorthand("alpha", "\\alpha", &elevation * deg, "elevation [rad]");

    // Inputs: the thrust F_p(t), whether the rocket slides (1) or is held (0), and whether
    // each support touches the ground (1) or has left it (0).
    let (thrust, sliding) = if layout.rocket {
        (
            m.input("thrust", "F_p", "rocket thrust along the ramp [N]", 0.0),
            m.input(
                "sliding",
                "s",
                "1 while the rocket slides (friction on), 0 while held",
                0.0,
            ),
        )
    } else {
        (Atom::num(0), Atom::num(0))
    };
    let contact_a = m.input(
        "contact_a",
        "u_A",
        "1 while support A touches the ground, 0 once it has left it",
        1.0,
    );
    let contact_d = m.input(
        "contact_d",
        "u_D",
        "1 while support D touches the ground, 0 once it has left it",
        1.0,
    );

    // Body points, linearised in ξ1 as the paper's (7)-(11): r = (dx − dz ξ1, l6 + ξ0 + dz + dx ξ1).
    let body = |dx: &Atom, dz: &Atom| Vec2::new(dx - dz * &xi1, &l6 + &xi0 + dz + dx * &xi1);
    let zero = Atom::num(0);
    // Ramp angle β = α − ξ1, exact (15)-(19).
    let beta = &alpha - &xi1;
    let (sin_b, cos_b) = (beta.sin(), beta.cos());
    let mut l = Launcher {
        point_c: body(&zero, &zero),
        point_a: body(&l3, &zero),
        point_d: body(&(-&l4), &zero),
        point_e: body(&l2, &l11),
        point_l: body(&l2, &l8),
        point_p: body(&l1, &l7),
        tangent: Vec2::new(-&cos_b, sin_b.clone()),
        normal: Vec2::new(sin_b.clone(), cos_b.clone()),
        beta,
        sin_b,
        cos_b,
        lambda: symbol!("lambda"),
        lambda_plus: symbol!("lambda_past_support"),
        xi2_plus,
        modes: layout.ramp_modes,
        rocket_chain: None,
        xi0,
        xi1,
        xi2,
        ramp,
        dramp,
        dxi0,
        dxi1,
        g,
        m1,
        m6,
        m2,
        m3,
        m5,
        rho_a,
        c,
        cs,
        l5,
        e_mod,
        i_y,
        w_r,
        mu,
        l1,
        l2,
        l3,
        l4,
        l6,
        l7,
        l8,
        l9,
        l10,
        l11,
        g1,
        g2,
        g3,
        g4,
        g5,
        g6,
        q4,
        thrust,
        sliding,
        contact_a,
        contact_d,
    };
    if rocket_chain_wanted {
        l.rocket_chain = Some(declare_rocket_chain(m, &l)?);
    }
    Ok(l)
}

/// φ_k(ξ2) and its derivatives along ξ2 up to the third as auxiliary functions of ξ2: the
/// mass matrix needs the first, the right-hand side the second, its Jacobian the third.
fn declare_rocket_chain(m: &mut Model, l: &Launcher) -> Result<Vec<[Atom; 4]>, String> {
    let explicit = l.shapes(&At::Rocket);
    declare_chain(m, l, explicit, ("phi", "shape function"))
}

/// Functions of ξ2 (shape functions at the rocket) and their derivatives along ξ2 up to the
/// third as auxiliary symbols `<prefix><k>_at_rocket`, `…_slope_…`, `…_curvature_…`,
/// `…_third_…`, described as "<what> <k>"; returns each one's value and derivatives.
pub fn declare_chain(
    m: &mut Model,
    l: &Launcher,
    functions: Vec<Atom>,
    (prefix, what_each): (&str, &str),
) -> Result<Vec<[Atom; 4]>, String> {
    let xi2 = m
        .coordinates
        .iter()
        .find(|c| c.key == "xi2")
        .map(|c| c.q)
        .ok_or("a chain at the rocket needs the coordinate xi2")?;
    let mut chain = vec![];
    for (k, phi) in functions.into_iter().enumerate() {
        let mut values = vec![phi];
        for _ in 0..3 {
            let next = m.partial(values.last().expect("one value"), xi2)?;
            values.push(next);
        }
        let names = ["", "_slope", "_curvature", "_third"];
        let what = ["value", "slope", "curvature", "third derivative"];
        // Nothing derived needs the fourth derivative (it would be a pulse at l9).
        let mut derivative: Option<Atom> = None;
        let mut symbols: Vec<Atom> = vec![];
        for j in (0..4).rev() {
            let s = m.auxiliary(
                &format!("{prefix}{}{}_at_rocket", k + 1, names[j]),
                &l.xi2,
                values[j].clone(),
                derivative,
                &format!(
                    "{} of {what_each} {} at the rocket, lambda = xi2",
                    what[j],
                    k + 1
                ),
            );
            derivative = Some(s.clone());
            symbols.push(s);
        }
        symbols.reverse();
        chain.push([
            symbols[0].clone(),
            symbols[1].clone(),
            symbols[2].clone(),
            symbols[3].clone(),
        ]);
    }
    Ok(chain)
}

/// ½ m |Ṙ|² of a point mass.
pub fn point_kinetic(m: &Model, mass: &Atom, r: &Vec2) -> Atom {
    let v = m.velocity(r);
    Atom::num(1) / Atom::num(2) * mass * v.dot(&v)
}

/// The terms every launcher model shares unchanged: the point masses' kinetic energy (4)
/// and the potentials Ep1–Ep6 (6)–(11) and Ep7,1 (13); with a rocket, its kinetic energy (4)
/// and Ep8 (20).
pub fn shared_terms(m: &mut Model, l: &Launcher, rocket: bool) -> Result<(), String> {
    let half = Atom::num(1) / Atom::num(2);
    let (xi0, xi1) = (&l.xi0, &l.xi1);
    let points = [
        ("Ek1", "bottom construction C", &l.m1, &l.point_c),
        ("Ek2", "stabilizer A", &l.m6, &l.point_a),
        ("Ek2", "stabilizer D", &l.m6, &l.point_d),
        ("Ek3", "top construction E", &l.m2, &l.point_e),
        ("Ek4", "carriage L", &l.m3, &l.point_l),
    ];
    for (label, what, mass, r) in points {
        let e = point_kinetic(m, mass, r);
        m.kinetic(label, "paper (4)", what, e);
    }
    if rocket {
        let s = l.rocket();
        let e = point_kinetic(m, &l.m5, &s);
        m.kinetic("Ek6", "paper (4)", "rocket S", e);
    }
    // The ground springs push only while their support touches the ground (contact inputs
    // 1); at rest and in the paper both are 1.
    m.potential(
        "Ep1",
        "paper (6)",
        "ground deformation under A and D, while each touches the ground",
        &half
            * &l.c
            * (&l.contact_a * (xi0 + &l.l3 * xi1).pow(Atom::num(2))
                + &l.contact_d * (xi0 - &l.l4 * xi1).pow(Atom::num(2))),
    );
    m.potential(
        "Ep2",
        "paper (7)",
        "bottom construction",
        &l.g1 * (&l.l6 + xi0),
    );
    m.potential(
        "Ep3",
        "paper (8)",
        "chassis-stabilizer girder",
        &half * &l.cs * &l.l5 * &l.l5 * xi1 * xi1,
    );
    m.potential(
        "Ep4",
        "paper (9)",
        "stabilizers",
        &l.g6 * (Atom::num(2) * (&l.l6 + xi0) + (&l.l3 - &l.l4) * xi1),
    );
    m.potential(
        "Ep5",
        "paper (10)",
        "top construction",
        &l.g2 * (&l.l6 + xi0 + &l.l2 * xi1 + &l.l11),
    );
    m.potential(
        "Ep6",
        "paper (11)",
        "carriage",
        &l.g3 * (&l.l6 + &l.l8 + xi0 + &l.l2 * xi1),
    );
    let curvature = curvature(l);
    let ep71 = &l.e_mod * &l.i_y / Atom::num(2)
        * l.integrate_ramp(&(&curvature * &curvature), &l.pivot(), &l.tip())?;
    m.potential("Ep7,1", "paper (13)", "ramp bending", ep71);
    if rocket {
        m.potential("Ep8", "paper (20)", "rocket weight", &l.g5 * &l.rocket().z);
    }
    Ok(())
}

/// d/dλ of an expression in λ and (λ − l9)₊: the positive part's derivative is itself to the
/// power one less (the derivative of p^k is k p^(k−1) for k ≥ 2).
pub fn d_lambda(l: &Launcher, e: &Atom) -> Atom {
    e.derivative(l.lambda) + e.derivative(l.lambda_plus)
}

/// The curvature η″(λ) of the ramp's elastic line.
pub fn curvature(l: &Launcher) -> Atom {
    d_lambda(l, &slope(l))
}

/// The slope η′(λ) of the ramp's elastic line.
pub fn slope(l: &Launcher) -> Atom {
    d_lambda(l, &l.eta_lambda())
}

/// η′ at the tip: the slope of the elastic line, with (λ − l9)₊ = l10 − l9 there.
pub fn tip_slope(l: &Launcher) -> Atom {
    slope(l)
        .replace(Atom::var(l.lambda_plus))
        .with(&l.l10 - &l.l9)
        .replace(l.lam())
        .with(l.l10.clone())
}

/// The tension of the friction the rocket drags up the ramp below it while sliding, in the
/// compression softening (audit 3): s μ N ½∫₀^ξ2 η′² dλ, N the rocket's weight normal to the
/// ramp, with ∫₀^ξ2 φi′φj′ dλ an auxiliary function of ξ2 whose derivative is φi′(ξ2) φj′(ξ2).
pub fn friction_tension(m: &mut Model, l: &Launcher, normal: &Atom) -> Result<Atom, String> {
    let chain = l
        .rocket_chain
        .as_ref()
        .ok_or("the friction's tension needs the rocket chain")?;
    let slopes: Vec<Atom> = l
        .shapes(&At::Lambda)
        .iter()
        .map(|phi| d_lambda(l, phi))
        .collect();
    let mut tension = Atom::num(0);
    for i in 0..l.modes {
        for j in i..l.modes {
            let integral = l.integrate_ramp(&(&slopes[i] * &slopes[j]), &l.pivot(), &At::Rocket)?;
            let g = m.auxiliary(
                &format!("slope{}_slope{}_below_rocket", i + 1, j + 1),
                &l.xi2,
                integral,
                Some(&chain[i][1] * &chain[j][1]),
                &format!("int_0^xi2 phi{}' phi{}' dlambda", i + 1, j + 1),
            );
            let weight = if i == j { Atom::num(1) } else { Atom::num(2) };
            tension += weight * &l.ramp[i] * &l.ramp[j] * g;
        }
    }
    Ok(&l.sliding * &l.mu * normal * tension / Atom::num(2))
}

/// The outputs the stability criteria and the salvo need.
pub fn criteria_outputs(m: &mut Model, l: &Launcher, rocket: bool) {
    let (xi0, xi1) = (&l.xi0, &l.xi1);
    m.output(
        "ground_compression_a",
        "m",
        "docs/model.md",
        "Delta_A = -(xi0 + l3 xi1), compression of the ground under A",
        -(xi0 + &l.l3 * xi1),
    );
    m.output(
        "ground_compression_d",
        "m",
        "docs/model.md",
        "Delta_D = -(xi0 - l4 xi1), compression of the ground under D",
        -(xi0 - &l.l4 * xi1),
    );
    m.output(
        "tip_deflection",
        "m",
        "docs/model.md",
        "eta(l10), the ramp tip's deflection normal to the ramp",
        l.eta(&l.tip()),
    );
    m.output(
        "tip_direction",
        "rad",
        "docs/model.md",
        "beta + eta'(l10), the direction of the ramp's tip above the horizontal",
        &l.beta + tip_slope(l),
    );
    if rocket {
        let s = l.rocket();
        m.output(
            "rocket_x",
            "m",
            "docs/model.md",
            "horizontal position of the rocket S",
            s.x.clone(),
        );
        m.output(
            "rocket_z",
            "m",
            "docs/model.md",
            "height of the rocket S",
            s.z,
        );
    }
}

/// The dashpots of a model beside its springs: under each support, and at the girder.
pub struct Dashpots<'a> {
    /// Under each support [N s/m].
    pub ground: &'a Atom,
    /// At the girder connection [N s/m].
    pub girder: &'a Atom,
}

/// η(λ) on one side of the elevating cylinder: below it (λ ≤ l9) the positive part
/// (λ − l9)₊ is 0, above it λ − l9, so that derivatives along λ stay one-sided.
fn eta_side(l: &Launcher, above: bool) -> Atom {
    let plus = if above { l.lam() - &l.l9 } else { Atom::num(0) };
    l.eta_lambda().replace(Atom::var(l.lambda_plus)).with(plus)
}

/// The design loads (docs/model.md, "Loads"): the support and girder forces, and the ramp's
/// bending from its curvature (the paper's model).
pub fn load_outputs(m: &mut Model, l: &Launcher, dashpots: Option<Dashpots>) {
    support_outputs(m, l, dashpots);
    bending_outputs(m, l);
}

/// The force of the ground on each support and the girder's force.
pub fn support_outputs(m: &mut Model, l: &Launcher, dashpots: Option<Dashpots>) {
    let (xi0, xi1, dxi0, dxi1) = (&l.xi0, &l.xi1, &l.dxi0, &l.dxi1);
    let zero = Atom::num(0);
    let (c_d, cs_d) = dashpots.map_or((zero.clone(), zero.clone()), |d| {
        (d.ground.clone(), d.girder.clone())
    });
    // Compression Δ and its rate under each support; the spring and dashpot push while the
    // support touches the ground (its contact input is 1).
    for (name, arm, contact) in [
        ("a", l.l3.clone(), &l.contact_a),
        ("d", -&l.l4, &l.contact_d),
    ] {
        let compression = -(xi0 + &arm * xi1);
        let rate = -(dxi0 + &arm * dxi1);
        m.observe(
            &format!("support_force_{name}"),
            "N",
            "docs/model.md",
            &format!(
                "force of the ground on support {}, c Delta + cd dDelta/dt while it touches the ground (compression positive)",
                name.to_uppercase()
            ),
            contact * (&l.c * compression + &c_d * rate),
        );
    }
    m.observe(
        "girder_force",
        "N",
        "docs/model.md",
        "force in the chassis-stabilizer girder connection at arm l5, cs l5 xi1 + csd l5 xi1_dot",
        &l.cs * &l.l5 * xi1 + &cs_d * &l.l5 * dxi1,
    );
}

/// The ramp's bending in its elevation plane: the bending moment, stress and strain over the
/// cylinder and at the pivot, the shear where the ramp is supported, and the bending moment
/// along the ramp.
pub fn bending_outputs(m: &mut Model, l: &Launcher) {
    let zero = Atom::num(0);
    // M = E I η″ and V = −E I η‴, one-sided at the cylinder where the shear jumps.
    let ei = &l.e_mod * &l.i_y;
    let d = |e: &Atom, times: usize| (0..times).fold(e.clone(), |e, _| e.derivative(l.lambda));
    let at = |e: Atom, x: &Atom| e.replace(l.lam()).with(x.clone());
    let (below, above) = (eta_side(l, false), eta_side(l, true));
    let moment_support = &ei * at(d(&below, 2), &l.l9);
    m.observe(
        "ramp_bending_moment_at_support",
        "N m",
        "docs/model.md",
        "E I eta''(l9), the ramp's bending moment over the elevating cylinder (negative: hogging)",
        moment_support.clone(),
    );
    m.observe(
        "ramp_bending_moment_at_pivot",
        "N m",
        "docs/model.md",
        "E I eta''(0), the ramp's bending moment at the pivot P (the exact beam has 0 at the pin)",
        &ei * at(d(&below, 2), &zero),
    );
    m.observe(
        "ramp_bending_stress_at_support",
        "Pa",
        "docs/model.md",
        "E I eta''(l9) / W, the bending stress at the cylinder support",
        &moment_support / &l.w_r,
    );
    // What a strain gauge on the ramp's outer fibre over the cylinder reads.
    m.observe(
        "ramp_bending_strain_at_support",
        "m/m",
        "docs/model.md",
        "E I eta''(l9) / (E W), the bending strain of the ramp's outer fibre at the cylinder support (a strain gauge's reading)",
        &moment_support / (&l.e_mod * &l.w_r),
    );
    // A one-term ramp bends uniformly: its shear is zero and tells nothing.
    if l.modes >= 2 {
        shear_outputs(m, l, &ei);
    }
    // The bending moment along the ramp: eleven stations on each side of the cylinder, l9 on
    // both (where the moment's slope, the shear, jumps).
    let per_side = 10;
    let mut stations = vec![];
    for (side, start, end) in [(&below, &zero, &l.l9), (&above, &l.l9, &l.l10)] {
        for k in 0..=per_side {
            let s = Atom::num(k as i64) / Atom::num(per_side as i64);
            let x = start + (end - start) * s;
            stations.push((x.clone(), &ei * at(d(side, 2), &x)));
        }
    }
    m.field(Field {
        key: "ramp_bending_moment".into(),
        unit: "N m".into(),
        position_unit: "m".into(),
        source: "docs/model.md".into(),
        description: "E I eta''(lambda) along the ramp, from the pivot (0) to the tip (l10)".into(),
        stations,
    });
}

/// The ramp's shear force V = −E I η‴ at the pivot and on both sides of the cylinder, and its
/// jump there.
fn shear_outputs(m: &mut Model, l: &Launcher, ei: &Atom) {
    let zero = Atom::num(0);
    let d3 = |e: &Atom| {
        e.derivative(l.lambda)
            .derivative(l.lambda)
            .derivative(l.lambda)
    };
    let at = |e: Atom, x: &Atom| e.replace(l.lam()).with(x.clone());
    let (below, above) = (eta_side(l, false), eta_side(l, true));
    let shear_below = -(ei * at(d3(&below), &l.l9));
    let shear_above = -(ei * at(d3(&above), &l.l9));
    m.observe(
        "ramp_shear_force_at_pivot",
        "N",
        "docs/model.md",
        "-E I eta'''(0), the ramp's shear force at the pivot P",
        -(ei * at(d3(&below), &zero)),
    );
    m.observe(
        "ramp_shear_force_below_support",
        "N",
        "docs/model.md",
        "-E I eta'''(l9-), the ramp's shear force just below the elevating cylinder",
        shear_below.clone(),
    );
    m.observe(
        "ramp_shear_force_above_support",
        "N",
        "docs/model.md",
        "-E I eta'''(l9+), the ramp's shear force just above the elevating cylinder",
        shear_above.clone(),
    );
    // The exact beam's shear jumps by the cylinder's force at l9. A sum of smooth shape
    // functions spreads the rocket's point load over the span instead, so this misses the
    // force by part of the rocket's load; `cylinder_force` is the ramp's balance.
    m.observe(
        "ramp_shear_jump_at_support",
        "N",
        "docs/model.md",
        "V(l9-) - V(l9+), the jump of the shear force at the elevating cylinder (the cylinder's force in the exact beam; see cylinder_force)",
        shear_below - shear_above,
    );
}

/// The ramp as one body, held at the pivot P and by the elevating cylinder at l9: the reaction
/// of the top construction at P and the cylinder's force, from the balance of the momentum and
/// of the moment of momentum about P of everything the ramp carries (itself, the rocket while
/// it rides on it, unfired rockets of mass `riding` at P). Friction, the latch and bending are
/// internal to it; the weights and the thrust are the forces from outside. This holds for a
/// ramp whose kinetic energy is that of every moving point (the complete model's), not for
/// the paper's, which keeps only the vibration and the rotation about P.
pub fn pivot_reaction(
    m: &mut Model,
    l: &Launcher,
    riding: &Atom,
    rocket: bool,
) -> Result<(), String> {
    let ramp = l.ramp_point(&At::Lambda);
    let v = m.velocity(&ramp);
    let v_p = m.velocity(&l.point_p);
    let arm = ramp.minus(&l.point_p);
    // Momentum p and moment of momentum H_P = Σ (r − P) × m v.
    let mut momentum = Vec2::new(
        &l.rho_a * l.integrate_ramp(&v.x, &l.pivot(), &l.tip())?,
        &l.rho_a * l.integrate_ramp(&v.z, &l.pivot(), &l.tip())?,
    )
    .plus(&v_p.scaled(riding));
    let mut moment_of_momentum =
        &l.rho_a * l.integrate_ramp(&arm.cross(&v), &l.pivot(), &l.tip())?;
    // The weights' moment about P, −w (r − P)_x for a weight w, and the external force.
    let mut weight = &l.q4 * &l.l10 + riding * &l.g;
    let mut moment = -(&l.q4 * l.integrate_ramp(&arm.x, &l.pivot(), &l.tip())?);
    let mut thrust = Vec2::new(Atom::num(0), Atom::num(0));
    if rocket {
        let s = l.rocket();
        let v_s = m.velocity(&s);
        let s_arm = s.minus(&l.point_p);
        momentum = momentum.plus(&v_s.scaled(&l.m5));
        moment_of_momentum += &l.m5 * s_arm.cross(&v_s);
        weight += &l.g5;
        thrust = l.tangent.scaled(&l.thrust);
        moment += -(&l.g5 * &s_arm.x) + s_arm.cross(&thrust);
    }
    let rate = |e: &Atom| m.time_derivative(e);
    let (dp_x, dp_z, dh) = (
        rate(&momentum.x)?,
        rate(&momentum.z)?,
        rate(&moment_of_momentum)?,
    );
    // Moments about the moving point P: M_P = dH_P/dt + v_P × p. The cylinder pushes along n
    // at l9 e, whose moment is l9 F (e × n) = −l9 F: moment − l9 F = dH_P/dt + v_P × p.
    let cylinder = (moment - dh - v_p.cross(&momentum)) / &l.l9;
    // R + F n = dp/dt − (weight and thrust): along e (n · e = 0) and along n (n · n = 1),
    // written so that no sin² + cos² is left to expand.
    let unbalanced = Vec2::new(dp_x - &thrust.x, dp_z + &weight - &thrust.z);
    let along = unbalanced.dot(&l.tangent);
    let normal = unbalanced.dot(&l.normal) - &cylinder;
    m.observe_accelerated(
        "cylinder_force",
        "N",
        "docs/model.md",
        "force of the elevating cylinder on the ramp along the upper normal n, from the ramp's balance of the moment of momentum about P",
        cylinder,
    );
    m.observe_accelerated(
        "pivot_force_along_ramp",
        "N",
        "docs/model.md",
        "force of the top construction on the ramp at P along e, up the ramp (momentum balance)",
        along,
    );
    m.observe_accelerated(
        "pivot_force_normal",
        "N",
        "docs/model.md",
        "force of the top construction on the ramp at P along the upper normal n (momentum balance)",
        normal,
    );
    Ok(())
}

/// The ramp's bending moment and shear from the loads on it (force summation), for a ramp
/// whose kinetic energy is that of every moving point (as `pivot_reaction`'s): at a section
/// λ*, the balance of what lies beyond it towards the tip, which carries the weight and the
/// inertia of the ramp's mass there, the rocket's load while the rocket is beyond, and the
/// cylinder's force F for a section below the cylinder:
///
///   M(λ*) = ∫_λ*^l10 (λ − λ*) q_n dλ + (ξ2 − λ*)₊ P_n + [λ* < l9] (l9 − λ*) F,
///   V(λ*) = ∫_λ*^l10 q_n dλ + [ξ2 > λ*] P_n + [λ* < l9] F,
///
/// q_n = −q4 n_z − ρA n·r̈(λ) the load per length along n, P_n = −G5 n_z − m5 n·S̈ the
/// rocket's load on the ramp along n, and F such that the pin at P carries no moment,
/// M(0) = 0. This is the beam of small deflections, as the hand statics are: the arms are
/// along the undeflected ramp and the axial loads (thrust, friction, the latch) bend it not,
/// so F differs from `cylinder_force` (the deflected ramp's balance) by the deflection's
/// share of the arms, ~1e-4. At rest it is the ramp's statics for any number of shape
/// functions; in motion the shape functions enter only through the inertia, an integral of
/// them, which converges much faster than their curvature E I η″ (docs/model.md, "Loads").
pub fn force_summation_bending(m: &mut Model, l: &Launcher, rocket: bool) -> Result<(), String> {
    let n = &l.normal;
    // n·R̈(λ) = Σ_k C_k b_k(λ), b_k the monomials λ^i (λ − l9)₊^j of the shape functions and
    // C_k of the state and the accelerations, named once.
    let ramp = l.ramp_point(&At::Lambda);
    let v = m.velocity(&ramp);
    let a = Vec2::new(m.time_derivative(&v.x)?, m.time_derivative(&v.z)?);
    let powers = [l.lam(), Atom::var(l.lambda_plus)];
    let across = crate::lagrange::simplify(&n.dot(&a));
    let mut inertia = vec![];
    for (k, (monomial, c)) in across
        .coefficient_list::<u8>(&powers)
        .into_iter()
        .enumerate()
    {
        let c = m.name(
            &format!("ramp_normal_acceleration_{k}"),
            c,
            &format!("the coefficient of {monomial} in the ramp's acceleration across it, n·R̈(λ)"),
        );
        inertia.push((monomial, c));
    }
    let rocket = if rocket {
        let s = l.rocket();
        let v_s = m.velocity(&s);
        let a_s = Vec2::new(m.time_derivative(&v_s.x)?, m.time_derivative(&v_s.z)?);
        Some(crate::lagrange::simplify(&n.dot(&a_s)))
    } else {
        None
    };
    bending_from_loads(
        m,
        l,
        Across {
            inertia,
            up: n.z.clone(),
            rocket,
        },
    )
}

/// What the force summation reads of a model's ramp, across it (along its upper normal n in
/// the elevation plane): its acceleration n·R̈(λ) = Σ_k C_k b_k(λ) as (b_k, C_k), b_k
/// functions of λ and C_k of the state and the accelerations; n's upward component n_z (the
/// weights' share across the ramp); the rocket's acceleration across it, n·S̈, if it rides.
pub struct Across {
    pub inertia: Vec<(Atom, Atom)>,
    pub up: Atom,
    pub rocket: Option<Atom>,
}

/// The ramp's bending moment, stress and shear over the cylinder and at the pivot, and the
/// moment along it, from the loads across it (`force_summation_bending`).
pub fn bending_from_loads(m: &mut Model, l: &Launcher, across: Across) -> Result<(), String> {
    let Across {
        inertia,
        up,
        rocket,
    } = across;
    let one = Atom::num(1);
    // −ρA n·∫_x^l10 w(λ) R̈ dλ, w = λ − x (the moment) or 1 (the shear), for a section at x
    // below the cylinder (its positive part 0) or above it.
    let beyond = |x: &Atom, below: bool, moment: bool| -> Result<Atom, String> {
        let plus = if below { Atom::num(0) } else { x - &l.l9 };
        let lower = At::Point(x.clone(), plus);
        let w = if moment { l.lam() - x } else { one.clone() };
        let mut sum = Atom::num(0);
        for (b, c) in &inertia {
            sum += l.integrate_ramp(&(&w * b), &lower, &l.tip())? * c;
        }
        let to_tip = &l.l10 - x;
        let weight = if moment {
            &to_tip * &to_tip / Atom::num(2)
        } else {
            to_tip
        };
        Ok(-(&l.rho_a * sum) - &l.q4 * &up * weight)
    };
    let rocket_load = rocket.map(|across| {
        m.name(
            "rocket_load_on_ramp",
            -(&l.g5 * &up) - &l.m5 * across,
            "the rocket's load on the ramp along n: its weight less its inertia",
        )
    });
    let zero = Atom::num(0);
    // The cylinder's force: the moment at the pin of everything but it, over its arm.
    let mut pin = beyond(&zero, true, true)?;
    if let Some(p) = &rocket_load {
        pin += &l.xi2 * p;
    }
    let cylinder = m.name(
        "cylinder_force_small_deflection",
        -(pin / &l.l9),
        "the cylinder's force on the ramp along n for which the pin carries no moment (small deflections)",
    );
    // A section's moment and shear at x (below the cylinder or not); the rocket's share
    // through (ξ2 − x)₊ and its step [ξ2 > x], a plus variable per section.
    let mut gates: Vec<(Atom, Atom, Atom)> = vec![];
    let mut at = |m: &mut Model, x: &Atom, below: bool| -> Result<(Atom, Atom), String> {
        let (mut moment, mut shear) = (beyond(x, below, true)?, beyond(x, below, false)?);
        if below {
            moment += (&l.l9 - x) * &cylinder;
            shear += cylinder.clone();
        }
        if let Some(p) = &rocket_load {
            let (u, step) = match gates.iter().find(|(at, _, _)| at == x) {
                Some((_, u, step)) => (u.clone(), step.clone()),
                None => {
                    let name = format!("rocket_beyond_section{}", gates.len());
                    let u = m.plus_variable(&name, &l.xi2, x.clone());
                    let step = Atom::var(symbol!(&format!("{name}_step")));
                    gates.push((x.clone(), u.clone(), step.clone()));
                    (u, step)
                }
            };
            moment += u * p;
            shear += step * p;
        }
        Ok((moment, shear))
    };
    let (moment_support, _) = at(m, &l.l9, false)?;
    m.observe_accelerated(
        "ramp_bending_moment_at_support",
        "N m",
        "docs/model.md",
        "the ramp's bending moment over the elevating cylinder from the loads beyond it, the overhang's weight and inertia and the rocket's load (negative: hogging)",
        moment_support.clone(),
    );
    m.observe_accelerated(
        "ramp_bending_stress_at_support",
        "Pa",
        "docs/model.md",
        "M(l9) / W, the bending stress at the cylinder support",
        &moment_support / &l.w_r,
    );
    let (_, shear_pivot) = at(m, &zero, true)?;
    let (_, shear_below) = at(m, &l.l9, true)?;
    let (_, shear_above) = at(m, &l.l9, false)?;
    for (key, what, value) in [
        ("ramp_shear_force_at_pivot", "at the pivot P", shear_pivot),
        (
            "ramp_shear_force_below_support",
            "just below the elevating cylinder",
            shear_below,
        ),
        (
            "ramp_shear_force_above_support",
            "just above the elevating cylinder",
            shear_above,
        ),
    ] {
        m.observe_accelerated(
            key,
            "N",
            "docs/model.md",
            &format!("the ramp's shear force {what}, from the loads beyond it (force summation)"),
            value,
        );
    }
    // What a strain gauge on the outer fibre over the cylinder reads: the shape functions'
    // curvature (it converges slower than the moment above; a fit reads it as a channel).
    let ei = &l.e_mod * &l.i_y;
    // η″ just below l9, where (λ − l9)₊ is 0.
    let curvature_at_support = curvature(l)
        .replace(Atom::var(l.lambda_plus))
        .with(Atom::num(0))
        .replace(l.lam())
        .with(l.l9.clone());
    m.observe(
        "ramp_bending_strain_at_support",
        "m/m",
        "docs/model.md",
        "E I eta''(l9) / (E W), the bending strain of the ramp's outer fibre at the cylinder support from the shape functions' curvature (a strain gauge's reading)",
        &ei * curvature_at_support / (&l.e_mod * &l.w_r),
    );
    // The moment along the ramp at eleven stations on each side of the cylinder, l9 on both.
    let per_side = 10;
    let mut stations = vec![];
    for (below, start, end) in [(true, &zero, &l.l9), (false, &l.l9, &l.l10)] {
        for k in 0..=per_side {
            let s = Atom::num(k as i64) / Atom::num(per_side as i64);
            let x = start + (end - start) * s;
            // 0 at the pin (the cylinder's force is the one that makes it so) and at the
            // free tip, exactly: a difference that rounds to 1e-12 would look like motion.
            let value = if (below && k == 0) || (!below && k == per_side) {
                zero.clone()
            } else {
                at(m, &x, below)?.0
            };
            stations.push((x, value));
        }
    }
    m.field(Field {
        key: "ramp_bending_moment".into(),
        unit: "N m".into(),
        position_unit: "m".into(),
        source: "docs/model.md".into(),
        description: "the ramp's bending moment along it from the loads beyond each station (force summation), from the pivot (0) to the tip (l10)".into(),
        stations,
    });
    Ok(())
}
