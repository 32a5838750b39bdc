//! The generated M, f, T, V and D agree with a numerical Lagrangian that shares nothing with
//! the symbolic derivation (tests/common: positions, shape functions and energies written
//! out again, quadrature for the ramp integrals, dual numbers for every derivative).

mod common;

use common::{energies, mass_and_rhs, Rng, Which, P};
use launcher::model::dynamic::equations;
use launcher::model::registry;
use launcher::Case;

fn relative(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / b.abs().max(scale).max(1e-300)
}

/// Largest relative disagreement of M, f and the energies over `n` random states covering
/// 0 ≤ ξ2 ≤ l10 on both sides of l9, sliding and held, both supports on and off the ground.
fn worst_disagreement(which: Which, case: &Case, n: usize) -> (f64, f64, f64) {
    let model = registry::info(&which.name()).unwrap();
    let resolved = case.for_model(model).unwrap().resolved;
    let p = P::new(&resolved);
    let eq = equations(model.name, &resolved.parameters).unwrap();
    let dim = which.n();
    let travel = model.coordinate("xi2");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut worst_m, mut worst_f, mut worst_e) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..n {
        let mut q: Vec<f64> = (0..dim).map(|_| rng.uniform(-0.01, 0.01)).collect();
        let mut v: Vec<f64> = (0..dim).map(|_| rng.uniform(-0.5, 0.5)).collect();
        let sliding = if k % 2 == 0 { 1.0 } else { 0.0 };
        if let Some(t) = travel {
            q[t] = rng.uniform(0.0, p.l10);
            // Every tenth state exactly at the pivot, the support or the tip.
            if k % 10 == 0 {
                q[t] = [0.0, p.l9, p.l10][(k / 10) % 3];
            }
            v[t] = if sliding == 1.0 {
                rng.uniform(0.0, 90.0)
            } else {
                0.0
            };
        }
        let contacts = [(k / 2) % 2, (k / 4) % 2].map(|c| c as f64);
        let u = [rng.uniform(0.0, 1.2e5), sliding, contacts[0], contacts[1]];
        let (m_num, f_num) = mass_and_rhs(&p, &q, &v, &u, which);
        // The generated model's input slots, by key.
        let slots: Vec<f64> = model
            .inputs
            .iter()
            .map(|i| match i.key {
                "thrust" => u[0],
                "sliding" => u[1],
                "contact_a" => u[2],
                "contact_d" => u[3],
                other => panic!("unknown input {other}"),
            })
            .collect();
        let (m_gen, f_gen) = eq.dynamics(&q, &v, &slots);
        let scale = m_num.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
        let f_scale = f_num.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for i in 0..dim {
            for j in 0..dim {
                worst_m = worst_m.max((m_gen[i][j] - m_num[i][j]).abs() / scale);
            }
            // An entry can be the small difference of terms of the largest size: floor 1e-5 of it.
            let r = relative(f_gen[i], f_num[i], 1e-5 * f_scale);
            if r > 1e-9 && std::env::var_os("SHOW").is_some() {
                println!(
                    "  state {k} f[{i}]: generated {:e}, numerical {:e}, largest |f| {:e}",
                    f_gen[i], f_num[i], f_scale
                );
            }
            worst_f = worst_f.max(r);
        }
        let num = energies(&p, &q, &v, &u, which);
        let gen = eq.energies(&q, &v, &slots);
        for (a, b) in gen.iter().zip(&num) {
            worst_e = worst_e.max(relative(*a, *b, 1e-9));
        }
    }
    (worst_m, worst_f, worst_e)
}

fn check(which: Which, case: &Case, n: usize) {
    let (m, f, e) = worst_disagreement(which, case, n);
    println!(
        "{}: {n} states: M {m:.2e}, f {f:.2e}, T, V and D {e:.2e} (relative)",
        which.name()
    );
    assert!(
        m < 1e-10,
        "{}: mass matrix disagrees by {m:e}",
        which.name()
    );
    assert!(
        f < 1e-8,
        "{}: right-hand side disagrees by {f:e}",
        which.name()
    );
    assert!(e < 1e-10, "{}: energies disagree by {e:e}", which.name());
}

