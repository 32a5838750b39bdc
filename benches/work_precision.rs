//! Work against precision, per integration method: a sweep of 2000 launches (rocket mass
//! 274–600 kg, the reference launcher, paper model) on one core at a ladder of tolerances,
//! each launch's exit time compared with a converged reference (DOP853 at rtol 1e-14).
//!
//!     cargo bench --bench work_precision [-- OUT_DIR] [--launches N]
//!
//! Prints the table and writes `work-precision.csv` and the diagram (SVG, PNG) into OUT_DIR
//! (default `target/work-precision`). Each setting runs three times, interleaved with the
//! others, and keeps its fastest time: the machine's noise falls on every setting alike.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use launcher::model::registry;
use launcher::numerics::integrator::Method;
use launcher::output::plots::{save, Chart, Curve};
use launcher::{simulate, Case, Settings};

const RTOLS: [f64; 9] = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13];

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let launches = args
        .iter()
        .position(|a| a == "--launches")
        .and_then(|i| args.get(i + 1))
        .map_or(2000, |n| n.parse().expect("--launches N"));
    let out = args
        .iter()
        .find(|a| !a.starts_with("--") && a.parse::<usize>().is_err())
        .map_or_else(|| PathBuf::from("target/work-precision"), PathBuf::from);
    let model = registry::info("paper").unwrap();
    let base = Case::reference();
    let cases: Vec<Case> = (0..launches)
        .map(|i| {
            let m = 274.0 + (600.0 - 274.0) * i as f64 / (launches - 1).max(1) as f64;
            base.with("rocket_mass", m).unwrap()
        })
        .collect();
    let exits = |settings: &Settings| -> (Vec<f64>, f64, f64) {
        let start = Instant::now();
        let mut evaluations = 0;
        let exits = cases
            .iter()
            .map(|c| {
                let l = black_box(simulate(black_box(c), model, settings).unwrap());
                evaluations += l.summary.counters.evaluations;
                l.summary.exit_time_s.unwrap()
            })
            .collect();
        let n = cases.len() as f64;
        (
            exits,
            start.elapsed().as_secs_f64() / n,
            evaluations as f64 / n,
        )
    };
    let settings = |method, rtol: f64| Settings {
        method,
        rtol,
        atol: rtol * 1e-2,
        ..Settings::default()
    };
    let (reference, _, _) = exits(&settings(Method::Dop853, 1e-14));

    struct Row {
        method: Method,
        rtol: f64,
        seconds: f64,
        evaluations: f64,
        error: f64,
    }
    let mut rows: Vec<Row> = vec![];
    for round in 0..3 {
        let mut i = 0;
        for (_, method) in Method::ALL {
            for rtol in RTOLS {
                let (e, seconds, evaluations) = exits(&settings(method, rtol));
                let error = e
                    .iter()
                    .zip(&reference)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                if round == 0 {
                    rows.push(Row {
                        method,
                        rtol,
                        seconds,
                        evaluations,
                        error,
                    });
                } else {
                    rows[i].seconds = rows[i].seconds.min(seconds);
                }
                i += 1;
            }
        }
    }

    std::fs::create_dir_all(&out).unwrap();
    let mut csv = String::from(
        "method,rtol,atol,us_per_launch,evaluations_per_launch,max_exit_time_error_s\n",
    );
    println!(
        "{launches} launches, one core; exit-time error against DOP853 at rtol 1e-14\n{:>7} {:>7} {:>9} {:>14} {:>12} {:>16}",
        "method", "rtol", "atol", "us per launch", "evaluations", "max error [s]"
    );
    for r in &rows {
        println!(
            "{:>7} {:>7.0e} {:>9.0e} {:>14.1} {:>12.0} {:>16.2e}",
            r.method.name(),
            r.rtol,
            r.rtol * 1e-2,
            r.seconds * 1e6,
            r.evaluations,
            r.error
        );
        csv += &format!(
            "{},{:e},{:e},{:.2},{:.1},{:e}\n",
            r.method.name(),
            r.rtol,
            r.rtol * 1e-2,
            r.seconds * 1e6,
            r.evaluations,
            r.error
        );
    }
    std::fs::write(out.join("work-precision.csv"), csv).unwrap();
    let curves = Method::ALL
        .iter()
        .map(|(name, method)| Curve {
            label: name.to_string(),
            points: rows
                .iter()
                .filter(|r| r.method == *method && r.error > 0.0)
                .map(|r| (r.error.log10(), (r.seconds * 1e6).log10()))
                .collect(),
            shade: None,
        })
        .collect();
    let chart = Chart::new(
        "Work against precision: 2000 launches, rocket mass 274-600 kg, one core",
        "log10 of the largest exit-time error [s]",
        "log10 of the time per launch [us]",
        curves,
    );
    let files = save(&out.join("work-precision"), &chart).unwrap();
    println!("wrote {} and {}", files[0], files[1]);
}
