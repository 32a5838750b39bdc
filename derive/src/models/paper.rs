//! The paper model: four degrees of freedom, term by term as `shared/MODEL.md` states it.
//! Equation numbers are the paper's.

use symbolica::atom::{Atom, AtomCore};
use symbolica::symbol;

use crate::integrate::integrate;
use crate::model::{Model, Vec2};

/// State the paper model.
pub fn model() -> Result<Model, String> {
    let mut m = Model::new(
        "paper",
        "Rocket launcher, four degrees of freedom: the paper model (MODEL.md)",
        "derive/src/models/paper.rs",
    );

    // Generalised coordinates (paper, "Mechanical model").
    let (xi0, _) = m.coordinate(
        "xi0",
        "\\xi_0",
        "heave of C, up positive, from the unloaded configuration [m]",
    );
    let (xi1, _) = m.coordinate(
        "xi1",
        "\\xi_1",
        "pitch of the bottom construction, small angle [rad]",
    );
    let (xi2, _) = m.coordinate(
        "xi2",
        "\\xi_2",
        "rocket travel along the ramp from the pivot P [m]",
    );
    let (xi3, dxi3) = m.coordinate(
        "xi3",
        "\\xi_3",
        "ramp-tip deflection normal to the ramp, away from the ground [m]",
    );
    let dxi1 = Atom::var(m.coordinates[1].v);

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
    let j_r = m.parameter(
        "ramp_rotary_inertia",
        "Jr",
        "J_r",
        "ramp rotary inertia about P [kg m^2]",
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

    // Kinematics (MODEL.md): body points linearised in xi1.
    let body =
        |dx: &Atom, dz: &Atom| -> Vec2 { Vec2::new(dx - dz * &xi1, &l6 + &xi0 + dz + dx * &xi1) };
    let zero = Atom::num(0);
    let point_c = body(&zero, &zero);
    let point_a = body(&l3, &zero);
    let point_d = body(&(-&l4), &zero);
    let point_e = body(&l2, &l11);
    let point_l = body(&l2, &l8);
    let point_p = body(&l1, &l7);

    // Ramp angle beta = alpha - xi1 (15)-(19); tangent e and upper normal n.
    let beta = &alpha - &xi1;
    let (sin_b, cos_b) = (beta.sin(), beta.cos());
    let tangent = Vec2::new(-&cos_b, sin_b.clone());
    let normal = Vec2::new(sin_b.clone(), cos_b.clone());

    // Elastic line (2): eta(lambda) = xi3 phi(lambda).
    let lambda = symbol!("lambda");
    let lam = Atom::var(lambda);
    let span = &l10 * (&l10 - &l9);
    let phi = |x: &Atom| (x * x - &l9 * x) / &span;
    let eta = &xi3 * phi(&lam);
    let eta_rate = &dxi3 * phi(&lam);
    let eta_slope = eta.derivative(lambda);
    let eta_curvature = eta_slope.derivative(lambda);
    // eta/lambda, regular at lambda = 0 (17).
    let eta_over_lambda = &xi3 * (&lam - &l9) / &span;

    // Rocket point S = P + xi2 e + eta(xi2) n.
    let point_s = point_p
        .plus(&tangent.scaled(&xi2))
        .plus(&normal.scaled(&(&xi3 * phi(&xi2))));

    // Kinetic energy (4).
    let half = Atom::num(1) / Atom::num(2);
    let kinetic_point = |m: &Model, mass: &Atom, r: &Vec2| {
        let v = m.velocity(r);
        &half * mass * v.dot(&v)
    };
    let ek = [
        (
            "Ek1",
            "bottom construction C",
            kinetic_point(&m, &m1, &point_c),
        ),
        ("Ek2", "stabilizer A", kinetic_point(&m, &m6, &point_a)),
        ("Ek2", "stabilizer D", kinetic_point(&m, &m6, &point_d)),
        (
            "Ek3",
            "top construction E",
            kinetic_point(&m, &m2, &point_e),
        ),
        ("Ek4", "carriage L", kinetic_point(&m, &m3, &point_l)),
        ("Ek6", "rocket S", kinetic_point(&m, &m5, &point_s)),
    ];
    for (label, what, expr) in ek {
        m.kinetic(label, "paper (4)", what, expr);
    }
    let ramp_vibration = &half * &rho_a * integrate(&(&eta_rate * &eta_rate), lambda, &zero, &l10)?;
    m.kinetic(
        "Ek5",
        "paper (4)",
        "ramp vibration (rhoA/2) int eta_dot^2",
        ramp_vibration,
    );
    m.kinetic(
        "Ek5",
        "paper (4)",
        "ramp rotation (1/2) Jr xi1_dot^2",
        &half * &j_r * &dxi1 * &dxi1,
    );

    // Potential energy (5)-(20).
    m.potential(
        "Ep1",
        "paper (6)",
        "ground deformation under A and D",
        &half
            * &c
            * ((&xi0 + &l3 * &xi1).pow(Atom::num(2)) + (&xi0 - &l4 * &xi1).pow(Atom::num(2))),
    );
    m.potential(
        "Ep2",
        "paper (7)",
        "bottom construction",
        &g1 * (&l6 + &xi0),
    );
    m.potential(
        "Ep3",
        "paper (8)",
        "chassis-stabilizer girder",
        &half * &cs * &l5 * &l5 * &xi1 * &xi1,
    );
    m.potential(
        "Ep4",
        "paper (9)",
        "stabilizers",
        &g6 * (Atom::num(2) * (&l6 + &xi0) + (&l3 - &l4) * &xi1),
    );
    m.potential(
        "Ep5",
        "paper (10)",
        "top construction",
        &g2 * (&l6 + &xi0 + &l2 * &xi1 + &l11),
    );
    m.potential(
        "Ep6",
        "paper (11)",
        "carriage",
        &g3 * (&l6 + &l8 + &xi0 + &l2 * &xi1),
    );

    let ep71 = &e_mod * &i_y / Atom::num(2)
        * integrate(&(&eta_curvature * &eta_curvature), lambda, &zero, &l10)?;
    m.potential("Ep7,1", "paper (13)", "ramp bending", ep71);

    // Axial force (15)-(16): N2 below the rocket, N1 above it.
    let n1 = &q4 * &sin_b * (&l10 - &lam);
    let n2 = &n1 + &g5 * &mu * &cos_b + &g5 * &sin_b;
    let slope2 = &eta_slope * &eta_slope / Atom::num(2);
    let ep72 = integrate(&(&n2 * &slope2), lambda, &zero, &xi2)?
        + integrate(&(&n1 * &slope2), lambda, &xi2, &l10)?;
    m.potential("Ep7,2", "paper (14)-(16)", "ramp axial force", ep72);

    // Transversal force (17)-(19), MODEL.md's reading of the case table; both regimes.
    let f_k = (&g5 * &xi2 + &half * &g4 * &l10) * &cos_b / &l9;
    let ft1 = &q4 * (&l10 - &lam) * &cos_b;
    let ft2 = (&q4 * (&l10 - &lam) + &g5) * &cos_b;
    let ft3 = &ft2 - &f_k;
    let ft4 = &ft1 - &f_k;
    let w = &eta_over_lambda / Atom::num(2);
    let part = |ft: &Atom, a: &Atom, b: &Atom| integrate(&(ft * &w), lambda, a, b);
    let ep73_beyond = part(&ft3, &zero, &l9)? + part(&ft2, &l9, &xi2)? + part(&ft1, &xi2, &l10)?;
    let ep73_within = part(&ft3, &zero, &xi2)? + part(&ft4, &xi2, &l9)? + part(&ft1, &l9, &l10)?;
    m.coincide(
        "Ep7,3 (18)",
        ("0 <= xi2 <= l9", ep73_within.clone()),
        ("l9 < xi2 <= l10", ep73_beyond),
    );
    m.potential(
        "Ep7,3",
        "paper (17)-(19)",
        "ramp transversal force (regime 0 <= xi2 <= l9)",
        ep73_within,
    );
    m.potential("Ep8", "paper (20)", "rocket weight", &g5 * &point_s.z);

    // Thrust minus friction along e, at S (21); friction only while sliding.
    let axial = &thrust - &sliding * &mu * &g5 * &cos_b;
    m.force(
        "Q",
        "paper (21)",
        "thrust F_p minus friction mu G5 cos(beta) while sliding, along e at S",
        tangent.scaled(&axial),
        point_s.clone(),
    );

    // Stability criteria: ground compression under the supports.
    m.output(
        "ground_compression_a",
        "MODEL.md",
        "Delta_A = -(xi0 + l3 xi1)",
        -(&xi0 + &l3 * &xi1),
    );
    m.output(
        "ground_compression_d",
        "MODEL.md",
        "Delta_D = -(xi0 - l4 xi1)",
        -(&xi0 - &l4 * &xi1),
    );
    m.output(
        "rocket_x",
        "MODEL.md",
        "horizontal position of the rocket S [m]",
        point_s.x.clone(),
    );
    m.output(
        "rocket_z",
        "MODEL.md",
        "height of the rocket S [m]",
        point_s.z.clone(),
    );
    Ok(m)
}