#[test]
fn paper_model_agrees_with_the_numerical_lagrangian() {
    check(Which::Paper, &Case::reference(), 300);
    // Ramp lengths and elevations of the paper's studies, and a heavier rocket.
    for (key, value) in [
        ("ramp_length", 3.5),
        ("ramp_length", 10.0),
        ("elevation_deg", 20.0),
        ("rocket_mass", 600.0),
    ] {
        check(
            Which::Paper,
            &Case::reference().with(key, value).unwrap(),
            60,
        );
    }
}

#[test]
fn complete_models_agree_with_the_numerical_lagrangian() {
    // With damping and riding rockets on, so that every term is exercised.
    let case = Case::reference()
        .with("ground_damping", 3e5)
        .unwrap()
        .with("girder_damping", 1e5)
        .unwrap()
        .with("ramp_damping", 2e-3)
        .unwrap()
        .with("riding_mass", 800.0)
        .unwrap();
    for modes in 1..=6 {
        check(
            Which::Complete {
                rocket: true,
                modes,
            },
            &case,
            if modes <= 2 { 120 } else { 40 },
        );
        check(
            Which::Complete {
                rocket: false,
                modes,
            },
            &case,
            40,
        );
    }
    check(
        Which::Complete {
            rocket: true,
            modes: 4,
        },
        &case
            .with("ramp_length", 10.0)
            .unwrap()
            .with("elevation_deg", 20.0)
            .unwrap(),
        40,
    );
}

#[test]
fn one_dof_model_agrees_with_the_numerical_lagrangian() {
    check(Which::OneDof, &Case::reference(), 100);
}

/// The spatial model, with one and with four shape functions in each plane, against its
/// numerical Lagrangian in the chassis' frame (tests/common/spatial.rs): M, f, T, V and D at
/// random states, each support on or off the ground, at azimuths and tube offsets that leave
/// no term at zero. The generated f takes the rocket and the pack in Kane's form; the
/// numerical one differentiates their kinetic energy.
#[test]
fn spatial_model_agrees_with_the_numerical_lagrangian() {
    for name in ["spatial", "spatial_4"] {
        spatial_agrees(name);
    }
}

