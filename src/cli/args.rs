//! The command line's arguments (clap), and how they become the library's settings.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use launcher::error::Error;
use launcher::launch::{AfterLiftOff, ContactModel, Settings};
use launcher::studies::montecarlo::FailedRuns;
use launcher::studies::record::Record;

use super::config::RunOption;
use launcher::model::{registry, ModelInfo};
use launcher::numerics::integrator::Method;
use launcher::output::files::read_text;
use launcher::Case;

/// Dynamic stability of a rocket launcher during launch.
#[derive(Parser)]
#[command(name = "launcher", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Subcommand)]
pub enum Command {
    /// Simulate one launch and judge its stability.
    Simulate(SimulateArgs),
    /// The launch again 100x tighter and with two more shape functions: how far each outcome is converged.
    Verify(VerifyArgs),
    /// Evaluate M, f, q̈, T and V at one state, for auditing the derived terms.
    Eval(EvalArgs),
    /// Print a launcher file with every key of a model (derived values commented out).
    Params(ParamsArgs),
    /// Launch every combination of the varied keys, in parallel; one CSV row per case.
    Sweep(SweepArgs),
    /// Run every study of the paper, draw its figures 4–16 and write a Markdown report.
    Report(ReportArgs),
    /// Which derived terms (T, V, M_ij, f_i, Q_i) differ between two models.
    DiffModels(DiffArgs),
    /// Natural frequencies, mode shapes and the state-space form about the static state.
    Modes(ModesArgs),
    /// The exact derivative of every launch outcome with respect to every key, ranked.
    Sensitivity(SensitivityArgs),
    /// Sample uncertain keys: the probabilities of lift-off and of the tip beyond the allowable.
    Montecarlo(MonteCarloArgs),
    /// The value of one key at which a verdict flips.
    Limit(LimitArgs),
    /// Fire several rockets one after another; the launcher between them carries on moving.
    Salvo(SalvoArgs),
    /// The natural frequencies and damping ratios in a record of free motion (ERA).
    Identify(IdentifyArgs),
    /// Fit keys to a measured record: estimates, error bars, what the record cannot tell apart.
    Fit(FitArgs),
    /// Export a model as an FMI 3.0 FMU (Model Exchange and Co-Simulation).
    Fmu(FmuArgs),
    /// List the generated models.
    Models,
}

/// Which launcher, which rocket, which thrust.
#[derive(Args, Clone, Default)]
pub struct CaseArgs {
    /// A launcher file (TOML; see `launcher params`); keys not given keep the reference values.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override one key, e.g. `--set rocket_mass=450` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// A thrust table, CSV of t [s], F [N]; replaces the paper's fit.
    #[arg(long, value_name = "FILE")]
    pub thrust_table: Option<PathBuf>,
}

impl CaseArgs {
    /// Read the files and build the case.
    pub fn load(&self) -> Result<Case, Error> {
        let config = match &self.config {
            Some(p) => Some((read_text(p)?, p.display().to_string())),
            None => None,
        };
        let table = match &self.thrust_table {
            Some(p) => Some(read_text(p)?),
            None => None,
        };
        Case::from_texts(
            config.as_ref().map(|(t, n)| (t.as_str(), n.as_str())),
            &self.set,
            table.as_deref(),
        )
        .map_err(|e| match (e, &self.thrust_table) {
            (Error::ThrustTable { line, reason }, Some(p)) => Error::ThrustTable {
                line,
                reason: format!("{reason} (in {})", p.display()),
            },
            (other, _) => other,
        })
    }
}

/// Which model.
#[derive(Args, Clone)]
pub struct ModelArgs {
    /// The model: paper, complete, spatial, one-dof (see `launcher models`).
    #[arg(long, default_value = "paper")]
    pub model: String,
    /// Shape functions of the ramp (of each of its planes in the spatial model), 1 to 6 (1: the paper's elastic line).
    #[arg(long, value_name = "N")]
    pub ramp_modes: Option<usize>,
}

impl ModelArgs {
    /// The model's description.
    pub fn info(&self) -> Result<&'static ModelInfo, Error> {
        registry::resolve(&self.model, self.ramp_modes)
    }
}

/// A number shown as `1e-9` (in help and in a launcher file), not as `0.000000001`; one of
/// everyday size as it is (`5`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scientific(pub f64);

