//! Exact definite integration of a polynomial in one variable with symbolic limits.
//!
//! The ramp integrals of an energy (an elastic line, an axial force along a beam) are
//! polynomials in the length coordinate whose coefficients hold coordinates and parameters;
//! a limit may itself be a coordinate. Expanding and integrating power by power is exact.

use symbolica::atom::{Atom, AtomCore, Symbol};

/// Highest power accepted; a model with a larger degree is almost certainly mis-stated.
const MAX_DEGREE: u32 = 32;

/// ∫_lower^upper integrand d(var), for an integrand polynomial in `var`.
pub fn integrate(
    integrand: &Atom,
    var: Symbol,
    lower: &Atom,
    upper: &Atom,
) -> Result<Atom, String> {
    let x = Atom::var(var);
    let expanded = integrand.expand();
    let mut result = Atom::num(0);
    for (power, coefficient) in expanded.coefficient_list::<u8>(std::slice::from_ref(&x)) {
        if coefficient.contains_symbol(var) {
            return Err(format!(
                "integrand is not a polynomial in {x}: coefficient {coefficient} of {power}"
            ));
        }
        let k = degree_of(&power, &x)
            .ok_or_else(|| format!("integrand is not a polynomial in {x}: term {power}"))?;
        let next = Atom::num(k as i64 + 1);
        result += coefficient * (upper.pow(&next) - lower.pow(&next)) / next;
    }
    Ok(result.expand())
}

/// The exponent k with `power == x^k`, if there is one.
fn degree_of(power: &Atom, x: &Atom) -> Option<u32> {
    (0..=MAX_DEGREE).find(|&k| x.pow(Atom::num(k as i64)) == *power)
}
