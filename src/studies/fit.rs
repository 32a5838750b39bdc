//! The model fitted to a measured record: the keys that make the launch's channels match the
//! record's, with honest error bars and what the record cannot tell apart.
//!
//! - Least squares on every channel's residuals, each channel weighted by one over its noise:
//!   a weight the user gives, or else the channel's own residual RMS at the fit, found by
//!   refitting until the weights settle (the maximum-likelihood weights of independent white
//!   noise per channel).
//! - Levenberg–Marquardt with Marquardt's scaling. Its Jacobian is exact, from the
//!   variational equations of the launch (`launch::channels`): one launch per iteration
//!   gives the residuals and their derivatives together.
//! - A key that cannot be negative is fitted as ln p, the others as p over its starting value,
//!   so the steps, the Fisher information and its directions are in relative terms; the
//!   parameter table's bounds clamp each step. No step moves a variable by more than ln 10,
//!   and a key in ln p is searched within three decades of its start: towards zero p ∂r/∂p
//!   fades, and a key pushed there by the first steps would never come back. A key that ends
//!   at an end of its range says so.
//! - The covariance is the inverse Fisher information JᵀWJ of the weighted residuals, on the
//!   directions the record determines; a direction whose information is below 1e-10 of the
//!   largest, or whose standard error exceeds 1 (a factor e), is reported as a combination of
//!   keys the record cannot tell apart, and the keys it holds get no standard error.
//! - Each channel's residuals are tested for whiteness: a lag-one autocorrelation above
//!   4/√n (four standard deviations of white noise's) means structure the model does not
//!   reproduce, so the intervals, which assume white residuals, are then flagged as not to be
//!   trusted rather than reported as confident.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use super::distributions::normal_quantile;
use super::record::{mean_and_spread, Record};
use crate::case::{keys::describe, Case};
use crate::error::Error;
use crate::launch::{predict, Settings};
use crate::model::{Bound, ModelInfo};

/// What to fit to what.
pub struct Problem<'a> {
    /// The starting case: every key not fitted keeps its value.
    pub case: &'a Case,
    pub model: &'static ModelInfo,
    pub settings: &'a Settings,
    /// The record: `t_s` and series column names.
    pub record: &'a Record,
    /// The keys to fit.
    pub keys: &'a [String],
    /// Known weights, one over a channel's noise standard deviation (in the channel's unit).
    pub weights: &'a [(String, f64)],
    /// The most Levenberg–Marquardt iterations, over all reweightings.
    pub max_iterations: usize,
}

/// How a key is fitted.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Scale {
    /// θ = ln p.
    Log,
    /// θ = p / scale.
    Linear(f64),
}

impl Scale {
    fn value(self, theta: f64) -> f64 {
        match self {
            Scale::Log => theta.exp(),
            Scale::Linear(s) => theta * s,
        }
    }
    fn theta(self, value: f64) -> f64 {
        match self {
            Scale::Log => value.ln(),
            Scale::Linear(s) => value / s,
        }
    }
    /// dp/dθ.
    fn slope(self, theta: f64) -> f64 {
        match self {
            Scale::Log => theta.exp(),
            Scale::Linear(s) => s,
        }
    }
}

/// How far a key fitted in log space may go from its start, in decades.
pub const SEARCH_DECADES: f64 = 3.0;

/// The largest change of any fitted variable in one step (ln p: a factor of 10).
const MOST_STEP: f64 = std::f64::consts::LN_10;

/// One end of a key's range in θ, and whether it is the parameter table's or the search's.
#[derive(Clone, Copy, Debug)]
struct Limit {
    theta: f64,
    search: bool,
}

impl Limit {
    fn table(theta: f64) -> Limit {
        Limit {
            theta,
            search: false,
        }
    }
    /// The tighter of a lower table bound and a lower search bound.
    fn lower(table: f64, search: f64) -> Limit {
        if search > table {
            Limit {
                theta: search,
                search: true,
            }
        } else {
            Limit::table(table)
        }
    }
    /// The tighter of an upper table bound and an upper search bound.
    fn upper(table: f64, search: f64) -> Limit {
        if search < table {
            Limit {
                theta: search,
                search: true,
            }
        } else {
            Limit::table(table)
        }
    }
}

