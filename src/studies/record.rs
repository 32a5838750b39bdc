//! A measured record: sample times and named channels, read from CSV; what `identify` and
//! `fit` take in.

use crate::error::Error;

/// A record: time and named channels, sampled together.
#[derive(Clone, Debug)]
pub struct Record {
    /// The sample times [s].
    pub t: Vec<f64>,
    /// Each channel's name and samples.
    pub channels: Vec<(String, Vec<f64>)>,
}

impl Record {
    /// A record from CSV text: a `t_s` column and any others (a header may carry its unit in
    /// brackets, `tip_deflection_m [m]`, which is dropped from the name). `what` names the
    /// record in errors.
    pub fn from_csv(text: &str, what: &str) -> Result<Record, Error> {
        let bad = |reason: String| Error::usage("record", format!("the record {what}: {reason}"));
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let names: Vec<String> = reader
            .headers()
            .map_err(|e| bad(format!("no header line ({e})")))?
            .iter()
            .map(|h| h.split('[').next().unwrap_or(h).trim().to_string())
            .collect();
        let time = names.iter().position(|n| n == "t_s").ok_or_else(|| {
            bad(format!(
                "no t_s column (the columns are {})",
                names.join(", ")
            ))
        })?;
        let mut columns = vec![vec![]; names.len()];
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| bad(format!("row {}: {e}", row + 2)))?;
            for (k, field) in record.iter().enumerate() {
                let value: f64 = field
                    .parse()
                    .ok()
                    .filter(|v: &f64| v.is_finite())
                    .ok_or_else(|| {
                        bad(format!(
                            "row {}, column {}: {field:?} is not a finite number",
                            row + 2,
                            names[k]
                        ))
                    })?;
                columns[k].push(value);
            }
        }
        let t = std::mem::take(&mut columns[time]);
        let channels = names
            .into_iter()
            .zip(columns)
            .enumerate()
            .filter(|(k, _)| *k != time)
            .map(|(_, c)| c)
            .collect();
        Ok(Record { t, channels })
    }

    /// The record between `from` and `to` [s] (either open), with only the named channels
    /// (all of them when none are named).
    pub fn select(
        &self,
        channels: &[String],
        from: Option<f64>,
        to: Option<f64>,
    ) -> Result<Record, Error> {
        for c in channels {
            if !self.channels.iter().any(|(n, _)| n == c) {
                let have: Vec<&str> = self.channels.iter().map(|(n, _)| n.as_str()).collect();
                return Err(Error::usage(
                    "channels",
                    format!(
                        "channel {c}: the record has no such column (it has {})",
                        have.join(", ")
                    ),
                ));
            }
        }
        let keep: Vec<usize> = (0..self.t.len())
            .filter(|&k| from.is_none_or(|f| self.t[k] >= f) && to.is_none_or(|e| self.t[k] <= e))
            .collect();
        Ok(Record {
            t: keep.iter().map(|&k| self.t[k]).collect(),
            channels: self
                .channels
                .iter()
                .filter(|(n, _)| channels.is_empty() || channels.contains(n))
                .map(|(n, v)| (n.clone(), keep.iter().map(|&k| v[k]).collect()))
                .collect(),
        })
    }
}

/// A channel's mean and its RMS about that mean (its spread).
pub fn mean_and_spread(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let mean = v.iter().sum::<f64>() / n;
    let spread = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    (mean, spread)
}
