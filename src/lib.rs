//! Dynamic stability analysis of rocket launchers.
//!
//! The equations of motion are derived symbolically at build time (`derive/`, with symbolica)
//! and compiled here from the checked-in `generated/` code; this crate never runs symbolica.
//! The layers, from the inside out:
//!
//! - [`model`]: the interface every generated model implements, and the registry;
//! - [`numerics`]: state vectors, the Runge–Kutta integrator, events, linear algebra;
//! - [`case`]: what to simulate: the user's values resolved for a model, the thrust;
//! - [`launch`]: one launch with its events, summary and verdicts;
//! - [`studies`]: sweeps, the paper's studies and report, model comparison;
//! - [`output`]: text, CSV, JSON and plots (the command line is `src/main.rs`).

// Units are written in brackets, [m], [N/m]: they are not links.
#![allow(rustdoc::broken_intra_doc_links)]
// Index loops read like the formulas they implement (M_ij, K_ij, a Butcher tableau's a_ij);
// the state types of generic models are spelled out where they are used.
#![allow(
    clippy::needless_range_loop,
    clippy::type_complexity,
    clippy::too_many_arguments
)]

pub mod case;
pub mod error;
pub mod launch;
pub mod model;
pub mod numerics;
pub mod output;
pub mod studies;

pub use case::{Case, Thrust};
pub use error::Error;
pub use launch::{simulate, AfterLiftOff, ContactModel, Launch, Settings};
