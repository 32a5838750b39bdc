//! Monte Carlo over uncertain keys: plain sampling, or importance sampling around the design
//! point of one criterion for small probabilities; and the statistics of the result (Wilson
//! intervals, quantiles, the running estimate).
//!
//! Importance sampling draws the independent normal scores from N(e*, I) instead of N(0, I),
//! where e* is the design point: the failing point nearest the origin, found by the
//! Hasofer–Lind–Rackwitz–Fiessler iteration on the criterion's margin (gradients by central
//! differences). Each case then carries the weight φ(e)/φ(e − e*) = exp(−e·e* + |e*|²/2), and
//! P = E[w·1(fail)] with a confidence interval from the weighted sample's variance. That
//! estimates the criterion's own failure event well; the other events it does not (a likely
//! event is an average of weights dominated by the rare cases near the origin, and its
//! interval is too narrow to cover), so under importance sampling they are not estimated.
//! Where no case failed, the interval's upper end is the Wilson bound of the shifted sample
//! times the largest weight on the design point's half-space, exp(−β²/2).

use super::criteria::{Criterion, EVENTS};
use super::distributions::Sampler;
use super::limit::margin;
use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, Launch, Settings};
use crate::model::ModelInfo;

/// The most cases a run takes.
pub const MAX_CASES: u64 = 100_000_000;

/// The 97.5 % point of the standard normal, for 95 % intervals.
const Z95: f64 = 1.959_963_984_540_054;

/// A Monte Carlo run: what is sampled, around what, with what.
pub struct MonteCarlo<'a> {
    /// The case every launch starts from.
    pub base: &'a Case,
    /// The model.
    pub model: &'static ModelInfo,
    /// The settings of every launch.
    pub settings: &'a Settings,
    /// How the uncertain keys are drawn.
    pub sampler: &'a Sampler,
    /// The importance-sampling shift e* of the normal scores (none: plain sampling).
    pub shift: Option<&'a [f64]>,
}

/// One drawn and launched case.
pub struct Drawn {
    /// Its index.
    pub index: u64,
    /// The uncertain keys' values.
    pub values: Vec<f64>,
    /// Its importance weight (1 for plain sampling).
    pub weight: f64,
    /// The case's allowable tip deflection (for the ramp margin).
    pub allowable: f64,
    /// The launch.
    pub result: Result<Launch, Error>,
}

impl MonteCarlo<'_> {
    /// The values and weight of case `index`.
    pub fn draw(&self, index: u64) -> (Vec<f64>, f64) {
        let mut e = self.sampler.scores(index);
        let mut weight = 1.0;
        if let Some(shift) = self.shift {
            let (mut dot, mut norm) = (0.0, 0.0);
            for (ei, si) in e.iter_mut().zip(shift) {
                *ei += si;
                dot += *ei * si;
                norm += si * si;
            }
            weight = (-dot + 0.5 * norm).exp();
        }
        (self.sampler.values(&e), weight)
    }

    /// The case with the values set.
    pub fn case(&self, values: &[f64]) -> Result<Case, Error> {
        self.sampler
            .keys
            .iter()
            .zip(values)
            .try_fold(self.base.clone(), |c, (k, v)| c.with(&k.key, *v))
    }

    /// Draw and launch case `index`.
    pub fn launch(&self, index: u64) -> Drawn {
        let (values, weight) = self.draw(index);
        let case = self.case(&values);
        let allowable = case
            .as_ref()
            .ok()
            .and_then(|c| c.for_model(self.model).ok())
            .map_or(f64::NAN, |mc| mc.resolved.allowable_tip_deflection);
        let result = case.and_then(|c| simulate(&c, self.model, self.settings));
        Drawn {
            index,
            values,
            weight,
            allowable,
            result,
        }
    }

    /// Launch cases `range` in parallel blocks of at most `most` cases, each about
    /// [`PACE`](super::blocks::PACE) long, handing each block to `sink` in case order.
    pub fn run(
        &self,
        range: std::ops::Range<u64>,
        most: u64,
        mut sink: impl FnMut(Vec<Drawn>) -> Result<(), Error>,
    ) -> Result<(), Error> {
        super::blocks::in_blocks(
            range,
            most,
            |i| self.launch(i),
            |block| sink(block.into_iter().map(|(_, d)| d).collect()),
        )
    }
}

