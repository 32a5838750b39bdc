//! What every explicit Runge–Kutta method here shares: tolerances, an accepted step with its
//! dense output, counters, the error norm and the starting step, and [`Integrator`], which
//! runs the method chosen by name ([`Method`]) behind one interface.
//!
//! Follows Hairer, Nørsett & Wanner, *Solving ODEs I*, and their DOPRI5 and DOP853 codes.

use super::dop853::Dop853;
use super::dopri5::{self, Dopri5};
use super::vector::Vector;
use crate::error::Failure;

/// Tolerances and limits of an integration.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step (in the integration variable).
    pub max_step: f64,
    /// Most steps before giving up.
    pub max_steps: usize,
}

impl std::default::Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-10,
            atol: 1e-12,
            max_step: f64::INFINITY,
            max_steps: 200_000,
        }
    }
}

/// The Runge–Kutta method of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Dormand–Prince 5(4), 7 stages (6 new per step), fourth-order dense output.
    Dopri5,
    /// Dormand–Prince 8(5,3), 12 stages per step and 3 more for its seventh-order dense
    /// output: fewer, longer steps at tight tolerances.
    #[default]
    Dop853,
}

impl Method {
    /// Every method, by its name.
    pub const ALL: [(&'static str, Method); 2] =
        [("dopri5", Method::Dopri5), ("dop853", Method::Dop853)];

    /// The method's name.
    pub fn name(self) -> &'static str {
        Method::ALL.iter().find(|(_, m)| *m == self).unwrap().0
    }
}

impl std::str::FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Method::ALL
            .iter()
            .find(|(name, _)| name.eq_ignore_ascii_case(s))
            .map(|(_, m)| *m)
            .ok_or_else(|| {
                let names: Vec<_> = Method::ALL.iter().map(|(n, _)| *n).collect();
                format!("unknown method {s:?}: one of {}", names.join(", "))
            })
    }
}

/// Why a step could not be taken, and where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepError {
    /// Why.
    pub failure: Failure,
    /// The position reached.
    pub x: f64,
    /// The last step size tried.
    pub h: f64,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self.failure {
            Failure::StepSizeUnderflow => write!(
                f,
                "the step size fell to {:e}, below what floating point resolves: the equations are singular or too stiff here",
                self.h
            ),
            Failure::TooManySteps => write!(f, "the step limit was reached"),
            Failure::NonFinite => write!(f, "the state or its derivative became non-finite"),
            Failure::SingularMassMatrix => write!(f, "the mass matrix is not positive definite"),
            Failure::TooManyContactChanges => write!(f, "too many contact changes"),
            Failure::Stalled => write!(f, "the mode changed again and again at one instant"),
        }
    }
}

/// The continuous extension of a step: y(x0 + θh) = y0 + θ(r0 + (1−θ)(r1 + θ(r2 + (1−θ)(r3 …))))
/// in both methods, with 4 terms (DOPRI5) or 7 (DOP853).
#[derive(Clone, Copy, Debug)]
pub enum Dense<Y: Vector> {
    /// DOPRI5's, with its stage derivatives k1 … k6 (y1 = y0 + h Σ b_i k_i), which the
    /// sensitivities differentiate.
    Dopri5 { k: [Y; 6], r: [Y; 4] },
    /// DOP853's.
    Dop853 { r: [Y; 7] },
    /// DOP853's, not computed yet: [`Integrator::densify`] completes it.
    Pending,
}

/// One accepted step with its dense output.
#[derive(Clone, Copy, Debug)]
pub struct Step<Y: Vector> {
    /// Start of the step.
    pub x0: f64,
    /// End of the step.
    pub x1: f64,
    /// State at the start.
    pub y0: Y,
    /// State at the end.
    pub y1: Y,
    /// The derivative at the start.
    pub f0: Y,
    /// The derivative at the end (the next step's first stage).
    pub f1: Y,
    /// The continuous extension.
    pub dense: Dense<Y>,
}

impl<Y: Vector> Step<Y> {
    /// The state at x inside the step.
    #[inline]
    pub fn at(&self, x: f64) -> Y {
        if x == self.x1 {
            return self.y1;
        }
        if x == self.x0 {
            return self.y0;
        }
        let h = self.x1 - self.x0;
        let theta = if h == 0.0 { 1.0 } else { (x - self.x0) / h };
        let r = self.extension();
        // Horner from the innermost term out, the factor alternating θ, 1 − θ.
        let n = r.len();
        let mut acc = r[n - 1];
        for i in (0..n - 1).rev() {
            let factor = if (i + 1) % 2 == 1 { 1.0 - theta } else { theta };
            acc = r[i] + acc * factor;
        }
        self.y0 + acc * theta
    }