impl std::fmt::Display for Scientific {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let x = self.0.abs();
        if x == 0.0 || (1e-3..1e4).contains(&x) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

impl std::str::FromStr for Scientific {
    type Err = std::num::ParseFloatError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        s.trim().parse().map(Scientific)
    }
}

/// How to integrate.
#[derive(Args, Clone)]
pub struct SolverArgs {
    // Every default is the library's (`Settings::default()`), so that the command line,
    // Python and the library cannot drift apart.
    /// Runge–Kutta method: dop853 (eighth order, the default) or dopri5 (fifth order).
    #[arg(long, default_value = Settings::default().method.name(), value_parser = |s: &str| s.parse::<Method>())]
    pub method: Method,
    /// Relative tolerance (at least 1e-14).
    #[arg(long, default_value_t = Scientific(Settings::default().rtol), allow_hyphen_values = true)]
    pub rtol: Scientific,
    /// Absolute tolerance.
    #[arg(long, default_value_t = Scientific(Settings::default().atol), allow_hyphen_values = true)]
    pub atol: Scientific,
    /// Give up if the rocket has not left the ramp by this time [s].
    #[arg(long, default_value_t = Scientific(Settings::default().t_max), allow_hyphen_values = true)]
    pub t_max: Scientific,
    /// At a lift-off with bilateral springs: stop, or continue with the rest flagged
    /// (stop, continue).
    #[arg(long, default_value = Settings::default().after_lift_off.name(), value_parser = |s: &str| s.parse::<AfterLiftOff>())]
    pub after_lift_off: AfterLiftOff,
    /// Supports on bilateral springs (the paper) or unilateral ones that can lift off
    /// (bilateral, unilateral).
    #[arg(long, default_value = Settings::default().contact.name(), value_parser = |s: &str| s.parse::<ContactModel>())]
    pub contact: ContactModel,
    /// The most contact changes before a launch is refused as chattering.
    #[arg(long, default_value_t = Settings::default().max_contact_changes)]
    pub max_contact_changes: usize,
    /// Go on, with a warning, from a resting state outside the model's small-motion range.
    #[arg(long)]
    pub allow_implausible: bool,
    /// Follow the launcher's free motion this long after the exit [s], judged and loaded
    /// too (0: the launch ends at the exit; needs complete or spatial, any `--ramp-modes`).
    #[arg(long, default_value_t = Scientific(Settings::default().after_exit_s))]
    pub after_exit: Scientific,
    /// With `--after-exit`: stop once the free motion has settled, when its energy can no
    /// longer take any quantity past the extremes it reached, the bound widened by this
    /// factor (0: follow it to the end of `--after-exit`).
    #[arg(long, default_value_t = Scientific(Settings::default().settle_margin))]
    pub settle_margin: Scientific,
}

impl SolverArgs {
    /// The options as a launcher file's `[run]` table records them.
    pub fn run_options(&self) -> Vec<RunOption> {
        let mut o: Vec<RunOption> = vec![
            ("method", Some(self.method.name().to_string())),
            ("rtol", Some(self.rtol.to_string())),
            ("atol", Some(self.atol.to_string())),
            ("t-max", Some(self.t_max.to_string())),
            (
                "after-lift-off",
                Some(self.after_lift_off.name().to_string()),
            ),
            ("contact", Some(self.contact.name().to_string())),
            (
                "max-contact-changes",
                Some(self.max_contact_changes.to_string()),
            ),
        ];
        if self.allow_implausible {
            o.push(("allow-implausible", None));
        }
        if self.after_exit.0 > 0.0 {
            o.push(("after-exit", Some(self.after_exit.to_string())));
            o.push(("settle-margin", Some(self.settle_margin.to_string())));
        }
        o
    }

    /// The library's settings.
    pub fn settings(&self, output_step: Option<f64>) -> Settings {
        Settings {
            method: self.method,
            rtol: self.rtol.0,
            atol: self.atol.0,
            output_step,
            t_max: self.t_max.0,
            after_lift_off: self.after_lift_off,
            contact: self.contact,
            max_contact_changes: self.max_contact_changes,
            allow_implausible: self.allow_implausible,
            after_exit_s: self.after_exit.0,
            settle_margin: self.settle_margin.0,
            ..Settings::default()
        }
    }
}

