//! Monte Carlo, importance sampling and design limits against answers known independently:
//! a probability in closed form where a verdict flips at a value `limit` finds (P = 1 − F(x*)),
//! plain sampling against importance sampling, `limit` against a fine sweep, the Wilson
//! interval against its formula, and the draws against their distributions.

use launcher::launch::{simulate, Settings};
use launcher::model::registry;
use launcher::studies::criteria::{criterion, EVENTS};
use launcher::studies::distributions::{normal_cdf, Correlation, Distribution, Sampler, Uncertain};
use launcher::studies::limit::LimitSearch;
use launcher::studies::montecarlo::{design_point, wilson, MonteCarlo, Sampling, Tally};
use launcher::Case;

fn event(key: &str) -> usize {
    EVENTS.iter().position(|e| e.key == key).unwrap()
}

/// Run `n` cases and tally them.
fn tally(run: &MonteCarlo<'_>, n: u64, sampling: Sampling) -> Tally {
    let mut t = Tally::new(sampling, 0, u64::MAX, Default::default());
    run.run(0..n, 512, |block| {
        for d in &block {
            let events: Option<Vec<bool>> = d
                .result
                .as_ref()
                .ok()
                .map(|l| EVENTS.iter().map(|e| (e.happened)(&l.summary)).collect());
            t.add(d.weight, events.as_deref(), &[]);
        }
        Ok(())
    })
    .unwrap();
    t
}

/// Where the reference launcher's tip first exceeds the allowable deflection as the rocket
/// grows heavier.
fn heaviest_rocket_within_allowable() -> f64 {
    let case = Case::reference();
    let model = registry::resolve("paper", None).unwrap();
    let search = LimitSearch {
        base: &case,
        model,
        settings: &Settings::default(),
        key: "rocket_mass",
        range: (300.0, 2000.0),
        criterion: criterion("ramp_within_allowable").unwrap(),
        grid: 9,
        log: false,
    };
    let limit = search.run(1e-10).unwrap();
    assert_eq!(limit.flips.len(), 1, "{limit:?}");
    assert_eq!(limit.flips[0].fails, "above");
    limit.flips[0].value
}

#[test]
fn wilson_interval_matches_its_formula() {
    // 5 of 100: the textbook interval [0.0215, 0.1118]; 0 of 100: upper bound z²/(n + z²).
    let e = wilson(5, 100);
    assert!((e.ci95[0] - 0.021_543).abs() < 1e-5, "{e:?}");
    assert!((e.ci95[1] - 0.111_752).abs() < 1e-5, "{e:?}");
    let z = wilson(0, 100);
    let z2 = 1.959_963_984_540_054f64.powi(2);
    assert_eq!(z.ci95[0], 0.0);
    assert!((z.ci95[1] - z2 / (100.0 + z2)).abs() < 1e-12, "{z:?}");
}

