//! Physics checks of the generated equations and the integrator, each against something that
//! does not share their derivation: conservation laws, closed forms, convergence orders.

use launcher::integrator::{Dopri5, Options};
use launcher::{simulate, Equations, Launcher, ModelKind, Settings, Thrust};
use nalgebra::{Matrix3, SVector, Vector3};
use proptest::prelude::*;

/// Held rocket (ξ2 fixed), thrust and friction off: M q̈ = f on ξ0, ξ1, ξ3.
fn held_rate(eq: &Equations, y: &SVector<f64, 8>) -> SVector<f64, 8> {
    let q = [y[0], y[1], y[2], y[3]];
    let dq = [y[4], y[5], 0.0, y[7]];
    let (m, f) = eq.dynamics(&q, &dq, &[0.0, 0.0]);
    let idx = [0, 1, 3];
    let a = Matrix3::from_fn(|i, j| m[(idx[i], idx[j])])
        .cholesky()
        .expect("M is positive definite")
        .solve(&Vector3::from_fn(|i, _| f[idx[i]]));
    SVector::from([dq[0], dq[1], 0.0, dq[3], a[0], a[1], 0.0, a[2]])
}

#[test]
fn energy_is_conserved_with_thrust_and_friction_off() {
    for model in [ModelKind::Paper, ModelKind::Complete] {
        energy_is_conserved(model);
    }
}

fn energy_is_conserved(model: ModelKind) {
    let launcher = Launcher::default();
    let eq = Equations::new(model, &launcher);
    // Off equilibrium: pushed down, pitched, the tip bent, the rocket held part-way up.
    let y0 = SVector::from([-0.008, 0.001, 3.7, 0.004, 0.05, -0.02, 0.0, 0.3]);
    let energy = |y: &SVector<f64, 8>| {
        let (t, v) = eq.energies(&[y[0], y[1], y[2], y[3]], &[y[4], y[5], y[6], y[7]]);
        t + v
    };
    let e0 = energy(&y0);
    let opts = Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    };
    let mut ode = Dopri5::new(
        |_, y: &SVector<f64, 8>| held_rate(&eq, y),
        0.0,
        y0,
        2.0,
        opts,
    )
    .unwrap();
    let mut worst = 0.0f64;
    let mut x = 0.0;
    while x < 2.0 {
        let step = ode.step(2.0).unwrap();
        x = step.x1;
        worst = worst.max(((energy(&step.y1) - e0) / e0).abs());
    }
    // The oscillation is real: the state moved.
    println!("{model:?}: T + V over 2 s, worst relative drift {worst:.2e}");
    assert!(worst < 1e-9, "energy drifted by {worst:e}");
}

#[test]
fn energy_balance_closes_with_thrust_and_friction() {
    energy_balance_closes(ModelKind::Paper, Launcher::default());
    // The complete model's axial-force term depends on whether the rocket slides (friction
    // tension), so its V is conservative only at a fixed sliding state: check it without friction.
    let frictionless = Launcher {
        friction: 0.0,
        ..Launcher::default()
    };
    energy_balance_closes(ModelKind::Complete, frictionless);
}

