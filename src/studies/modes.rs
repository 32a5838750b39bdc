//! Small motions about a static state: the launcher linearised with the rocket held at a
//! point of its travel (the travel is then no coordinate of the linear system).
//!
//!   M δq̈ + C δq̇ + K δq = B_u δu,   M, K = ∂²V/∂q², C = ∂²D/∂q̇² at the static state,
//!
//! all from the derived functions. Natural frequencies and mass-normalised shapes solve
//! K φ = ω² M φ (Cholesky of M, then a symmetric eigenproblem). The damped system's modes
//! are the eigenvalues λ of the first-order system, listed as they are (damping can lock a
//! support and leave modes that no undamped one resembles): a complex pair oscillates at
//! Im λ / 2π with ζ = −Re λ / |λ|; real roots do not oscillate, and two of them whose motion
//! sits in the same coordinate are an overdamped pair, ζ = (r1 + r2) / (2 √(r1 r2)) > 1. Each
//! is named by the coordinate holding most of its eigenvector's kinetic energy. The
//! first-order system is also exported as a state-space form
//! (A, B, C, D) with the thrust as input and the support compressions and the ramp-tip
//! deflection as outputs, for control tools.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::case::{Case, ModelCase};
use crate::error::Error;
use crate::launch::rest::{rest_inputs, static_state_at};
use crate::model::{registry, Functions, ModelInfo, Visitor};
use crate::numerics::linalg::generalized_eigen;

/// The natural modes at one static state.
#[derive(Clone, Debug, Serialize)]
pub struct Modes {
    /// The model.
    pub model: String,
    /// Where the rocket is held along the ramp [m], for a model with a rocket.
    pub at_travel_m: Option<f64>,
    /// The static state: every coordinate of the model, by key with its unit.
    pub static_state: Vec<(String, f64)>,
    /// The coordinates of the linear system (the model's, less the travel).
    pub coordinates: Vec<String>,
    /// Natural frequencies [Hz], ascending.
    pub frequencies_hz: Vec<f64>,
    /// The damped system's modes, oscillating ones by frequency then the others by decay
    /// rate; empty for a model without damping (its modes are the undamped ones).
    pub damped_modes: Vec<DampedMode>,
    /// Each mode's shape over `coordinates`, mass-normalised (φᵀ M φ = 1), its dominant
    /// entry positive.
    pub modes: Vec<Vec<f64>>,
    /// Each mode's dominant coordinate: the largest share φ_i (M φ)_i of its kinetic energy
    /// (shares that sum to 1, coupling included: amplitudes moving against each other do not
    /// count twice).
    pub dominant: Vec<String>,
}

impl Modes {
    /// The periods of the launcher's oscillations [s]: the damped system's oscillating modes
    /// where it has damping (an overdamped mode has none), else the natural modes'.
    pub fn periods_s(&self) -> Vec<f64> {
        if self.damped_modes.is_empty() {
            return self.frequencies_hz.iter().map(|f| 1.0 / f).collect();
        }
        self.damped_modes
            .iter()
            .filter(|d| d.kind == "oscillating")
            .map(|d| 1.0 / d.damped_frequency_hz)
            .collect()
    }
}

/// A mode of the damped system.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DampedMode {
    /// `oscillating` (a complex pair), `overdamped` (two real roots in one coordinate) or
    /// `decaying` (a real root alone).
    pub kind: &'static str,
    /// The frequency of the oscillation, Im λ / 2π [Hz] (0 when it does not oscillate).
    pub damped_frequency_hz: f64,
    /// |λ| / 2π, or √(r1 r2) / 2π for an overdamped pair [Hz] (null for a root alone).
    pub natural_frequency_hz: Option<f64>,
    /// ζ (above 1 for an overdamped pair; null for a root alone).
    pub damping_ratio: Option<f64>,
    /// The decay rates of its real roots [1/s], slowest first (−Re λ for a pair).
    pub decay_rates_per_s: Vec<f64>,
    /// The coordinate holding most of its kinetic energy.
    pub dominant: String,
}

/// The linear system in state-space form: ẋ = A x + B u, y = C x + D u, about the static
/// state (x = (δq, δq̇) over the linear system's coordinates, y the outputs' changes).
#[derive(Clone, Debug, Serialize)]
pub struct StateSpace {
    /// The states: each coordinate, then each rate (`d` + key).
    pub states: Vec<String>,
    /// The inputs (`thrust_n`, where the model has a thrust).
    pub inputs: Vec<String>,
    /// The outputs, by the model's output keys.
    pub outputs: Vec<String>,
    /// The outputs' values at the static state (y is their change from these).
    pub output_values: Vec<f64>,
    /// Row-major matrices.
    pub a: Vec<Vec<f64>>,
    /// Input matrix.
    pub b: Vec<Vec<f64>>,
    /// Output matrix.
    pub c: Vec<Vec<f64>>,
    /// Feedthrough matrix.
    pub d: Vec<Vec<f64>>,
}

