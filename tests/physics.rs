//! Physics checks of the generated equations and the integrator, each against something that
//! does not share their derivation: conservation laws, closed forms, convergence orders.
#![allow(clippy::needless_range_loop)]

use launcher::launch::rest::rest_inputs;
use launcher::model::dynamic::{equations, Equations};
use launcher::model::registry;
use launcher::numerics::dopri5::Dopri5;
use launcher::numerics::integrator::Options;
use launcher::numerics::linalg::solve_spd;
use launcher::{simulate, Case, Settings, Thrust};
use nalgebra::SVector;
use proptest::prelude::*;

fn model_equations(name: &str, case: &Case) -> (Box<dyn Equations>, Vec<f64>) {
    let model = registry::info(name).unwrap();
    let r = case.for_model(model).unwrap().resolved;
    (equations(name, &r.parameters).unwrap(), r.parameters)
}

fn solve(m: &[Vec<f64>], f: &[f64]) -> Vec<f64> {
    let n = f.len();
    let mm = nalgebra::DMatrix::from_fn(n, n, |i, j| m[i][j]);
    let ff = nalgebra::DVector::from_column_slice(f);
    mm.cholesky()
        .expect("M is positive definite")
        .solve(&ff)
        .as_slice()
        .to_vec()
}

/// T + V over `span` seconds of free vibration with the rocket held part-way up (thrust,
/// friction and damping off): it must not drift.
fn energy_is_conserved<const D: usize>(name: &str, span: f64) -> f64 {
    let n = D / 2;
    let case = Case::reference();
    let (eq, _) = model_equations(name, &case);
    let info = eq.info();
    let travel = info.coordinate("xi2");
    let u = rest_inputs(info);
    let held = move |y: &SVector<f64, D>| -> SVector<f64, D> {
        let q = &y.as_slice()[..n];
        let mut v = y.as_slice()[n..].to_vec();
        if let Some(t) = travel {
            v[t] = 0.0;
        }
        let (mut m, mut f) = eq.dynamics(q, &v, &u);
        if let Some(t) = travel {
            for j in 0..n {
                m[t][j] = 0.0;
                m[j][t] = 0.0;
            }
            m[t][t] = 1.0;
            f[t] = 0.0;
        }
        let a = solve(&m, &f);
        SVector::from_fn(|i, _| if i < n { v[i] } else { a[i - n] })
    };
    let (eq2, _) = model_equations(name, &case);
    let energy = |y: &SVector<f64, D>| {
        let [t, v, _] = eq2.energies(&y.as_slice()[..n], &y.as_slice()[n..], &u);
        t + v
    };
    // Off equilibrium: pushed down, pitched, the ramp bent, the rocket held part-way up.
    let mut y0 = SVector::<f64, D>::zeros();
    y0[0] = -0.008;
    y0[1] = 0.001;
    for i in 0..n {
        if Some(i) == travel {
            y0[i] = 3.7;
        } else if i >= 2 {
            y0[i] = 0.004 / (i as f64 - 1.0);
            y0[n + i] = 0.3 / (i as f64 - 1.0);
        }
    }
    y0[n] = 0.05;
    y0[n + 1] = -0.02;
    let e0 = energy(&y0);
    let opts = Options {
        rtol: 1e-12,
        atol: 1e-14,
        max_steps: 2_000_000,
        ..Options::default()
    };
    let mut ode = Dopri5::new(|_, y: &SVector<f64, D>| held(y), 0.0, y0, span, opts).unwrap();
    let mut worst = 0.0f64;
    let mut x = 0.0;
    while x < span {
        let step = ode.step(span).unwrap();
        x = step.x1;
        worst = worst.max(((energy(&step.y1) - e0) / e0).abs());
    }
    println!("{name}: T + V over {span} s, worst relative drift {worst:.2e}");
    worst
}

