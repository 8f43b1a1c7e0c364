//! Host-side verification harness: reference solvers built on Clarabel,
//! problem families, and helpers shared by the test suites and benchmarks.
