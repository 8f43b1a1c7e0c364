//! Conic problems in standard form: the owned problem type and its JSON
//! format, the static KKT structure analysis, a heap-backed host solver over
//! the same `solver-core` runtime, and the emitter of fixed-pattern crates.

mod problem;

pub use problem::{Csc, SocpProblem};

pub mod cli;
