//! What a launch reports: the summary with its verdicts (its JSON keys are a stable interface),
//! and the time series as a table with named columns.
//!
//! The verdicts are the paper's stability criteria: the launcher is stable while the ground
//! under both supports stays compressed (Δ_A ≥ 0 and Δ_D ≥ 0; the first instant either is
//! negative is lift-off); the ramp is stable while the tip's deflection stays within the
//! allowable one; for range, the tip should not move towards the ground at exit. A model
//! that lacks a quantity reports it as null, and a verdict it cannot judge as null.

use std::collections::BTreeMap;

use crate::numerics::integrator::Counters;

/// The first loss of contact under a support.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LiftOff {
    /// Time [s].
    pub time_s: f64,
    /// Which support: "A" or "D".
    pub support: String,
}

/// A support leaving or landing on the ground (unilateral contact).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ContactChange {
    /// Time [s].
    pub time_s: f64,
    /// Which support.
    pub support: String,
    /// Whether it touches the ground after the change.
    pub in_contact: bool,
}

/// Extremes over a stretch of the launch.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Extremes {
    /// Smallest Δ_A [m] (of any support at A).
    pub min_ground_compression_a_m: Option<f64>,
    /// When [s].
    pub min_ground_compression_a_time_s: Option<f64>,
    /// Smallest Δ_D [m].
    pub min_ground_compression_d_m: Option<f64>,
    /// When [s].
    pub min_ground_compression_d_time_s: Option<f64>,
    /// Largest |η(l10)| [m].
    pub max_abs_tip_deflection_m: Option<f64>,
    /// When [s].
    pub max_abs_tip_deflection_time_s: Option<f64>,
    /// Each support's smallest compression and when, where an end has more than one
    /// support (`min_ground_compression_a_left_m`, `..._time_s`); the end's keys above are
    /// then the smallest of its supports'.
    #[serde(flatten)]
    pub supports: BTreeMap<String, Option<f64>>,
    /// The design loads.
    #[serde(flatten)]
    pub loads: Loads,
}

/// The design loads over a stretch of the launch (docs/model.md, "Loads"), by summary key:
/// every key of `launch::loads::LOAD_KEYS`, null where the model lacks the part. Forces in N
/// (the supports' positive in compression), moments in N m, stresses in Pa, times in s.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
#[serde(transparent)]
pub struct Loads(pub BTreeMap<String, Option<f64>>);

impl Loads {
    /// A load by key (None where the model lacks it or the key is not a load's).
    pub fn get(&self, key: &str) -> Option<f64> {
        self.0.get(key).copied().flatten()
    }
}

/// A quantity along the ramp at two instants, station by station.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Diagram {
    /// The stations' positions from the pivot [m] (the cylinder's appears twice: the values
    /// just below and just above it).
    pub position_m: Vec<f64>,
    /// At rest [N m].
    pub at_rest_n_m: Vec<f64>,
    /// At the instant of the largest magnitude [N m].
    pub at_peak_n_m: Vec<f64>,
    /// That instant [s].
    pub peak_time_s: f64,
}

/// The allowables a launch's verdicts judge against (the case keys of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Allowables {
    /// `allowable_tip_deflection` [m].
    pub allowable_tip_deflection_m: f64,
    /// `ramp_allowable_stress` [Pa].
    pub ramp_allowable_stress_pa: f64,
}

