//! Every test that runs symbolica lives in this one test binary, and each goes through
//! `with_symbolica`, which serialises them: symbolica allows one thread per user at a time.
//! Cargo runs test binaries one after another, so nothing else overlaps them. The models are
//! derived once per run of this binary, each in a `launcher-derive` process of its own (which
//! takes the same lock in turn), and shared by the tests.

use std::path::Path;
use std::sync::OnceLock;

use launcher_derive::integrate::{integrate, integrate_piecewise, PositivePart};
use launcher_derive::lagrange::simplify;
use launcher_derive::{generate_all, with_symbolica, workspace_root, Output, REGENERATE};
use symbolica::atom::{Atom, AtomCore};
use symbolica::{parse, symbol};

/// The snapshots pin a representative set; the freshness test pins every file byte for byte.
const SNAPSHOT_MODELS: [&str; 4] = ["paper", "complete", "complete_free", "one_dof"];

fn generated() -> &'static Output {
    static OUTPUT: OnceLock<Output> = OnceLock::new();
    // Each model in a process of its own, as `-- write` derives it (not under this
    // process's hold on symbolica: the children take it in turn).
    OUTPUT.get_or_init(|| {
        generate_all(Path::new(env!("CARGO_BIN_EXE_launcher-derive"))).expect("the models derive")
    })
}

#[test]
fn generated_folder_is_fresh() {
    let output = generated();
    let dir = workspace_root().join("generated");
    let mut stale = vec![];
    for (file, content) in output.files() {
        let on_disk = std::fs::read_to_string(dir.join(file)).unwrap_or_default();
        if on_disk != *content {
            let _ = std::fs::write(std::env::temp_dir().join(format!("fresh-{file}")), content);
            stale.push(file.clone());
        }
    }
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !output.produced.contains(&name) {
            stale.push(format!("{name} (no model produces it)"));
        }
    }
    assert!(
        stale.is_empty(),
        "generated/ is stale ({stale:?}): run `{REGENERATE}` and commit"
    );
}

/// The same sources give the same bytes in every process: a model whose written form
/// depended on hash or registration order would differ between these runs. The freshness
/// test above is one more process, over every model: two processes in all, each compared with
/// the committed files (this run costs about 11 s).
#[test]
fn derivation_is_deterministic_across_processes() {
    // The models whose sensitivities go through the shape functions' parameter derivatives,
    // where the written form once varied from run to run.
    let models = ["complete_2", "complete_3"];
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_launcher-derive"))
        .arg("check")
        .args(models)
        .env("SYMBOLICA_HIDE_BANNER", "1")
        .output()
        .expect("run launcher-derive");
    assert!(
        out.status.success(),
        "{models:?} came out differently from generated/ in a second process:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn derived_terms_snapshot() {
    for g in generated()
        .models
        .iter()
        .filter(|g| SNAPSHOT_MODELS.contains(&g.name.as_str()))
    {
        insta::assert_snapshot!(format!("{}_terms", g.name), g.listing);
    }
}

#[test]
fn optimised_instructions_snapshot() {
    for g in generated()
        .models
        .iter()
        .filter(|g| SNAPSHOT_MODELS.contains(&g.name.as_str()))
    {
        insta::assert_snapshot!(format!("{}_instructions", g.name), g.instructions);
    }
}

#[test]
fn regimes_and_stated_derivatives_coincide() {
    let output = generated();
    let paper = output.models.iter().find(|g| g.name == "paper").unwrap();
    assert_eq!(paper.coincidences, vec![("Ep7,3 (18)".to_string(), true)]);
    // Every auxiliary function's stated derivative was checked against its definition.
    let four = output
        .models
        .iter()
        .find(|g| g.name == "complete_4")
        .unwrap();
    let checked: Vec<&(String, bool)> = four
        .coincidences
        .iter()
        .filter(|(l, _)| l.starts_with("d/dxi2"))
        .collect();
    // φ1..φ4 with 3 stated derivatives each, and the 10 integrals below the rocket.
    assert_eq!(checked.len(), 4 * 3 + 10, "{checked:?}");
    assert!(checked.iter().all(|(_, same)| *same), "{checked:?}");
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
fn piecewise_integration_is_exact() {
    with_symbolica(|| {
        // ∫_0^5 x (x − 2)₊² dx with p = (x − 2)₊: on [2, 5], ∫ (w + 2) w² dw over w ∈ [0, 3]
        // = 3⁴/4 + 2·3³/3 = 20.25 + 18 = 38.25.
        let x = symbol!("t_px");
        let p = symbol!("t_pp");
        let part = PositivePart {
            symbol: p,
            offset: Atom::num(2),
            at_lower: Atom::num(0),
            at_upper: Atom::num(3),
        };
        let got = integrate_piecewise(
            &parse!("t_px*t_pp^2"),
            x,
            &Atom::num(0),
            &Atom::num(5),
            &part,
        )
        .unwrap();
        assert_eq!(got, parse!("153/4"));
        // With a symbolic upper limit u = (y − 2)₊: ∫_0^y (x − 2)₊ dx = u²/2.
        let upper = PositivePart {
            symbol: p,
            offset: Atom::num(2),
            at_lower: Atom::num(0),
            at_upper: parse!("t_u"),
        };
        let got =
            integrate_piecewise(&parse!("t_pp"), x, &Atom::num(0), &parse!("t_y"), &upper).unwrap();
        assert_eq!(got, parse!("t_u^2/2"));
    });
}

#[test]
fn pythagorean_simplification_cancels_unit_vectors() {
    with_symbolica(|| {
        let e = parse!("t_m*(cos(t_a-t_q)^2 + sin(t_a-t_q)^2)");
        assert_eq!(simplify(&e), parse!("t_m"));
    });
}
