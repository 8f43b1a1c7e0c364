//! The dynamically sized reference SCvx solver and the lockstep comparison
//! of generated solvers against it.
//!
//! What is shared with the generated path and what is not:
//!
//! * shared: the parsed and checked [`Spec`](codegen::problem::spec::Spec)
//!   and its lowering ([`codegen::problem::lower`]: time dilation, CTCS
//!   integral states, running cost as a state), i.e. the definition of the
//!   problem both sides must solve; the constraint classes the checker
//!   assigned;
//! * independent: dynamics and Jacobians (the expression graph walked in an
//!   evaluation order computed once, [`tape`], with the interpreter's node
//!   arithmetic over multi-direction dual numbers, [`dual`], instead of the
//!   emitted symbolic derivatives),
//!   the integrators on the dense variational equations (adaptive
//!   Dormand-Prince 5(4) at relative tolerance 1e-10, close to the exact
//!   flow, and an own fixed-step RK4 with the generated crate's substeps,
//!   the same method implemented independently, which the lockstep
//!   comparison holds to rounding), the subproblem (its own column order, assembled as sparse
//!   triplets, solved by Clarabel instead of the static-pattern
//!   interior-point solver), the SCvx loop (written from the algorithm's
//!   statement, see [`solver`]).
//!
//! [`lockstep`] runs a generated solver, records what it computed at each
//! iteration, recomputes every quantity with the reference at the same
//! reference trajectory, and reports the first iteration and quantity that
//! differs beyond its tolerance.

pub mod dual;
pub mod integrate;
pub mod lockstep;
pub mod problem;
pub mod solver;
pub mod tape;

pub use problem::Problem;
pub use solver::{Solution, Status, Trajectory, solve};
