//! Dormand–Prince 5(4) with PI step control and Hairer's continuous extension, on any
//! fixed-size state (no allocation per step); and the internal differentiation of its steps.
//!
//! Follows Hairer, Nørsett & Wanner, *Solving ODEs I*, and their DOPRI5 code.

use super::integrator::{
    after_non_finite, first_derivative, initial_step, scaled_rms, trial_step, Counters, Dense,
    Options, Step, StepError,
};
use super::vector::Vector;

// Dormand–Prince coefficients.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The Dormand–Prince tableau: the nodes c_i and the rows a_ij of the six stages, the last
/// row being the weights b_j of the fifth-order solution.
pub const NODES: [f64; 6] = [0.0, C2, C3, C4, C5, 1.0];
/// See [`NODES`]: row i holds a_ij for j < i; row 6 the weights b.
pub const COEFFICIENTS: [[f64; 6]; 7] = [
    [0.0; 6],
    [A21, 0.0, 0.0, 0.0, 0.0, 0.0],
    [A31, A32, 0.0, 0.0, 0.0, 0.0],
    [A41, A42, A43, 0.0, 0.0, 0.0],
    [A51, A52, A53, A54, 0.0, 0.0],
    [A61, A62, A63, A64, A65, 0.0],
    [A71, 0.0, A73, A74, A75, A76],
];