/// A fitted key.
#[derive(Clone, Debug, Serialize)]
pub struct Estimate {
    pub key: String,
    pub start: f64,
    pub value: f64,
    /// Its standard error (none where the record cannot determine it).
    pub std_error: Option<f64>,
    /// Its 95 % interval (in ln p for a key fitted in log space, so not symmetric).
    pub ci95: Option<[f64; 2]>,
    /// `log` or `linear`.
    pub fitted_as: &'static str,
    /// Where it ended at an end of its range: what that end is (its estimate is then that
    /// end, not a minimum of the misfit).
    pub at_bound: Option<String>,
}

/// A combination of keys the record cannot tell apart.
#[derive(Clone, Debug, Serialize)]
pub struct Combination {
    /// The direction, per key, in the fitted variables (ln p or p / start): unit length.
    pub direction: Vec<(String, f64)>,
    /// The standard error along it (infinite where there is no information at all).
    pub std_error: f64,
}

/// How the fit meets one channel.
#[derive(Clone, Debug, Serialize)]
pub struct ChannelFit {
    pub channel: String,
    /// RMS of record minus fit, in the channel's unit.
    pub residual_rms: f64,
    /// The record's own noise, from its second differences (RMS/√6), which a smooth signal
    /// sampled finely hardly enters.
    pub noise_estimate: f64,
    /// The channel's RMS about its mean in the record.
    pub spread: f64,
    /// The weight used, one over the noise standard deviation.
    pub weight: f64,
    /// Whether the weight was given (else from the residuals).
    pub weight_given: bool,
    /// Lag-one autocorrelation of the residuals.
    pub residual_autocorrelation: f64,
    /// Its threshold, 4/√n.
    pub autocorrelation_limit: f64,
    /// Whether the residuals are white (within the noise) or hold structure the model misses.
    pub within_noise: bool,
    /// Whether the record's steps resolve the channel: its noise estimate (second
    /// differences) below a fifth of its spread about its mean (a smooth signal sampled
    /// finely has second differences of (ω dt)² its size; white noise at 20 dB, a tenth). A
    /// channel that is not resolved (aliased high modes, or noise above a fifth of the
    /// signal) looks white whatever the keys, and the fit may stop in one of many local
    /// minima.
    pub resolved: bool,
}

/// A fit's result.
#[derive(Clone, Debug, Serialize)]
pub struct Fit {
    pub model: String,
    pub samples: usize,
    pub estimates: Vec<Estimate>,
    /// Correlations of the estimates, in the order of `estimates` (none for a key the record
    /// cannot determine).
    pub correlation: Vec<Vec<Option<f64>>>,
    /// Of the Fisher information in the fitted variables.
    pub condition_number: f64,
    pub unidentifiable: Vec<Combination>,
    pub channels: Vec<ChannelFit>,
    /// Whether every channel's residuals are within its noise.
    pub within_noise: bool,
    pub iterations: usize,
    pub launches: usize,
    pub converged: bool,
    /// Why it stopped.
    pub stopped: String,
    /// The fitted channels at the record's times, for figures: [channel][sample].
    #[serde(skip)]
    pub fitted: Vec<Vec<f64>>,
}

/// One evaluation: the residuals (fit minus record, unweighted) and their derivatives with
/// respect to θ, [channel][sample] and [channel][sample][key].
struct Point {
    theta: Vec<f64>,
    residuals: Vec<Vec<f64>>,
    jacobian: Vec<Vec<Vec<f64>>>,
    values: Vec<Vec<f64>>,
}

