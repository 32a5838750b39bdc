//! The design loads against checks that do not share their derivation: statics by hand at
//! rest, the statically determinate overhang and cylinder reaction of the ramp, and, during a
//! launch, the balance of the vertical forces with the rate of the system's vertical momentum
//! (computed from the series by the independent kinematics of `common`).

mod common;

use common::{
    chassis_vertical_momentum, ramp_velocity_moment_beyond, rocket_velocity, vertical_momentum,
    Which, P,
};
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

/// A heavier, longer pack than the reference one (a 300 mm class): a second geometry.
fn pack() -> Case {
    Case::reference()
        .with("ramp_mass_per_length", 700.0)
        .unwrap()
        .with("ramp_length", 7.6)
        .unwrap()
        .with("ramp_support", 2.0)
        .unwrap()
        .with("ramp_area_moment", 2.5e-3)
        .unwrap()
        .with("chassis_mass", 22000.0)
        .unwrap()
}

/// At rest the ramp is a beam on the pin P and the cylinder at l9 under its weight, q = q4 cos β
/// across it (the rocket and the riding rockets at P load the pin alone): the overhang hogs by
/// M(x) = −q (l10 − x)²/2, the span by that plus (l9 − x) F with F = q l10²/(2 l9), and the
/// shear is V(x) = −q (l10 − x), plus F below l9. The moment and the shear come from the
/// loads on the ramp (force summation), so they are these statics for any number of shape
/// functions: at every station of the diagram and at the pivot and the cylinder, to 1e-9 of
/// the largest, on the reference launcher and on a heavier, longer pack.
#[test]
fn at_rest_the_moment_and_shear_along_the_ramp_are_the_statics_for_any_number_of_shape_functions() {
    println!("| launcher | N | M(l9) [N m] | statics [N m] | worst station error | V(0) [N] | V(l9-) [N] | V(l9+) [N] | worst shear error |");
    for (name, case) in [("reference", Case::reference()), ("pack", pack())] {
        for n in [1, 2, 4, 6] {
            let info = registry::resolve("complete", Some(n)).unwrap();
            let l = simulate(&case, info, &Settings::default()).unwrap();
            let s = &l.summary;
            let p = P::new(&case.for_model(info).unwrap().resolved);
            let beta = p.alpha - at_rest(s, "xi1_rad");
            let q = p.rho_a * p.g * beta.cos();
            let cylinder = q * p.l10 * p.l10 / (2.0 * p.l9);
            let moment = |x: f64| {
                let below = if x < p.l9 { (p.l9 - x) * cylinder } else { 0.0 };
                -q * (p.l10 - x).powi(2) / 2.0 + below
            };
            let largest = q * (p.l10 - p.l9).powi(2) / 2.0;
            let d = s.ramp_bending_moment_diagram.as_ref().unwrap();
            let worst = d
                .position_m
                .iter()
                .zip(&d.at_rest_n_m)
                .map(|(&x, &m)| (m - moment(x)).abs() / largest)
                .fold(0.0, f64::max);
            let at_support = at_rest(s, "ramp_bending_moment_at_support_n_m");
            let shears = [
                ("ramp_shear_force_at_pivot_n", -q * p.l10 + cylinder),
                (
                    "ramp_shear_force_below_support_n",
                    -q * (p.l10 - p.l9) + cylinder,
                ),
                ("ramp_shear_force_above_support_n", -q * (p.l10 - p.l9)),
            ];
            let worst_shear = shears
                .iter()
                .map(|(k, e)| (at_rest(s, k) - e).abs() / (q * p.l10))
                .fold(0.0, f64::max);
            println!(
                "| {name} | {n} | {at_support:.2} | {:.2} | {worst:.1e} | {:.2} | {:.2} | {:.2} | {worst_shear:.1e} |",
                moment(p.l9),
                at_rest(s, shears[0].0),
                at_rest(s, shears[1].0),
                at_rest(s, shears[2].0),
            );
            assert!(
                ((at_support - moment(p.l9)) / largest).abs() < 1e-9,
                "{name} N = {n}: M(l9) {at_support} against {}",
                moment(p.l9)
            );
            assert!(worst < 1e-9, "{name} N = {n}: a station off by {worst:e}");
            assert!(
                worst_shear < 1e-9,
                "{name} N = {n}: a shear off by {worst_shear:e}"
            );
        }
    }
}

