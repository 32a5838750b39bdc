//! Salvos against what they must reduce to: one rocket is `simulate`; the launcher between
//! rockets decays at the damping ratios the linearisation reports; the energy carries across
//! a departure with the rocket taking its own; and after a long, damped interval every rocket
//! sees the launch from rest.

use launcher::launch::{evaluate_at, simulate, simulate_from, Settings};
use launcher::model::registry;
use launcher::studies::modes::linearise;
use launcher::studies::salvo::{carry, free_twin, salvo, End, Rocket};
use launcher::Case;

/// The reference launcher with every dashpot on.
fn damped() -> Case {
    let mut case = Case::reference();
    for (k, v) in [
        ("ramp_damping", 1e-4),
        ("ground_damping", 2e4),
        ("girder_damping", 1e4),
    ] {
        case = case.with(k, v).unwrap();
    }
    case
}

fn rockets(n: usize, interval: f64) -> Vec<Rocket> {
    (0..n)
        .map(|k| Rocket {
            mass: 274.0,
            thrust_scale: 1.0,
            ignition: k as f64 * interval,
            tube: None,
        })
        .collect()
}

#[test]
fn a_salvo_of_one_rocket_is_a_launch() {
    // Its spread: no later round, no deviation.
    let one = salvo(
        &Case::reference(),
        registry::resolve("complete", None).unwrap(),
        &Settings::default(),
        &rockets(1, 0.0),
        End::After(0.0),
    )
    .unwrap();
    for e in &one.exit_spread {
        assert!(
            e.std == 0.0 && e.worst_later.is_none() && e.mean == e.first,
            "{e:?}"
        );
        assert!((e.rms - e.first.abs()).abs() <= 1e-15 * e.rms, "{e:?}");
    }
    assert!(!one.exit_spread.is_empty());
    let model = registry::resolve("complete", None).unwrap();
    let settings = Settings::default();
    let s = salvo(
        &damped(),
        model,
        &settings,
        &rockets(1, 0.0),
        End::After(0.3),
    )
    .unwrap();
    let l = simulate(&damped(), model, &settings).unwrap().summary;
    let r = &s.rockets[0];
    let rel = |a: Option<f64>, b: Option<f64>| ((a.unwrap() - b.unwrap()) / b.unwrap()).abs();
    eprintln!(
        "one rocket: exit time {:e}, tip velocity {:e} relative",
        rel(r.exit_time_s, l.exit_time_s),
        rel(r.tip_velocity_at_exit_m_s, l.tip_velocity_at_exit_m_s)
    );
    assert!(rel(r.exit_time_s, l.exit_time_s) < 1e-9, "{r:?}");
    assert!(rel(r.exit_speed_m_s, l.exit_speed_m_s) < 1e-9);
    assert!(rel(r.tip_velocity_at_exit_m_s, l.tip_velocity_at_exit_m_s) < 1e-9);
    assert!(rel(r.ramp_rate_at_exit_rad_s, l.ramp_rate_at_exit_rad_s) < 1e-9);
    assert_eq!(r.riding_mass_kg, 0.0);
    assert!(s.stable && s.end_time_s >= l.exit_time_s.unwrap() + 0.3 - 1e-12);
    // The rocket's loads are the launch's; the salvo's also cover the 0.3 s after the exit,
    // so each of its extremes is at least as extreme.
    for key in [
        "max_support_force_a_n",
        "max_girder_force_n",
        "max_ramp_bending_stress_pa",
    ] {
        let (rocket, launch) = (
            r.loads.get(key).unwrap(),
            l.extremes.loads.get(key).unwrap(),
        );
        assert!(
            (rocket / launch - 1.0).abs() < 1e-9,
            "{key}: {rocket} vs {launch}"
        );
        assert!(
            s.loads.get(key).unwrap().abs() >= rocket.abs() * (1.0 - 1e-12),
            "{key}"
        );
    }
    let (whole, rocket) = (
        s.loads.get("min_support_force_a_n").unwrap(),
        r.loads.get("min_support_force_a_n").unwrap(),
    );
    assert!(whole <= rocket);
    assert_eq!(s.ramp_stress_within_allowable, Some(true));
}