/// Fit the keys of a case to a record.
pub fn fit(problem: &Problem) -> Result<Fit, Error> {
    let Problem {
        case,
        model,
        settings,
        record,
        keys,
        weights: given,
        max_iterations,
    } = *problem;
    if keys.is_empty() {
        return Err(Error::usage("fit", "`fit`: name at least one key to fit"));
    }
    if record.t.is_empty() || record.channels.is_empty() {
        return Err(Error::usage(
            "record",
            "the record has no samples or no channels besides t_s",
        ));
    }
    for (k, key) in keys.iter().enumerate() {
        if keys[..k].contains(key) {
            return Err(Error::usage("fit", format!("`fit` {key}: named twice")));
        }
    }
    let channels: Vec<String> = record.channels.iter().map(|(n, _)| n.clone()).collect();
    for (name, w) in given {
        if !channels.contains(name) {
            return Err(Error::usage(
                "weights",
                format!(
                    "`weights` {name}: the record has no such channel (it has {})",
                    channels.join(", ")
                ),
            ));
        }
        if !(w.is_finite() && *w > 0.0) {
            return Err(Error::usage(
                "weights",
                format!("`weights` {name}={w}: a weight must be a positive finite number"),
            ));
        }
    }
    for (name, v) in &record.channels {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(Error::usage(
                "record",
                format!(
                    "the record's channel {name}: sample {} is not finite",
                    i + 1
                ),
            ));
        }
    }
    let resolved = case.for_model(model)?.resolved;
    let mut scales = vec![];
    let mut bounds = vec![];
    let mut limits = vec![];
    for key in keys {
        let start = resolved.get(key).ok_or_else(|| {
            Error::usage(
                "fit",
                format!("`fit` {key}: model {} has no such key", model.name),
            )
        })?;
        let info = model
            .parameters
            .iter()
            .find(|p| p.key == key)
            .or_else(|| describe(key));
        let (lo, hi) = info.map_or((None, None), |i| (number(i.min), number(i.max)));
        let nonnegative = lo.is_some_and(|(lo, _)| lo >= 0.0);
        let scale = if nonnegative {
            if start <= 0.0 {
                return Err(Error::usage(
                    "fit",
                    format!(
                        "`fit` {key}: it starts at {start}, but a key that cannot be negative is fitted in log space and needs a positive start (`set` {key}=VALUE)"
                    ),
                ));
            }
            Scale::Log
        } else {
            Scale::Linear(if start != 0.0 { start.abs() } else { 1.0 })
        };
        // Bounds in θ, nudged inside where they are excluded; zero is ln's −∞.
        let to_theta = |b: Option<(f64, bool)>, toward: f64, none: f64| match b {
            None => none,
            Some((v, excluded)) => {
                let v = if excluded {
                    v + toward * 1e-9 * v.abs()
                } else {
                    v
                };
                if scale == Scale::Log && v <= 0.0 {
                    f64::NEG_INFINITY
                } else {
                    scale.theta(v)
                }
            }
        };
        scales.push(scale);
        let (lo, hi) = (
            to_theta(lo, 1.0, f64::NEG_INFINITY),
            to_theta(hi, -1.0, f64::INFINITY),
        );
        // A key in log space is searched within SEARCH_DECADES of its start: towards zero
        // its derivative p ∂r/∂p fades, and a key that wandered there early (while the
        // others were still far off) would keep no information to come back with.
        let (lo, hi) = match scale {
            Scale::Log => {
                let decades = SEARCH_DECADES * std::f64::consts::LN_10;
                let around = scale.theta(start);
                (
                    Limit::lower(lo, around - decades),
                    Limit::upper(hi, around + decades),
                )
            }
            Scale::Linear(_) => (Limit::table(lo), Limit::table(hi)),
        };
        bounds.push((lo.theta, hi.theta));
        limits.push((lo, hi));
    }
    let start: Vec<f64> = keys.iter().map(|k| resolved.get(k).unwrap()).collect();
    let evaluate = |theta: &[f64]| -> Result<Point, Error> {
        let mut at = case.clone();
        for ((key, scale), th) in keys.iter().zip(&scales).zip(theta) {
            at = at.with(key, scale.value(*th))?;
        }
        let p = predict(&at, model, settings, &record.t, &channels, keys)?;
        let residuals = p
            .values
            .iter()
            .zip(&record.channels)
            .map(|(fit, (_, data))| fit.iter().zip(data).map(|(f, d)| f - d).collect())
            .collect();
        let jacobian = p
            .derivatives
            .iter()
            .map(|samples| {
                samples
                    .iter()
                    .map(|d| {
                        d.iter()
                            .zip(&scales)
                            .zip(theta)
                            .map(|((d, s), th)| d * s.slope(*th))
                            .collect()
                    })
                    .collect()
            })
            .collect();
        Ok(Point {
            theta: theta.to_vec(),
            residuals,
            jacobian,
            values: p.values,
        })
    };
    let theta0: Vec<f64> = start
        .iter()
        .zip(&scales)
        .map(|(v, s)| s.theta(*v))
        .collect();
    let mut point = evaluate(&theta0)?;
    let mut launches = 1;
    let mut iterations = 0;
    // Weights: given, or each channel's spread about its mean to begin with.
    let given_weight = |name: &str| given.iter().find(|(n, _)| n == name).map(|(_, w)| *w);
    let mut w: Vec<f64> = record
        .channels
        .iter()
        .map(|(name, v)| {
            given_weight(name).unwrap_or_else(|| {
                let spread = mean_and_spread(v).1;
                let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                1.0 / spread.max(1e-12 * scale).max(f64::MIN_POSITIVE)
            })
        })
        .collect();
    let n_total = record.t.len() * channels.len();
    let mut stopped = String::new();
    let mut converged = false;
    for _round in 0..6 {
        let (next, used, why, ok) =
            marquardt(&evaluate, point, &w, &bounds, max_iterations - iterations)?;
        point = next;
        launches += used;
        iterations += used;
        stopped = why;
        converged = ok;
        // The weights from the residuals, corrected for the keys fitted.
        let dof = (n_total as f64 / (n_total as f64 - keys.len() as f64).max(1.0)).sqrt();
        let mut change: f64 = 0.0;
        for (c, (name, data)) in record.channels.iter().enumerate() {
            if given_weight(name).is_some() {
                continue;
            }
            let rms = rms(&point.residuals[c]) * dof;
            let floor = 1e-12 * data.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let new = 1.0 / rms.max(floor).max(f64::MIN_POSITIVE);
            change = change.max((new / w[c] - 1.0).abs());
            w[c] = new;
        }
        if change < 0.01 || iterations >= max_iterations {
            break;
        }
    }

    // The Fisher information in θ, and its directions.
    let p = keys.len();
    let (fisher, _) = normal_equations(&point, &w);
    let eigen = SymmetricEigen::new(fisher);
    let largest = eigen.eigenvalues.iter().fold(0.0f64, |m, x| m.max(*x));
    let smallest = eigen
        .eigenvalues
        .iter()
        .fold(f64::INFINITY, |m, x| m.min(*x));
    let condition_number = if smallest > 0.0 {
        largest / smallest
    } else {
        f64::INFINITY
    };
    let mut covariance = DMatrix::<f64>::zeros(p, p);
    let mut unidentifiable = vec![];
    let mut undetermined = vec![false; p];
    for (i, &lambda) in eigen.eigenvalues.iter().enumerate() {
        let v = eigen.eigenvectors.column(i);
        let std_error = if lambda > 0.0 {
            1.0 / lambda.sqrt()
        } else {
            f64::INFINITY
        };
        if lambda <= 1e-10 * largest || std_error > 1.0 {
            for k in 0..p {
                if v[k].abs() > 0.01 {
                    undetermined[k] = true;
                }
            }
            // Sign: the largest entry positive.
            let big = (0..p)
                .max_by(|a, b| v[*a].abs().total_cmp(&v[*b].abs()))
                .unwrap_or(0);
            let sign = v[big].signum();
            unidentifiable.push(Combination {
                direction: keys
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| v[*k].abs() > 1e-6)
                    .map(|(k, key)| (key.clone(), sign * v[k]))
                    .collect(),
                std_error: if lambda <= 1e-10 * largest {
                    f64::INFINITY
                } else {
                    std_error
                },
            });
        } else {
            covariance += v * v.transpose() / lambda;
        }
    }
    let z = normal_quantile(0.975);
    let estimates: Vec<Estimate> = (0..p)
        .map(|k| {
            let theta = point.theta[k];
            let value = scales[k].value(theta);
            let sd = (!undetermined[k]).then(|| covariance[(k, k)].max(0.0).sqrt());
            Estimate {
                key: keys[k].clone(),
                start: start[k],
                value,
                std_error: sd.map(|s| s * scales[k].slope(theta)),
                ci95: sd.map(|s| {
                    [
                        scales[k].value(theta - z * s),
                        scales[k].value(theta + z * s),
                    ]
                }),
                fitted_as: match scales[k] {
                    Scale::Log => "log",
                    Scale::Linear(_) => "linear",
                },
                at_bound: at_bound(theta, limits[k], scales[k]),
            }
        })
        .collect();
    let correlation = (0..p)
        .map(|i| {
            (0..p)
                .map(|j| {
                    (!undetermined[i] && !undetermined[j]).then(|| {
                        covariance[(i, j)] / (covariance[(i, i)] * covariance[(j, j)]).sqrt()
                    })
                })
                .collect()
        })
        .collect();
    let channel_fits: Vec<ChannelFit> = record
        .channels
        .iter()
        .enumerate()
        .map(|(c, (name, data))| {
            let r = &point.residuals[c];
            let n = r.len();
            let rho = lag_one_autocorrelation(r);
            let limit = 4.0 / (n as f64).sqrt();
            ChannelFit {
                channel: name.clone(),
                residual_rms: rms(r),
                noise_estimate: noise_estimate(data),
                spread: mean_and_spread(data).1,
                weight: w[c],
                weight_given: given_weight(name).is_some(),
                residual_autocorrelation: rho,
                autocorrelation_limit: limit,
                within_noise: n < 8 || rho <= limit,
                resolved: n < 3 || noise_estimate(data) < 0.2 * mean_and_spread(data).1,
            }
        })
        .collect();
    Ok(Fit {
        model: model.name.to_string(),
        samples: record.t.len(),
        estimates,
        correlation,
        condition_number,
        unidentifiable,
        within_noise: channel_fits.iter().all(|c| c.within_noise),
        channels: channel_fits,
        iterations,
        launches,
        converged,
        stopped,
        fitted: point.values,
    })
}

