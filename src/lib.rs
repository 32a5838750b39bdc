//! Dynamic stability analysis of rocket launchers.
//!
//! The equations of motion are derived symbolically at build time (`derive/`, with symbolica)
//! and compiled here from the checked-in `generated/` code; this crate never runs symbolica.
//!
//! - [`parameters`]: the launcher, its TOML file and validation;
//! - [`thrust`]: the paper's thrust fits and measured tables;
//! - [`equations`]: the generated M(q) q̈ = f(q, q̇, t) of each model;
//! - [`equilibrium`]: the static state before ignition;
//! - [`integrator`]: Dormand–Prince 5(4) with dense output and event location;
//! - [`launch`]: one launch, hold, release, slide and exit;
//! - [`criteria`]: the stability criteria and the launch summary.

// Units are written in brackets, [m], [N/m]: they are not links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod case;
pub mod criteria;
pub mod equations;
pub mod equilibrium;
pub mod error;
pub mod integrator;
pub mod launch;
pub mod model_diff;
pub mod output;
pub mod parameters;
pub mod plots;
pub mod report;
pub mod spd;
pub mod studies;
pub mod thrust;

pub use case::Case;
pub use equations::{Equations, ModelKind};
pub use error::Error;
pub use launch::{simulate, AfterLiftOff, Launch, Settings};
pub use parameters::Launcher;
pub use thrust::Thrust;
