//! The trajectory-optimization problem language and its symbolic engine.
pub mod cli;
