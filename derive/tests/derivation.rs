//! Every test that runs symbolica lives in this one test binary, and each goes through
//! `with_symbolica`, which serialises them: symbolica allows one thread per user at a time.
//! Cargo runs test binaries one after another, so nothing else overlaps them.

use launcher_derive::integrate::integrate;
use launcher_derive::lagrange::simplify;
use launcher_derive::{generate_all, stamp, with_symbolica, workspace_root, Generated, REGENERATE};
use symbolica::atom::{Atom, AtomCore};
use symbolica::{parse, symbol};

fn generated() -> Vec<(String, Generated)> {
    generate_all().expect("the models derive")
}

/// The listing with the stamp masked, so that a snapshot changes only with the terms.
fn masked(text: &str) -> String {
    let stamp = stamp::stamp(&workspace_root());
    text.replace(&stamp, "<stamp>")
}

#[test]
fn generated_folder_is_fresh() {
    with_symbolica(|| {
        let dir = workspace_root().join("generated");
        let mut stale = vec![];
        for (_, g) in generated() {
            for (file, content) in &g.files {
                let on_disk = std::fs::read_to_string(dir.join(file)).unwrap_or_default();
                if on_disk != *content {
                    stale.push(file.clone());
                }
            }
        }
        assert!(
            stale.is_empty(),
            "generated/ is stale ({stale:?}): run `{REGENERATE}` and commit"
        );
    });
}

#[test]
fn derived_terms_snapshot() {
    with_symbolica(|| {
        for (name, g) in generated() {
            insta::assert_snapshot!(format!("{name}_terms"), masked(&g.listing));
        }
    });
}

#[test]
fn optimised_instructions_snapshot() {
    with_symbolica(|| {
        for (name, g) in generated() {
            insta::assert_snapshot!(format!("{name}_instructions"), g.instructions);
        }
    });
}

#[test]
fn regimes_of_the_transversal_force_coincide() {
    with_symbolica(|| {
        let all = generated();
        let (_, paper) = all.iter().find(|(n, _)| n == "paper").expect("paper model");
        assert_eq!(paper.coincidences, vec![("Ep7,3 (18)".to_string(), true)]);
    });
}

#[test]
fn polynomial_integration_is_exact() {
    with_symbolica(|| {
        let x = symbol!("x");
        let (a, b) = (parse!("a"), parse!("b"));
        // ∫_a^b (3x² + 2cx + 1) dx = b³ − a³ + c(b² − a²) + b − a
        let got = integrate(&parse!("3*x^2 + 2*c*x + 1"), x, &a, &b).unwrap();
        let want = parse!("b^3 - a^3 + c*(b^2 - a^2) + b - a").expand();
        assert_eq!(got, want);
        // A limit that is itself a symbol of the integrand's coefficients.
        let got = integrate(&parse!("y*x"), x, &Atom::num(0), &parse!("y")).unwrap();
        assert_eq!(got, parse!("y^3/2").expand());
        // Not a polynomial: refused, not integrated wrongly.
        assert!(integrate(&parse!("sin(x)"), x, &a, &b).is_err());
        assert!(integrate(&parse!("1/x"), x, &a, &b).is_err());
    });
}

#[test]
fn pythagorean_simplification_cancels_unit_vectors() {
    with_symbolica(|| {
        let e = parse!("m*(cos(a-q)^2 + sin(a-q)^2)");
        assert_eq!(simplify(&e), parse!("m"));
    });
}
