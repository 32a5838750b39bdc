//! `salvo`: read the rockets and their firing times, run the salvo (or a scan of the firing
//! interval), write its files.

use std::process::ExitCode;

use super::args::SalvoArgs;
use super::commands::{note_unused, write_case};
use launcher::error::Error;
use launcher::model::registry;
use launcher::output::files::{print, OutputDir};
use launcher::output::json::fixed;
use launcher::output::plots::{save, Chart, Curve, Mark};
use launcher::output::quantities::PLOTS;
use launcher::output::tables::{csv_line, series_csv};
use launcher::studies::firing_order::{search, Order, EXHAUSTIVE};
use launcher::studies::modes::linearise;
use launcher::studies::salvo::{
    free_twin, interval_scan, intervals_to_avoid, quiet_intervals, refined_scan, salvo, scan_notes,
    End, Rocket, Salvo, ScanPoint,
};

/// A list of numbers given to `option`, one per rocket.
fn per_rocket(text: &str, option: &str, k: usize) -> Result<Vec<f64>, Error> {
    let values = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    Error::usage(
                        option,
                        format!("{option}: `{}` is not a finite number", v.trim()),
                    )
                })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if values.len() != k {
        return Err(Error::usage(
            option,
            format!(
                "{option} gives {} values for {k} rockets (--rockets {k})",
                values.len()
            ),
        ));
    }
    Ok(values)
}

/// `salvo --best-order`: the firing order of the tubes with the smallest worst exit
/// disturbance, against firing them in the order given.
fn best_order(
    a: &SalvoArgs,
    case: &launcher::Case,
    model: &'static launcher::model::ModelInfo,
    settings: &launcher::launch::Settings,
    (tubes, times, mass, thrust_scale): (&Option<Vec<[f64; 2]>>, &[f64], f64, f64),
) -> Result<ExitCode, Error> {
    let Some(tubes) = tubes else {
        return Err(Error::usage(
            "--best-order",
            "--best-order orders the tubes: give them with --tubes Y1:Z1,Y2:Z2,...",
        ));
    };
    if a.interval.is_none() || a.rocket_masses.is_some() || a.thrust_scales.is_some() {
        return Err(Error::usage(
            "--best-order",
            "--best-order fires alike rockets at one --interval (not --schedule, --rocket-masses or --thrust-scales)",
        ));
    }
    let interval = times.get(1).copied().unwrap_or(1.0);
    let rocket = Rocket {
        mass,
        thrust_scale,
        ignition: 0.0,
        tube: None,
    };
    let objective = a.order_objective.into();
    let found = search(case, model, settings, tubes, interval, rocket, objective)?;
    if a.json {
        print(&format!(
            "{}\n",
            launcher::output::json::pretty(&serde_json::json!(found))
        ))?;
        return Ok(ExitCode::SUCCESS);
    }
    let show = |o: &Order| {
        let order: Vec<String> = o
            .tubes
            .iter()
            .map(|&i| format!("{}({:+.3}:{:+.3})", i + 1, tubes[i][0], tubes[i][1]))
            .collect();
        format!(
            "{}\n    exit disturbance: worst {:.6e} rad/s, rms {:.6e} rad/s, worst after the first {:.6e} rad/s, {}\n",
            order.join(" "),
            o.worst_rad_s,
            o.rms_rad_s,
            o.worst_later_rad_s,
            if o.stable { "stable" } else { "UNSTABLE" }
        )
    };
    let how = if found.exhaustive {
        format!("every order tried, {} salvos", found.salvos)
    } else {
        format!(
            "a local optimum of pairwise swaps from the order given, {} salvos (every order is tried up to {EXHAUSTIVE} tubes)",
            found.salvos
        )
    };
    print(&format!(
        "Firing order of {} tubes at {interval} s ({how}); a rocket's exit disturbance is its tube direction's angular rate at exit, elevation and azimuth together; an order judged by its {}\n  as given (row by row): {}  best:                  {}  the best order's {} is {:.1} % of the order given's\n",
        tubes.len(),
        objective_name(found.objective),
        show(&found.given),
        show(&found.best),
        objective_name(found.objective),
        100.0 * found.objective.of(&found.best) / found.objective.of(&found.given)
    ))?;
    Ok(ExitCode::SUCCESS)
}

