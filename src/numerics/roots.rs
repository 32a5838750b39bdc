//! A root of a continuous function in a bracket, by Brent's method (bisection made safe,
//! with secant and inverse quadratic steps when they are better), for functions that are
//! expensive to evaluate and may fail.

/// Where the root is, and how many evaluations it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// The root.
    pub x: f64,
    /// The function there.
    pub fx: f64,
    /// Evaluations spent.
    pub evaluations: usize,
}

/// The root of `f` in [a, b], where f(a) = fa and f(b) = fb have opposite signs, to within
/// `xtol`. An evaluation that fails ends the search with its error.
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    xtol: f64,
    max_evaluations: usize,
) -> Result<Root, E> {
    debug_assert!(fa * fb <= 0.0, "the bracket must change sign");
    let mut evaluations = 0;
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    loop {
        if fb * fc > 0.0 {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 || evaluations >= max_evaluations {
            return Ok(Root {
                x: b,
                fx: fb,
                evaluations,
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Interpolate: secant with two points, inverse quadratic with three.
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
        evaluations += 1;
    }
}
