//! Design limits: the value of one key at which a verdict flips, found on the criterion's
//! margin by a grid over the range (so that every flip in it is seen) and Brent's method in
//! each bracket.

use rayon::prelude::*;

use super::criteria::Criterion;
use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, AfterLiftOff, Settings};
use crate::model::ModelInfo;
use crate::numerics::roots::brent;

/// One flip of a verdict.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Flip {
    /// The key's value at the flip.
    pub value: f64,
    /// The margin there (≈ 0).
    pub margin: f64,
    /// On which side the verdict fails: "above" or "below".
    pub fails: &'static str,
    /// Launches spent refining it.
    pub launches: usize,
}

/// What a limit search found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Limit {
    /// The varied key.
    pub key: String,
    /// The criterion.
    pub criterion: String,
    /// Its margin's unit.
    pub margin_unit: String,
    /// The first flip in the range, if any.
    pub value: Option<f64>,
    /// The margin at the range's ends (null where the launch failed).
    pub margin_at_lo: Option<f64>,
    /// The margin at the range's upper end.
    pub margin_at_hi: Option<f64>,
    /// Every flip, in increasing value.
    pub flips: Vec<Flip>,
    /// The grid: (value, margin or null, the error of a failed launch).
    pub grid: Vec<(f64, Option<f64>, Option<String>)>,
    /// Where the margin is unknown: around each run of grid points whose launch failed, from
    /// the last point that ran before it to the first that ran after it (or the range's end).
    /// A flip there cannot be found.
    pub unknown: Vec<(f64, f64)>,
}

/// The stretches of a grid (in increasing value) where the margin is unknown.
fn unknown_stretches(grid: &[(f64, Option<f64>, Option<String>)]) -> Vec<(f64, f64)> {
    let mut stretches = vec![];
    let mut i = 0;
    while i < grid.len() {
        if grid[i].1.is_some() {
            i += 1;
            continue;
        }
        let first = i;
        while i < grid.len() && grid[i].1.is_none() {
            i += 1;
        }
        let from = grid[first.saturating_sub(1)].0;
        let to = grid[i.min(grid.len() - 1)].0;
        stretches.push((from, to));
    }
    stretches
}

/// A limit search: the key, its range, the criterion, the base case.
pub struct LimitSearch<'a> {
    /// The case the key is changed in.
    pub base: &'a Case,
    /// The model.
    pub model: &'static ModelInfo,
    /// The settings; past a lift-off the launch always goes on, for the margin.
    pub settings: &'a Settings,
    /// The key.
    pub key: &'a str,
    /// Its range.
    pub range: (f64, f64),
    /// The criterion.
    pub criterion: &'static Criterion,
    /// Grid points over the range.
    pub grid: usize,
    /// Whether the grid is even in the logarithm of the key.
    pub log: bool,
}

/// The margin of `criterion` for `case` (None when the model lacks the quantities).
pub fn margin(
    case: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    criterion: &Criterion,
) -> Result<Option<f64>, Error> {
    let settings = Settings {
        after_lift_off: AfterLiftOff::Continue,
        output_step: None,
        ..settings.clone()
    };
    let launch = simulate(case, model, &settings)?;
    Ok((criterion.margin)(&launch.summary))
}

/// Parse `KEY=LO:HI` (the `--vary` option of `limit`).
pub fn parse_range(text: &str) -> Result<(String, (f64, f64)), Error> {
    let bad = |r: &str| Error::usage("vary", format!("`vary` {text}: {r}"));
    let (key, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=LO:HI"))?;
    let (lo, hi) = range
        .split_once(':')
        .ok_or_else(|| bad("expected KEY=LO:HI"))?;
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(lo), Some(hi)) = (number(lo), number(hi)) else {
        return Err(bad("LO and HI must be finite numbers"));
    };
    if lo >= hi {
        return Err(bad("needs LO < HI"));
    }
    let key = key.trim().to_string();
    if crate::case::keys::describe(&key).is_none() {
        return Err(crate::case::values::unknown(&key));
    }
    Ok((key, (lo, hi)))
}

impl LimitSearch<'_> {
    fn at(&self, x: f64) -> Result<Option<f64>, Error> {
        margin(
            &self.base.with(self.key, x)?,
            self.model,
            self.settings,
            self.criterion,
        )
    }

    /// Search the range: the grid in parallel, then each bracket refined to `xtol` relative
    /// to the range.
    pub fn run(&self, xtol: f64) -> Result<Limit, Error> {
        if self.grid < 2 {
            return Err(Error::usage("grid", "`grid` needs at least 2 points"));
        }
        let (lo, hi) = self.range;
        // The base case must be valid apart from the varied key; a bad key is an error of
        // the whole search, not of a grid point.
        self.base.for_model(self.model)?;
        self.settings.check()?;
        if self.log && lo <= 0.0 {
            return Err(Error::usage(
                "log",
                format!("`log` needs a positive range (got LO = {lo})"),
            ));
        }
        let xs: Vec<f64> = (0..self.grid)
            .map(|i| {
                let f = i as f64 / (self.grid - 1) as f64;
                if self.log {
                    lo * (hi / lo).powf(f)
                } else {
                    lo + (hi - lo) * f
                }
            })
            .collect();
        let grid: Vec<(f64, Result<Option<f64>, Error>)> =
            xs.par_iter().map(|&x| (x, self.at(x))).collect();
        let mut points = vec![];
        for (x, r) in grid {
            match r {
                Ok(Some(m)) => points.push((x, Some(m), None)),
                Ok(None) => {
                    return Err(Error::usage(
                        "criterion",
                        format!(
                            "the {} model cannot judge `{}`",
                            self.model.name, self.criterion.key
                        ),
                    ))
                }
                Err(e) => points.push((x, None, Some(e.to_string()))),
            }
        }
        let mut flips = vec![];
        let defined: Vec<(f64, f64)> = points
            .iter()
            .filter_map(|(x, m, _)| m.map(|m| (*x, m)))
            .collect();
        for w in defined.windows(2) {
            let ((a, fa), (b, fb)) = (w[0], w[1]);
            if (fa >= 0.0) == (fb >= 0.0) {
                continue;
            }
            let mut failure = None;
            let root = brent(
                |x| match self.at(x) {
                    Ok(Some(m)) => Ok(m),
                    Ok(None) => Err(None),
                    Err(e) => {
                        failure = Some(e.to_string());
                        Err(Some(()))
                    }
                },
                (a, fa),
                (b, fb),
                xtol * (hi - lo),
                100,
            );
            match root {
                Ok(r) => flips.push(Flip {
                    value: r.x,
                    margin: r.fx,
                    fails: if fb < 0.0 { "above" } else { "below" },
                    launches: r.evaluations,
                }),
                Err(_) => {
                    return Err(Error::Usage {
                        key: Some("vary".into()),
                        message: format!(
                            "a launch failed while refining the flip between {a} and {b}: {}",
                            failure.unwrap_or_default()
                        ),
                    })
                }
            }
        }
        Ok(Limit {
            key: self.key.to_string(),
            criterion: self.criterion.key.to_string(),
            margin_unit: self.criterion.unit.to_string(),
            value: flips.first().map(|f| f.value),
            margin_at_lo: points.first().and_then(|p| p.1),
            margin_at_hi: points.last().and_then(|p| p.1),
            flips,
            unknown: unknown_stretches(&points),
            grid: points,
        })
    }
}
