//! `codegen`: turns problem descriptions into standalone `#![no_std]` solver
//! crates.
//!
//! * [`socp`]: conic problems in standard form: the JSON reader, the static
//!   KKT structure analysis (fill-reducing ordering, elimination tree, factor
//!   pattern) and the emitter of a fixed-pattern conic solver crate.
#![forbid(unsafe_code)]

pub mod socp;