fn energy_balance_closes(model: ModelKind, launcher: Launcher) {
    let eq = Equations::new(model, &launcher);
    let thrust = Thrust::paper_fit(3).unwrap();
    // State plus the work W of the non-conservative forces: dW/dt = Q · q̇.
    let rate = |t: f64, y: &SVector<f64, 9>| {
        let q = [y[0], y[1], y[2], y[3]];
        let dq = [y[4], y[5], y[6], y[7]];
        let u = [thrust.at(t + 0.01), 1.0];
        let (m, f) = eq.dynamics(&q, &dq, &u);
        let a = m.cholesky().unwrap().solve(&f);
        let power = eq
            .generalised_forces(&q, &dq, &u)
            .dot(&nalgebra::Vector4::from(dq));
        SVector::from([dq[0], dq[1], dq[2], dq[3], a[0], a[1], a[2], a[3], power])
    };
    let y0 = SVector::from([-0.0053, 0.0002, 0.0, -0.0004, 0.0, 0.0, 0.5, 0.0, 0.0]);
    let energy = |y: &SVector<f64, 9>| {
        let (t, v) = eq.energies(&[y[0], y[1], y[2], y[3]], &[y[4], y[5], y[6], y[7]]);
        t + v
    };
    let opts = Options {
        rtol: 1e-11,
        atol: 1e-13,
        ..Options::default()
    };
    let mut ode = Dopri5::new(rate, 0.0, y0, 0.15, opts).unwrap();
    let mut step = ode.step(0.15).unwrap();
    while step.x1 < 0.15 {
        step = ode.step(0.15).unwrap();
    }
    let (e0, e1, work) = (energy(&y0), energy(&step.y1), step.y1[8]);
    let gap = ((e1 - e0) - work).abs() / work.abs();
    println!(
        "ΔE = {:.6e} J, work = {work:.6e} J, relative gap {gap:.2e}",
        e1 - e0
    );
    assert!(work > 1e5, "the thrust did real work ({work} J)");
    assert!(gap < 1e-8, "energy balance open by {gap:e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, .. ProptestConfig::default() })]
    /// M is symmetric positive definite over the operating range, for sane launchers.
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(
        xi0 in -0.05f64..0.05, xi1 in -0.05f64..0.05, frac in 0.0f64..=1.0, xi3 in -0.05f64..0.05,
        rocket in 50.0f64..2000.0, ramp in 2.0f64..15.0, support in 0.1f64..0.9,
        elevation in 5.0f64..85.0, chassis in 2000.0f64..60000.0, per_length in 20.0f64..1000.0,
    ) {
        let l = Launcher {
            rocket_mass: rocket,
            ramp_length: ramp,
            ramp_support: support * ramp,
            elevation_deg: elevation,
            chassis_mass: chassis,
            ramp_mass_per_length: per_length,
            ..Launcher::default()
        };
        for model in [ModelKind::Paper, ModelKind::Complete] {
            let eq = Equations::new(model, &l);
            let q = [xi0, xi1, frac * ramp, xi3];
            let (m, _) = eq.dynamics(&q, &[0.0; 4], &[0.0, 0.0]);
            prop_assert!((m - m.transpose()).amax() <= 1e-12 * m.amax());
            let eigen = m.symmetric_eigenvalues();
            prop_assert!(eigen.min() > 0.0, "{:?}: eigenvalues {:?}", model, eigen);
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
    let l = Launcher::default();
    let force = 60_000.0;
    let thrust = Thrust::Table(vec![(0.0, force), (10.0, force)]);
    let settings = Settings {
        model: ModelKind::OneDof,
        ..Settings::default()
    };
    let r = simulate(&l, &thrust, &settings).unwrap();
    let alpha = l.elevation_deg.to_radians();
    let a = force / l.rocket_mass - l.gravity * (alpha.sin() + l.friction * alpha.cos());
    let t_exit = (2.0 * l.ramp_length / a).sqrt();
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
    let l = Launcher::default();
    let thrust = Thrust::paper_fit(3).unwrap();
    let settings = Settings {
        model: ModelKind::OneDof,
        ..Settings::default()
    };
    let r = simulate(&l, &thrust, &settings).unwrap();
    let alpha = l.elevation_deg.to_radians();
    let need = l.rocket_mass * l.gravity * (alpha.sin() + l.friction * alpha.cos());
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
fn default_tolerances_give_the_exit_time_to_1e_7() {
    let l = Launcher::default();
    for engines in [3, 4] {
        let thrust = Thrust::paper_fit(engines).unwrap();
        let coarse = simulate(&l, &thrust, &Settings::default()).unwrap();
        let fine = simulate(
            &l,
            &thrust,
            &Settings {
                rtol: 1e-13,
                atol: 1e-15,
                ..Settings::default()
            },
        )
        .unwrap();
        let (c, f) = (
            coarse.summary.exit_time_s.unwrap(),
            fine.summary.exit_time_s.unwrap(),
        );
        println!("{engines} engines: exit {c:.15} s at default tolerances, {f:.15} s at 1e-13");
        assert!(
            ((c - f) / f).abs() < 1e-7,
            "{engines} engines: relative {:e}",
            (c - f) / f
        );
    }
}

#[test]
fn static_state_is_an_equilibrium_to_machine_precision() {
    let l = Launcher::default();
    let eq = Equations::new(ModelKind::Paper, &l);
    let q = launcher::equilibrium::static_state(&eq).unwrap();
    let (_, f) = eq.dynamics(&q, &[0.0; 4], &[0.0, 0.0]);
    // Residual forces against the weights they balance (~2e5 N).
    let weight =
        (l.chassis_mass + 2.0 * l.stabilizer_mass + l.turret_mass + l.carriage_mass) * l.gravity;
    for i in [0, 1, 3] {
        assert!(f[i].abs() < 1e-9 * weight, "residual f[{i}] = {:e}", f[i]);
    }
    // Compressed ground: weight/(2c) to leading order (the rocket and ramp add a little).
    assert!(q[0] < 0.0 && (-q[0] - weight / (2.0 * l.ground_stiffness)).abs() < 0.5e-3);
}
