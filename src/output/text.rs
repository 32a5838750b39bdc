//! The human-readable summary of a launch, from the quantities table.

use std::fmt::Write as _;

use super::quantities::{after_exit_verdict, summary_quantities, Quantity, SUMMARY, VERDICTS};
use crate::launch::{AfterExit, Summary};

/// A verdict for people; one that was not judged says why: a launch that ended before the exit
/// (at a lift-off, with `--after-lift-off stop`) cannot judge what the exit decides.
fn verdict(v: Option<bool>, s: &Summary) -> String {
    match v {
        Some(true) => "yes".into(),
        Some(false) => "NO".into(),
        None => match s.ended_by.as_str() {
            "exit" => "not judged (the model lacks the quantity)".into(),
            "lift-off" => "not judged (the launch stopped at the lift-off, before the exit)".into(),
            other => format!("not judged (the launch ended before the exit: {other})"),
        },
    }
}

/// A resting value for people, by the unit its key ends with.
fn at_rest(key: &str, v: f64) -> String {
    let units: [(&str, f64, &str); 6] = [
        ("_n_m", 1e-3, "kN m"),
        ("_m_m", 1e6, "microstrain"),
        ("_pa", 1e-6, "MPa"),
        ("_n", 1e-3, "kN"),
        ("_m", 1e3, "mm"),
        ("_rad", 1e3, "mrad"),
    ];
    for (suffix, scale, unit) in units {
        if let Some(name) = key.strip_suffix(suffix) {
            return format!("{name} = {} {unit}", super::json::fixed(v * scale, 4));
        }
    }
    format!("{key} = {v:e}")
}

