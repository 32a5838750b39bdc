//! The design loads of a launch, from the model's observed quantities (docs/model.md, "Loads"):
//! each one's smallest and largest value with when, found between step ends where its rate
//! changes sign (located on the dense output, as the supports' compressions are), and the
//! largest bending moment along the ramp, with where and when, from the moment's stations.

use std::borrow::Cow;

use super::context::Mode;
use super::extremes::{beats, hermite_extreme, Place, Reached};
use super::summary::Loads;
use crate::model::{Functions, ModelInfo, Prepared, MAX_INPUTS};
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::{Dense, Step};
use crate::numerics::vector::Phase;

/// The field whose largest magnitude along the ramp the summary reports.
pub const MOMENT_FIELD: &str = "ramp_bending_moment";

/// The keys of the largest bending moment along the ramp: its magnitude, where, when, and
/// the stress it makes.
pub struct PeakKeys {
    pub moment: &'static str,
    pub at: &'static str,
    pub time: &'static str,
    pub stress: &'static str,
}

/// The summary keys of the ramp's peak bending moment.
pub const PEAK: PeakKeys = PeakKeys {
    moment: "max_abs_ramp_bending_moment_n_m",
    at: "max_abs_ramp_bending_moment_at_m",
    time: "max_abs_ramp_bending_moment_time_s",
    stress: "max_ramp_bending_stress_pa",
};

/// Every key of a summary's loads: each outcome's and its time, then the peak's.
pub static LOAD_KEYS: std::sync::LazyLock<Vec<&'static str>> = std::sync::LazyLock::new(|| {
    LOAD_OUTCOMES
        .iter()
        .flat_map(|o| [&*o.key, &*o.time_key])
        .chain([PEAK.moment, PEAK.at, PEAK.time, PEAK.stress])
        .collect()
});

/// The observed quantity of a support's force: `support_force_<support>`.
const SUPPORT_FORCE: &str = "support_force_";

/// The outcomes of one support's force beyond the table's (a model with two supports at an
/// end, `a_left` and `a_right`, observes each one's force as well as the end's): its smallest
/// and largest force, keyed as the table keys the ends' (`min_support_force_a_left_n`).
fn support_outcomes(support: &str) -> [LoadOutcome; 2] {
    let row = |extreme, bound: &str, which: &str| LoadOutcome {
        key: format!("{bound}_support_force_{support}_n").into(),
        time_key: format!("{bound}_support_force_{support}_time_s").into(),
        observed: format!("{SUPPORT_FORCE}{support}").into(),
        extreme,
        description: format!("{which} force of the ground on support {support} [N]").into(),
    };
    [
        row(Extreme::Min, "min", "smallest"),
        row(Extreme::Max, "max", "largest"),
    ]
}

/// A model's load outcomes: the table's, then each support's the table lacks.
pub fn outcomes_of(info: &ModelInfo) -> Vec<LoadOutcome> {
    let supports = info
        .observed
        .iter()
        .filter_map(|o| o.key.strip_prefix(SUPPORT_FORCE));
    with_supports(supports)
}

/// The table's outcomes, then those of each support named.
fn with_supports<'a>(supports: impl Iterator<Item = &'a str>) -> Vec<LoadOutcome> {
    let mut out: Vec<LoadOutcome> = LOAD_OUTCOMES.to_vec();
    for support in supports {
        let observed = format!("{SUPPORT_FORCE}{support}");
        if !out.iter().any(|o| o.observed == observed) {
            out.extend(support_outcomes(support));
        }
    }
    out
}

impl Loads {
    /// The same loads with every time moved by `t0` (a salvo's launch at its ignition).
    pub fn shifted(&self, t0: f64) -> Loads {
        let mut out = self.clone();
        for (key, value) in out.0.iter_mut() {
            if key.ends_with("_time_s") {
                *value = value.map(|t| t + t0);
            }
        }
        out
    }