#[test]
fn the_free_launcher_decays_at_the_damping_ratio_of_its_modes() {
    let model = registry::resolve("complete", None).unwrap();
    let free = free_twin(model).unwrap();
    let case = damped();
    let lin = linearise(&case, free, None).unwrap();
    let m = &lin.modes;
    let n = m.coordinates.len();
    // Start displaced along the first mode, small enough to stay linear.
    let q0: Vec<f64> = m.static_state.iter().map(|(_, v)| *v).collect();
    assert_eq!(q0.len(), n);
    let shape = &m.modes[0];
    let scale = 1e-6 / shape.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut start = vec![0.0; 2 * n];
    for i in 0..n {
        start[i] = q0[i] + scale * shape[i];
    }
    let settings = Settings {
        rtol: 1e-11,
        atol: 1e-16,
        output_step: Some(1e-4),
        ..Settings::default()
    };
    let c = launcher::launch::coast_from(&case, free, &settings, &start, (0.0, 1.5), None).unwrap();
    // The coordinate that carries the mode most, relative to rest; its successive maxima.
    let i = (0..n)
        .max_by(|&a, &b| shape[a].abs().total_cmp(&shape[b].abs()))
        .unwrap();
    let x: Vec<(f64, f64)> = c
        .series
        .rows
        .iter()
        .map(|r| (r[0], (r[1 + i] - q0[i]) * shape[i].signum()))
        .collect();
    let peaks: Vec<(f64, f64)> = x
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1 && w[1].1 > 0.0)
        .map(|w| w[1])
        .collect();
    assert!(peaks.len() >= 8, "{} peaks", peaks.len());
    let cycles = (peaks.len() - 1) as f64;
    let delta = (peaks[0].1 / peaks[peaks.len() - 1].1).ln() / cycles;
    let zeta = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
    let expected = m.damped_modes[0].damping_ratio.unwrap();
    eprintln!(
        "decrement over {cycles} cycles: zeta {zeta:.6} against {expected:.6} ({:+.2e})",
        zeta / expected - 1.0
    );
    assert!(
        (zeta / expected - 1.0).abs() < 0.03,
        "logarithmic decrement gives zeta {zeta}, modes {expected}"
    );
    let period = (peaks[peaks.len() - 1].0 - peaks[0].0) / cycles;
    let damped_frequency = m.frequencies_hz[0] * (1.0 - expected * expected).sqrt();
    assert!(
        (1.0 / period / damped_frequency - 1.0).abs() < 2e-3,
        "period {period} against {damped_frequency} Hz"
    );
}

#[test]
fn energy_carries_across_a_departure_and_the_rocket_leaves_with_its_own() {
    let model = registry::resolve("complete", None).unwrap();
    let free = free_twin(model).unwrap();
    // Rocket 1 leaves with two more riding at the pivot.
    let case = damped()
        .with("riding_mass", 548.0)
        .unwrap()
        .with("rocket_mass", 274.0)
        .unwrap();
    let launch = simulate_from(&case, model, &Settings::default(), None).unwrap();
    let at_exit = &launch.final_state;
    let launch_end = evaluate_at(&case, model, at_exit).unwrap();
    let (t, v) = (launch_end.kinetic, launch_end.potential);
    let carried = carry(model, at_exit, free);
    let free_start = evaluate_at(&case, free, &carried).unwrap();
    let (t_free, v_free) = (free_start.kinetic, free_start.potential);
    // The rocket's own: ½ m |ṙ|² + m g z at the ramp's tip.
    let (x, z) = (
        launch_end.output("rocket_x").unwrap(),
        launch_end.output("rocket_z").unwrap(),
    );
    let kinetic = 0.5 * 274.0 * (x.1 * x.1 + z.1 * z.1);
    let potential = 274.0 * 9.81 * z.0;
    eprintln!(
        "departure: kinetic {:e}, potential {:e} relative",
        ((t - kinetic) - t_free).abs() / t,
        ((v - potential) - v_free).abs() / v.abs()
    );
    assert!(
        ((t - kinetic) - t_free).abs() < 1e-9 * t,
        "kinetic: launch {t} - rocket {kinetic} against free {t_free}"
    );
    assert!(
        ((v - potential) - v_free).abs() < 1e-9 * v.abs().max(potential.abs()),
        "potential: launch {v} - rocket {potential} against free {v_free}"
    );
}

