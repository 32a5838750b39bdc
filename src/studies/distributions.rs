//! Uncertain keys: their distributions, correlated through a Gaussian copula, and the draw of
//! each Monte Carlo case from its own random stream, so that case `i` of seed `s` is the same
//! on any number of threads, in any order, and after a resume.
//!
//! Every draw starts in the standard normal space: independent e ~ N(0, I) from the case's
//! stream, z = L e with L the Cholesky factor of the correlation matrix, and each key's value
//! from its own z through its distribution's quantile (x = F⁻¹(Φ(z))). Importance sampling
//! shifts e; nothing else changes.

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use statrs::distribution::{ContinuousCDF, Normal};

use crate::error::Error;

/// The distribution of one key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Normal with mean and standard deviation.
    Normal { mean: f64, sd: f64 },
    /// Lognormal: ln x normal with mean ln(median) and standard deviation sigma.
    LogNormal { median: f64, sigma: f64 },
    /// Uniform on [lo, hi].
    Uniform { lo: f64, hi: f64 },
    /// Normal(mean, sd) restricted to [lo, hi].
    TruncNormal {
        mean: f64,
        sd: f64,
        lo: f64,
        hi: f64,
    },
}

fn phi() -> Normal {
    Normal::standard()
}

/// Φ, the standard normal CDF.
pub fn normal_cdf(z: f64) -> f64 {
    phi().cdf(z)
}

/// Φ⁻¹, the standard normal quantile.
pub fn normal_quantile(p: f64) -> f64 {
    phi().inverse_cdf(p)
}

