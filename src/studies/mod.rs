//! Studies over many launches: sweeps, the paper's studies and findings, model comparison,
//! modes, Monte Carlo over uncertain keys and design limits.

pub mod beam;
pub mod criteria;
pub mod diff;
pub mod distributions;
pub mod limit;
pub mod modes;
pub mod montecarlo;
pub mod paper;
pub mod salvo;
pub mod sweep;
