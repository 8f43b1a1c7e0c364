//! `trajgen mpc ...` subcommands.
//!
//! Exit codes: 0 when the crate was written, 2 for bad input (unreadable or
//! malformed file, bad arguments), with the message on stderr naming the
//! file and the field.

use super::{MpcProblem, emit_crate};
use crate::socp::{Scalar, relative_path, write_crate};
use clap::Subcommand;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Subcommands for linear MPC problems.
#[derive(Subcommand, Debug)]
pub enum MpcCommand {
    /// Generate a standalone no_std crate solving the file's MPC problem
    /// with the stage-wise Riccati interior-point method.
    Generate {
        /// Problem file (JSON, see `codegen::mpc`).
        #[arg(long)]
        input: PathBuf,
        /// Directory of the crate to write (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// Crate name (default: the file's `name`).
        #[arg(long)]
        name: Option<String>,
        /// Scalar type of the generated crate.
        #[arg(long, value_enum, default_value_t = Scalar::F64)]
        scalar: Scalar,
        /// Path of `solver-core` written in the crate's `Cargo.toml`
        /// (default: computed relative to `--out`).
        #[arg(long)]
        solver_core_path: Option<String>,
    },
}

/// Runs one subcommand; returns the process exit code.
pub fn run(cmd: MpcCommand) -> ExitCode {
    match cmd {
        MpcCommand::Generate {
            input,
            out,
            name,
            scalar,
            solver_core_path,
        } => match generate(&input, &out, name, scalar, solver_core_path) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        },
    }
}

/// Reads and checks a problem file.
///
/// # Errors
/// A message naming the file and, for a malformed file, the field.
pub fn read_problem(path: &Path) -> Result<MpcProblem, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    MpcProblem::from_json_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes the crate for `input` into `out`.
///
/// # Errors
/// A message for an unreadable or malformed file or an unwritable
/// directory.
pub fn generate(
    input: &Path,
    out: &Path,
    name: Option<String>,
    scalar: Scalar,
    solver_core_path: Option<String>,
) -> Result<(), String> {
    let mut problem = read_problem(input)?;
    if let Some(name) = name {
        problem.name = name;
    }
    let core = match solver_core_path {
        Some(p) => p,
        None => {
            let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("../solver-core");
            relative_path(out, &here)?
        }
    };
    let file_name = input
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let files = emit_crate(&problem, &file_name, scalar, &core);
    write_crate(out, &files).map_err(|e| format!("{}: cannot write: {e}", out.display()))
}