    /// The supports whose own force outcomes these loads hold (beyond the table's).
    fn supports(&self) -> impl Iterator<Item = &str> {
        self.0.keys().filter_map(|k| {
            let support = k.strip_prefix("min_support_force_")?.strip_suffix("_n")?;
            (!LOAD_KEYS.contains(&k.as_str())).then_some(support)
        })
    }

    /// The loads over two stretches: each extreme the more extreme of the two, with its time.
    pub fn combined(&self, other: &Loads) -> Loads {
        let mut out = self.clone();
        let mut take = |from: &Loads, keys: &[&str]| {
            for k in keys {
                out.0.insert(k.to_string(), from.get(k));
            }
        };
        for o in with_supports(self.supports().chain(other.supports())) {
            let (a, b) = (self.get(&o.key), other.get(&o.key));
            let other_wins = match (a, b) {
                (_, None) => false,
                (None, Some(_)) => true,
                (Some(a), Some(b)) => match o.extreme {
                    Extreme::Min => b < a,
                    Extreme::Max => b > a,
                    Extreme::Magnitude | Extreme::Absolute => b.abs() > a.abs(),
                },
            };
            if other_wins {
                take(other, &[&o.key, &o.time_key]);
            }
        }
        let (a, b) = (self.get(PEAK.moment), other.get(PEAK.moment));
        if b.is_some_and(|b| a.is_none_or(|a| b > a)) {
            take(other, &[PEAK.moment, PEAK.at, PEAK.time, PEAK.stress]);
        }
        out
    }
}

/// Which extreme of an observed quantity an outcome is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Extreme {
    /// The smallest value.
    Min,
    /// The largest value.
    Max,
    /// The value of largest magnitude (its sign kept).
    Magnitude,
    /// The largest magnitude.
    Absolute,
}

/// A load outcome of the summary: the extreme of an observed quantity.
#[derive(Clone, Debug)]
pub struct LoadOutcome {
    /// Its summary key.
    pub key: Cow<'static, str>,
    /// The summary key of its time.
    pub time_key: Cow<'static, str>,
    /// The load: an observed quantity or a quantity of the accelerations.
    pub observed: Cow<'static, str>,
    /// Which extreme.
    pub extreme: Extreme,
    /// What it is, for people.
    pub description: Cow<'static, str>,
}

