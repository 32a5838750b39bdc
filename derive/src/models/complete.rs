//! The complete model: the paper's coordinates and parameters, with the corrections of the
//! audit (`docs/audit.md`). Each term says what it changes against the paper model.

use symbolica::atom::{Atom, AtomCore};
use symbolica::symbol;

use crate::integrate::integrate;
use crate::model::Model;
use crate::models::geometry::{criteria_outputs, declare, shared_terms};

/// State the complete model.
pub fn model() -> Result<Model, String> {
    let mut m = Model::new(
        "complete",
        "Rocket launcher, four degrees of freedom: the paper model completed (docs/audit.md)",
        "derive/src/models/complete.rs",
    );
    let l = declare(&mut m);
    let j_c = m.parameter(
        "chassis_pitch_inertia",
        "JC",
        "J_C",
        "pitch inertia of the bottom construction about C [kg m^2]",
    );
    shared_terms(&mut m, &l)?;
    let (lambda, lam, zero, half) = (l.lambda, l.lam(), Atom::num(0), Atom::num(1) / Atom::num(2));
    let [_, _, xi2, xi3] = &l.xi;
    let dxi1 = &l.dxi[1];

    // Audit 4: the chassis is a body, not a point: its pitch inertia.
    m.kinetic(
        "Ek1",
        "audit 4",
        "pitch of the bottom construction (1/2) JC xi1_dot^2",
        &half * &j_c * dxi1 * dxi1,
    );

    // Audit 5: every point of the deflected ramp moves with the chassis, rotates with ξ1 and
    // vibrates with ξ3; its rotation about P is part of this (no separate J_r).
    let ramp_velocity = m.velocity(&l.ramp_point(&lam));
    let ramp =
        &half * &l.rho_a * integrate(&ramp_velocity.dot(&ramp_velocity), lambda, &zero, &l.l10)?;
    m.kinetic(
        "Ek5",
        "audit 5",
        "ramp (rhoA/2) int |R_dot(lambda)|^2 over the deflected ramp",
        ramp,
    );

    // Audit 1: the ramp's own weight, on the supports, the pitch and the deflection.
    let ramp_height = l.ramp_point(&lam).z;
    let ep9 = &l.q4 * integrate(&ramp_height, lambda, &zero, &l.l10)?;
    m.potential("Ep9", "audit 1", "ramp weight q4 int z(lambda)", ep9);

    // Audit 3: a compressive axial force softens the beam: −½∫N η'², N the compression from
    // the ramp's weight beyond λ, less the tension of the friction the rocket drags up the
    // ramp below it while sliding.
    let slope = (xi3 * l.phi(&lam)).derivative(lambda);
    let slope2 = &slope * &slope / Atom::num(2);
    let compression = &l.q4 * &l.sin_b * (&l.l10 - &lam);
    let below = &compression - &l.sliding * &l.mu * &l.g5 * &l.cos_b;
    let ep72 = -(integrate(&(&below * &slope2), lambda, &zero, xi2)?
        + integrate(&(&compression * &slope2), lambda, xi2, &l.l10)?);
    m.potential(
        "Ep7,2",
        "audit 3",
        "ramp axial force, compression softening",
        ep72,
    );
    // Audits 2 and 6: no Ep7,3. The transverse loads are the weights already in Ep8 and Ep9;
    // the cylinder's reaction F_K acts where η(l9) = 0 and does no work.

    // Thrust: an external force on the rocket (21).
    m.force(
        "Q thrust",
        "paper (21)",
        "thrust F_p along e at S",
        l.tangent.scaled(&l.thrust),
        l.rocket(),
    );
    // Audit 6: friction is an internal pair: on the rocket at S and, opposite, on the ramp's
    // material point under it, so it works only on the relative motion ξ2.
    let friction = &l.sliding * &l.mu * &l.g5 * &l.cos_b;
    m.force(
        "Q friction on rocket",
        "audit 6",
        "friction mu G5 cos(beta) against the sliding, at S",
        l.tangent.scaled(&(-&friction)),
        l.rocket(),
    );
    let contact = symbol!("contact");
    m.force_on_material_point(
        "Q friction on ramp",
        "audit 6",
        "its reaction on the ramp point under the rocket",
        l.tangent.scaled(&friction),
        l.ramp_point(&Atom::var(contact)),
        contact,
        xi2.clone(),
    );
    criteria_outputs(&mut m, &l);
    Ok(m)
}
