//! `codegen`: turns problem descriptions into standalone `#![no_std]` solver
//! crates.
//!
//! * [`socp`]: conic problems in standard form: the JSON reader, the static
//!   KKT structure analysis (fill-reducing ordering, elimination tree, factor
//!   pattern), a heap-backed host solver and the emitter of a fixed-pattern
//!   conic solver crate.
//! * [`mpc`]: linear MPC problems (JSON) and the emitter of crates solving
//!   them with the stage-wise Riccati interior-point method.
//! * [`problem`]: the trajectory-optimization problem language, its symbolic
//!   engine (expression DAG, differentiation, common-subexpression
//!   elimination), an interpreter of the same DAG, and the emitter of the
//!   unrolled dynamics and Jacobians.
#![forbid(unsafe_code)]

pub mod format;
pub mod mpc;
pub mod problem;
pub mod scvx;
pub mod socp;