/// `simulate`.
#[derive(Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Write `series.csv`, `summary.json`, `summary.txt`, `launcher.toml` into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Time step of the written series [s] (with --out).
    #[arg(
        long,
        default_value_t = 1e-4,
        allow_hyphen_values = true,
        requires = "out"
    )]
    pub output_step: f64,
    /// Print the summary as one JSON object (and errors as a JSON object too).
    #[arg(long)]
    pub json: bool,
    /// With --out, also draw the time histories as PNG and SVG.
    #[arg(long, requires = "out")]
    pub plot: bool,
    /// Exit with code 3 when a verdict fails: any (`--strict`), or one of those named
    /// (`--strict=stable,ramp_within_allowable`).
    #[arg(long, num_args = 0..=1, require_equals = true, default_missing_value = "all", value_name = "VERDICTS")]
    pub strict: Option<String>,
    /// Also verify the launch (`launcher verify`): 100x tighter and with two more shape functions.
    #[arg(long)]
    pub verify: bool,
}

/// `salvo --order-objective`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OrderObjective {
    Worst,
    Rms,
    Later,
}

impl From<OrderObjective> for launcher::studies::firing_order::Objective {
    fn from(o: OrderObjective) -> Self {
        use launcher::studies::firing_order::Objective;
        match o {
            OrderObjective::Worst => Objective::Worst,
            OrderObjective::Rms => Objective::Rms,
            OrderObjective::Later => Objective::Later,
        }
    }
}

/// `verify`.
#[derive(Args)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the verification as one JSON object (and errors as a JSON object too).
    #[arg(long)]
    pub json: bool,
}

/// `eval`.
#[derive(Args)]
pub struct EvalArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    /// The coordinates, their rates and the time: q..., q̇..., t (9 numbers for the paper model).
    #[arg(long, value_name = "STATE", allow_hyphen_values = true)]
    pub state: String,
    /// Print JSON (the only format).
    #[arg(long)]
    pub json: bool,
}

/// `params`.
#[derive(Args)]
pub struct ParamsArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
}

/// `sweep`.
#[derive(Args)]
pub struct SweepArgs {
    /// A key and its values: `KEY=V1,V2,...` or `KEY=START:STOP:COUNT` (repeatable).
    #[arg(long, value_name = "KEY=VALUES", required = true)]
    pub vary: Vec<String>,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Folder for `summary.csv` (and `case-NNNNN.csv` with --series).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also write each case's time series.
    #[arg(long)]
    pub series: bool,
    /// Time step of the written series [s].
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub output_step: f64,
    /// Draw families of curves coloured by the first varied key.
    #[arg(long)]
    pub plot: bool,
    /// Go on with the sweep in DIR (after a kill): the cases it has are kept, the rest run.
    #[arg(long)]
    pub resume: bool,
    /// Replace the results of an earlier run in DIR.
    #[arg(long)]
    pub overwrite: bool,
}

/// `report`.
#[derive(Args)]
pub struct ReportArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Folder for `report.md` and the figures.
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out: PathBuf,
    /// Models to report side by side (repeatable; `complete_4` names a ramp variant,
    /// `NAME+damped` adds the report's dashpots).
    #[arg(long = "model", default_values = ["paper", "complete", "complete_4+damped"])]
    pub models: Vec<String>,
}

/// `diff-models`.
#[derive(Args)]
pub struct DiffArgs {
    /// The first model.
    pub first: String,
    /// The second model.
    pub second: String,
    /// Print both forms of every term that differs.
    #[arg(long)]
    pub expressions: bool,
    #[command(flatten)]
    pub case: CaseArgs,
}

/// `sensitivity`.
#[derive(Args)]
pub struct SensitivityArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the sensitivities as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `sensitivity.json`, `derivatives.csv`, `elasticities.csv`, `sensitivity.txt`,
    /// `launcher.toml` and a tornado chart per outcome into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// How many keys the summary names per outcome.
    #[arg(long, default_value_t = 3)]
    pub top: usize,
}

/// `modes`.
#[derive(Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Hold the rocket at this travel along the ramp [m] (default 0, at the pivot).
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub at_travel: Option<f64>,
    /// Also the frequencies with the rocket held at N positions from 0 to the ramp length.
    #[arg(long, value_name = "N")]
    pub travel_scan: Option<usize>,
    /// Print the modes (and the scan) as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `modes.json`, `state_space.json`, `A.csv`…`D.csv`, `modes.txt`, `launcher.toml`
    /// (and `travel_scan.csv` with its figure) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `identify`.
