//! Salvos: rockets fired one after another from one launcher. Each rocket's launch starts in
//! the motion the previous one left the launcher in; between rockets the launcher goes on
//! vibrating as the model without a sliding rocket (the launch model's `…_free` twin, derived
//! from the same energies), its state carried over by coordinate name.
//!
//! The unfired rockets ride as one mass at the pivot P (the model's `riding_mass`), where
//! the next rocket starts: a rocket moving from "riding" to "held at ξ2 = 0" moves no mass,
//! so the state carries over unchanged at each ignition. (Their real places on a multi-rail
//! ramp would add a little pitch inertia; at the pivot they change the launcher's mass and
//! weight as the salvo empties the ramp, which is what moves its frequencies.)

use rayon::prelude::*;

use crate::case::Case;
use crate::error::Error;
use crate::launch::coast::Coast;
pub use crate::launch::coast::{carry, free_twin};
use crate::launch::loads::PEAK;
use crate::launch::summary::{Column, Loads};
use crate::launch::{
    coast_from, simulate_from, ContactModel, Extremes, Launch, LiftOff, Series, Settings,
};
use crate::model::ModelInfo;

/// One rocket of a salvo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rocket {
    /// Its mass [kg].
    pub mass: f64,
    /// The factor on its thrust history.
    pub thrust_scale: f64,
    /// Its ignition time [s], on the schedule's clock (the launcher rests before the first).
    pub ignition: f64,
    /// Its tube's offsets from the pack's axis [m], lateral and vertical (a model with tubes,
    /// `spatial`); None: the case's.
    pub tube: Option<[f64; 2]>,
}

/// What one rocket of a salvo did (times on the schedule's clock).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RocketResult {
    /// Its ignition time [s].
    pub ignition_time_s: f64,
    /// Its mass [kg].
    pub rocket_mass_kg: f64,
    /// The unfired rockets riding at the pivot during its launch [kg].
    pub riding_mass_kg: f64,
    /// Its tube's lateral offset from the pack's axis [m], where the salvo gives its tube.
    pub tube_lateral_offset_m: Option<f64>,
    /// Its tube's vertical offset [m].
    pub tube_vertical_offset_m: Option<f64>,
    /// When it started to slide [s].
    pub release_time_s: Option<f64>,
    /// When it left the ramp [s].
    pub exit_time_s: Option<f64>,
    /// Its speed at exit [m/s].
    pub exit_speed_m_s: Option<f64>,
    /// η(l10) at its exit [m].
    pub tip_deflection_at_exit_m: Option<f64>,
    /// dη(l10)/dt at its exit [m/s].
    pub tip_velocity_at_exit_m_s: Option<f64>,
    /// The direction of the ramp's tip at its exit, β + η′(l10) [rad].
    pub ramp_angle_at_exit_rad: Option<f64>,
    /// Its rate at exit [rad/s].
    pub ramp_rate_at_exit_rad_s: Option<f64>,
    /// Its lateral exit disturbance (the summary's `AT_EXIT` keys; null for a planar model).
    #[serde(flatten)]
    pub at_exit: std::collections::BTreeMap<String, Option<f64>>,
    /// The smallest Δ_A during its launch [m].
    pub min_ground_compression_a_m: Option<f64>,
    /// The smallest Δ_D during its launch [m].
    pub min_ground_compression_d_m: Option<f64>,
    /// The largest |η(l10)| during its launch [m].
    pub max_abs_tip_deflection_m: Option<f64>,
    /// The launch's verdicts.
    pub stable: Option<bool>,
    /// |η(l10)| within the allowable during its launch.
    pub ramp_within_allowable: Option<bool>,
    /// The tip rising at its exit.
    pub tip_rising_at_exit: Option<bool>,
    /// The ramp's bending stress within the allowable during its launch.
    pub ramp_stress_within_allowable: Option<bool>,
    /// The design loads during its launch (times from the salvo's start).
    #[serde(flatten)]
    pub loads: Loads,
}

