//! Any model behind one object with slices instead of fixed-size arrays: for code that
//! evaluates a model by name at a few states (audits, tests, comparisons), where the cost of
//! a dynamic call does not matter. Launches use the static interface.

use super::{registry, Functions, ModelInfo, Prepared, Visitor, MAX_INPUTS};
use crate::error::Error;

/// A model's equations at prepared parameters, with vectors in and out.
pub trait Equations: Send + Sync {
    /// What the model is.
    fn info(&self) -> &'static ModelInfo;
    /// M (rows) and f, with M q̈ = f.
    fn dynamics(&self, q: &[f64], v: &[f64], u: &[f64]) -> (Vec<Vec<f64>>, Vec<f64>);
    /// T, V and D.
    fn energies(&self, q: &[f64], v: &[f64], u: &[f64]) -> [f64; 3];
    /// Each stated term of T, V and D.
    fn terms(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64>;
    /// The generalised forces of the point forces.
    fn forces(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64>;
    /// K = ∂²V/∂q².
    fn stiffness(&self, q: &[f64], u: &[f64]) -> Vec<Vec<f64>>;
    /// C = ∂²D/∂q̇².
    fn damping(&self, q: &[f64], u: &[f64]) -> Vec<Vec<f64>>;
    /// The outputs, then their rates.
    fn outputs(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64>;
    /// ∂r/∂q and ∂r/∂q̇ of r = f − M a (None without sensitivities).
    fn jacobians(
        &self,
        q: &[f64],
        v: &[f64],
        u: &[f64],
        a: &[f64],
    ) -> Option<(Vec<Vec<f64>>, Vec<Vec<f64>>)>;
    /// ∂r/∂u, rows by equation.
    fn input_jacobian(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Option<Vec<Vec<f64>>>;
    /// ∂r/∂p, rows by equation.
    fn parameter_jacobian(
        &self,
        q: &[f64],
        v: &[f64],
        u: &[f64],
        a: &[f64],
    ) -> Option<Vec<Vec<f64>>>;
    /// ∂o/∂q then ∂o/∂q̇ (2N columns), a row per output then per output rate.
    fn output_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<Vec<f64>>;
    /// ∂o/∂p, a row per output then per output rate (None without sensitivities).
    fn output_parameter_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Option<Vec<Vec<f64>>>;
    /// The observed quantities (loads).
    fn observed(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64>;
    /// Their rates, at the accelerations `a`.
    fn observed_rates(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Vec<f64>;
    /// The quantities that read the accelerations (reactions).
    fn accelerated(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Vec<f64>;
    /// ∂o/∂q then ∂o/∂q̇ (2N columns) of the observed quantities, a row each.
    fn observed_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<Vec<f64>>;
    /// ∂o/∂p of the observed quantities, a row each (None without sensitivities).
    fn observed_parameter_jacobian(&self, q: &[f64], v: &[f64], u: &[f64])
        -> Option<Vec<Vec<f64>>>;
}

struct Erased<const N: usize> {
    model: Functions<N>,
    /// Its prepared parameters.
    pre: Prepared,
}

fn arr<const N: usize>(x: &[f64]) -> [f64; N] {
    std::array::from_fn(|i| x.get(i).copied().unwrap_or(0.0))
}

fn slots(u: &[f64]) -> [f64; MAX_INPUTS] {
    std::array::from_fn(|i| u.get(i).copied().unwrap_or(0.0))
}

fn rows<const N: usize>(m: [[f64; N]; N]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

fn split(flat: &[f64], cols: usize) -> Vec<Vec<f64>> {
    flat.chunks(cols.max(1)).map(|c| c.to_vec()).collect()
}

impl<const N: usize> Equations for Erased<N> {
    fn info(&self) -> &'static ModelInfo {
        self.model.info
    }
    fn dynamics(&self, q: &[f64], v: &[f64], u: &[f64]) -> (Vec<Vec<f64>>, Vec<f64>) {
        let (m, f) = (self.model.dynamics)(&self.pre, &arr(q), &arr(v), &slots(u));
        (rows(m), f.to_vec())
    }
    fn energies(&self, q: &[f64], v: &[f64], u: &[f64]) -> [f64; 3] {
        (self.model.energies)(&self.pre, &arr(q), &arr(v), &slots(u))
    }
    fn terms(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.model.info.terms.len()];
        (self.model.terms)(&self.pre, &arr(q), &arr(v), &slots(u), &mut out);
        out
    }
    fn forces(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64> {
        (self.model.forces)(&self.pre, &arr(q), &arr(v), &slots(u)).to_vec()
    }
    fn stiffness(&self, q: &[f64], u: &[f64]) -> Vec<Vec<f64>> {
        rows((self.model.stiffness)(
            &self.pre,
            &arr(q),
            &[0.0; N],
            &slots(u),
        ))
    }
    fn damping(&self, q: &[f64], u: &[f64]) -> Vec<Vec<f64>> {
        rows((self.model.damping)(
            &self.pre,
            &arr(q),
            &[0.0; N],
            &slots(u),
        ))
    }
    fn outputs(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; 2 * self.model.info.outputs.len()];
        (self.model.outputs)(&self.pre, &arr(q), &arr(v), &slots(u), &mut out);
        out
    }
    fn jacobians(
        &self,
        q: &[f64],
        v: &[f64],
        u: &[f64],
        a: &[f64],
    ) -> Option<(Vec<Vec<f64>>, Vec<Vec<f64>>)> {
        self.model.info.sensitivities.then(|| {
            let (jq, jv) = (self.model.jacobians)(&self.pre, &arr(q), &arr(v), &slots(u), &arr(a));
            (rows(jq), rows(jv))
        })
    }
    fn input_jacobian(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Option<Vec<Vec<f64>>> {
        self.model.info.sensitivities.then(|| {
            let nu = self.model.info.inputs.len();
            let mut out = vec![0.0; N * nu];
            (self.model.input_jacobian)(&self.pre, &arr(q), &arr(v), &slots(u), &arr(a), &mut out);
            split(&out, nu)
        })
    }
    fn parameter_jacobian(
        &self,
        q: &[f64],
        v: &[f64],
        u: &[f64],
        a: &[f64],
    ) -> Option<Vec<Vec<f64>>> {
        self.model.info.sensitivities.then(|| {
            let np = self.model.info.parameters.len();
            let mut out = vec![0.0; N * np];
            (self.model.parameter_jacobian)(
                &self.pre,
                &arr(q),
                &arr(v),
                &slots(u),
                &arr(a),
                &mut out,
            );
            split(&out, np)
        })
    }
    fn output_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<Vec<f64>> {
        let rows = 2 * self.model.info.outputs.len();
        let mut out = vec![0.0; rows * 2 * N];
        (self.model.output_jacobian)(&self.pre, &arr(q), &arr(v), &slots(u), &mut out);
        split(&out, 2 * N)
    }
    fn output_parameter_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Option<Vec<Vec<f64>>> {
        self.model.info.sensitivities.then(|| {
            let (rows, np) = (
                2 * self.model.info.outputs.len(),
                self.model.info.parameters.len(),
            );
            let mut out = vec![0.0; rows * np];
            (self.model.output_parameter_jacobian)(
                &self.pre,
                &arr(q),
                &arr(v),
                &slots(u),
                &mut out,
            );
            split(&out, np)
        })
    }
    fn observed(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.model.info.observed.len()];
        (self.model.observed)(&self.pre, &arr(q), &arr(v), &slots(u), &mut out);
        out
    }
    fn observed_rates(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.model.info.observed.len()];
        (self.model.observed_rates)(&self.pre, &arr(q), &arr(v), &slots(u), &arr(a), &mut out);
        out
    }
    fn accelerated(&self, q: &[f64], v: &[f64], u: &[f64], a: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.model.info.accelerated.len()];
        (self.model.accelerated)(&self.pre, &arr(q), &arr(v), &slots(u), &arr(a), &mut out);
        out
    }
    fn observed_jacobian(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<Vec<f64>> {
        let mut out = vec![0.0; self.model.info.observed.len() * 2 * N];
        (self.model.observed_jacobian)(&self.pre, &arr(q), &arr(v), &slots(u), &mut out);
        split(&out, 2 * N)
    }
    fn observed_parameter_jacobian(
        &self,
        q: &[f64],
        v: &[f64],
        u: &[f64],
    ) -> Option<Vec<Vec<f64>>> {
        self.model.info.sensitivities.then(|| {
            let (rows, np) = (
                self.model.info.observed.len(),
                self.model.info.parameters.len(),
            );
            let mut out = vec![0.0; rows * np];
            (self.model.observed_parameter_jacobian)(
                &self.pre,
                &arr(q),
                &arr(v),
                &slots(u),
                &mut out,
            );
            split(&out, np)
        })
    }
}

/// The equations of the model called `name` at the parameters `p` (in the model's order).
pub fn equations(name: &str, p: &[f64]) -> Result<Box<dyn Equations>, Error> {
    struct Make<'a>(&'a [f64]);
    impl Visitor for Make<'_> {
        type Output = Box<dyn Equations>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            Box::new(Erased {
                pre: (model.prepare)(self.0),
                model,
            })
        }
    }
    let info = registry::info(name)?;
    if p.len() != info.parameters.len() {
        return Err(Error::usage(
            "model",
            format!(
                "{name} takes {} parameters, not {}",
                info.parameters.len(),
                p.len()
            ),
        ));
    }
    registry::visit(name, Make(p))
}
