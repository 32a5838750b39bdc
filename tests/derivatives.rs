//! The derived derivatives, the linearisation and the sensitivities, each against something
//! that does not share its derivation: central differences of the generated M, f and outputs,
//! an eigenproblem built from differences of f, central differences of whole launches, and
//! the closed form of the one-degree-of-freedom launch.

use launcher::launch::rest::rest_inputs;
use launcher::launch::sensitivities;
use launcher::model::dynamic::{equations, Equations};
use launcher::model::registry;
use launcher::studies::modes::linearise;
use launcher::{simulate, Case, Settings};
use nalgebra::DMatrix;

/// Every model with derived Jacobians (every model a launch uses: paper, complete with 1 to 6
/// ramp functions, one_dof), from the registry.
fn models() -> Vec<&'static str> {
    let names: Vec<&str> = registry::models()
        .iter()
        .filter(|m| m.sensitivities)
        .map(|m| m.name)
        .collect();
    assert!(names.len() >= 8, "models with sensitivities: {names:?}");
    names
}

fn parameters(name: &str, case: &Case) -> Vec<f64> {
    let model = registry::info(name).unwrap();
    case.for_model(model).unwrap().resolved.parameters
}

/// A generic state: every coordinate and rate off zero, the rocket at `travel`, thrust on
/// and sliding (so that every term of the residual is live).
fn state(eq: &dyn Equations, travel: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let info = eq.info();
    let n = info.coordinates.len();
    let mut q: Vec<f64> = (0..n).map(|i| 1e-3 * (1.0 + 0.37 * i as f64)).collect();
    let mut v: Vec<f64> = (0..n).map(|i| 2e-2 * (1.0 - 0.41 * i as f64)).collect();
    let a: Vec<f64> = (0..n).map(|i| 0.3 * (0.5 + 0.29 * i as f64)).collect();
    if let Some(t) = info.coordinate("xi2") {
        q[t] = travel;
        v[t] = 12.0;
    }
    let mut u = rest_inputs(info).to_vec();
    u.truncate(info.inputs.len());
    if let Some(k) = info.input("thrust") {
        u[k] = 2.1e4;
    }
    if let Some(k) = info.input("sliding") {
        u[k] = 1.0;
    }
    v.truncate(n);
    (q, v, a, u)
}

fn residual(eq: &dyn Equations, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Vec<f64> {
    let (m, f) = eq.dynamics(q, v, u);
    (0..f.len())
        .map(|i| f[i] - (0..a.len()).map(|j| m[i][j] * a[j]).sum::<f64>())
        .collect()
}

/// A central difference with the size of its rounding error, row by row.
struct Difference {
    value: Vec<f64>,
    noise: Vec<f64>,
}

fn central(x: &[f64], j: usize, h: f64, at: &dyn Fn(&[f64]) -> Vec<f64>) -> Difference {
    let (mut up, mut down) = (x.to_vec(), x.to_vec());
    up[j] += h;
    down[j] -= h;
    let (a, b) = (at(&up), at(&down));
    Difference {
        value: a.iter().zip(&b).map(|(a, b)| (a - b) / (2.0 * h)).collect(),
        noise: a
            .iter()
            .zip(&b)
            .map(|(a, b)| 1e-14 * a.abs().max(b.abs()) / h)
            .collect(),
    }
}

/// Each row of a derived column against a difference: within `tol` of the column's largest
/// entry, plus the difference's own rounding error.
fn check_column(what: &str, exact: &[f64], d: &Difference, tol: f64) {
    let scale = exact
        .iter()
        .chain(&d.value)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (e, v)) in exact.iter().zip(&d.value).enumerate() {
        assert!(
            (e - v).abs() <= tol * scale + d.noise[i],
            "{what}, row {i}: derived {e:e}, difference {v:e} (column scale {scale:e})"
        );
    }
}

