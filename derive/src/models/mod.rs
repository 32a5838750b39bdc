//! The models this project derives. Each is one file; adding a model is adding a file and a
//! line to [`all`].

pub mod complete;
pub mod geometry;
pub mod one_dof;
pub mod paper;

use crate::model::Model;

/// A model file's entry point.
pub type Statement = fn() -> Result<Model, String>;

/// Every model, by name.
pub fn all() -> Vec<(&'static str, Statement)> {
    vec![
        ("paper", paper::model),
        ("complete", complete::model),
        ("one_dof", one_dof::model),
    ]
}