/// A short summary with the verdicts.
pub fn summary_text(s: &Summary) -> String {
    let mut o = String::new();
    let mass = s
        .rocket_mass_kg
        .map(|m| format!(", rocket {m} kg"))
        .unwrap_or_default();
    let _ = writeln!(o, "Launch ({} model, {}{mass})", s.model, s.thrust);
    let is_load = |k: &str| {
        ["_n", "_n_m", "_pa", "_m_m"]
            .iter()
            .any(|unit| k.ends_with(unit))
    };
    let shown = |loads: bool| -> Vec<String> {
        s.static_state
            .iter()
            .filter(|(k, _)| !k.starts_with("tip_direction") && is_load(k) == loads)
            .map(|(k, v)| at_rest(k, *v))
            .collect()
    };
    let _ = writeln!(o, "  at rest             {}", shown(false).join(", "));
    let loads = shown(true);
    if !loads.is_empty() {
        let _ = writeln!(o, "  loads at rest       {}", loads.join(", "));
    }
    let quantities = crate::model::registry::info(&s.model)
        .map_or_else(|_| SUMMARY.to_vec(), summary_quantities);
    for q in &quantities {
        if let Some(v) = q.value(s) {
            quantity_row(&mut o, q, v);
        }
    }
    let _ = writeln!(
        o,
        "  allowable tip deflection {:.4} mm, allowable ramp stress {:.1} MPa",
        s.allowables.allowable_tip_deflection_m * 1e3,
        s.allowables.ramp_allowable_stress_pa * 1e-6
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
    if let Some(after) = s.outside_model_after_s {
        // The extremes above stop at the lift-off; the exit values come after it.
        let mut note = format!(
            "  note                     the min and max above cover the launch inside the model, to the lift-off at t = {after:.9} s; the exit values, later, are outside it"
        );
        if let Some(later) = &s.outside_model {
            let mm = |v: Option<f64>| v.map_or("-".into(), |v| super::json::fixed(v * 1e3, 4));
            let _ = write!(
                note,
                " (after it: min compression under A {} mm, under D {} mm, max |tip deflection| {} mm)",
                mm(later.min_ground_compression_a_m),
                mm(later.min_ground_compression_d_m),
                mm(later.max_abs_tip_deflection_m)
            );
        }
        let _ = writeln!(o, "{note}");
    }
    if let Some(t) = s.thrust_clamped_from_s {
        let _ = writeln!(o, "  note                     the thrust fit is negative from {t:.4} s and was clamped to 0");
    }
    for w in &s.warnings {
        let _ = writeln!(o, "  WARNING                  {w}");
    }
    if let Some(after) = &s.after_exit {
        after_exit_text(&mut o, after, &quantities);
    }
    let _ = writeln!(o, "Verdicts");
    for v in VERDICTS {
        if after_exit_verdict(v.key) && s.after_exit.is_none() {
            continue;
        }
        let _ = writeln!(o, "  {:<58} {}", v.label, verdict((v.read)(s), s));
    }
    o
}

/// The free motion after the exit: the summary's extremes over it (its min and max rows,
/// each with its time row).
fn after_exit_text(o: &mut String, after: &AfterExit, quantities: &[Quantity]) {
    let _ = writeln!(
        o,
        "After the exit (the free launcher, model {}, to t = {:.3} s)",
        after.free_model, after.until_s
    );
    let free = Summary {
        extremes: after.extremes.clone(),
        lift_off: after.lift_off.clone(),
        ..Summary::default()
    };
    // Whether the row before was an extreme shown (its time row follows it).
    let mut shown = false;
    for q in quantities {
        let time_row = q.key.ends_with("_time_s") && q.label.trim() == "at";
        let wanted = if time_row {
            shown
        } else {
            q.key.starts_with("min_") || q.key.starts_with("max_") || q.key == "lift_off_time_s"
        };
        let value = if wanted { q.value(&free) } else { None };
        if let Some(v) = value {
            quantity_row(o, q, v);
        }
        shown = !time_row && value.is_some();
    }
    if let Some(l) = &after.lift_off {
        let _ = writeln!(
            o,
            "  LIFT-OFF                 support {} at t = {:.9} s, after the exit",
            l.support, l.time_s
        );
    }
}

/// One quantity's row: its label, its value in its unit.
fn quantity_row(o: &mut String, q: &Quantity, v: f64) {
    let _ = writeln!(
        o,
        "  {:<24} {} {}",
        q.label,
        super::json::fixed(v * q.scale, q.digits),
        q.unit
    );
}

/// `verify`'s report: every outcome's change in the tighter and the richer launch, the
/// verdicts, the moment at rest against the statics, and the line for a report.
pub fn verification_text(v: &crate::studies::verify::Verification) -> String {
    let change = |e: Option<f64>| e.map_or("-".to_string(), |e| format!("{:.2e}", e));
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Verification of the launch ({}): again at rtol {:.0e}, atol {:.0e}, and {}.\n",
        v.model,
        v.tighter_rtol,
        v.tighter_atol,
        v.richer_model.as_ref().map_or(
            "no richer model (its family has no more shape functions)".to_string(),
            |m| format!("with the model {m}")
        )
    );
    let _ = writeln!(
        o,
        "  {:<52} {:>16} {:>12} {:>12}",
        "outcome", "value", "tolerance", "shapes"
    );
    for c in &v.checks {
        let mark = if c.headline {
            ""
        } else {
            " (not in the headline)"
        };
        let _ = writeln!(
            o,
            "  {:<52} {:>16.9e} {:>12} {:>12}{mark}",
            c.key,
            c.value,
            change(c.tolerance),
            change(c.shape_functions)
        );
    }
    o.push('\n');
    if let Some(s) = &v.statics {
        let _ = writeln!(
            o,
            "the moment over the cylinder at rest: {:.2} kN m; the statics of the overhang: {:.2} kN m ({:.2} % off)",
            s.model_n_m / 1e3,
            s.statics_n_m / 1e3,
            100.0 * s.error
        );
    }
    if let Some(e) = &v.energy {
        let _ = writeln!(
            o,
            "the energy balance to the exit: T + V changed by the work of the forces less the dashpots' to {:.1e} J of {:.3e} J ({:.1e})",
            e.residual_j,
            e.work_j,
            e.error
        );
    }
    if v.verdicts_changed.is_empty() {
        let _ = writeln!(o, "verdicts: every one the same in the three launches");
    } else {
        let _ = writeln!(
            o,
            "verdicts: NOT converged: {} came out otherwise in a tighter or richer launch",
            v.verdicts_changed.join(", ")
        );
    }
    let _ = writeln!(
        o,
        "converged to {:.2} % (the largest: {}){}",
        100.0 * v.converged_to,
        if v.worst.is_empty() { "none" } else { &v.worst },
        if v.richer_model.is_none() {
            "; the shape functions not checked (the family has no richer model)"
        } else {
            ""
        }
    );
    o
}
