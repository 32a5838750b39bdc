//! The generated models and the interface they implement, in a crate of their own.
//!
//! [`model`] is the interface (what a model is, [`model::ModelInfo`], and its equations,
//! [`model::Model`]), std only; [`generated`] is every model emitted by `derive/` into
//! `generated/`, with the registry `MODELS` and `visit`. The runtime reaches both through its
//! own `model` module.

pub mod model;

/// The generated models (`generated/mod.rs`): `MODELS` and `visit`.
#[path = "../../generated/mod.rs"]
#[rustfmt::skip]
pub mod generated;

/// The models whose sources changed after they were generated, comma-separated (set by
/// `build.rs`, which also warns): they compile, but the runtime refuses them, so that no
/// result comes from equations that no longer match their source.
pub const STALE_MODELS: &str = env!("LAUNCHER_STALE_MODELS");
