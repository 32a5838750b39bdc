//! The errors the library reports, each naming what was wrong and where.

use thiserror::Error;

/// Everything that can go wrong between a launcher file and a launch result.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter is unknown, missing, malformed or non-physical.
    #[error("parameter `{key}`: {reason}")]
    Parameter {
        /// The key.
        key: String,
        /// Why it was refused.
        reason: String,
    },
    /// A thrust table is malformed or non-physical.
    #[error("thrust table{}: {reason}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    ThrustTable {
        /// The 1-based line of the file, where one is at fault.
        line: Option<usize>,
        /// Why it was refused.
        reason: String,
    },
    /// A file could not be read or written.
    #[error("{path}: {reason}")]
    File {
        /// The file.
        path: String,
        /// What happened.
        reason: String,
    },
    /// The static equilibrium could not be found.
    #[error("static equilibrium: {0}")]
    Equilibrium(String),
    /// The integration could not go on.
    #[error("integration stopped at t = {time:.9} s: {reason}")]
    Integration {
        /// The time reached.
        time: f64,
        /// What happened.
        reason: String,
    },
    /// A command-line argument is malformed.
    #[error("{0}")]
    Usage(String),
}