#[test]
fn energy_is_conserved_with_thrust_friction_and_damping_off() {
    assert!(energy_is_conserved::<8>("paper", 2.0) < 1e-9);
    assert!(energy_is_conserved::<8>("complete", 2.0) < 1e-9);
    // Four shape functions reach 450 Hz: a shorter span at the same tolerance.
    assert!(energy_is_conserved::<14>("complete_4", 0.2) < 1e-9);
    assert!(energy_is_conserved::<12>("complete_free_4", 0.2) < 1e-9);
    // In space: rolled, yawed and bent laterally from the start.
    assert!(energy_is_conserved::<14>("spatial", 0.5) < 1e-9);
    assert!(energy_is_conserved::<26>("spatial_4", 0.2) < 1e-9);
}

/// ΔE + ∫2D dt − W over 0.15 s of a launch with thrust (the rocket sliding from the start),
/// W = ∫Q·q̇ dt the work of the point forces and 2D the power the dashpots dissipate.
fn energy_balance<const D: usize>(name: &str, case: &Case) -> (f64, f64, f64) {
    let n = (D - 2) / 2;
    let (eq, _) = model_equations(name, case);
    let info = eq.info();
    let thrust = Thrust::paper_fit(3).unwrap();
    let mut u = rest_inputs(info);
    if let Some(k) = info.input("sliding") {
        u[k] = 1.0;
    }
    let thrust_slot = info.input("thrust").unwrap();
    let rate = |t: f64, y: &SVector<f64, D>| {
        let (q, v) = (&y.as_slice()[..n], &y.as_slice()[n..2 * n]);
        let mut u = u;
        u[thrust_slot] = thrust.at(t + 0.01);
        let (m, f) = eq.dynamics(q, v, &u);
        let a = solve(&m, &f);
        let forces = eq.forces(q, v, &u);
        let power: f64 = forces.iter().zip(v).map(|(f, v)| f * v).sum();
        let [_, _, dissipation] = eq.energies(q, v, &u);
        SVector::from_fn(|i, _| match i {
            i if i < n => v[i],
            i if i < 2 * n => a[i - n],
            i if i == 2 * n => power,
            _ => 2.0 * dissipation,
        })
    };
    let mut y0 = SVector::<f64, D>::zeros();
    let travel = info.coordinate("xi2").unwrap();
    y0[0] = -0.0053;
    y0[1] = 0.0002;
    y0[n + travel] = 0.5;
    let energy = |y: &SVector<f64, D>| {
        let [t, v, _] = eq.energies(&y.as_slice()[..n], &y.as_slice()[n..2 * n], &u);
        t + v
    };
    let opts = Options {
        rtol: 1e-11,
        atol: 1e-13,
        max_steps: 2_000_000,
        ..Options::default()
    };
    let mut ode = Dopri5::new(rate, 0.0, y0, 0.15, opts).unwrap();
    let mut step = ode.step(0.15).unwrap();
    while step.x1 < 0.15 {
        step = ode.step(0.15).unwrap();
    }
    let (work, dissipated) = (step.y1[2 * n], step.y1[2 * n + 1]);
    let change = energy(&step.y1) - energy(&y0);
    let gap = (change + dissipated - work).abs() / work.abs();
    println!("{name}: ΔE = {change:.6e} J, dissipated {dissipated:.6e} J, work {work:.6e} J, relative gap {gap:.2e}");
    (gap, work, dissipated)
}

