//! The complete model's ramp of N shape functions against the exact Euler–Bernoulli beam:
//! the overhanging ramp pinned at the pivot and at the elevating cylinder, free at the tip,
//! on rigid supports. The exact solutions (`studies::beam::Beam`) are found without the Ritz
//! machinery: piecewise polynomials with their boundary and continuity conditions for the
//! static deflections, the roots of the conditions' determinant for the frequencies.

use launcher::studies::beam::{convergence, Beam};
use launcher::Case;

/// A closed form the piecewise solver must reproduce: a uniform load on the overhang alone
/// is not asked, but the whole-span uniform load on a simply supported beam without overhang
/// is: with the cylinder at the tip, the tip deflection is zero and the midspan one
/// 5wL⁴/(384EI); here the tip (the free end of a cantilever-like overhang) under a tip load P
/// with no span has the textbook value for the overhang: y = P c²(a + c)/(3EI), c = L − a.
#[test]
fn the_exact_beam_meets_the_textbook_overhang() {
    let beam = Beam {
        length: 6.3,
        support: 2.5,
        ei: 2.52e7,
        mass_per_length: 200.0,
    };
    let (a, c, p) = (2.5, 3.8, 1000.0);
    let textbook = p * c * c * (a + c) / (3.0 * beam.ei);
    let got = beam.exact_tip(0.0, p, 6.3);
    assert!((got / textbook - 1.0).abs() < 1e-12, "{got} vs {textbook}");
}

#[test]
fn the_ritz_ramp_converges_to_the_exact_beam() {
    let c = convergence(&Case::reference()).unwrap();
    let [own, tip, span] = c.exact_tips;
    let (f1, f2) = (c.exact_frequencies[0], c.exact_frequencies[1]);
    println!("exact: own weight tip {own:.6e} m, tip load {tip:.6e} m, span load {span:.6e} m, f1 {f1:.4} Hz, f2 {f2:.4} Hz");
    println!("| N | own-weight sag | tip-load sag | span-load tip | f1 [Hz] (error) | f2 [Hz] (error) | exit tip deflection [mm] | exit tip velocity [m/s] |");
    let e = |a: f64, b: f64| a / b - 1.0;
    let mut errors = vec![];
    for (r, exit_tip, exit_rate) in &c.rows {
        let g2 = r.frequencies.get(1).copied().unwrap_or(f64::NAN);
        println!(
            "| {} | {:+.2e} | {:+.2e} | {:+.2e} | {:.4} ({:+.2e}) | {:.4} ({:+.2e}) | {:.4} | {:.5} |",
            r.modes,
            e(r.own_weight_tip, own),
            e(r.tip_load_tip, tip),
            e(r.span_load_tip, span),
            r.frequencies[0],
            e(r.frequencies[0], f1),
            g2,
            e(g2, f2),
            exit_tip * 1e3,
            exit_rate,
        );
        errors.push((
            e(r.own_weight_tip, own),
            e(r.frequencies[0], f1),
            e(r.tip_load_tip, tip),
            e(g2, f2),
        ));
    }
    // The paper's single shape: the sag 31 % short, the first frequency 23 % high.
    assert!((errors[0].0 + 0.31).abs() < 0.01, "{:?}", errors[0]);
    assert!((errors[0].1 - 0.226).abs() < 0.01, "{:?}", errors[0]);
    // Four shape functions: within 1 % on the own-weight sag and the first frequency (the
    // static tip deflections are exact from three on: the tip-load solution, a piecewise
    // cubic, is in their span).
    assert!(
        errors[3].0.abs() < 0.01 && errors[3].1.abs() < 0.01,
        "{:?}",
        errors[3]
    );
    for e in &errors[2..] {
        assert!(
            e.0.abs() < 1e-9 && e.2.abs() < 1e-9,
            "static tip not exact: {e:?}"
        );
    }
    // The first frequency converges from above, monotonically.
    assert!(errors
        .windows(2)
        .all(|w| w[1].1 <= w[0].1 + 1e-12 && w[1].1 >= -1e-9));
    // Six: the second frequency within 1 % too.
    assert!(errors[5].3.abs() < 0.01, "{:?}", errors[5]);
}
