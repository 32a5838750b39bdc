//! The spatial launcher: the complete model's launcher in space. The chassis heaves, pitches
//! and rolls on four supports (left and right at A and at D); the turret turns about the
//! vertical axis to an azimuth, with a torsional compliance giving a yaw coordinate; the pack
//! bends in its elevation plane (the complete model's shape functions) and laterally (as a
//! cantilever from the trunnions); the rocket slides in a tube at lateral and vertical offsets
//! from the pack's axis. With azimuth 0, the central tube and each side's support at half the
//! planar support's stiffness and damping, its Lagrangian is even in the lateral coordinates
//! and equals the complete model's at zero: the planar model is recovered term by term
//! (docs/dev/spatial-plan.md).

use symbolica::atom::{Atom, AtomCore};
use symbolica::{parse, symbol};

use crate::model::{Model, ParameterSpec, Vec3};
use crate::models::geometry::{
    bending_from_loads, d_lambda, declare, declare_chain, friction_tension, legendre, slope,
    tip_slope, Across, At, Launcher, Layout,
};

/// The model's name for a number of shape functions in each plane, with the sliding rocket
/// or without (the launcher between the rockets of a salvo): `spatial`, `spatial_4`,
/// `spatial_free`.
pub fn name(ramp_modes: usize, rocket: bool) -> String {
    let base = if rocket { "spatial" } else { "spatial_free" };
    if ramp_modes == 1 {
        base.into()
    } else {
        format!("{base}_{ramp_modes}")
    }
}

/// One of the four supports.
struct Support {
    name: &'static str,
    /// At A (x = l3) or at D (x = −l4).
    a_end: bool,
    /// Left (y = +b) or right (y = −b).
    side: i64,
    /// Its spring's and dashpot's keys and symbols.
    stiffness: (&'static str, &'static str),
    damping: (&'static str, &'static str),
}

const SUPPORTS: [Support; 4] = [
    Support {
        name: "a_left",
        a_end: true,
        side: 1,
        stiffness: ("ground_stiffness_a_left", "c_AL"),
        damping: ("ground_damping_a_left", "cd_AL"),
    },
    Support {
        name: "a_right",
        a_end: true,
        side: -1,
        stiffness: ("ground_stiffness_a_right", "c_AR"),
        damping: ("ground_damping_a_right", "cd_AR"),
    },
    Support {
        name: "d_left",
        a_end: false,
        side: 1,
        stiffness: ("ground_stiffness_d_left", "c_DL"),
        damping: ("ground_damping_d_left", "cd_DL"),
    },
    Support {
        name: "d_right",
        a_end: false,
        side: -1,
        stiffness: ("ground_stiffness_d_right", "c_DR"),
        damping: ("ground_damping_d_right", "cd_DR"),
    },
];

/// The turret's frame: x_t along the line of fire's opposite (the planar x at azimuth 0),
/// turned by the azimuth θ0 from the chassis' frame. Every energy is written in it (a turn by
/// a constant angle changes no speed and no height), so that θ0 enters only the positions of
/// the chassis' points and no product of its sine and cosine has to cancel.
struct Turret {
    cos: Atom,
    sin: Atom,
}

impl Turret {
    /// A chassis offset (dx, dy) in the turret's frame.
    fn chassis_to_turret(&self, dx: &Atom, dy: &Atom) -> (Atom, Atom) {
        (
            dx * &self.cos + dy * &self.sin,
            -(dx * &self.sin) + dy * &self.cos,
        )
    }

    /// A turret-frame (x, y) in the chassis' frame.
    fn turret_to_chassis(&self, x: &Atom, y: &Atom) -> (Atom, Atom) {
        (x * &self.cos - y * &self.sin, x * &self.sin + y * &self.cos)
    }
}

/// The spatial kinematics beside the planar launcher's symbols.
struct Space {
    /// The roll's rate φ̇, the yaw ψ and its rate.
    droll: Atom,
    yaw: Atom,
    dyaw: Atom,
    /// The lateral amplitudes ζk (ζ1 the lateral tip deflection) and their rates.
    lateral: Vec<Atom>,
    dlateral: Vec<Atom>,
    /// The pack's unit vectors in the world: tangent e, upper normal n, lateral w = e × n (to the right looking along the line of fire).
    e: Vec3,
    n: Vec3,
    w: Vec3,
    /// The pivot P.
    pivot: Vec3,
    /// The tube's offsets from the pack's axis.
    tube_y: Atom,
    tube_z: Atom,
    /// χ_k(ξ2), the lateral shapes at the rocket, as auxiliary symbols.
    chain: Vec<Atom>,
}

/// χ_k(ξ2) and its derivatives along ξ2 up to the third as auxiliary functions of ξ2 (as the
/// elevation plane's φ_k(ξ2) are): written out, products of these polynomials in ξ2 make
/// every term of M and f of the rocket's row many times longer.
fn lateral_chain(m: &mut Model, l: &Launcher) -> Result<Vec<Atom>, String> {
    let shapes = Space::lateral_shapes(l, &l.xi2);
    let chain = declare_chain(m, l, shapes, ("chi", "lateral shape function"))?;
    Ok(chain.into_iter().map(|[value, ..]| value).collect())
}

