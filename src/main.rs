//! `launcher`: the command line of the dynamic-stability tool.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use launcher::output::{summary_text, write_file, write_series};
use launcher::{simulate, AfterLiftOff, Case, Equations, Error, ModelKind, Settings};

/// Dynamic stability of a rocket launcher during launch.
#[derive(Parser)]
#[command(name = "launcher", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one launch and judge its stability.
    Simulate(SimulateArgs),
    /// Evaluate M, f, q̈, T and V at one state, for auditing the derived terms.
    Eval(EvalArgs),
    /// Print a launcher file with every key (the reference, or the given case).
    Params(CaseArgs),
    /// Launch every combination of the varied keys, in parallel; one CSV row per case.
    Sweep(SweepArgs),
    /// Run every study of the paper, draw its figures 4–16 and write a Markdown report.
    Report(ReportArgs),
    /// Which derived terms (T, V, M_ij, f_i, Q_i) differ between two models.
    DiffModels(DiffArgs),
}

#[derive(Args)]
struct DiffArgs {
    /// The first model.
    #[arg(value_enum)]
    first: ModelKind,
    /// The second model.
    #[arg(value_enum)]
    second: ModelKind,
    /// Print both forms of every term that differs.
    #[arg(long)]
    expressions: bool,
}

#[derive(Args)]
struct SweepArgs {
    /// A key and its values: `KEY=V1,V2,...` or `KEY=START:STOP:COUNT` (repeatable).
    #[arg(long, value_name = "KEY=VALUES", required = true)]
    vary: Vec<String>,
    #[command(flatten)]
    case: CaseArgs,
    #[command(flatten)]
    solver: SolverArgs,
    /// Folder for `summary.csv` (and `case-NNNNN.csv` with --series).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Also write each case's time series.
    #[arg(long)]
    series: bool,
    /// Time step of the written series [s].
    #[arg(long, default_value_t = 1e-4)]
    output_step: f64,
    /// Draw a family of curves over the first varied key (with --series).
    #[arg(long)]
    plot: bool,
}

#[derive(Args)]
struct ReportArgs {
    /// Folder for `report.md` and the figures.
    #[arg(long, value_name = "DIR", default_value = "report")]
    out: PathBuf,
    /// Models to report side by side (repeatable).
    #[arg(long = "model", value_enum, default_values = ["paper", "complete"])]
    models: Vec<ModelKind>,
}

/// Which launcher, which rocket, which thrust.
#[derive(Args, Clone)]
struct CaseArgs {
    /// A launcher file (TOML, every key; see `launcher params`).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Override one key, e.g. `--set rocket_mass=450` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// A thrust table, CSV of t [s], F [N]; replaces the paper's fit.
    #[arg(long, value_name = "FILE")]
    thrust_table: Option<PathBuf>,
}

impl CaseArgs {
    fn load(&self) -> Result<Case, Error> {
        Case::load(
            self.config.as_deref(),
            &self.set,
            self.thrust_table.as_deref(),
        )
    }
}

/// How to integrate.
#[derive(Args, Clone)]
struct SolverArgs {
    /// Model: the paper's four degrees of freedom, or the rigid one-degree model.
    #[arg(long, value_enum, default_value = "paper")]
    model: ModelKind,
    /// Relative tolerance.
    #[arg(long, default_value_t = 1e-9)]
    rtol: f64,
    /// Absolute tolerance.
    #[arg(long, default_value_t = 1e-11)]
    atol: f64,
    /// Give up if the rocket has not left the ramp by this time [s].
    #[arg(long, default_value_t = 5.0)]
    t_max: f64,
    /// At lift-off, stop, or continue (results past lift-off are outside the model).
    #[arg(long, value_enum, default_value = "continue")]
    after_lift_off: AfterLiftOff,
}

impl SolverArgs {
    fn settings(&self, output_step: Option<f64>) -> Settings {
        Settings {
            model: self.model,
            rtol: self.rtol,
            atol: self.atol,
            output_step,
            t_max: self.t_max,
            after_lift_off: self.after_lift_off,
        }
    }
}

#[derive(Args)]
struct SimulateArgs {
    #[command(flatten)]
    case: CaseArgs,
    #[command(flatten)]
    solver: SolverArgs,
    /// Write `series.csv` and `summary.json` (and the text summary) into this folder.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Time step of the written series [s].
    #[arg(long, default_value_t = 1e-4)]
    output_step: f64,
    /// Print the summary as one JSON object.
    #[arg(long)]
    json: bool,
    /// With --out, also draw the time histories (ξ2, Δ_A and Δ_D, sag, ξ̇3) as PNG and SVG.
    #[arg(long, requires = "out")]
    plot: bool,
}