/// Levenberg–Marquardt from `point` with channel weights `w`: the point it ends at, the
/// launches it used, why it stopped and whether it converged.
fn marquardt(
    evaluate: &dyn Fn(&[f64]) -> Result<Point, Error>,
    mut point: Point,
    w: &[f64],
    bounds: &[(f64, f64)],
    budget: usize,
) -> Result<(Point, usize, String, bool), Error> {
    let p = point.theta.len();
    let cost = |pt: &Point| -> f64 {
        pt.residuals
            .iter()
            .zip(w)
            .map(|(r, w)| r.iter().map(|x| (w * x).powi(2)).sum::<f64>())
            .sum::<f64>()
            / 2.0
    };
    let mut current = cost(&point);
    let mut lambda = 1e-3;
    let mut nu = 2.0;
    let mut used = 0;
    loop {
        if used >= budget {
            return Ok((
                point,
                used,
                "the most iterations (`max_iterations`)".into(),
                false,
            ));
        }
        let (a, g) = normal_equations(&point, w);
        let diag_max = (0..p).fold(0.0f64, |m, i| m.max(a[(i, i)]));
        if diag_max == 0.0 {
            return Ok((
                point,
                used,
                "the record does not depend on the keys".into(),
                false,
            ));
        }
        let mut damped = a.clone();
        for i in 0..p {
            damped[(i, i)] += lambda * a[(i, i)].max(1e-12 * diag_max);
        }
        let Some(cholesky) = damped.cholesky() else {
            lambda *= 10.0;
            continue;
        };
        let mut step = cholesky.solve(&(-&g));
        // Each variable moves at most MOST_STEP (the direction kept): a linearisation far
        // from the minimum can propose leaps that the cost accepts and the fit never undoes.
        let longest = step.amax();
        if longest > MOST_STEP {
            step *= MOST_STEP / longest;
        }
        let trial_theta: Vec<f64> = (0..p)
            .map(|i| (point.theta[i] + step[i]).clamp(bounds[i].0, bounds[i].1))
            .collect();
        let moved = (0..p).fold(0.0f64, |m, i| {
            m.max((trial_theta[i] - point.theta[i]).abs())
        });
        if moved < 1e-10 {
            return Ok((point, used, "the step is below 1e-10".into(), true));
        }
        used += 1;
        // The step in units of the estimates' standard errors: √(δᵀ JᵀWJ δ).
        let delta = DVector::from_iterator(p, (0..p).map(|i| trial_theta[i] - point.theta[i]));
        let in_errors = (delta.transpose() * &a * &delta)[(0, 0)].max(0.0).sqrt();
        // The reduction the linearised model predicts: −δᵀg − ½ δᵀAδ.
        let predicted = -(delta.transpose() * &g)[(0, 0)] - 0.5 * in_errors * in_errors;
        match evaluate(&trial_theta) {
            Ok(trial) if cost(&trial) < current => {
                let new = cost(&trial);
                let reduction = (current - new) / current.max(f64::MIN_POSITIVE);
                // Nielsen's update: a step the linearisation predicted badly keeps λ up,
                // which stops Gauss–Newton's overshooting on a record with large residuals.
                let gain = (current - new) / predicted.max(f64::MIN_POSITIVE);
                lambda = (lambda * (1.0 / 3.0f64).max(1.0 - (2.0 * gain - 1.0).powi(3))).max(1e-12);
                nu = 2.0;
                point = trial;
                current = new;
                if in_errors < 1e-2 {
                    return Ok((
                        point,
                        used,
                        "the last step moved the estimates by less than 1e-2 of their standard errors".into(),
                        true,
                    ));
                }
                if reduction < 1e-10 {
                    return Ok((
                        point,
                        used,
                        "the cost changes by less than 1e-10".into(),
                        true,
                    ));
                }
            }
            // A worse point, or a launch the keys there cannot make: shorter steps.
            _ => {
                lambda *= nu;
                nu *= 2.0;
                if lambda > 1e12 {
                    return Ok((point, used, "no shorter step lowers the cost".into(), true));
                }
            }
        }
    }
}