/// The load outcomes, one row each (the summary's `Loads` and the sensitivities read it).
pub static LOAD_OUTCOMES: &[LoadOutcome] = &[
    LoadOutcome {
        key: Cow::Borrowed("min_support_force_a_n"),
        time_key: Cow::Borrowed("min_support_force_a_time_s"),
        observed: Cow::Borrowed("support_force_a"),
        extreme: Extreme::Min,
        description: Cow::Borrowed("smallest force of the ground on support A [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_support_force_a_n"),
        time_key: Cow::Borrowed("max_support_force_a_time_s"),
        observed: Cow::Borrowed("support_force_a"),
        extreme: Extreme::Max,
        description: Cow::Borrowed("largest force of the ground on support A [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("min_support_force_d_n"),
        time_key: Cow::Borrowed("min_support_force_d_time_s"),
        observed: Cow::Borrowed("support_force_d"),
        extreme: Extreme::Min,
        description: Cow::Borrowed("smallest force of the ground on support D [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_support_force_d_n"),
        time_key: Cow::Borrowed("max_support_force_d_time_s"),
        observed: Cow::Borrowed("support_force_d"),
        extreme: Extreme::Max,
        description: Cow::Borrowed("largest force of the ground on support D [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_girder_force_n"),
        time_key: Cow::Borrowed("max_girder_force_time_s"),
        observed: Cow::Borrowed("girder_force"),
        extreme: Extreme::Magnitude,
        description: Cow::Borrowed("girder force of largest magnitude [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_cylinder_force_n"),
        time_key: Cow::Borrowed("max_cylinder_force_time_s"),
        observed: Cow::Borrowed("cylinder_force"),
        extreme: Extreme::Max,
        description: Cow::Borrowed("largest force of the elevating cylinder on the ramp [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_pivot_force_along_ramp_n"),
        time_key: Cow::Borrowed("max_pivot_force_along_ramp_time_s"),
        observed: Cow::Borrowed("pivot_force_along_ramp"),
        extreme: Extreme::Magnitude,
        description: Cow::Borrowed("pivot force along the ramp of largest magnitude [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_pivot_force_normal_n"),
        time_key: Cow::Borrowed("max_pivot_force_normal_time_s"),
        observed: Cow::Borrowed("pivot_force_normal"),
        extreme: Extreme::Magnitude,
        description: Cow::Borrowed("pivot force normal to the ramp of largest magnitude [N]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_pivot_force_lateral_n"),
        time_key: Cow::Borrowed("max_pivot_force_lateral_time_s"),
        observed: Cow::Borrowed("pivot_force_lateral"),
        extreme: Extreme::Magnitude,
        description: Cow::Borrowed(
            "pivot force across the ramp (to the right of the line of fire) of largest magnitude [N]",
        ),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_at_support_n_m"),
        time_key: Cow::Borrowed("max_abs_ramp_bending_moment_at_support_time_s"),
        observed: Cow::Borrowed("ramp_bending_moment_at_support"),
        extreme: Extreme::Absolute,
        description: Cow::Borrowed("largest |bending moment| of the ramp over the cylinder [N m]"),
    },
    LoadOutcome {
        key: Cow::Borrowed("max_abs_ramp_lateral_bending_moment_at_pivot_n_m"),
        time_key: Cow::Borrowed("max_abs_ramp_lateral_bending_moment_at_pivot_time_s"),
        observed: Cow::Borrowed("ramp_lateral_bending_moment_at_pivot"),
        extreme: Extreme::Absolute,
        description: Cow::Borrowed(
            "largest |lateral bending moment| of the ramp at the pivot [N m]",
        ),
    },
];

/// The loads at a state with its accelerations `a`: the observed quantities, their rates,
/// then the quantities of the accelerations (the layout `LoadWatch::offer` reads).
pub fn load_values<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    y: &Phase<N>,
    u: &[f64; MAX_INPUTS],
    a: &[f64; N],
) -> Vec<f64> {
    let (n, k) = (model.info.observed.len(), model.info.accelerated.len());
    let mut out = vec![0.0; 2 * n + k];
    (model.observed)(pre, &y.q, &y.v, u, &mut out[..n]);
    (model.observed_rates)(pre, &y.q, &y.v, u, a, &mut out[n..2 * n]);
    (model.accelerated)(pre, &y.q, &y.v, u, a, &mut out[2 * n..]);
    out
}

/// The most observed quantities a model has (`Roles::of` refuses a model with more).
pub const MAX_OBSERVED: usize = 32;

/// The rates of the observed quantities, in the first `ModelInfo::observed.len()` slots.
pub type Rates = [f64; MAX_OBSERVED];

/// The rates of the observed quantities alone at a state with its accelerations `a`: what
/// locating an extreme reads, without the quantities of the accelerations (on the stack:
/// the root finder reads them at every iteration).
pub fn load_rates<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    y: &Phase<N>,
    u: &[f64; MAX_INPUTS],
    a: &[f64; N],
) -> Rates {
    let mut out = [0.0; MAX_OBSERVED];
    (model.observed_rates)(pre, &y.q, &y.v, u, a, &mut out[..model.info.observed.len()]);
    out
}

/// The quantities of the accelerations alone at a state with its accelerations `a`.
pub fn accelerated_values<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    y: &Phase<N>,
    u: &[f64; MAX_INPUTS],
    a: &[f64; N],
) -> Vec<f64> {
    let mut out = vec![0.0; model.info.accelerated.len()];
    (model.accelerated)(pre, &y.q, &y.v, u, a, &mut out);
    out
}

/// The loads at one state, with the accelerations they were read at: the moment's peak along
/// the ramp reads the same (no second solve of M q̈ = f).
pub struct Sample<const N: usize> {
    /// The observed quantities, their rates, then the quantities of the accelerations.
    pub values: Vec<f64>,
    /// q̈ there.
    pub accelerations: [f64; N],
}

