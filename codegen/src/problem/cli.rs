//! `trajgen generate | check | new` subcommands.

use clap::Subcommand;
use std::process::ExitCode;

/// Subcommands for trajectory-optimization problem files.
#[derive(Subcommand, Debug)]
pub enum ProblemCommand {
    /// Parse a problem file and report its sizes and layout.
    Check {
        /// Problem file (`.traj`).
        file: std::path::PathBuf,
    },
}

/// Runs one subcommand; returns the process exit code.
pub fn run(cmd: ProblemCommand) -> ExitCode {
    let _ = cmd;
    ExitCode::from(2)
}
