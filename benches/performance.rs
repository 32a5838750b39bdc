//! Timings of the hot paths: one evaluation of the generated equations, one full reference
//! launch, and a sweep on all cores.
//!
//!     cargo bench --bench performance            # all
//!     cargo bench --bench performance -- launch  # one reference launch only (for bench/compare.sh)
//!     cargo bench --bench performance -- sensitivity  # its cost against one launch, per model

use std::hint::black_box;
use std::time::Instant;

use launcher::launch::rest::rest_inputs;
use launcher::launch::sensitivities;
use launcher::model::generated::paper;
use launcher::model::{registry, Model};
use launcher::numerics::linalg::solve_spd;
use launcher::studies::sweep::{Sweep, Vary};
use launcher::{simulate, Case, Settings};

fn per_call(label: &str, n: usize, mut f: impl FnMut(usize)) -> f64 {
    for i in 0..n / 10 {
        f(i);
    }
    let start = Instant::now();
    for i in 0..n {
        f(i);
    }
    let each = start.elapsed().as_secs_f64() / n as f64;
    println!("{label:44} {:>12.3} µs  ({n} runs)", each * 1e6);
    each
}

fn main() {
    let only = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let wants = |name: &str| only.as_deref().is_none_or(|o| name.contains(o));
    let case = Case::reference();
    let model = registry::info("paper").unwrap();
    if wants("rhs") {
        let r = case.for_model(model).unwrap().resolved;
        let pre = paper::Equations::prepare(&r.parameters);
        let mut u = rest_inputs(model);
        u[0] = 9e4;
        u[1] = 1.0;
        per_call("dynamics: M and f, one evaluation", 2_000_000, |i| {
            let x = i as f64 * 1e-7;
            let q = [-0.005 + x * 1e-3, 0.0002, 3.0 + x, -0.0004];
            black_box(paper::Equations::dynamics(
                &pre,
                black_box(&q),
                black_box(&[0.0, 0.0, 40.0, 0.01]),
                &u,
            ));
        });
        per_call("dynamics + LDLᵀ solve for q''", 2_000_000, |i| {
            let x = i as f64 * 1e-7;
            let q = [-0.005 + x * 1e-3, 0.0002, 3.0 + x, -0.0004];
            let (m, f) = paper::Equations::dynamics(
                &pre,
                black_box(&q),
                black_box(&[0.0, 0.0, 40.0, 0.01]),
                &u,
            );
            black_box(solve_spd(&m, &f));
        });
    }
    if wants("launch") {
        let settings = Settings::default();
        let t = per_call("full reference launch (default rtol 1e-9)", 2_000, |_| {
            black_box(simulate(black_box(&case), model, &settings).unwrap());
        });
        println!("RESULT rust_launch_seconds {t:e}");
        let loose = Settings {
            rtol: 1e-6,
            atol: 1e-8,
            ..Settings::default()
        };
        per_call("full reference launch (rtol 1e-6)", 2_000, |_| {
            black_box(simulate(black_box(&case), model, &loose).unwrap());
        });
    }
    if wants("sensitivity") {
        // Every outcome against every key, against one launch at the same tolerance,
        // interleaved so that the machine's noise falls on both alike.
        let mut names = vec!["one_dof", "paper"];
        names.extend((1..=6).map(|n| registry::resolve("complete", Some(n)).unwrap().name));
        for name in names {
            let model = registry::info(name).unwrap();
            let settings = Settings::default();
            let runs = if model.coordinates.len() > 6 { 20 } else { 200 };
            let (mut launch, mut exact) = (0.0, 0.0);
            for _ in 0..runs {
                let start = Instant::now();
                black_box(simulate(black_box(&case), model, &settings).unwrap());
                launch += start.elapsed().as_secs_f64();
                let start = Instant::now();
                let s = black_box(sensitivities(black_box(&case), model, &settings).unwrap());
                exact += start.elapsed().as_secs_f64();
                black_box(s.outcomes.len());
            }
            let s = sensitivities(&case, model, &settings).unwrap();
            println!(
                "sensitivities {name:12} {} outcomes x {} keys: {:.1} launches' time (launch {:.3} ms)",
                s.outcomes.len(),
                s.parameters.len(),
                exact / launch,
                launch / runs as f64 * 1e3
            );
        }
    }
    if wants("sweep") {
        let varies = [
            Vary::parse("rocket_mass=200:700:25").unwrap(),
            Vary::parse("ramp_length=3.5:10:20").unwrap(),
            Vary::parse("elevation_deg=15:75:20").unwrap(),
        ];
        let settings = Settings::default();
        let sweep = Sweep {
            base: &case,
            varies: &varies,
            model,
            settings: &settings,
        };
        let start = Instant::now();
        let mut ok = 0;
        let total = sweep
            .run((0, 1 << 16), |_, _, r, _| {
                ok += usize::from(r.is_ok());
                Ok(())
            })
            .unwrap();
        let secs = start.elapsed().as_secs_f64();
        println!(
            "{:44} {secs:>12.3} s   ({total} launches, {ok} ok, {} threads)",
            "sweep of 10,000 launches",
            rayon::current_num_threads()
        );
    }
}