#[test]
fn residual_jacobians_match_differences_of_m_and_f() {
    let case = Case::reference();
    for name in models() {
        let p = parameters(name, &case);
        let eq = equations(name, &p).unwrap();
        // Before and past the elevating cylinder (ramp_support = 2.5 m).
        for travel in [1.0, 4.0] {
            let (q, v, a, u) = state(eq.as_ref(), travel);
            let (jq, jv) = eq.jacobians(&q, &v, &u, &a).expect("derived Jacobians");
            let n = q.len();
            for j in 0..n {
                let h = 1e-6 * q[j].abs().max(1.0);
                let d = central(&q, j, h, &|x| residual(eq.as_ref(), x, &v, &u, &a));
                let col: Vec<f64> = (0..n).map(|i| jq[i][j]).collect();
                check_column(
                    &format!("{name} dr/dq{j} at xi2 = {travel}"),
                    &col,
                    &d,
                    1e-6,
                );
                // Quadratic in the rates: any step is exact but for rounding.
                let h = 1e-3 * v[j].abs().max(1.0);
                let d = central(&v, j, h, &|x| residual(eq.as_ref(), &q, x, &u, &a));
                let col: Vec<f64> = (0..n).map(|i| jv[i][j]).collect();
                check_column(
                    &format!("{name} dr/ddq{j} at xi2 = {travel}"),
                    &col,
                    &d,
                    1e-6,
                );
            }
            let ju = eq.input_jacobian(&q, &v, &u, &a).unwrap();
            for k in 0..u.len() {
                let d = central(&u, k, 1e-3 * u[k].abs().max(1.0), &|x| {
                    residual(eq.as_ref(), &q, &v, x, &a)
                });
                let col: Vec<f64> = (0..n).map(|i| ju[i][k]).collect();
                check_column(&format!("{name} dr/du{k}"), &col, &d, 1e-7);
            }
        }
    }
}

#[test]
fn parameter_jacobians_match_differences_of_m_f_and_outputs() {
    let case = Case::reference();
    for name in models() {
        let p = parameters(name, &case);
        let eq = equations(name, &p).unwrap();
        let info = eq.info();
        for travel in [1.0, 4.0] {
            let (q, v, a, u) = state(eq.as_ref(), travel);
            let jp = eq.parameter_jacobian(&q, &v, &u, &a).unwrap();
            let jo = eq.output_parameter_jacobian(&q, &v, &u).unwrap();
            for (k, param) in info.parameters.iter().enumerate() {
                let h = 1e-6 * p[k].abs().max(1e-3);
                let r = |x: &[f64]| {
                    let e = equations(name, x).unwrap();
                    residual(e.as_ref(), &q, &v, &u, &a)
                };
                let d = central(&p, k, h, &r);
                let col: Vec<f64> = jp.iter().map(|row| row[k]).collect();
                let what = format!("{name} dr/d{} at xi2 = {travel}", param.key);
                check_column(&what, &col, &d, 2e-6);
                let o = |x: &[f64]| equations(name, x).unwrap().outputs(&q, &v, &u);
                let d = central(&p, k, h, &o);
                let col: Vec<f64> = jo.iter().map(|row| row[k]).collect();
                let what = format!("{name} d(outputs)/d{} at xi2 = {travel}", param.key);
                check_column(&what, &col, &d, 2e-6);
            }
        }
    }
}

#[test]
fn output_jacobians_match_differences_of_the_outputs() {
    let case = Case::reference();
    for name in models()
        .iter()
        .copied()
        .chain(["complete_free_4", "complete_6"])
    {
        let eq = equations(name, &parameters(name, &case)).unwrap();
        let (q, v, _, u) = state(eq.as_ref(), 4.0);
        let jo = eq.output_jacobian(&q, &v, &u);
        let n = q.len();
        for j in 0..n {
            let h = 1e-6 * q[j].abs().max(1.0);
            let d = central(&q, j, h, &|x| eq.outputs(x, &v, &u));
            let col: Vec<f64> = jo.iter().map(|row| row[j]).collect();
            check_column(&format!("{name} do/dq{j}"), &col, &d, 1e-6);
            // Quadratic in the rates: any step is exact but for rounding.
            let h = 1e-3 * v[j].abs().max(1.0);
            let d = central(&v, j, h, &|x| eq.outputs(&q, x, &u));
            let col: Vec<f64> = jo.iter().map(|row| row[n + j]).collect();
            check_column(&format!("{name} do/ddq{j}"), &col, &d, 1e-6);
        }
    }
}

