//! The ramp as the exact Euler–Bernoulli beam, without the Ritz machinery: pinned at the
//! pivot (λ = 0) and at the elevating cylinder (λ = l9), free at the tip (λ = l10), on rigid
//! supports, horizontal (no axial force). The static deflection is a quartic on each piece
//! between supports and loads, its constants from the boundary and continuity conditions;
//! the bending frequencies are the roots of the determinant of the same conditions for the
//! beam equation's general solution cos, sin, cosh, sinh of βλ. And what the complete model's
//! ramp of N shape functions gives for the same beam, to see it converge.

use nalgebra::{DMatrix, DVector};

use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, Settings};
use crate::model::dynamic::equations;
use crate::model::registry;

/// The beam: lengths, bending stiffness and mass per length.
#[derive(Clone, Copy, Debug)]
pub struct Beam {
    /// Pivot to tip [m].
    pub length: f64,
    /// Pivot to the cylinder [m].
    pub support: f64,
    /// E·I [N m²].
    pub ei: f64,
    /// Mass per length [kg/m].
    pub mass_per_length: f64,
}

impl Beam {
    /// The ramp of a case.
    pub fn of(case: &Case) -> Result<Beam, Error> {
        let r = case.for_model(registry::info("complete")?)?.resolved;
        let k = |key: &str| r.get(key).unwrap_or(f64::NAN);
        Ok(Beam {
            length: k("ramp_length"),
            support: k("ramp_support"),
            ei: k("ramp_modulus") * k("ramp_area_moment"),
            mass_per_length: k("ramp_mass_per_length"),
        })
    }

    /// The exact deflection at the tip under a uniform load `w` per length and a point load
    /// `p` at `xp` (both positive up): on each piece y = w x⁴/(24 EI) + c3 x³ + c2 x² + c1 x + c0.
    pub fn exact_tip(&self, w: f64, p: f64, xp: f64) -> f64 {
        let (l, a, ei) = (self.length, self.support, self.ei);
        let mut cuts = vec![0.0, a, l];
        if xp > 0.0 && xp < l && xp != a {
            cuts.push(xp);
        }
        cuts.sort_by(f64::total_cmp);
        let pieces = cuts.len() - 1;
        let n = 4 * pieces;
        let mut m = DMatrix::<f64>::zeros(n, n);
        let mut rhs = DVector::<f64>::zeros(n);
        let basis = |x: f64, k: usize| -> [f64; 4] {
            match k {
                0 => [x * x * x, x * x, x, 1.0],
                1 => [3.0 * x * x, 2.0 * x, 1.0, 0.0],
                2 => [6.0 * x, 2.0, 0.0, 0.0],
                _ => [6.0, 0.0, 0.0, 0.0],
            }
        };
        let load = |x: f64, k: usize| -> f64 {
            w / (24.0 * ei)
                * match k {
                    0 => x.powi(4),
                    1 => 4.0 * x.powi(3),
                    2 => 12.0 * x * x,
                    _ => 24.0 * x,
                }
        };
        // Row `row` += sign × (the k-th derivative of piece `piece` at x).
        let put = |m: &mut DMatrix<f64>,
                   rhs: &mut DVector<f64>,
                   row: usize,
                   piece: usize,
                   x: f64,
                   k: usize,
                   sign: f64| {
            for (j, b) in basis(x, k).iter().enumerate() {
                m[(row, 4 * piece + j)] += sign * b;
            }
            rhs[row] -= sign * load(x, k);
        };
        let mut row = 0;
        // Pin at 0: y = 0, y'' = 0. Free tip: y'' = 0, EI y''' = −(a load at the tip).
        for k in [0, 2] {
            put(&mut m, &mut rhs, row, 0, 0.0, k, 1.0);
            row += 1;
        }
        for k in [2, 3] {
            put(&mut m, &mut rhs, row, pieces - 1, l, k, 1.0);
            row += 1;
        }
        if xp == l {
            rhs[3] -= p / ei;
        }
        for i in 0..pieces - 1 {
            let x = cuts[i + 1];
            if x == a {
                // The cylinder: y = 0 on both sides; y', y'' continuous.
                put(&mut m, &mut rhs, row, i, x, 0, 1.0);
                put(&mut m, &mut rhs, row + 1, i + 1, x, 0, 1.0);
                row += 2;
                for k in [1, 2] {
                    put(&mut m, &mut rhs, row, i, x, k, 1.0);
                    put(&mut m, &mut rhs, row, i + 1, x, k, -1.0);
                    row += 1;
                }
            } else {
                // The point load: y, y', y'' continuous; EI (y'''(x+) − y'''(x−)) = p.
                for k in [0, 1, 2] {
                    put(&mut m, &mut rhs, row, i, x, k, 1.0);
                    put(&mut m, &mut rhs, row, i + 1, x, k, -1.0);
                    row += 1;
                }
                put(&mut m, &mut rhs, row, i + 1, x, 3, 1.0);
                put(&mut m, &mut rhs, row, i, x, 3, -1.0);
                rhs[row] += p / ei;
                row += 1;
            }
        }
        debug_assert_eq!(row, n);
        let Some(c) = m.lu().solve(&rhs) else {
            return f64::NAN;
        };
        let last = 4 * (pieces - 1);
        let b = basis(l, 0);
        (0..4).map(|j| b[j] * c[last + j]).sum::<f64>() + load(l, 0)
    }

