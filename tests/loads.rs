//! The design loads against checks that do not share their derivation: statics by hand at
//! rest, the statically determinate overhang and cylinder reaction of the ramp, and, during a
//! launch, the balance of the vertical forces with the rate of the system's vertical momentum
//! (computed from the series by the independent kinematics of `common`).

mod common;

use common::{chassis_vertical_momentum, vertical_momentum, Which, P};
use launcher::launch::Summary;
use launcher::model::registry;
use launcher::{simulate, Case, Settings};

fn launch(model: &str, modes: Option<usize>, output_step: Option<f64>) -> (launcher::Launch, P) {
    let info = registry::resolve(model, modes).unwrap();
    let case = Case::reference();
    let settings = Settings {
        output_step,
        ..Settings::default()
    };
    let launch = simulate(&case, info, &settings).unwrap();
    let p = P::new(&case.for_model(info).unwrap().resolved);
    (launch, p)
}

fn at_rest(s: &Summary, key: &str) -> f64 {
    *s.static_state
        .get(key)
        .unwrap_or_else(|| panic!("static.{key} missing"))
}

/// The total weight the supports carry: every mass of the model.
fn total_weight(p: &P, with_ramp: bool) -> f64 {
    let ramp = if with_ramp { p.rho_a * p.l10 } else { 0.0 };
    p.g * (p.m1 + 2.0 * p.m6 + p.m2 + p.m3 + p.m5 + p.mr + ramp)
}

/// At rest the support forces carry the weights, and with the girder they balance the
/// weights' moments about C (arms as the model's kinematics has them: the body points' x
/// offsets, the ramp's points l1 − λ cos β, the rocket at the pivot P).
#[test]
fn at_rest_the_support_and_girder_forces_balance_the_weights_and_their_moments() {
    for (model, ramp_on_supports) in [("paper", false), ("complete", true), ("complete_4", true)] {
        let (l, p) = launch(model, None, None);
        let s = &l.summary;
        let (fa, fd) = (
            at_rest(s, "support_force_a_n"),
            at_rest(s, "support_force_d_n"),
        );
        let fg = at_rest(s, "girder_force_n");
        let w = total_weight(&p, ramp_on_supports);
        let vertical = (fa + fd) / w - 1.0;
        let beta = p.alpha - at_rest(s, "xi1_rad");
        let ramp_moment = if ramp_on_supports {
            p.rho_a * p.g * (p.l1 * p.l10 - beta.cos() * p.l10 * p.l10 / 2.0)
        } else {
            0.0
        };
        let weights = p.g * (p.m6 * (p.l3 - p.l4) + (p.m2 + p.m3) * p.l2 + (p.m5 + p.mr) * p.l1)
            + ramp_moment;
        let supports = p.l3 * fa - p.l4 * fd - p.l5 * fg;
        let scale = p.g * (p.m1 + p.m2 + p.m3) * p.l3;
        let moment = (supports - weights) / scale;
        println!(
            "{model}: F_A {fa:.1} N, F_D {fd:.1} N, girder {fg:.1} N; ΣF/W − 1 = {vertical:.1e}; \
             moments about C: supports and girder {supports:.1} N m, weights {weights:.1} N m ({moment:.1e} of {scale:.3e})"
        );
        assert!(
            vertical.abs() < 1e-9,
            "{model}: vertical balance {vertical:e}"
        );
        // The ramp's deflection and axial softening move the weights' arms by ~1e-4.
        assert!(moment.abs() < 1e-3, "{model}: moment balance {moment:e}");
    }
}