/// A field's stations at a state and its accelerations: (positions, values), if the model
/// has the field; `positions` are every field's (`Model::field_positions`).
pub fn field_at<'p, const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    positions: &'p [f64],
    key: &str,
    (y, u, a): (&Phase<N>, &[f64; MAX_INPUTS], &[f64; N]),
) -> Option<(&'p [f64], Vec<f64>)> {
    let (first, field) = model.info.field(key)?;
    let mut all = vec![0.0; model.info.stations()];
    (model.field_values)(pre, &y.q, &y.v, u, a, &mut all);
    let range = first..first + field.stations;
    Some((&positions[range.clone()], all[range].to_vec()))
}

/// The bending moment's largest magnitude along the ramp at a state, at time t.
pub fn moment_peak<const N: usize>(
    model: &Functions<N>,
    pre: &Prepared,
    positions: &[f64],
    state: (&Phase<N>, &[f64; MAX_INPUTS], &[f64; N]),
    t: f64,
) -> Option<Peak> {
    let (at, values) = field_at(model, pre, positions, MOMENT_FIELD, state)?;
    peak_along(at, &values).map(|(at, value)| Peak {
        value,
        at,
        t,
        stations: values,
    })
}

/// The values and rates of the observed quantities at one state.
#[derive(Clone, Debug)]
pub struct Observed {
    /// Position of the state on the integration's axis (s = √t).
    pub x: f64,
    /// The mode they were evaluated in.
    pub mode: Mode,
    /// Values, then rates.
    pub values: Vec<f64>,
    /// The slopes on the axis of the quantities of the accelerations there.
    pub slopes: Vec<f64>,
}

/// The largest |value| of a field along the body, at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Peak {
    /// The value there (its sign kept).
    pub value: f64,
    /// Where along the body.
    pub at: f64,
    /// When [s].
    pub t: f64,
    /// The field's values at every station then.
    pub stations: Vec<f64>,
}

/// Running extremes of the loads over a stretch of the launch: the observed quantities, whose
/// extremes between step ends are located where their rates change sign, and the quantities
/// of the accelerations (without rates), taken at the step ends and at those instants.
#[derive(Clone, Debug, Default)]
pub struct LoadWatch {
    /// How many observed quantities (with rates) lead the loads.
    observed: usize,
    /// Each load's smallest value, in the order of `ModelInfo::loads`.
    pub min: Vec<Option<Reached>>,
    /// Each load's largest value.
    pub max: Vec<Option<Reached>>,
    /// The largest |bending moment| along the ramp.
    pub moment: Option<Peak>,
    /// Whether a load's extremes are reported (an outcome reads them): only those are
    /// located inside steps, in the order of `ModelInfo::loads`.
    reported: Vec<bool>,
    /// The last state's values, reused as the next step's start.
    last: Option<Observed>,
}

impl LoadWatch {
    /// Nothing seen yet, for a model's loads.
    pub fn new(info: &ModelInfo) -> LoadWatch {
        let loads = info.loads().count();
        let outcomes = outcomes_of(info);
        LoadWatch {
            observed: info.observed.len(),
            min: vec![None; loads],
            max: vec![None; loads],
            reported: info
                .loads()
                .map(|o| outcomes.iter().any(|r| r.observed == o.key))
                .collect(),
            ..LoadWatch::default()
        }
    }

    /// Offer the values at a state: the observed quantities, their rates, then the
    /// quantities of the accelerations (`Context::observed`).
    pub fn offer(&mut self, values: &[f64], t: f64, place: Place) {
        let n = self.observed;
        let loads = values[..n].iter().chain(&values[2 * n..]);
        for (k, &value) in loads.enumerate() {
            if self.min[k].is_none_or(|r| value < r.value) {
                self.min[k] = Some(Reached { value, t, place });
            }
            if self.max[k].is_none_or(|r| value > r.value) {
                self.max[k] = Some(Reached { value, t, place });
            }
        }
    }