impl Space {
    /// A point of the launcher with turret-frame offset (u, v, w) from C, carried by the heave
    /// ξ0 and the tilt (ξ1 about the turret's lateral axis, φ about its x axis), linearised in
    /// the tilt as the planar model linearises ξ1.
    fn body(l: &Launcher, roll: &Atom, (u, v, w): (&Atom, &Atom, &Atom)) -> Vec3 {
        Vec3::new(
            u - w * &l.xi1,
            v - w * roll,
            &l.l6 + &l.xi0 + w + u * &l.xi1 + v * roll,
        )
    }

    /// A direction of the pack at elevation β (exact, as the planar β = α − ξ1) in the
    /// turret's frame, rolled by φ about x_t and yawed by ψ about the vertical, both small and
    /// linearised: v + φ x̂ × v + ψ ẑ × v.
    fn direction(roll: &Atom, yaw: &Atom, [x, y, z]: [Atom; 3]) -> Vec3 {
        Vec3::new(&x - yaw * &y, &y - roll * &z + yaw * &x, &z + roll * &y)
    }

    /// The lateral shape functions at λ = x: a cantilever from the pivot. χ1 = s²(3 − s)/2
    /// (χ1(l10) = 1, the tip-load shape), χk = s²(1 − s) P_(k−2)(2s − 1) (zero at the tip).
    fn lateral_shapes(l: &Launcher, x: &Atom) -> Vec<Atom> {
        let s = x / &l.l10;
        let s2 = &s * &s;
        let mut out = vec![&s2 * (Atom::num(3) - &s) / Atom::num(2)];
        let y = Atom::num(2) * &s - Atom::num(1);
        for k in 2..=l.modes {
            out.push(&s2 * (Atom::num(1) - &s) * legendre(k - 2, &y));
        }
        out
    }

    /// ζ at λ = x.
    fn zeta(&self, l: &Launcher, x: &Atom) -> Atom {
        Self::lateral_shapes(l, x)
            .iter()
            .zip(&self.lateral)
            .fold(Atom::num(0), |acc, (chi, z)| acc + chi * z)
    }

    /// ζ at the rocket, its shape values the auxiliary symbols of `lateral_chain`.
    fn zeta_at_rocket(&self) -> Atom {
        self.chain
            .iter()
            .zip(&self.lateral)
            .fold(Atom::num(0), |acc, (chi, z)| acc + chi * z)
    }

    /// The pack's point at a place along it: P + λ e + η n + ζ w.
    fn pack_point(&self, l: &Launcher, at: &At, zeta: &Atom) -> Vec3 {
        let (x, _) = l.resolve(at);
        self.pivot
            .plus(&self.e.scaled(&x))
            .plus(&self.n.scaled(&l.eta(at)))
            .plus(&self.w.scaled(zeta))
    }

    /// The rocket in its tube: the pack's point at ξ2, offset in the section.
    fn rocket(&self, l: &Launcher) -> Vec3 {
        let zeta = self.zeta_at_rocket();
        self.pack_point(l, &At::Rocket, &zeta)
            .plus(&self.w.scaled(&self.tube_y))
            .plus(&self.n.scaled(&self.tube_z))
    }
}

fn zero_vector() -> Vec3 {
    Vec3::new(Atom::num(0), Atom::num(0), Atom::num(0))
}

/// One function g(λ) of the pack's deflected line R(λ) = P + λ e + Σ a_k φ_k n + Σ ζ_k χ_k w,
/// with what it multiplies in R − P.
struct PackTerm {
    name: String,
    latex: String,
    g: Atom,
    /// b in R − P = Σ g b.
    position: Vec3,
}

/// The pack's line as a sum over functions of λ alone, g = (1, λ, φ_k, χ_k), with the
/// weights W_ij = ∫ g_i g_j dλ as shorthands of the lengths. Every integral over the pack of
/// a product of positions and velocities is then a sum over pairs of terms times a weight:
/// expanding such a product before integrating multiplies every pair of these sums out with
/// the weights written in full, which with four shape functions in each plane took minutes.
struct PackBasis {
    terms: Vec<PackTerm>,
    /// W_ij, symmetric; zero where the integral vanishes.
    weights: Vec<Vec<Atom>>,
}

impl PackBasis {
    fn new(m: &mut Model, l: &Launcher, space: &Space) -> Result<PackBasis, String> {
        let lam = l.lam();
        let mut terms = vec![
            PackTerm {
                name: "1".into(),
                latex: "1".into(),
                g: Atom::num(1),
                position: zero_vector(),
            },
            PackTerm {
                name: "lam".into(),
                latex: "\\lambda".into(),
                g: lam.clone(),
                position: space.e.clone(),
            },
        ];
        for (k, phi) in l.shapes(&At::Lambda).into_iter().enumerate() {
            terms.push(PackTerm {
                name: format!("phi{}", k + 1),
                latex: format!("\\varphi_{}", k + 1),
                g: phi,
                position: space.n.scaled(&l.ramp[k]),
            });
        }
        for (k, chi) in Space::lateral_shapes(l, &lam).into_iter().enumerate() {
            terms.push(PackTerm {
                name: format!("chi{}", k + 1),
                latex: format!("\\chi_{}", k + 1),
                g: chi,
                position: space.w.scaled(&space.lateral[k]),
            });
        }
        let n = terms.len();
        let mut weights = vec![vec![Atom::num(0); n]; n];
        for i in 0..n {
            for j in i..n {
                let (a, b) = (&terms[i], &terms[j]);
                let weight = l.integrate_ramp(&(&a.g * &b.g), &l.pivot(), &l.tip())?;
                if weight == Atom::num(0) {
                    continue;
                }
                let weight = m.shorthand(
                    &format!("W_{}_{}", a.name, b.name),
                    &format!("W_{{{} {}}}", a.latex, b.latex),
                    weight,
                    &format!("pack weight int {} {} dlambda", a.name, b.name),
                );
                weights[i][j] = weight.clone();
                weights[j][i] = weight;
            }
        }
        Ok(PackBasis { terms, weights })
    }

