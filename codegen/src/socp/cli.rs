//! `trajgen socp ...` subcommands.
//!
//! Exit codes: 0 when the solve ends `Solved` or `AlmostSolved` (or the crate
//! was written), 1 for any other solver status, 2 for bad input (unreadable
//! or malformed file, bad arguments), with the message on stderr naming the
//! file and the field.

use super::emit::{
    EmitOptions, GeneratedCrate, Scalar, conic_crates_in, emit_crate, relative_path, write_crate,
};
use super::error::SocpError;
use super::host::HostSolver;
use super::problem::SocpProblem;
use clap::Subcommand;
use solver_core::conic::{Info, IterationRecord};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Subcommands for conic problems in standard form.
#[derive(Subcommand, Debug)]
pub enum SocpCommand {
    /// Solve a conic problem file with the solver-core runtime.
    Solve {
        /// Problem file (JSON, conic standard form).
        #[arg(long)]
        input: PathBuf,
        /// Print one JSON object instead of a text report.
        #[arg(long)]
        json: bool,
        /// Solve this many times and report the median solve time.
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
        repeat: u32,
        /// Print the per-iteration table (text mode only).
        #[arg(long)]
        verbose: bool,
    },
    /// Generate a standalone no_std solver crate for the file's sparsity,
    /// with the file's values as default data.
    Generate {
        /// Problem file (JSON, conic standard form).
        #[arg(long)]
        input: PathBuf,
        /// Directory of the crate to write (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// Crate name (default: the input file's stem).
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
    /// Regenerate every conic crate under a directory (each `DIR/*/` whose
    /// `src/lib.rs` header says `trajgen socp generate`) from
    /// `DIR/problems/<input>`, or with `--check` only report the crates whose
    /// files differ (exit code 1).
    Regenerate {
        /// Directory holding the generated crates and `problems/`.
        #[arg(long, default_value = "generated")]
        dir: PathBuf,
        /// Compare instead of writing.
        #[arg(long)]
        check: bool,
    },
}

/// Runs one subcommand; returns the process exit code.
pub fn run(cmd: SocpCommand) -> ExitCode {
    match cmd {
        SocpCommand::Solve {
            input,
            json,
            repeat,
            verbose,
        } => solve(&input, json, repeat as usize, verbose),
        SocpCommand::Generate {
            input,
            out,
            name,
            scalar,
            solver_core_path,
        } => generate(&input, &out, name, scalar, solver_core_path),
        SocpCommand::Regenerate { dir, check } => regenerate(&dir, check),
    }
}

fn bad_input(path: &Path, e: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {}: {e}", path.display());
    ExitCode::from(2)
}

/// Reads and checks a problem file.
///
/// # Errors
/// A message naming the file and, for a malformed file, the field.
pub fn read_problem(path: &Path) -> Result<SocpProblem, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    SocpProblem::from_json_str(&text).map_err(|e: SocpError| format!("{}: {e}", path.display()))
}