#[test]
fn draws_follow_their_distributions_and_depend_only_on_seed_and_index() {
    let keys = vec![
        Uncertain::new("ground_stiffness", "lognormal(2e7, 0.5)").unwrap(),
        Uncertain::new("thrust_scale", "normal(1, 0.05)").unwrap(),
        Uncertain::new("friction", "uniform(0.02, 0.08)").unwrap(),
        Uncertain::new("rocket_mass", "truncnormal(274, 20, 260, 300)").unwrap(),
    ];
    let rho = 0.6;
    let corr = vec![Correlation::parse(&format!("ground_stiffness,thrust_scale={rho}")).unwrap()];
    let s = Sampler::new(keys, corr, 42).unwrap();
    // The same case drawn out of order, and by another sampler with the same seed, agrees.
    let again = Sampler::new(s.keys.clone(), s.correlations.clone(), 42).unwrap();
    assert_eq!(s.scores(7), again.scores(7));
    assert_ne!(s.scores(7), s.scores(8));
    let n = 40_000u64;
    let draws: Vec<Vec<f64>> = (0..n).rev().map(|i| s.values(&s.scores(i))).collect();
    let mean = |f: &dyn Fn(&[f64]) -> f64| draws.iter().map(|d| f(d)).sum::<f64>() / n as f64;
    // ln k: mean ln(2e7), sd 0.5; the thrust factor: mean 1, sd 0.05 (4 standard errors).
    let ln_k = mean(&|d| d[0].ln());
    assert!(
        (ln_k - 2e7f64.ln()).abs() < 4.0 * 0.5 / (n as f64).sqrt(),
        "{ln_k}"
    );
    let m_t = mean(&|d| d[1]);
    assert!((m_t - 1.0).abs() < 4.0 * 0.05 / (n as f64).sqrt(), "{m_t}");
    let sd_t = mean(&|d| (d[1] - 1.0).powi(2)).sqrt();
    assert!((sd_t - 0.05).abs() < 0.002, "{sd_t}");
    // The uniform's mean, and the truncated normal inside its bounds.
    assert!((mean(&|d| d[2]) - 0.05).abs() < 4.0 * 0.06 / (12.0 * n as f64).sqrt());
    assert!(draws.iter().all(|d| (260.0..=300.0).contains(&d[3])));
    // The copula: the normal scores of the first two keys correlate at rho.
    let z: Vec<(f64, f64)> = draws
        .iter()
        .map(|d| ((d[0] / 2e7).ln() / 0.5, (d[1] - 1.0) / 0.05))
        .collect();
    let r = z.iter().map(|(a, b)| a * b).sum::<f64>() / n as f64;
    assert!((r - rho).abs() < 0.02, "correlation {r}");
    // And each distribution's quantile inverts its CDF.
    for d in [
        Distribution::parse("lognormal(2e7,0.5)", "k").unwrap(),
        Distribution::parse("uniform(1,3)", "k").unwrap(),
        Distribution::parse("truncnormal(0,1,-1,2)", "k").unwrap(),
    ] {
        for z in [-2.0, -0.3, 0.0, 1.1] {
            let x = d.from_normal(z);
            // (statrs's normal quantile is good to about 1e-11 here.)
            assert!((d.cdf(x) - normal_cdf(z)).abs() < 1e-10, "{d:?} at {z}");
            assert!((d.to_normal(x) - z).abs() < 1e-8, "{d:?} at {z}");
        }
    }
}

#[test]
fn bad_distributions_are_refused_naming_the_key_and_the_reason() {
    let cases = [
        ("rocket_mass", "normal(274)", "takes 2 numbers"),
        ("rocket_mass", "normal(274, -1)", "sd must be > 0"),
        ("rocket_mass", "lognormal(0, 0.5)", "median must be > 0"),
        ("rocket_mass", "uniform(3, 1)", "lo < hi"),
        ("rocket_mass", "gamma(1, 2)", "unknown distribution"),
        ("rocket_mass", "normal(1, x)", "not a finite number"),
        ("rocket_mass", "truncnormal(0, 1, 50, 60)", "almost none"),
        ("no_such_key", "normal(1, 1)", "unknown key"),
    ];
    for (key, spec, reason) in cases {
        let e = Uncertain::new(key, spec).unwrap_err().to_string();
        assert!(e.contains(key) && e.contains(reason), "{key}={spec}: {e}");
    }
    let k = |key: &str| Uncertain::new(key, "normal(1, 0.1)").unwrap();
    let e = Sampler::new(vec![k("friction"), k("friction")], vec![], 1).unwrap_err();
    assert!(e.to_string().contains("given twice"), "{e}");
    let bad = ["friction,gravity=0.5", "friction,thrust_scale=1.5"];
    let e = Sampler::new(
        vec![k("friction"), k("thrust_scale")],
        vec![Correlation::parse(bad[0]).unwrap()],
        1,
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("gravity, which has no `dist`"),
        "{e}"
    );
    assert!(Correlation::parse(bad[1])
        .unwrap_err()
        .to_string()
        .contains("strictly between -1 and 1"));
    // Three correlations that no correlation matrix has.
    let c = |t: &str| Correlation::parse(t).unwrap();
    let e = Sampler::new(
        vec![k("friction"), k("thrust_scale"), k("gravity")],
        vec![
            c("friction,thrust_scale=0.9"),
            c("thrust_scale,gravity=0.9"),
            c("friction,gravity=-0.9"),
        ],
        1,
    )
    .unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
}

