//! The paper model: four degrees of freedom, term by term as `shared/MODEL.md` states it.
//! Equation numbers are the paper's. The shared kinematics and the terms the complete model
//! keeps unchanged are in `geometry.rs`; the terms particular to the paper are here.

use symbolica::atom::{Atom, AtomCore};

use crate::integrate::integrate;
use crate::model::Model;
use crate::models::geometry::{criteria_outputs, declare, shared_terms};

/// State the paper model.
pub fn model() -> Result<Model, String> {
    let mut m = Model::new(
        "paper",
        "Rocket launcher, four degrees of freedom: the paper model (MODEL.md)",
        "derive/src/models/paper.rs",
    );
    let l = declare(&mut m);
    let j_r = m.parameter(
        "ramp_rotary_inertia",
        "Jr",
        "J_r",
        "ramp rotary inertia about P [kg m^2]",
    );
    shared_terms(&mut m, &l)?;
    let (lambda, lam, zero, half) = (l.lambda, l.lam(), Atom::num(0), Atom::num(1) / Atom::num(2));
    let [_, _, xi2, xi3] = &l.xi;
    let [_, dxi1, _, dxi3] = &l.dxi;

    // Kinetic energy (4) of the ramp: its vibration only, and its rotation about P.
    let eta_rate = dxi3 * l.phi(&lam);
    let vibration = &half * &l.rho_a * integrate(&(&eta_rate * &eta_rate), lambda, &zero, &l.l10)?;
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
        &half * &j_r * dxi1 * dxi1,
    );

    // Axial force (14)-(16): N2 below the rocket, N1 above it.
    let slope = (xi3 * l.phi(&lam)).derivative(lambda);
    let n1 = &l.q4 * &l.sin_b * (&l.l10 - &lam);
    let n2 = &n1 + &l.g5 * &l.mu * &l.cos_b + &l.g5 * &l.sin_b;
    let slope2 = &slope * &slope / Atom::num(2);
    let ep72 = integrate(&(&n2 * &slope2), lambda, &zero, xi2)?
        + integrate(&(&n1 * &slope2), lambda, xi2, &l.l10)?;
    m.potential("Ep7,2", "paper (14)-(16)", "ramp axial force", ep72);

    // Transversal force (17)-(19), MODEL.md's reading of the case table; both regimes.
    let f_k = (&l.g5 * xi2 + &half * &l.g4 * &l.l10) * &l.cos_b / &l.l9;
    let ft1 = &l.q4 * (&l.l10 - &lam) * &l.cos_b;
    let ft2 = (&l.q4 * (&l.l10 - &lam) + &l.g5) * &l.cos_b;
    let ft3 = &ft2 - &f_k;
    let ft4 = &ft1 - &f_k;
    // η/λ, regular at λ = 0 (17), halved.
    let w = xi3 * (&lam - &l.l9) / &l.span / Atom::num(2);
    let part = |ft: &Atom, a: &Atom, b: &Atom| integrate(&(ft * &w), lambda, a, b);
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
    criteria_outputs(&mut m, &l);
    Ok(m)
}