#[test]
fn after_a_long_damped_interval_every_rocket_sees_the_launch_from_rest() {
    let model = registry::resolve("complete", None).unwrap();
    let settings = Settings::default();
    let s = salvo(
        &damped(),
        model,
        &settings,
        &rockets(3, 30.0),
        End::After(0.0),
    )
    .unwrap();
    let mut alone_rates = vec![];
    for (k, r) in s.rockets.iter().enumerate() {
        // From rest with the rockets still to fire riding at the pivot.
        let riding = 274.0 * (2 - k) as f64;
        let alone = simulate(
            &damped().with("riding_mass", riding).unwrap(),
            model,
            &settings,
        )
        .unwrap()
        .summary;
        let exit = r.exit_time_s.unwrap() - r.ignition_time_s;
        assert!(
            (exit / alone.exit_time_s.unwrap() - 1.0).abs() < 1e-8,
            "rocket {}: {exit} against {:?}",
            k + 1,
            alone.exit_time_s
        );
        let (a, b) = (
            r.tip_velocity_at_exit_m_s.unwrap(),
            alone.tip_velocity_at_exit_m_s.unwrap(),
        );
        eprintln!(
            "rocket {}: exit time {:e}, tip velocity {:e} relative",
            k + 1,
            exit / alone.exit_time_s.unwrap() - 1.0,
            a / b - 1.0
        );
        assert!(
            (a / b - 1.0).abs() < 1e-6,
            "rocket {}: {a} against {b}",
            k + 1
        );
        assert_eq!(r.riding_mass_kg, riding);
        alone_rates.push(alone.ramp_rate_at_exit_rad_s.unwrap());
    }
    // The spread of the exit disturbance over the rounds is that of the three launches from
    // rest (each lighter by the rockets gone): their mean, rms and deviation, and the round
    // farthest from the first.
    let n = alone_rates.len() as f64;
    let mean = alone_rates.iter().sum::<f64>() / n;
    let rms = (alone_rates.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    let std = (alone_rates.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    let spread = s
        .exit_spread
        .iter()
        .find(|e| e.key == "ramp_rate_at_exit_rad_s")
        .unwrap();
    eprintln!("{spread:?}; from the launches alone: mean {mean:e}, rms {rms:e}, std {std:e}");
    for (got, want) in [
        (spread.mean, mean),
        (spread.rms, rms),
        (spread.first, alone_rates[0]),
    ] {
        assert!((got - want).abs() < 1e-6 * rms, "{got} against {want}");
    }
    assert!(
        (spread.std - std).abs() < 1e-4 * std,
        "{} against {std}",
        spread.std
    );
    let farthest =
        if (alone_rates[1] - alone_rates[0]).abs() > (alone_rates[2] - alone_rates[0]).abs() {
            2
        } else {
            3
        };
    assert_eq!(spread.worst_later_round, Some(farthest));
    assert!(s
        .exit_spread
        .iter()
        .any(|e| e.key == "tip_velocity_at_exit_m_s"));
}

#[test]
fn bad_salvos_are_refused_by_name() {
    let model = registry::resolve("complete", None).unwrap();
    let paper = registry::resolve("paper", None).unwrap();
    let settings = Settings::default();
    let case = damped();
    let err =
        |r: Result<launcher::studies::salvo::Salvo, launcher::Error>| r.unwrap_err().to_string();
    let e = err(salvo(
        &case,
        paper,
        &settings,
        &rockets(2, 1.0),
        End::After(0.0),
    ));
    assert!(e.contains("launcher-only twin"), "{e}");
    let e = err(salvo(
        &case,
        model,
        &settings,
        &rockets(2, 0.1),
        End::After(0.0),
    ));
    assert!(e.contains("before rocket 1 leaves the ramp"), "{e}");
    let mut back = rockets(2, 1.0);
    back[1].ignition = 0.0;
    let e = err(salvo(&case, model, &settings, &back, End::After(0.0)));
    assert!(e.contains("give increasing times"), "{e}");
    let riding = case.with("riding_mass", 100.0).unwrap();
    let e = err(salvo(
        &riding,
        model,
        &settings,
        &rockets(2, 1.0),
        End::After(0.0),
    ));
    assert!(
        e.contains("riding_mass") && e.contains("`rocket_masses`"),
        "{e}"
    );
    // A launcher file that states the default, nothing riding, is the same salvo.
    let stated = case.with("riding_mass", 0.0).unwrap();
    let plain = salvo(&case, model, &settings, &rockets(2, 1.0), End::After(0.0)).unwrap();
    let same = salvo(&stated, model, &settings, &rockets(2, 1.0), End::After(0.0)).unwrap();
    assert_eq!(plain.rockets[1].exit_time_s, same.rockets[1].exit_time_s);
}

/// The schedule's clock is kept: a salvo that starts at 0.5 s is the salvo that starts at 0,
/// half a second later, the launcher resting until its first ignition.
#[test]
fn a_schedule_keeps_its_own_clock() {
    let model = registry::resolve("complete", None).unwrap();
    let settings = Settings::default();
    let from_zero = salvo(
        &damped(),
        model,
        &settings,
        &rockets(2, 0.5),
        End::After(0.2),
    )
    .unwrap();
    let mut later = rockets(2, 0.5);
    for r in &mut later {
        r.ignition += 0.5;
    }
    let shifted = salvo(&damped(), model, &settings, &later, End::After(0.2)).unwrap();
    let close = |a: Option<f64>, b: Option<f64>, what: &str| {
        let (a, b) = (a.unwrap(), b.unwrap());
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1e-3),
            "{what}: {a} against {b}"
        );
    };
    for (a, b) in from_zero.rockets.iter().zip(&shifted.rockets) {
        assert_eq!(b.ignition_time_s, a.ignition_time_s + 0.5);
        close(b.exit_time_s, a.exit_time_s.map(|t| t + 0.5), "exit time");
        close(b.exit_speed_m_s, a.exit_speed_m_s, "exit speed");
        close(
            b.tip_velocity_at_exit_m_s,
            a.tip_velocity_at_exit_m_s,
            "tip velocity at exit",
        );
        close(
            b.min_ground_compression_a_m,
            a.min_ground_compression_a_m,
            "min compression at A",
        );
    }
    assert!((shifted.end_time_s - from_zero.end_time_s - 0.5).abs() < 1e-9);
    assert_eq!(shifted.rockets[0].ignition_time_s, 0.5);
}