#[test]
fn limit_agrees_with_a_fine_sweep() {
    let case = Case::reference();
    let model = registry::resolve("paper", None).unwrap();
    let settings = Settings::default();
    let search = LimitSearch {
        base: &case,
        model,
        settings: &settings,
        key: "ramp_length",
        range: (4.0, 12.0),
        criterion: criterion("ramp_within_allowable").unwrap(),
        grid: 5,
        log: false,
    };
    let limit = search.run(1e-10).unwrap();
    assert_eq!(limit.flips.len(), 1, "{limit:?}");
    let x = limit.value.unwrap();
    // The fine sweep: the verdict at 161 lengths flips between the two points around x.
    let within = |l: f64| {
        simulate(&case.with("ramp_length", l).unwrap(), model, &settings)
            .unwrap()
            .summary
            .ramp_within_allowable
            .unwrap()
    };
    let sweep: Vec<(f64, bool)> = (0..=160)
        .map(|i| 4.0 + 8.0 * i as f64 / 160.0)
        .map(|l| (l, within(l)))
        .collect();
    let flip = sweep.windows(2).find(|w| w[0].1 != w[1].1).unwrap();
    assert!(
        flip[0].0 < x && x < flip[1].0,
        "limit {x} outside the sweep's bracket {flip:?}"
    );
    assert_eq!(
        sweep.windows(2).filter(|w| w[0].1 != w[1].1).count(),
        1,
        "one flip"
    );
    // And the verdict itself flips across it.
    assert!(within(x * (1.0 - 1e-6)) && !within(x * (1.0 + 1e-6)));
    assert!(limit.margin_at_lo.unwrap() > 0.0 && limit.margin_at_hi.unwrap() < 0.0);
}

#[test]
fn plain_sampling_recovers_a_probability_known_in_closed_form() {
    // Rocket mass uniform on [500, 1200]: the tip exceeds the allowable above x*, so
    // P = (1200 − x*) / 700.
    let x = heaviest_rocket_within_allowable();
    let exact = (1200.0 - x) / 700.0;
    let case = Case::reference();
    let model = registry::resolve("paper", None).unwrap();
    let sampler = Sampler::new(
        vec![Uncertain::new("rocket_mass", "uniform(500, 1200)").unwrap()],
        vec![],
        3,
    )
    .unwrap();
    let run = MonteCarlo {
        base: &case,
        model,
        settings: &Settings::default(),
        sampler: &sampler,
        shift: None,
    };
    let n = 1500;
    let t = tally(&run, n, Sampling::Plain);
    let e = t.estimates()[event("tip_exceeds_allowable")]
        .clone()
        .unwrap();
    let se = (exact * (1.0 - exact) / n as f64).sqrt();
    assert!(
        e.ci95[0] <= exact && exact <= e.ci95[1] && (e.estimate - exact).abs() < 3.0 * se,
        "estimate {e:?}, exact {exact}"
    );
    assert_eq!(t.errors, 0);
    assert_eq!(
        t.estimates()[event("lift_off")].as_ref().unwrap().failures,
        0
    );
}