/// A linearisation: the modes and the state-space form.
#[derive(Clone, Debug, Serialize)]
pub struct Linearisation {
    /// The natural modes.
    pub modes: Modes,
    /// The state-space form.
    pub state_space: StateSpace,
}

/// The outputs the state-space form observes: the support compressions and the tip.
fn observed(info: &ModelInfo) -> Vec<usize> {
    info.outputs
        .iter()
        .enumerate()
        .filter(|(_, o)| o.key.starts_with("ground_compression_") || o.key == "tip_deflection")
        .map(|(i, _)| i)
        .collect()
}

/// Check a travel against the model and the ramp: (travel index, value) or none.
fn held_at(
    info: &ModelInfo,
    mc: &ModelCase,
    at_travel: Option<f64>,
) -> Result<Option<(usize, f64)>, Error> {
    let travel = info.coordinate("xi2");
    match (travel, at_travel) {
        (None, Some(_)) => Err(Error::usage(
            "at_travel",
            format!(
                "`at_travel`: model {} has no rocket travel (xi2) to hold",
                info.name
            ),
        )),
        (None, None) => Ok(None),
        (Some(t), x) => {
            let x = x.unwrap_or(0.0);
            let length = mc.resolved.get("ramp_length").unwrap_or(f64::INFINITY);
            if !x.is_finite() || !(0.0..=length).contains(&x) {
                return Err(Error::usage(
                    "at_travel",
                    format!("`at_travel`: {x} m is off the ramp [0, ramp_length = {length} m]"),
                ));
            }
            Ok(Some((t, x)))
        }
    }
}