/// The state at x0 + h of one Dormand–Prince step from (x0, y0) with f0 = f(x0, y0), without
/// error control: the fifth-order solution, used to land exactly on an event; with its stage
/// derivatives.
pub fn exact_step<Y: Vector>(
    f: &mut impl FnMut(f64, &Y) -> Y,
    x0: f64,
    y0: &Y,
    f0: &Y,
    h: f64,
) -> (Y, [Y; 6]) {
    let (y, k1) = (*y0, *f0);
    let k2 = f(x0 + C2 * h, &(y + k1 * (h * A21)));
    let k3 = f(x0 + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
    let k4 = f(x0 + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
    let k5 = f(
        x0 + C5 * h,
        &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
    );
    let k6 = f(
        x0 + h,
        &(y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h),
    );
    let y1 = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
    (y1, [k1, k2, k3, k4, k5, k6])
}

/// A Dormand–Prince integrator of y' = f(x, y).
pub struct Dopri5<Y: Vector, F: FnMut(f64, &Y) -> Y> {
    f: F,
    x: f64,
    y: Y,
    k1: Y,
    h: f64,
    fac_old: f64,
    opts: Options,
    /// Work done so far.
    pub counters: Counters,
}

impl<Y: Vector, F: FnMut(f64, &Y) -> Y> Dopri5<Y, F> {
    /// Start at (x0, y0); `x_end` only sets the direction and scale of the first step.
    pub fn new(mut f: F, x0: f64, y0: Y, x_end: f64, opts: Options) -> Result<Self, StepError> {
        let k1 = first_derivative(&mut f, x0, &y0)?;
        let mut s = Dopri5 {
            f,
            x: x0,
            y: y0,
            k1,
            h: 0.0,
            fac_old: 1e-4,
            opts,
            counters: Counters {
                evaluations: 1,
                ..Counters::default()
            },
        };
        s.h = initial_step(
            &mut s.f,
            (x0, &s.y, &s.k1),
            x_end,
            &s.opts,
            5,
            &mut s.counters,
        );
        Ok(s)
    }

    /// The current position.
    pub fn x(&self) -> f64 {
        self.x
    }

    /// The step size it will try next.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// The right-hand side, for exact steps to events.
    pub fn rhs(&mut self) -> &mut F {
        &mut self.f
    }

    /// Take one accepted step, not beyond `x_end`.
    pub fn step(&mut self, x_end: f64) -> Result<Step<Y>, StepError> {
        const SAFE: f64 = 0.9;
        const BETA: f64 = 0.04;
        const EXPO1: f64 = 0.2 - BETA * 0.75;
        loop {
            let (h, last) = trial_step(self.x, self.h, x_end, &self.opts, &self.counters)?;
            let (x, y, k1) = (self.x, self.y, self.k1);
            let f = &mut self.f;
            let k2 = f(x + C2 * h, &(y + k1 * (h * A21)));
            let k3 = f(x + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
            let k4 = f(x + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
            let k5 = f(
                x + C5 * h,
                &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
            );
            let y6 = y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h;
            let x_new = if last { x_end } else { x + h };
            let k6 = f(x_new, &y6);
            let y_new = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
            let k7 = f(x_new, &y_new);
            self.counters.evaluations += 6;
            let err_vec = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
            let err = scaled_rms(&self.opts, &err_vec, &y, &y_new);
            if !err.is_finite() || !y_new.is_finite() {
                // Non-finite trial: retry smaller; give up only when the step cannot shrink.
                self.counters.rejected += 1;
                self.h = h * 0.1;
                after_non_finite(x, h, self.h)?;
                continue;
            }
            let fac11 = err.powf(EXPO1);
            let fac = (fac11 / self.fac_old.powf(BETA) / SAFE).clamp(0.1, 5.0);
            let h_new = h / fac;
            if err <= 1.0 {
                self.fac_old = err.max(1e-4);
                self.counters.accepted += 1;
                let ydiff = y_new - y;
                let bspl = k1 * h - ydiff;
                let r = [
                    ydiff,
                    bspl,
                    ydiff - k7 * h - bspl,
                    (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h,
                ];
                let step = Step {
                    x0: x,
                    x1: x_new,
                    y0: y,
                    y1: y_new,
                    f0: k1,
                    f1: k7,
                    dense: Dense::Dopri5 {
                        k: [k1, k2, k3, k4, k5, k6],
                        r,
                    },
                };
                self.x = x_new;
                self.y = y_new;
                self.k1 = k7;
                self.h = h_new;
                return Ok(step);
            }
            self.counters.rejected += 1;
            self.h = h / (fac11 / SAFE).min(10.0);
        }
    }
}

/// Work space of [`tangent_step`], reused from step to step.
#[derive(Clone, Debug)]
pub struct TangentWork<Y> {
    dy: Vec<Y>,
    dk: [Vec<Y>; 6],
}

impl<Y> std::default::Default for TangentWork<Y> {
    fn default() -> Self {
        TangentWork {
            dy: vec![],
            dk: std::array::from_fn(|_| vec![]),
        }
    }
}

/// Internal differentiation of one Dormand–Prince step: the derivative of its end with
/// respect to parameters, the step size held, from the derivative at its start. It is the
/// same Runge–Kutta formula applied to the variational equation dS/dx = ∂f/∂y·S + ∂f/∂p along
/// the step's own stages, so it carries the step's own order and error.
///
/// `columns` holds dy/dp at x0 on entry and at x0 + h on return; `k` are the step's stage
/// derivatives; `stage(x, y, dy, dk)` sets each column of dk to ∂f/∂y(x, y)·dy + ∂f/∂p(x, y).
pub fn tangent_step<Y: Vector>(
    x0: f64,
    h: f64,
    y0: &Y,
    k: &[Y; 6],
    columns: &mut [Y],
    work: &mut TangentWork<Y>,
    mut stage: impl FnMut(f64, &Y, &[Y], &mut [Y]),
) {
    let n = columns.len();
    work.dy.resize(n, Y::zero());
    for d in &mut work.dk {
        d.resize(n, Y::zero());
    }
    for i in 0..6 {
        let a = &COEFFICIENTS[i];
        let mut y = *y0;
        for j in 0..i {
            if a[j] != 0.0 {
                y = y + k[j] * (h * a[j]);
            }
        }
        for c in 0..n {
            let mut d = columns[c];
            for j in 0..i {
                if a[j] != 0.0 {
                    d = d + work.dk[j][c] * (h * a[j]);
                }
            }
            work.dy[c] = d;
        }
        stage(x0 + NODES[i] * h, &y, &work.dy, &mut work.dk[i]);
    }
    let b = &COEFFICIENTS[6];
    for (c, column) in columns.iter_mut().enumerate() {
        let mut d = *column;
        for j in 0..6 {
            if b[j] != 0.0 {
                d = d + work.dk[j][c] * (h * b[j]);
            }
        }
        *column = d;
    }
}