#[test]
fn importance_sampling_recovers_a_small_probability_and_agrees_with_plain_sampling() {
    let x = heaviest_rocket_within_allowable();
    let case = Case::reference();
    let model = registry::resolve("paper", None).unwrap();
    let settings = Settings::default();
    let estimate = |sigma: f64, n: u64, importance: bool| {
        let sampler = Sampler::new(
            vec![Uncertain::new("rocket_mass", &format!("lognormal(274, {sigma})")).unwrap()],
            vec![],
            11,
        )
        .unwrap();
        let plain = MonteCarlo {
            base: &case,
            model,
            settings: &settings,
            sampler: &sampler,
            shift: None,
        };
        let design = importance
            .then(|| design_point(&plain, criterion("ramp_within_allowable").unwrap()).unwrap());
        if let Some(d) = &design {
            // The design point is the flip: β = ln(x*/274)/σ.
            assert!((d.values[0] - x).abs() < 1e-6 * x, "{d:?} against {x}");
            assert!((d.beta - (x / 274.0).ln() / sigma).abs() < 1e-6, "{d:?}");
        }
        let run = MonteCarlo {
            shift: design.as_ref().map(|d| d.scores.as_slice()),
            ..plain
        };
        let sampling = Sampling::of(design.as_ref()).unwrap();
        let estimates = tally(&run, n, sampling).estimates();
        if importance {
            // Around the tip criterion's design point, its event alone is estimated.
            let estimated: Vec<&str> = EVENTS
                .iter()
                .zip(&estimates)
                .filter(|(_, e)| e.is_some())
                .map(|(e, _)| e.key)
                .collect();
            assert_eq!(estimated, ["tip_exceeds_allowable"]);
        }
        estimates[event("tip_exceeds_allowable")].clone().unwrap()
    };
    // σ = 0.3: P ≈ 8e-6, out of reach of plain sampling at this size.
    let exact = 1.0 - normal_cdf((x / 274.0).ln() / 0.3);
    let is = estimate(0.3, 1000, true);
    assert!(
        is.ci95[0] <= exact && exact <= is.ci95[1] && (is.estimate / exact - 1.0).abs() < 0.1,
        "importance {is:?}, exact {exact:e}"
    );
    // σ = 0.5: P ≈ 5e-3, where both methods can go: each within three of its standard
    // errors of the exact value and of the other, importance sampling's interval less than
    // half as wide from an eighth of the launches.
    let exact = 1.0 - normal_cdf((x / 274.0).ln() / 0.5);
    let plain = estimate(0.5, 8000, false);
    let is = estimate(0.5, 1000, true);
    let se = |e: &launcher::studies::montecarlo::Estimate| (e.ci95[1] - e.ci95[0]) / (2.0 * 1.96);
    let plain_se = (exact * (1.0 - exact) / 8000.0).sqrt();
    assert!(
        (plain.estimate - exact).abs() < 3.0 * plain_se,
        "{plain:?} against {exact:e}"
    );
    assert!(
        (is.estimate - exact).abs() < 3.0 * se(&is),
        "{is:?} against {exact:e}"
    );
    let both = (plain_se.powi(2) + se(&is).powi(2)).sqrt();
    assert!(
        (is.estimate - plain.estimate).abs() < 3.0 * both,
        "{is:?} and {plain:?}"
    );
    assert!(se(&is) < 0.5 * plain_se, "{is:?} and {plain:?}");
}

/// The importance-sampling interval of the target event covers: P(e > 3) = Φ(−3) for a normal
/// score e, drawn shifted by e* = 3 and weighted by exp(−3e + 4.5), in 400 seeded repetitions
/// of 200 cases each. Where no shifted case fails, the interval still holds the truth of a
/// problem whose failure region lies beyond the design point.
#[test]
fn importance_sampling_intervals_of_the_target_event_cover() {
    let target = event("tip_exceeds_allowable");
    let beta = 3.0;
    let sampling = Sampling::Importance {
        event: target,
        beta,
    };
    let truth = 1.0 - normal_cdf(beta);
    let tally_of = |seed: u64, n: u64, threshold: f64| {
        let scores = Sampler::new(
            vec![Uncertain::new("rocket_mass", "normal(0, 1)").unwrap()],
            vec![],
            seed,
        )
        .unwrap();
        let mut t = Tally::new(sampling, 0, u64::MAX, Default::default());
        for i in 0..n {
            let e = scores.scores(i)[0] + beta;
            let weight = (-beta * e + 0.5 * beta * beta).exp();
            let mut events = vec![false; EVENTS.len()];
            events[target] = e > threshold;
            t.add(weight, Some(&events), &[]);
        }
        t
    };
    let repetitions = 400;
    let mut covered = 0;
    for seed in 0..repetitions {
        let t = tally_of(seed, 200, beta);
        let estimates = t.estimates();
        assert!(estimates
            .iter()
            .enumerate()
            .all(|(i, e)| e.is_some() == (i == target)));
        let e = estimates[target].clone().unwrap();
        if e.ci95[0] <= truth && truth <= e.ci95[1] {
            covered += 1;
        }
    }
    let share = covered as f64 / repetitions as f64;
    println!(
        "95 % intervals of Φ(−3) = {truth:.4e} cover it in {covered} of {repetitions} repetitions"
    );
    // 95 % nominal; 0.92 is 3 standard errors of a binomial share below it.
    assert!(share >= 0.92, "coverage {share}");
    // No case fails when the failure region is far beyond the design point (P(e > 8)): the
    // estimate is 0 and the interval's upper end, exp(−β²/2) times the shifted sample's
    // Wilson bound, lies above the truth.
    let far = tally_of(7, 200, 8.0).estimates()[target].clone().unwrap();
    let bound = wilson(0, 200).ci95[1] * (-0.5 * beta * beta).exp();
    assert_eq!((far.estimate, far.failures), (0.0, 0));
    assert!((far.ci95[1] - bound).abs() < 1e-15 && far.ci95[1] > 1.0 - normal_cdf(8.0));
}