#[test]
fn observed_jacobians_and_rates_match_differences_of_the_loads() {
    // Dashpots on, so that the loads read the rates.
    let mut case = Case::reference();
    for (key, value) in [("ground_damping", 3.0e5), ("girder_damping", 2.0e5)] {
        case = case.with(key, value).unwrap();
    }
    for name in models() {
        let p = parameters(name, &case);
        let eq = equations(name, &p).unwrap();
        let info = eq.info();
        if info.observed.is_empty() {
            // The rigid one-degree model has no supports or ramp to load.
            assert_eq!(name, "one_dof");
            continue;
        }
        let (q, v, a, u) = state(eq.as_ref(), 4.0);
        let jo = eq.observed_jacobian(&q, &v, &u);
        let n = q.len();
        for j in 0..n {
            let h = 1e-6 * q[j].abs().max(1.0);
            let d = central(&q, j, h, &|x| eq.observed(x, &v, &u));
            let col: Vec<f64> = jo.iter().map(|row| row[j]).collect();
            check_column(&format!("{name} d(observed)/dq{j}"), &col, &d, 1e-6);
            let h = 1e-3 * v[j].abs().max(1.0);
            let d = central(&v, j, h, &|x| eq.observed(&q, x, &u));
            let col: Vec<f64> = jo.iter().map(|row| row[n + j]).collect();
            check_column(&format!("{name} d(observed)/ddq{j}"), &col, &d, 1e-6);
        }
        // The rate along the motion: d/dt o(q + t q̇, q̇ + t q̈) at t = 0.
        let rates = eq.observed_rates(&q, &v, &u, &a);
        let h = 1e-6;
        let along = |t: f64| {
            let qt: Vec<f64> = q.iter().zip(&v).map(|(x, d)| x + t * d).collect();
            let vt: Vec<f64> = v.iter().zip(&a).map(|(x, d)| x + t * d).collect();
            eq.observed(&qt, &vt, &u)
        };
        let (up, down) = (along(h), along(-h));
        let d = Difference {
            value: up
                .iter()
                .zip(&down)
                .map(|(x, y)| (x - y) / (2.0 * h))
                .collect(),
            noise: up
                .iter()
                .zip(&down)
                .map(|(x, y)| 1e-14 * x.abs().max(y.abs()) / h)
                .collect(),
        };
        check_column(&format!("{name} d(observed)/dt"), &rates, &d, 1e-6);
        if let Some(jp) = eq.observed_parameter_jacobian(&q, &v, &u) {
            for (k, param) in info.parameters.iter().enumerate() {
                let h = 1e-6 * p[k].abs().max(1e-3);
                let o = |x: &[f64]| equations(name, x).unwrap().observed(&q, &v, &u);
                let d = central(&p, k, h, &o);
                let col: Vec<f64> = jp.iter().map(|row| row[k]).collect();
                check_column(
                    &format!("{name} d(observed)/d{}", param.key),
                    &col,
                    &d,
                    2e-6,
                );
            }
        }
    }
}

