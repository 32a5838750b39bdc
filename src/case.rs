//! A launch case: a validated launcher and its thrust, from a file, overrides and a table.

use std::path::Path;

use crate::error::Error;
use crate::output::read_file;
use crate::parameters::Launcher;
use crate::thrust::Thrust;

/// A launcher with the thrust that drives its rocket.
#[derive(Clone, Debug)]
pub struct Case {
    /// The launcher.
    pub launcher: Launcher,
    /// The thrust history.
    pub thrust: Thrust,
    /// Whether the thrust came from a table (then `engines` is not used).
    pub has_table: bool,
}

impl Case {
    /// The reference launcher with its 3-engine thrust.
    pub fn reference() -> Case {
        Case::build(Launcher::default(), None).expect("the reference launcher is valid")
    }

    /// Load: a launcher file (or the reference), then `KEY=VALUE` overrides, then a thrust table.
    pub fn load(
        config: Option<&Path>,
        sets: &[String],
        thrust_table: Option<&Path>,
    ) -> Result<Case, Error> {
        let mut launcher = match config {
            Some(path) => Launcher::from_toml(&read_file(path)?).map_err(|e| match e {
                Error::Parameter { key, reason } => Error::Parameter {
                    key,
                    reason: format!("{reason} (in {})", path.display()),
                },
                other => other,
            })?,
            None => Launcher::default(),
        };
        for s in sets {
            launcher.apply(s)?;
        }
        let table = match thrust_table {
            Some(path) => Some(Thrust::from_csv(&read_file(path)?).map_err(|e| match e {
                Error::ThrustTable { line, reason } => Error::ThrustTable {
                    line,
                    reason: format!("{reason} (in {})", path.display()),
                },
                other => other,
            })?),
            None => None,
        };
        Case::build(launcher, table)
    }

    /// Validate a launcher and pick its thrust: the table if given, else the paper's fit.
    pub fn build(launcher: Launcher, table: Option<Thrust>) -> Result<Case, Error> {
        let has_table = table.is_some();
        launcher.validate(has_table)?;
        let thrust = match table {
            Some(t) => t,
            None => Thrust::paper_fit(launcher.engines as u32)?,
        };
        Ok(Case {
            launcher,
            thrust,
            has_table,
        })
    }

    /// The same case with one key changed (re-validated; the fit follows `engines`).
    pub fn with(&self, key: &str, value: f64) -> Result<Case, Error> {
        let mut launcher = self.launcher.clone();
        launcher.set(key, value)?;
        let table = self.has_table.then(|| self.thrust.clone());
        Case::build(launcher, table)
    }
}