#[derive(Args)]
pub struct IdentifyArgs {
    #[command(flatten)]
    pub record: RecordArgs,
    /// The realisation's order (twice the modes, plus any real roots); default where the
    /// singular values drop most.
    #[arg(long, value_name = "K")]
    pub order: Option<usize>,
    /// Print the result as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `identify.json`, `identify.txt` and the singular values' figure
    /// (`singular-values.svg`/`.png`, where to read the order off) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// A measured record and the part of it to use (`identify`, `fit`).
#[derive(Args)]
pub struct RecordArgs {
    /// The record: CSV with a `t_s` column (time from ignition) and channels named as a
    /// series' columns (a `series.csv` of the tool will do; a `[unit]` after a name is
    /// ignored).
    #[arg(long, value_name = "FILE")]
    pub data: PathBuf,
    /// The channels to use, by column name (default: every column but `t_s`).
    #[arg(long, value_delimiter = ',', value_name = "NAME,...")]
    pub channels: Vec<String>,
    /// Use the record from this time on [s] (for `identify`, the start of the free motion,
    /// e.g. the exit time).
    #[arg(long, value_name = "T")]
    pub from: Option<f64>,
    /// Use the record up to this time [s] (`fit` compares the launch up to the exit).
    #[arg(long, value_name = "T")]
    pub to: Option<f64>,
}

impl RecordArgs {
    /// The record's selected part, and its file's name for messages.
    pub fn load(&self) -> Result<(Record, String), Error> {
        let what = self.data.display().to_string();
        let text = read_text(&self.data)?;
        let record = Record::from_csv(&text, &what)?.select(&self.channels, self.from, self.to)?;
        Ok((record, what))
    }
}

/// `fit`.
#[derive(Args)]
pub struct FitArgs {
    #[command(flatten)]
    pub record: RecordArgs,
    /// The keys to fit, e.g. `--fit ground_stiffness,ground_damping,ramp_modulus`.
    #[arg(
        long = "fit",
        value_delimiter = ',',
        required = true,
        value_name = "KEY,..."
    )]
    pub keys: Vec<String>,
    /// Known weights, one over a channel's noise standard deviation in its unit, e.g.
    /// `--weights tip_deflection_acceleration_m_s2=40`; the others from the residuals.
    #[arg(long, value_delimiter = ',', value_name = "CHANNEL=W,...")]
    pub weights: Vec<String>,
    /// The most Levenberg–Marquardt iterations (one launch each).
    #[arg(long, default_value_t = 100)]
    pub max_iterations: usize,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the result as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `fit.json`, `fit.txt`, the fitted launcher file `launcher.toml`, a figure per
    /// channel of the record against the fit (`fit-CHANNEL.svg`/`.png`) and the residuals'
    /// figure (`residuals.svg`/`.png`) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `fmu`.
#[derive(Args)]
pub struct FmuArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    /// The FMU to write (`.fmu`).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// The interfaces it offers: Model Exchange, Co-Simulation or both.
    #[arg(long, value_enum, default_value = "both")]
    pub interface: InterfaceArg,
}

/// The interfaces of an FMU.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum InterfaceArg {
    Me,
    Cs,
    Both,
}

/// `montecarlo`.
#[derive(Args)]
pub struct MonteCarloArgs {
    /// An uncertain key: `KEY=normal(mean,sd)`, `lognormal(median,sigma)`, `uniform(lo,hi)` or
    /// `truncnormal(mean,sd,lo,hi)` (repeatable).
    #[arg(long = "dist", value_name = "KEY=DISTRIBUTION")]
    pub dist: Vec<String>,
    /// A TOML file with a `[distributions]` table (`key = "lognormal(2e7, 0.5)"`) and an
    /// optional `[correlations]` table (`"key1,key2" = 0.3`).
    #[arg(long, value_name = "FILE")]
    pub distributions: Option<PathBuf>,
    /// Correlate the normal scores of two uncertain keys (Gaussian copula): `KEY1,KEY2=RHO`.
    #[arg(
        long = "correlate",
        value_name = "KEY1,KEY2=RHO",
        allow_hyphen_values = true
    )]
    pub correlate: Vec<String>,
    /// How many cases.
    #[arg(long, default_value_t = 1000)]
    pub n: u64,
    /// The random seed: case i of seed S is the same draw on any machine and thread count.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Estimate the small probability of this criterion's failure by importance sampling
    /// around its design point: stable, ramp_within_allowable, tip_rising_at_exit or
    /// ramp_stress_within_allowable.
    #[arg(long, value_name = "CRITERION")]
    pub importance: Option<String>,
    /// Folder for `cases.csv` (one row per case as the run goes), `summary.json`,
    /// `summary.txt`, `run.json`, `launcher.toml`, histograms and the convergence plot.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Go on with the run in DIR (after a kill, or with a larger --n); the result is the same
    /// as an uninterrupted run's.
    #[arg(long)]
    pub resume: bool,
    /// Replace the results of an earlier run in DIR.
    #[arg(long)]
    pub overwrite: bool,
    /// How cases whose launch cannot run count: `exclude` (left out of the probabilities,
    /// the default) or `fail` (as failing every event). Their number and reasons are reported.
    #[arg(long, default_value = "exclude", value_name = "exclude|fail", value_parser = str::parse::<FailedRuns>)]
    pub failed_runs: FailedRuns,
    /// Print the summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
}