#[derive(Args)]
struct EvalArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Model to evaluate.
    #[arg(long, value_enum, default_value = "paper")]
    model: ModelKind,
    /// xi0,xi1,xi2,xi3,dxi0,dxi1,dxi2,dxi3,t
    #[arg(long, value_name = "STATE", allow_hyphen_values = true)]
    state: String,
    /// Print JSON (the only format).
    #[arg(long)]
    json: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(a) => run_simulate(a),
        Command::Eval(a) => run_eval(a),
        Command::Params(a) => a.load().map(|c| print!("{}", c.launcher.to_toml())),
        Command::Sweep(a) => run_sweep(a),
        Command::Report(a) => run_report(a),
        Command::DiffModels(a) => {
            launcher::model_diff::diff(a.first, a.second, a.expressions).map(|t| print!("{t}"))
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run_simulate(a: SimulateArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let output_step = a.out.as_ref().map(|_| a.output_step);
    let launch = simulate(
        &case.launcher,
        &case.thrust,
        &a.solver.settings(output_step),
    )?;
    let json = serde_json::to_string_pretty(&launch.summary).expect("a summary serialises");
    let text = summary_text(&launch.summary, case.launcher.allowable_tip_deflection);
    if let Some(dir) = &a.out {
        write_file(&dir.join("summary.json"), &json)?;
        write_series(
            &dir.join("series.csv"),
            &launch.series,
            launch.summary.outside_model_after_s,
        )?;
        write_file(&dir.join("summary.txt"), &text)?;
        write_file(&dir.join("launcher.toml"), &case.launcher.to_toml())?;
        if a.plot {
            launcher::plots::time_histories(dir, &launch)?;
        }
    }
    if a.json {
        println!("{json}");
    } else {
        print!("{text}");
        if let Some(dir) = &a.out {
            println!(
                "wrote {}/series.csv, summary.json, summary.txt, launcher.toml",
                dir.display()
            );
        }
    }
    Ok(())
}

fn run_eval(a: EvalArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let values: Vec<f64> = a
        .state
        .split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| Error::Usage(format!("--state: `{}` is not a list of numbers", a.state)))?;
    if values.len() != 9 || !values.iter().all(|v| v.is_finite()) {
        return Err(Error::Usage(format!(
            "--state takes 9 finite numbers xi0,xi1,xi2,xi3,dxi0,dxi1,dxi2,dxi3,t; got {}",
            values.len()
        )));
    }
    let q = [values[0], values[1], values[2], values[3]];
    let dq = [values[4], values[5], values[6], values[7]];
    let t = values[8];
    let eq = Equations::new(a.model, &case.launcher);
    let sliding = if dq[2] > 0.0 { 1.0 } else { 0.0 };
    let u = [case.thrust.at(t), sliding];
    let (m, f) = eq.dynamics(&q, &dq, &u);
    let acc = m
        .cholesky()
        .map(|c| c.solve(&f))
        .ok_or_else(|| Error::Integration {
            time: t,
            reason: "the mass matrix is not positive definite at this state".into(),
        })?;
    let (kinetic, potential) = eq.energies(&q, &dq);
    let rows: Vec<Vec<f64>> = (0..4)
        .map(|i| (0..4).map(|j| m[(i, j)]).collect())
        .collect();
    let out = serde_json::json!({
        "model": a.model.name(),
        "thrust_n": u[0],
        "sliding": sliding == 1.0,
        "mass_matrix": rows,
        "rhs": f.as_slice(),
        "accelerations": acc.as_slice(),
        "kinetic_energy_j": kinetic,
        "potential_energy_j": potential,
    });
    let _ = a.json;
    println!(
        "{}",
        serde_json::to_string_pretty(&out).expect("serialises")
    );
    Ok(())
}

fn run_sweep(a: SweepArgs) -> Result<(), Error> {
    use std::io::IsTerminal;
    let case = a.case.load()?;
    let varies = a
        .vary
        .iter()
        .map(|v| launcher::studies::Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()?;
    let want_series = a.series || a.plot;
    let settings = a.solver.settings(want_series.then_some(a.output_step));
    let start = std::time::Instant::now();
    let outcomes =
        launcher::studies::run(&case, &varies, &settings, std::io::stderr().is_terminal());
    let elapsed = start.elapsed().as_secs_f64();
    launcher::studies::write(&a.out, &varies, &outcomes, a.series)?;
    let failed = outcomes.iter().filter(|o| o.result.is_err()).count();
    if a.plot {
        launcher::studies::plot(&a.out, &varies[0], &outcomes)?;
    }
    println!(
        "{} launches in {elapsed:.3} s ({} failed, see the error column); wrote {}/summary.csv",
        outcomes.len(),
        failed,
        a.out.display()
    );
    Ok(())
}

fn run_report(a: ReportArgs) -> Result<(), Error> {
    let start = std::time::Instant::now();
    let reports = launcher::report::write_report(&a.out, &a.models)?;
    for r in &reports {
        let agree = r.findings.iter().filter(|f| f.agrees).count();
        println!(
            "{} model: {agree} of {} findings of the paper reproduced",
            r.model.name(),
            r.findings.len()
        );
    }
    println!(
        "wrote {}/report.md and its figures in {:.1} s",
        a.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
