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
                    let _ =
                        std::fs::write(std::env::temp_dir().join(format!("fresh-{file}")), content);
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
    // Symbols of their own (`t_*`), so that the models' symbols are created in the same order
    // whichever test runs first.
    with_symbolica(|| {
        let x = symbol!("t_x");
        let (a, b) = (parse!("t_a"), parse!("t_b"));
        // ∫_a^b (3x² + 2cx + 1) dx = b³ − a³ + c(b² − a²) + b − a
        let got = integrate(&parse!("3*t_x^2 + 2*t_c*t_x + 1"), x, &a, &b).unwrap();
        let want = parse!("t_b^3 - t_a^3 + t_c*(t_b^2 - t_a^2) + t_b - t_a").expand();
        assert_eq!(got, want);
        // A limit that is itself a symbol of the integrand's coefficients.
        let got = integrate(&parse!("t_y*t_x"), x, &Atom::num(0), &parse!("t_y")).unwrap();
        assert_eq!(got, parse!("t_y^3/2").expand());
        // Not a polynomial: refused, not integrated wrongly.
        assert!(integrate(&parse!("sin(t_x)"), x, &a, &b).is_err());
        assert!(integrate(&parse!("1/t_x"), x, &a, &b).is_err());
    });
}

#[test]
fn pythagorean_simplification_cancels_unit_vectors() {
    with_symbolica(|| {
        let e = parse!("t_m*(cos(t_a-t_q)^2 + sin(t_a-t_q)^2)");
        assert_eq!(simplify(&e), parse!("t_m"));
    });
}