/// `limit`.
#[derive(Args)]
pub struct LimitArgs {
    /// The key and its range: `KEY=LO:HI`.
    #[arg(long, value_name = "KEY=LO:HI", allow_hyphen_values = true)]
    pub vary: String,
    /// The verdict: stable, ramp_within_allowable, tip_rising_at_exit or
    /// ramp_stress_within_allowable.
    #[arg(long)]
    pub criterion: String,
    /// Grid points over the range before each flip is refined (every flip between two grid
    /// points that differ is found).
    #[arg(long, default_value_t = 21)]
    pub grid: usize,
    /// Space the grid evenly in the logarithm (for a range over decades, e.g. ground stiffness).
    #[arg(long)]
    pub log: bool,
    /// Print the result as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `limit.json`, `margin.csv`, `launcher.toml` and the margin figure into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
}

/// `salvo`.
#[derive(Args)]
pub struct SalvoArgs {
    /// How many rockets.
    #[arg(long, default_value_t = 4)]
    pub rockets: usize,
    /// The time between two ignitions [s].
    #[arg(
        long,
        value_name = "T",
        conflicts_with = "schedule",
        allow_hyphen_values = true
    )]
    pub interval: Option<f64>,
    /// The ignition times [s], one per rocket: `t1,t2,...` (instead of --interval).
    #[arg(long, value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub schedule: Option<String>,
    /// Each rocket's mass [kg]: `m1,m2,...` (default: rocket_mass for all).
    #[arg(long, value_name = "M1,M2,...")]
    pub rocket_masses: Option<String>,
    /// Each rocket's thrust factor: `s1,s2,...` (default: thrust_scale for all).
    #[arg(long, value_name = "S1,S2,...")]
    pub thrust_scales: Option<String>,
    /// Each rocket's tube, in firing order, as lateral:vertical offsets from the pack's axis
    /// [m]: `0.3:0.1,-0.3:0.1,...` (a model with tubes: spatial; default: the case's tube).
    #[arg(long, value_name = "Y1:Z1,Y2:Z2,...", allow_hyphen_values = true)]
    pub tubes: Option<String>,
    /// Instead of one salvo: the order of the --tubes (fired at --interval) whose worst exit
    /// disturbance is the smallest, against the order given.
    #[arg(long, requires = "tubes")]
    pub best_order: bool,
    /// What --best-order judges an order by: the worst exit disturbance of any round, their
    /// root mean square (the dispersion), or the worst of the rounds after the first.
    #[arg(long, value_enum, default_value = "worst", requires = "best_order")]
    pub order_objective: OrderObjective,
    /// Follow the launcher until this time after the first ignition [s] (at least to the
    /// last exit; default: the last exit plus one interval, or 1 s).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub end: Option<f64>,
    /// Instead of one salvo: the worst exit disturbance against the interval, `A:B:N`.
    #[arg(long, value_name = "A:B:N")]
    pub interval_scan: Option<String>,
    /// The model (a launch model with a launcher-only twin: complete, spatial).
    #[arg(long, default_value = "complete")]
    pub model: String,
    /// Ramp shape functions of the complete model, 1 to 6.
    #[arg(long, value_name = "N")]
    pub ramp_modes: Option<usize>,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the result as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write `summary.json`, `summary.txt` (as every command), `series.csv`, `launcher.toml` (or the scan's
    /// `interval_scan.csv` and figure) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// With --out, draw the salvo's time histories with each exit marked.
    #[arg(long, requires = "out")]
    pub plot: bool,
    /// Time step of the written series [s].
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub output_step: f64,
}