    /// Offer a field's peak along the body.
    pub fn offer_peak(&mut self, peak: Option<Peak>) {
        if let Some(p) = peak {
            if self
                .moment
                .as_ref()
                .is_none_or(|m| p.value.abs() > m.value.abs())
            {
                self.moment = Some(p);
            }
        }
    }

    /// Where a load outcome was reached (its value signed), if the model has the quantity.
    pub fn reached(&self, info: &ModelInfo, outcome: &LoadOutcome) -> Option<Reached> {
        let i = info.load(&outcome.observed)?;
        let (low, high) = (self.min[i]?, self.max[i]?);
        Some(match outcome.extreme {
            Extreme::Min => low,
            Extreme::Max => high,
            Extreme::Magnitude | Extreme::Absolute => {
                if low.value.abs() > high.value.abs() {
                    low
                } else {
                    high
                }
            }
        })
    }

    /// The loads for the summary: every key of `LOAD_KEYS`, null where the model lacks it,
    /// and each support's own force outcomes where the model observes them.
    pub fn loads(&self, info: &ModelInfo, section_modulus: Option<f64>) -> Loads {
        let mut out = Loads(LOAD_KEYS.iter().map(|k| (k.to_string(), None)).collect());
        let mut set = |key: &str, value: Option<f64>| {
            out.0.insert(key.to_string(), value);
        };
        for outcome in &outcomes_of(info) {
            let r = self.reached(info, outcome);
            let value = r.map(|r| match outcome.extreme {
                Extreme::Absolute => r.value.abs(),
                _ => r.value,
            });
            set(&outcome.key, value);
            set(&outcome.time_key, r.map(|r| r.t));
        }
        let m = self.moment.as_ref();
        set(PEAK.moment, m.map(|p| p.value.abs()));
        set(PEAK.at, m.map(|p| p.at));
        set(PEAK.time, m.map(|p| p.t));
        set(
            PEAK.stress,
            m.zip(section_modulus).map(|(p, w)| p.value.abs() / w),
        );
        out
    }

    /// Forget the last stretch's end: the next starts elsewhere (an event's state, reset).
    pub fn forget_ends(&mut self) {
        self.last = None;
    }

    /// Take in the part [x0, s_end] of a step, `y_end` the state at s_end (the step's end or
    /// an event landed inside it): its ends, and every extreme inside (where a rate changes
    /// sign), located on the dense output. Densifies the step only then.
    pub fn scan<const N: usize>(
        &mut self,
        probe: &Probe<N>,
        step: &mut Step<Phase<N>>,
        densify: &mut dyn FnMut(&mut Step<Phase<N>>),
        (item, s_end, y_end): (usize, f64, &Phase<N>),
        mode: &Mode,
        tol: f64,
    ) {
        let n = self.observed;
        if self.min.is_empty() {
            return;
        }
        let t_of = probe.time;
        let (o0, slopes0) = match self.last.take() {
            Some(last) if last.x == step.x0 && last.mode == *mode => (last.values, last.slopes),
            _ => {
                let o = (probe.observed)(step.x0, &step.y0, Some(&step.f0)).values;
                let slopes = accelerated_slopes(
                    probe,
                    &o,
                    step.x0,
                    &step.y0,
                    &step.f0,
                    n,
                    step.x1 - step.x0,
                );
                (o, slopes)
            }
        };
        // At the step's end the integrator's derivative there gives the accelerations.
        let f_end = (s_end == step.x1).then_some(step.f1);
        let end = (probe.observed)(s_end, y_end, f_end.as_ref());
        self.offer(&o0, t_of(step.x0), Place::End { item });
        self.offer(&end.values, t_of(s_end), Place::End { item });
        self.offer_peak((probe.peak)(s_end, y_end, &end.accelerations));
        let o1 = end.values;
        for k in 0..n {
            if !self.reported[k] {
                continue;
            }
            let (r0, r1) = (o0[n + k], o1[n + k]);
            // Every extreme inside is located, not only one that could beat the one reached:
            // the quantities of the accelerations (which have no rates) and the moment's
            // peak along the ramp are taken at these instants too.
            if Direction::Either.crosses(r0, r1) && r0 != 0.0 {
                densify(step);
                let rate = |x: f64, y: &Phase<N>| (probe.rates)(x, y)[k];
                let x = locate(step, rate, r0, (s_end, r1), tol);
                self.offer_inside(probe, step.at(x), (item, x));
            }
        }
        // The end's slopes, the next step's start's: on the continuous extension where the
        // step has it (no solve), else from the state an Euler step ahead (one solve). (An
        // event landed inside the step was located on its continuous extension.)
        let slopes1 = if matches!(step.dense, Dense::Pending) {
            let rate_end = f_end.unwrap_or_else(|| step.rate_at(s_end));
            accelerated_slopes(probe, &o1, s_end, y_end, &rate_end, n, step.x1 - step.x0)
        } else {
            let d = 1e-4 * (step.x1 - step.x0);
            let along = |x: f64| (probe.accelerated)(x, &step.at(x), Some(&step.rate_at(x)));
            let (before, end) = (along(s_end - d), along(s_end));
            end.iter().zip(&before).map(|(b, a)| (b - a) / d).collect()
        };
        self.locate_accelerated(
            probe,
            step,
            densify,
            (item, s_end),
            (&o0, &o1),
            (&slopes0, &slopes1),
            tol,
        );
        self.last = Some(Observed {
            x: s_end,
            mode: mode.clone(),
            values: o1,
            slopes: slopes1,
        });
    }