impl Distribution {
    /// Parse `normal(mean,sd)`, `lognormal(median,sigma)`, `uniform(lo,hi)` or
    /// `truncnormal(mean,sd,lo,hi)`; `what` names the key in messages.
    pub fn parse(text: &str, what: &str) -> Result<Distribution, Error> {
        let bad = |reason: String| Error::Parameter {
            key: what.to_string(),
            reason: format!("distribution `{text}`: {reason}"),
        };
        let t = text.trim();
        let (name, rest) = t.split_once('(').ok_or_else(|| {
            bad("expected normal(mean,sd), lognormal(median,sigma), uniform(lo,hi) or truncnormal(mean,sd,lo,hi)".into())
        })?;
        let args = rest
            .strip_suffix(')')
            .ok_or_else(|| bad("missing the closing parenthesis".into()))?;
        let numbers = args
            .split(',')
            .map(|a| {
                a.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| bad(format!("`{}` is not a finite number", a.trim())))
            })
            .collect::<Result<Vec<f64>, Error>>()?;
        let arity = |n: usize, form: &str| {
            if numbers.len() == n {
                Ok(())
            } else {
                Err(bad(format!(
                    "{form} takes {n} numbers, got {}",
                    numbers.len()
                )))
            }
        };
        let positive = |v: f64, name: &str| {
            if v > 0.0 {
                Ok(())
            } else {
                Err(bad(format!("{name} must be > 0, got {v}")))
            }
        };
        let d = match name.trim().to_ascii_lowercase().as_str() {
            "normal" => {
                arity(2, "normal(mean,sd)")?;
                positive(numbers[1], "sd")?;
                Distribution::Normal {
                    mean: numbers[0],
                    sd: numbers[1],
                }
            }
            "lognormal" => {
                arity(2, "lognormal(median,sigma)")?;
                positive(numbers[0], "median")?;
                positive(numbers[1], "sigma")?;
                Distribution::LogNormal {
                    median: numbers[0],
                    sigma: numbers[1],
                }
            }
            "uniform" => {
                arity(2, "uniform(lo,hi)")?;
                if numbers[1] <= numbers[0] {
                    return Err(bad("needs lo < hi".into()));
                }
                Distribution::Uniform {
                    lo: numbers[0],
                    hi: numbers[1],
                }
            }
            "truncnormal" => {
                arity(4, "truncnormal(mean,sd,lo,hi)")?;
                positive(numbers[1], "sd")?;
                if numbers[3] <= numbers[2] {
                    return Err(bad("needs lo < hi".into()));
                }
                let d = Distribution::TruncNormal {
                    mean: numbers[0],
                    sd: numbers[1],
                    lo: numbers[2],
                    hi: numbers[3],
                };
                if d.truncated_mass() < 1e-12 {
                    return Err(bad("[lo, hi] holds almost none of the normal's mass".into()));
                }
                d
            }
            other => {
                return Err(bad(format!(
                    "unknown distribution `{other}`; known: normal, lognormal, uniform, truncnormal"
                )))
            }
        };
        Ok(d)
    }

    /// Φ(b) − Φ(a) of a truncated normal (1 for the others).
    fn truncated_mass(&self) -> f64 {
        match *self {
            Distribution::TruncNormal { mean, sd, lo, hi } => {
                normal_cdf((hi - mean) / sd) - normal_cdf((lo - mean) / sd)
            }
            _ => 1.0,
        }
    }

    /// The value whose standard normal score is `z`: x = F⁻¹(Φ(z)), exact in the tails for
    /// the normal and the lognormal.
    pub fn from_normal(&self, z: f64) -> f64 {
        match *self {
            Distribution::Normal { mean, sd } => mean + sd * z,
            Distribution::LogNormal { median, sigma } => median * (sigma * z).exp(),
            Distribution::Uniform { lo, hi } => lo + (hi - lo) * normal_cdf(z),
            Distribution::TruncNormal { mean, sd, lo, hi } => {
                let a = normal_cdf((lo - mean) / sd);
                let b = normal_cdf((hi - mean) / sd);
                let p = (a + (b - a) * normal_cdf(z)).clamp(f64::MIN_POSITIVE, 1.0 - 1e-16);
                (mean + sd * normal_quantile(p)).clamp(lo, hi)
            }
        }
    }

    /// The standard normal score of value `x` (the inverse of [`Self::from_normal`]).
    pub fn to_normal(&self, x: f64) -> f64 {
        match *self {
            Distribution::Normal { mean, sd } => (x - mean) / sd,
            Distribution::LogNormal { median, sigma } => (x / median).ln() / sigma,
            _ => normal_quantile(self.cdf(x).clamp(1e-300, 1.0 - 1e-16)),
        }
    }

    /// P(X ≤ x).
    pub fn cdf(&self, x: f64) -> f64 {
        match *self {
            Distribution::Normal { mean, sd } => normal_cdf((x - mean) / sd),
            Distribution::LogNormal { median, sigma } => {
                if x <= 0.0 {
                    0.0
                } else {
                    normal_cdf((x / median).ln() / sigma)
                }
            }
            Distribution::Uniform { lo, hi } => ((x - lo) / (hi - lo)).clamp(0.0, 1.0),
            Distribution::TruncNormal { mean, sd, lo, hi } => {
                let a = normal_cdf((lo - mean) / sd);
                ((normal_cdf((x.clamp(lo, hi) - mean) / sd) - a) / self.truncated_mass())
                    .clamp(0.0, 1.0)
            }
        }
    }

    /// The smallest and largest values it can take.
    pub fn support(&self) -> (f64, f64) {
        match *self {
            Distribution::Normal { .. } => (f64::NEG_INFINITY, f64::INFINITY),
            Distribution::LogNormal { .. } => (0.0, f64::INFINITY),
            Distribution::Uniform { lo, hi } | Distribution::TruncNormal { lo, hi, .. } => (lo, hi),
        }
    }

    /// The form it was given in.
    pub fn text(&self) -> String {
        use crate::case::values::number as n;
        match *self {
            Distribution::Normal { mean, sd } => format!("normal({}, {})", n(mean), n(sd)),
            Distribution::LogNormal { median, sigma } => {
                format!("lognormal({}, {})", n(median), n(sigma))
            }
            Distribution::Uniform { lo, hi } => format!("uniform({}, {})", n(lo), n(hi)),
            Distribution::TruncNormal { mean, sd, lo, hi } => {
                format!("truncnormal({}, {}, {}, {})", n(mean), n(sd), n(lo), n(hi))
            }
        }
    }
}