/// A whole salvo.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Salvo {
    /// The launch model (the free phases use its `…_free` twin).
    pub model: String,
    /// The model between rockets.
    pub free_model: String,
    /// Each rocket, in firing order.
    pub rockets: Vec<RocketResult>,
    /// Both supports on the ground throughout the salvo.
    pub stable: bool,
    /// The smallest Δ_A over the salvo [m].
    pub min_ground_compression_a_m: Option<f64>,
    /// The smallest Δ_D over the salvo [m].
    pub min_ground_compression_d_m: Option<f64>,
    /// The largest |η(l10)| over the salvo [m].
    pub max_abs_tip_deflection_m: Option<f64>,
    /// |η(l10)| within the allowable throughout.
    pub ramp_within_allowable: Option<bool>,
    /// The ramp's largest bending stress within the allowable throughout.
    pub ramp_stress_within_allowable: Option<bool>,
    /// The design loads over the whole salvo, launches and the stretches between them.
    #[serde(flatten)]
    pub loads: Loads,
    /// The first lift-off, if any.
    pub lift_off: Option<LiftOff>,
    /// Each exit quantity over the rounds: the launcher's share of the dispersion.
    pub exit_spread: Vec<ExitSpread>,
    /// The end of the simulated time [s].
    pub end_time_s: f64,
    /// The time series of the whole salvo, if one was asked for.
    #[serde(skip)]
    pub series: Series,
}

/// One exit quantity over a salvo's rounds: what the launcher gives each rocket as it leaves,
/// the first (fired from rest) apart from the later ones (fired from a moving launcher).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ExitSpread {
    /// The rockets' key (`ramp_rate_at_exit_rad_s`, …).
    pub key: String,
    /// The first round's.
    pub first: f64,
    /// The mean over every round.
    pub mean: f64,
    /// √(mean of the squares) over every round.
    pub rms: f64,
    /// The standard deviation about the mean (the spread round to round).
    pub std: f64,
    /// The value of the round after the first that differs most from the first's (None for
    /// one round).
    pub worst_later: Option<f64>,
    /// Its round (1-based, as the text and the rows number them).
    pub worst_later_round: Option<usize>,
}

/// The exit quantities whose spread a salvo reports: the ramp's tip and its direction at
/// each exit, and the lateral ones of a spatial model.
fn exit_spread(rockets: &[RocketResult]) -> Vec<ExitSpread> {
    let exit = |r: &RocketResult| -> Vec<(String, Option<f64>)> {
        let planar = [
            ("tip_deflection_at_exit_m", r.tip_deflection_at_exit_m),
            ("tip_velocity_at_exit_m_s", r.tip_velocity_at_exit_m_s),
            ("ramp_angle_at_exit_rad", r.ramp_angle_at_exit_rad),
            ("ramp_rate_at_exit_rad_s", r.ramp_rate_at_exit_rad_s),
        ];
        planar
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .chain(r.at_exit.iter().map(|(k, v)| (k.clone(), *v)))
            .collect()
    };
    let rows: Vec<_> = rockets.iter().map(exit).collect();
    let keys = rows
        .first()
        .map(|r| r.iter().map(|(k, _)| k.clone()).collect::<Vec<_>>());
    // Only a quantity every round has (every row holds the same keys in the same order).
    keys.unwrap_or_default()
        .into_iter()
        .enumerate()
        .filter_map(|(i, key)| {
            let values: Vec<f64> = rows.iter().map(|r| r[i].1).collect::<Option<_>>()?;
            Some((key, values))
        })
        .map(|(key, values)| {
            let n = values.len() as f64;
            let mean = values.iter().sum::<f64>() / n;
            let rms = (values.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
            let std = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
            let later = values
                .iter()
                .enumerate()
                .skip(1)
                .max_by(|a, b| (a.1 - values[0]).abs().total_cmp(&(b.1 - values[0]).abs()));
            ExitSpread {
                key,
                first: values[0],
                mean,
                rms,
                std,
                worst_later: later.map(|(_, v)| *v),
                worst_later_round: later.map(|(k, _)| k + 1),
            }
        })
        .collect()
}

fn min(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) | (None, x) => x,
    }
}

fn max(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.max(y)),
        (x, None) | (None, x) => x,
    }
}

/// The columns of a salvo's series: time, the rocket on the ramp, then the free model's.
fn salvo_columns(free: &[Column]) -> Vec<Column> {
    let mut c = vec![
        free[0].clone(),
        Column {
            key: "rocket_on_ramp".into(),
            description: "the rocket on the ramp (1, 2, ...; 0 between rockets)".into(),
        },
    ];
    c.extend(free[1..].iter().cloned());
    c
}