/// The ramp at rest is statically determinate over the cylinder: the overhang a = l10 − l9
/// under its own weight q4 cos β hogs it by q4 cos β a²/2 there (the largest moment along the
/// ramp, as the span's moment falls from it to 0 at the pin), and the cylinder carries
/// q4 cos β l10²/(2 l9) (the rocket at the pivot loads the pin alone). The ramp of N shape
/// functions converges to them (within 1 % from N = 4, the first to hold a quartic on each
/// side of the cylinder); the one-term ramp bends uniformly and has no shear.
#[test]
fn the_ramp_moment_and_cylinder_force_at_rest_converge_to_statics() {
    println!("| N | M(l9) [N m] | error | max |M| along the ramp [N m] | at [m] | error | shear jump at l9 [N] | error |");
    for n in 1..=6 {
        let (l, p) = launch("complete", Some(n), None);
        let s = &l.summary;
        let beta = p.alpha - at_rest(s, "xi1_rad");
        let q = p.rho_a * p.g * beta.cos();
        let a = p.l10 - p.l9;
        let exact_moment = -q * a * a / 2.0;
        let exact_cylinder = q * p.l10 * p.l10 / (2.0 * p.l9);
        let moment = at_rest(s, "ramp_bending_moment_at_support_n_m");
        let d = s.ramp_bending_moment_diagram.as_ref().unwrap();
        let (k, peak) = d
            .at_rest_n_m
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
            .unwrap();
        let cylinder = s.static_state.get("ramp_shear_jump_at_support_n").copied();
        let e_m = moment / exact_moment - 1.0;
        let e_peak = peak.abs() / exact_moment.abs() - 1.0;
        let e_c = cylinder.map(|c| c / exact_cylinder - 1.0);
        println!(
            "| {n} | {moment:.1} | {e_m:+.2e} | {:.1} | {:.3} | {e_peak:+.2e} | {} | {} |",
            peak.abs(),
            d.position_m[k],
            cylinder.map_or("-".into(), |c| format!("{c:.1}")),
            e_c.map_or("-".into(), |e| format!("{e:+.2e}")),
        );
        if n == 1 {
            // Uniform: the same moment at every station, and no cylinder reaction.
            assert!(d
                .at_rest_n_m
                .iter()
                .all(|m| (m / moment - 1.0).abs() < 1e-12));
            assert!(cylinder.is_none());
        }
        // From N = 4, whose quartic holds the exact overhang's deflection (N = 3: 13 % short).
        if n >= 4 {
            assert!(e_m.abs() < 0.01, "N = {n}: M(l9) off by {e_m:e}");
            assert!(e_peak.abs() < 0.01, "N = {n}: max |M| off by {e_peak:e}");
            assert!(
                (d.position_m[k] - p.l9).abs() < 1e-9,
                "the largest |M| is over the cylinder"
            );
        }
        if let Some(e) = e_c.filter(|_| n >= 4) {
            assert!(e.abs() < 0.01, "N = {n}: cylinder force off by {e:e}");
        }
    }
}

/// A model whose moment over the support at rest misses the statics by more than 5 % says so
/// in the launch's warnings, naming the model to use: on the reference launcher and on a
/// heavier, longer one (a 300 mm class pack), every N below 4 and the paper's model; from
/// N = 4 no warning.
#[test]
fn a_model_whose_moments_miss_the_statics_at_rest_says_so() {
    let pack = Case::reference()
        .with("ramp_mass_per_length", 700.0)
        .unwrap()
        .with("ramp_length", 7.6)
        .unwrap()
        .with("ramp_support", 2.0)
        .unwrap()
        .with("ramp_area_moment", 2.5e-3)
        .unwrap()
        .with("chassis_mass", 22000.0)
        .unwrap();
    for (name, case) in [("reference", Case::reference()), ("pack", pack)] {
        for (model, n) in [
            ("paper", 1),
            ("complete", 1),
            ("complete", 2),
            ("complete", 3),
            ("complete", 4),
            ("complete", 6),
        ] {
            let info = registry::resolve(model, Some(n)).unwrap();
            let l = simulate(&case, info, &Settings::default()).unwrap();
            let warning = l
                .summary
                .warnings
                .iter()
                .find(|w| w.contains("not converged"));
            println!("{name} {}: {warning:?}", info.name);
            if model == "complete" && n >= 4 {
                assert!(warning.is_none(), "{name} {}: {warning:?}", info.name);
            } else {
                let w = warning.unwrap_or_else(|| panic!("{name} {}: no warning", info.name));
                assert!(
                    w.contains("complete_4") && w.contains("bending moment"),
                    "{w}"
                );
            }
        }
    }
}

/// Rows left out on each side of the rocket's crossing of the cylinder.
const CROSSING_ROWS: usize = 10;

/// The vertical forces on what P holds, from a series row's columns by key.
type Forces<'a> = dyn Fn(&P, &dyn Fn(&str) -> f64) -> f64 + 'a;

