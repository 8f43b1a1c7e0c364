//! Static-pattern primal-dual interior-point solver for
//!
//! ```text
//! minimize    1/2 x'Px + c'x
//! subject to  Ax  = b
//!             Gx <=_K h,   K = R_+^l x Q^{q_1} x ... x Q^{q_k}
//! ```
//!
//! `Q^q = { (t, v) in R x R^{q-1} : ||v||_2 <= t }` is the second-order cone;
//! the rows of `G` list the `l` nonnegative-orthant rows first, then each cone.
//!
//! The method is the homogeneous self-dual embedding with Nesterov-Todd
//! scaling and a Mehrotra predictor-corrector (the scheme of Clarabel), Ruiz
//! equilibration, and an `L D L'` factorization of the quasi-definite KKT
//! matrix
//!
//! ```text
//! [ P + eps I    A'          G'        ]
//! [ A           -eps I       0         ]
//! [ G            0          -W'W - eps ]
//! ```
//!
//! with static and dynamic regularization and iterative refinement. The
//! factorization walks a [`KktPattern`] computed once, ahead of time (by the
//! generator or by a host-side analysis); the runtime never allocates and
//! never inspects sparsity.
//!
//! Entry points: [`solve`], and [`solve_checked`] for a sequence of
//! problems over one structure checked once ([`CheckedStructure`]). All
//! memory is supplied by the caller: one float slice of
//! [`ConicDims::workspace_len`] entries and the output slices in
//! [`SolutionMut`].

mod cones;
mod equilibrate;
mod kkt;
mod ldl;
mod linalg;
mod pattern;
mod settings;
mod solver;

pub use pattern::{
    ConicDims, CscRef, KktPattern, MIN_BLOCKED_MULTIPLY_ADDS, NO_PARENT, PatternError, blocks_pay,
    factor_multiply_adds, fundamental_supernodes,
};
pub use settings::Settings;
pub use solver::{
    CheckedStructure, ConicObserver, Info, IterationRecord, NoObserver, Problem, SolutionMut,
    Status, solve, solve_checked,
};