/// A model whose moment over the support at rest misses the statics by more than 5 % says so
/// in the launch's warnings, naming the model to use: the paper's model (its moment is its
/// one shape function's curvature), on the reference launcher and on a heavier, longer pack;
/// the complete models, whose moments come from the loads, at any N not.
#[test]
fn a_model_whose_moments_miss_the_statics_at_rest_says_so() {
    for (name, case) in [("reference", Case::reference()), ("pack", pack())] {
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
            if model == "complete" {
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

/// During a launch the moments from the loads converge with the number of shape functions:
/// the largest |M| along the ramp and over the cylinder of N = 1…5 against N = 6, on the
/// reference launcher and on a heavier, longer pack (the table is printed).
#[test]
fn the_launch_moments_from_the_loads_converge_with_the_number_of_shape_functions() {
    println!("| launcher | N | max |M| along [N m] | at [m] | at [s] | against N = 6 | max |M(l9)| [N m] | against N = 6 |");
    for (name, case) in [("reference", Case::reference()), ("pack", pack())] {
        let peaks: Vec<(f64, f64, f64, f64)> = (1..=6)
            .map(|n| {
                let info = registry::resolve("complete", Some(n)).unwrap();
                let l = simulate(&case, info, &Settings::default()).unwrap();
                let loads = &l.summary.extremes.loads;
                let get = |k: &str| loads.get(k).unwrap();
                (
                    get("max_abs_ramp_bending_moment_n_m"),
                    get("max_abs_ramp_bending_moment_at_m"),
                    get("max_abs_ramp_bending_moment_time_s"),
                    get("max_abs_ramp_bending_moment_at_support_n_m"),
                )
            })
            .collect();
        let (along6, support6) = (peaks[5].0, peaks[5].3);
        for (k, &(along, at, t, support)) in peaks.iter().enumerate() {
            let (e_along, e_support) = (along / along6 - 1.0, support / support6 - 1.0);
            println!(
                "| {name} | {} | {along:.1} | {at:.3} | {t:.5} | {:+.2} % | {support:.1} | {:+.2} % |",
                k + 1,
                100.0 * e_along,
                100.0 * e_support
            );
            assert!(
                e_along.abs() < TOLERANCE_AGAINST_SIX[k],
                "{name} N = {}: the peak along the ramp off N = 6 by {e_along:e}",
                k + 1
            );
            assert!(
                e_support.abs() < TOLERANCE_AGAINST_SIX[k],
                "{name} N = {}: the peak over the cylinder off N = 6 by {e_support:e}",
                k + 1
            );
        }
    }
}

/// How far the peak moments of N = 1…6 may lie from N = 6's (measured: N = 1 4.7 % on the
/// reference launcher and 0.4 % on the pack, N = 2 1.1 %, N = 3 0.7 %, N = 4 and 5 0.16 %;
/// the curvature's of N = 1 was 61 % short).
const TOLERANCE_AGAINST_SIX: [f64; 6] = [0.06, 0.015, 0.01, 0.0025, 0.0025, 1e-15];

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

/// During a launch the moment over the cylinder is the balance of the overhang: its weight,
/// its inertia (the rate of ∫ (λ − l9) Ṙ dλ from the independent kinematics of `common`, by a
/// fourth-order central difference over a 20 µs series) and the rocket's load while it is
/// beyond l9 (its weight less m5 n·S̈): against the model's `ramp_bending_moment_at_support`
/// at every row away from the release and the rocket's crossing of the cylinder, to 1e-6 of
/// the launch's largest moment.
#[test]
fn the_moment_over_the_cylinder_is_the_balance_of_the_overhang() {
    for model in ["complete", "complete_4"] {
        let dt = 2e-5;
        let (l, p) = launch(model, None, Some(dt));
        let info = registry::info(model).unwrap();
        let which = Which::Complete {
            rocket: true,
            modes: info.coordinates.len() - 3,
        };
        let series = &l.series;
        let col = |key: &str| series.column(key).unwrap();
        let state = |r: &[f64]| -> (Vec<f64>, Vec<f64>) {
            let q = info
                .coordinates
                .iter()
                .map(|c| r[col(&format!("{}_{}", c.key, c.unit))]);
            let v = info
                .coordinates
                .iter()
                .map(|c| r[col(&format!("d{}_{}_s", c.key, c.unit))]);
            (q.collect(), v.collect())
        };
        // Per row: ∫ (λ − l9) Ṙ dλ beyond the cylinder, and Ṡ.
        type Rates = ((f64, f64), (f64, f64));
        let moments: Vec<Rates> = series
            .rows
            .iter()
            .map(|r| {
                let (q, v) = state(r);
                (
                    ramp_velocity_moment_beyond(&p, &q, &v, which, p.l9),
                    rocket_velocity(&p, &q, &v, which),
                )
            })
            .collect();
        let rate = |i: usize, f: fn(&Rates) -> (f64, f64)| {
            let g = |k: usize| f(&moments[k]);
            let d = |a: f64, b: f64, c: f64, e: f64| (a - 8.0 * b + 8.0 * c - e) / (12.0 * dt);
            let (a, b, c, e) = (g(i - 2), g(i - 1), g(i + 1), g(i + 2));
            (d(a.0, b.0, c.0, e.0), d(a.1, b.1, c.1, e.1))
        };
        let largest = l
            .summary
            .extremes
            .loads
            .get("max_abs_ramp_bending_moment_at_support_n_m")
            .unwrap();
        let (t, xi2, m) = (0, col("xi2_m"), col("ramp_bending_moment_at_support_n_m"));
        let (mut worst, mut at, mut rows) = (0.0f64, 0.0, 0);
        for i in 2..series.rows.len() - 2 {
            let row = |k: usize| &series.rows[k];
            if (row(i + 2)[t] - row(i - 2)[t] - 4.0 * dt).abs() > 1e-9 * dt || row(i - 2)[t] < 0.01
            {
                continue;
            }
            let side = |k: usize| series.rows[k.min(series.rows.len() - 1)][xi2] > p.l9;
            if side(i.saturating_sub(CROSSING_ROWS)) != side(i + CROSSING_ROWS) {
                continue;
            }
            let r = row(i);
            let beta = p.alpha - r[col("xi1_rad")];
            let n = (beta.sin(), beta.cos());
            let inertia = rate(i, |m| m.0);
            let rocket = rate(i, |m| m.1);
            let a = p.l10 - p.l9;
            let mut balance =
                -p.rho_a * p.g * n.1 * a * a / 2.0 - p.rho_a * (n.0 * inertia.0 + n.1 * inertia.1);
            if r[xi2] > p.l9 {
                balance += (r[xi2] - p.l9)
                    * (-p.m5 * p.g * n.1 - p.m5 * (n.0 * rocket.0 + n.1 * rocket.1));
            }
            let e = (balance - r[m]).abs() / largest;
            rows += 1;
            if e > worst {
                (worst, at) = (e, r[t]);
            }
        }
        println!("{model}: the moment over the cylinder against the overhang's balance: worst {worst:.2e} of {largest:.0} N m at t = {at:.5} s, {rows} rows");
        assert!(rows > 1000, "{model}: {rows} rows compared");
        assert!(
            worst < 1e-6,
            "{model}: off the overhang's balance by {worst:e} at {at} s"
        );
    }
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