    /// The points that carry the pack's mass, Ṙ = Σ g ṙ: the pivot P for g = 1, b in
    /// R − P = Σ g b for the others.
    fn carriers(&self, pivot: &Vec3) -> Vec<Vec3> {
        self.terms
            .iter()
            .map(|t| {
                if t.g == Atom::num(1) {
                    pivot.clone()
                } else {
                    t.position.clone()
                }
            })
            .collect()
    }

    /// ∫ v(λ) dλ for v = Σ g_j v_j: Σ_j W_1j v_j (g_1 = 1).
    fn integral(&self, of: impl Fn(&PackTerm) -> &Vec3) -> Vec3 {
        self.terms
            .iter()
            .zip(&self.weights[0])
            .fold(zero_vector(), |acc, (t, w)| acc.plus(&of(t).scaled(w)))
    }
}

fn kinetic(m: &Model, mass: &Atom, r: &Vec3) -> Atom {
    let v = m.velocity3(r);
    Atom::num(1) / Atom::num(2) * mass * v.dot(&v)
}

/// State the spatial model with N shape functions in each plane; without the rocket
/// (`rocket: false`) the same energies carry the launcher between the rockets of a salvo.
pub fn model(ramp_modes: usize, rocket: bool) -> Result<Model, String> {
    let name = name(ramp_modes, rocket);
    let what = if rocket {
        "the rocket in an offset tube"
    } else {
        "the launcher between rockets (no sliding rocket)"
    };
    let mut m = Model::new(
        &name,
        &format!(
            "Rocket launcher in space: roll, turret yaw at an azimuth, a pack of {ramp_modes} shape function{} in each plane, {what} (docs/dev/spatial-plan.md)",
            if ramp_modes == 1 { "" } else { "s" }
        ),
        "derive/src/models/spatial.rs",
    );
    m.family = if rocket { "spatial" } else { "spatial_free" }.into();
    m.variant = ramp_modes;
    // No sensitivities yet (their parameter Jacobian would double the generated code).
    m.sensitivities = false;
    let layout = Layout {
        rocket,
        ramp_modes,
        rocket_symbols: true,
    };
    let l = declare(&mut m, layout)?;
    let half = Atom::num(1) / Atom::num(2);
    let assumed = |key, symbol, latex, unit, value, description| {
        ParameterSpec::positive(key, symbol, latex, unit, value, description)
    };

    // The parameters the planar model lacks (docs/dev/spatial-plan.md, all assumed).
    let b = m.parameter(
        assumed(
            "support_half_track",
            "b",
            "b",
            "m",
            1.1,
            "half the lateral distance between the left and right supports",
        )
        .plausible(0.2, 5.0),
    );
    let j_c = m.parameter(
        assumed(
            "chassis_pitch_inertia",
            "JC",
            "J_C",
            "kg m^2",
            0.0,
            "pitch inertia of the bottom construction about C (a uniform beam over the supports: m1 (l3 + l4)^2/12 unless given)",
        )
        .derived(&l.m1 * (&l.l3 + &l.l4).pow(Atom::num(2)) / Atom::num(12)),
    );
    let j_roll = m.parameter(
        assumed(
            "chassis_roll_inertia",
            "Jroll",
            "J_{roll}",
            "kg m^2",
            0.0,
            "roll inertia of the bottom construction about C (a uniform box over the track: m1 (2b)^2/12 unless given)",
        )
        .derived(&l.m1 * (Atom::num(2) * &b).pow(Atom::num(2)) / Atom::num(12)),
    );
    let j_turret = m.parameter(
        assumed(
            "turret_yaw_inertia",
            "Jt",
            "J_t",
            "kg m^2",
            4000.0,
            "yaw inertia of the turret about its vertical axis (without the pack and the rocket)",
        )
        .plausible(10.0, 1e6),
    );
    let k_yaw = m.parameter(
        assumed(
            "turret_torsion_stiffness",
            "kpsi",
            "k_\\psi",
            "N m/rad",
            5e6,
            "torsional stiffness of the slewing ring and its drive against the turret's yaw",
        )
        .plausible(1e4, 1e10),
    );
    let i_z = m.parameter(
        assumed(
            "ramp_lateral_area_moment",
            "Iz",
            "I_{z,r}",
            "m^4",
            2.0e-4,
            "area moment of the pack against lateral bending",
        )
        .plausible(1e-7, 0.1),
    );
    let azimuth = m.parameter(
        assumed(
            "azimuth_deg",
            "az_deg",
            "\\theta_0",
            "deg",
            0.0,
            "turret azimuth: 0 fires over the D end along the chassis axis (the planar case), 90 over the right side",
        )
        .any()
        .plausible(-360.0, 360.0),
    );
    let offset = |key, symbol, latex, description| {
        ParameterSpec::positive(key, symbol, latex, "m", 0.0, description)
            .any()
            .plausible(-2.0, 2.0)
    };
    let (tube_y, tube_z) = if rocket {
        (
            m.parameter(offset(
                "tube_lateral_offset",
                "yt",
                "y_t",
                "the rocket's tube from the pack's axis, to the right of the line of fire",
            )),
            m.parameter(offset(
                "tube_vertical_offset",
                "zt",
                "z_t",
                "the rocket's tube from the pack's axis, along the pack's upper normal",
            )),
        )
    } else {
        (Atom::num(0), Atom::num(0))
    };
    let zero_ok = |key, symbol, latex, unit, description| {
        ParameterSpec::positive(key, symbol, latex, unit, 0.0, description).at_least(0.0)
    };
    let c_d = m.parameter(zero_ok(
        "ground_damping",
        "cd",
        "c_d",
        "N s/m",
        "dashpot under each support of the planar model (each side's support has half unless given)",
    ));
    let cs_d = m.parameter(zero_ok(
        "girder_damping",
        "csd",
        "c_{s,d}",
        "N s/m",
        "dashpot of the chassis-stabilizer girder connection (arm l5)",
    ));
    let beta_r = m.parameter(zero_ok(
        "ramp_damping",
        "betar",
        "\\beta_r",
        "s",
        "stiffness-proportional damping of the pack's bending in both planes",
    ));
    let m_r = m.parameter(zero_ok(
        "riding_mass",
        "mr",
        "m_r",
        "kg",
        "unfired rockets riding in the pack at the pivot P (a salvo)",
    ));
    // Each support's spring and dashpot: half the planar support's unless given.
    let mut springs = vec![];
    for support in &SUPPORTS {
        let (key, symbol) = support.stiffness;
        let k = m.parameter(
            assumed(
                key,
                symbol,
                symbol,
                "N/m",
                0.0,
                "ground spring under this support (half the planar ground_stiffness unless given)",
            )
            .derived(&l.c / Atom::num(2)),
        );
        let (key, symbol) = support.damping;
        let d = m.parameter(
            zero_ok(
                key,
                symbol,
                symbol,
                "N s/m",
                "ground dashpot under this support (half the planar ground_damping unless given)",
            )
            .derived(&c_d / Atom::num(2)),
        );
        springs.push((k, d));
    }

    // Coordinates beyond the planar ones.
    let (roll, droll) = m.coordinate(
        "roll",
        "\\varphi",
        "roll of the bottom construction about the turret's x axis (the chassis axis at azimuth 0), raising the turret's left; xi1 is its pitch about the turret's lateral axis",
        "rad",
        Some(Atom::num(1) / Atom::num(20)),
    );
    let (yaw, dyaw) = m.coordinate(
        "yaw",
        "\\psi",
        "yaw of the turret against its torsional compliance",
        "rad",
        Some(Atom::num(1) / Atom::num(20)),
    );
    let mut lateral = vec![];
    let mut dlateral = vec![];
    for k in 1..=ramp_modes {
        let (description, latex) = if k == 1 {
            (
                "lateral deflection of the pack's tip, to the right of the line of fire"
                    .to_string(),
                "\\zeta_1".to_string(),
            )
        } else {
            (
                format!("amplitude of lateral shape function {k} (zero at the tip)"),
                format!("\\zeta_{{{k}}}"),
            )
        };
        let (z, dz) = m.coordinate(
            &format!("zeta{k}"),
            &latex,
            &description,
            "m",
            Some(&l.l10 / Atom::num(20)),
        );
        lateral.push(z);
        dlateral.push(dz);
    }
    let contacts: Vec<Atom> = SUPPORTS
        .iter()
        .map(|s| {
            m.input(
                &format!("contact_{}", s.name),
                &format!("u_{{{}}}", s.name),
                "1 while this support touches the ground, 0 once it has left it",
                1.0,
            )
        })
        .collect();

    // The turret's frame at azimuth θ0; the pack's elevation β = α − ξ1, exact, and its
    // directions rolled and yawed.
    let deg = parse!("pi") / Atom::num(180);
    let theta0 = m.shorthand(
        "theta0",
        "\\theta_0",
        &azimuth * deg,
        "turret azimuth [rad]",
    );
    let turret = Turret {
        cos: theta0.cos(),
        sin: theta0.sin(),
    };
    let alpha = &l.beta + &l.xi1;
    let (cb, sb) = (l.cos_b.clone(), l.sin_b.clone());
    let zero = Atom::num(0);
    let e = Space::direction(&roll, &yaw, [-&cb, zero.clone(), sb.clone()]);
    let n = Space::direction(&roll, &yaw, [sb.clone(), zero.clone(), cb.clone()]);
    let w = Space::direction(&roll, &yaw, [zero.clone(), Atom::num(1), zero.clone()]);
    // The turret's axis, and P on its arm l1 − l2, turned by ψ.
    let (axis_u, axis_v) = turret.chassis_to_turret(&l.l2, &zero);
    let arm = &l.l1 - &l.l2;
    let pivot = Space::body(
        &l,
        &roll,
        (&(&axis_u + &arm), &(&axis_v + &arm * &yaw), &l.l7),
    );
    let chain = if rocket {
        lateral_chain(&mut m, &l)?
    } else {
        vec![]
    };
    let space = Space {
        chain,
        droll,
        yaw: yaw.clone(),
        dyaw,
        lateral,
        dlateral,
        e,
        n,
        w,
        pivot,
        tube_y,
        tube_z,
    };

    // The chassis' own pitch and roll (about its y and x axes) from the turret-frame tilt.
    let (chassis_pitch, chassis_roll) = turret.turret_to_chassis(&l.xi1, &roll);
    let (chassis_dpitch, chassis_droll) = turret.turret_to_chassis(&l.dxi1, &space.droll);

    // Kinetic energy: the planar points in space, the stabilizers split to each side.
    let body = |dx: &Atom, dy: &Atom, dz: &Atom| {
        let (u, v) = turret.chassis_to_turret(dx, dy);
        Space::body(&l, &roll, (&u, &v, dz))
    };
    let on_axis = |w: &Atom| Space::body(&l, &roll, (&axis_u, &axis_v, w));
    let points = [
        (
            "Ek1",
            "bottom construction C",
            l.m1.clone(),
            body(&zero, &zero, &zero),
        ),
        ("Ek3", "top construction E", l.m2.clone(), on_axis(&l.l11)),
        ("Ek4", "carriage L", l.m3.clone(), on_axis(&l.l8)),
    ];
    for (label, what, mass, r) in &points {
        let e = kinetic(&m, mass, r);
        m.kinetic(label, "paper (4)", what, e);
    }
    let end = |s: &Support| if s.a_end { l.l3.clone() } else { -&l.l4 };
    let support_point = |s: &Support| body(&end(s), &(Atom::num(s.side) * &b), &zero);
    for support in &SUPPORTS {
        let e = kinetic(&m, &(&l.m6 / Atom::num(2)), &support_point(support));
        m.kinetic(
            "Ek2",
            "paper (4)",
            &format!("half stabilizer at {}", support.name),
            e,
        );
    }
    m.kinetic(
        "Ek1,pitch",
        "audit 4",
        "pitch of the bottom construction about its y axis",
        &half * &j_c * &chassis_dpitch * &chassis_dpitch,
    );
    m.kinetic(
        "Ek1,roll",
        "spatial",
        "roll of the bottom construction about its x axis",
        &half * &j_roll * &chassis_droll * &chassis_droll,
    );
    m.kinetic(
        "Ek8",
        "spatial",
        "turret yaw",
        &half * &j_turret * &space.dyaw * &space.dyaw,
    );
    let s = rocket.then(|| space.rocket(&l));
    if let Some(s) = &s {
        // A point carried fast along the pack: in Kane's form its equations are a few
        // hundred terms, written out through ∂T/∂q̇ several thousand.
        m.kinetic_of_points(
            ("Ek6", "paper (4)", "rocket S in its tube"),
            std::slice::from_ref(s),
            vec![vec![l.m5.clone()]],
        );
    }
    let zeta_lambda = space.zeta(&l, &l.lam());
    let pack = space.pack_point(&l, &At::Lambda, &zeta_lambda);
    let basis = PackBasis::new(&mut m, &l, &space)?;
    // The pack as masses carried by its basis' points with the weights ρA W_ij:
    // (ρA/2) ∫ |Ṙ|² dλ = (ρA/2) Σ W_ij c_i·c_j, in Kane's form.
    let weights = basis
        .weights
        .iter()
        .map(|row| row.iter().map(|w| &l.rho_a * w).collect())
        .collect();
    m.kinetic_of_points(
        (
            "Ek5",
            "audit 5",
            "pack (rhoA/2) int |R_dot(lambda)|^2 = (rhoA/2) sum c_i.c_j W_ij",
        ),
        &basis.carriers(&space.pivot),
        weights,
    );
    m.kinetic(
        "Ek7",
        "salvo",
        "unfired rockets at the pivot P",
        kinetic(&m, &m_r, &space.pivot),
    );

    // Potential energy: the ground springs per support, the weights at their heights.
    let compression =
        |s: &Support| -(&l.xi0 + end(s) * &chassis_pitch + Atom::num(s.side) * &b * &chassis_roll);
    let mut ep1 = Atom::num(0);
    for (support, ((k, _), u)) in SUPPORTS.iter().zip(springs.iter().zip(&contacts)) {
        ep1 += &half * k * u * compression(support).pow(Atom::num(2));
    }
    m.potential(
        "Ep1",
        "paper (6)",
        "ground springs under each support, while it touches the ground",
        ep1,
    );
    let height = |r: &Vec3| r.z.clone();
    m.potential(
        "Ep2",
        "paper (7)",
        "bottom construction",
        &l.g1 * height(&points[0].3),
    );
    m.potential(
        "Ep3",
        "paper (8)",
        "chassis-stabilizer girder",
        &half * &l.cs * &l.l5 * &l.l5 * &chassis_pitch * &chassis_pitch,
    );
    let mut ep4 = Atom::num(0);
    for support in &SUPPORTS {
        ep4 += &l.g6 / Atom::num(2) * height(&support_point(support));
    }
    m.potential("Ep4", "paper (9)", "stabilizers, half at each side", ep4);
    m.potential(
        "Ep5",
        "paper (10)",
        "top construction",
        &l.g2 * height(&points[1].3),
    );
    m.potential(
        "Ep6",
        "paper (11)",
        "carriage",
        &l.g3 * height(&points[2].3),
    );
    let curvature = d_lambda(&l, &slope(&l));
    let ep71 = &l.e_mod * &l.i_y / Atom::num(2)
        * l.integrate_ramp(&(&curvature * &curvature), &l.pivot(), &l.tip())?;
    m.potential(
        "Ep7,1",
        "paper (13)",
        "pack bending in the elevation plane",
        ep71,
    );
    let zeta_slope = zeta_lambda.derivative(l.lambda);
    let zeta_curvature = zeta_slope.derivative(l.lambda);
    let ep7l = &l.e_mod * &i_z / Atom::num(2)
        * l.integrate_ramp(&(&zeta_curvature * &zeta_curvature), &l.pivot(), &l.tip())?;
    m.potential(
        "Ep7,l",
        "spatial",
        "pack bending in the lateral plane",
        ep7l,
    );
    if let Some(s) = &s {
        m.potential("Ep8", "paper (20)", "rocket weight", &l.g5 * &s.z);
    }
    let ep9 = &l.q4 * l.integrate_ramp(&pack.z, &l.pivot(), &l.tip())?;
    m.potential("Ep9", "audit 1", "pack weight q4 int z(lambda)", ep9);
    // Compression softening in both planes from the weight's component along the pack
    // (planar: q4 sin β (l10 − λ), here e_z for sin β); the friction's tension below the rocket
    // as the planar model has it, in the elevation plane.
    let lam = l.lam();
    let axial = &l.q4 * &space.e.z * (&l.l10 - &lam);
    let eta_slope2 = slope(&l).pow(Atom::num(2));
    let mut ep72 = -&half
        * l.integrate_ramp(
            &(&axial * (&eta_slope2 + &zeta_slope * &zeta_slope)),
            &l.pivot(),
            &l.tip(),
        )?;
    if rocket {
        ep72 += friction_tension(&mut m, &l, &(&l.g5 * &space.n.z))?;
    }
    m.potential(
        "Ep7,2",
        "audit 3",
        "pack axial force, compression softening in both planes",
        ep72,
    );
    m.potential(
        "Ep10",
        "salvo",
        "weight of the unfired rockets at P",
        &m_r * &l.g * &space.pivot.z,
    );
    m.potential(
        "Ep11",
        "spatial",
        "turret torsion",
        &half * &k_yaw * &space.yaw * &space.yaw,
    );

    // Dissipation: each support's dashpot while it touches the ground, the girder, and
    // stiffness-proportional damping of the pack's bending in both planes.
    let mut d1 = Atom::num(0);
    for (support, ((_, d), u)) in SUPPORTS.iter().zip(springs.iter().zip(&contacts)) {
        let rate = &l.dxi0
            + end(support) * &chassis_dpitch
            + Atom::num(support.side) * &b * &chassis_droll;
        d1 += &half * d * u * rate.pow(Atom::num(2));
    }
    m.dissipation(
        "D1",
        "damping",
        "ground dashpots under each support, while it touches the ground",
        d1,
    );
    m.dissipation(
        "D2",
        "damping",
        "girder connection",
        &half * &cs_d * &l.l5 * &l.l5 * &chassis_dpitch * &chassis_dpitch,
    );
    let mut curvature_rate = curvature.clone();
    for (a, da) in l.ramp.iter().zip(&l.dramp) {
        curvature_rate = curvature_rate.replace(a.clone()).with(da.clone());
    }
    let mut lateral_rate = zeta_curvature.clone();
    for (a, da) in space.lateral.iter().zip(&space.dlateral) {
        lateral_rate = lateral_rate.replace(a.clone()).with(da.clone());
    }
    let d3 = &half
        * &beta_r
        * &l.e_mod
        * l.integrate_ramp(
            &(&l.i_y * &curvature_rate * &curvature_rate + &i_z * &lateral_rate * &lateral_rate),
            &l.pivot(),
            &l.tip(),
        )?;
    m.dissipation(
        "D3",
        "damping",
        "pack bending in both planes, stiffness-proportional",
        d3,
    );

    if let Some(s) = &s {
        rocket_forces(&mut m, &l, &space, s);
    }

    // Loads: the ground's force on each support while it touches the ground, and on each
    // end (both sides together: the planar support's force), the girder's force.
    let mut end_force = [Atom::num(0), Atom::num(0)];
    for (support, ((k, d), u)) in SUPPORTS.iter().zip(springs.iter().zip(&contacts)) {
        let rate = -(&l.dxi0
            + end(support) * &chassis_dpitch
            + Atom::num(support.side) * &b * &chassis_droll);
        let force = u * (k * compression(support) + d * rate);
        end_force[usize::from(!support.a_end)] += &force;
        m.observe(
            &format!("support_force_{}", support.name),
            "N",
            "docs/dev/spatial-plan.md",
            "force of the ground on this support, c Delta + cd dDelta/dt while it touches the ground (compression positive)",
            force,
        );
    }
    for (end, force) in ["a", "d"].iter().zip(end_force) {
        m.observe(
            &format!("support_force_{end}"),
            "N",
            "docs/dev/spatial-plan.md",
            &format!(
                "force of the ground on both supports at {}, left and right together (the planar support's)",
                end.to_uppercase()
            ),
            force,
        );
    }
    m.observe(
        "girder_force",
        "N",
        "docs/model.md",
        "force in the chassis-stabilizer girder connection at arm l5, cs l5 pitch + csd l5 pitch_dot",
        &l.cs * &l.l5 * &chassis_pitch + &cs_d * &l.l5 * &chassis_dpitch,
    );

    // What holds the pack; its bending in its elevation plane from the loads across it, as
    // the planar model's, laterally its moment at the trunnions (a cantilever's largest).
    let (accelerations, rocket_acceleration) =
        pack_balance(&mut m, &l, (&space, &basis), s.as_ref(), &m_r)?;
    let mut inertia = vec![];
    for (t, a) in basis.terms.iter().zip(&accelerations) {
        let across = m.name(
            &format!("pack_{}_acceleration_across", t.name),
            crate::lagrange::simplify(&space.n.dot(a)),
            &format!("n · the acceleration of the basis' point {}", t.name),
        );
        inertia.push((t.g.clone(), across));
    }
    bending_from_loads(
        &mut m,
        &l,
        Across {
            inertia,
            up: space.n.z.clone(),
            rocket: rocket_acceleration.map(|a| crate::lagrange::simplify(&space.n.dot(&a))),
        },
    )?;
    m.observe(
        "ramp_lateral_bending_moment_at_pivot",
        "N m",
        "docs/dev/spatial-plan.md",
        "E Iz zeta''(0), the pack's lateral bending moment at the trunnions P (the cantilever's largest)",
        &l.e_mod * &i_z * zeta_curvature.replace(l.lam()).with(Atom::num(0)),
    );

    // Outputs: the compressions of the four supports, the tip in both planes, the rocket.
    for support in &SUPPORTS {
        m.output(
            &format!("ground_compression_{}", support.name),
            "m",
            "docs/dev/spatial-plan.md",
            "compression of the ground under this support",
            compression(support),
        );
    }
    m.output(
        "tip_deflection",
        "m",
        "docs/model.md",
        "eta(l10), the pack tip's deflection normal to the pack in the elevation plane",
        l.eta(&l.tip()),
    );
    m.output(
        "tip_direction",
        "rad",
        "docs/dev/spatial-plan.md",
        "the direction of the pack's tip above the horizontal",
        &l.beta + tip_slope(&l),
    );
    if let Some(s) = &s {
        let (rocket_x, rocket_y) = turret.turret_to_chassis(&s.x, &s.y);
        m.output(
            "rocket_x",
            "m",
            "docs/model.md",
            "position of the rocket S along the chassis' x",
            rocket_x,
        );
        m.output(
            "rocket_z",
            "m",
            "docs/model.md",
            "height of the rocket S",
            s.z.clone(),
        );
        m.output(
            "rocket_y",
            "m",
            "docs/dev/spatial-plan.md",
            "position of the rocket S along the chassis' y",
            rocket_y,
        );
        m.output(
            "rocket_lateral",
            "m",
            "docs/dev/spatial-plan.md",
            "the rocket S's distance from the plane of fire (vertical, through the turret's axis at its azimuth), to the right looking along the line of fire",
            &s.y - &axis_v,
        );
    }
    m.output(
        "chassis_pitch",
        "rad",
        "docs/dev/spatial-plan.md",
        "pitch of the bottom construction about its own y axis",
        chassis_pitch.clone(),
    );
    m.output(
        "chassis_roll",
        "rad",
        "docs/dev/spatial-plan.md",
        "roll of the bottom construction about its own x axis",
        chassis_roll.clone(),
    );
    let tip = l.l10.clone();
    m.output(
        "lateral_tip_deflection",
        "m",
        "docs/dev/spatial-plan.md",
        "zeta(l10), the pack tip's lateral deflection, to the right of the line of fire",
        space.zeta(&l, &tip),
    );
    let lateral_tip_slope = zeta_slope.replace(l.lam()).with(tip);
    // A lateral slope to the right turns the tip's direction against θ, by the slope over
    // the horizontal projection cos α (first order; the elevation's change is second order).
    m.output(
        "tube_azimuth",
        "rad",
        "docs/dev/spatial-plan.md",
        "azimuth of the pack's tip direction: theta0 + psi less the lateral slope at the tip",
        &theta0 + &space.yaw - lateral_tip_slope / alpha.cos(),
    );
    Ok(m)
}

