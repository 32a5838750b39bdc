//! Studies over many launches: sweeps, the paper's studies and findings, model comparison,
//! modes, Monte Carlo over uncertain keys and design limits; the modes in a measured record and
//! the model fitted to one.

pub mod beam;
pub mod blocks;
pub mod criteria;
pub mod diff;
pub mod distributions;
pub mod firing_order;
pub mod fit;
pub mod identify;
pub mod limit;
pub mod modes;
pub mod montecarlo;
pub mod paper;
pub mod record;
pub mod salvo;
pub mod sweep;
pub mod verify;