#[test]
fn energy_balance_closes_with_thrust_friction_and_damping() {
    let (gap, work, _) = energy_balance::<10>("paper", &Case::reference());
    assert!(work > 1e5 && gap < 1e-8, "paper: gap {gap:e}");
    // The complete model's axial term depends on whether the rocket slides (friction tension),
    // so its V is conservative only at a fixed sliding state: checked without friction, with
    // every dashpot on.
    let damped = Case::reference()
        .with("friction", 0.0)
        .unwrap()
        .with("ground_damping", 2e5)
        .unwrap()
        .with("girder_damping", 1e5)
        .unwrap()
        .with("ramp_damping", 1e-3)
        .unwrap();
    // In space: over the side at 60°, from an outer tube, so that every lateral term works.
    let spatial = damped
        .clone()
        .with("azimuth_deg", 60.0)
        .unwrap()
        .with("tube_lateral_offset", 0.3)
        .unwrap()
        .with("tube_vertical_offset", 0.1)
        .unwrap();
    for (name, gap, dissipated) in [
        ("complete", energy_balance::<10>("complete", &damped)),
        ("complete_4", energy_balance::<16>("complete_4", &damped)),
        ("spatial", energy_balance::<16>("spatial", &spatial)),
        ("spatial_4", energy_balance::<28>("spatial_4", &spatial)),
    ]
    .map(|(n, (g, _, d))| (n, g, d))
    {
        assert!(
            dissipated > 1.0,
            "{name}: the dashpots dissipate ({dissipated} J)"
        );
        assert!(gap < 1e-8, "{name}: energy balance open by {gap:e}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, .. ProptestConfig::default() })]
    /// M is symmetric positive definite over the operating range, for sane launchers.
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(
        xi0 in -0.05f64..0.05, xi1 in -0.05f64..0.05, frac in 0.0f64..=1.0, amp in -0.05f64..0.05,
        rocket in 50.0f64..2000.0, ramp in 2.0f64..15.0, support in 0.1f64..0.9,
        elevation in 5.0f64..85.0, chassis in 2000.0f64..60000.0, per_length in 20.0f64..1000.0,
    ) {
        let case = Case::reference()
            .with("rocket_mass", rocket).unwrap()
            .with("ramp_length", ramp).unwrap()
            .with("ramp_support", support * ramp).unwrap()
            .with("elevation_deg", elevation).unwrap()
            .with("chassis_mass", chassis).unwrap()
            .with("ramp_mass_per_length", per_length).unwrap();
        for name in ["paper", "complete", "complete_3", "complete_6"] {
            let (eq, _) = model_equations(name, &case);
            let n = eq.info().coordinates.len();
            let q: Vec<f64> = (0..n).map(|i| match i {
                0 => xi0, 1 => xi1, 2 => frac * ramp, _ => amp / (i as f64 - 2.0),
            }).collect();
            let (m, _) = eq.dynamics(&q, &vec![0.0; n], &[0.0; 8]);
            let mm = nalgebra::DMatrix::from_fn(n, n, |i, j| m[i][j]);
            prop_assert!((&mm - mm.transpose()).amax() <= 1e-12 * mm.amax());
            let eigen = mm.symmetric_eigenvalues();
            prop_assert!(eigen.min() > 0.0, "{}: eigenvalues {:?}", name, eigen);
        }
    }
}

/// Global error at x = 2 of y'' = −y with fixed steps h (all accepted: loose tolerances).
fn oscillator_error(h: f64) -> f64 {
    let opts = Options {
        rtol: 1e3,
        atol: 1e3,
        max_step: h,
        max_steps: 1_000_000,
    };
    let f = |_: f64, y: &SVector<f64, 2>| SVector::from([y[1], -y[0]]);
    let mut ode = Dopri5::new(f, 0.0, SVector::from([1.0, 0.0]), 2.0, opts).unwrap();
    let mut step = ode.step(2.0).unwrap();
    while step.x1 < 2.0 {
        step = ode.step(2.0).unwrap();
    }
    (step.y1[0] - 2.0f64.cos())
        .abs()
        .max((step.y1[1] + 2.0f64.sin()).abs())
}

#[test]
fn dormand_prince_converges_with_order_five() {
    let errors: Vec<f64> = [0.2, 0.1, 0.05, 0.025]
        .iter()
        .map(|&h| oscillator_error(h))
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("errors {errors:?}, observed orders {orders:.3?}");
    for p in &orders {
        assert!((4.7..5.6).contains(p), "observed order {p}");
    }
}

#[test]
fn dense_output_is_fourth_order_accurate_between_steps() {
    let opts = Options {
        rtol: 1e3,
        atol: 1e3,
        max_step: 0.1,
        max_steps: 1000,
    };
    let f = |_: f64, y: &SVector<f64, 2>| SVector::from([y[1], -y[0]]);
    let mut ode = Dopri5::new(f, 0.0, SVector::from([1.0, 0.0]), 1.0, opts).unwrap();
    let step = ode.step(1.0).unwrap();
    let mid = step.at(0.05);
    assert!(
        (mid[0] - 0.05f64.cos()).abs() < 1e-8,
        "{}",
        mid[0] - 0.05f64.cos()
    );
}

/// Constant thrust on the rigid model: ξ2 = a t²/2, a = F/m5 − g(sin α + μ cos α).
#[test]
fn one_dof_exit_time_matches_the_closed_form() {
    let force = 60_000.0;
    let table = "0,60000\n10,60000\n";
    let case = Case::from_texts(None, &[], Some(table)).unwrap();
    let model = registry::info("one_dof").unwrap();
    let r = simulate(&case, model, &Settings::default()).unwrap();
    let (m5, g, mu, alpha, l10) = (274.0, 9.81, 0.05, 45f64.to_radians(), 6.3);
    let a = force / m5 - g * (alpha.sin() + mu * alpha.cos());
    let t_exit = (2.0 * l10 / a).sqrt();
    let got = r.summary.exit_time_s.unwrap();
    println!("exit {got:.15} s, closed form {t_exit:.15} s");
    assert!(
        (got - t_exit).abs() < 1e-12,
        "exit time off by {:e} s",
        got - t_exit
    );
    assert!((r.summary.exit_speed_m_s.unwrap() - a * t_exit).abs() < 1e-9);
    assert_eq!(r.summary.release_time_s, Some(0.0));
}

/// The release under the paper's fit, where F_p(t) = G5(sin α + μ cos α) on the rigid ramp,
/// against a bisection on the thrust alone.
#[test]
fn one_dof_release_time_matches_the_thrust_balance() {
    let model = registry::info("one_dof").unwrap();
    let r = simulate(&Case::reference(), model, &Settings::default()).unwrap();
    let thrust = Thrust::paper_fit(3).unwrap();
    let alpha = 45f64.to_radians();
    let need = 274.0 * 9.81 * (alpha.sin() + 0.05 * alpha.cos());
    let (mut a, mut b) = (0.0, 1e-3);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if thrust.at(m) < need {
            a = m
        } else {
            b = m
        }
    }
    let got = r.summary.release_time_s.unwrap();
    assert!((got - b).abs() < 1e-12, "release {got:e} vs {b:e}");
}

#[test]
fn static_state_is_an_equilibrium_to_machine_precision() {
    let case = Case::reference();
    for name in ["paper", "complete", "complete_4"] {
        let (eq, params) = model_equations(name, &case);
        let info = eq.info();
        let pre_q = launcher::launch::rest::resting_state(name, &params).unwrap();
        let n = pre_q.len();
        let (_, f) = eq.dynamics(&pre_q, &vec![0.0; n], &rest_inputs(info));
        // Residual forces against the weights they balance (~2e5 N).
        for (i, fi) in f.iter().enumerate() {
            if Some(i) != info.coordinate("xi2") {
                assert!(fi.abs() < 1e-9 * 2.1e5, "{name}: residual f[{i}] = {fi:e}");
            }
        }
        // Compressed ground: the weight over 2c to leading order.
        assert!(
            pre_q[0] < 0.0 && (-pre_q[0] - 2.1e5 / 4e7).abs() < 1.0e-3,
            "{name}: {}",
            pre_q[0]
        );
    }
}

#[test]
fn held_rocket_solve_matches_a_reduced_system() {
    // The launch holds the rocket by replacing the travel's row and column with the identity;
    // that is the 3×3 system of the other coordinates.
    let (eq, _) = model_equations("paper", &Case::reference());
    let q = [-0.005, 0.0002, 1.3, -0.0004];
    let v = [0.01, -0.002, 0.0, 0.05];
    let (m, f) = eq.dynamics(&q, &v, &[5e4, 0.0, 1.0, 1.0]);
    let mut mm = [[0.0; 4]; 4];
    let mut ff = [0.0; 4];
    for i in 0..4 {
        for j in 0..4 {
            mm[i][j] = if i == 2 || j == 2 {
                f64::from(u8::from(i == j))
            } else {
                m[i][j]
            };
        }
        ff[i] = if i == 2 { 0.0 } else { f[i] };
    }
    let a = solve_spd(&mm, &ff).unwrap();
    let keep = [0, 1, 3];
    let reduced = nalgebra::Matrix3::from_fn(|i, j| m[keep[i]][keep[j]]);
    let b = reduced
        .cholesky()
        .unwrap()
        .solve(&nalgebra::Vector3::from_fn(|i, _| f[keep[i]]));
    assert_eq!(a[2], 0.0);
    for (k, &i) in keep.iter().enumerate() {
        assert!((a[i] - b[k]).abs() < 1e-12 * b[k].abs().max(1.0));
    }
}

/// The largest |tip deflection| of a launch is at least the tip's at exit, and it is never
/// timed after the exit (the scan reads the last step's end, the exit the landed state).
#[test]
fn the_largest_tip_deflection_bounds_the_tip_at_exit() {
    for name in ["paper", "complete", "complete_4"] {
        let model = registry::info(name).unwrap();
        let s = simulate(&Case::reference(), model, &Settings::default())
            .unwrap()
            .summary;
        let max = s.extremes.max_abs_tip_deflection_m.unwrap();
        let at = s.extremes.max_abs_tip_deflection_time_s.unwrap();
        let exit = s.tip_deflection_at_exit_m.unwrap().abs();
        assert!(
            max >= exit,
            "{name}: largest |tip| {max:e} below the tip at exit {exit:e}"
        );
        assert!(
            at <= s.exit_time_s.unwrap(),
            "{name}: largest |tip| at {at} after the exit"
        );
    }
}

/// Each output's acceleration column is the time derivative of its rate column: central
/// differences over the series (uniform rows, after the thrust's first corners), for the paper
/// model and for complete_4, whose ramp modes need a finer series.
#[test]
fn output_accelerations_are_the_rates_time_derivatives() {
    for (name, modes, step) in [("paper", None, 1e-4), ("complete", Some(4), 1e-5)] {
        let info = registry::resolve(name, modes).unwrap();
        let settings = Settings {
            output_step: Some(step),
            ..Settings::default()
        };
        let launch = simulate(&Case::reference(), info, &settings).unwrap();
        let series = &launch.series;
        let t: Vec<f64> = series.rows.iter().map(|r| r[0]).collect();
        let mut checked = 0;
        for o in info.outputs {
            let named = |what: &str| {
                let prefix = format!("{}_{what}_", o.key);
                series
                    .columns
                    .iter()
                    .position(|c| c.key.starts_with(&prefix))
                    .unwrap_or_else(|| panic!("{name}: no {what} column for {}", o.key))
            };
            let (rate, acceleration) = (named("rate"), named("acceleration"));
            let a: Vec<f64> = series.rows.iter().map(|r| r[acceleration]).collect();
            let largest = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(
                largest > 0.0,
                "{name} {}: the acceleration is all zero",
                o.key
            );
            let mut worst: f64 = 0.0;
            for i in 1..t.len() - 1 {
                let uniform = ((t[i + 1] - t[i]) - (t[i] - t[i - 1])).abs() < 1e-3 * step;
                if t[i] < 3e-3 || !uniform {
                    continue;
                }
                let difference =
                    (series.rows[i + 1][rate] - series.rows[i - 1][rate]) / (t[i + 1] - t[i - 1]);
                worst = worst.max((difference - a[i]).abs() / largest);
                checked += 1;
            }
            assert!(
                worst < 2e-4,
                "{name} {}: the acceleration differs from the rate's differences by {worst:.2e} of its largest value",
                o.key
            );
        }
        assert!(checked > 1000, "{name}: only {checked} rows checked");
    }
}