/// Append a launch's rows (times from its ignition at `t0`) in the salvo's columns.
fn append_launch(series: &mut Series, launch: &Launch, t0: f64, rocket: usize) {
    let index: Vec<Option<usize>> = series
        .columns
        .iter()
        .map(|c| launch.series.column(&c.key))
        .collect();
    let last = series.rows.last().map_or(f64::NEG_INFINITY, |r| r[0]);
    // The ignition's row is the coast's last one already.
    for row in launch.series.rows.iter().filter(|r| t0 + r[0] > last) {
        let mut out = Vec::with_capacity(series.columns.len());
        for (k, i) in index.iter().enumerate() {
            out.push(match (k, i) {
                (0, _) => t0 + row[0],
                (1, _) => rocket as f64,
                (_, Some(i)) => row[*i],
                (_, None) => f64::NAN,
            });
        }
        series.rows.push(out);
    }
}

fn append_coast(series: &mut Series, coast: &Coast) {
    for row in &coast.series.rows {
        let mut out = Vec::with_capacity(row.len() + 1);
        out.push(row[0]);
        out.push(0.0);
        out.extend_from_slice(&row[1..]);
        series.rows.push(out);
    }
}

/// How long to follow the launcher after the last rocket.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// Until this time [s], on the schedule's clock (after the last exit, or an error).
    At(f64),
    /// For this long after the last exit [s].
    After(f64),
}

