//! The natural frequencies and damping ratios in a measured record of free motion (the decay
//! after the rocket left, or a tap test), by the eigensystem realisation algorithm (ERA, Juang
//! and Pappa, 1985): to hold beside the modes the model predicts (`launcher modes`).
//!
//! Why ERA: a free decay is the response y_k = C Aᵏ x0 of a linear system, which is exactly
//! what ERA realises from a block Hankel matrix of the samples, with every channel at once and
//! no starting guess; the singular values of that matrix show how many modes the record holds
//! above its noise. A least-squares fit of damped sinusoids needs starting frequencies, and
//! stochastic subspace identification is made for responses to unmeasured random forcing,
//! which a free decay is not.

use nalgebra::{Complex, DMatrix};
use serde::Serialize;

use super::record::{mean_and_spread, Record};
use crate::error::Error;

/// A mode found in a record.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IdentifiedMode {
    /// The frequency of the oscillation, Im λ / 2π [Hz].
    pub damped_frequency_hz: f64,
    /// |λ| / 2π [Hz].
    pub natural_frequency_hz: f64,
    /// ζ = −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Its share of the record: the largest of its peak amplitudes over the channels, each
    /// relative to that channel's largest value (1 for the mode that fills a channel).
    pub share: f64,
}

/// What ERA found.
#[derive(Clone, Debug, Serialize)]
pub struct Identification {
    /// The channels used.
    pub channels: Vec<String>,
    /// The samples used.
    pub samples: usize,
    /// Rows of the record between its evenly spaced samples (a series' rows at events), left
    /// out.
    pub off_grid_rows_left_out: usize,
    /// Their step [s].
    pub step_s: f64,
    /// The realisation's order (twice the oscillating modes, plus the real roots).
    pub order: usize,
    /// The Hankel matrix's singular values, largest first, relative to the first: the gap
    /// after the order is the record's noise floor.
    pub singular_values: Vec<f64>,
    /// The oscillating modes, by frequency.
    pub modes: Vec<IdentifiedMode>,
}

/// The modes of a free decay. `order`: the realisation's order; by default, where the
/// Hankel matrix's singular values drop most, the gap between a record's modes and its noise
/// (give the order when the singular values show another gap).
pub fn identify(record: &Record, order: Option<usize>) -> Result<Identification, Error> {
    let bad = |reason: String| Error::usage("record", format!("the record: {reason}"));
    // The rows between the grid's samples (a series' rows at events: a release, an exit)
    // are left out, and counted.
    let (gridded, off_grid) = on_grid(record);
    let record = &gridded;
    let n = record.t.len();
    let m = record.channels.len();
    if m == 0 {
        return Err(bad("the record has no channel besides t_s".into()));
    }
    if n < 20 {
        return Err(bad(format!(
            "{n} samples in the chosen span; ERA needs at least 20"
        )));
    }
    let step = (record.t[n - 1] - record.t[0]) / (n - 1) as f64;
    let uneven = record
        .t
        .windows(2)
        .position(|w| ((w[1] - w[0]) - step).abs() > 1e-6 * step);
    if step.is_nan() || step <= 0.0 || uneven.is_some() {
        let at = uneven.map_or(String::new(), |i| {
            format!(
                ": from t = {} s to {} s, against a mean step of {step:e} s",
                record.t[i],
                record.t[i + 1]
            )
        });
        return Err(bad(format!(
            "the samples are not evenly spaced in t_s{at} (ERA needs one step; resample the record)"
        )));
    }
    // Each channel about its mean and scaled to unit RMS, so that every channel counts alike
    // whatever its unit; a constant offset left over is a real root at z = 1, not a mode.
    let scaled: Vec<Vec<f64>> = record
        .channels
        .iter()
        .map(|(name, v)| {
            let (mean, rms) = mean_and_spread(v);
            if !rms.is_finite() {
                return Err(bad(format!("channel {name} is not finite")));
            }
            let rms = if rms > 0.0 { rms } else { 1.0 };
            Ok(v.iter().map(|x| (x - mean) / rms).collect())
        })
        .collect::<Result<_, Error>>()?;
    // Block rows r (m channels each) and columns s, with r + s = n − 1 samples.
    let r = ((n / 3) / m).clamp(2, 400 / m.max(1));
    let s = n - 1 - r;
    let hankel = |shift: usize| {
        DMatrix::from_fn(m * r, s, |row, col| scaled[row % m][row / m + col + shift])
    };
    let svd = hankel(0).svd(true, true);
    let mut order_of: Vec<usize> = (0..svd.singular_values.len()).collect();
    order_of.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let largest = svd.singular_values[order_of[0]];
    let relative: Vec<f64> = order_of
        .iter()
        .map(|&k| svd.singular_values[k] / largest)
        .collect();
    let order = match order {
        Some(0) => return Err(Error::usage("order", "order 0: give at least 1")),
        Some(k) if k > relative.len() => {
            return Err(Error::usage(
                "order",
                format!(
                    "order {k}: the record allows at most {} (more samples or channels allow more)",
                    relative.len()
                ),
            ))
        }
        Some(k) => k,
        // Where the singular values drop most (in ratio): the record's modes above, its
        // noise (or the integration's error) below.
        None => {
            // Down to rounding level: a noise-free record's gap is to its first value there.
            let tail = relative.iter().take_while(|&&x| x > 1e-14).count();
            (1..(tail + 1).min(relative.len()).min(80))
                .max_by(|&i, &j| {
                    (relative[i - 1] / relative[i]).total_cmp(&(relative[j - 1] / relative[j]))
                })
                .unwrap_or(1)
        }
    };
    let (u, vt) = (svd.u.as_ref().unwrap(), svd.v_t.as_ref().unwrap());
    let keep = &order_of[..order];
    let un = DMatrix::from_fn(m * r, order, |i, j| u[(i, keep[j])]);
    let vn = DMatrix::from_fn(s, order, |i, j| vt[(keep[j], i)]);
    let root: Vec<f64> = keep
        .iter()
        .map(|&k| svd.singular_values[k].sqrt())
        .collect();
    let inverse_root = DMatrix::from_fn(
        order,
        order,
        |i, j| if i == j { 1.0 / root[i] } else { 0.0 },
    );
    let a = &inverse_root * un.transpose() * hankel(1) * &vn * &inverse_root;
    // The modes' amplitudes: the observability's first block row C = U₁ Σ^½, in the modal
    // basis, times the modal initial state Σ^½ V₁ᵀ's first column.
    let c = DMatrix::from_fn(m, order, |i, j| un[(i, j)] * root[j]);
    let x0 = DMatrix::from_fn(order, 1, |i, _| root[i] * vn[(0, i)]);
    let eigen = a.complex_eigenvalues();
    let mut modes = vec![];
    for z in eigen.iter().filter(|z| z.im > 1e-12) {
        let lambda = z.ln() / step;
        let natural = lambda.norm();
        let share = mode_share(&a, &c, &x0, *z, &scaled);
        modes.push(IdentifiedMode {
            damped_frequency_hz: lambda.im / (2.0 * std::f64::consts::PI),
            natural_frequency_hz: natural / (2.0 * std::f64::consts::PI),
            damping_ratio: -lambda.re / natural,
            share,
        });
    }
    modes.sort_by(|a, b| a.damped_frequency_hz.total_cmp(&b.damped_frequency_hz));
    Ok(Identification {
        channels: record.channels.iter().map(|(n, _)| n.clone()).collect(),
        samples: n,
        off_grid_rows_left_out: off_grid,
        step_s: step,
        order,
        singular_values: relative.into_iter().take(order.max(36) + 4).collect(),
        modes,
    })
}