/// The summary of a launch.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Summary {
    /// Model simulated.
    pub model: String,
    /// Thrust used.
    pub thrust: String,
    /// Rocket mass [kg].
    pub rocket_mass_kg: Option<f64>,
    /// Time the rocket starts to slide [s].
    pub release_time_s: Option<f64>,
    /// Time the rocket leaves the ramp (ξ2 = l10) [s].
    pub exit_time_s: Option<f64>,
    /// ξ̇2 at exit [m/s].
    pub exit_speed_m_s: Option<f64>,
    /// η(l10) at exit [m].
    pub tip_deflection_at_exit_m: Option<f64>,
    /// dη(l10)/dt at exit [m/s].
    pub tip_velocity_at_exit_m_s: Option<f64>,
    /// The direction of the ramp's tip at exit, β + η′(l10) [rad].
    pub ramp_angle_at_exit_rad: Option<f64>,
    /// Its rate at exit [rad/s].
    pub ramp_rate_at_exit_rad_s: Option<f64>,
    /// The lateral quantities at exit, by the keys of `AT_EXIT` (null where the model lacks
    /// the output: a planar model).
    #[serde(flatten)]
    pub at_exit: BTreeMap<String, Option<f64>>,
    /// The extremes while the launch is inside the model.
    #[serde(flatten)]
    pub extremes: Extremes,
    /// What the verdicts judge against.
    #[serde(flatten)]
    pub allowables: Allowables,
    /// Both supports in contact throughout.
    pub stable: Option<bool>,
    /// |η(l10)| within the allowable tip deflection throughout.
    pub ramp_within_allowable: Option<bool>,
    /// dη(l10)/dt ≥ 0 at exit.
    pub tip_rising_at_exit: Option<bool>,
    /// The largest bending stress along the ramp within the allowable stress throughout.
    pub ramp_stress_within_allowable: Option<bool>,
    /// Both supports on the ground in the free motion after the exit (where followed).
    pub stable_after_exit: Option<bool>,
    /// |η(l10)| within the allowable after the exit (where followed).
    pub ramp_within_allowable_after_exit: Option<bool>,
    /// The bending stress within the allowable after the exit (where followed).
    pub ramp_stress_within_allowable_after_exit: Option<bool>,
    /// The resting state: each coordinate (`xi0_m`) and each output (`tip_deflection_m`).
    #[serde(rename = "static")]
    pub static_state: BTreeMap<String, f64>,
    /// The ramp's bending moment along its length at rest and at the instant of its largest
    /// magnitude (inside the model), if the model has the field.
    pub ramp_bending_moment_diagram: Option<Diagram>,
    /// First lift-off, if any.
    pub lift_off: Option<LiftOff>,
    /// Results after this time [s] are outside the model (after a lift-off with bilateral
    /// springs, which would pull the launcher down).
    pub outside_model_after_s: Option<f64>,
    /// The extremes after that time, flagged as outside the model.
    pub outside_model: Option<Extremes>,
    /// The launcher's free motion after the exit, where it was followed
    /// (`Settings::after_exit_s`).
    pub after_exit: Option<AfterExit>,
    /// Supports leaving and landing (unilateral contact).
    pub contact_changes: Vec<ContactChange>,
    /// What ended the launch: "exit" or "lift-off".
    pub ended_by: String,
    /// Times at which η(l10) changes sign [s].
    pub tip_deflection_sign_changes_s: Vec<f64>,
    /// The paper's thrust fit went negative from this time and was clamped to zero [s].
    pub thrust_clamped_from_s: Option<f64>,
    /// The launch ran past the end of the thrust history's measured range [s].
    pub thrust_beyond_range_after_s: Option<f64>,
    /// Warnings for a reader of the result.
    pub warnings: Vec<String>,
    /// Integrator work.
    pub counters: Counters,
}

/// The launcher after the rocket has left: its free motion (the launch model's launcher-only
/// twin, from the state at the exit), its extremes and the verdicts over it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct AfterExit {
    /// The model of the free launcher.
    pub free_model: String,
    /// The time it was followed to [s].
    pub until_s: f64,
    /// Whether it ended there because it had settled (else at the cap, `after_exit_s`).
    pub settled: bool,
    /// The extremes over the free motion (times from ignition).
    #[serde(flatten)]
    pub extremes: Extremes,
    /// The first time a support's compression fell to zero after the exit.
    pub lift_off: Option<LiftOff>,
}

