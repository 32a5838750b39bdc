//! The complete model's ramp of N shape functions against the exact Euler–Bernoulli beam:
//! the overhanging ramp pinned at the pivot (λ = 0) and at the elevating cylinder (λ = l9),
//! free at the tip (λ = l10), on rigid supports.
//!
//! The exact solutions are found here without the Ritz machinery: the static deflection as a
//! quartic on each piece between supports and loads, with the eight (or twelve) constants from
//! the boundary and continuity conditions; the bending frequencies as the roots of the
//! determinant of the same conditions for the beam equation's general solution
//! cos, sin, cosh, sinh of βλ. The ramp is horizontal (elevation 0: no axial force), the
//! chassis fixed (ξ0 = ξ1 = 0), the rocket the point load (its weight), at the pivot when
//! there is none.

use launcher::model::dynamic::equations;
use launcher::model::registry;
use launcher::{simulate, Case, Settings};
use nalgebra::{DMatrix, DVector};

const L: f64 = 6.3;
const A: f64 = 2.5;
const EI: f64 = 2.1e11 * 1.2e-4;
const RHO_A: f64 = 200.0;
const G: f64 = 9.81;

/// The exact deflection at the tip of the beam under a uniform load `w` per length and a
/// point load `p` at `xp` (both positive up), by piecewise polynomials: on each piece
/// y = w x⁴/(24 EI) + c3 x³ + c2 x² + c1 x + c0.
fn exact_tip(w: f64, p: f64, xp: f64) -> f64 {
    let mut cuts = vec![0.0, A, L];
    if xp > 0.0 && xp < L && xp != A {
        cuts.push(xp);
    }
    cuts.sort_by(f64::total_cmp);
    let pieces = cuts.len() - 1;
    let n = 4 * pieces;
    let mut m = DMatrix::<f64>::zeros(n, n);
    let mut rhs = DVector::<f64>::zeros(n);
    // Row of the k-th derivative of piece i at x: [x³, x², x, 1] derivatives; the load part.
    let basis = |x: f64, k: usize| -> [f64; 4] {
        match k {
            0 => [x * x * x, x * x, x, 1.0],
            1 => [3.0 * x * x, 2.0 * x, 1.0, 0.0],
            2 => [6.0 * x, 2.0, 0.0, 0.0],
            _ => [6.0, 0.0, 0.0, 0.0],
        }
    };
    let load = |x: f64, k: usize| -> f64 {
        w / (24.0 * EI)
            * match k {
                0 => x.powi(4),
                1 => 4.0 * x.powi(3),
                2 => 12.0 * x * x,
                _ => 24.0 * x,
            }
    };
    let mut row = 0;
    let put = |m: &mut DMatrix<f64>,
               rhs: &mut DVector<f64>,
               piece: usize,
               x: f64,
               k: usize,
               sign: f64,
               row: usize| {
        for (j, b) in basis(x, k).iter().enumerate() {
            m[(row, 4 * piece + j)] += sign * b;
        }
        rhs[row] -= sign * load(x, k);
    };
    // Pin at 0: y = 0, y'' = 0.
    for k in [0, 2] {
        put(&mut m, &mut rhs, 0, 0.0, k, 1.0, row);
        row += 1;
    }
    // Free tip: y'' = 0, y''' = 0.
    for k in [2, 3] {
        put(&mut m, &mut rhs, pieces - 1, L, k, 1.0, row);
        row += 1;
    }
    for i in 0..pieces - 1 {
        let x = cuts[i + 1];
        if x == A {
            // The cylinder: y = 0 on both sides; y', y'' continuous.
            put(&mut m, &mut rhs, i, x, 0, 1.0, row);
            row += 1;
            put(&mut m, &mut rhs, i + 1, x, 0, 1.0, row);
            row += 1;
            for k in [1, 2] {
                put(&mut m, &mut rhs, i, x, k, 1.0, row);
                put(&mut m, &mut rhs, i + 1, x, k, -1.0, row);
                row += 1;
            }
        } else {
            // The point load: y, y', y'' continuous; EI (y'''(x+) − y'''(x−)) = p.
            for k in [0, 1, 2] {
                put(&mut m, &mut rhs, i, x, k, 1.0, row);
                put(&mut m, &mut rhs, i + 1, x, k, -1.0, row);
                row += 1;
            }
            put(&mut m, &mut rhs, i + 1, x, 3, 1.0, row);
            put(&mut m, &mut rhs, i, x, 3, -1.0, row);
            rhs[row] += p / EI;
            row += 1;
        }
    }
    // A point load at the tip enters the free-end shear: EI y'''(L) = −p... as a boundary term.
    if xp == L {
        rhs[3] += -p / EI;
    }
    assert_eq!(row, n);
    let c = m.lu().solve(&rhs).expect("a unique deflection");
    let last = 4 * (pieces - 1);
    let b = basis(L, 0);
    (0..4).map(|j| b[j] * c[last + j]).sum::<f64>() + load(L, 0)
}

