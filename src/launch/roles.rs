//! What a launch needs to find in a model, by the names the launcher models use: the rocket's
//! travel coordinate `xi2`, the inputs `thrust` and `sliding`, each support's compression
//! output `ground_compression_<s>` with its contact input `contact_<s>`, the tip outputs.
//! A model without some of them simulates what it can; the summary leaves the rest null.

use super::summary::AT_EXIT;
use crate::error::Error;
use crate::model::ModelInfo;

/// A support that can lose contact with the ground.
#[derive(Clone, Debug)]
pub struct Support {
    /// Its name, `A` or `D`.
    pub name: String,
    /// The output of its ground compression Δ.
    pub output: usize,
    /// The input that switches its spring and dashpot (1 in contact, 0 off the ground).
    pub input: Option<usize>,
}

/// The indices a launch uses.
#[derive(Clone, Debug)]
pub struct Roles {
    /// The rocket's travel along the ramp.
    pub travel: usize,
    /// The thrust input.
    pub thrust: usize,
    /// The sliding switch input.
    pub sliding: Option<usize>,
    /// The supports.
    pub supports: Vec<Support>,
    /// The ramp tip's deflection output η(l10).
    pub tip: Option<usize>,
    /// The direction of the ramp's tip output.
    pub tip_direction: Option<usize>,
    /// The tip deflection coordinate (ξ3), for the static state.
    pub tip_coordinate: Option<usize>,
    /// The output of each of `summary::AT_EXIT`, where the model has it.
    pub at_exit: Vec<Option<usize>>,
}

impl Roles {
    /// Find the roles in a model; a launch needs at least `xi2` and `thrust`.
    pub fn of(model: &ModelInfo) -> Result<Roles, Error> {
        let need = |what: &str, found: Option<usize>| {
            found.ok_or_else(|| {
                Error::usage(
                    "model",
                    format!(
                        "model {} cannot simulate a launch: it has no {what}",
                        model.name
                    ),
                )
            })
        };
        if model.observed.len() > super::loads::MAX_OBSERVED {
            return Err(Error::usage(
                "model",
                format!(
                    "model {} observes {} quantities; the runtime takes at most {} (loads::MAX_OBSERVED)",
                    model.name,
                    model.observed.len(),
                    super::loads::MAX_OBSERVED
                ),
            ));
        }
        let supports = model
            .outputs
            .iter()
            .enumerate()
            .filter_map(|(i, o)| {
                let name = o.key.strip_prefix("ground_compression_")?;
                Some(Support {
                    name: name.to_uppercase(),
                    output: i,
                    input: model.input(&format!("contact_{name}")),
                })
            })
            .collect();
        Ok(Roles {
            travel: need("rocket travel coordinate xi2", model.coordinate("xi2"))?,
            thrust: need("thrust input", model.input("thrust"))?,
            sliding: model.input("sliding"),
            supports,
            tip: model.output("tip_deflection"),
            tip_direction: model.output("tip_direction"),
            tip_coordinate: model.coordinate("xi3"),
            at_exit: AT_EXIT.iter().map(|a| model.output(a.output)).collect(),
        })
    }
}
