//! Fitting the model to records: the channels' derivatives against central differences of
//! whole launches, and fits of records the tool made at drawn values, with noise.

use launcher::launch::predict;
use launcher::model::registry;
use launcher::studies::fit::{fit, Fit, Problem};
use launcher::studies::record::Record;
use launcher::{Case, Settings};

/// The reference launcher with damping under the supports, in the girder and in the ramp.
fn damped() -> Case {
    let mut case = Case::reference();
    for (k, v) in [
        ("ramp_damping", 1e-4),
        ("ground_damping", 2e5),
        ("girder_damping", 1e4),
    ] {
        case = case.with(k, v).unwrap();
    }
    case
}

fn strings(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

#[test]
fn the_channels_derivatives_are_central_differences_of_whole_launches() {
    let model = registry::resolve("complete", None).unwrap();
    let case = damped();
    let settings = Settings {
        rtol: 1e-12,
        atol: 1e-15,
        ..Settings::default()
    };
    let t: Vec<f64> = (0..=19).map(|k| k as f64 * 0.01).collect();
    // Transducers of every kind: displacement, rate, accelerometers, a load cell, a strain
    // gauge.
    let channels = strings(&[
        "ground_compression_a_m",
        "dxi1_rad_s",
        "tip_deflection_rate_m_s",
        "ground_compression_d_acceleration_m_s2",
        "tip_deflection_acceleration_m_s2",
        "support_force_a_n",
        "ramp_bending_strain_at_support_m_m",
        "rocket_z_acceleration_m_s2",
    ]);
    let keys = strings(&[
        "ground_stiffness",
        "ground_damping",
        "ramp_modulus",
        "chassis_mass",
        "pivot_z",
        "thrust_scale",
    ]);
    let p = predict(&case, model, &settings, &t, &channels, &keys).unwrap();
    let mut worst: f64 = 0.0;
    for (k, key) in keys.iter().enumerate() {
        let value = case.for_model(model).unwrap().resolved.get(key).unwrap();
        let h = 1e-4 * value.abs();
        let at = |x: f64| {
            predict(
                &case.with(key, x).unwrap(),
                model,
                &settings,
                &t,
                &channels,
                &[],
            )
            .unwrap()
            .values
        };
        let (plus, minus) = (at(value + h), at(value - h));
        for c in 0..channels.len() {
            // Each channel against its own scale over the record.
            let scale = p.values[c]
                .iter()
                .chain(&plus[c])
                .fold(0.0f64, |m, x| m.max(x.abs()));
            let d_scale = (0..t.len())
                .map(|i| p.derivatives[c][i][k].abs())
                .fold(0.0f64, f64::max)
                .max(1e-9 * scale / value.abs());
            for i in 0..t.len() {
                let fd = (plus[c][i] - minus[c][i]) / (2.0 * h);
                let exact = p.derivatives[c][i][k];
                let e = (fd - exact).abs() / d_scale;
                if e > 1e-4 {
                    eprintln!(
                        "{} by {key} at t = {}: exact {exact:e}, differences {fd:e}",
                        channels[c], t[i]
                    );
                }
                worst = worst.max(e);
            }
        }
    }
    eprintln!("worst relative difference {worst:e}");
    assert!(worst < 1e-4, "{worst:e}");
}

/// The record of a launch at `case`: the named series columns every `dt` up to `t_end`.
fn record_of(
    case: &Case,
    model: &'static launcher::model::ModelInfo,
    channels: &[&str],
    dt: f64,
    t_end: f64,
) -> Record {
    let settings = Settings {
        output_step: Some(dt),
        ..Settings::default()
    };
    let launch = launcher::simulate(case, model, &settings).unwrap();
    let s = &launch.series;
    let rows: Vec<&Vec<f64>> = s.rows.iter().filter(|r| r[0] <= t_end + 1e-12).collect();
    let column = |name: &str| s.columns.iter().position(|c| c.key == name).unwrap();
    Record {
        t: rows.iter().map(|r| r[0]).collect(),
        channels: channels
            .iter()
            .map(|&name| {
                let k = column(name);
                (name.to_string(), rows.iter().map(|r| r[k]).collect())
            })
            .collect(),
    }
}

/// Uniform draws in [0, 1) from a seed.
fn uniforms(seed: u64) -> impl FnMut() -> f64 {
    use rand_chacha::rand_core::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// White Gaussian noise at 20 dB: a deviation of a tenth of each channel's RMS about its mean.
fn with_noise(record: &Record, seed: u64) -> Record {
    let mut uniform = uniforms(seed);
    let mut noisy = record.clone();
    for (_, v) in &mut noisy.channels {
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let rms = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        for x in v.iter_mut() {
            let (u1, u2) = (uniform().max(1e-300), uniform());
            *x += 0.1 * rms * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
        }
    }
    noisy
}

/// Accelerometers at the two supports and at the ramp tip (normal to the ramp).
const ACCELEROMETERS: &[&str] = &[
    "ground_compression_a_acceleration_m_s2",
    "ground_compression_d_acceleration_m_s2",
    "tip_deflection_acceleration_m_s2",
];

const GROUND_AND_RAMP: &[&str] = &["ground_stiffness", "ground_damping", "ramp_modulus"];

fn fit_of(case: &Case, model_name: &str, record: &Record, keys: &[&str]) -> Fit {
    let model = registry::resolve(model_name, None).unwrap();
    fit(&Problem {
        case,
        model,
        settings: &Settings::default(),
        record,
        keys: &strings(keys),
        weights: &[],
        max_iterations: 100,
    })
    .unwrap()
}

#[test]
fn fits_of_noisy_records_recover_the_ground_and_the_ramp_and_their_intervals_cover_the_truth() {
    use rayon::prelude::*;
    let model = registry::resolve("complete", None).unwrap();
    // 100 repetitions, each at values drawn around the reference, each with its own noise.
    let repetitions: Vec<(Vec<f64>, Fit)> = (0..100u64)
        .into_par_iter()
        .map(|seed| {
            let mut uniform = uniforms(1000 + seed);
            let truth = [
                1.4e7 + 1.2e7 * uniform(),
                1e5 + 2e5 * uniform(),
                1.6e11 + 1e11 * uniform(),
            ];
            let mut case = damped();
            for (key, value) in GROUND_AND_RAMP.iter().zip(truth) {
                case = case.with(key, value).unwrap();
            }
            let clean = record_of(&case, model, ACCELEROMETERS, 2e-4, 0.195);
            let record = with_noise(&clean, seed);
            // From the reference values, not from the truth.
            (
                truth.to_vec(),
                fit_of(&damped(), "complete", &record, GROUND_AND_RAMP),
            )
        })
        .collect();
    let mut covered = [0; 3];
    let mut worst = [0.0f64; 3];
    for (truth, found) in &repetitions {
        assert!(found.converged, "{}", found.stopped);
        assert!(found.unidentifiable.is_empty());
        assert!(found.within_noise, "{:?}", found.channels);
        assert!(
            found.channels.iter().all(|c| c.resolved),
            "{:?}",
            found.channels
        );
        for k in 0..3 {
            let e = &found.estimates[k];
            worst[k] = worst[k].max((e.value / truth[k] - 1.0).abs());
            let [lo, hi] = e.ci95.unwrap();
            if lo <= truth[k] && truth[k] <= hi {
                covered[k] += 1;
            }
        }
    }
    let (truth, first) = &repetitions[0];
    for (k, e) in first.estimates.iter().enumerate() {
        eprintln!(
            "{}: truth {:.6e}, estimate {:.6e}, 95 % interval [{:.6e}, {:.6e}], std error {:.3e}",
            e.key,
            truth[k],
            e.value,
            e.ci95.unwrap()[0],
            e.ci95.unwrap()[1],
            e.std_error.unwrap()
        );
    }
    let launches: Vec<usize> = repetitions.iter().map(|(_, f)| f.launches).collect();
    eprintln!(
        "largest relative errors {worst:?}, covered {covered:?} of 100, launches {}..{} (mean {:.1})",
        launches.iter().min().unwrap(),
        launches.iter().max().unwrap(),
        launches.iter().sum::<usize>() as f64 / 100.0
    );
    for k in 0..3 {
        assert!(worst[k] < 0.02, "{}: {:e}", GROUND_AND_RAMP[k], worst[k]);
        assert!(covered[k] >= 90, "{}: {}", GROUND_AND_RAMP[k], covered[k]);
    }
}

#[test]
fn a_mass_and_a_stiffness_from_a_static_reading_are_reported_as_unidentifiable() {
    let model = registry::resolve("complete", None).unwrap();
    let keys = ["chassis_mass", "ground_stiffness"];
    // One transducer at rest: the compression under A, read five times.
    let rest = record_of(&damped(), model, &["ground_compression_a_m"], 1e-3, 0.0);
    let mut record = rest.clone();
    record.t = vec![0.0; 5];
    record.channels[0].1 = vec![rest.channels[0].1[0]; 5];
    let found = fit_of(&damped(), "complete", &with_noise(&record, 7), &keys);
    eprintln!("{:#?}", found.unidentifiable);
    assert!(
        found.condition_number > 1e10,
        "{:e}",
        found.condition_number
    );
    assert_eq!(found.unidentifiable.len(), 1);
    let direction = &found.unidentifiable[0].direction;
    assert_eq!(direction.len(), 2);
    assert!(found.estimates.iter().all(|e| e.std_error.is_none()));
    // The compression stays put along d ln k / d ln m = −(∂ ln δ/∂ ln m)/(∂ ln δ/∂ ln k):
    // both by central differences of whole launches, at the point the fit ended at.
    let h = 1e-4;
    let compression = |m: f64, k: f64| {
        let case = damped()
            .with("chassis_mass", m)
            .unwrap()
            .with("ground_stiffness", k)
            .unwrap();
        record_of(&case, model, &["ground_compression_a_m"], 1e-3, 0.0).channels[0].1[0]
    };
    let (m, k) = (found.estimates[0].value, found.estimates[1].value);
    let by_m = (compression(m * (1.0 + h), k) / compression(m * (1.0 - h), k)).ln() / (2.0 * h);
    let by_k = (compression(m, k * (1.0 + h)) / compression(m, k * (1.0 - h))).ln() / (2.0 * h);
    let (_, along_k) = direction
        .iter()
        .find(|(key, _)| key == "ground_stiffness")
        .unwrap();
    let (_, along_m) = direction
        .iter()
        .find(|(key, _)| key == "chassis_mass")
        .unwrap();
    let ratio = along_k / along_m;
    eprintln!(
        "d ln k / d ln m along the direction {ratio}, by the statics {}",
        -by_m / by_k
    );
    assert!(
        (ratio + by_m / by_k).abs() < 1e-6,
        "{ratio} against {}",
        -by_m / by_k
    );
}

#[test]
fn a_poorer_model_fitted_to_a_richer_ones_record_reports_the_misfit() {
    // A record of the ramp with four shape functions, fitted with the paper's model.
    let model = registry::resolve("complete_4", None).unwrap();
    let record = with_noise(
        &record_of(&Case::reference(), model, ACCELEROMETERS, 2e-4, 0.195),
        3,
    );
    let keys = ["ground_stiffness", "ramp_modulus"];
    let poorer = fit_of(&Case::reference(), "paper", &record, &keys);
    for c in &poorer.channels {
        eprintln!(
            "{}: residual {:.3e}, noise {:.3e}, autocorrelation {:.3} (limit {:.3})",
            c.channel,
            c.residual_rms,
            c.noise_estimate,
            c.residual_autocorrelation,
            c.autocorrelation_limit
        );
    }
    assert!(!poorer.within_noise);
    // The model that made the record meets it within its noise.
    let richer = fit_of(&Case::reference(), "complete_4", &record, &keys);
    assert!(richer.within_noise, "{:?}", richer.channels);
}

#[test]
fn a_channel_the_record_does_not_resolve_is_flagged() {
    // The tip's acceleration of a ramp of six shape functions, sampled every 2 ms: its high
    // modes alias into what looks like white noise, whatever the modulus.
    let model = registry::resolve("complete_6", None).unwrap();
    let channel = "tip_deflection_acceleration_m_s2";
    let record = record_of(&Case::reference(), model, &[channel], 2e-3, 0.19);
    let start = Case::reference().with("ramp_modulus", 2.3e11).unwrap();
    let found = fit_of(&start, "complete_6", &record, &["ramp_modulus"]);
    let c = &found.channels[0];
    eprintln!(
        "noise estimate {:e} of spread {:e}",
        c.noise_estimate, c.spread
    );
    assert!(!c.resolved);
    // The tip's deflection, sampled as sparsely, is resolved and gives the modulus back.
    let record = record_of(&Case::reference(), model, &["tip_deflection_m"], 2e-3, 0.19);
    let found = fit_of(&start, "complete_6", &record, &["ramp_modulus"]);
    assert!(found.channels[0].resolved);
    assert!(
        (found.estimates[0].value / 2.1e11 - 1.0).abs() < 1e-6,
        "{}",
        found.estimates[0].value
    );
}

/// The record of the issue that found the log-space trap: `complete_3` at ground stiffness
/// 3.1e7, ground damping 6e4 and ramp modulus 1.9e11; the compressions under A and D and the
/// tip every 0.5 ms to the exit, with noise at 20 dB. Fitted from the reference stiffness and
/// modulus, the damping, which the first steps pushed to 1e-43 in ln p ("not identifiable",
/// the other intervals excluding the truth), now comes back and is found with the others; and
/// a start too far off ends at its search's end, and says so.
#[test]
fn a_key_pushed_towards_zero_early_comes_back_and_one_at_its_search_end_says_so() {
    let model = registry::resolve("complete_3", None).unwrap();
    let truth = [3.1e7, 6e4, 1.9e11];
    let mut case = Case::reference();
    for (key, value) in GROUND_AND_RAMP.iter().zip(truth) {
        case = case.with(key, value).unwrap();
    }
    let channels = [
        "ground_compression_a_m",
        "ground_compression_d_m",
        "tip_deflection_m",
    ];
    let record = with_noise(&record_of(&case, model, &channels, 5e-4, 1.0), 3);
    let start = Case::reference().with("ground_damping", 6e4).unwrap();
    let found = fit_of(&start, "complete_3", &record, GROUND_AND_RAMP);
    for (e, truth) in found.estimates.iter().zip(truth) {
        eprintln!(
            "{}: truth {truth:e}, estimate {:e}, interval {:?}",
            e.key, e.value, e.ci95
        );
        assert!(e.at_bound.is_none(), "{}: {:?}", e.key, e.at_bound);
        assert!(
            (e.value / truth - 1.0).abs() < 0.05,
            "{}: {:e}",
            e.key,
            e.value
        );
    }
    assert!(
        found.converged && found.unidentifiable.is_empty(),
        "{found:#?}"
    );
    assert!(found.within_noise, "{:?}", found.channels);
    let [lo, hi] = found.estimates[1].ci95.unwrap();
    assert!(
        lo <= truth[1] && truth[1] <= hi,
        "damping interval [{lo:e}, {hi:e}]"
    );

    let far = Case::reference().with("ground_damping", 1.0).unwrap();
    let found = fit_of(&far, "complete_3", &record, GROUND_AND_RAMP);
    let end = found.estimates[1].at_bound.as_deref().unwrap_or_default();
    assert!(
        end.contains("upper end of its search"),
        "{:?}",
        found.estimates[1]
    );
    assert!((found.estimates[1].value / 1e3 - 1.0).abs() < 1e-9);
}
