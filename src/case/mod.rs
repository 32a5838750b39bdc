//! What to simulate: the user's values (a launcher file, `KEY=VALUE` overrides), the thrust
//! (the paper's fits or a measured table), resolved for one model. Nothing here reads files:
//! the command line reads them and passes their text.

pub mod geometry;
pub mod keys;
pub mod thrust;
pub mod values;

use crate::error::Error;
use crate::model::registry;
use crate::model::ModelInfo;
pub use thrust::Thrust;
pub use values::{Resolved, Values};

/// A launch case before a model is chosen.
#[derive(Clone, Debug, Default)]
pub struct Case {
    /// What the user set.
    pub values: Values,
    /// A measured thrust table, replacing the paper's fits.
    pub thrust_table: Option<Thrust>,
}

/// A case resolved for one model: its parameters and its thrust.
#[derive(Clone, Debug)]
pub struct ModelCase {
    /// Every parameter of the model and the case keys.
    pub resolved: Resolved,
    /// The thrust history (before `thrust_scale`).
    pub thrust: Thrust,
}

impl Case {
    /// The reference launcher with the paper's fit for its engines.
    pub fn reference() -> Case {
        Case::default()
    }

    /// A case from the text of a launcher file (named `file` in messages), overrides and a
    /// thrust table's text.
    pub fn from_texts(
        config: Option<(&str, &str)>,
        sets: &[String],
        thrust_table: Option<&str>,
    ) -> Result<Case, Error> {
        let mut values = match config {
            Some((text, file)) => Values::from_toml(text, file)?,
            None => Values::new(),
        };
        for s in sets {
            values.apply(s)?;
        }
        let thrust_table = thrust_table.map(Thrust::from_csv).transpose()?;
        Ok(Case {
            values,
            thrust_table,
        })
    }

    /// The same case with one key changed.
    pub fn with(&self, key: &str, value: f64) -> Result<Case, Error> {
        Ok(Case {
            values: self.values.with(key, value)?,
            thrust_table: self.thrust_table.clone(),
        })
    }

    /// Resolve for a model: every parameter, validated, and the thrust.
    pub fn for_model(&self, model: &'static ModelInfo) -> Result<ModelCase, Error> {
        let derive = registry::derived_defaults(model.name)?;
        let resolved = self
            .values
            .resolve(model, derive, self.thrust_table.is_some())?;
        let thrust = match &self.thrust_table {
            Some(t) => t.clone(),
            None => Thrust::paper_fit(resolved.engines as u32)?,
        };
        Ok(ModelCase { resolved, thrust })
    }
}
