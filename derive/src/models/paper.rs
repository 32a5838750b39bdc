//! The paper model: four degrees of freedom, term by term as docs/model.md states it.
//! Equation numbers are the paper's. The shared kinematics and the terms the complete model
//! keeps unchanged are in `geometry.rs`; the terms particular to the paper are here.

use symbolica::atom::{Atom, AtomCore};

use crate::model::{Model, ParameterSpec};
use crate::models::geometry::{
    criteria_outputs, declare, load_outputs, shared_terms, slope, At, Layout,
};

/// State the paper model.
pub fn model() -> Result<Model, String> {
    let mut m = Model::new(
        "paper",
        "Rocket launcher, four degrees of freedom: the paper model (docs/model.md)",
        "derive/src/models/paper.rs",
    );
    let layout = Layout {
        rocket: true,
        ramp_modes: 1,
        rocket_symbols: false,
    };
    let l = declare(&mut m, layout)?;
    let j_r = m.parameter(
        ParameterSpec::positive(
            "ramp_rotary_inertia",
            "Jr",
            "J_r",
            "kg m^2",
            0.0,
            "ramp rotary inertia about P (a uniform rod: rhoA l10^3/3 unless given)",
        )
        .derived(&l.rho_a * l.l10.pow(Atom::num(3)) / Atom::num(3)),
    );
    shared_terms(&mut m, &l, true)?;
    let (lam, half) = (l.lam(), Atom::num(1) / Atom::num(2));
    let (xi2, xi3, dxi3) = (&l.xi2, &l.ramp[0], &l.dramp[0]);

    // Kinetic energy (4) of the ramp: its vibration only, and its rotation about P.
    let phi = &l.shapes(&At::Lambda)[0];
    let eta_rate = dxi3 * phi;
    let vibration =
        &half * &l.rho_a * l.integrate_ramp(&(&eta_rate * &eta_rate), &l.pivot(), &l.tip())?;
    m.kinetic(
        "Ek5",
        "paper (4)",
        "ramp vibration (rhoA/2) int eta_dot^2",
        vibration,
    );
    m.kinetic(
        "Ek5",
        "paper (4)",
        "ramp rotation (1/2) Jr xi1_dot^2",
        &half * &j_r * &l.dxi1 * &l.dxi1,
    );

    // Axial force (14)-(16): N2 below the rocket, N1 above it.
    let slope2 = slope(&l).pow(Atom::num(2)) / Atom::num(2);
    let n1 = &l.q4 * &l.sin_b * (&l.l10 - &lam);
    let n2 = &n1 + &l.g5 * &l.mu * &l.cos_b + &l.g5 * &l.sin_b;
    let ep72 = l.integrate_ramp(&(&n2 * &slope2), &l.pivot(), &At::Rocket)?
        + l.integrate_ramp(&(&n1 * &slope2), &At::Rocket, &l.tip())?;
    m.potential("Ep7,2", "paper (14)-(16)", "ramp axial force", ep72);

    // Transversal force (17)-(19), docs/model.md's reading of the case table; both regimes.
    let f_k = (&l.g5 * xi2 + &half * &l.g4 * &l.l10) * &l.cos_b / &l.l9;
    let ft1 = &l.q4 * (&l.l10 - &lam) * &l.cos_b;
    let ft2 = (&l.q4 * (&l.l10 - &lam) + &l.g5) * &l.cos_b;
    let ft3 = &ft2 - &f_k;
    let ft4 = &ft1 - &f_k;
    // η/λ, regular at λ = 0 (17), halved.
    let span = &l.l10 * (&l.l10 - &l.l9);
    let w = xi3 * (&lam - &l.l9) / span / Atom::num(2);
    let part =
        |ft: &Atom, a: &Atom, b: &Atom| crate::integrate::integrate(&(ft * &w), l.lambda, a, b);
    let zero = Atom::num(0);
    let beyond = part(&ft3, &zero, &l.l9)? + part(&ft2, &l.l9, xi2)? + part(&ft1, xi2, &l.l10)?;
    let within = part(&ft3, &zero, xi2)? + part(&ft4, xi2, &l.l9)? + part(&ft1, &l.l9, &l.l10)?;
    m.coincide(
        "Ep7,3 (18)",
        ("0 <= xi2 <= l9", within.clone()),
        ("l9 < xi2 <= l10", beyond),
    );
    m.potential(
        "Ep7,3",
        "paper (17)-(19)",
        "ramp transversal force (regime 0 <= xi2 <= l9)",
        within,
    );

    // Thrust minus friction along e, at S (21); friction only while sliding.
    let axial = &l.thrust - &l.sliding * &l.mu * &l.g5 * &l.cos_b;
    m.force(
        "Q",
        "paper (21)",
        "thrust F_p minus friction mu G5 cos(beta) while sliding, along e at S",
        l.tangent.scaled(&axial),
        l.rocket(),
    );
    criteria_outputs(&mut m, &l, true);
    load_outputs(&mut m, &l, None);
    Ok(m)
}
