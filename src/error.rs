//! The errors the library reports, each naming what was wrong and where, with a kind and
//! the key at fault so that the command line can print them as JSON too.

use thiserror::Error;

/// Why an integration could not go on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Failure {
    /// The step size fell below what floating point can resolve.
    StepSizeUnderflow,
    /// More steps than the limit.
    TooManySteps,
    /// The state or its derivative became non-finite.
    NonFinite,
    /// The mass matrix stopped being positive definite.
    SingularMassMatrix,
    /// The support contacts changed more often than the limit (chattering).
    TooManyContactChanges,
    /// Events kept changing the mode at one instant without the launch moving on.
    Stalled,
}

/// Everything that can go wrong between a launcher file and a result.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter is unknown, missing, malformed or out of its range.
    #[error("parameter `{key}`: {reason}")]
    Parameter {
        /// The key.
        key: String,
        /// Why it was refused.
        reason: String,
    },
    /// A launcher file is not valid TOML.
    #[error("{file}{}: not valid TOML: {reason}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Toml {
        /// The file.
        file: String,
        /// The 1-based line of the error, when known.
        line: Option<usize>,
        /// What the parser said.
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
    /// A file or folder could not be read or written.
    #[error("{path}: {reason}")]
    File {
        /// The file.
        path: String,
        /// What happened.
        reason: String,
    },
    /// The resting state is outside what the model can describe (or there is none).
    #[error("{reason}")]
    Implausible {
        /// What is wrong.
        reason: String,
        /// The parameters that move it most.
        keys: Vec<String>,
    },
    /// The integration could not go on.
    #[error("integration stopped at t = {time:.9} s{}: {reason}", step.map(|h| format!(" (step {h:.3e} s)")).unwrap_or_default())]
    Integration {
        /// Why.
        failure: Failure,
        /// The time reached [s].
        time: f64,
        /// The last step size [s], when there was one.
        step: Option<f64>,
        /// What happened, in words.
        reason: String,
    },
    /// The rocket did not leave the ramp: held too long or stalled on it.
    #[error("{reason}")]
    NoExit {
        /// What happened, in words.
        reason: String,
    },
    /// A study whose every case failed: it has no result.
    #[error("{reason}")]
    NothingRan {
        /// How many cases, and why they failed.
        reason: String,
    },
    /// A value given on the command line cannot be read at all (`--set KEY` without a value,
    /// a verdict `--strict` does not know): a malformed command line, exit code 2.
    #[error("{message}")]
    Malformed {
        /// The option at fault.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A command-line argument or option does not apply (a model that cannot do what the
    /// command asks, options that contradict each other or an earlier run).
    #[error("{message}")]
    Usage {
        /// The option at fault, when there is one.
        key: Option<String>,
        /// What is wrong.
        message: String,
    },
}

impl Error {
    /// A usage error naming an option.
    pub fn usage(key: &str, message: impl Into<String>) -> Error {
        Error::Usage {
            key: Some(key.to_string()),
            message: message.into(),
        }
    }

    /// A malformed command-line value naming its option (exit code 2).
    pub fn malformed(key: &str, message: impl Into<String>) -> Error {
        Error::Malformed {
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// The kind, for scripts.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Parameter { .. } => "parameter",
            Error::Toml { .. } => "toml",
            Error::ThrustTable { .. } => "thrust_table",
            Error::File { .. } => "file",
            Error::Implausible { .. } => "implausible",
            Error::Integration { .. } => "integration",
            Error::NoExit { .. } => "no_exit",
            Error::NothingRan { .. } => "nothing_ran",
            Error::Usage { .. } | Error::Malformed { .. } => "usage",
        }
    }

    /// The key or option at fault, if one is.
    pub fn key(&self) -> Option<String> {
        match self {
            Error::Parameter { key, .. } => Some(key.clone()),
            Error::Implausible { keys, .. } => keys.first().cloned(),
            Error::Usage { key, .. } => key.clone(),
            Error::Malformed { key, .. } => Some(key.clone()),
            Error::Toml { file, .. } => Some(file.clone()),
            _ => None,
        }
    }

    /// The error as a JSON object: {kind, message, key}.
    pub fn to_json(&self) -> serde_json::Value {
        let mut v = serde_json::json!({
            "kind": self.kind(),
            "message": self.to_string(),
            "key": self.key(),
        });
        if let Error::Integration {
            failure,
            time,
            step,
            ..
        } = self
        {
            v["failure"] = serde_json::json!(failure);
            v["time_s"] = serde_json::json!(time);
            v["step_s"] = serde_json::json!(step);
        }
        if let Error::Implausible { keys, .. } = self {
            v["keys"] = serde_json::json!(keys);
        }
        v
    }
}