/// One uncertain key.
#[derive(Clone, Debug, PartialEq)]
pub struct Uncertain {
    /// The key.
    pub key: String,
    /// Its distribution.
    pub distribution: Distribution,
}

impl Uncertain {
    /// Parse `KEY=DISTRIBUTION` (the `--dist` option).
    pub fn parse(text: &str) -> Result<Uncertain, Error> {
        let (key, spec) = text.split_once('=').ok_or_else(|| {
            Error::usage(
                "dist",
                format!("`dist` {text}: expected KEY=normal(mean,sd) (or lognormal, uniform, truncnormal)"),
            )
        })?;
        Uncertain::new(key.trim(), spec)
    }

    /// A key and the text of its distribution, the key checked against the known keys.
    pub fn new(key: &str, spec: &str) -> Result<Uncertain, Error> {
        if crate::case::keys::describe(key).is_none() {
            return Err(crate::case::values::unknown(key));
        }
        Ok(Uncertain {
            key: key.to_string(),
            distribution: Distribution::parse(spec, key)?,
        })
    }
}

/// A correlation between two uncertain keys (of their normal scores).
#[derive(Clone, Debug, PartialEq)]
pub struct Correlation {
    /// The first key.
    pub first: String,
    /// The second key.
    pub second: String,
    /// The correlation coefficient, in (−1, 1).
    pub rho: f64,
}

impl Correlation {
    /// Parse `KEY1,KEY2=RHO` (the `--correlate` option).
    pub fn parse(text: &str) -> Result<Correlation, Error> {
        let bad = |reason: &str| Error::usage("correlate", format!("`correlate` {text}: {reason}"));
        let (pair, rho) = text
            .split_once('=')
            .ok_or_else(|| bad("expected KEY1,KEY2=RHO"))?;
        let (first, second) = pair
            .split_once(',')
            .ok_or_else(|| bad("expected KEY1,KEY2=RHO"))?;
        let rho: f64 = rho
            .trim()
            .parse()
            .map_err(|_| bad("RHO must be a number strictly between -1 and 1"))?;
        Correlation::new(first, second, rho)
            .map_err(|_| bad("RHO must be a number strictly between -1 and 1"))
    }

    /// A correlation of two keys' normal scores, refused unless strictly between −1 and 1.
    pub fn new(first: &str, second: &str, rho: f64) -> Result<Correlation, Error> {
        if rho.is_nan() || rho.abs() >= 1.0 {
            return Err(Error::usage(
                "correlate",
                format!("`correlate` {first},{second}={rho}: RHO must be a number strictly between -1 and 1"),
            ));
        }
        Ok(Correlation {
            first: first.trim().to_string(),
            second: second.trim().to_string(),
            rho,
        })
    }
}

/// How the keys of each case are drawn.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// The uncertain keys, in the order of the normal scores.
    pub keys: Vec<Uncertain>,
    /// The correlations as given.
    pub correlations: Vec<Correlation>,
    /// The lower Cholesky factor of the correlation matrix (row-major).
    factor: Vec<Vec<f64>>,
    /// The random seed.
    pub seed: u64,
}