/// A verdict of the summary.
pub struct Verdict {
    /// Its JSON and CSV key.
    pub key: &'static str,
    /// The criterion, for people.
    pub label: &'static str,
    /// How to read it (None: the model cannot judge it).
    pub read: fn(&Summary) -> Option<bool>,
}

/// The verdicts, by name: the paper's stability criteria, and the same over the free motion
/// after the exit where it was followed (the one table the text, the tables, `--strict` and the
/// criteria read).
pub static VERDICTS: &[Verdict] = &[
    Verdict {
        key: "stable",
        label: "launcher stable (both supports on the ground to the exit)",
        read: |s| s.stable,
    },
    Verdict {
        key: "ramp_within_allowable",
        label: "ramp within the allowable tip deflection",
        read: |s| s.ramp_within_allowable,
    },
    Verdict {
        key: "tip_rising_at_exit",
        label: "tip not moving towards the ground at exit",
        read: |s| s.tip_rising_at_exit,
    },
    Verdict {
        key: "ramp_stress_within_allowable",
        label: "ramp's bending stress within the allowable stress",
        read: |s| s.ramp_stress_within_allowable,
    },
    Verdict {
        key: "stable_after_exit",
        label: "launcher stable after the exit too (free motion)",
        read: |s| s.stable_after_exit,
    },
    Verdict {
        key: "ramp_within_allowable_after_exit",
        label: "tip deflection within the allowable after the exit too",
        read: |s| s.ramp_within_allowable_after_exit,
    },
    Verdict {
        key: "ramp_stress_within_allowable_after_exit",
        label: "bending stress within the allowable after the exit too",
        read: |s| s.ramp_stress_within_allowable_after_exit,
    },
];

impl Summary {
    /// Whether any verdict that could be judged failed.
    pub fn any_verdict_fails(&self) -> bool {
        VERDICTS.iter().any(|v| (v.read)(self) == Some(false))
    }
}

/// An output's value or rate read at exit into the summary.
pub struct AtExit {
    /// The summary key.
    pub key: &'static str,
    /// The model's output.
    pub output: &'static str,
    /// Its rate (not its value).
    pub rate: bool,
}

/// The lateral quantities a summary reads at exit, where the model has the output.
pub const AT_EXIT: &[AtExit] = &[
    AtExit {
        key: "lateral_tip_deflection_at_exit_m",
        output: "lateral_tip_deflection",
        rate: false,
    },
    AtExit {
        key: "lateral_tip_velocity_at_exit_m_s",
        output: "lateral_tip_deflection",
        rate: true,
    },
    AtExit {
        key: "yaw_rate_at_exit_rad_s",
        output: "tube_azimuth",
        rate: true,
    },
    AtExit {
        key: "rocket_lateral_velocity_at_exit_m_s",
        output: "rocket_lateral",
        rate: true,
    },
];

/// A column of the time series.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Its key, with the unit (`xi2_m`).
    pub key: String,
    /// What it is.
    pub description: String,
}

/// The time series of a launch: named columns, one row per output instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// The columns.
    pub columns: Vec<Column>,
    /// The rows, each with a value per column.
    pub rows: Vec<Vec<f64>>,
}

impl Series {
    /// The index of a column by key.
    pub fn column(&self, key: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.key == key)
    }

    /// (t, value) of a column, if the series has it.
    pub fn pairs(&self, key: &str) -> Option<Vec<(f64, f64)>> {
        let i = self.column(key)?;
        Some(self.rows.iter().map(|r| (r[0], r[i])).collect())
    }
}

/// A simulated launch.
#[derive(Clone, Debug, PartialEq)]
pub struct Launch {
    /// The summary and verdicts.
    pub summary: Summary,
    /// The time series, if one was asked for.
    pub series: Series,
    /// The state where the launch ended (at the exit): the coordinates, then their rates, in
    /// the model's order; what the launcher carries into the time after the rocket left.
    pub final_state: Vec<f64>,
}