/// Fire `rockets` (in order of ignition) from the launcher of `base`, and follow the launcher
/// to `end`.
pub fn salvo(
    base: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    rockets: &[Rocket],
    end: End,
) -> Result<Salvo, Error> {
    if rockets.is_empty() {
        return Err(Error::usage("rockets", "`rockets` must be at least 1"));
    }
    // The salvo follows the launcher between rockets and after the last itself.
    let settings = &Settings {
        after_exit_s: 0.0,
        ..settings.clone()
    };
    if settings.contact == ContactModel::Unilateral {
        return Err(Error::usage(
            "contact",
            "a salvo keeps the supports on bilateral springs between rockets: `contact` unilateral is not available for salvos",
        ));
    }
    // The file of a single launch may state the default (nothing riding): the same case.
    if base.values.get("riding_mass").is_some_and(|m| m != 0.0) {
        return Err(Error::Parameter {
            key: "riding_mass".into(),
            reason: "a salvo sets it from the unfired rockets; give their masses with `rocket_masses` instead (0, nothing riding, is accepted)".into(),
        });
    }
    for (k, r) in rockets.iter().enumerate() {
        if !(r.ignition.is_finite() && r.ignition >= 0.0) {
            return Err(Error::usage(
                "schedule",
                format!(
                    "`schedule`: rocket {}: ignition time {} s is not a time ≥ 0",
                    k + 1,
                    r.ignition
                ),
            ));
        }
        if k > 0 && r.ignition <= rockets[k - 1].ignition {
            return Err(Error::usage(
                "schedule",
                format!(
                    "`schedule`: rocket {} fires at {} s, not after rocket {} at {} s: give increasing times",
                    k + 1,
                    r.ignition,
                    k,
                    rockets[k - 1].ignition
                ),
            ));
        }
    }
    if let End::At(at) = end {
        let last = rockets[rockets.len() - 1].ignition;
        if at <= last {
            return Err(Error::usage(
                "end",
                format!("`end` {at} s is not after the last ignition, at {last} s: a salvo runs at least until its last rocket leaves the ramp"),
            ));
        }
    }
    let free = free_twin(model)?;
    let has_tubes = model.parameter("tube_lateral_offset").is_some();
    for (k, r) in rockets.iter().enumerate() {
        if let Some(tube) = r.tube {
            if !has_tubes {
                return Err(Error::usage(
                    "tubes",
                    format!(
                        "`tubes`: {} has no tubes off the pack's axis: give tubes to a model with them (spatial)",
                        model.name
                    ),
                ));
            }
            if !tube.iter().all(|x| x.is_finite()) {
                return Err(Error::usage(
                    "tubes",
                    format!(
                        "`tubes`: rocket {}: offsets {tube:?} m are not finite",
                        k + 1
                    ),
                ));
            }
        }
        // Each rocket's own values, named as the user gave them (not as the case key the
        // salvo sets from them, `riding_mass` for the unfired ones).
        if !(r.mass.is_finite() && r.mass > 0.0) {
            return Err(Error::usage(
                "rocket_masses",
                format!(
                    "`rocket_masses`: rocket {}: mass {} kg is not a positive mass",
                    k + 1,
                    r.mass
                ),
            ));
        }
        if !(r.thrust_scale.is_finite() && r.thrust_scale > 0.0) {
            return Err(Error::usage(
                "thrust_scales",
                format!(
                    "`thrust_scales`: rocket {}: thrust scale {} is not a positive factor",
                    k + 1,
                    r.thrust_scale
                ),
            ));
        }
    }
    // Times are the schedule's own: the launcher rests until the first ignition.
    let mut series = Series {
        columns: vec![],
        rows: vec![],
    };
    let mut results = vec![];
    let mut state: Option<Vec<f64>> = None;
    let mut t = rockets[0].ignition;
    let mut whole = Whole::default();
    for (k, r) in rockets.iter().enumerate() {
        let riding: f64 = rockets[k + 1..].iter().map(|o| o.mass).sum();
        let mut case = base
            .with("rocket_mass", r.mass)?
            .with("thrust_scale", r.thrust_scale)?
            .with("riding_mass", riding)?;
        if let Some([lateral, vertical]) = r.tube {
            case = case
                .with("tube_lateral_offset", lateral)?
                .with("tube_vertical_offset", vertical)?;
        }
        let t0 = r.ignition;
        // The launcher between the previous rocket's exit and this ignition.
        if let Some(s) = &state {
            if t0 < t {
                return Err(Error::usage(
                    "interval",
                    format!(
                        "`interval`: rocket {} would fire at {t0} s, before rocket {k} leaves the ramp at {t:.6} s: lengthen the interval",
                        k + 1
                    ),
                ));
            }
            let coast_case = base.with("riding_mass", riding + r.mass)?;
            let c = coast_from(&coast_case, free, settings, s, (t, t0), None)?;
            whole.add(&c.extremes, c.lift_off.clone());
            if settings.output_step.is_some() {
                append_coast(&mut series, &c);
            }
            state = Some(carry(free, &c.final_state, model));
        }
        let launch = simulate_from(&case, model, settings, state.as_deref())?;
        let s = &launch.summary;
        if settings.output_step.is_some() {
            if series.columns.is_empty() {
                series.columns = salvo_columns(&crate::launch::coast::columns_of(free));
            }
            append_launch(&mut series, &launch, t0, k + 1);
        }
        let e = &s.extremes;
        let lifted = s.lift_off.as_ref().map(|l| LiftOff {
            time_s: t0 + l.time_s,
            support: l.support.clone(),
        });
        whole.add(e, lifted);
        whole.loads = whole.loads.combined(&e.loads.shifted(t0));
        if let Some(o) = &s.outside_model {
            whole.add(o, None);
            whole.loads = whole.loads.combined(&o.loads.shifted(t0));
        }
        let shift = |x: Option<f64>| x.map(|x| t0 + x);
        results.push(RocketResult {
            ignition_time_s: t0,
            rocket_mass_kg: r.mass,
            riding_mass_kg: riding,
            tube_lateral_offset_m: r.tube.map(|t| t[0]),
            tube_vertical_offset_m: r.tube.map(|t| t[1]),
            release_time_s: shift(s.release_time_s),
            exit_time_s: shift(s.exit_time_s),
            exit_speed_m_s: s.exit_speed_m_s,
            tip_deflection_at_exit_m: s.tip_deflection_at_exit_m,
            tip_velocity_at_exit_m_s: s.tip_velocity_at_exit_m_s,
            ramp_angle_at_exit_rad: s.ramp_angle_at_exit_rad,
            ramp_rate_at_exit_rad_s: s.ramp_rate_at_exit_rad_s,
            at_exit: s.at_exit.clone(),
            min_ground_compression_a_m: e.min_ground_compression_a_m,
            min_ground_compression_d_m: e.min_ground_compression_d_m,
            max_abs_tip_deflection_m: e.max_abs_tip_deflection_m,
            stable: s.stable,
            ramp_within_allowable: s.ramp_within_allowable,
            tip_rising_at_exit: s.tip_rising_at_exit,
            ramp_stress_within_allowable: s.ramp_stress_within_allowable,
            loads: e.loads.shifted(t0),
        });
        t = t0 + s.exit_time_s.unwrap_or(0.0);
        state = Some(carry(model, &launch.final_state, free));
    }
    // The launcher after the last rocket, to the end.
    let end = match end {
        End::At(at) if at < t => {
            return Err(Error::usage(
                "end",
                format!("`end` {at} s comes before the last rocket leaves the ramp, at {t:.6} s: a salvo runs at least until then"),
            ))
        }
        End::At(at) => at,
        End::After(dt) => t + dt.max(0.0),
    };
    if let Some(s) = &state {
        let c = coast_from(base, free, settings, s, (t, end), None)?;
        whole.add(&c.extremes, c.lift_off.clone());
        whole.loads = whole.loads.combined(&c.extremes.loads);
        if settings.output_step.is_some() {
            append_coast(&mut series, &c);
        }
    }
    let Whole {
        min_a,
        min_d,
        max_tip,
        lift_off,
        loads,
    } = whole;
    let allowables = base.for_model(model)?.resolved.allowables();
    let allowable = allowables.allowable_tip_deflection_m;
    let stress = loads.get(PEAK.stress);
    let stable = lift_off.is_none()
        && [min_a, min_d].iter().flatten().all(|&d| d >= 0.0)
        && results.iter().all(|r| r.stable != Some(false));
    Ok(Salvo {
        model: model.name.to_string(),
        free_model: free.name.to_string(),
        exit_spread: exit_spread(&results),
        rockets: results,
        stable,
        min_ground_compression_a_m: min_a,
        min_ground_compression_d_m: min_d,
        max_abs_tip_deflection_m: max_tip,
        ramp_within_allowable: max_tip.map(|m| m <= allowable),
        ramp_stress_within_allowable: stress.map(|m| m <= allowables.ramp_allowable_stress_pa),
        loads,
        lift_off,
        end_time_s: end,
        series,
    })
}