/// Linearise a model about its static state with the rocket held at `at_travel`.
pub fn linearise_model<const N: usize>(
    model: &Functions<N>,
    mc: &ModelCase,
    at_travel: Option<f64>,
) -> Result<Linearisation, Error> {
    let info = model.info;
    let held = held_at(info, mc, at_travel)?;
    let pre = (model.prepare)(&mc.resolved.parameters);
    let q = static_state_at(model, &pre, held).map_err(|reason| Error::Implausible {
        reason,
        keys: vec![],
    })?;
    let u = rest_inputs(info);
    let v = [0.0; N];
    let (mass, _) = (model.dynamics)(&pre, &q, &v, &u);
    let stiffness = (model.stiffness)(&pre, &q, &v, &u);
    let damping = (model.damping)(&pre, &q, &v, &u);
    let keep: Vec<usize> = (0..N).filter(|&i| Some(i) != held.map(|h| h.0)).collect();
    let n = keep.len();
    if n == 0 {
        return Err(Error::usage(
            "model",
            format!(
                "model {} has no vibration modes: its only coordinate is the rocket's travel, which is held; use `model` paper or complete",
                info.name
            ),
        ));
    }
    let sub = |m: &[[f64; N]; N]| DMatrix::from_fn(n, n, |i, j| m[keep[i]][keep[j]]);
    let (m, k, c) = (sub(&mass), sub(&stiffness), sub(&damping));
    let k = (&k + k.transpose()) * 0.5;
    let not_definite = || Error::Implausible {
        reason: "the mass matrix at the static state is not positive definite".into(),
        keys: vec![],
    };
    let pairs = generalized_eigen(&k, &m).ok_or_else(not_definite)?;
    let names: Vec<String> = keep
        .iter()
        .map(|&i| info.coordinates[i].key.to_string())
        .collect();
    let mut frequencies = vec![];
    let mut shapes = vec![];
    let mut dominant = vec![];
    for (omega2, mut phi) in pairs {
        if omega2 <= 0.0 {
            return Err(Error::Implausible {
                reason: format!(
                    "the static state is not stable: a mode has ω² = {omega2:.4e} 1/s² ≤ 0"
                ),
                keys: vec![],
            });
        }
        frequencies.push(omega2.sqrt() / (2.0 * std::f64::consts::PI));
        let m_phi = &m * &phi;
        let share = |i: usize| phi[i] * m_phi[i];
        let top = (0..n)
            .max_by(|&a, &b| share(a).total_cmp(&share(b)))
            .unwrap_or(0);
        if phi[top] < 0.0 {
            phi = -phi;
        }
        dominant.push(names[top].clone());
        shapes.push(phi.iter().copied().collect::<Vec<f64>>());
    }

    // The first-order system x = (δq, δq̇): ẋ = A x + B u.
    let m_inv = m.clone().cholesky().ok_or_else(not_definite)?.inverse();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * &k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * &c));
    let damped_modes = if c.iter().any(|x| *x != 0.0) {
        damped_modes(&a, &m, &names)
    } else {
        vec![]
    };
    let thrust = info.input("thrust");
    let mut b = DMatrix::zeros(2 * n, usize::from(thrust.is_some()));
    if let Some(t) = thrust {
        // ∂r/∂u = ∂f/∂u: the thrust's generalised forces. A model without derived input
        // Jacobians: the difference at unit thrust, exact as forces are linear in it.
        let force: Vec<f64> = if info.sensitivities {
            let mut du = vec![0.0; N * info.inputs.len()];
            (model.input_jacobian)(&pre, &q, &v, &u, &[0.0; N], &mut du);
            (0..N).map(|i| du[i * info.inputs.len() + t]).collect()
        } else {
            let mut pushed = u;
            pushed[t] += 1.0;
            let (_, f0) = (model.dynamics)(&pre, &q, &v, &u);
            let (_, f1) = (model.dynamics)(&pre, &q, &v, &pushed);
            (0..N).map(|i| f1[i] - f0[i]).collect()
        };
        let force = DVector::from_fn(n, |i, _| force[keep[i]]);
        b.view_mut((n, 0), (n, 1)).copy_from(&(&m_inv * force));
    }
    let rows = observed(info);
    let n_out = info.outputs.len();
    let mut jac = vec![0.0; 2 * n_out * 2 * N];
    (model.output_jacobian)(&pre, &q, &v, &u, &mut jac);
    let cols = 2 * N;
    let c_out: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| {
            let by_q = keep.iter().map(|&j| jac[r * cols + j]);
            let by_v = keep.iter().map(|&j| jac[r * cols + N + j]);
            by_q.chain(by_v).collect()
        })
        .collect();
    let mut at_rest = vec![0.0; 2 * n_out];
    (model.outputs)(&pre, &q, &v, &u, &mut at_rest);
    // The outputs are functions of the state: the feedthrough of the thrust is their
    // difference at unit thrust (zero for the launcher models, stated rather than assumed).
    let d_out: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| {
            thrust
                .map(|t| {
                    let mut pushed = u;
                    pushed[t] += 1.0;
                    let mut o = vec![0.0; 2 * n_out];
                    (model.outputs)(&pre, &q, &v, &pushed, &mut o);
                    o[r] - at_rest[r]
                })
                .into_iter()
                .collect()
        })
        .collect();
    let rows_of = |x: &DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..x.nrows())
            .map(|i| x.row(i).iter().copied().collect())
            .collect()
    };
    let state_space = StateSpace {
        states: names
            .iter()
            .cloned()
            .chain(names.iter().map(|k| format!("d{k}")))
            .collect(),
        inputs: thrust.map(|_| "thrust_n".to_string()).into_iter().collect(),
        outputs: rows
            .iter()
            .map(|&r| info.outputs[r].key.to_string())
            .collect(),
        output_values: rows.iter().map(|&r| at_rest[r]).collect(),
        a: rows_of(&a),
        b: rows_of(&b),
        c: c_out,
        d: d_out,
    };
    let modes = Modes {
        model: info.name.to_string(),
        at_travel_m: held.map(|h| h.1),
        static_state: info
            .coordinates
            .iter()
            .zip(&q)
            .map(|(c, x)| (format!("{}_{}", c.key, c.unit), *x))
            .collect(),
        coordinates: names,
        frequencies_hz: frequencies,
        damped_modes,
        modes: shapes,
        dominant,
    };
    Ok(Linearisation { modes, state_space })
}

