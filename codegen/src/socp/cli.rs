//! `trajgen socp ...` subcommands.

use clap::Subcommand;
use std::process::ExitCode;

/// Subcommands for conic problems in standard form.
#[derive(Subcommand, Debug)]
pub enum SocpCommand {
    /// Solve a conic problem file with the solver-core runtime.
    Solve {
        /// Problem file (JSON, conic standard form).
        #[arg(long)]
        input: std::path::PathBuf,
    },
}

/// Runs one subcommand; returns the process exit code.
pub fn run(cmd: SocpCommand) -> ExitCode {
    let _ = cmd;
    ExitCode::from(2)
}