    /// The derivative of the continuous extension at x inside the step: dy/dx of [`Step::at`]
    /// (f0 and f1 at the ends, where both methods' extensions match the derivatives).
    #[inline]
    pub fn rate_at(&self, x: f64) -> Y {
        if x == self.x1 {
            return self.f1;
        }
        if x == self.x0 {
            return self.f0;
        }
        let h = self.x1 - self.x0;
        let theta = (x - self.x0) / h;
        let r = self.extension();
        // y = y0 + θ P(θ); Horner for P and P′ together, the factor alternating θ, 1 − θ
        // (their derivatives +1, −1).
        let n = r.len();
        let (mut p, mut dp) = (r[n - 1], r[n - 1] * 0.0);
        for i in (0..n - 1).rev() {
            let (factor, slope) = if (i + 1) % 2 == 1 {
                (1.0 - theta, -1.0)
            } else {
                (theta, 1.0)
            };
            dp = p * slope + dp * factor;
            p = r[i] + p * factor;
        }
        (p + dp * theta) * (1.0 / h)
    }

    /// The continuous extension's terms r0, r1, ….
    ///
    /// # Panics
    /// If it was not computed (a DOP853 step not densified).
    fn extension(&self) -> &[Y] {
        match &self.dense {
            Dense::Dopri5 { r, .. } => r,
            Dense::Dop853 { r } => r,
            Dense::Pending => panic!("the step's continuous extension was not computed"),
        }
    }

    /// The stage derivatives of a DOPRI5 step.
    pub fn dopri5_stages(&self) -> Option<&[Y; 6]> {
        match &self.dense {
            Dense::Dopri5 { k, .. } => Some(k),
            Dense::Dop853 { .. } | Dense::Pending => None,
        }
    }
}

/// Counters of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Counters {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

impl std::ops::AddAssign for Counters {
    fn add_assign(&mut self, o: Counters) {
        self.accepted += o.accepted;
        self.rejected += o.rejected;
        self.evaluations += o.evaluations;
    }
}

/// The root-mean-square of v scaled by atol + rtol·max(|a_i|, |b_i|), Hairer's error norm.
#[inline]
pub fn scaled_rms<Y: Vector>(opts: &Options, v: &Y, a: &Y, b: &Y) -> f64 {
    let mut sum = 0.0;
    for i in 0..Y::DIM {
        let scale = opts.atol + opts.rtol * a.get(i).abs().max(b.get(i).abs());
        let r = v.get(i) / scale;
        sum += r * r;
    }
    (sum / Y::DIM as f64).sqrt()
}

/// Hairer's starting step for a method of order `order`, from (x, y) with y' = k1; counts
/// its one evaluation.
pub fn initial_step<Y: Vector>(
    f: &mut impl FnMut(f64, &Y) -> Y,
    (x, y, k1): (f64, &Y, &Y),
    x_end: f64,
    opts: &Options,
    order: i32,
    counters: &mut Counters,
) -> f64 {
    let span = (x_end - x).abs().max(f64::MIN_POSITIVE);
    let d0 = scaled_rms(opts, y, y, y);
    let d1 = scaled_rms(opts, k1, y, y);
    let mut h = if d0 < 1e-10 || d1 < 1e-10 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h = h.min(opts.max_step).min(span);
    let k2 = f(x + h, &(*y + *k1 * h));
    counters.evaluations += 1;
    let d2 = scaled_rms(opts, &(k2 - *k1), y, y) / h;
    let dm = d1.max(d2);
    let h1 = if dm <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / dm).powf(1.0 / order as f64)
    };
    (100.0 * h).min(h1).min(opts.max_step).min(span)
}

/// f(x0, y0), refused when not finite.
pub fn first_derivative<Y: Vector>(
    f: &mut impl FnMut(f64, &Y) -> Y,
    x0: f64,
    y0: &Y,
) -> Result<Y, StepError> {
    let k1 = f(x0, y0);
    if !k1.is_finite() {
        return Err(StepError {
            failure: Failure::NonFinite,
            x: x0,
            h: 0.0,
        });
    }
    Ok(k1)
}