/// The worst |dP/dt − F| / W over a launch at a fine output step, P a vertical momentum from
/// the series' state by the independent kinematics of `common`, its rate by a fourth-order
/// central difference, F the vertical forces on what P holds (from the series' row by column
/// key), W the total weight. Returns the worst, its time and the number of rows.
fn worst_vertical_balance(
    model: &str,
    momentum_of: fn(&P, &[f64], &[f64], Which) -> f64,
    forces: &Forces<'_>,
) -> (f64, f64, usize) {
    let dt = 1e-4;
    let (l, p) = launch(model, None, Some(dt));
    let info = registry::info(model).unwrap();
    let modes = info.coordinates.len() - 3;
    let which = Which::Complete {
        rocket: true,
        modes,
    };
    let series = &l.series;
    let col = |key: &str| {
        series
            .column(key)
            .unwrap_or_else(|| panic!("series column {key}"))
    };
    let q_cols: Vec<usize> = info
        .coordinates
        .iter()
        .map(|c| col(&format!("{}_{}", c.key, c.unit)))
        .collect();
    let v_cols: Vec<usize> = info
        .coordinates
        .iter()
        .map(|c| col(&format!("d{}_{}_s", c.key, c.unit)))
        .collect();
    let momentum: Vec<f64> = series
        .rows
        .iter()
        .map(|r| {
            let q: Vec<f64> = q_cols.iter().map(|&i| r[i]).collect();
            let v: Vec<f64> = v_cols.iter().map(|&i| r[i]).collect();
            assert_eq!(q.len(), which.n());
            momentum_of(&p, &q, &v, which)
        })
        .collect();
    let (mut worst, mut at) = (0.0, 0.0);
    let t = |i: usize| series.rows[i][0];
    for i in 2..series.rows.len() - 2 {
        // On the sampling grid only (the last row is the exit's instant).
        if (t(i + 2) - t(i - 2) - 4.0 * dt).abs() > 1e-9 * dt {
            continue;
        }
        // Nor in the first 10 ms, where the thrust fit's √t term (and the release, where
        // the hold lets go) makes the forces' higher rates too steep for the stencil.
        if t(i - 2) < 0.01 {
            continue;
        }
        // Nor where the rocket crosses the cylinder, for a ramp whose shear jumps there: the
        // equations' third derivative jumps with it, and the dense output loses its order.
        let xi2 = col("xi2_m");
        let side = |k: usize| series.rows[k.min(series.rows.len() - 1)][xi2] > p.l9;
        if modes >= 2 && side(i.saturating_sub(CROSSING_ROWS)) != side(i + CROSSING_ROWS) {
            continue;
        }
        let r = &series.rows[i];
        let rate = (momentum[i - 2] - 8.0 * momentum[i - 1] + 8.0 * momentum[i + 1]
            - momentum[i + 2])
            / (12.0 * dt);
        let e = (rate - forces(&p, &|key| r[col(key)])).abs() / total_weight(&p, true);
        if e > worst {
            worst = e;
            at = t(i);
        }
    }
    (worst, at, series.rows.len())
}

/// During a launch, ξ0 moves every point of the model vertically alike, so the vertical
/// momentum changes by the external vertical forces: the supports' forces, the weights and the
/// thrust's vertical part.
#[test]
fn the_support_forces_change_the_vertical_momentum() {
    for model in ["complete", "complete_4"] {
        let forces = |p: &P, r: &dyn Fn(&str) -> f64| {
            let beta = p.alpha - r("xi1_rad");
            r("support_force_a_n") + r("support_force_d_n") - total_weight(p, true)
                + r("thrust_n") * beta.sin()
        };
        let (worst, at, rows) = worst_vertical_balance(model, vertical_momentum, &forces);
        println!(
            "{model}: {rows} samples; worst |dP_z/dt − (F_A + F_D − W + F_p sin β)| = {worst:.2e} W at t = {at} s"
        );
        assert!(rows > 100);
        assert!(worst < 1e-7, "{model}: momentum balance off by {worst:e} W");
    }
}

/// The pivot's and the cylinder's forces come from the ramp's side (the momentum of the ramp
/// and what it carries). The chassis's side must agree: its vertical momentum changes by the
/// support forces, its weight, and the opposite of the pivot's and the cylinder's forces on the
/// ramp (R_e e + (R_n + F) n, vertical part R_e sin β + (R_n + F) cos β).
#[test]
fn the_pivot_and_cylinder_forces_balance_the_chassis() {
    for model in ["complete", "complete_4"] {
        let chassis_weight = |p: &P| p.g * (p.m1 + 2.0 * p.m6 + p.m2 + p.m3);
        let forces = |p: &P, r: &dyn Fn(&str) -> f64| {
            let beta = p.alpha - r("xi1_rad");
            let on_ramp = r("pivot_force_along_ramp_n") * beta.sin()
                + (r("pivot_force_normal_n") + r("cylinder_force_n")) * beta.cos();
            r("support_force_a_n") + r("support_force_d_n") - chassis_weight(p) - on_ramp
        };
        let (worst, at, rows) = worst_vertical_balance(model, chassis_vertical_momentum, &forces);
        println!(
            "{model}: {rows} samples; worst |dP_z,chassis/dt − (F_A + F_D − W_chassis − (R + F n)_z)| = {worst:.2e} W at t = {at} s"
        );
        assert!(
            worst < 1e-7,
            "{model}: the chassis's balance off by {worst:e} W"
        );
    }
}

