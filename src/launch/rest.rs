//! The resting state before ignition: every coordinate but the rocket's travel where
//! ∂V/∂q = 0 (thrust off, rocket held at the pivot, both supports on the ground), found by
//! Newton's method on the generated gradient (−f at rest) and Hessian (`stiffness`); and the
//! check that it lies inside the model's small-motion range with every support compressed.

use crate::error::Error;
use crate::model::{Functions, ModelInfo, Prepared, MAX_INPUTS};
use crate::numerics::linalg::{cholesky, cholesky_solve};

/// The input slots at rest: every input at its default (contacts on, thrust and sliding 0).
pub fn rest_inputs(info: &ModelInfo) -> [f64; MAX_INPUTS] {
    let mut u = [0.0; MAX_INPUTS];
    for (i, input) in info.inputs.iter().enumerate() {
        u[i] = input.default;
    }
    u
}

/// The resting coordinates (the travel, if any, at 0) for prepared parameters.
pub fn static_state<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    travel: Option<usize>,
) -> Result<[f64; N], String> {
    static_state_at(model, pre, travel.map(|t| (t, 0.0)))
}

/// The resting coordinates of the model called `name` at parameters `p` (in its order),
/// the travel at 0: for callers that know the model by name only.
pub fn resting_state(name: &str, p: &[f64]) -> Result<Vec<f64>, Error> {
    struct Rest<'a>(&'a [f64]);
    impl crate::model::Visitor for Rest<'_> {
        type Output = Result<Vec<f64>, String>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            let pre = (model.prepare)(self.0);
            static_state(&model, &pre, model.info.coordinate("xi2")).map(|q| q.to_vec())
        }
    }
    crate::model::registry::visit(name, Rest(p))?.map_err(|reason| Error::Implausible {
        reason,
        keys: vec![],
    })
}

/// The static coordinates with the rocket held at a travel (index, value) along the ramp.
pub fn static_state_at<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    held_at: Option<(usize, f64)>,
) -> Result<[f64; N], String> {
    let u = rest_inputs(model.info);
    let travel = held_at.map(|h| h.0);
    let free: Vec<usize> = (0..N).filter(|&i| Some(i) != travel).collect();
    let mut q = [0.0; N];
    if let Some((t, x)) = held_at {
        q[t] = x;
    }
    let rest = [0.0; N];
    let mut last_step = f64::INFINITY;
    for _ in 0..100 {
        let (_, f) = (model.dynamics)(pre, &q, &rest, &u);
        let k = (model.stiffness)(pre, &q, &rest, &u);
        // Newton on the free coordinates: the travel's row and column become the identity.
        let mut kk = [[0.0; N]; N];
        let mut ff = [0.0; N];
        for &i in &free {
            ff[i] = f[i];
            for &j in &free {
                kk[i][j] = k[i][j];
            }
        }
        if let Some(t) = travel {
            kk[t][t] = 1.0;
        }
        let l = cholesky(&kk).ok_or(
            "the stiffness at rest is not positive definite: the launcher has no stable resting state",
        )?;
        // ∇V(q + Δ) ≈ ∇V + KΔ = 0 and f = −∇V at rest, so KΔ = f.
        let delta = cholesky_solve(&l, &ff);
        if !delta.iter().all(|d| d.is_finite()) {
            return Err("Newton's step for the resting state is not finite".into());
        }
        for &i in &free {
            q[i] += delta[i];
        }
        let size = free.iter().map(|&i| delta[i].abs()).fold(0.0, f64::max);
        let scale = free
            .iter()
            .map(|&i| q[i].abs())
            .fold(f64::MIN_POSITIVE, f64::max);
        // Converged when the step is at rounding level, or stops shrinking there.
        if size <= 4.0 * f64::EPSILON * scale || (size >= last_step && size <= 1e-12 * scale) {
            return Ok(q);
        }
        last_step = size;
    }
    Err("Newton's method for the resting state did not converge in 100 iterations".into())
}

/// What is implausible about a resting state, if anything: a coordinate beyond the model's
/// small-motion range, or a support not pressed onto the ground. (name, value, limit).
pub fn implausibility<const N: usize>(
    model: &Functions<N>,
    parameters: &[f64],
    q: &[f64; N],
    compressions: &[(String, f64)],
) -> Option<String> {
    let mut limits = [0.0; N];
    (model.small_motion)(parameters, &mut limits);
    for (i, c) in model.info.coordinates.iter().enumerate() {
        if limits[i] > 0.0 && q[i].abs() > limits[i] {
            return Some(format!(
                "at rest {} = {:.6e} {} ({}) is outside the model's small-motion range |{}| <= {:.4e} {}",
                c.key, q[i], c.unit, c.description, c.key, limits[i], c.unit
            ));
        }
    }
    for (support, delta) in compressions {
        if *delta < 0.0 {
            return Some(format!(
                "at rest support {support} is not pressed onto the ground (compression {:.6e} m < 0): the launcher tips over before ignition",
                delta
            ));
        }
    }
    None
}

/// The parameters that move a quantity of the resting state most, by elasticity
/// (p/y)·dy/dp from central differences: (key, elasticity), largest first.
pub fn blame<const N: usize>(
    model: &Functions<N>,
    parameters: &[f64],
    travel: Option<usize>,
    quantity: &dyn Fn(&Prepared, &[f64; N]) -> f64,
) -> Vec<(String, f64)> {
    let at = |p: &[f64]| -> Option<f64> {
        let pre = (model.prepare)(p);
        static_state(model, &pre, travel)
            .ok()
            .map(|q| quantity(&pre, &q))
    };
    let Some(y) = at(parameters) else {
        return vec![];
    };
    let mut out = vec![];
    for (k, info) in model.info.parameters.iter().enumerate() {
        let p = parameters[k];
        if p == 0.0 || y == 0.0 {
            continue;
        }
        let h = 1e-4 * p.abs();
        let mut up = parameters.to_vec();
        up[k] += h;
        let mut down = parameters.to_vec();
        down[k] -= h;
        if let (Some(a), Some(b)) = (at(&up), at(&down)) {
            let e = (a - b) / (2.0 * h) * p / y;
            if e.is_finite() && e.abs() > 1e-6 {
                out.push((info.key.to_string(), e));
            }
        }
    }
    out.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    out
}

/// An implausible resting state as an error naming the parameters that move it most.
pub fn implausible_error(reason: String, blamed: &[(String, f64)]) -> Error {
    let top: Vec<String> = blamed
        .iter()
        .take(3)
        .map(|(k, e)| format!("{k} (elasticity {e:+.2})"))
        .collect();
    let reason = if top.is_empty() {
        reason
    } else {
        format!(
            "{reason}; the parameters that move it most: {}",
            top.join(", ")
        )
    };
    Error::Implausible {
        reason: format!("{reason} (`allow_implausible` goes on with a warning)"),
        keys: blamed.iter().take(3).map(|(k, _)| k.clone()).collect(),
    }
}
