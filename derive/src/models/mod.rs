//! The models this project derives. Each is one file; adding a model is adding a file and a
//! line to [`all`].

pub mod complete;
pub mod geometry;
pub mod one_dof;
pub mod paper;

use crate::model::Model;

/// Every model, by name.
pub fn all() -> Vec<(&'static str, fn() -> Result<Model, String>)> {
    vec![
        ("paper", paper::model),
        ("complete", complete::model),
        ("one_dof", one_dof::model),
    ]
}
