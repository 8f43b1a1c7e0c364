//! Host-side verification harness: reference solvers built on Clarabel,
//! problem families, and helpers shared by the test suites and benchmarks.

pub mod campaign;
pub mod clarabel_ref;
pub mod compare;
pub mod conic_checks;
pub mod families;
pub mod flat_guess;
pub mod interp_dual;
pub mod mpc;
pub mod plots;
pub mod reference;
pub mod registry;
pub mod robust;
pub mod scvx_check;
pub mod tool;