fn solve(input: &Path, json: bool, repeat: usize, verbose: bool) -> ExitCode {
    let problem = match read_problem(input) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let setup_start = Instant::now();
    let mut solver = match HostSolver::new(problem) {
        Ok(s) => s,
        Err(e) => return bad_input(input, e),
    };
    let setup_time = setup_start.elapsed().as_secs_f64();

    let mut records: Vec<IterationRecord<f64>> = Vec::new();
    let mut times = Vec::with_capacity(repeat);
    let mut info: Option<Info<f64>> = None;
    for k in 0..repeat {
        let start = Instant::now();
        let i = if verbose && k == 0 {
            solver.solve_with(&mut |r: &IterationRecord<f64>| records.push(*r))
        } else {
            solver.solve()
        };
        times.push(start.elapsed().as_secs_f64());
        info.get_or_insert(i);
    }
    times.sort_by(f64::total_cmp);
    let median = match times.len() {
        0 => 0.0,
        k if k % 2 == 1 => times[k / 2],
        k => 0.5 * (times[k / 2 - 1] + times[k / 2]),
    };
    let Some(info) = info else {
        return ExitCode::from(2);
    };
    let dims = solver.analysis().dims();
    if json {
        let report = serde_json::json!({
            "status": info.status.as_str(),
            "objective": info.objective,
            "dual_objective": info.dual_objective,
            "iterations": info.iterations,
            "res_primal": info.res_primal,
            "res_dual": info.res_dual,
            "gap_abs": info.gap_abs,
            "gap_rel": info.gap_rel,
            "x": solver.x(),
            "y": solver.y(),
            "z": solver.z(),
            "s": solver.s(),
            "solve_time_s": median,
            "repeat": repeat,
            "setup_time_s": setup_time,
            "kkt_dim": dims.kkt_dim(),
            "nnz_kkt": dims.nnz_kkt,
            "nnz_l": dims.nnz_l,
        });
        println!("{report}");
    } else {
        if verbose {
            println!(
                "{:>4} {:>14} {:>14} {:>10} {:>10} {:>10} {:>10} {:>8}",
                "iter", "primal obj", "dual obj", "gap", "res prim", "res dual", "mu", "step"
            );
            for r in &records {
                println!(
                    "{:>4} {:>14.6e} {:>14.6e} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e} {:>8.4}",
                    r.iteration,
                    r.primal_objective,
                    r.dual_objective,
                    r.gap_abs,
                    r.res_primal,
                    r.res_dual,
                    r.mu,
                    r.step
                );
            }
        }
        println!("problem     {}", input.display());
        println!(
            "size        n = {}, p = {}, m = {} (l = {}, {} cones), KKT dim {}, nnz(KKT) {}, nnz(L) {}",
            dims.n,
            dims.p,
            dims.m,
            dims.l,
            dims.num_soc,
            dims.kkt_dim(),
            dims.nnz_kkt,
            dims.nnz_l
        );
        println!(
            "factor      {} multiply-adds per L D L' factorization",
            solver.analysis().factor_multiply_adds()
        );
        println!("status      {}", info.status.as_str());
        println!("objective   {:.12e}", info.objective);
        println!("dual obj    {:.12e}", info.dual_objective);
        println!("iterations  {}", info.iterations);
        println!(
            "residuals   primal {:.3e}, dual {:.3e}, gap abs {:.3e}, gap rel {:.3e}",
            info.res_primal, info.res_dual, info.gap_abs, info.gap_rel
        );
        println!(
            "solve time  {:.3} ms (median of {repeat}), setup {:.3} ms",
            median * 1e3,
            setup_time * 1e3
        );
    }
    if info.status.is_solved() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// A crate name from a file stem: lowercase ASCII letters, digits and `_`.
fn crate_name_from(path: &Path) -> String {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut name: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        name.insert_str(0, "conic_");
    }
    name
}

fn default_solver_core_path(out: &Path) -> Result<String, String> {
    let core = Path::new(env!("CARGO_MANIFEST_DIR")).join("../solver-core");
    relative_path(out, &core)
        .map_err(|e| format!("{e} (give the dependency path with --solver-core-path)"))
}

fn regenerate(dir: &Path, check: bool) -> ExitCode {
    let crates = match conic_crates_in(dir) {
        Ok(c) => c,
        Err(e) => return bad_input(dir, e),
    };
    let mut stale = 0usize;
    for GeneratedCrate { path, options } in &crates {
        let input = dir.join("problems").join(&options.input_name);
        let problem = match read_problem(&input) {
            Ok(p) => p,
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        };
        let mut options = options.clone();
        options.solver_core_path = match default_solver_core_path(path) {
            Ok(p) => p,
            Err(e) => return bad_input(path, e),
        };
        let files = match emit_crate(&problem, &options) {
            Ok(f) => f,
            Err(e) => return bad_input(&input, e),
        };
        let differs = files.iter().any(|f| {
            std::fs::read(path.join(&f.path)).ok().as_deref() != Some(f.contents.as_bytes())
        });
        if differs {
            stale += 1;
        }
        if check {
            let state = if differs { "differs" } else { "up to date" };
            println!("{}: {state}", path.display());
        } else if differs {
            if let Err(e) = write_crate(path, &files) {
                eprintln!("error: {}: cannot write the crate: {e}", path.display());
                return ExitCode::from(2);
            }
            println!("{}: regenerated", path.display());
        } else {
            println!("{}: up to date", path.display());
        }
    }
    if crates.is_empty() {
        eprintln!("no conic crates found under {}", dir.display());
    }
    if check && stale > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

fn generate(
    input: &Path,
    out: &Path,
    name: Option<String>,
    scalar: Scalar,
    solver_core_path: Option<String>,
) -> ExitCode {
    let problem = match read_problem(input) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let name = name.unwrap_or_else(|| crate_name_from(input));
    let solver_core_path = match solver_core_path {
        Some(p) => p,
        None => match default_solver_core_path(out) {
            Ok(p) => p,
            Err(e) => return bad_input(out, e),
        },
    };
    let input_name = input
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let options = EmitOptions {
        name,
        scalar,
        input_name,
        solver_core_path,
    };
    let files = match emit_crate(&problem, &options) {
        Ok(f) => f,
        Err(e) => return bad_input(input, e),
    };
    if let Err(e) = write_crate(out, &files) {
        eprintln!("error: {}: cannot write the crate: {e}", out.display());
        return ExitCode::from(2);
    }
    eprintln!(
        "wrote crate `{}` ({} files) to {}",
        options.name,
        files.len(),
        out.display()
    );
    ExitCode::SUCCESS
}