/// The pack as one body, held at the trunnions P (free to turn about w only) and by the
/// elevating cylinder at l9, pushing along n: the cylinder's force and the trunnions' force,
/// from the balance of the momentum and of the moment of momentum about P of everything the
/// pack carries (itself, the rocket in its tube, unfired rockets of mass `riding` at P), as
/// `geometry::pivot_reaction` for the plane. The weights and the thrust are the forces from
/// outside; the tube's hold on the rocket and the friction are inside.
fn pack_balance(
    m: &mut Model,
    l: &Launcher,
    (space, basis): (&Space, &PackBasis),
    rocket: Option<&Vec3>,
    riding: &Atom,
) -> Result<(Vec<Vec3>, Option<Vec3>), String> {
    let up = Vec3::new(Atom::num(0), Atom::num(0), Atom::num(1));
    let named3 = |m: &mut Model, key: &str, v: &Vec3, what: &str| {
        let [x, y, z] = [("x", &v.x), ("y", &v.y), ("z", &v.z)].map(|(axis, c)| {
            m.name(
                &format!("{key}_{axis}"),
                crate::lagrange::simplify(c),
                &format!("{what} along {axis}"),
            )
        });
        Vec3::new(x, y, z)
    };
    // The accelerations A_j of the basis' points (R̈ = Σ g_j A_j) and their weighted sums
    // Ā_i = Σ_j W_ij A_j: ∫ R̈ dλ = Ā_1 (g_1 = 1) and ∫ (R − P) × R̈ dλ = Σ_i b_i × Ā_i.
    let accelerations: Vec<Vec3> = basis
        .carriers(&space.pivot)
        .iter()
        .zip(&basis.terms)
        .map(|(r, t)| m.named_acceleration3(&format!("pack_{}_acceleration", t.name), r))
        .collect();
    let weighted: Vec<Vec3> = basis
        .terms
        .iter()
        .zip(&basis.weights)
        .map(|(t, row)| {
            let sum = row
                .iter()
                .zip(&accelerations)
                .fold(zero_vector(), |acc, (w, a)| acc.plus(&a.scaled(w)));
            named3(
                m,
                &format!("pack_{}_weighted_acceleration", t.name),
                &sum,
                &format!(
                    "sum over j of W_{}_j times the acceleration of the basis' point j",
                    t.name
                ),
            )
        })
        .collect();
    // dp/dt, and Σ (r − P) × m r̈ = dH_P/dt + v_P × p (the pack, the riding rockets at P, the
    // rocket).
    let mut momentum_rate = weighted[0]
        .scaled(&l.rho_a)
        .plus(&accelerations[0].scaled(riding));
    let mut moment_of_inertia_forces = basis
        .terms
        .iter()
        .zip(&weighted)
        .fold(zero_vector(), |acc, (t, a)| acc.plus(&t.position.cross(a)))
        .scaled(&l.rho_a);
    // The weights' moment about P, (r − P) × (−w ẑ) for a weight w, and the thrust.
    let mut weight = &l.q4 * &l.l10 + riding * &l.g;
    let mut moment = basis.integral(|t| &t.position).cross(&up).scaled(&-(&l.q4));
    let mut thrust = zero_vector();
    let mut rocket_acceleration = None;
    if let Some(s) = rocket {
        let a_s = m.named_acceleration3("rocket_acceleration", s);
        rocket_acceleration = Some(a_s.clone());
        let arm = s.minus(&space.pivot);
        momentum_rate = momentum_rate.plus(&a_s.scaled(&l.m5));
        moment_of_inertia_forces = moment_of_inertia_forces.plus(&arm.cross(&a_s).scaled(&l.m5));
        weight += &l.g5;
        thrust = space.e.scaled(&l.thrust);
        moment = moment.plus(&arm.cross(&thrust.minus(&up.scaled(&l.g5))));
    }
    // Moments about the moving P: M_P + M_trunnions + (l9 e + ζ(l9) w) × F n
    // = dH_P/dt + v_P × p. The trunnions carry no moment about w, and the cylinder's is l9 F
    // about it (e × n = w, w × n = −e).
    let unturned = named3(
        m,
        "pack_unbalanced_moment",
        &moment_of_inertia_forces.minus(&moment),
        "moment about P the trunnions and the cylinder balance",
    );
    let cylinder = space.w.dot(&unturned) / &l.l9;
    // R + F n = dp/dt − (thrust − weight ẑ), along e, n and w.
    let unbalanced = named3(
        m,
        "pack_unbalanced_force",
        &momentum_rate.minus(&thrust).plus(&up.scaled(&weight)),
        "force the trunnions and the cylinder balance",
    );
    let components = [
        (
            "cylinder_force",
            "force of the elevating cylinder on the pack along its upper normal n, from the pack's balance of the moment of momentum about P (about the trunnions' axis w)",
            cylinder.clone(),
        ),
        (
            "pivot_force_along_ramp",
            "force of the top construction on the pack at the trunnions P along e, up the pack (momentum balance)",
            unbalanced.dot(&space.e),
        ),
        (
            "pivot_force_normal",
            "force of the top construction on the pack at the trunnions P along the upper normal n (momentum balance)",
            unbalanced.dot(&space.n) - &cylinder,
        ),
        (
            "pivot_force_lateral",
            "force of the top construction on the pack at the trunnions P along w, to the right of the line of fire (momentum balance)",
            unbalanced.dot(&space.w),
        ),
    ];
    for (key, description, force) in components {
        m.observe_accelerated(key, "N", "docs/dev/spatial-plan.md", description, force);
    }
    Ok((accelerations, rocket_acceleration))
}

