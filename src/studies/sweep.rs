//! Parameter studies: every combination of the varied keys, launched in parallel and handed
//! on in case order as they finish, so that memory stays flat however many cases there are.

use crate::case::Case;
use crate::error::Error;
use crate::launch::{simulate, Launch, Settings};
use crate::model::ModelInfo;

/// The most cases a sweep takes (at ~0.1 ms a launch, about three hours on one core).
pub const MAX_CASES: u64 = 100_000_000;

/// One varied key and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// The key.
    pub key: String,
    /// Its values, in order.
    pub values: Vec<f64>,
}

impl Vary {
    /// Parse `KEY=V1,V2,...` or `KEY=START:STOP:COUNT` (COUNT values, ends included).
    pub fn parse(text: &str) -> Result<Vary, Error> {
        let bad = |reason: String| Error::malformed("vary", format!("`vary` {text}: {reason}"));
        let (key, spec) = text
            .split_once('=')
            .ok_or_else(|| bad("expected KEY=V1,V2,... or KEY=START:STOP:COUNT".into()))?;
        let key = key.trim().to_string();
        if crate::case::keys::describe(&key).is_none() {
            return Err(crate::case::values::unknown(&key));
        }
        let number = |s: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("`{s}` is not a finite number")))
        };
        let values = if spec.contains(':') {
            let parts: Vec<&str> = spec.split(':').collect();
            if parts.len() != 3 {
                return Err(bad("a range is START:STOP:COUNT".into()));
            }
            let (start, stop) = (number(parts[0])?, number(parts[1])?);
            let count: u64 = parts[2]
                .trim()
                .parse()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(|| bad(format!("`{}` is not a count of at least 1", parts[2])))?;
            if count > MAX_CASES {
                return Err(bad(format!(
                    "{count} values; a sweep takes at most {MAX_CASES} cases"
                )));
            }
            if count == 1 {
                vec![start]
            } else {
                // Rounded to 12 significant digits: 0.3, not 0.30000000000000004.
                (0..count)
                    .map(|i| start + (stop - start) * i as f64 / (count - 1) as f64)
                    .map(|v| format!("{v:.11e}").parse().unwrap_or(v))
                    .collect()
            }
        } else {
            spec.split(',').map(number).collect::<Result<Vec<_>, _>>()?
        };
        Ok(Vary { key, values })
    }
}

/// A sweep: a base case, the varied keys, the model and the settings.
pub struct Sweep<'a> {
    /// The case every launch starts from.
    pub base: &'a Case,
    /// The varied keys, the first varying slowest.
    pub varies: &'a [Vary],
    /// The model.
    pub model: &'static ModelInfo,
    /// The settings of every launch.
    pub settings: &'a Settings,
}

impl Sweep<'_> {
    /// Refuse a sweep that cannot be run: a key varied twice or that the model does not use
    /// (every case would be the same launch), no values, too many cases.
    pub fn check(&self) -> Result<u64, Error> {
        for (i, v) in self.varies.iter().enumerate() {
            crate::case::keys::check_used(&v.key, self.model)?;
            if self.varies[..i].iter().any(|w| w.key == v.key) {
                return Err(Error::usage(
                    "vary",
                    format!(
                        "`vary` {} is given twice: give all its values in one `vary`",
                        v.key
                    ),
                ));
            }
            if v.values.is_empty() {
                return Err(Error::usage("vary", format!("`vary` {}: no values", v.key)));
            }
        }
        let total = self
            .varies
            .iter()
            .try_fold(1u64, |acc, v| acc.checked_mul(v.values.len() as u64))
            .filter(|&n| n <= MAX_CASES)
            .ok_or_else(|| {
                Error::usage(
                    "vary",
                    format!("the varied keys make more than {MAX_CASES} cases"),
                )
            })?;
        Ok(total)
    }

    /// The values case `index` sets, the first key varying slowest.
    pub fn point(&self, mut index: u64) -> Vec<(String, f64)> {
        let mut point = vec![(String::new(), 0.0); self.varies.len()];
        for (slot, v) in point.iter_mut().zip(self.varies).rev() {
            let n = v.values.len() as u64;
            *slot = (v.key.clone(), v.values[(index % n) as usize]);
            index /= n;
        }
        point
    }

    /// Launch case `index`.
    pub fn launch(&self, index: u64) -> (Vec<(String, f64)>, Result<Launch, Error>) {
        let point = self.point(index);
        let result = point
            .iter()
            .try_fold(self.base.clone(), |case, (k, v)| case.with(k, *v))
            .and_then(|case| simulate(&case, self.model, self.settings));
        (point, result)
    }

    /// Launch the cases from `from` on in parallel, in blocks of at most `most` cases, each
    /// about [`PACE`](super::blocks::PACE) long, handing each case to `sink` in case order
    /// with whether it ends its block (a resumed sweep starts after the cases it has).
    pub fn run(
        &self,
        (from, most): (u64, u64),
        mut sink: impl FnMut(u64, Vec<(String, f64)>, Result<Launch, Error>, bool) -> Result<(), Error>,
    ) -> Result<u64, Error> {
        let total = self.check()?;
        super::blocks::in_blocks(
            from..total,
            most,
            |i| self.launch(i),
            |block| {
                let last = block.len().saturating_sub(1);
                for (k, (i, (point, result))) in block.into_iter().enumerate() {
                    sink(i, point, result, k == last)?;
                }
                Ok(())
            },
        )?;
        Ok(total)
    }
}