    /// The determinant of the beam's conditions at β (EI y'''' = ρA ω² y, ω = β² √(EI/ρA)),
    /// columns scaled so that its sign changes are clean.
    fn determinant(&self, beta: f64) -> f64 {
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
        let (l, a) = (self.length, self.support);
        let mut m = DMatrix::<f64>::zeros(8, 8);
        let mut set = |r: usize, piece: usize, x: f64, k: usize, sign: f64| {
            for (j, v) in rows(x, k).iter().enumerate() {
                m[(r, 4 * piece + j)] += sign * v;
            }
        };
        set(0, 0, 0.0, 0, 1.0);
        set(1, 0, 0.0, 2, 1.0);
        set(2, 0, a, 0, 1.0);
        set(3, 1, a, 0, 1.0);
        set(4, 0, a, 1, 1.0);
        set(4, 1, a, 1, -1.0);
        set(5, 0, a, 2, 1.0);
        set(5, 1, a, 2, -1.0);
        set(6, 1, l, 2, 1.0);
        set(7, 1, l, 3, 1.0);
        for j in 0..8 {
            let s = (0..8).map(|i| m[(i, j)].abs()).fold(0.0, f64::max);
            for i in 0..8 {
                m[(i, j)] /= s;
            }
        }
        m.determinant()
    }

