//! `trajgen generate | check | new` subcommands.

use super::emit::{self, Real};
use clap::Subcommand;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Subcommands for trajectory-optimization problem files.
#[derive(Subcommand, Debug)]
pub enum ProblemCommand {
    /// Generate a standalone `#![no_std]` model crate from a problem file.
    Generate {
        /// Problem file (`.traj`).
        file: PathBuf,
        /// Output crate directory (created or overwritten).
        #[arg(long)]
        out: PathBuf,
        /// Emit `pub type Real = f32;` (overrides the `scalar` setting).
        #[arg(long)]
        f32: bool,
    },
    /// Parse and check a problem file; print its sizes and layout.
    Check {
        /// Problem file (`.traj`).
        file: PathBuf,
    },
    /// Print a new problem file skeleton named NAME to standard output.
    New {
        /// Problem name (a Rust identifier).
        name: String,
    },
}

/// Runs one subcommand; returns the process exit code (0 success, 2 bad input).
pub fn run(cmd: ProblemCommand) -> ExitCode {
    match cmd {
        ProblemCommand::Generate { file, out, f32 } => {
            let real = if f32 { Real::F32 } else { Real::F64 };
            match generate(&file, &out, real) {
                Ok(()) => ExitCode::SUCCESS,
                Err(msg) => {
                    eprint!("{msg}");
                    ExitCode::from(2)
                }
            }
        }
        ProblemCommand::Check { file } => match super::parse_file(&file) {
            Ok(spec) => {
                let model = super::lower::lower(&spec);
                print!("{}", summary(&model));
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprint!("{e}");
                ExitCode::from(2)
            }
        },
        ProblemCommand::New { name } => {
            if syn::parse_str::<syn::Ident>(&name).is_err() {
                eprintln!("error: `{name}` is not a valid identifier");
                return ExitCode::from(2);
            }
            print!("{}", skeleton(&name));
            ExitCode::SUCCESS
        }
    }
}

/// Parses `file` and writes the generated crate into `out`; `Real::F32`
/// forces single precision, otherwise the problem's `scalar` setting decides.
///
/// # Errors
/// The rendered diagnostics, or an I/O error message.
pub fn generate(file: &Path, out: &Path, real: Real) -> Result<(), String> {
    let spec = super::parse_file(file).map_err(|e| e.to_string())?;
    let model = super::lower::lower(&spec);
    let real = if real == Real::F32 {
        Real::F32
    } else {
        emit::scalar_of(&model)
    };
    let source = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    for (rel, text) in emit::crate_files(&model, real, &source) {
        let path = out.join(&rel);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}\n", dir.display()))?;
        }
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}\n", path.display()))?;
    }
    Ok(())
}

/// Human-readable sizes, layout, constraint classes and operation counts.
pub fn summary(model: &super::lower::Model) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "problem {}: {} states, {} controls, {} nodes, {} parameters",
        model.name,
        model.nx,
        model.nu,
        model.settings.nodes,
        model.params.len()
    );
    for b in &model.states {
        let _ = writeln!(
            s,
            "  state   {:<16} {}..{}",
            b.name,
            b.offset,
            b.offset + b.len
        );
    }
    for b in &model.controls {
        let _ = writeln!(
            s,
            "  control {:<16} {}..{}",
            b.name,
            b.offset,
            b.offset + b.len
        );
    }
    for c in &model.constraints {
        let nodes = match &c.place {
            super::spec::Place::Nodes(l) => l.len(),
            super::spec::Place::Ctcs(_) => 0,
        };
        let _ = writeln!(
            s,
            "  constraint {:<12} {:?} {:?}, {} rows, {} placements",
            c.name,
            c.class,
            c.form,
            c.map.len(),
            nodes
        );
    }
    let ops = emit::dynamics_op_counts(model);
    let _ = writeln!(
        s,
        "  f + df/dx + df/du: {} operations as trees, {} after CSE",
        ops.before_cse, ops.after_cse
    );
    s
}

/// A new problem file named `name`: a double integrator to scaffold from.
pub fn skeleton(name: &str) -> String {
    format!(
        "problem {name};

// Minimum-time double integrator: from rest at the origin to (1, 1) with
// |a| <= 1 per axis and a free final velocity; the optimum is sqrt(2) s.
settings {{
    nodes: 20,
    discretization: foh,
    cost_weight: 0.5,
}}

state p: [2] {{
    bounds: -10 ..= 10,
    initial: [0, 0],
    final: [1, 1],
}}
state v: [2] {{
    initial: 0,
    final: free,
}}
control a: [2] {{
    bounds: -1 ..= 1,
    guess: 0,
}}

time {{
    final: minimize,
    bounds: 0.1 ..= 10,
    guess: 5,
}}

dynamics {{
    d/dt p = v;
    d/dt v = a;
}}
"
    )
}
