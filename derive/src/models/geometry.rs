//! What the launcher models share: coordinates, parameters, weights, inputs and the
//! kinematics of MODEL.md (points of the bottom construction, the ramp, the rocket).
//! Each model file adds its own energies and forces on top.

use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::symbol;

use crate::model::{Model, Vec2};

/// The launcher's symbols and kinematics.
pub struct Launcher {
    /// ξ0..ξ3.
    pub xi: [Atom; 4],
    /// ξ̇0..ξ̇3.
    pub dxi: [Atom; 4],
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
    /// Friction coefficient and elevation.
    pub mu: Atom,
    pub alpha: Atom,
    /// Lengths of MODEL.md.
    pub l2: Atom,
    pub l3: Atom,
    pub l4: Atom,
    pub l6: Atom,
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
    /// Inputs: thrust F_p and the sliding switch.
    pub thrust: Atom,
    pub sliding: Atom,
    /// Body points C, A, D, E, L and the pivot P.
    pub point_c: Vec2,
    pub point_a: Vec2,
    pub point_d: Vec2,
    pub point_e: Vec2,
    pub point_l: Vec2,
    pub point_p: Vec2,
    /// sin β and cos β, β = α − ξ1; tangent e = (−cos β, sin β), upper normal n = (sin β, cos β).
    pub sin_b: Atom,
    pub cos_b: Atom,
    pub tangent: Vec2,
    pub normal: Vec2,
    /// The ramp's length coordinate λ.
    pub lambda: Symbol,
    /// l10 (l10 − l9), the denominator of the elastic line.
    pub span: Atom,
}

impl Launcher {
    /// φ(x) of the elastic line (2): η(λ) = ξ3 φ(λ).
    pub fn phi(&self, x: &Atom) -> Atom {
        (x * x - &self.l9 * x) / &self.span
    }
    /// λ as an expression.
    pub fn lam(&self) -> Atom {
        Atom::var(self.lambda)
    }
    /// The point of the deflected ramp at length λ: P + λ e + η(λ) n.
    pub fn ramp_point(&self, at: &Atom) -> Vec2 {
        self.point_p
            .plus(&self.tangent.scaled(at))
            .plus(&self.normal.scaled(&(&self.xi[3] * self.phi(at))))
    }
    /// The rocket S = P + ξ2 e + η(ξ2) n.
    pub fn rocket(&self) -> Vec2 {
        self.ramp_point(&self.xi[2])
    }
}

/// Declare the shared coordinates, parameters and inputs, and build the kinematics.
pub fn declare(m: &mut Model) -> Launcher {
    let (xi0, dxi0) = m.coordinate(
        "xi0",
        "\\xi_0",
        "heave of C, up positive, from the unloaded configuration [m]",
    );
    let (xi1, dxi1) = m.coordinate(
        "xi1",
        "\\xi_1",
        "pitch of the bottom construction, small angle [rad]",
    );
    let (xi2, dxi2) = m.coordinate(
        "xi2",
        "\\xi_2",
        "rocket travel along the ramp from the pivot P [m]",
    );
    let (xi3, dxi3) = m.coordinate(
        "xi3",
        "\\xi_3",
        "ramp-tip deflection normal to the ramp, away from the ground [m]",
    );

    // Parameters: the keys of MODEL.md's reference table.
    let g = m.parameter("gravity", "g", "g", "gravitational acceleration [m/s^2]");
    let m1 = m.parameter(
        "chassis_mass",
        "m1",
        "m_1",
        "chassis, cab, driving aggregates [kg]",
    );
    let m6 = m.parameter(
        "stabilizer_mass",
        "m6",
        "m_6",
        "each stabilizer A and D [kg]",
    );
    let m2 = m.parameter("turret_mass", "m2", "m_2", "top construction [kg]");
    let m3 = m.parameter("carriage_mass", "m3", "m_3", "carriage [kg]");
    let rho_a = m.parameter(
        "ramp_mass_per_length",
        "rhoA",
        "\\rho A_r",
        "ramp mass per length q4/g [kg/m]",
    );
    let m5 = m.parameter("rocket_mass", "m5", "m_5", "rocket [kg]");
    let c = m.parameter(
        "ground_stiffness",
        "c",
        "c",
        "ground stiffness under each support [N/m]",
    );
    let cs = m.parameter(
        "girder_stiffness",
        "cs",
        "c_s",
        "chassis-stabilizer girder connection [N/m]",
    );
    let l5 = m.parameter("girder_arm", "l5", "l_5", "girder arm [m]");
    let e_mod = m.parameter("ramp_modulus", "E", "E", "ramp elasticity modulus [Pa]");
    let i_y = m.parameter(
        "ramp_area_moment",
        "Iy",
        "I_{y,r}",
        "ramp area moment [m^4]",
    );
    let mu = m.parameter(
        "friction",
        "mu",
        "\\mu",
        "rocket-ramp friction coefficient [-]",
    );
    let alpha = m.parameter("elevation", "alpha", "\\alpha", "elevation angle [rad]");
    let l1 = m.parameter("pivot_x", "l1", "l_1", "P offset from C along x [m]");
    let l7 = m.parameter("pivot_z", "l7", "l_7", "P height above C [m]");
    let l2 = m.parameter("turret_x", "l2", "l_2", "E and L offset from C along x [m]");
    let l11 = m.parameter("turret_z", "l11", "l_{11}", "E height above C [m]");
    let l8 = m.parameter("carriage_z", "l8", "l_8", "L height above C [m]");
    let l3 = m.parameter("support_a", "l3", "l_3", "C to support A [m]");
    let l4 = m.parameter("support_d", "l4", "l_4", "C to support D [m]");
    let l6 = m.parameter("cm_height", "l6", "l_6", "C above the ground [m]");
    let l9 = m.parameter(
        "ramp_support",
        "l9",
        "l_9",
        "pivot to the elevating cylinder, along the ramp [m]",
    );
    let l10 = m.parameter("ramp_length", "l10", "l_{10}", "ramp length [m]");

    // Weights, as the paper writes its potential energies.
    let g1 = m.shorthand("G1", "G_1", &m1 * &g, "weight of the bottom construction");
    let g2 = m.shorthand("G2", "G_2", &m2 * &g, "weight of the top construction");
    let g3 = m.shorthand("G3", "G_3", &m3 * &g, "weight of the carriage");
    let q4 = m.shorthand("q4", "q_4", &rho_a * &g, "ramp weight per length");
    let g4 = m.shorthand("G4", "G_4", &q4 * &l10, "ramp weight");
    let g5 = m.shorthand("G5", "G_5", &m5 * &g, "rocket weight");
    let g6 = m.shorthand("G6", "G_6", &m6 * &g, "weight of each stabilizer");

    // Inputs: the thrust F_p(t) and whether the rocket slides (1) or is held (0).
    let thrust = m.input("thrust", "F_p", "rocket thrust along the ramp [N]");
    let sliding = m.input(
        "sliding",
        "s",
        "1 while the rocket slides (friction on), 0 while held",
    );

    // Body points, linearised in ξ1 as the paper's (7)-(11): r = (dx − dz ξ1, l6 + ξ0 + dz + dx ξ1).
    let body = |dx: &Atom, dz: &Atom| Vec2::new(dx - dz * &xi1, &l6 + &xi0 + dz + dx * &xi1);
    let zero = Atom::num(0);
    // Ramp angle β = α − ξ1, exact (15)-(19).
    let beta = &alpha - &xi1;
    let (sin_b, cos_b) = (beta.sin(), beta.cos());
    Launcher {
        point_c: body(&zero, &zero),
        point_a: body(&l3, &zero),
        point_d: body(&(-&l4), &zero),
        point_e: body(&l2, &l11),
        point_l: body(&l2, &l8),
        point_p: body(&l1, &l7),
        tangent: Vec2::new(-&cos_b, sin_b.clone()),
        normal: Vec2::new(sin_b.clone(), cos_b.clone()),
        sin_b,
        cos_b,
        lambda: symbol!("lambda"),
        span: &l10 * (&l10 - &l9),
        xi: [xi0, xi1, xi2, xi3],
        dxi: [dxi0, dxi1, dxi2, dxi3],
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
        mu,
        alpha,
        l2,
        l3,
        l4,
        l6,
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
    }
}

