//! Locating where a function of the state changes sign inside a step, on its dense output:
//! one root finder for every event (the Illinois variant of regula falsi, bracketing).

use super::integrator::Step;
use super::vector::Vector;

/// The x in [step.x0, end] where g changes sign, to within `tol`; `g0` and `g_end` are g at
/// the ends (of opposite signs or zero). Returns the end on which g has its new sign.
pub fn locate<Y: Vector>(
    step: &Step<Y>,
    g: impl Fn(f64, &Y) -> f64,
    g0: f64,
    (end, g_end): (f64, f64),
    tol: f64,
) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (step.x0, end, g0, g_end);
    if fa == 0.0 {
        return a;
    }
    let mut side = 0i8;
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let mut x = (a * fb - b * fa) / (fb - fa);
        if !x.is_finite() || x <= a.min(b) || x >= a.max(b) {
            x = 0.5 * (a + b);
        }
        let fx = g(x, &step.at(x));
        if fx == 0.0 {
            return x;
        }
        if (fx < 0.0) == (fb < 0.0) {
            b = x;
            fb = fx;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = x;
            fa = fx;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    b
}

/// Which crossings of zero count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// From negative to non-negative.
    Rising,
    /// From non-negative to negative.
    Falling,
    /// Either way.
    Either,
}

impl Direction {
    /// Whether g going from `g0` to `g1` is a crossing in this direction.
    pub fn crosses(self, g0: f64, g1: f64) -> bool {
        let rising = g0 < 0.0 && g1 >= 0.0;
        let falling = g0 >= 0.0 && g1 < 0.0;
        match self {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Either => rising || falling,
        }
    }
}