/// The damped system's modes from the first-order system `a` (over the coordinates `names`,
/// mass matrix `m`).
fn damped_modes(a: &DMatrix<f64>, m: &DMatrix<f64>, names: &[String]) -> Vec<DampedMode> {
    use nalgebra::Complex;
    let n = names.len();
    let roots: Vec<Complex<f64>> = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im >= -1e-9 * l.norm())
        .map(|&l| {
            if l.im.abs() <= 1e-9 * l.norm() {
                Complex::new(l.re, 0.0)
            } else {
                l
            }
        })
        .collect();
    let ac = a.map(|x| Complex::new(x, 0.0));
    let mc = m.map(|x| Complex::new(x, 0.0));
    // The coordinate holding most of a root's kinetic energy: its eigenvector (by inverse
    // iteration just off the root), shares Re(x̄_i (M x)_i).
    let dominant = |l: Complex<f64>| -> String {
        let off = 1e-9 * l.norm().max(1.0);
        let lu = (&ac - DMatrix::identity(2 * n, 2 * n) * (l + Complex::new(off, off))).lu();
        let mut v = DVector::from_element(2 * n, Complex::new(1.0, 0.0));
        for _ in 0..3 {
            let Some(w) = lu.solve(&v) else { break };
            v = w.unscale(w.norm());
        }
        let x = v.rows(0, n).into_owned();
        let mx = &mc * &x;
        let share = |i: usize| (x[i].conj() * mx[i]).re;
        let top = (0..n)
            .max_by(|&p, &q| share(p).total_cmp(&share(q)))
            .unwrap_or(0);
        names[top].clone()
    };
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut out = vec![];
    let mut real: Vec<(f64, String)> = vec![];
    for &l in &roots {
        if l.im != 0.0 {
            out.push(DampedMode {
                kind: "oscillating",
                damped_frequency_hz: l.im / two_pi,
                natural_frequency_hz: Some(l.norm() / two_pi),
                damping_ratio: Some(-l.re / l.norm()),
                decay_rates_per_s: vec![-l.re],
                dominant: dominant(l),
            });
        } else {
            real.push((-l.re, dominant(l)));
        }
    }
    out.sort_by(|x, y| x.damped_frequency_hz.total_cmp(&y.damped_frequency_hz));
    // Real roots in the same coordinate pair up, slowest first.
    real.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut decaying = vec![];
    while !real.is_empty() {
        let (r1, key) = real.remove(0);
        let partner = real.iter().position(|(_, k)| *k == key);
        decaying.push(match partner.map(|p| real.remove(p)) {
            Some((r2, _)) => DampedMode {
                kind: "overdamped",
                damped_frequency_hz: 0.0,
                natural_frequency_hz: Some((r1 * r2).sqrt() / two_pi),
                damping_ratio: Some((r1 + r2) / (2.0 * (r1 * r2).sqrt())),
                decay_rates_per_s: vec![r1, r2],
                dominant: key,
            },
            None => DampedMode {
                kind: "decaying",
                damped_frequency_hz: 0.0,
                natural_frequency_hz: None,
                damping_ratio: None,
                decay_rates_per_s: vec![r1],
                dominant: key,
            },
        });
    }
    out.extend(decaying);
    out
}

/// Linearise a case's launcher with a model, the rocket held at `at_travel` (default 0).
pub fn linearise(
    case: &Case,
    model: &'static ModelInfo,
    at_travel: Option<f64>,
) -> Result<Linearisation, Error> {
    let mc = case.for_model(model)?;
    let mut out = linearise_at(&mc, model, &[at_travel])?;
    Ok(out.remove(0))
}

/// Linearisations of a resolved case at each of several travels, in one dispatch.
fn linearise_at(
    mc: &ModelCase,
    model: &'static ModelInfo,
    travels: &[Option<f64>],
) -> Result<Vec<Linearisation>, Error> {
    struct Run<'a> {
        mc: &'a ModelCase,
        travels: &'a [Option<f64>],
    }
    impl Visitor for Run<'_> {
        type Output = Result<Vec<Linearisation>, Error>;
        fn visit<const N: usize>(self, model: Functions<N>) -> Self::Output {
            self.travels
                .iter()
                .map(|&at| linearise_model(&model, self.mc, at))
                .collect()
        }
    }
    registry::visit(model.name, Run { mc, travels })?
}

/// The natural frequencies with the rocket frozen at `points` positions evenly along the
/// ramp (0 to its length): (travel [m], frequencies [Hz]) per position.
pub fn travel_scan(
    case: &Case,
    model: &'static ModelInfo,
    points: usize,
) -> Result<Vec<(f64, Vec<f64>)>, Error> {
    if points < 2 {
        return Err(Error::usage(
            "travel_scan",
            format!("`travel_scan`: {points} positions; give at least 2 (both ends of the ramp)"),
        ));
    }
    if model.coordinate("xi2").is_none() {
        return Err(Error::usage(
            "travel_scan",
            format!("`travel_scan`: model {} has no rocket travel", model.name),
        ));
    }
    let mc = case.for_model(model)?;
    let length = mc.resolved.get("ramp_length").ok_or_else(|| {
        Error::usage(
            "travel_scan",
            format!("`travel_scan`: model {} has no ramp_length", model.name),
        )
    })?;
    let travels: Vec<f64> = (0..points)
        .map(|i| length * i as f64 / (points - 1) as f64)
        .collect();
    let at: Vec<Option<f64>> = travels.iter().map(|&x| Some(x)).collect();
    let lins = linearise_at(&mc, model, &at)?;
    Ok(travels
        .into_iter()
        .zip(lins)
        .map(|(x, l)| (x, l.modes.frequencies_hz))
        .collect())
}