fn spatial_agrees(name: &str) {
    use common::spatial::{equations as numerical, pack_loads, Inputs, Spatial, SUPPORTS};
    const LOADS: [&str; 4] = [
        "cylinder_force",
        "pivot_force_along_ramp",
        "pivot_force_normal",
        "pivot_force_lateral",
    ];
    let model = registry::info(name).unwrap();
    let names: Vec<&str> = model.coordinates.iter().map(|c| c.key).collect();
    for (azimuth, tube_y, tube_z) in [(0.0, 0.0, 0.0), (60.0, 0.3, 0.1), (-135.0, -0.2, 0.25)] {
        let case = Case::reference()
            .with("azimuth_deg", azimuth)
            .unwrap()
            .with("tube_lateral_offset", tube_y)
            .unwrap()
            .with("tube_vertical_offset", tube_z)
            .unwrap()
            .with("ground_damping", 3e5)
            .unwrap()
            .with("ground_damping_d_right", 1e5)
            .unwrap()
            .with("girder_damping", 1e5)
            .unwrap()
            .with("ramp_damping", 2e-3)
            .unwrap()
            .with("riding_mass", 800.0)
            .unwrap();
        let resolved = case.for_model(model).unwrap().resolved;
        let s = Spatial::new(&resolved);
        let eq = equations(model.name, &resolved.parameters).unwrap();
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let (mut worst_m, mut worst_f, mut worst_e) = (0.0f64, 0.0f64, 0.0f64);
        let mut worst_loads = 0.0f64;
        for k in 0..60 {
            let mut q: Vec<f64> = names.iter().map(|_| rng.uniform(-0.01, 0.01)).collect();
            let mut v: Vec<f64> = names.iter().map(|_| rng.uniform(-0.5, 0.5)).collect();
            let sliding = if k % 2 == 0 { 1.0 } else { 0.0 };
            let travel = model.coordinate("xi2").unwrap();
            q[travel] = rng.uniform(0.0, s.planar.l10);
            if k % 10 == 0 {
                q[travel] = [0.0, s.planar.l9, s.planar.l10][(k / 10) % 3];
            }
            v[travel] = if sliding == 1.0 {
                rng.uniform(0.0, 90.0)
            } else {
                0.0
            };
            let u = Inputs {
                thrust: rng.uniform(0.0, 1.2e5),
                sliding,
                contact: [0, 1, 2, 3].map(|b| ((k >> b) & 1) as f64),
            };
            let slots: Vec<f64> = model
                .inputs
                .iter()
                .map(|i| match i.key {
                    "thrust" => u.thrust,
                    "sliding" => u.sliding,
                    key => {
                        let support = key.strip_prefix("contact_").unwrap();
                        // The planar contacts the spatial model declares and does not use.
                        SUPPORTS
                            .iter()
                            .position(|s| *s == support)
                            .map_or(0.5, |i| u.contact[i])
                    }
                })
                .collect();
            let (m_num, f_num, e_num) = numerical(&s, &names, &q, &v, &u);
            let (m_gen, f_gen) = eq.dynamics(&q, &v, &slots);
            let scale = m_num.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
            let f_scale = f_num.iter().map(|x| x.abs()).fold(0.0, f64::max);
            for i in 0..names.len() {
                for j in 0..names.len() {
                    worst_m = worst_m.max((m_gen[i][j] - m_num[i][j]).abs() / scale);
                }
                let r = relative(f_gen[i], f_num[i], 1e-5 * f_scale);
                if r > 1e-8 {
                    println!(
                        "  state {k} f[{}]: generated {:e}, numerical {:e}",
                        names[i], f_gen[i], f_num[i]
                    );
                }
                worst_f = worst_f.max(r);
            }
            for (a, b) in eq.energies(&q, &v, &slots).iter().zip(&e_num) {
                worst_e = worst_e.max(relative(*a, *b, 1e-9));
            }
            // The pack's loads at random accelerations.
            let a: Vec<f64> = names.iter().map(|_| rng.uniform(-50.0, 50.0)).collect();
            let loads_num = pack_loads(&s, &names, (&q, &v, &a), &u);
            let loads_gen = eq.accelerated(&q, &v, &slots, &a);
            let load_scale = loads_num.iter().map(|x| x.abs()).fold(0.0, f64::max);
            for (key, want) in LOADS.iter().zip(loads_num) {
                let i = model
                    .accelerated
                    .iter()
                    .position(|o| o.key == *key)
                    .unwrap();
                let r = relative(loads_gen[i], want, 1e-6 * load_scale);
                if r > 1e-8 {
                    println!(
                        "  state {k} {key}: generated {:e}, numerical {want:e}",
                        loads_gen[i]
                    );
                }
                worst_loads = worst_loads.max(r);
            }
        }
        println!(
            "{name} at {azimuth}°, tube ({tube_y}, {tube_z}) m: M {worst_m:.2e}, f {worst_f:.2e}, T, V and D {worst_e:.2e}, the pack's loads {worst_loads:.2e}"
        );
        assert!(
            worst_loads < 1e-8,
            "the pack's loads disagree by {worst_loads:e}"
        );
        assert!(worst_m < 1e-10, "mass matrix disagrees by {worst_m:e}");
        assert!(worst_f < 1e-8, "right-hand side disagrees by {worst_f:e}");
        assert!(worst_e < 1e-10, "energies disagree by {worst_e:e}");
    }
}