/// The extremes over the whole salvo, launches and the stretches between them.
#[derive(Default)]
struct Whole {
    min_a: Option<f64>,
    min_d: Option<f64>,
    max_tip: Option<f64>,
    lift_off: Option<LiftOff>,
    loads: Loads,
}

impl Whole {
    /// Take in a stretch's extremes and its first lift-off, if any (the earliest is kept).
    fn add(&mut self, e: &Extremes, lift_off: Option<LiftOff>) {
        self.min_a = min(self.min_a, e.min_ground_compression_a_m);
        self.min_d = min(self.min_d, e.min_ground_compression_d_m);
        self.max_tip = max(self.max_tip, e.max_abs_tip_deflection_m);
        if self.lift_off.is_none() {
            self.lift_off = lift_off;
        }
    }
}

/// The worst exit disturbance of a salvo: the largest |ramp rate| and |tip velocity| at any
/// rocket's exit.
pub fn worst_exit(s: &Salvo) -> (f64, f64) {
    let worst = |f: fn(&RocketResult) -> Option<f64>| {
        s.rockets
            .iter()
            .filter_map(f)
            .map(f64::abs)
            .fold(0.0, f64::max)
    };
    (
        worst(|r| r.ramp_rate_at_exit_rad_s),
        worst(|r| r.tip_velocity_at_exit_m_s),
    )
}

/// One point of an interval scan.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScanPoint {
    /// The firing interval [s].
    pub interval_s: f64,
    /// The largest |ramp rate| at any exit [rad/s].
    pub worst_ramp_rate_rad_s: f64,
    /// The largest |tip velocity| at any exit [m/s].
    pub worst_tip_velocity_m_s: f64,
    /// Whether the salvo stayed on its supports.
    pub stable: bool,
}

/// Salvos of `rockets` at each interval (in parallel), the rockets' masses and thrusts as
/// given, every interval from the first ignition.
pub fn interval_scan(
    base: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    rockets: &[Rocket],
    intervals: &[f64],
) -> Result<Vec<ScanPoint>, Error> {
    let settings = Settings {
        output_step: None,
        ..settings.clone()
    };
    intervals
        .par_iter()
        .map(|&dt| {
            let fired: Vec<Rocket> = rockets
                .iter()
                .enumerate()
                .map(|(k, r)| Rocket {
                    ignition: k as f64 * dt,
                    ..*r
                })
                .collect();
            let s = salvo(base, model, &settings, &fired, End::After(0.0))?;
            let (rate, tip) = worst_exit(&s);
            Ok(ScanPoint {
                interval_s: dt,
                worst_ramp_rate_rad_s: rate,
                worst_tip_velocity_m_s: tip,
                stable: s.stable,
            })
        })
        .collect()
}