/// Frequencies from an eigenproblem built without the derived K: differences of the
/// generated f about the static state, the travel held.
fn frequencies_by_differences(name: &str, case: &Case, at: f64) -> Vec<f64> {
    let eq = equations(name, &parameters(name, case)).unwrap();
    let info = eq.info();
    let lin = linearise(case, registry::info(name).unwrap(), Some(at)).unwrap();
    let q: Vec<f64> = lin.modes.static_state.iter().map(|s| s.1).collect();
    let travel = info.coordinate("xi2");
    let keep: Vec<usize> = (0..q.len()).filter(|&i| Some(i) != travel).collect();
    let mut u = rest_inputs(info).to_vec();
    u.truncate(info.inputs.len());
    let v = vec![0.0; q.len()];
    let (m, f) = eq.dynamics(&q, &v, &u);
    // The static state is one: the free rows of f vanish there.
    let weight = m[0][0] * 9.81;
    for &i in &keep {
        assert!(
            f[i].abs() < 1e-9 * weight,
            "{name}: f[{i}] = {:e} at rest",
            f[i]
        );
    }
    let n = keep.len();
    let mut k = DMatrix::zeros(n, n);
    for (c, &j) in keep.iter().enumerate() {
        let d = central(&q, j, 1e-7, &|x| eq.dynamics(x, &v, &u).1);
        for (r, &i) in keep.iter().enumerate() {
            k[(r, c)] = -d.value[i];
        }
    }
    let k = (&k + k.transpose()) * 0.5;
    let mm = DMatrix::from_fn(n, n, |r, c| m[keep[r]][keep[c]]);
    let l_inv = mm.cholesky().unwrap().l().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let mut w: Vec<f64> = ((&a + a.transpose()) * 0.5)
        .symmetric_eigenvalues()
        .iter()
        .map(|x| x.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

#[test]
fn natural_frequencies_match_an_independent_linearisation() {
    let case = Case::reference();
    for name in ["paper", "complete", "complete_4"] {
        for at in [0.0, 3.0, 6.3] {
            let lin = linearise(&case, registry::info(name).unwrap(), Some(at)).unwrap();
            let by_differences = frequencies_by_differences(name, &case, at);
            for (f, g) in lin.modes.frequencies_hz.iter().zip(&by_differences) {
                assert!(
                    (f - g).abs() < 1e-6 * g,
                    "{name} at xi2 = {at}: {f} Hz derived, {g} Hz by differences"
                );
            }
            // Mass-normalised: φᵀ M φ = 1 and φᵢᵀ M φⱼ = 0, on the linear system's coordinates.
            let eq = equations(name, &parameters(name, &case)).unwrap();
            let q: Vec<f64> = lin.modes.static_state.iter().map(|s| s.1).collect();
            let mut u = rest_inputs(eq.info()).to_vec();
            u.truncate(eq.info().inputs.len());
            let (m, _) = eq.dynamics(&q, &vec![0.0; q.len()], &u);
            let keep: Vec<usize> = lin
                .modes
                .coordinates
                .iter()
                .map(|k| eq.info().coordinate(k).unwrap())
                .collect();
            for (a, pa) in lin.modes.modes.iter().enumerate() {
                for (b, pb) in lin.modes.modes.iter().enumerate() {
                    let g: f64 = (0..keep.len())
                        .flat_map(|i| (0..keep.len()).map(move |j| (i, j)))
                        .map(|(i, j)| pa[i] * m[keep[i]][keep[j]] * pb[j])
                        .sum();
                    let want = if a == b { 1.0 } else { 0.0 };
                    assert!((g - want).abs() < 1e-9, "{name}: φ{a}ᵀMφ{b} = {g}");
                }
            }
        }
    }
}

#[test]
fn the_reference_launchers_frequencies_at_rest() {
    // Pinned against the independent linearisation above; the values docs/results.md quotes.
    let case = Case::reference();
    let f = |name| linearise(&case, registry::info(name).unwrap(), None).unwrap();
    let paper = f("paper").modes.frequencies_hz;
    let want = [6.8115, 12.2449, 18.0542];
    for (got, want) in paper.iter().zip(want) {
        assert!(
            (got - want).abs() < 1e-4,
            "paper: {got} Hz, docs/results.md says {want}"
        );
    }
    let complete_4 = f("complete_4").modes;
    assert_eq!(complete_4.dominant[0], "xi0");
    assert!((complete_4.frequencies_hz[1] - 8.6726).abs() < 1e-4);
}

#[test]
fn damping_ratios_of_a_single_mode_match_the_oscillator() {
    // With damping, each ratio from the first-order system against c/(2 m ω) of the mode:
    // for light damping ζ = φᵀCφ / (2ω) (mass-normalised φ) to first order in ζ.
    let case = Case::reference()
        .with("ground_damping", 300.0)
        .unwrap()
        .with("girder_damping", 100.0)
        .unwrap();
    let lin = linearise(&case, registry::info("complete").unwrap(), None).unwrap();
    let eq = equations("complete", &parameters("complete", &case)).unwrap();
    let q: Vec<f64> = lin.modes.static_state.iter().map(|s| s.1).collect();
    let mut u = rest_inputs(eq.info()).to_vec();
    u.truncate(eq.info().inputs.len());
    let c = eq.damping(&q, &u);
    let keep: Vec<usize> = lin
        .modes
        .coordinates
        .iter()
        .map(|k| eq.info().coordinate(k).unwrap())
        .collect();
    for (i, phi) in lin.modes.modes.iter().enumerate() {
        let modal: f64 = (0..keep.len())
            .flat_map(|a| (0..keep.len()).map(move |b| (a, b)))
            .map(|(a, b)| phi[a] * c[keep[a]][keep[b]] * phi[b])
            .sum();
        let omega = 2.0 * std::f64::consts::PI * lin.modes.frequencies_hz[i];
        let first_order = modal / (2.0 * omega);
        // Light damping: the damped modes, by frequency, are the undamped ones in order.
        let d = &lin.modes.damped_modes[i];
        assert_eq!(
            (d.kind, &d.dominant),
            ("oscillating", &lin.modes.dominant[i])
        );
        let zeta = d.damping_ratio.expect("a complex pair");
        assert!(zeta > 0.0 && zeta < 0.05, "mode {i}: ζ = {zeta}");
        assert!(
            (zeta - first_order).abs() < 0.05 * first_order,
            "mode {i}: ζ = {zeta}, modal estimate {first_order}"
        );
    }
}

#[test]
fn the_state_space_form_matches_differences_of_the_motion() {
    let case = Case::reference();
    let name = "complete";
    let lin = linearise(&case, registry::info(name).unwrap(), Some(2.0)).unwrap();
    let eq = equations(name, &parameters(name, &case)).unwrap();
    let info = eq.info();
    let q0: Vec<f64> = lin.modes.static_state.iter().map(|s| s.1).collect();
    let keep: Vec<usize> = lin
        .modes
        .coordinates
        .iter()
        .map(|k| info.coordinate(k).unwrap())
        .collect();
    let n = keep.len();
    let mut u0 = rest_inputs(info).to_vec();
    u0.truncate(info.inputs.len());
    let thrust = info.input("thrust").unwrap();
    // The motion with the travel held: ẋ = (q̇, M⁻¹ f) on the kept coordinates.
    let rate = |x: &[f64], u: &[f64]| -> Vec<f64> {
        let mut q = q0.clone();
        let mut v = vec![0.0; q0.len()];
        for (r, &i) in keep.iter().enumerate() {
            q[i] += x[r];
            v[i] = x[n + r];
        }
        let (m, f) = eq.dynamics(&q, &v, u);
        let mm = DMatrix::from_fn(n, n, |r, c| m[keep[r]][keep[c]]);
        let ff = nalgebra::DVector::from_fn(n, |r, _| f[keep[r]]);
        let acc = mm.cholesky().unwrap().solve(&ff);
        x[n..].iter().copied().chain(acc.iter().copied()).collect()
    };
    let x0 = vec![0.0; 2 * n];
    for j in 0..2 * n {
        let d = central(&x0, j, 1e-7, &|x| rate(x, &u0));
        let col: Vec<f64> = lin.state_space.a.iter().map(|row| row[j]).collect();
        check_column(&format!("A column {j}"), &col, &d, 1e-6);
    }
    let d = central(&u0, thrust, 1.0, &|u| rate(&x0, u));
    let col: Vec<f64> = lin.state_space.b.iter().map(|row| row[0]).collect();
    check_column("B", &col, &d, 1e-8);
    assert!(
        col.iter().any(|b| b.abs() > 1e-6),
        "the thrust moves the launcher"
    );
    assert_eq!(
        lin.state_space.outputs,
        [
            "ground_compression_a",
            "ground_compression_d",
            "tip_deflection"
        ]
    );
}

/// Central differences of a whole launch's outcomes about a key's value (not zero).
fn launch_difference(
    case: &Case,
    model: &'static launcher::model::ModelInfo,
    settings: &Settings,
    key: &str,
    value: f64,
    outcomes: &[String],
) -> Option<Vec<f64>> {
    assert!(
        value != 0.0,
        "{key} = 0: difference about a case where it is not"
    );
    let read = |v: f64| -> Option<Vec<Option<f64>>> {
        let s = simulate(&case.with(key, v).ok()?, model, settings)
            .ok()?
            .summary;
        let json = serde_json::to_value(&s).unwrap();
        Some(
            outcomes
                .iter()
                .map(|o| {
                    json.get(o)
                        .or_else(|| json["extremes"].get(o))
                        .and_then(|x| x.as_f64())
                })
                .collect(),
        )
    };
    // 1e-4 of the value: small enough that the truncation error stays near 1e-8, large
    // enough that a step the integrator takes differently (about 1e-11 of an outcome at
    // rtol 1e-12) does not swamp the difference.
    let h = 1e-4 * value.abs();
    let (up, down) = (read(value + h)?, read(value - h)?);
    up.iter()
        .zip(&down)
        .map(|(a, b)| Some((a.as_ref()? - b.as_ref()?) / (2.0 * h)))
        .collect()
}

/// The sensitivities of a launch against central differences of whole launches at tight
/// tolerances: every outcome and key where the outcome moves (elasticity above 1e-3) within
/// 1e-3, and the worst relative disagreement over the keys not at zero (central differences).
fn worst_disagreement(name: &str, case: &Case) -> f64 {
    let model = registry::info(name).unwrap();
    let settings = Settings {
        rtol: 1e-12,
        atol: 1e-14,
        ..Settings::default()
    };
    let s = sensitivities(case, model, &settings).unwrap();
    let keys: Vec<String> = s.outcomes.iter().map(|o| o.key.clone()).collect();
    let mut worst = 0.0f64;
    let mut worst_at = String::new();
    for (k, key) in s.parameters.iter().enumerate() {
        let d = launch_difference(case, model, &settings, key, s.values[k], &keys)
            .unwrap_or_else(|| panic!("{name}: launches about {key}"));
        for (o, fd) in s.outcomes.iter().zip(&d) {
            let exact = o.derivatives[k];
            // Judged on the larger of the two, so that a derivative missed (zero) is caught.
            let size = exact.abs().max(fd.abs());
            // Where the outcome moves, and the difference resolves it: a launch at rtol 1e-12
            // repeats an outcome to about 1e-10 of itself, which the step h = 1e-4 |p| turns
            // into a noise of 1e-10 |y| / h in the difference.
            let noise = 1e-10 * o.value.abs() / (1e-4 * s.values[k].abs());
            let relevant = size * s.values[k].abs() > 1e-3 * o.value.abs() && noise < 1e-5 * size;
            if relevant {
                let rel = (exact - fd).abs() / exact.abs().max(fd.abs());
                assert!(
                    rel < 1e-3,
                    "{name}: d{}/d{key} = {exact:e} exact, {fd:e} by differences ({})",
                    o.key,
                    o.at
                );
                if rel > worst {
                    worst = rel;
                    worst_at = format!("d{}/d{key}: {exact:e} exact, {fd:e} differences", o.key);
                }
            }
        }
    }
    eprintln!("{name}: worst relative disagreement {worst:.2e}, {worst_at}");
    worst
}

#[test]
fn sensitivities_match_central_differences_of_launches() {
    // The complete models with every key off zero (dashpots, a riding rocket), so that
    // central differences reach each of them.
    let mut damped = Case::reference();
    for (key, value) in [
        ("ground_damping", 3000.0),
        ("girder_damping", 1000.0),
        ("ramp_damping", 2e-5),
        ("riding_mass", 150.0),
    ] {
        damped = damped.with(key, value).unwrap();
    }
    // With more ramp functions the worst case is the time of an extreme (a flat minimum),
    // whose differences are the least accurate: 5e-5 there, 1e-5 for one ramp function.
    let mut cases = vec![("paper".to_string(), Case::reference(), 1e-5)];
    for n in 1..=6 {
        let name = registry::resolve("complete", Some(n)).unwrap().name;
        let tol = if n == 1 { 1e-5 } else { 5e-5 };
        cases.push((name.to_string(), damped.clone(), tol));
    }
    for (name, case, tol) in &cases {
        let worst = worst_disagreement(name, case);
        assert!(worst < *tol, "{name}: worst {worst:e}");
    }
}

#[test]
fn one_dof_sensitivities_match_the_closed_form_under_constant_thrust() {
    // m ξ̈ = F − m g (sin α + μ cos α) = m a: exit at t = √(2L/a) with speed √(2La).
    let force = 30_000.0;
    let table = format!("0,{force}\n10,{force}\n");
    let case = Case::from_texts(None, &[], Some(&table)).unwrap();
    let model = registry::info("one_dof").unwrap();
    let r = case.for_model(model).unwrap().resolved;
    let (m, g, mu, deg, l) = (
        r.get("rocket_mass").unwrap(),
        r.get("gravity").unwrap(),
        r.get("friction").unwrap(),
        r.get("elevation_deg").unwrap(),
        r.get("ramp_length").unwrap(),
    );
    let alpha = deg.to_radians();
    let a = force / m - g * (alpha.sin() + mu * alpha.cos());
    let t = (2.0 * l / a).sqrt();
    // d/dp of t = √(2L/a) and w = √(2La) through a and L.
    let da = [
        ("rocket_mass", -force / (m * m)),
        ("gravity", -(alpha.sin() + mu * alpha.cos())),
        ("friction", -g * alpha.cos()),
        (
            "elevation_deg",
            -g * (alpha.cos() - mu * alpha.sin()) * std::f64::consts::PI / 180.0,
        ),
        ("thrust_scale", force / m),
        ("ramp_length", 0.0),
    ];
    let settings = Settings {
        rtol: 1e-12,
        atol: 1e-14,
        ..Settings::default()
    };
    let s = sensitivities(&case, model, &settings).unwrap();
    assert!((s.outcome("exit_time_s").unwrap().value - t).abs() < 1e-10 * t);
    for (key, da) in da {
        let dl = if key == "ramp_length" { 1.0 } else { 0.0 };
        let dt = t * (dl / (2.0 * l) - da / (2.0 * a));
        let dw = (2.0 * l * a).sqrt() * (dl / (2.0 * l) + da / (2.0 * a));
        for (outcome, want) in [("exit_time_s", dt), ("exit_speed_m_s", dw)] {
            let got = s.derivative(outcome, key).unwrap();
            assert!(
                (got - want).abs() < 1e-8 * want.abs().max(1e-12),
                "d{outcome}/d{key}: {got:e}, closed form {want:e}"
            );
        }
    }
    // Released at ignition: the release time does not move.
    assert_eq!(s.derivative("release_time_s", "rocket_mass"), Some(0.0));
}

/// A thrust that overcomes the rocket at ignition releases it at once, and where the
/// launcher's reaction makes it slide back at once too, that event sits at t = 0: it does not
/// move with the keys, and the derivatives stay finite and agree with differences.
#[test]
fn a_rocket_released_and_held_at_ignition_has_finite_sensitivities() {
    let case = Case::reference()
        .with("rocket_mass", 5000.0)
        .unwrap()
        .with("thrust_scale", 60.0)
        .unwrap()
        .with("elevation_deg", 30.0)
        .unwrap();
    let model = registry::info("paper").unwrap();
    let settings = Settings {
        rtol: 1e-12,
        atol: 1e-14,
        ..Settings::default()
    };
    let s = sensitivities(&case, model, &settings).unwrap();
    assert_eq!(s.outcome("release_time_s").unwrap().value, 0.0);
    let keys = vec!["exit_time_s".to_string(), "exit_speed_m_s".to_string()];
    for key in ["thrust_scale", "rocket_mass"] {
        let k = s.parameters.iter().position(|p| p == key).unwrap();
        let d = launch_difference(&case, model, &settings, key, s.values[k], &keys).unwrap();
        for (o, fd) in keys.iter().zip(&d) {
            let exact = s.derivative(o, key).unwrap();
            assert!(
                (exact - fd).abs() < 1e-5 * fd.abs(),
                "d{o}/d{key}: {exact:e} exact, {fd:e} differences"
            );
        }
    }
}

/// Heavy ground damping: the damped system's modes as they are. The heave mode's ratio grows
/// with the dashpots until it is an overdamped pair (ζ > 1); every root reported is an
/// eigenvalue of the first-order system (the smallest singular value of A − λ I vanishes), and
/// the roots number 2n.
#[test]
fn damped_modes_follow_the_damping_into_overdamping() {
    use nalgebra::Complex;
    let heave = |ground_damping: f64| {
        let case = Case::reference()
            .with("ground_damping", ground_damping)
            .unwrap();
        let lin = linearise(&case, registry::info("complete").unwrap(), None).unwrap();
        let a = &lin.state_space.a;
        let n2 = a.len();
        let a = DMatrix::from_fn(n2, n2, |i, j| Complex::new(a[i][j], 0.0));
        let mut roots = 0;
        for d in &lin.modes.damped_modes {
            let two_pi = 2.0 * std::f64::consts::PI;
            let lambdas: Vec<Complex<f64>> = match d.kind {
                "oscillating" => {
                    let re = -d.damping_ratio.unwrap() * d.natural_frequency_hz.unwrap() * two_pi;
                    vec![Complex::new(re, d.damped_frequency_hz * two_pi)]
                }
                _ => d
                    .decay_rates_per_s
                    .iter()
                    .map(|r| Complex::new(-r, 0.0))
                    .collect(),
            };
            roots += if d.kind == "oscillating" {
                2
            } else {
                lambdas.len()
            };
            for l in lambdas {
                let shifted = &a - DMatrix::identity(n2, n2) * l;
                let s = shifted.singular_values();
                let smallest = s.iter().copied().fold(f64::INFINITY, f64::min);
                assert!(
                    smallest < 1e-8 * s.max(),
                    "{ground_damping}: {d:?} is no eigenvalue ({smallest:e})"
                );
            }
        }
        assert_eq!(roots, n2, "{ground_damping}: every root once");
        let d = lin
            .modes
            .damped_modes
            .iter()
            .find(|d| d.dominant == "xi0" && d.kind != "decaying")
            .cloned()
            .unwrap();
        println!(
            "ground_damping {ground_damping:e}: heave {} ζ = {:?}",
            d.kind, d.damping_ratio
        );
        d
    };
    let light = heave(5e5);
    let heavy = heave(1e7);
    assert_eq!(light.kind, "oscillating");
    assert_eq!(heavy.kind, "overdamped");
    let (z_light, z_heavy) = (light.damping_ratio.unwrap(), heavy.damping_ratio.unwrap());
    assert!(
        0.3 < z_light && z_light < 1.0 && z_heavy > 1.0,
        "{z_light} then {z_heavy}"
    );
}