/// The thrust along the tube at S; the friction (from the weight's component normal to the
/// pack in the elevation plane) on S and, opposite, on the pack's material point under it.
fn rocket_forces(m: &mut Model, l: &Launcher, space: &Space, s: &Vec3) {
    m.force(
        "Q thrust",
        "paper (21)",
        "thrust F_p along e at S",
        space.e.scaled(&l.thrust),
        s.clone(),
    );
    let friction = &l.sliding * &l.mu * &l.g5 * &space.n.z;
    m.force(
        "Q friction on rocket",
        "audit 6",
        "friction against the sliding, at S",
        space.e.scaled(&(-&friction)),
        s.clone(),
    );
    let at = symbol!("contact_point");
    let held: Vec<_> = (0..l.modes)
        .map(|k| symbol!(&format!("contact_shape{}", k + 1)))
        .collect();
    let held_lateral: Vec<_> = (0..l.modes)
        .map(|k| symbol!(&format!("contact_lateral{}", k + 1)))
        .collect();
    let material = At::Material(Atom::var(at), held.iter().map(|s| Atom::var(*s)).collect());
    let zeta_held = held_lateral
        .iter()
        .zip(&space.lateral)
        .fold(Atom::num(0), |acc, (chi, z)| acc + Atom::var(*chi) * z);
    let under = space
        .pack_point(l, &material, &zeta_held)
        .plus(&space.w.scaled(&space.tube_y))
        .plus(&space.n.scaled(&space.tube_z));
    let mut bind = vec![(at, l.xi2.clone())];
    for (s, phi) in held.iter().zip(l.shapes(&At::Rocket)) {
        bind.push((*s, phi));
    }
    for (s, chi) in held_lateral.iter().zip(&space.chain) {
        bind.push((*s, chi.clone()));
    }
    m.force_on_material_point(
        "Q friction on pack",
        "audit 6",
        "its reaction on the tube's point under the rocket",
        (space.e.scaled(&friction), under),
        bind,
    );
}
