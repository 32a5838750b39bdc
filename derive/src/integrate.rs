//! Exact definite integration of piecewise polynomials in one variable with symbolic limits.
//!
//! The ramp integrals of an energy (an elastic line, an axial force along a beam) are
//! polynomials in the length coordinate whose coefficients hold coordinates and parameters;
//! a limit may itself be a coordinate. A shape function may also hold the positive part
//! p = (x − a)₊ of the coordinate past a point (a beam over a support). Since
//! (x − a)₊^k (x − a)^j = (x − a)₊^(k+j) for k ≥ 1, every term is a power of p or a plain
//! polynomial, and ∫ p^m dx = p^(m+1)/(m+1): expanding and integrating power by power is exact.

use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::symbol;

/// Highest power accepted; a model with a larger degree is almost certainly mis-stated.
const MAX_DEGREE: u32 = 40;

/// The positive part p = (x − offset)₊ inside an integrand, and its values at the limits.
pub struct PositivePart {
    /// The symbol standing for p in the integrand.
    pub symbol: Symbol,
    /// The point a past which p is positive.
    pub offset: Atom,
    /// (lower − a)₊, as the caller knows it (0 below the point).
    pub at_lower: Atom,
    /// (upper − a)₊.
    pub at_upper: Atom,
}

/// ∫_lower^upper integrand d(var), for an integrand polynomial in `var`.
pub fn integrate(
    integrand: &Atom,
    var: Symbol,
    lower: &Atom,
    upper: &Atom,
) -> Result<Atom, String> {
    let mut result = Atom::num(0);
    for (k, coefficient) in powers(&integrand.expand(), var)? {
        let next = Atom::num(k as i64 + 1);
        result += coefficient * (upper.pow(&next) - lower.pow(&next)) / next;
    }
    Ok(result.expand())
}

/// ∫_lower^upper integrand d(var), for an integrand polynomial in `var` and in the positive
/// part `p` of `var` past a point.
pub fn integrate_piecewise(
    integrand: &Atom,
    var: Symbol,
    lower: &Atom,
    upper: &Atom,
    p: &PositivePart,
) -> Result<Atom, String> {
    let x = Atom::var(var);
    // w = x − a, so that the coefficients of p^k become powers of p.
    let shift = symbol!("integrate_shift_w");
    let w = Atom::var(shift);
    let mut result = Atom::num(0);
    for (k, coefficient) in powers(&integrand.expand(), p.symbol)? {
        if k == 0 {
            result += integrate(&coefficient, var, lower, upper)?;
            continue;
        }
        let shifted = coefficient.replace(x.clone()).with(&w + &p.offset).expand();
        for (j, c) in powers(&shifted, shift)? {
            let m = Atom::num((k + j) as i64 + 1);
            result += c * (p.at_upper.pow(&m) - p.at_lower.pow(&m)) / m;
        }
    }
    Ok(result.expand())
}

/// The terms of `e` by power of `x`: (k, coefficient of x^k), refusing non-polynomials.
fn powers(e: &Atom, var: Symbol) -> Result<Vec<(u32, Atom)>, String> {
    let x = Atom::var(var);
    let table: Vec<Atom> = (0..=MAX_DEGREE)
        .map(|k| x.pow(Atom::num(k as i64)))
        .collect();
    let mut out = vec![];
    for (power, coefficient) in e.coefficient_list::<u8>(std::slice::from_ref(&x)) {
        if coefficient.contains_symbol(var) {
            return Err(format!(
                "integrand is not a polynomial in {x}: coefficient {coefficient} of {power}"
            ));
        }
        let k = table
            .iter()
            .position(|p| *p == power)
            .ok_or_else(|| format!("integrand is not a polynomial in {x}: term {power}"))?;
        out.push((k as u32, coefficient));
    }
    Ok(out)
}