/// The design point of a criterion in the space of independent normal scores.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DesignPoint {
    /// The criterion.
    pub criterion: String,
    /// The scores e*.
    pub scores: Vec<f64>,
    /// Its distance from the origin, the reliability index β = |e*|.
    pub beta: f64,
    /// The keys' values there.
    pub values: Vec<f64>,
    /// The margin there (≈ 0).
    pub margin: f64,
    /// The margin at the origin (the median case).
    pub margin_at_median: f64,
    /// Launches the search took.
    pub launches: usize,
}

/// The farthest the design-point search goes, in standard deviations.
const MAX_BETA: f64 = 12.0;

/// Find the design point of `criterion` (HL-RF iteration, central-difference gradients).
pub fn design_point(
    run: &MonteCarlo<'_>,
    criterion: &'static Criterion,
) -> Result<DesignPoint, Error> {
    let d = run.sampler.dimension();
    let mut launches = 0usize;
    let mut g = |e: &[f64]| -> Result<f64, Error> {
        let case = run.case(&run.sampler.values(e))?;
        launches += 1;
        margin(&case, run.model, run.settings, criterion)?.ok_or_else(|| {
            Error::usage(
                "importance",
                format!(
                    "the {} model cannot judge `{}`",
                    run.model.name, criterion.key
                ),
            )
        })
    };
    let fail = |reason: String| Error::usage("importance", format!("`importance`: {reason}"));
    let mut e = vec![0.0; d];
    let g0 = g(&e)?;
    if g0 < 0.0 {
        return Err(fail(format!(
            "`{}` already fails at the median case (margin {g0:.4e} {}): the probability is not small, use plain sampling",
            criterion.key, criterion.unit
        )));
    }
    let mut ge = g0;
    let h = 1e-3;
    for _ in 0..60 {
        let mut grad = vec![0.0; d];
        for i in 0..d {
            let mut up = e.clone();
            let mut down = e.clone();
            up[i] += h;
            down[i] -= h;
            grad[i] = (g(&up)? - g(&down)?) / (2.0 * h);
        }
        let norm2: f64 = grad.iter().map(|x| x * x).sum();
        if norm2 == 0.0 || !norm2.is_finite() {
            return Err(fail(format!(
                "the margin of `{}` does not change with the uncertain keys at their values {:?}",
                criterion.key,
                run.sampler.values(&e)
            )));
        }
        let along: f64 = grad.iter().zip(&e).map(|(a, b)| a * b).sum::<f64>() - ge;
        let mut next: Vec<f64> = grad.iter().map(|gi| along / norm2 * gi).collect();
        // A step of at most 2 standard deviations keeps the iteration in the region where the
        // linearisation holds.
        let step: f64 = next
            .iter()
            .zip(&e)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        if step > 2.0 {
            for (n, o) in next.iter_mut().zip(&e) {
                *n = o + (*n - o) * 2.0 / step;
            }
        }
        let beta = next.iter().map(|x| x * x).sum::<f64>().sqrt();
        if beta > MAX_BETA {
            return Err(fail(format!(
                "no failure of `{}` within {MAX_BETA} standard deviations of the median case (margin there {g0:.4e} {}): the probability is too small to matter (below about 1e-30) or the failure region lies elsewhere",
                criterion.key, criterion.unit
            )));
        }
        let moved = step.min(2.0);
        e = next;
        ge = g(&e)?;
        if moved < 1e-5 * (1.0 + beta) && ge.abs() <= 1e-6 * g0.abs().max(f64::MIN_POSITIVE) {
            return Ok(DesignPoint {
                criterion: criterion.key.to_string(),
                values: run.sampler.values(&e),
                beta,
                scores: e,
                margin: ge,
                margin_at_median: g0,
                launches,
            });
        }
    }
    Err(fail(format!(
        "the design-point search for `{}` did not converge in 60 iterations (last margin {ge:.4e} {})",
        criterion.key, criterion.unit
    )))
}

/// A probability estimate with its 95 % interval.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Estimate {
    /// The estimate.
    pub estimate: f64,
    /// The 95 % confidence interval.
    pub ci95: [f64; 2],
    /// How many cases failed.
    pub failures: u64,
}