/// ½ m |Ṙ|² of a point mass.
pub fn point_kinetic(m: &Model, mass: &Atom, r: &Vec2) -> Atom {
    let v = m.velocity(r);
    Atom::num(1) / Atom::num(2) * mass * v.dot(&v)
}

/// The terms both launcher models share unchanged: the point masses' kinetic energy (4) and
/// the potentials Ep1–Ep6 (6)–(11), Ep7,1 (13) and Ep8 (20).
pub fn shared_terms(m: &mut Model, l: &Launcher) -> Result<(), String> {
    let half = Atom::num(1) / Atom::num(2);
    let [xi0, xi1, _, _] = &l.xi;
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
    let s = l.rocket();
    let e = point_kinetic(m, &l.m5, &s);
    m.kinetic("Ek6", "paper (4)", "rocket S", e);

    m.potential(
        "Ep1",
        "paper (6)",
        "ground deformation under A and D",
        &half
            * &l.c
            * ((xi0 + &l.l3 * xi1).pow(Atom::num(2)) + (xi0 - &l.l4 * xi1).pow(Atom::num(2))),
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
    let curvature = (&l.xi[3] * l.phi(&l.lam()))
        .derivative(l.lambda)
        .derivative(l.lambda);
    let ep71 = &l.e_mod * &l.i_y / Atom::num(2)
        * crate::integrate::integrate(&(&curvature * &curvature), l.lambda, &Atom::num(0), &l.l10)?;
    m.potential("Ep7,1", "paper (13)", "ramp bending", ep71);
    m.potential("Ep8", "paper (20)", "rocket weight", &l.g5 * &s.z);
    Ok(())
}

/// The outputs the stability criteria need.
pub fn criteria_outputs(m: &mut Model, l: &Launcher) {
    let [xi0, xi1, _, _] = &l.xi;
    let s = l.rocket();
    m.output(
        "ground_compression_a",
        "MODEL.md",
        "Delta_A = -(xi0 + l3 xi1)",
        -(xi0 + &l.l3 * xi1),
    );
    m.output(
        "ground_compression_d",
        "MODEL.md",
        "Delta_D = -(xi0 - l4 xi1)",
        -(xi0 - &l.l4 * xi1),
    );
    m.output(
        "rocket_x",
        "MODEL.md",
        "horizontal position of the rocket S [m]",
        s.x.clone(),
    );
    m.output("rocket_z", "MODEL.md", "height of the rocket S [m]", s.z);
}