/// `identify` (ERA) finds in the free decay after a launch's exit the damped modes that the
/// linearisation of the free launcher predicts: frequencies within 0.5 %, damping ratios
/// within 5 %.
#[test]
fn identification_of_the_decay_after_the_exit_recovers_the_modes() {
    use launcher::studies::{identify::identify, record::Record};
    let model = registry::resolve("complete", None).unwrap();
    let free = free_twin(model).unwrap();
    let case = damped();
    let launch = simulate(&case, model, &Settings::default()).unwrap();
    let start = carry(model, &launch.final_state, free);
    let settings = Settings {
        rtol: 1e-11,
        atol: 1e-16,
        output_step: Some(5e-4),
        ..Settings::default()
    };
    let c = launcher::launch::coast_from(&case, free, &settings, &start, (0.0, 1.0), None).unwrap();
    let channels: Vec<(String, Vec<f64>)> = free
        .outputs
        .iter()
        .map(|o| {
            let k = c
                .series
                .columns
                .iter()
                .position(|col| col.key.starts_with(&format!("{}_", o.key)))
                .unwrap();
            (
                o.key.to_string(),
                c.series.rows.iter().map(|r| r[k]).collect(),
            )
        })
        .collect();
    let record = Record {
        t: c.series.rows.iter().map(|r| r[0]).collect(),
        channels,
    };
    let predicted = linearise(&case, free, None).unwrap().modes.damped_modes;
    let oscillating: Vec<_> = predicted
        .iter()
        .filter(|d| d.kind == "oscillating")
        .collect();
    // With white noise at 20 dB (an RMS a tenth of each channel's), the frequencies within
    // 0.5 % still.
    let mut noisy = record.clone();
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for (_, v) in &mut noisy.channels {
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let rms = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        for x in v.iter_mut() {
            let (u1, u2) = (uniform().max(1e-300), uniform());
            *x += 0.1 * rms * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
        }
    }
    let heard = identify(&noisy, None).unwrap();
    eprintln!("noisy: order {}, {:?}", heard.order, heard.modes);
    for p in &oscillating {
        let df = heard
            .modes
            .iter()
            .map(|m| m.damped_frequency_hz / p.damped_frequency_hz - 1.0)
            .min_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap();
        assert!(
            df.abs() < 5e-3,
            "noisy, {}: frequency off by {df:+.2e}",
            p.dominant
        );
    }
    let found = identify(&record, None).unwrap();
    assert_eq!(found.modes.len(), oscillating.len(), "{:?}", found.modes);
    eprintln!(
        "order {}, singular values {:?}",
        found.order, found.singular_values
    );
    for m in &found.modes {
        eprintln!("{m:?}");
    }
    for p in oscillating {
        let nearest = found
            .modes
            .iter()
            .min_by(|a, b| {
                (a.damped_frequency_hz - p.damped_frequency_hz)
                    .abs()
                    .total_cmp(&(b.damped_frequency_hz - p.damped_frequency_hz).abs())
            })
            .unwrap();
        let df = nearest.damped_frequency_hz / p.damped_frequency_hz - 1.0;
        let dz = nearest.damping_ratio / p.damping_ratio.unwrap() - 1.0;
        eprintln!(
            "{}: {:.4} Hz, zeta {:.5} against {:.4} Hz, zeta {:.5} ({df:+.2e}, {dz:+.2e})",
            p.dominant,
            nearest.damped_frequency_hz,
            nearest.damping_ratio,
            p.damped_frequency_hz,
            p.damping_ratio.unwrap()
        );
        assert!(
            df.abs() < 5e-3,
            "{}: frequency off by {df:+.2e}",
            p.dominant
        );
        assert!(
            dz.abs() < 5e-2,
            "{}: damping ratio off by {dz:+.2e}",
            p.dominant
        );
    }
}

