//! `solver-core`: the `#![no_std]` runtime that every generated trajectory
//! optimizer links.
//!
//! * [`conic`]: a primal-dual interior-point method for quadratic-objective
//!   second-order cone programs whose KKT sparsity pattern is fixed ahead of
//!   time (computed by the generator, handed over as slices).
//! * [`discretize`]: exact multiple-shooting discretization (RK4 over the
//!   state, transition and control matrices together, FOH or ZOH).
//! * [`scvx`]: the penalized-trust-region successive convexification loop
//!   over a static subproblem layout, solving each subproblem with
//!   [`conic`].
//! * [`polynomial`]: minimum-snap / minimum-jerk piecewise polynomials
//!   (closed form, corridor QP, time allocation) and the quadrotor's
//!   differential-flatness map.
//! * [`lqip`]: a Riccati-based interior-point method for box-constrained
//!   linear-quadratic optimal control (linear MPC), sizes fixed by const
//!   generics.
//! * [`float`]: the scalar abstraction (`f64` or `f32`, elementary functions
//!   from `libm`).
//!
//! No heap, no panics on any input, every loop bounded by a setting.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
// `!(a > b)` is deliberate throughout: it is also true when `a` is NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod conic;
pub mod discretize;
pub mod float;
pub mod lqip;
pub mod polynomial;
pub mod scvx;

pub use float::Float;
