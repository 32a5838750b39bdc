//! Rocket thrust F_p(t): the paper's two fits (3 and 4 engines) or a measured table.
//!
//! The fits contain √t: the integrator works in s = √t (see `launch/`), where they are
//! polynomials, so the thrust is evaluated from s directly. The fits hold for the measured
//! burn; past it the fit is extrapolated (and clamped at zero), which a launch reports.

use crate::error::Error;

/// The end of the measured burn the fits describe [s] (the paper's Fig. 3 spans it).
pub const FIT_RANGE_S: f64 = 0.5;

/// The paper's fit for three engines: coefficients of 1, t, t^1.5, t³, t^0.5 [N].
const FIT_3: [f64; 5] = [492.1433, -1488373.5, 957084.27, -96447.413, 699233.73];
/// The paper's fit for four engines.
const FIT_4: [f64; 5] = [656.19106, -1984498.1, 1276112.4, -128596.55, 932311.64];

/// A thrust history.
#[derive(Clone, Debug)]
pub enum Thrust {
    /// A fit of the paper's form, with its coefficients.
    Fit {
        /// Number of engines it was measured for.
        engines: u32,
        /// Coefficients of 1, t, t^1.5, t³, t^0.5.
        coefficients: [f64; 5],
    },
    /// A table of (t [s], F [N]), linearly interpolated; zero before its first time (a motor
    /// gives no thrust before its record starts) and after its last; with the units its
    /// header named.
    Table(Vec<(f64, f64)>, Units),
}

/// The units a thrust table was read in (its header's, or seconds and newtons).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Units {
    /// `s` or `ms`.
    pub time: &'static str,
    /// `N` or `kN`.
    pub force: &'static str,
}

impl std::default::Default for Units {
    fn default() -> Self {
        Units {
            time: "s",
            force: "N",
        }
    }
}

/// The time units a table's header may name, with their size in seconds.
const TIME_UNITS: &[(&str, f64)] = &[("s", 1.0), ("ms", 1e-3)];
/// The force units, with their size in newtons.
const FORCE_UNITS: &[(&str, f64)] = &[("N", 1.0), ("kN", 1e3)];

