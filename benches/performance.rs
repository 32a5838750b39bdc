//! Timings of the hot paths: one evaluation of the generated equations, one full reference
//! launch, and a sweep on all cores.
//!
//!     cargo bench --bench performance            # all
//!     cargo bench --bench performance -- launch  # one reference launch only (for bench/compare.sh)
//!     cargo bench --bench performance -- sensitivity  # its cost against one launch, per model
//!     cargo bench --bench performance -- lanes  # the right-hand side in SIMD lanes, per width

use std::hint::black_box;
use std::time::Instant;

use launcher::launch::batch::{Batch, PhaseLanes};
use launcher::launch::rest::rest_inputs;
use launcher::launch::roles::Roles;
use launcher::launch::sensitivities;
use launcher::launch::{Context, Mode};
use launcher::model::generated::paper;
use launcher::model::{registry, Model};
use launcher::numerics::lanes::{dispatch, widest, LaneKernel, Lanes, Width};
use launcher::numerics::linalg::solve_spd;
use launcher::numerics::vector::Phase;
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
        let pre = paper::Equations::prepare::<f64>(&r.parameters);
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
    if wants("lanes") {
        // dy/ds of 8 launches (different rocket masses, sliding), one lane each: the time per
        // launch-evaluation of the batch against the single launch's rate.
        println!("widest vectors on this machine: {:?}", widest());
        let scalar = dispatch(Rates { lanes: false }, Width::Sse2);
        println!(
            "{:44} {:>12.1} ns",
            "rate of one launch (scalar)",
            scalar * 1e9
        );
        for width in [Width::Sse2, Width::Avx2, Width::Avx512] {
            if width.lanes() > widest().lanes() {
                continue;
            }
            let each = dispatch(Rates { lanes: true }, width);
            println!(
                "{:44} {:>12.1} ns  ({:.2}x the scalar)",
                format!("rate in {} lanes ({width:?}), per launch", width.lanes()),
                each * 1e9,
                scalar / each
            );
        }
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
        for name in ["one_dof", "paper", "complete"] {
            let model = registry::info(name).unwrap();
            let settings = Settings::default();
            let runs = 200;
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
            .run(2048, |_, _, r| {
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

/// Time per launch-evaluation of dy/ds: in lanes (the batch), or one launch at a time.
struct Rates {
    lanes: bool,
}

impl LaneKernel for Rates {
    type Output = f64;
    #[inline(always)]
    fn run<const L: usize>(self) -> f64 {
        let info = registry::info("paper").unwrap();
        let roles = Roles::of(info).unwrap();
        let cases: Vec<_> = (0..L)
            .map(|i| {
                Case::reference()
                    .with("rocket_mass", 274.0 + 40.0 * i as f64)
                    .unwrap()
                    .for_model(info)
                    .unwrap()
            })
            .collect();
        let contexts: Vec<Context<4, paper::Equations>> = cases
            .iter()
            .map(|c| Context::new(c, &roles).unwrap())
            .collect();
        let batch: Batch<4, paper::Equations, L> =
            Batch::new(std::array::from_fn(|i| &contexts[i]));
        let mut mode: Mode = batch.initial_mode();
        mode.held = false;
        let state = |i: usize, x: f64| Phase {
            q: [-0.005 + x * 1e-3, 0.0002, 3.0 + x + i as f64 * 0.1, -0.0004],
            v: [0.0, 0.0, 40.0, 0.01],
        };
        let n = 400_000 / L;
        let start = Instant::now();
        for k in 0..n {
            let x = k as f64 * 1e-7;
            let s = Lanes::<L>::from_fn(|i| 0.3 + x + 1e-3 * i as f64);
            if self.lanes {
                let y = PhaseLanes {
                    q: std::array::from_fn(|j| Lanes::from_fn(|i| state(i, x).q[j])),
                    v: std::array::from_fn(|j| Lanes::from_fn(|i| state(i, x).v[j])),
                };
                black_box(batch.rate(black_box(s), black_box(&y), [&mode; L]));
            } else {
                for i in 0..L {
                    black_box(batch.rate_of_lane(i, s.0[i], black_box(&state(i, x)), &mode));
                }
            }
        }
        start.elapsed().as_secs_f64() / (n * L) as f64
    }
}
