//! `trajgen`: the generator's command-line tool.
//!
//! Exit codes: 0 on success, 1 when a solve or verification does not succeed,
//! 2 on bad input (a malformed or inconsistent problem file, bad arguments).

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Embedded trajectory optimization with code generation.
#[derive(Parser, Debug)]
#[command(name = "trajgen", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Conic programs in standard form (JSON): solve or generate a crate.
    #[command(subcommand)]
    Socp(codegen::socp::cli::SocpCommand),
    #[command(flatten)]
    Problem(codegen::problem::cli::ProblemCommand),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Socp(cmd) => codegen::socp::cli::run(cmd),
        Command::Problem(cmd) => codegen::problem::cli::run(cmd),
    }
}