    /// The first `count` exact bending frequencies [Hz], by sign changes and bisection.
    pub fn exact_frequencies(&self, count: usize) -> Vec<f64> {
        let mut roots = vec![];
        let step = 1e-3 / self.length;
        let (mut b0, mut d0) = (step, self.determinant(step));
        while roots.len() < count && b0 < 100.0 {
            let b1 = b0 + step;
            let d1 = self.determinant(b1);
            if d0.signum() != d1.signum() {
                let (mut lo, mut hi) = (b0, b1);
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if self.determinant(mid).signum() == d0.signum() {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                roots.push(0.5 * (lo + hi));
            }
            (b0, d0) = (b1, d1);
        }
        let f =
            |b: f64| b * b * (self.ei / self.mass_per_length).sqrt() / (2.0 * std::f64::consts::PI);
        roots.into_iter().map(f).collect()
    }
}

/// What the ramp of N shape functions gives for the beam (rigid supports, horizontal).
#[derive(Clone, Debug)]
pub struct Ritz {
    /// Number of shape functions.
    pub modes: usize,
    /// Tip deflection under the ramp's own weight [m].
    pub own_weight_tip: f64,
    /// Tip deflection under the rocket's weight at the tip [m].
    pub tip_load_tip: f64,
    /// Tip deflection under the rocket's weight at l9/2 [m].
    pub span_load_tip: f64,
    /// Bending frequencies [Hz], ascending.
    pub frequencies: Vec<f64>,
}

/// The N-shape-function ramp of the complete model on rigid supports (ξ0 = ξ1 = 0),
/// horizontal (elevation 0, outside the user's range but fine for the equations), the rocket
/// the point load.
pub fn ritz(modes: usize, case: &Case) -> Result<Ritz, Error> {
    let model = registry::resolve("complete", Some(modes))?;
    let name = model.name;
    let resolved = case.for_model(model)?.resolved;
    let elevation = model.parameter("elevation_deg").expect("a launcher model");
    let mut own = resolved.parameters.clone();
    own[elevation] = 0.0;
    let mut point = own.clone();
    point[model
        .parameter("ramp_mass_per_length")
        .expect("a launcher model")] = 1e-9;
    let n = model.coordinates.len();
    let travel = model.coordinate("xi2").expect("a launcher model");
    let ramp: Vec<usize> = (0..n).filter(|&i| i > 1 && i != travel).collect();
    let u = [0.0, 0.0, 1.0, 1.0];
    // At elevation 0, V is quadratic in the amplitudes: a = −K⁻¹ ∇V(0); the tip is ξ3.
    let static_tip = |p: &[f64], at: f64| -> Result<f64, Error> {
        let eq = equations(name, p)?;
        let mut q = vec![0.0; n];
        q[travel] = at;
        let k = eq.stiffness(&q, &u);
        let (_, f) = eq.dynamics(&q, &vec![0.0; n], &u);
        let kk = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| k[ramp[i]][ramp[j]]);
        let force = DVector::from_fn(ramp.len(), |i, _| f[ramp[i]]);
        let a = kk.cholesky().ok_or_else(|| Error::Implausible {
            reason: "the ramp's stiffness is not positive definite".into(),
            keys: vec![],
        })?;
        Ok(a.solve(&force)[0])
    };
    let (l, l9) = (
        resolved.get("ramp_length").unwrap_or(f64::NAN),
        resolved.get("ramp_support").unwrap_or(f64::NAN),
    );
    let eq = equations(name, &own)?;
    let q = vec![0.0; n];
    let (m, _) = eq.dynamics(&q, &vec![0.0; n], &u);
    let k = eq.stiffness(&q, &u);
    let mm = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| m[ramp[i]][ramp[j]]);
    let kk = DMatrix::from_fn(ramp.len(), ramp.len(), |i, j| k[ramp[i]][ramp[j]]);
    let frequencies = crate::numerics::linalg::generalized_eigenvalues(&kk, &mm)
        .map(|w| {
            w.iter()
                .map(|x| x.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
                .collect()
        })
        .unwrap_or_default();
    Ok(Ritz {
        modes,
        own_weight_tip: static_tip(&own, 0.0)?,
        tip_load_tip: static_tip(&point, l)?,
        span_load_tip: static_tip(&point, l9 / 2.0)?,
        frequencies,
    })
}

/// The convergence study: the exact beam, and for each N the ramp's values with the
/// reference launch's exit tip deflection and velocity.
pub struct Convergence {
    /// The beam.
    pub beam: Beam,
    /// Exact tip deflections [m]: own weight, rocket at the tip, rocket at l9/2.
    pub exact_tips: [f64; 3],
    /// Exact first two frequencies [Hz].
    pub exact_frequencies: Vec<f64>,
    /// Per N: the ramp's values, the exit tip deflection [m] and velocity [m/s].
    pub rows: Vec<(Ritz, f64, f64)>,
}

/// Run the convergence study for N = 1 … 6.
pub fn convergence(case: &Case) -> Result<Convergence, Error> {
    let beam = Beam::of(case)?;
    let r = case.for_model(registry::info("complete")?)?.resolved;
    let g = r.get("gravity").unwrap_or(9.81);
    let rocket = r.get("rocket_mass").unwrap_or(f64::NAN) * g;
    let w = -beam.mass_per_length * g;
    let exact_tips = [
        beam.exact_tip(w, 0.0, 0.0),
        beam.exact_tip(0.0, -rocket, beam.length),
        beam.exact_tip(0.0, -rocket, beam.support / 2.0),
    ];
    let exact_frequencies = beam.exact_frequencies(2);
    let mut rows = vec![];
    for modes in 1..=6 {
        let ritz = ritz(modes, case)?;
        let launch = simulate(
            case,
            registry::resolve("complete", Some(modes))?,
            &Settings::default(),
        )?;
        let s = launch.summary;
        rows.push((
            ritz,
            s.tip_deflection_at_exit_m.unwrap_or(f64::NAN),
            s.tip_velocity_at_exit_m_s.unwrap_or(f64::NAN),
        ));
    }
    Ok(Convergence {
        beam,
        exact_tips,
        exact_frequencies,
        rows,
    })
}
