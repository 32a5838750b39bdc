//! The generated M and f agree with a numerical Lagrangian that shares nothing with the
//! symbolic derivation (tests/common: positions and energies written out again, quadrature
//! for the ramp integrals, dual numbers for every derivative).

mod common;

use common::{energies, mass_and_rhs, Which, P};
use launcher::{Equations, Launcher, ModelKind};

/// A small deterministic generator, so that a failure names a reproducible state.
pub struct Rng(u64);
impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// Largest relative disagreement over `n` random states covering 0 ≤ ξ2 ≤ l10 on both sides
/// of l9, sliding and held.
fn worst_disagreement(
    kind: ModelKind,
    which: Which,
    launcher: &Launcher,
    n: usize,
) -> (f64, f64, f64) {
    let p = P::new(launcher);
    let eq = Equations::new(kind, launcher);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut worst_m, mut worst_f, mut worst_e) = (0.0f64, 0.0f64, 0.0f64);
    let moving: Vec<usize> = if which == Which::OneDof {
        vec![2]
    } else {
        vec![0, 1, 2, 3]
    };
    for k in 0..n {
        let mut q = [
            rng.uniform(-0.02, 0.01),
            rng.uniform(-0.01, 0.01),
            rng.uniform(0.0, launcher.ramp_length),
            rng.uniform(-0.01, 0.01),
        ];
        // Every tenth state exactly at the pivot, the support or the tip.
        if k % 10 == 0 {
            q[2] = [0.0, launcher.ramp_support, launcher.ramp_length][(k / 10) % 3];
        }
        let mut v = [
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.2, 0.2),
            rng.uniform(0.0, 90.0),
            rng.uniform(-1.0, 1.0),
        ];
        let sliding = if k % 2 == 0 { 1.0 } else { 0.0 };
        if sliding == 0.0 {
            v[2] = 0.0;
        }
        let u = [rng.uniform(0.0, 1.2e5), sliding];
        if which == Which::OneDof {
            q = [0.0, 0.0, q[2], 0.0];
            v = [0.0, 0.0, v[2], 0.0];
        }
        let (m_num, f_num) = mass_and_rhs(&p, &q, &v, u, which);
        let (m_gen, f_gen) = eq.dynamics(&q, &v, &u);
        let scale = moving
            .iter()
            .flat_map(|&i| moving.iter().map(move |&j| (i, j)))
            .map(|(i, j)| m_num[i][j].abs())
            .fold(0.0, f64::max);
        for &i in &moving {
            for &j in &moving {
                worst_m = worst_m.max((m_gen[(i, j)] - m_num[i][j]).abs() / scale);
            }
            worst_f = worst_f.max(relative(f_gen[i], f_num[i]));
        }
        let (t_num, v_num) = energies(&p, &q, &v, which);
        let (t_gen, v_gen) = eq.energies(&q, &v);
        worst_e = worst_e
            .max(relative(t_gen, t_num))
            .max(relative(v_gen, v_num));
    }
    (worst_m, worst_f, worst_e)
}

#[test]
fn paper_model_agrees_with_the_numerical_lagrangian() {
    let (m, f, e) = worst_disagreement(ModelKind::Paper, Which::Paper, &Launcher::default(), 300);
    println!("paper model, 300 states: M {m:.2e}, f {f:.2e}, T and V {e:.2e} (relative)");
    assert!(m < 1e-10, "mass matrix disagrees by {m:e}");
    assert!(f < 1e-8, "right-hand side disagrees by {f:e}");
    assert!(e < 1e-10, "energies disagree by {e:e}");
}

#[test]
fn paper_model_agrees_on_other_launchers() {
    // Ramp lengths and elevations of the paper's studies, and a heavier rocket.
    for (key, value) in [
        ("ramp_length", 3.5),
        ("ramp_length", 10.0),
        ("elevation_deg", 20.0),
        ("rocket_mass", 600.0),
    ] {
        let mut l = Launcher::default();
        l.set(key, value).unwrap();
        let (m, f, e) = worst_disagreement(ModelKind::Paper, Which::Paper, &l, 60);
        assert!(
            m < 1e-10 && f < 1e-8 && e < 1e-10,
            "{key} = {value}: M {m:e}, f {f:e}, E {e:e}"
        );
    }
}

#[test]
fn complete_model_agrees_with_the_numerical_lagrangian() {
    let (m, f, e) = worst_disagreement(
        ModelKind::Complete,
        Which::Complete,
        &Launcher::default(),
        300,
    );
    println!("complete model, 300 states: M {m:.2e}, f {f:.2e}, T and V {e:.2e} (relative)");
    assert!(m < 1e-10, "mass matrix disagrees by {m:e}");
    assert!(f < 1e-8, "right-hand side disagrees by {f:e}");
    assert!(e < 1e-10, "energies disagree by {e:e}");
    for (key, value) in [("ramp_length", 10.0), ("elevation_deg", 20.0)] {
        let mut l = Launcher::default();
        l.set(key, value).unwrap();
        let (m, f, e) = worst_disagreement(ModelKind::Complete, Which::Complete, &l, 60);
        assert!(
            m < 1e-10 && f < 1e-8 && e < 1e-10,
            "{key} = {value}: M {m:e}, f {f:e}, E {e:e}"
        );
    }
}

#[test]
fn one_dof_model_agrees_with_the_numerical_lagrangian() {
    let (m, f, e) = worst_disagreement(ModelKind::OneDof, Which::OneDof, &Launcher::default(), 100);
    println!("one-dof model, 100 states: M {m:.2e}, f {f:.2e}, T and V {e:.2e} (relative)");
    assert!(
        m < 1e-12 && f < 1e-10 && e < 1e-12,
        "M {m:e}, f {f:e}, E {e:e}"
    );
}
