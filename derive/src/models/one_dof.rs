//! The paper's one-degree-of-freedom model: the rocket sliding on a rigid ramp at the
//! elevation alpha, m5 xi2'' = F_p - G5 (sin alpha + mu cos alpha) (docs/model.md, "Forces").

use symbolica::atom::{Atom, AtomCore};
use symbolica::parse;

use crate::model::{Model, Vec2};
use crate::models::geometry::parameter;

/// State the one-degree-of-freedom model.
pub fn model() -> Result<Model, String> {
    let mut m = Model::new(
        "one_dof",
        "Rocket on a rigid ramp, one degree of freedom (docs/model.md)",
        "derive/src/models/one_dof.rs",
    );
    let g = parameter(&mut m, "gravity");
    let m5 = parameter(&mut m, "rocket_mass");
    let mu = parameter(&mut m, "friction");
    let elevation = parameter(&mut m, "elevation_deg");
    // Where the rocket leaves the ramp; it does not enter the equations.
    let _ = parameter(&mut m, "ramp_length");
    let (xi2, _) = m.coordinate(
        "xi2",
        "\\xi_2",
        "rocket travel along the ramp from the pivot P",
        "m",
        None,
    );
    let g5 = m.shorthand("G5", "G_5", &m5 * &g, "rocket weight");
    let alpha = m.shorthand(
        "alpha",
        "\\alpha",
        &elevation * parse!("pi") / Atom::num(180),
        "elevation [rad]",
    );
    let thrust = m.input("thrust", "F_p", "rocket thrust along the ramp [N]", 0.0);
    let sliding = m.input(
        "sliding",
        "s",
        "1 while the rocket slides (friction on), 0 while held",
        0.0,
    );

    // The rocket on the rigid ramp, from the pivot, along e = (-cos alpha, sin alpha).
    let tangent = Vec2::new(-alpha.cos(), alpha.sin());
    let point_s = tangent.scaled(&xi2);
    let v = m.velocity(&point_s);
    let half = Atom::num(1) / Atom::num(2);
    m.kinetic("Ek6", "paper (4)", "rocket S", &half * &m5 * v.dot(&v));
    m.potential("Ep8", "paper (20)", "rocket weight", &g5 * &point_s.z);
    let axial = &thrust - &sliding * &mu * &g5 * alpha.cos();
    m.force(
        "Q",
        "paper (21)",
        "thrust minus friction while sliding, along e at S",
        tangent.scaled(&axial),
        point_s.clone(),
    );
    m.output(
        "rocket_x",
        "m",
        "docs/model.md",
        "horizontal position of the rocket S",
        point_s.x.clone(),
    );
    m.output(
        "rocket_z",
        "m",
        "docs/model.md",
        "height of the rocket S",
        point_s.z.clone(),
    );
    Ok(m)
}