/// What an objective is called in the text.
fn objective_name(o: launcher::studies::firing_order::Objective) -> &'static str {
    use launcher::studies::firing_order::Objective;
    match o {
        Objective::Worst => "worst exit disturbance",
        Objective::Rms => "rms of the exit disturbances",
        Objective::Later => "worst exit disturbance after the first round",
    }
}

/// The tubes given to `--tubes`, `y:z` each, one per rocket.
fn tubes_of(text: &str, k: usize) -> Result<Vec<[f64; 2]>, Error> {
    let bad = |t: &str| {
        Error::usage(
            "--tubes",
            format!(
                "--tubes: `{t}` is not a tube's lateral:vertical offsets in m (such as 0.3:-0.1)"
            ),
        )
    };
    let tubes = text
        .split(',')
        .map(|t| {
            let t = t.trim();
            let (y, z) = t.split_once(':').ok_or_else(|| bad(t))?;
            let number = |v: &str| v.trim().parse::<f64>().ok().filter(|x| x.is_finite());
            Ok([
                number(y).ok_or_else(|| bad(t))?,
                number(z).ok_or_else(|| bad(t))?,
            ])
        })
        .collect::<Result<Vec<_>, Error>>()?;
    if tubes.len() != k {
        return Err(Error::usage(
            "--tubes",
            format!(
                "--tubes gives {} tubes for {k} rockets (--rockets {k})",
                tubes.len()
            ),
        ));
    }
    Ok(tubes)
}

