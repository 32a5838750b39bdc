//! Studies over many launches: sweeps, the paper's studies and findings, model comparison.

pub mod beam;
pub mod diff;
pub mod modes;
pub mod paper;
pub mod sweep;