    /// The quantities of the accelerations have no rates: their extremes inside the step
    /// are located where their slope along the step's continuous extension (its state and
    /// its derivative, which give the accelerations without a solve) changes sign, and only
    /// where a cubic through the ends could beat the extreme reached.
    fn locate_accelerated<const N: usize>(
        &mut self,
        probe: &Probe<N>,
        step: &mut Step<Phase<N>>,
        densify: &mut dyn FnMut(&mut Step<Phase<N>>),
        (item, s_end): (usize, f64),
        (o0, o1): (&[f64], &[f64]),
        (slopes0, slopes1): (&[f64], &[f64]),
        tol: f64,
    ) {
        let n = self.observed;
        let first = 2 * n;
        if o1.len() <= first || s_end <= step.x0 {
            return;
        }
        // Slopes by central differences over 1e-4 of the step: their rounding (1e-12 of the
        // value over d) and their truncation ((d ω)² of the slope) both far below what places
        // a flat extreme's time to 1e-9 s.
        let d = 1e-4 * (s_end - step.x0);
        for (k, i) in (first..o1.len()).enumerate() {
            if !self.reported[n + k] {
                continue;
            }
            let (d0, d1) = (slopes0[k], slopes1[k]);
            if !Direction::Either.crosses(d0, d1) || d0 == 0.0 {
                continue;
            }
            let estimate = hermite_extreme((step.x0, s_end, o0[i], o1[i]), (d0, d1));
            let load = n + k;
            let rising = d0 > 0.0;
            let can_beat = if rising {
                self.max[load].is_none_or(|r| !beats(r.value, estimate, o0[i].max(o1[i])))
            } else {
                self.min[load].is_none_or(|r| !beats(-r.value, -estimate, -o0[i].min(o1[i])))
            };
            if !can_beat {
                continue;
            }
            densify(step);
            let step = &*step;
            let along = |x: f64| (probe.accelerated)(x, &step.at(x), Some(&step.rate_at(x)))[k];
            let slope = |x: f64, _: &Phase<N>| {
                let (a, b) = ((x - d).max(step.x0), (x + d).min(s_end));
                (along(b) - along(a)) / (b - a)
            };
            // The value at an extreme is flat in x: 1e-9 of the step places it to 1e-18 of
            // its curvature.
            let x = locate(
                step,
                slope,
                d0,
                (s_end, d1),
                tol.max(1e-9 * (s_end - step.x0)),
            );
            // The bending along the ramp reads the accelerations too: its peak at the
            // located instants of theirs.
            self.offer_inside(probe, step.at(x), (item, x));
        }
    }

