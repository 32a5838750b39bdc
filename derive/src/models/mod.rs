//! The models this project derives. Each is one file; adding a model is adding a file and a
//! line to [`all`].

pub mod complete;
pub mod geometry;
pub mod one_dof;
pub mod paper;

use crate::model::Model;
use geometry::Layout;

/// A model file's entry point.
pub type Statement = Box<dyn Fn() -> Result<Model, String> + Send + Sync>;

/// Every model, in the order of the registry.
pub fn all() -> Vec<Statement> {
    let mut models: Vec<Statement> = vec![Box::new(paper::model)];
    // The complete model with 1 to 6 ramp shape functions, with and without the rocket.
    for rocket in [true, false] {
        for ramp_modes in 1..=6 {
            models.push(Box::new(move || {
                complete::model(Layout {
                    rocket,
                    ramp_modes,
                    rocket_symbols: true,
                })
            }));
        }
    }
    models.push(Box::new(one_dof::model));
    models
}