/// A failure's reason with its numbers masked, so that cases failing alike count together.
fn masked(reason: &str) -> String {
    let mut out = String::new();
    let mut in_number = false;
    for c in reason.chars() {
        let digit = c.is_ascii_digit() || (in_number && matches!(c, '.' | 'e' | '-' | '+'));
        if digit {
            if !in_number {
                out.push('#');
            }
        } else {
            out.push(c);
        }
        in_number = digit;
    }
    out
}

/// The Wilson score interval of `k` failures in `n` cases: good for small k, never outside
/// [0, 1], and not empty at k = 0.
pub fn wilson(k: u64, n: u64) -> Estimate {
    if n == 0 {
        return Estimate {
            estimate: f64::NAN,
            ci95: [0.0, 1.0],
            failures: 0,
        };
    }
    let (k, nf) = (k as f64, n as f64);
    let p = k / nf;
    let z2 = Z95 * Z95;
    let centre = (p + z2 / (2.0 * nf)) / (1.0 + z2 / nf);
    let half = Z95 / (1.0 + z2 / nf) * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
    // At k = 0 and k = n the bound is exact, not a rounding away from it.
    let lower = if k == 0.0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let upper = if k == nf {
        1.0
    } else {
        (centre + half).min(1.0)
    };
    Estimate {
        estimate: p,
        ci95: [lower, upper],
        failures: k as u64,
    }
}

/// The quantile of sorted values at p (linear between order statistics, as numpy's default).
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * p;
    let (i, frac) = (h.floor() as usize, h - h.floor());
    let next = sorted[(i + 1).min(sorted.len() - 1)];
    sorted[i] + frac * (next - sorted[i])
}

/// The quantiles reported.
pub const QUANTILES: [(&str, f64); 5] = [
    ("p01", 0.01),
    ("p05", 0.05),
    ("p50", 0.50),
    ("p95", 0.95),
    ("p99", 0.99),
];

/// A point of the running estimate.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Running {
    /// Cases so far.
    pub cases: u64,
    /// Each event's estimate and interval, in the order of [`EVENTS`] (None: not estimated).
    pub estimates: Vec<Option<Estimate>>,
}

/// How the cases whose launch cannot run (a sampled mass below zero, a launch that does not
/// leave the ramp) count in the probabilities.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FailedRuns {
    /// Left out: the probabilities are over the launches that ran (the default).
    #[default]
    Exclude,
    /// Counted as failing every event (the conservative reading).
    Fail,
}

impl FailedRuns {
    /// Each policy by its name.
    pub const NAMES: [(&'static str, FailedRuns); 2] =
        [("exclude", FailedRuns::Exclude), ("fail", FailedRuns::Fail)];

    /// Its name.
    pub fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, p)| *p == self)
            .map_or("exclude", |(n, _)| n)
    }
}

impl std::str::FromStr for FailedRuns {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(n, _)| *n == s)
            .map(|(_, p)| *p)
            .ok_or_else(|| format!("`{s}`: expected exclude or fail"))
    }
}

/// How the cases were drawn, and so which events their tally estimates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Sampling {
    /// From the distributions: every event, with Wilson intervals.
    #[default]
    Plain,
    /// Around a criterion's design point, at distance β: only that criterion's failure event
    /// (its index in `EVENTS`).
    Importance { event: usize, beta: f64 },
}

impl Sampling {
    /// The sampling of a run around a design point, or plain without one.
    pub fn of(design: Option<&DesignPoint>) -> Result<Sampling, Error> {
        let Some(d) = design else {
            return Ok(Sampling::Plain);
        };
        let event = EVENTS
            .iter()
            .position(|e| e.criterion == Some(d.criterion.as_str()))
            .ok_or_else(|| {
                Error::usage(
                    "importance",
                    format!(
                        "`importance` {}: no event is this criterion's failure",
                        d.criterion
                    ),
                )
            })?;
        Ok(Sampling::Importance {
            event,
            beta: d.beta,
        })
    }

    /// Whether the cases carry importance weights.
    pub fn weighted(&self) -> bool {
        matches!(self, Sampling::Importance { .. })
    }
}

