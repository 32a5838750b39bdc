//! The human-readable summary of a launch, from the quantities table.

use std::fmt::Write as _;

use super::quantities::{SUMMARY, VERDICTS};
use crate::launch::Summary;

fn verdict(v: Option<bool>) -> &'static str {
    match v {
        Some(true) => "yes",
        Some(false) => "NO",
        None => "not judged (the model lacks the quantity)",
    }
}

/// A short summary with the verdicts.
pub fn summary_text(s: &Summary, allowable_tip_deflection: f64) -> String {
    let mut o = String::new();
    let mass = s
        .rocket_mass_kg
        .map(|m| format!(", rocket {m} kg"))
        .unwrap_or_default();
    let _ = writeln!(o, "Launch ({} model, {}{mass})", s.model, s.thrust);
    let rest: Vec<String> = s
        .static_state
        .iter()
        .filter(|(k, _)| !k.starts_with("tip_direction"))
        .map(|(k, v)| match k.rsplit_once('_') {
            Some((name, "m")) => format!("{name} = {:.4} mm", v * 1e3),
            Some((name, "rad")) => format!("{name} = {:.4} mrad", v * 1e3),
            _ => format!("{k} = {v:e}"),
        })
        .collect();
    let _ = writeln!(o, "  at rest             {}", rest.join(", "));
    for q in SUMMARY {
        let Some(v) = (q.read)(s) else {
            continue;
        };
        let _ = writeln!(
            o,
            "  {:<24} {:.*} {}",
            q.label,
            q.digits,
            v * q.scale,
            q.unit
        );
    }
    let _ = writeln!(
        o,
        "  allowable tip deflection {:.4} mm",
        allowable_tip_deflection * 1e3
    );
    if let Some(l) = &s.lift_off {
        let after = match s.outside_model_after_s {
            Some(_) => "; results after it are outside the model (bilateral springs)",
            None => "",
        };
        let _ = writeln!(
            o,
            "  LIFT-OFF                 support {} at t = {:.9} s{after}",
            l.support, l.time_s
        );
    }
    for c in &s.contact_changes {
        let what = if c.in_contact {
            "lands"
        } else {
            "leaves the ground"
        };
        let _ = writeln!(
            o,
            "  contact                  {} {what} at t = {:.9} s",
            c.support, c.time_s
        );
    }
    if let Some(t) = s.thrust_clamped_from_s {
        let _ = writeln!(o, "  note                     the thrust fit is negative from {t:.4} s and was clamped to 0");
    }
    for w in &s.warnings {
        let _ = writeln!(o, "  WARNING                  {w}");
    }
    let _ = writeln!(o, "Verdicts");
    for v in VERDICTS {
        let _ = writeln!(o, "  {:<58} {}", v.label, verdict((v.read)(s)));
    }
    o
}