/// A mode's peak amplitude in each channel (2|C φ| |ψᵀ x0| for the pair), relative to the
/// channel's largest excursion from its mean, the largest over the channels.
fn mode_share(
    a: &DMatrix<f64>,
    c: &DMatrix<f64>,
    x0: &DMatrix<f64>,
    z: Complex<f64>,
    scaled: &[Vec<f64>],
) -> f64 {
    let k = a.nrows();
    let ac = a.map(|x| Complex::new(x, 0.0));
    let shifted = &ac - DMatrix::from_diagonal_element(k, k, z);
    // The right and left null vectors of A − zI, by the SVD's smallest singular vectors.
    let svd = shifted.svd(true, true);
    let smallest = (0..k)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .unwrap_or(0);
    let right = svd
        .v_t
        .as_ref()
        .unwrap()
        .row(smallest)
        .map(|x| x.conj())
        .transpose();
    let left = svd.u.as_ref().unwrap().column(smallest).map(|x| x.conj());
    let denominator = (left.transpose() * &right)[(0, 0)];
    if denominator.norm() == 0.0 {
        return 0.0;
    }
    let amplitude = (left.transpose() * x0.map(|x| Complex::new(x, 0.0)))[(0, 0)] / denominator;
    let shape = c.map(|x| Complex::new(x, 0.0)) * right;
    shape
        .iter()
        .zip(scaled)
        .map(|(phi, y)| {
            let peak = y.iter().fold(0.0f64, |p, v| p.max(v.abs()));
            if peak > 0.0 {
                2.0 * (phi * amplitude).norm() / peak
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max)
}

/// The record on its grid: the step most of its rows keep (their median spacing), and the
/// rows that fall between those samples left out, counted. A record with no such majority is
/// returned whole (the spacing check then refuses it).
fn on_grid(record: &Record) -> (Record, usize) {
    let t = &record.t;
    if t.len() < 3 {
        return (record.clone(), 0);
    }
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let step = steps[steps.len() / 2];
    if !(step.is_finite() && step > 0.0) {
        return (record.clone(), 0);
    }
    let t0 = t[0];
    // Each grid point once (an event row that falls on one repeats its time).
    let mut last = None;
    let keep: Vec<usize> = (0..t.len())
        .filter(|&i| {
            let k = ((t[i] - t0) / step).round();
            let on = (t[i] - t0 - k * step).abs() <= 1e-6 * step && last != Some(k);
            if on {
                last = Some(k);
            }
            on
        })
        .collect();
    // Only a few rows off the grid: beyond a tenth, the record is not one grid.
    if keep.len() == t.len() || keep.len() * 10 < t.len() * 9 {
        return (record.clone(), 0);
    }
    let pick = |v: &[f64]| keep.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let gridded = Record {
        t: pick(t),
        channels: record
            .channels
            .iter()
            .map(|(name, v)| (name.clone(), pick(v)))
            .collect(),
    };
    (gridded, t.len() - keep.len())
}
