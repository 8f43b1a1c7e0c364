//! Conic problems in standard form: the owned problem type and its JSON
//! format, the static KKT structure analysis, a heap-backed host solver over
//! the same `solver-core` runtime, and the emitter of fixed-pattern crates.

mod analysis;
mod emit;
mod error;
mod host;
mod json;
mod problem;

pub use analysis::{
    AnalysisOptions, KktAnalysis, Ordering, analyze, analyze_with, analyze_with_options,
    elimination_tree, factor_pattern,
};
pub use emit::{
    CrateFile, EmitOptions, GENERATOR_VERSION, GeneratedCrate, Scalar, conic_crates_in, emit_crate,
    emit_lib, index_array, parse_header, relative_path, storage_bytes, structural_hash,
    write_crate,
};
pub use error::SocpError;
pub use host::HostSolver;
pub use problem::{Csc, SocpProblem};

pub mod cli;