/// The determinant of the beam's conditions at β (EI y'''' = ρA ω² y, ω = β² √(EI/ρA)).
fn frequency_determinant(beta: f64) -> f64 {
    let rows = |x: f64, k: usize| -> [f64; 4] {
        let (c, s, ch, sh) = (
            (beta * x).cos(),
            (beta * x).sin(),
            (beta * x).cosh(),
            (beta * x).sinh(),
        );
        let b = beta;
        match k {
            0 => [c, s, ch, sh],
            1 => [-b * s, b * c, b * sh, b * ch],
            2 => [-b * b * c, -b * b * s, b * b * ch, b * b * sh],
            _ => [
                b.powi(3) * s,
                -b.powi(3) * c,
                b.powi(3) * sh,
                b.powi(3) * ch,
            ],
        }
    };
    let mut m = DMatrix::<f64>::zeros(8, 8);
    let mut set = |r: usize, piece: usize, x: f64, k: usize, sign: f64| {
        for (j, v) in rows(x, k).iter().enumerate() {
            m[(r, 4 * piece + j)] += sign * v;
        }
    };
    set(0, 0, 0.0, 0, 1.0);
    set(1, 0, 0.0, 2, 1.0);
    set(2, 0, A, 0, 1.0);
    set(3, 1, A, 0, 1.0);
    set(4, 0, A, 1, 1.0);
    set(4, 1, A, 1, -1.0);
    set(5, 0, A, 2, 1.0);
    set(5, 1, A, 2, -1.0);
    set(6, 1, L, 2, 1.0);
    set(7, 1, L, 3, 1.0);
    // Scale the columns so that the determinant's sign changes are clean.
    for j in 0..8 {
        let s = (0..8).map(|i| m[(i, j)].abs()).fold(0.0, f64::max);
        for i in 0..8 {
            m[(i, j)] /= s;
        }
    }
    m.determinant()
}

/// The first two exact bending frequencies [Hz], by sign changes and bisection.
fn exact_frequencies() -> [f64; 2] {
    let mut roots = vec![];
    let (mut b0, mut d0) = (0.05, frequency_determinant(0.05));
    while roots.len() < 2 {
        let b1 = b0 + 1e-3;
        let d1 = frequency_determinant(b1);
        if d0.signum() != d1.signum() {
            let (mut lo, mut hi) = (b0, b1);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if frequency_determinant(mid).signum() == d0.signum() {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        (b0, d0) = (b1, d1);
    }
    let f = |b: f64| b * b * (EI / RHO_A).sqrt() / (2.0 * std::f64::consts::PI);
    [f(roots[0]), f(roots[1])]
}

/// What the N-shape-function model gives on rigid supports, horizontal.
struct Ritz {
    own_weight_tip: f64,
    tip_load_tip: f64,
    span_load_tip: f64,
    frequencies: [f64; 2],
}

fn ritz(modes: usize, rocket_mass: f64) -> Ritz {
    let name = if modes == 1 {
        "complete".to_string()
    } else {
        format!("complete_{modes}")
    };
    let model = registry::info(&name).unwrap();
    // Raw parameters: elevation 0 is outside the user's range, fine for the equations.
    let params_with = |key_values: &[(&str, f64)]| -> Vec<f64> {
        let mut case = Case::reference();
        for (k, v) in key_values.iter().filter(|(k, _)| *k != "elevation_deg") {
            case = case.with(k, *v).unwrap();
        }
        let mut p = case.for_model(model).unwrap().resolved.parameters;
        p[model.parameter("elevation_deg").unwrap()] = 0.0;
        p
    };
    let n = model.coordinates.len();
    let ramp: Vec<usize> = (3..n).collect();
    let u = [0.0, 0.0, 1.0, 1.0];
    // Static tip deflection with the rocket at `at`: V is quadratic in the amplitudes at
    // elevation 0, so a = −K⁻¹ ∇V(0); the tip is ξ3 (the other shapes vanish there).
    let static_tip = |p: &[f64], at: f64| -> f64 {
        let eq = equations(&name, p).unwrap();
        let mut q = vec![0.0; n];
        q[2] = at;
        let k = eq.stiffness(&q, &u);
        let (_, f) = eq.dynamics(&q, &vec![0.0; n], &u);
        let kk = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| k[ramp[i]][ramp[j]]);
        let grad = DVector::from_fn(ramp.len(), |i, _| -f[ramp[i]]);
        let a = kk.cholesky().unwrap().solve(&(-grad));
        a[0]
    };
    let weightless = 1e-9;
    let own = params_with(&[("rocket_mass", rocket_mass)]);
    let point = params_with(&[
        ("rocket_mass", rocket_mass),
        ("ramp_mass_per_length", weightless),
    ]);
    // The frequencies: the ramp block of K φ = ω² M φ, rocket at the pivot.
    let eq = equations(&name, &own).unwrap();
    let q = vec![0.0; n];
    let (m, _) = eq.dynamics(&q, &vec![0.0; n], &u);
    let k = eq.stiffness(&q, &u);
    let mm = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| m[ramp[i]][ramp[j]]);
    let kk = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| k[ramp[i]][ramp[j]]);
    let l = mm.cholesky().unwrap().unpack();
    let l_inv = l.try_inverse().unwrap();
    let a = &l_inv * kk * l_inv.transpose();
    let mut omega2: Vec<f64> = a.symmetric_eigenvalues().iter().copied().collect();
    omega2.sort_by(f64::total_cmp);
    let hz = |w2: f64| w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
    Ritz {
        own_weight_tip: static_tip(&own, 0.0),
        tip_load_tip: static_tip(&point, L),
        span_load_tip: static_tip(&point, A / 2.0),
        frequencies: [hz(omega2[0]), omega2.get(1).map_or(f64::NAN, |&w| hz(w))],
    }
}

