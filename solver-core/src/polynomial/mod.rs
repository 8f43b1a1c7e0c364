//! Minimum-derivative piecewise polynomials (minimum snap, minimum jerk)
//! and the differential-flatness map of the quadrotor.
//!
//! A trajectory of `SEGMENTS` polynomials of `COEFFS` coefficients (degree
//! `COEFFS - 1`) in `DIM` axes passes through `SEGMENTS + 1` waypoints and
//! minimizes `sum_i int_0^{T_i} |p^(r)(t)|^2 dt` with `r = COEFFS / 2`
//! (`COEFFS = 8`: minimum snap, `COEFFS = 6`: minimum jerk). Each segment
//! is stored in its normalized time `tau = t / T_i` in `[0, 1]`, so its
//! coefficients stay of the size of the waypoint data whatever the
//! duration; a derivative of order `j` in physical time is the normalized
//! one times `T_i^-j`.
//!
//! * [`basis`]: the normalized basis: the map `A` from coefficients to the
//!   endpoint derivatives, its inverse and the cost matrix `Q` of the
//!   squared `r`-th derivative.
//! * [`closed_form`]: the unconstrained optimum by the fixed/free split of
//!   the endpoint derivatives (Richter, Bry and Roy).
//! * [`qp`]: the same problem in coefficient form with sampled corridor
//!   boxes, solved by [`crate::conic`] with a KKT pattern built at run time.
//! * [`time_alloc`]: segment durations minimizing cost plus a time penalty.
//! * [`flatness`]: attitude, body rates, thrust and torques of a quadrotor
//!   from the flat outputs (position and yaw).
//!
//! No heap: sizes are const generics or caller slices; bad data gives a
//! [`PolyError`], never a panic.
//!
//! ```
//! use solver_core::polynomial::{
//!     Basis, ClosedFormWorkspace, PiecewisePolynomial, solve_closed_form,
//! };
//! // minimum snap through three waypoints in the plane, at rest at both ends
//! let basis = Basis::<f64, 8>::new()?;
//! let mut work = ClosedFormWorkspace::<f64, 2, 8, 2>::new();
//! let mut path = PiecewisePolynomial::new();
//! let waypoints = [[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]];
//! let rest = [[0.0; 2]; 3]; // velocity, acceleration, jerk
//! let cost = solve_closed_form(&basis, &[1.0, 2.0], &waypoints, &rest, &rest, &mut work, &mut path)?;
//! assert!(cost > 0.0);
//! let p = path.evaluate(1.0, 0)?; // at the middle waypoint
//! assert!((p[0] - 1.0).abs() < 1e-12 && (p[1] - 2.0).abs() < 1e-12);
//! # Ok::<(), solver_core::polynomial::PolyError>(())
//! ```

pub mod basis;
pub mod closed_form;
pub mod flatness;
pub mod qp;
pub mod time_alloc;

mod piecewise;

pub use basis::Basis;
pub use closed_form::{ClosedFormWorkspace, solve_closed_form};
pub use piecewise::PiecewisePolynomial;

/// What went wrong in a polynomial computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolyError {
    /// `COEFFS` is odd or smaller than 2, or a requested derivative order
    /// is not below `COEFFS`.
    Order,
    /// A slice has the wrong length (waypoints, boundary derivatives,
    /// buffers).
    Dimension,
    /// A duration is NaN, infinite, zero or negative.
    InvalidDuration,
    /// Waypoints, boundary derivatives, bounds or a time contain NaN or
    /// infinity.
    NonFinite,
    /// A linear system is singular or not positive definite.
    Singular,
    /// The collective thrust vanishes or the heading is undefined (the body
    /// z axis is parallel to the yaw direction).
    Singularity,
    /// The index buffer is too short; the value is the length needed (call
    /// again with at least that many entries).
    Storage(usize),
    /// The float buffer is too short; the value is the length needed.
    FloatStorage(usize),
    /// The conic solver did not return a solution.
    Conic(crate::conic::Status),
}