/// What end of its range a key ended at, if any.
fn at_bound(theta: f64, (lo, hi): (Limit, Limit), scale: Scale) -> Option<String> {
    let near = |end: f64| end.is_finite() && (theta - end).abs() <= 1e-9 * end.abs().max(1.0);
    let say = |end: Limit, which: &str| {
        let value = scale.value(end.theta);
        if end.search {
            format!(
                "the {which} end of its search, {value:.6e} ({SEARCH_DECADES} decades from its start)"
            )
        } else {
            format!("its {which} bound, {value:.6e}")
        }
    };
    if near(lo.theta) {
        Some(say(lo, "lower"))
    } else if near(hi.theta) {
        Some(say(hi, "upper"))
    } else {
        None
    }
}

/// JᵀWJ (the Fisher information of the weighted residuals) and JᵀWr at a point, with
/// channel weights `w`.
fn normal_equations(point: &Point, w: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
    let p = point.theta.len();
    let mut a = DMatrix::<f64>::zeros(p, p);
    let mut g = DVector::<f64>::zeros(p);
    for (c, (samples, residuals)) in point.jacobian.iter().zip(&point.residuals).enumerate() {
        let w2 = w[c] * w[c];
        for (d, r) in samples.iter().zip(residuals) {
            for i in 0..p {
                g[i] += w2 * d[i] * r;
                for j in 0..p {
                    a[(i, j)] += w2 * d[i] * d[j];
                }
            }
        }
    }
    (a, g)
}

/// A bound as (value, excluded).
fn number(b: Bound) -> Option<(f64, bool)> {
    match b {
        Bound::Exclusive(v) => Some((v, true)),
        Bound::Inclusive(v) => Some((v, false)),
        Bound::None | Bound::Key(_) => None,
    }
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

/// White noise of deviation σ has second differences of deviation √6 σ.
fn noise_estimate(v: &[f64]) -> f64 {
    if v.len() < 3 {
        return 0.0;
    }
    let d: Vec<f64> = v.windows(3).map(|w| w[2] - 2.0 * w[1] + w[0]).collect();
    rms(&d) / 6f64.sqrt()
}

fn lag_one_autocorrelation(r: &[f64]) -> f64 {
    let n = r.len();
    if n < 2 {
        return 0.0;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let c0: f64 = r.iter().map(|x| (x - mean).powi(2)).sum();
    let c1: f64 = r.windows(2).map(|w| (w[0] - mean) * (w[1] - mean)).sum();
    if c0 == 0.0 {
        0.0
    } else {
        c1 / c0
    }
}