/// At rest the ramp is a beam on the pin P and the cylinder at l9: with the weights q4 cos β
/// along it and the rocket's and the riding rockets' at P, the cylinder carries
/// q4 cos β l10²/(2 l9), the pin the rest of the weights' normal part (here a pull) and all of
/// their part along the ramp.
#[test]
fn at_rest_the_pivot_and_cylinder_forces_are_the_ramps_statics() {
    for model in ["complete", "complete_3", "complete_6"] {
        let (l, p) = launch(model, None, None);
        let s = &l.summary;
        let beta = p.alpha - at_rest(s, "xi1_rad");
        let carried = p.g * (p.rho_a * p.l10 + p.m5 + p.mr);
        let cylinder = p.rho_a * p.g * beta.cos() * p.l10 * p.l10 / (2.0 * p.l9);
        let normal = carried * beta.cos() - cylinder;
        let along = carried * beta.sin();
        let got = [
            at_rest(s, "cylinder_force_n"),
            at_rest(s, "pivot_force_normal_n"),
            at_rest(s, "pivot_force_along_ramp_n"),
        ];
        println!(
            "{model}: cylinder {:.1} N (statics {cylinder:.1}), pivot normal {:.1} N ({normal:.1}), along {:.1} N ({along:.1})",
            got[0], got[1], got[2]
        );
        // The deflected ramp moves the weights' arms by ~1e-4 of the ramp.
        for (g, e) in got.iter().zip([cylinder, normal, along]) {
            assert!(
                (g - e).abs() < 1e-3 * carried,
                "{model}: {g} against statics {e}"
            );
        }
    }
}

/// The outcomes the sensitivities report are found in the summary by their keys: a key
/// misspelt in a table fails here instead of dropping the outcome. The complete model with
/// four ramp functions has every load in its plane (the lateral ones null), the spatial one
/// with four in each plane every load.
#[test]
fn every_load_and_sensitivity_outcome_is_a_key_of_the_summary() {
    let (l, _) = launch("complete", Some(4), None);
    let json = serde_json::to_value(&l.summary).unwrap();
    for (key, _) in launcher::launch::sensitivity::outcomes() {
        assert!(
            json.get(key).is_some(),
            "outcome {key} is not a summary key"
        );
    }
    for key in launcher::launch::loads::LOAD_KEYS.iter() {
        let lateral = key.contains("lateral");
        assert_eq!(
            json[key].is_number(),
            !lateral,
            "complete_4 load {key}: {}",
            json[key]
        );
    }
    let (spatial, _) = launch("spatial", Some(4), None);
    let json = serde_json::to_value(&spatial.summary).unwrap();
    for key in launcher::launch::loads::LOAD_KEYS.iter() {
        assert!(json[key].is_number(), "spatial_4 load {key}: {}", json[key]);
    }
    // The one-degree model has no loads: every key is there, null.
    let one_dof = simulate(
        &Case::reference(),
        registry::info("one_dof").unwrap(),
        &Settings::default(),
    )
    .unwrap();
    let json = serde_json::to_value(&one_dof.summary).unwrap();
    for key in launcher::launch::loads::LOAD_KEYS.iter() {
        assert!(json[key].is_null(), "one_dof {key}: {}", json[key]);
    }
}

/// The quantities of the accelerations (the cylinder's and the pivot's forces) have no rates
/// of their own: their extremes are located where their slope along each step changes sign
/// (`LoadWatch::locate_accelerated`), not taken at the step ends (which missed the cylinder's
/// largest force of the one-term model by 2.2 N, 1.6e-4). Against the largest magnitude in a
/// series sampled every 5 µs: never below it, and above it by no more than that sampling
/// misses (2e-6).
#[test]
fn the_extremes_of_the_forces_of_the_accelerations_are_located() {
    let settings = Settings {
        output_step: Some(5e-6),
        ..Settings::default()
    };
    for (model, azimuth) in [("complete", 0.0), ("spatial_4", 30.0)] {
        let case = Case::reference().with("azimuth_deg", azimuth).unwrap();
        let l = simulate(&case, registry::info(model).unwrap(), &settings).unwrap();
        for (column, key) in [
            ("cylinder_force_n", "max_cylinder_force_n"),
            ("pivot_force_normal_n", "max_pivot_force_normal_n"),
            ("pivot_force_lateral_n", "max_pivot_force_lateral_n"),
        ] {
            let Some(i) = l.series.column(column) else {
                continue;
            };
            let sampled = l.series.rows.iter().map(|r| r[i]).fold(0.0f64, |m, v| {
                if v.abs() > m.abs() {
                    v
                } else {
                    m
                }
            });
            let located = l.summary.extremes.loads.get(key).unwrap();
            let excess = located.abs() / sampled.abs() - 1.0;
            println!("{model} {key}: located {located}, sampled {sampled} ({excess:e})");
            assert!(
                excess > -1e-12 && excess < 2e-6,
                "{model} {key}: {located} against {sampled}"
            );
        }
    }
}