/// The unit a header cell names, in brackets (`t [ms]`, `F (kN)`) or as a suffix (`t_ms`,
/// `thrust_n`): Ok(None) when it names none; an error for a bracketed unit not in `known`.
fn header_unit(
    cell: &str,
    known: &[(&'static str, f64)],
    what: &str,
) -> Result<Option<(&'static str, f64)>, String> {
    let find = |u: &str| {
        known
            .iter()
            .copied()
            .find(|(k, _)| k.eq_ignore_ascii_case(u.trim()))
    };
    let bracketed = cell
        .split_once('[')
        .and_then(|(_, r)| r.split_once(']'))
        .or_else(|| cell.split_once('(').and_then(|(_, r)| r.split_once(')')))
        .map(|(u, _)| u);
    if let Some(u) = bracketed {
        let names: Vec<&str> = known.iter().map(|k| k.0).collect();
        return find(u).map(Some).ok_or_else(|| {
            format!(
                "the header names the {what} unit `{}`; known: {}",
                u.trim(),
                names.join(", ")
            )
        });
    }
    Ok(cell.rsplit_once('_').and_then(|(_, u)| find(u)))
}

impl Thrust {
    /// The paper's fit for 3 or 4 engines.
    pub fn paper_fit(engines: u32) -> Result<Thrust, Error> {
        let coefficients = match engines {
            3 => FIT_3,
            4 => FIT_4,
            n => {
                return Err(Error::Parameter {
                    key: "engines".into(),
                    reason: format!("the paper has thrust fits for 3 or 4 engines, not {n}"),
                })
            }
        };
        Ok(Thrust::Fit {
            engines,
            coefficients,
        })
    }

    /// Read a CSV table of `t, F`, with or without a header line: seconds and newtons, or
    /// the units the header names (`t [ms]`, `F [kN]`, `t_s`, `thrust_n`; s, ms, N, kN).
    pub fn from_csv(text: &str) -> Result<Thrust, Error> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .flexible(true)
            .from_reader(text.as_bytes());
        let mut points: Vec<(f64, f64)> = vec![];
        let (mut units, mut scale) = (Units::default(), (1.0, 1.0));
        for (index, record) in reader.records().enumerate() {
            let record = record.map_err(|e| Error::ThrustTable {
                line: e.position().map(|p| p.line() as usize),
                reason: e.to_string(),
            })?;
            let line = record
                .position()
                .map(|p| p.line() as usize)
                .unwrap_or(index + 1);
            let err = |reason: String| Error::ThrustTable {
                line: Some(line),
                reason,
            };
            if record.len() != 2 {
                return Err(err(format!(
                    "expected 2 columns (t, F), found {}",
                    record.len()
                )));
            }
            let (t, f) = (record[0].parse::<f64>(), record[1].parse::<f64>());
            let (t, f) = match (t, f) {
                (Ok(t), Ok(f)) => (t * scale.0, f * scale.1),
                _ if index == 0 && points.is_empty() => {
                    // A header line, and the units it names.
                    if let Some((u, k)) =
                        header_unit(&record[0], TIME_UNITS, "time").map_err(err)?
                    {
                        (units.time, scale.0) = (u, k);
                    }
                    if let Some((u, k)) =
                        header_unit(&record[1], FORCE_UNITS, "force").map_err(err)?
                    {
                        (units.force, scale.1) = (u, k);
                    }
                    continue;
                }
                _ => {
                    return Err(err(format!(
                        "`{}`, `{}` is not a pair of numbers",
                        &record[0], &record[1]
                    )))
                }
            };
            if !t.is_finite() || !f.is_finite() {
                return Err(err("time and thrust must be finite".into()));
            }
            if t < 0.0 {
                return Err(err(format!("negative time {t} s")));
            }
            if f < 0.0 {
                return Err(err(format!("negative thrust {f} N")));
            }
            if let Some(&(last, _)) = points.last() {
                // Two rows at one time are a step of the thrust; a third is not.
                let before = points.len().checked_sub(2).map(|i| points[i].0);
                if t == last && before == Some(t) {
                    return Err(err(format!(
                        "time {t} s a third time (two rows at one time are a step)"
                    )));
                }
                if t < last {
                    return Err(err(format!(
                        "time {t} s is before the previous {last} s: sort the table"
                    )));
                }
            }
            points.push((t, f));
        }
        if points.len() < 2 {
            return Err(Error::ThrustTable {
                line: None,
                reason: format!("needs at least 2 points, found {}", points.len()),
            });
        }
        Ok(Thrust::Table(points, units))
    }

    /// F_p at time t = s², never negative.
    #[inline]
    pub fn at_sqrt_time(&self, s: f64) -> f64 {
        match self {
            Thrust::Fit {
                coefficients: c, ..
            } => {
                let t = s * s;
                let f = c[0] + s * (c[4] + s * (c[1] + s * c[2])) + c[3] * t * t * t;
                f.max(0.0)
            }
            Thrust::Table(points, _) => interpolate(points, s * s),
        }
    }

    /// dF_p/ds at s = √t (zero where the fit is clamped; a table's slope is that of its
    /// segment, the left one at a point of the table).
    pub fn slope_in_sqrt_time(&self, s: f64) -> f64 {
        match self {
            Thrust::Fit {
                coefficients: c, ..
            } => {
                let t = s * s;
                let f = c[0] + s * (c[4] + s * (c[1] + s * c[2])) + c[3] * t * t * t;
                if f < 0.0 {
                    0.0
                } else {
                    c[4] + s * (2.0 * c[1] + s * 3.0 * c[2]) + 6.0 * c[3] * t * t * s
                }
            }
            Thrust::Table(points, _) => {
                let t = s * s;
                let i = points.partition_point(|p| p.0 < t);
                if i == 0 || i >= points.len() {
                    return 0.0;
                }
                let (a, b) = (points[i - 1], points[i]);
                (b.1 - a.1) / (b.0 - a.0) * 2.0 * s
            }
        }
    }

    /// F_p at time t, never negative.
    pub fn at(&self, t: f64) -> f64 {
        self.at_sqrt_time(t.max(0.0).sqrt())
    }

    /// The first time the raw fit is negative, if it is before `t_end` (then the thrust is
    /// clamped to 0 from there): found on a grid of 200 points, then by bisection.
    pub fn clamped_from(&self, t_end: f64) -> Option<f64> {
        let Thrust::Fit {
            coefficients: c, ..
        } = self
        else {
            return None;
        };
        let raw = |t: f64| {
            let s = t.sqrt();
            c[0] + c[1] * t + c[2] * t * s + c[3] * t * t * t + c[4] * s
        };
        let grid = 200;
        let mut previous = 0.0;
        for k in 1..=grid {
            let t = t_end * k as f64 / grid as f64;
            if raw(t) < 0.0 {
                let (mut a, mut b) = (previous, t);
                for _ in 0..60 {
                    let m = 0.5 * (a + b);
                    if raw(m) < 0.0 {
                        b = m
                    } else {
                        a = m
                    }
                }
                return Some(b);
            }
            previous = t;
        }
        None
    }

    /// Where the thrust history ends: the fit's measured range or the table's last time [s].
    pub fn valid_until(&self) -> f64 {
        match self {
            Thrust::Fit { .. } => FIT_RANGE_S,
            Thrust::Table(p, _) => p[p.len() - 1].0,
        }
    }

    /// The largest thrust [N] of a table read in newtons (None for the fit, or for a table
    /// whose header named kN): the one whose unit may have been mistaken.
    pub fn newton_table_peak(&self) -> Option<f64> {
        match self {
            Thrust::Table(p, units) if units.force == "N" => {
                Some(p.iter().map(|x| x.1).fold(0.0, f64::max))
            }
            _ => None,
        }
    }

    /// The time the thrust starts: a table's first time (zero thrust before it).
    pub fn ignition(&self) -> f64 {
        match self {
            Thrust::Fit { .. } => 0.0,
            Thrust::Table(p, _) => p[0].0,
        }
    }

    /// What the thrust is after the history ends: the fit's extrapolation, or a table's zero.
    pub fn after_end(&self) -> &'static str {
        match self {
            Thrust::Fit { .. } => "the fit is extrapolated after it",
            Thrust::Table(..) => "the thrust is zero after it",
        }
    }

    /// A short description for reports.
    pub fn describe(&self) -> String {
        match self {
            Thrust::Fit { engines, .. } => format!("paper fit, {engines} engines"),
            Thrust::Table(p, units) => {
                let read = if *units == Units::default() {
                    String::new()
                } else {
                    format!(", read in {} and {}", units.time, units.force)
                };
                let delay = if p[0].0 > 0.0 {
                    format!(", no thrust before its first time {} s", p[0].0)
                } else {
                    String::new()
                };
                format!(
                    "table of {} points up to {} s{delay}{read}",
                    p.len(),
                    p[p.len() - 1].0
                )
            }
        }
    }
}

fn interpolate(points: &[(f64, f64)], t: f64) -> f64 {
    let last = points[points.len() - 1];
    if t >= last.0 {
        return if t == last.0 { last.1 } else { 0.0 };
    }
    // Before the table's first time the motor has not fired: zero (a first row of zero thrust
    // means the same; a first row of thrust is a jump there, which the release lands on).
    if t <= points[0].0 {
        return if t == points[0].0 { points[0].1 } else { 0.0 };
    }
    let i = points.partition_point(|p| p.0 <= t);
    let (a, b) = (points[i - 1], points[i]);
    a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
}
