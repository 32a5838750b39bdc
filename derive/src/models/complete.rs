//! The complete model: the paper's coordinates and parameters with the corrections of the
//! audit (docs/audit.md), a ramp of N shape functions, damping, and unfired rockets riding
//! at the pivot. Each term says what it changes against the paper model. The same file
//! states the launcher without a sliding rocket (`rocket: false`), which carries the
//! launcher between two rockets of a salvo: the same energies without the rocket's own.

use symbolica::atom::{Atom, AtomCore};
use symbolica::symbol;

use crate::model::{Model, ParameterSpec};
use crate::models::geometry::{
    criteria_outputs, curvature, declare, force_summation_bending, friction_tension,
    pivot_reaction, point_kinetic, shared_terms, slope, support_outputs, At, Dashpots, Layout,
};

/// The model's name for a layout: `complete`, `complete_4`, `complete_free`, `complete_free_4`.
pub fn name(layout: Layout) -> String {
    let base = if layout.rocket {
        "complete"
    } else {
        "complete_free"
    };
    if layout.ramp_modes == 1 {
        base.to_string()
    } else {
        format!("{base}_{}", layout.ramp_modes)
    }
}

/// State the complete model for a layout.
pub fn model(layout: Layout) -> Result<Model, String> {
    let name = name(layout);
    let what = if layout.rocket {
        "the paper model completed"
    } else {
        "the launcher between rockets (no sliding rocket)"
    };
    let mut m = Model::new(
        &name,
        &format!(
            "Rocket launcher: {what}, ramp of {} shape function{} (docs/audit.md)",
            layout.ramp_modes,
            if layout.ramp_modes == 1 { "" } else { "s" }
        ),
        "derive/src/models/complete.rs",
    );
    m.family = if layout.rocket {
        "complete"
    } else {
        "complete_free"
    }
    .into();
    // Sensitivities are of a launch: the launcher between rockets does without. With any
    // number of ramp functions: the shape functions' parameter derivatives at the rocket
    // (∂φk/∂l9, ∂φk/∂l10) are auxiliaries of their own and every coefficient is brought to one
    // canonical fraction, so the derivation is quick and its written form deterministic.
    m.sensitivities = layout.rocket;
    m.variant = layout.ramp_modes;
    let l = declare(&mut m, layout)?;
    let j_c = m.parameter(
        ParameterSpec::positive(
            "chassis_pitch_inertia",
            "JC",
            "J_C",
            "kg m^2",
            0.0,
            "pitch inertia of the bottom construction about C (a uniform beam over the supports: m1 (l3 + l4)^2/12 unless given)",
        )
        .derived(&l.m1 * (&l.l3 + &l.l4).pow(Atom::num(2)) / Atom::num(12)),
    );
    let zero_ok = |key, symbol, latex, unit, description| {
        ParameterSpec::positive(key, symbol, latex, unit, 0.0, description).at_least(0.0)
    };
    let c_d = m.parameter(zero_ok(
        "ground_damping",
        "cd",
        "c_d",
        "N s/m",
        "dashpot under each support, in parallel with the ground spring",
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
        "stiffness-proportional damping of the ramp's bending: a mode of angular frequency w gets the damping ratio betar w/2",
    ));
    let m_r = m.parameter(zero_ok(
        "riding_mass",
        "mr",
        "m_r",
        "kg",
        "unfired rockets riding on the ramp at the pivot P (a salvo)",
    ));
    shared_terms(&mut m, &l, layout.rocket)?;
    let (lam, half) = (l.lam(), Atom::num(1) / Atom::num(2));

    // Audit 4: the chassis is a body, not a point: its pitch inertia.
    m.kinetic(
        "Ek1",
        "audit 4",
        "pitch of the bottom construction (1/2) JC xi1_dot^2",
        &half * &j_c * &l.dxi1 * &l.dxi1,
    );

    // Audit 5: every point of the deflected ramp moves with the chassis, rotates with ξ1 and
    // vibrates with its shape amplitudes; its rotation about P is part of this (no J_r).
    let ramp_velocity = m.velocity(&l.ramp_point(&At::Lambda));
    let ramp = &half
        * &l.rho_a
        * l.integrate_ramp(&ramp_velocity.dot(&ramp_velocity), &l.pivot(), &l.tip())?;
    m.kinetic(
        "Ek5",
        "audit 5",
        "ramp (rhoA/2) int |R_dot(lambda)|^2 over the deflected ramp",
        ramp,
    );

    // Audit 1: the ramp's own weight, on the supports, the pitch and the deflection.
    let ramp_height = l.ramp_point(&At::Lambda).z;
    let ep9 = &l.q4 * l.integrate_ramp(&ramp_height, &l.pivot(), &l.tip())?;
    m.potential("Ep9", "audit 1", "ramp weight q4 int z(lambda)", ep9);

    // Audit 3: a compressive axial force softens the beam: −½∫N η'², N the compression from
    // the ramp's weight beyond λ, less the tension of the friction the rocket drags up the
    // ramp below it while sliding.
    let slope2 = slope(&l).pow(Atom::num(2)) / Atom::num(2);
    let compression = &l.q4 * &l.sin_b * (&l.l10 - &lam);
    let mut ep72 = -l.integrate_ramp(&(&compression * &slope2), &l.pivot(), &l.tip())?;
    if layout.rocket {
        ep72 += friction_tension(&mut m, &l, &(&l.g5 * &l.cos_b))?;
    }
    m.potential(
        "Ep7,2",
        "audit 3",
        "ramp axial force, compression softening",
        ep72,
    );
    // Audits 2 and 6: no Ep7,3. The transverse loads are the weights already in Ep8 and Ep9;
    // the cylinder's reaction F_K acts where η(l9) = 0 and does no work.

    // Unfired rockets of a salvo ride at the pivot (their rest position ξ2 = 0).
    m.kinetic(
        "Ek7",
        "salvo",
        "unfired rockets at the pivot P",
        point_kinetic(&m, &m_r, &l.point_p),
    );
    m.potential(
        "Ep10",
        "salvo",
        "weight of the unfired rockets at P",
        &m_r * &l.g * &l.point_p.z,
    );

    // Damping: dashpots beside the ground springs (only while each support touches the
    // ground), at the girder connection, and stiffness-proportional in the ramp's bending.
    let (dxi0, dxi1) = (&l.dxi0, &l.dxi1);
    m.dissipation(
        "D1",
        "damping",
        "ground dashpots under A and D, while each touches the ground",
        &half
            * &c_d
            * (&l.contact_a * (dxi0 + &l.l3 * dxi1).pow(Atom::num(2))
                + &l.contact_d * (dxi0 - &l.l4 * dxi1).pow(Atom::num(2))),
    );
    m.dissipation(
        "D2",
        "damping",
        "girder connection",
        &half * &cs_d * &l.l5 * &l.l5 * dxi1 * dxi1,
    );
    // η̈'' rate: the curvature with every amplitude replaced by its rate.
    let mut curvature_rate = curvature(&l);
    for (a, da) in l.ramp.iter().zip(&l.dramp) {
        curvature_rate = curvature_rate.replace(a.clone()).with(da.clone());
    }
    let d3 = &half
        * &beta_r
        * &l.e_mod
        * &l.i_y
        * l.integrate_ramp(&(&curvature_rate * &curvature_rate), &l.pivot(), &l.tip())?;
    m.dissipation(
        "D3",
        "damping",
        "ramp bending, stiffness-proportional (betar/2) E I int (d/dt eta'')^2",
        d3,
    );

    if layout.rocket {
        // Thrust: an external force on the rocket (21).
        m.force(
            "Q thrust",
            "paper (21)",
            "thrust F_p along e at S",
            l.tangent.scaled(&l.thrust),
            l.rocket(),
        );
        // Audit 6: friction is an internal pair: on the rocket at S and, opposite, on the
        // ramp's material point under it, so it works only on the relative motion ξ2.
        let friction = &l.sliding * &l.mu * &l.g5 * &l.cos_b;
        m.force(
            "Q friction on rocket",
            "audit 6",
            "friction mu G5 cos(beta) against the sliding, at S",
            l.tangent.scaled(&(-&friction)),
            l.rocket(),
        );
        // The ramp's point at the material coordinate c, with its shape values σ_k held
        // fixed for the virtual displacement, then c = ξ2 and σ_k = φ_k(ξ2).
        let at = symbol!("contact_point");
        let held: Vec<_> = (0..l.modes)
            .map(|k| symbol!(&format!("contact_shape{}", k + 1)))
            .collect();
        let material = At::Material(Atom::var(at), held.iter().map(|s| Atom::var(*s)).collect());
        let mut bind = vec![(at, l.xi2.clone())];
        for (s, phi) in held.iter().zip(l.shapes(&At::Rocket)) {
            bind.push((*s, phi));
        }
        m.force_on_material_point(
            "Q friction on ramp",
            "audit 6",
            "its reaction on the ramp point under the rocket",
            (l.tangent.scaled(&friction), l.ramp_point(&material)),
            bind,
        );
    }
    criteria_outputs(&mut m, &l, layout.rocket);
    let dashpots = Dashpots {
        ground: &c_d,
        girder: &cs_d,
    };
    support_outputs(&mut m, &l, Some(dashpots));
    pivot_reaction(&mut m, &l, &m_r, layout.rocket)?;
    // The ramp's bending from the loads on it, converged for any number of shape functions.
    force_summation_bending(&mut m, &l, layout.rocket)?;
    Ok(m)
}