    /// Offer the loads and the moment's peak at a located state y inside item's step, at x.
    fn offer_inside<const N: usize>(
        &mut self,
        probe: &Probe<N>,
        y: Phase<N>,
        (item, x): (usize, f64),
    ) {
        let sample = (probe.observed)(x, &y, None);
        self.offer(
            &sample.values,
            (probe.time)(x),
            Place::Inside { item, s: x },
        );
        self.offer_peak((probe.peak)(x, &y, &sample.accelerations));
    }
}

/// The slopes on the axis of the quantities of the accelerations at (x, y), whose values
/// `o` has: from their values an Euler step of 1e-7 of the step `h` ahead (the state there
/// to (1e-7 h)², its accelerations solved for), one solve for all of them.
fn accelerated_slopes<const N: usize>(
    probe: &Probe<N>,
    o: &[f64],
    x: f64,
    y: &Phase<N>,
    rate: &Phase<N>,
    n: usize,
    h: f64,
) -> Vec<f64> {
    if o.len() <= 2 * n {
        return vec![];
    }
    let e = 1e-7 * h;
    let ahead = (probe.accelerated)(x + e, &(*y + *rate * e), None);
    o[2 * n..]
        .iter()
        .zip(&ahead)
        .map(|(a, b)| (b - a) / e)
        .collect()
}

/// How a stretch of integration evaluates the loads: the observed quantities then their
/// rates at (x, y), the bending moment's peak along the ramp there, and the time at x.
pub struct Probe<'a, const N: usize> {
    /// Values, rates, then the quantities of the accelerations at x, from the state's rate
    /// on the axis when it is at hand, with the accelerations read.
    pub observed: &'a dyn Fn(f64, &Phase<N>, Option<&Phase<N>>) -> Sample<N>,
    /// The rates alone (`load_rates`).
    pub rates: &'a dyn Fn(f64, &Phase<N>) -> Rates,
    /// The quantities of the accelerations alone, q̈ from the state's rate on the axis when
    /// it is given, else solved for.
    pub accelerated: &'a dyn Fn(f64, &Phase<N>, Option<&Phase<N>>) -> Vec<f64>,
    /// The largest |M| along the ramp at x, at the accelerations given.
    pub peak: &'a dyn Fn(f64, &Phase<N>, &[f64; N]) -> Option<Peak>,
    /// t at x (s² on a launch's axis s = √t).
    pub time: fn(f64) -> f64,
}

/// The largest |value| among stations (positions `at`, values `v`), refined by the parabola
/// through the largest and its neighbours on the same smooth piece (positions strictly
/// increasing; a repeated position marks where the pieces meet).
pub fn peak_along(at: &[f64], v: &[f64]) -> Option<(f64, f64)> {
    // The first of equal largest values (a uniform field's peak is at its start).
    let k = (0..v.len()).fold(None, |best: Option<usize>, i| match best {
        Some(b) if v[i].abs() <= v[b].abs() => Some(b),
        _ => Some(i),
    })?;
    let (mut best_at, mut best) = (at[k], v[k]);
    if k > 0 && k + 1 < v.len() {
        let (x0, x1, x2) = (at[k - 1], at[k], at[k + 1]);
        let (y0, y1, y2) = (v[k - 1], v[k], v[k + 1]);
        if x0 < x1 && x1 < x2 {
            // Newton's form p(x) = y0 + f01 (x − x0) + a (x − x0)(x − x1); its vertex, if it
            // lies between the neighbours.
            let f01 = (y1 - y0) / (x1 - x0);
            let a = ((y2 - y1) / (x2 - x1) - f01) / (x2 - x0);
            if a != 0.0 {
                let xv = 0.5 * (x0 + x1) - f01 / (2.0 * a);
                if xv > x0 && xv < x2 {
                    let yv = y0 + f01 * (xv - x0) + a * (xv - x0) * (xv - x1);
                    if yv.abs() > best.abs() {
                        (best_at, best) = (xv, yv);
                    }
                }
            }
        }
    }
    Some((best_at, best))
}