/// The tally of a run, case by case in case order.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// How the cases were drawn.
    pub sampling: Sampling,
    /// Cases counted.
    pub cases: u64,
    /// Cases whose launch failed.
    pub errors: u64,
    /// How they count.
    pub failed_runs: FailedRuns,
    /// Why they failed: each reason (its numbers masked) with how many cases.
    pub reasons: std::collections::BTreeMap<String, u64>,
    /// Per event: failures.
    failures: Vec<u64>,
    /// Per event: Σ w·1(fail) and Σ (w·1(fail))².
    sums: Vec<(f64, f64)>,
    /// Per outcome: the values seen.
    pub outcomes: Vec<Vec<f64>>,
    /// The running estimate, every `every` cases.
    pub running: Vec<Running>,
    /// How often the running estimate is recorded.
    pub every: u64,
}

impl Tally {
    /// A tally of `outcomes` outcomes, recording the running estimate every `every` cases.
    pub fn new(sampling: Sampling, outcomes: usize, every: u64, failed_runs: FailedRuns) -> Tally {
        Tally {
            sampling,
            failed_runs,
            failures: vec![0; EVENTS.len()],
            sums: vec![(0.0, 0.0); EVENTS.len()],
            outcomes: vec![vec![]; outcomes],
            every: every.max(1),
            ..Tally::default()
        }
    }

    /// Count a case that could not run, with why.
    pub fn add_failed(&mut self, weight: f64, reason: &str) {
        *self.reasons.entry(masked(reason)).or_default() += 1;
        self.add(weight, None, &[]);
    }

    /// Count a case: its weight, its events (None for a failed launch) and its outcomes.
    pub fn add(&mut self, weight: f64, events: Option<&[bool]>, outcomes: &[Option<f64>]) {
        self.cases += 1;
        let every_event = vec![true; EVENTS.len()];
        let events = match (events, self.failed_runs) {
            (Some(events), _) => Some(events),
            (None, FailedRuns::Fail) => {
                self.errors += 1;
                Some(&every_event[..])
            }
            (None, FailedRuns::Exclude) => {
                self.errors += 1;
                None
            }
        };
        match events {
            None => {}
            Some(events) => {
                for (i, &e) in events.iter().enumerate() {
                    if e {
                        self.failures[i] += 1;
                        self.sums[i].0 += weight;
                        self.sums[i].1 += weight * weight;
                    }
                }
                for (slot, v) in self.outcomes.iter_mut().zip(outcomes) {
                    if let Some(v) = v {
                        slot.push(*v);
                    }
                }
            }
        }
        if self.cases.is_multiple_of(self.every) {
            self.running.push(Running {
                cases: self.cases,
                estimates: self.estimates(),
            });
        }
    }

    /// The cases the probabilities are over: those that ran, or all with `FailedRuns::Fail`.
    pub fn counted(&self) -> u64 {
        match self.failed_runs {
            FailedRuns::Exclude => self.cases - self.errors,
            FailedRuns::Fail => self.cases,
        }
    }

    /// Each event's estimate over the counted cases; None for an event the sampling does not
    /// estimate (under importance sampling, every event but the criterion's own).
    pub fn estimates(&self) -> Vec<Option<Estimate>> {
        let n = self.counted();
        (0..EVENTS.len())
            .map(|i| match self.sampling {
                Sampling::Plain => Some(wilson(self.failures[i], n)),
                Sampling::Importance { event, beta } => {
                    (i == event).then(|| self.weighted_estimate(i, n, beta))
                }
            })
            .collect()
    }

    /// The importance-sampling estimate of event i over n cases.
    fn weighted_estimate(&self, i: usize, n: u64, beta: f64) -> Estimate {
        let nf = n as f64;
        let (s1, s2) = self.sums[i];
        let p = s1 / nf;
        if self.failures[i] == 0 {
            // No case failed: bound by the shifted sample's own bound on hitting the failure
            // region, times the largest weight on the design point's half-space.
            let upper = wilson(0, n).ci95[1] * (-0.5 * beta * beta).exp();
            return Estimate {
                estimate: 0.0,
                ci95: [0.0, upper],
                failures: 0,
            };
        }
        let var = if n > 1 {
            (s2 / nf - p * p).max(0.0) * nf / (nf - 1.0)
        } else {
            f64::INFINITY
        };
        let half = Z95 * (var / nf).sqrt();
        Estimate {
            estimate: p,
            ci95: [(p - half).max(0.0), (p + half).min(1.0)],
            failures: self.failures[i],
        }
    }
}