/// Sub-intervals of a refinement on each side of a scan's interior peak.
pub const REFINE_POINTS: usize = 4;

/// The scan refined around its peaks: for every interior local maximum of the worst ramp
/// rate, `REFINE_POINTS` more intervals on each side, out to its neighbours; every point
/// sorted by interval. (A peak between two coarse points is then found, not guessed.)
pub fn refined_scan(
    base: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    rockets: &[Rocket],
    coarse: Vec<ScanPoint>,
) -> Result<Vec<ScanPoint>, Error> {
    let mut more = vec![];
    for i in 1..coarse.len().saturating_sub(1) {
        let r = coarse[i].worst_ramp_rate_rad_s;
        if coarse[i - 1].worst_ramp_rate_rad_s < r && coarse[i + 1].worst_ramp_rate_rad_s <= r {
            for side in [i - 1, i + 1] {
                let (a, b) = (coarse[i].interval_s, coarse[side].interval_s);
                for k in 1..=REFINE_POINTS {
                    more.push(a + (b - a) * k as f64 / (REFINE_POINTS + 1) as f64);
                }
            }
        }
    }
    let mut all = coarse;
    all.extend(interval_scan(base, model, settings, rockets, &more)?);
    all.sort_by(|p, q| p.interval_s.total_cmp(&q.interval_s));
    Ok(all)
}

/// What a reader of a scan must know that its table does not say: a step coarse against
/// the launcher's slowest natural period (a peak can fall between the points), and a best
/// interval that is only the lower end of a flat floor.
pub fn scan_notes(scan: &[ScanPoint], step: f64, periods: &[f64]) -> Vec<String> {
    let mut notes = vec![];
    let slowest = periods.iter().copied().fold(0.0f64, f64::max);
    if slowest > 0.0 && step > slowest / 8.0 {
        notes.push(format!(
            "the scan's step, {step:.4} s, is coarse against the launcher's slowest natural period, {slowest:.4} s: the worst disturbance swings within a period, so a peak can fall between the points (those found are refined); scan with a step of at most {:.4} s",
            slowest / 8.0
        ));
    }
    let best = scan
        .iter()
        .min_by(|p, q| p.worst_ramp_rate_rad_s.total_cmp(&q.worst_ramp_rate_rad_s))
        .map(|p| p.interval_s);
    if let Some(b) = best {
        if let Some(&(lo, hi)) = quiet_intervals(scan)
            .iter()
            .find(|(lo, hi)| *lo <= b && b <= *hi && hi > lo)
        {
            notes.push(format!(
                "the best interval, {b:.5} s, lies on a flat floor ({lo:.5}-{hi:.5} s within 1 % of the first rocket's own, which a launch from rest sets): any interval there is as good, and the scan's minimum among them says nothing more"
            ));
        }
    }
    notes
}

/// The intervals to avoid: the scan's interior local maxima of the worst ramp rate more
/// than half as large again as the scan's floor (the smallest worst disturbance, which a
/// launch from rest sets: the first rocket's own).
pub fn intervals_to_avoid(scan: &[ScanPoint]) -> Vec<f64> {
    let floor = scan
        .iter()
        .map(|p| p.worst_ramp_rate_rad_s)
        .fold(f64::INFINITY, f64::min);
    (1..scan.len().saturating_sub(1))
        .filter(|&i| {
            let r = scan[i].worst_ramp_rate_rad_s;
            scan[i - 1].worst_ramp_rate_rad_s < r
                && scan[i + 1].worst_ramp_rate_rad_s <= r
                && r > 1.5 * floor
        })
        .map(|i| scan[i].interval_s)
        .collect()
}

/// The quiet stretches of a scan: runs of intervals whose worst ramp rate is within 1 % of
/// the floor, as (first, last) interval.
pub fn quiet_intervals(scan: &[ScanPoint]) -> Vec<(f64, f64)> {
    let floor = scan
        .iter()
        .map(|p| p.worst_ramp_rate_rad_s)
        .fold(f64::INFINITY, f64::min);
    let mut runs: Vec<(f64, f64)> = vec![];
    let mut open = false;
    for p in scan {
        if p.worst_ramp_rate_rad_s <= 1.01 * floor {
            match runs.last_mut() {
                Some(r) if open => r.1 = p.interval_s,
                _ => runs.push((p.interval_s, p.interval_s)),
            }
            open = true;
        } else {
            open = false;
        }
    }
    runs
}
