//! When the free launcher can no longer go beyond what it has already done.
//!
//! Without thrust the launcher moves freely about its resting state q*. For small motion it is
//! a linear system: in its modes (M-orthonormal shapes φ_k, frequencies ω_k) each mode's energy
//! E_k = ½(η̇_k² + ω_k² η_k²) stays or, with damping, falls, and a quantity of the state,
//! L ≈ L* + g_q·(q − q*) + g_v·q̇, is L* plus a sum of modal oscillations of amplitudes
//! √(2E_k) √((g_q·φ_k)²/ω_k² + (g_v·φ_k)²). Their sum bounds every later value, whatever the
//! phases. Once every watched quantity's bound about its rest, widened by a margin (for the
//! small nonlinearity and the coupling of modes by damping), lies inside the range the motion
//! has already been through, nothing later can set a new extreme: it has settled. (Undamped,
//! the energies stay and the cap ends the motion.)

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::loads::load_values;
use super::rest::static_state;
use crate::model::{Functions, Prepared, MAX_INPUTS};
use crate::numerics::vector::Phase;

/// The settling test of one free motion.
pub struct Settle<const N: usize> {
    /// The resting coordinates.
    rest: [f64; N],
    /// Rows Φᵀ M: a state's modal coordinates η = ΦᵀM (q − q*), η̇ = ΦᵀM q̇.
    to_modes: DMatrix<f64>,
    /// ω_k².
    omega2: Vec<f64>,
    /// Each watched quantity at rest.
    centre: Vec<f64>,
    /// Its amplitude per √(2E_k), mode by mode: [quantity][mode].
    gain: Vec<Vec<f64>>,
    /// The least and largest value it has taken so far.
    seen: Vec<(f64, f64)>,
    /// The factor on the bound.
    margin: f64,
}

/// The quantities whose extremes a free motion reports, at a state: the outputs, the loads
/// (observed and of the accelerations; not the rates) and the fields along the ramp.
pub fn watched<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    u: &[f64; MAX_INPUTS],
    y: &Phase<N>,
    a: &[f64; N],
) -> Vec<f64> {
    let info = model.info;
    let mut out = vec![0.0; 2 * info.outputs.len()];
    (model.outputs)(pre, &y.q, &y.v, u, &mut out);
    out.truncate(info.outputs.len());
    let n = info.observed.len();
    let loads = load_values(model, pre, y, u, a);
    out.extend_from_slice(&loads[..n]);
    out.extend_from_slice(&loads[2 * n..]);
    let mut fields = vec![0.0; info.stations()];
    (model.field_values)(pre, &y.q, &y.v, u, a, &mut fields);
    out.extend(fields);
    out
}

impl<const N: usize> Settle<N> {
    /// The test for a model without a rocket, or None where it has no stable rest to settle
    /// to. `values` gives the watched quantities at a state.
    pub fn new(
        model: &Functions<N>,
        pre: &Prepared,
        u: &[f64; MAX_INPUTS],
        values: &dyn Fn(&Phase<N>) -> Vec<f64>,
        margin: f64,
    ) -> Option<Settle<N>> {
        let q = static_state(model, pre, None).ok()?;
        let rest = Phase { q, v: [0.0; N] };
        let k = (model.stiffness)(pre, &q, &rest.v, u);
        let m = (model.dynamics)(pre, &q, &rest.v, u).0;
        let k = DMatrix::from_fn(N, N, |i, j| k[i][j]);
        let m = DMatrix::from_fn(N, N, |i, j| m[i][j]);
        // K φ = ω² M φ through M = LLᵀ: (L⁻¹ K L⁻ᵀ) v = ω² v, φ = L⁻ᵀ v.
        let l = m.clone().cholesky()?.l();
        let l_inv = l.clone().try_inverse()?;
        let a = &l_inv * &k * l_inv.transpose();
        let eigen = SymmetricEigen::new((&a + a.transpose()) * 0.5);
        if eigen.eigenvalues.iter().any(|w| w.is_nan() || *w <= 0.0) {
            return None;
        }
        let shapes = l_inv.transpose() * &eigen.eigenvectors;
        let to_modes = shapes.transpose() * &m;
        let omega2: Vec<f64> = eigen.eigenvalues.iter().copied().collect();
        let centre = values(&rest);
        // Each quantity's gradient by central differences (the quantities are nearly linear
        // in the state; 1e-7 m or rad is far inside the small-motion range).
        let h = 1e-7;
        let mut g_q = DMatrix::<f64>::zeros(centre.len(), N);
        let mut g_v = DMatrix::<f64>::zeros(centre.len(), N);
        for i in 0..N {
            for coordinate in [true, false] {
                let (mut plus, mut minus) = (rest, rest);
                if coordinate {
                    plus.q[i] += h;
                    minus.q[i] -= h;
                } else {
                    plus.v[i] += h;
                    minus.v[i] -= h;
                }
                let g = if coordinate { &mut g_q } else { &mut g_v };
                for (j, (a, b)) in values(&plus).iter().zip(values(&minus)).enumerate() {
                    g[(j, i)] = (a - b) / (2.0 * h);
                }
            }
        }
        let (a_q, b_v) = (&g_q * &shapes, &g_v * &shapes);
        let gain: Vec<Vec<f64>> = (0..centre.len())
            .map(|j| {
                (0..N)
                    .map(|k| (a_q[(j, k)].powi(2) / omega2[k] + b_v[(j, k)].powi(2)).sqrt())
                    .collect()
            })
            .collect();
        if !gain.iter().flatten().all(|g| g.is_finite()) {
            return None;
        }
        Some(Settle {
            rest: q,
            to_modes,
            omega2,
            seen: centre.iter().map(|&c| (c, c)).collect(),
            centre,
            gain,
            margin,
        })
    }

    /// Take in the watched quantities at a state the motion passed through.
    pub fn offer(&mut self, values: &[f64]) {
        for (s, &v) in self.seen.iter_mut().zip(values) {
            *s = (s.0.min(v), s.1.max(v));
        }
    }

    /// Whether, with the modal energies of state `y`, no watched quantity can leave the range
    /// it has been through.
    pub fn settled(&self, y: &Phase<N>) -> bool {
        let dq = DVector::from_fn(N, |i, _| y.q[i] - self.rest[i]);
        let v = DVector::from_fn(N, |i, _| y.v[i]);
        let (eta, eta_rate) = (&self.to_modes * dq, &self.to_modes * v);
        // √(2E_k) = √(η̇_k² + ω_k² η_k²).
        let amplitude: Vec<f64> = (0..N)
            .map(|k| (eta_rate[k].powi(2) + self.omega2[k] * eta[k].powi(2)).sqrt())
            .collect();
        self.centre
            .iter()
            .zip(&self.gain)
            .zip(&self.seen)
            .all(|((c, gain), (lo, hi))| {
                let reach: f64 = gain.iter().zip(&amplitude).map(|(g, a)| g * a).sum();
                let span = self.margin * reach;
                c - span >= *lo && c + span <= *hi
            })
    }
}