/// The size of the next trial step from x, with `h` proposed, and whether it is the last:
/// at most `max_step`, stretched to `x_end` rather than leave a sliver of a step behind;
/// refused past the step limit or below what floating point resolves.
pub fn trial_step(
    x: f64,
    h: f64,
    x_end: f64,
    opts: &Options,
    counters: &Counters,
) -> Result<(f64, bool), StepError> {
    let fail = |failure, h| Err(StepError { failure, x, h });
    if counters.accepted + counters.rejected >= opts.max_steps {
        return fail(Failure::TooManySteps, h);
    }
    let mut h = h.min(opts.max_step);
    let last = x_end - (x + h) <= 100.0 * f64::EPSILON * x_end.abs().max(1.0);
    if last {
        h = x_end - x;
    }
    if !resolvable(x, h) {
        return fail(Failure::StepSizeUnderflow, h);
    }
    Ok((h, last))
}

/// Whether a step h from x is more than floating point's resolution there.
fn resolvable(x: f64, h: f64) -> bool {
    h.abs() > 10.0 * f64::EPSILON * x.abs().max(1e-300)
}

/// After a trial from x of size `tried` that went non-finite, the next is a tenth of it
/// (`shrunk`); refused once that can no longer be resolved.
pub fn after_non_finite(x: f64, tried: f64, shrunk: f64) -> Result<(), StepError> {
    if resolvable(x, shrunk) {
        Ok(())
    } else {
        Err(StepError {
            failure: Failure::NonFinite,
            x,
            h: tried,
        })
    }
}

/// The method chosen at run time, behind one interface.
pub enum Integrator<Y: Vector, F: FnMut(f64, &Y) -> Y> {
    Dopri5(Dopri5<Y, F>),
    Dop853(Dop853<Y, F>),
}

impl<Y: Vector, F: FnMut(f64, &Y) -> Y> Integrator<Y, F> {
    /// Start at (x0, y0); `x_end` only sets the direction and scale of the first step.
    pub fn new(
        method: Method,
        f: F,
        x0: f64,
        y0: Y,
        x_end: f64,
        opts: Options,
    ) -> Result<Self, StepError> {
        Ok(match method {
            Method::Dopri5 => Integrator::Dopri5(Dopri5::new(f, x0, y0, x_end, opts)?),
            Method::Dop853 => Integrator::Dop853(Dop853::new(f, x0, y0, x_end, opts)?),
        })
    }

    /// Take one accepted step, not beyond `x_end`.
    #[inline]
    pub fn step(&mut self, x_end: f64) -> Result<Step<Y>, StepError> {
        match self {
            Integrator::Dopri5(i) => i.step(x_end),
            Integrator::Dop853(i) => i.step(x_end),
        }
    }

    /// The current position.
    pub fn x(&self) -> f64 {
        match self {
            Integrator::Dopri5(i) => i.x(),
            Integrator::Dop853(i) => i.x(),
        }
    }

    /// The step size it will try next.
    pub fn h(&self) -> f64 {
        match self {
            Integrator::Dopri5(i) => i.h(),
            Integrator::Dop853(i) => i.h(),
        }
    }

    /// Work done so far.
    pub fn counters(&self) -> Counters {
        match self {
            Integrator::Dopri5(i) => i.counters,
            Integrator::Dop853(i) => i.counters,
        }
    }

    /// Complete the continuous extension of the step just taken, if it lacks one.
    pub fn densify(&mut self, step: &mut Step<Y>) {
        if let Integrator::Dop853(i) = self {
            i.densify(step);
        }
    }

    /// f(x, y), counted.
    pub fn rate(&mut self, x: f64, y: &Y) -> Y {
        match self {
            Integrator::Dopri5(i) => {
                i.counters.evaluations += 1;
                (i.rhs())(x, y)
            }
            Integrator::Dop853(i) => {
                i.counters.evaluations += 1;
                (i.rhs())(x, y)
            }
        }
    }

    /// The state at `step.x0 + h` by one step of the method from the start of `step`, without
    /// error control (to land exactly on an event), with DOPRI5's stages for the sensitivities.
    pub fn exact_step(&mut self, step: &Step<Y>, h: f64) -> (Y, Option<[Y; 6]>) {
        match self {
            Integrator::Dopri5(i) => {
                i.counters.evaluations += 5;
                let (y, k) = dopri5::exact_step(i.rhs(), step.x0, &step.y0, &step.f0, h);
                (y, Some(k))
            }
            Integrator::Dop853(i) => (i.exact_step(step.x0, &step.y0, &step.f0, h), None),
        }
    }
}