#[test]
fn the_ritz_ramp_converges_to_the_exact_beam() {
    let rocket = 274.0;
    let w = -RHO_A * G;
    let p = -rocket * G;
    let exact = (
        exact_tip(w, 0.0, 0.0),
        exact_tip(0.0, p, L),
        exact_tip(0.0, p, A / 2.0),
    );
    let frequencies = exact_frequencies();
    println!(
        "exact: own weight tip {:.6e} m, tip load {:.6e} m, span load {:.6e} m, f1 {:.4} Hz, f2 {:.4} Hz",
        exact.0, exact.1, exact.2, frequencies[0], frequencies[1]
    );
    println!("| N | own-weight sag error | tip-load error | span-load error | f1 [Hz] (error) | f2 [Hz] (error) | exit tip deflection [mm] | exit tip velocity [m/s] |");
    let mut errors = vec![];
    for modes in 1..=6 {
        let r = ritz(modes, rocket);
        let e = |a: f64, b: f64| a / b - 1.0;
        let launch_model = registry::resolve("complete", Some(modes)).unwrap();
        let launch = simulate(&Case::reference(), launch_model, &Settings::default())
            .unwrap()
            .summary;
        println!(
            "| {modes} | {:+.2e} | {:+.2e} | {:+.2e} | {:.4} ({:+.2e}) | {:.4} ({:+.2e}) | {:.4} | {:.5} |",
            e(r.own_weight_tip, exact.0),
            e(r.tip_load_tip, exact.1),
            e(r.span_load_tip, exact.2),
            r.frequencies[0],
            e(r.frequencies[0], frequencies[0]),
            r.frequencies[1],
            e(r.frequencies[1], frequencies[1]),
            launch.tip_deflection_at_exit_m.unwrap() * 1e3,
            launch.tip_velocity_at_exit_m_s.unwrap(),
        );
        errors.push((
            e(r.own_weight_tip, exact.0),
            e(r.frequencies[0], frequencies[0]),
            e(r.tip_load_tip, exact.1),
            e(r.frequencies[1], frequencies[1]),
        ));
    }
    // The paper's single shape: the sag 31 % short, the first frequency 23 % high.
    assert!((errors[0].0 + 0.31).abs() < 0.01, "{:?}", errors[0]);
    assert!((errors[0].1 - 0.226).abs() < 0.01, "{:?}", errors[0]);
    // Four shape functions: within 1 % on the own-weight sag and the first frequency (the
    // static tip deflections are exact from three on: the tip-load solution, a piecewise
    // cubic, is in their span).
    assert!(
        errors[3].0.abs() < 0.01 && errors[3].1.abs() < 0.01,
        "{:?}",
        errors[3]
    );
    for e in &errors[2..] {
        assert!(
            e.0.abs() < 1e-9 && e.2.abs() < 1e-9,
            "static tip not exact: {e:?}"
        );
    }
    // The first frequency converges from above, monotonically.
    assert!(errors
        .windows(2)
        .all(|w| w[1].1 <= w[0].1 + 1e-12 && w[1].1 >= -1e-9));
    // Six: the second frequency within 1 % too.
    assert!(errors[5].3.abs() < 0.01, "{:?}", errors[5]);
}