/// A launch followed after its exit (`after_exit_s`) is the whole event: its extremes after
/// the exit are those of a one-round salvo run to the same end, every one of them timed after
/// the exit; and over the whole event nothing is smaller than on the ramp alone (here the
/// least compression under A and the largest cylinder force both come after the exit).
#[test]
fn a_launch_followed_after_its_exit_is_a_one_round_salvo() {
    let model = registry::resolve("complete", Some(2)).unwrap();
    let follow = Settings {
        after_exit_s: 0.5,
        ..Settings::default()
    };
    let l = simulate(&damped(), model, &follow).unwrap();
    let s = &l.summary;
    let exit = s.exit_time_s.unwrap();
    let after = s.after_exit.as_ref().expect("followed after the exit");
    assert_eq!(after.free_model, "complete_free_2");
    assert!((after.until_s - (exit + 0.5)).abs() < 1e-12);
    let one = salvo(
        &damped(),
        model,
        &Settings::default(),
        &rockets(1, 0.0),
        End::After(0.5),
    )
    .unwrap();
    let whole = |on: Option<f64>, off: Option<f64>| on.unwrap().min(off.unwrap());
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
    let min_a = whole(
        s.extremes.min_ground_compression_a_m,
        after.extremes.min_ground_compression_a_m,
    );
    let min_d = whole(
        s.extremes.min_ground_compression_d_m,
        after.extremes.min_ground_compression_d_m,
    );
    assert!(
        close(min_a, one.min_ground_compression_a_m.unwrap()),
        "{min_a} {:?}",
        one.min_ground_compression_a_m
    );
    assert!(
        close(min_d, one.min_ground_compression_d_m.unwrap()),
        "{min_d} {:?}",
        one.min_ground_compression_d_m
    );
    for key in [
        "max_cylinder_force_n",
        "max_abs_ramp_bending_moment_n_m",
        "max_girder_force_n",
    ] {
        let on = s.extremes.loads.get(key).unwrap();
        let off = after.extremes.loads.get(key).unwrap();
        let both = if on.abs() >= off.abs() { on } else { off };
        let salvo = one.loads.get(key).unwrap();
        assert!(
            close(both, salvo),
            "{key}: launch {on}, after the exit {off}, salvo {salvo}"
        );
        let at = after
            .extremes
            .loads
            .get(&key.replace("_n_m", "_time_s").replace("_n", "_time_s"))
            .unwrap();
        assert!(
            at >= exit,
            "{key} after the exit at {at} s, the exit at {exit} s"
        );
    }
    assert!(
        after.extremes.min_ground_compression_a_m.unwrap()
            < s.extremes.min_ground_compression_a_m.unwrap()
    );
    assert!(
        after.extremes.loads.get("max_cylinder_force_n").unwrap()
            > s.extremes.loads.get("max_cylinder_force_n").unwrap()
    );
    assert_eq!(s.stable_after_exit, Some(true));
    // A model without a launcher-only twin says that it could not follow.
    let paper = simulate(&damped(), registry::info("paper").unwrap(), &follow).unwrap();
    assert!(paper.summary.after_exit.is_none());
    assert!(
        paper
            .summary
            .warnings
            .iter()
            .any(|w| w.contains("not followed") && w.contains("launcher-only twin")),
        "{:?}",
        paper.summary.warnings
    );
}