/// `salvo`.
pub fn salvo_command(a: SalvoArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = registry::resolve(&a.model, a.ramp_modes)?;
    note_unused(&case, model);
    if a.rockets == 0 {
        return Err(Error::usage("--rockets", "--rockets must be at least 1"));
    }
    let k = a.rockets;
    let mc = case.for_model(model)?;
    let mass = mc.resolved.get("rocket_mass").unwrap_or(f64::NAN);
    let masses = match &a.rocket_masses {
        Some(t) => per_rocket(t, "--rocket-masses", k)?,
        None => vec![mass; k],
    };
    let scales = match &a.thrust_scales {
        Some(t) => per_rocket(t, "--thrust-scales", k)?,
        None => vec![mc.resolved.thrust_scale; k],
    };
    let tubes = match &a.tubes {
        Some(t) => Some(tubes_of(t, k)?),
        None => None,
    };
    let settings = a.solver.settings(Some(a.output_step));
    let rockets_at = |times: &[f64]| -> Vec<Rocket> {
        (0..k)
            .map(|i| Rocket {
                mass: masses[i],
                thrust_scale: scales[i],
                ignition: times[i],
                tube: tubes.as_ref().map(|t| t[i]),
            })
            .collect()
    };
    let dir = match &a.out {
        Some(p) => Some(OutputDir::create(p)?),
        None => None,
    };
    if let Some(scan) = &a.interval_scan {
        let intervals = parse_scan(scan)?;
        let rockets = rockets_at(&vec![0.0; k]);
        let coarse = interval_scan(&case, model, &settings, &rockets, &intervals)?;
        let points = refined_scan(&case, model, &settings, &rockets, coarse)?;
        let step = intervals.get(1).map_or(0.0, |b| b - intervals[0]);
        // The natural periods of the launcher between the first two rockets.
        let free = free_twin(model)?;
        let riding: f64 = masses[1..].iter().sum();
        let lin = linearise(&case.with("riding_mass", riding)?, free, None)?;
        let periods = lin.modes.periods_s();
        let notes = scan_notes(&points, step, &periods);
        let mut text = scan_text(&points, &periods);
        for note in &notes {
            text.push_str(&format!("note: {note}\n"));
        }
        if let Some(dir) = &dir {
            write_case(dir, &case, &a.case, model, &a.solver.run_options())?;
            dir.write("interval_scan.csv", scan_csv(&points).as_bytes())?;
            scan_figure(dir, &points, &periods)?;
        }
        if a.json {
            let json = serde_json::json!({
                "scan": points,
                "natural_periods_s": periods,
                "intervals_to_avoid_s": intervals_to_avoid(&points),
                "quiet_intervals_s": quiet_intervals(&points),
                "best_interval_s": best(&points),
                "notes": notes,
            });
            print(&format!("{}\n", launcher::output::json::pretty(&json)))?;
        } else {
            print(&text)?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let times = match (&a.schedule, a.interval) {
        (Some(s), _) => per_rocket(s, "--schedule", k)?,
        (None, Some(dt)) => {
            if dt.is_nan() || dt <= 0.0 {
                return Err(Error::usage(
                    "--interval",
                    format!("--interval must be a positive time in seconds (got {dt})"),
                ));
            }
            (0..k).map(|i| i as f64 * dt).collect()
        }
        (None, None) if k == 1 => vec![0.0],
        (None, None) => {
            return Err(Error::usage(
                "--interval",
                "give the firing times: --interval T or --schedule t1,t2,...",
            ))
        }
    };
    if a.best_order {
        return best_order(
            &a,
            &case,
            model,
            &settings,
            (&tubes, &times, masses[0], scales[0]),
        );
    }
    let spacing = if k > 1 {
        (times[k - 1] - times[0]) / (k - 1) as f64
    } else {
        1.0
    };
    let rockets = rockets_at(&times);
    // By default, one more interval (or a second) after the last exit.
    let end = match a.end {
        Some(t) if t.is_finite() => End::At(t),
        Some(t) => {
            return Err(Error::usage(
                "--end",
                format!("--end must be a finite time in seconds (got {t})"),
            ))
        }
        None => End::After(spacing),
    };
    let s = salvo(&case, model, &settings, &rockets, end)?;
    let json = launcher::output::json::pretty(&s);
    let text = salvo_text(&s);
    if let Some(dir) = &dir {
        write_case(dir, &case, &a.case, model, &a.solver.run_options())?;
        dir.write("summary.json", json.as_bytes())?;
        dir.write("summary.txt", text.as_bytes())?;
        dir.write("series.csv", series_csv(&s.series)?.as_bytes())?;
        if a.plot {
            salvo_figures(dir, &s)?;
        }
    }
    if a.json {
        print(&format!("{json}\n"))?;
    } else {
        print(&text)?;
        if let Some(dir) = &dir {
            print(&format!("wrote {}\n", dir.path().display()))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn parse_scan(text: &str) -> Result<Vec<f64>, Error> {
    let bad = |r: &str| Error::usage("--interval-scan", format!("--interval-scan {text}: {r}"));
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected A:B:N"));
    }
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(lo), Some(hi)) = (number(parts[0]), number(parts[1])) else {
        return Err(bad("A and B must be finite times in seconds"));
    };
    let n: usize = parts[2]
        .trim()
        .parse()
        .ok()
        .filter(|&n| (2..=100_000).contains(&n))
        .ok_or_else(|| bad("N must be a count from 2 to 100000"))?;
    if !(lo > 0.0 && hi > lo) {
        return Err(bad("needs 0 < A < B"));
    }
    Ok((0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect())
}

fn best(points: &[ScanPoint]) -> Option<f64> {
    points
        .iter()
        .min_by(|p, q| p.worst_ramp_rate_rad_s.total_cmp(&q.worst_ramp_rate_rad_s))
        .map(|p| p.interval_s)
}

fn scan_csv(points: &[ScanPoint]) -> String {
    let mut o = String::from("interval_s,worst_ramp_rate_rad_s,worst_tip_velocity_m_s,stable\n");
    for p in points {
        o.push_str(&csv_line(&[
            p.interval_s.to_string(),
            p.worst_ramp_rate_rad_s.to_string(),
            p.worst_tip_velocity_m_s.to_string(),
            p.stable.to_string(),
        ]));
    }
    o
}

fn scan_text(points: &[ScanPoint], periods: &[f64]) -> String {
    let mut o = String::from(
        "interval [s]   worst |ramp rate| at exit [rad/s]   worst |tip velocity| at exit [m/s]   stable\n",
    );
    for p in points {
        o.push_str(&format!(
            "{:>12.5}   {:>33.6e}   {:>34.6e}   {}\n",
            p.interval_s, p.worst_ramp_rate_rad_s, p.worst_tip_velocity_m_s, p.stable
        ));
    }
    o.push_str(&format!(
        "natural periods of the launcher between rockets [s]: {}\n",
        periods
            .iter()
            .map(|t| format!("{t:.5}"))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let avoid = intervals_to_avoid(points);
    o.push_str(&format!(
        "intervals to avoid (peaks of the worst ramp rate 50 % above the first rocket's own) [s]: {}\n",
        if avoid.is_empty() {
            "none in the range".to_string()
        } else {
            avoid
                .iter()
                .map(|t| format!("{t:.5}"))
                .collect::<Vec<_>>()
                .join(", ")
        }
    ));
    let quiet = quiet_intervals(points);
    o.push_str(&format!(
        "quiet intervals (worst within 1 % of the first rocket's own) [s]: {}\n",
        quiet
            .iter()
            .map(|(a, b)| if a == b {
                format!("{a:.5}")
            } else {
                format!("{a:.5}-{b:.5}")
            })
            .collect::<Vec<_>>()
            .join(", ")
    ));
    if let Some(b) = best(points) {
        o.push_str(&format!("best interval in the range: {b:.5} s\n"));
    }
    o
}

fn scan_figure(dir: &OutputDir, points: &[ScanPoint], periods: &[f64]) -> Result<(), Error> {
    let (lo, hi) = (
        points.first().map_or(0.0, |p| p.interval_s),
        points.last().map_or(1.0, |p| p.interval_s),
    );
    let mut chart = Chart::new(
        "worst exit disturbance of the salvo against the firing interval",
        "firing interval [s]",
        "worst |ramp rate| at exit [rad/s]",
        vec![Curve {
            label: "worst |ramp rate|".into(),
            points: points
                .iter()
                .map(|p| (p.interval_s, p.worst_ramp_rate_rad_s))
                .collect(),
            shade: None,
        }],
    );
    chart.include_zero = true;
    // Multiples of the two lowest natural periods inside the range.
    for (i, t) in periods.iter().take(2).enumerate() {
        let first = (lo / t).ceil().max(1.0) as usize;
        for m in first..first + 6 {
            let at = m as f64 * t;
            if at > hi || chart.events.len() >= 10 {
                break;
            }
            chart.events.push(Mark {
                at,
                label: format!("{m}·T{}", i + 1),
            });
        }
    }
    for f in ["interval-scan.svg", "interval-scan.png"] {
        dir.claim(f)?;
    }
    save(&dir.path().join("interval-scan"), &chart)?;
    Ok(())
}

fn salvo_text(s: &Salvo) -> String {
    let n = |x: Option<f64>, scale: f64| x.map_or("-".to_string(), |v| fixed(v * scale, 6));
    let mut o = format!(
        "Salvo of {} rockets, {} model (between rockets: {})\n",
        s.rockets.len(),
        s.model,
        s.free_model
    );
    o.push_str(" rocket  ignition [s]  exit [s]    exit speed [m/s]  tip at exit [mm]  tip velocity [m/s]  ramp rate [rad/s]  min ΔA [mm]  min ΔD [mm]\n");
    for (i, r) in s.rockets.iter().enumerate() {
        o.push_str(&format!(
            " {:>6}  {:>12.4}  {:>9}  {:>16}  {:>16}  {:>18}  {:>17}  {:>11}  {:>11}\n",
            i + 1,
            r.ignition_time_s,
            n(r.exit_time_s, 1.0),
            n(r.exit_speed_m_s, 1.0),
            n(r.tip_deflection_at_exit_m, 1e3),
            n(r.tip_velocity_at_exit_m_s, 1.0),
            n(r.ramp_rate_at_exit_rad_s, 1.0),
            n(r.min_ground_compression_a_m, 1e3),
            n(r.min_ground_compression_d_m, 1e3),
        ));
    }
    // Across the plane of fire, where the model has it: each rocket's tube and lateral exit.
    if s.rockets
        .iter()
        .any(|r| r.at_exit.values().any(Option::is_some))
    {
        o.push_str(" rocket  tube y:z [m]      lateral tip [mm]  its velocity [m/s]  yaw rate [rad/s]  rocket lateral velocity [m/s]\n");
        for (i, r) in s.rockets.iter().enumerate() {
            let at = |key: &str| r.at_exit.get(key).copied().flatten();
            let tube = match (r.tube_lateral_offset_m, r.tube_vertical_offset_m) {
                (Some(y), Some(z)) => format!("{y:+.3}:{z:+.3}"),
                _ => "the case's".into(),
            };
            o.push_str(&format!(
                " {:>6}  {:<16}  {:>16}  {:>18}  {:>16}  {:>29}\n",
                i + 1,
                tube,
                n(at("lateral_tip_deflection_at_exit_m"), 1e3),
                n(at("lateral_tip_velocity_at_exit_m_s"), 1.0),
                n(at("yaw_rate_at_exit_rad_s"), 1.0),
                n(at("rocket_lateral_velocity_at_exit_m_s"), 1.0),
            ));
        }
    }
    if s.rockets.len() > 1 && !s.exit_spread.is_empty() {
        o.push_str("exit disturbance over the rounds (the launcher's share of the dispersion):\n");
        o.push_str(&format!(
            " {:<38} {:>13} {:>13} {:>13} {:>13} {:>20}\n",
            "quantity", "first", "mean", "rms", "std", "worst later (round)"
        ));
        for e in &s.exit_spread {
            o.push_str(&format!(
                " {:<38} {:>13.6e} {:>13.6e} {:>13.6e} {:>13.6e} {:>20}\n",
                e.key,
                e.first,
                e.mean,
                e.rms,
                e.std,
                e.worst_later
                    .zip(e.worst_later_round)
                    .map_or("-".into(), |(v, k)| format!("{v:.6e} ({k})")),
            ));
        }
    }
    o.push_str(&format!(
        "over the salvo (to {:.3} s): min ΔA {} mm, min ΔD {} mm, max |tip| {} mm\n",
        s.end_time_s,
        n(s.min_ground_compression_a_m, 1e3),
        n(s.min_ground_compression_d_m, 1e3),
        n(s.max_abs_tip_deflection_m, 1e3)
    ));
    let kn = |key: &str| n(s.loads.get(key), 1e-3);
    o.push_str(&format!(
        "loads over the salvo: force on A {}..{} kN, on D {}..{} kN, max |girder| {} kN, max |M| along the ramp {} kN m at λ = {} m, max stress {} MPa\n",
        kn("min_support_force_a_n"),
        kn("max_support_force_a_n"),
        kn("min_support_force_d_n"),
        kn("max_support_force_d_n"),
        kn("max_girder_force_n"),
        kn("max_abs_ramp_bending_moment_n_m"),
        n(s.loads.get("max_abs_ramp_bending_moment_at_m"), 1.0),
        n(s.loads.get("max_ramp_bending_stress_pa"), 1e-6),
    ));
    o.push_str(&format!(
        "launcher stability: {}{}\nramp within the allowable: {}\nramp stress within the allowable: {}\n",
        if s.stable { "stable" } else { "UNSTABLE" },
        s.lift_off
            .as_ref()
            .map(|l| format!(" (support {} lifts off at {:.6} s)", l.support, l.time_s))
            .unwrap_or_default(),
        s.ramp_within_allowable
            .map_or("-".into(), |b| if b { "yes" } else { "NO" }.to_string()),
        s.ramp_stress_within_allowable
            .map_or("-".into(), |b| if b { "yes" } else { "NO" }.to_string())
    ));
    o
}

/// The salvo's tip deflection and ground compressions with each exit marked.
fn salvo_figures(dir: &OutputDir, s: &Salvo) -> Result<(), Error> {
    let exits: Vec<Mark> = s
        .rockets
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            r.exit_time_s.map(|t| Mark {
                at: t,
                label: format!("exit {}", i + 1),
            })
        })
        .collect();
    // The launch's own figures (the plots table), so that a salvo's tip and supports read
    // as `simulate`'s do: the same quantities, signs and scales.
    let figures = [("tip", "tip-deflection"), ("ground", "ground-compression")];
    for (name, plot) in figures {
        let Some(plot) = PLOTS.iter().find(|p| p.name == plot) else {
            continue;
        };
        let Some(curves) = launcher::output::figures::curves(plot, &s.series) else {
            continue;
        };
        if curves.is_empty() {
            continue;
        }
        let mut chart = Chart::new(
            &format!("{}, over the salvo", plot.title),
            "time t [s]",
            plot.y_label,
            curves,
        );
        chart.events = exits
            .iter()
            .map(|m| Mark {
                at: m.at,
                label: m.label.clone(),
            })
            .collect();
        chart.include_zero = plot.include_zero;
        let stem = format!("salvo-{name}");
        for f in [format!("{stem}.svg"), format!("{stem}.png")] {
            dir.claim(&f)?;
        }
        save(&dir.path().join(stem), &chart)?;
    }
    Ok(())
}
