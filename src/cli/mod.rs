//! The command line: arguments and commands.

pub mod args;
pub mod commands;
pub mod config;
pub mod fit;
pub mod flags;
pub mod fmu;
pub mod salvo;
pub mod uncertainty;
