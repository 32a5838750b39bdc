//! The static equilibrium at t = 0: ξ0, ξ1, ξ3 with ξ2 = 0 and no thrust, where ∂V/∂q_j = 0,
//! found by Newton's method on the generated gradient (f at rest) and Hessian (`stiffness`).

use nalgebra::{Matrix3, Vector3};

use crate::equations::Equations;
use crate::error::Error;

/// The free coordinates of the equilibrium: ξ0, ξ1, ξ3.
const FREE: [usize; 3] = [0, 1, 3];

/// The equilibrium coordinates q = [ξ0, ξ1, 0, ξ3].
pub fn static_state(eq: &Equations) -> Result<[f64; 4], Error> {
    let mut q = [0.0; 4];
    let rest = [0.0; 4];
    let mut last_step = f64::INFINITY;
    for _ in 0..100 {
        let (_, f) = eq.dynamics(&q, &rest, &[0.0, 0.0]);
        let k = eq.stiffness(&q);
        let k3 = Matrix3::from_fn(|i, j| k[(FREE[i], FREE[j])]);
        let f3 = Vector3::from_fn(|i, _| f[FREE[i]]);
        let chol = k3.cholesky().ok_or_else(|| {
            Error::Equilibrium(
                "the stiffness of ξ0, ξ1, ξ3 is not positive definite: no stable resting state"
                    .into(),
            )
        })?;
        // ∇V(q + Δ) ≈ ∇V + KΔ = 0 and f = −∇V at rest, so KΔ = f.
        let delta = chol.solve(&f3);
        if !delta.iter().all(|d| d.is_finite()) {
            return Err(Error::Equilibrium("Newton step is not finite".into()));
        }
        for (i, &j) in FREE.iter().enumerate() {
            q[j] += delta[i];
        }
        let size = delta.amax();
        let scale = FREE
            .iter()
            .map(|&j| q[j].abs())
            .fold(f64::MIN_POSITIVE, f64::max);
        // Converged when the step is at rounding level, or stops shrinking there.
        if size <= 4.0 * f64::EPSILON * scale || (size >= last_step && size <= 1e-12 * scale) {
            return Ok(q);
        }
        last_step = size;
    }
    Err(Error::Equilibrium(
        "Newton's method did not converge in 100 iterations".into(),
    ))
}