impl Sampler {
    /// A sampler over `keys` with `correlations`, refusing a key given twice, a correlation
    /// naming a key without a distribution, and a correlation matrix that is not positive
    /// definite.
    pub fn new(
        keys: Vec<Uncertain>,
        correlations: Vec<Correlation>,
        seed: u64,
    ) -> Result<Sampler, Error> {
        if keys.is_empty() {
            return Err(Error::usage(
                "dist",
                "give at least one uncertain key: `dist` KEY=normal(mean,sd)",
            ));
        }
        for (i, k) in keys.iter().enumerate() {
            if keys[..i].iter().any(|o| o.key == k.key) {
                return Err(Error::usage(
                    "dist",
                    format!("`dist` {} is given twice", k.key),
                ));
            }
        }
        let n = keys.len();
        let index = |key: &str| {
            keys.iter().position(|k| k.key == key).ok_or_else(|| {
                Error::usage(
                    "correlate",
                    format!("`correlate` names {key}, which has no `dist`"),
                )
            })
        };
        let mut r = nalgebra::DMatrix::<f64>::identity(n, n);
        for c in &correlations {
            let (i, j) = (index(&c.first)?, index(&c.second)?);
            if i == j {
                return Err(Error::usage(
                    "correlate",
                    format!(
                        "`correlate` {0},{0}: a key is fully correlated with itself",
                        c.first
                    ),
                ));
            }
            r[(i, j)] = c.rho;
            r[(j, i)] = c.rho;
        }
        let chol = nalgebra::Cholesky::new(r).ok_or_else(|| {
            Error::usage(
                "correlate",
                "the correlations are not consistent (the correlation matrix is not positive definite)",
            )
        })?;
        let l = chol.l();
        let factor = (0..n)
            .map(|i| (0..n).map(|j| l[(i, j)]).collect())
            .collect();
        Ok(Sampler {
            keys,
            correlations,
            factor,
            seed,
        })
    }

    /// The number of uncertain keys.
    pub fn dimension(&self) -> usize {
        self.keys.len()
    }

    /// The independent standard normal scores e of case `index`, from its own stream.
    pub fn scores(&self, index: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index);
        (0..self.dimension())
            .map(|_| {
                // A uniform in the open interval (0, 1), 53 bits.
                let u = ((rng.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
                normal_quantile(u)
            })
            .collect()
    }

    /// The keys' values at independent scores e.
    pub fn values(&self, e: &[f64]) -> Vec<f64> {
        self.keys
            .iter()
            .enumerate()
            .map(|(i, k)| {
                let z: f64 = (0..=i).map(|j| self.factor[i][j] * e[j]).sum();
                k.distribution.from_normal(z)
            })
            .collect()
    }
}

/// Read a distributions file: a `[distributions]` table of `key = "lognormal(2e7, 0.5)"` and an
/// optional `[correlations]` table of `"key1,key2" = rho`. `file` names it in messages.
pub fn from_toml(text: &str, file: &str) -> Result<(Vec<Uncertain>, Vec<Correlation>), Error> {
    let toml_error = |line: Option<usize>, reason: String| Error::Toml {
        file: file.to_string(),
        line,
        reason,
    };
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
        toml_error(line, e.message().to_string())
    })?;
    let (mut keys, mut correlations) = (vec![], vec![]);
    for (name, value) in &table {
        let Some(entries) = value.as_table() else {
            return Err(toml_error(
                None,
                format!("`{name}` must be a table: [distributions] or [correlations]"),
            ));
        };
        match name.as_str() {
            "distributions" => {
                for (key, spec) in entries {
                    let spec = spec.as_str().ok_or_else(|| Error::Parameter {
                        key: key.clone(),
                        reason: format!(
                            "in {file}: a distribution is a string, e.g. \"normal(1, 0.05)\""
                        ),
                    })?;
                    keys.push(Uncertain::new(key, spec)?);
                }
            }
            "correlations" => {
                for (pair, rho) in entries {
                    let rho = rho
                        .as_float()
                        .or_else(|| rho.as_integer().map(|i| i as f64))
                        .ok_or_else(|| {
                            toml_error(None, format!("correlation \"{pair}\" must be a number"))
                        })?;
                    let (first, second) = pair.split_once(',').ok_or_else(|| {
                        toml_error(
                            None,
                            format!("correlation \"{pair}\": expected \"key1,key2\""),
                        )
                    })?;
                    correlations.push(Correlation::new(first, second, rho)?);
                }
            }
            other => {
                return Err(toml_error(
                    None,
                    format!("unknown table [{other}]; known: [distributions], [correlations]"),
                ))
            }
        }
    }
    Ok((keys, correlations))
}
