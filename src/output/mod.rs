//! Writing results, at the edge: the quantities table, text, CSV, JSON, figures, folders.

pub mod azimuth;
pub mod figures;
pub mod files;
pub mod fit;
pub mod fmu;
pub mod json;
pub mod modes;
pub mod montecarlo;
pub mod montecarlo_run;
pub mod plots;
pub mod polar;
pub mod quantities;
pub mod report;
pub mod resumable;
pub mod sensitivity;
pub mod tables;
pub mod text;