/// The free motion after the exit stops once it has settled (no watched quantity can pass the
/// extremes it reached, by the bound of its modal energies): a damped launcher settles long
/// before a cap of 3 s, with every extreme after the exit, and its time, the same as when it is
/// followed to the cap; an undamped one runs to the cap.
#[test]
fn the_free_motion_stops_once_settled_and_loses_no_extreme() {
    let follow = |case: &Case, model: &str, margin: f64| {
        let settings = Settings {
            after_exit_s: 3.0,
            settle_margin: margin,
            ..Settings::default()
        };
        let l = simulate(case, registry::info(model).unwrap(), &settings).unwrap();
        (
            l.summary.exit_time_s.unwrap(),
            l.summary.after_exit.unwrap(),
        )
    };
    for model in ["complete_2", "complete_4"] {
        let (exit, settled) = follow(&damped(), model, 1.25);
        let (_, whole) = follow(&damped(), model, 0.0);
        println!(
            "{model}: settled {} s after the exit",
            settled.until_s - exit
        );
        assert!(
            settled.settled && settled.until_s < exit + 2.0,
            "{model}: {}",
            settled.until_s
        );
        assert!(!whole.settled && (whole.until_s - (exit + 3.0)).abs() < 1e-9);
        assert_eq!(settled.extremes, whole.extremes, "{model}");
        assert_eq!(settled.lift_off, whole.lift_off);
    }
    let (exit, undamped) = follow(&Case::reference(), "complete", 1.25);
    assert!(!undamped.settled && (undamped.until_s - (exit + 3.0)).abs() < 1e-9);
}

/// An interval scan is refined around its peaks (a peak between two coarse points is found),
/// says when its step is coarse against the launcher's slowest period, and says when its
/// best interval lies on a flat floor (set by the first rocket, fired from rest).
#[test]
fn an_interval_scan_refines_its_peaks_and_says_what_its_table_does_not() {
    use launcher::studies::salvo::{interval_scan, refined_scan, scan_notes, REFINE_POINTS};
    let model = registry::resolve("complete", None).unwrap();
    let settings = Settings::default();
    let four = rockets(4, 0.0);
    let intervals: Vec<f64> = (0..16).map(|i| 0.25 + 0.05 * i as f64).collect();
    let coarse = interval_scan(&damped(), model, &settings, &four, &intervals).unwrap();
    let peaks = (1..coarse.len() - 1)
        .filter(|&i| {
            let r = coarse[i].worst_ramp_rate_rad_s;
            coarse[i - 1].worst_ramp_rate_rad_s < r && coarse[i + 1].worst_ramp_rate_rad_s <= r
        })
        .count();
    let worst = |s: &[launcher::studies::salvo::ScanPoint]| {
        s.iter()
            .map(|p| p.worst_ramp_rate_rad_s)
            .fold(0.0f64, f64::max)
    };
    let coarse_worst = worst(&coarse);
    let fine = refined_scan(&damped(), model, &settings, &four, coarse).unwrap();
    assert!(peaks > 0);
    assert_eq!(fine.len(), 16 + 2 * REFINE_POINTS * peaks);
    assert!(fine.windows(2).all(|w| w[0].interval_s < w[1].interval_s));
    assert!(worst(&fine) >= coarse_worst);
    let free = free_twin(model).unwrap();
    let lin = linearise(
        &damped().with("riding_mass", 3.0 * 274.0).unwrap(),
        free,
        None,
    )
    .unwrap();
    let periods = lin.modes.periods_s();
    let notes = scan_notes(&fine, 0.05, &periods);
    assert!(
        notes.iter().any(|n| n.contains("coarse against")),
        "{notes:?}"
    );
    assert!(notes.iter().any(|n| n.contains("flat floor")), "{notes:?}");
    let slowest = periods.iter().copied().fold(0.0f64, f64::max);
    assert!(!scan_notes(&fine, slowest / 10.0, &periods)
        .iter()
        .any(|n| n.contains("coarse")));
}
