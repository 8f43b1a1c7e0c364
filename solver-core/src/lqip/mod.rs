//! A stage-wise primal-dual interior-point method for box-constrained
//! linear-quadratic optimal control (linear MPC).
//!
//! ```text
//! minimize   sum_{k=1}^{H} 1/2 x_k'Q_k x_k + q_k'x_k + sum_{k=0}^{H-1} 1/2 u_k'R u_k + r_k'u_k
//! subject to x_{k+1} = A x_k + B u_k + c_k   (k = 0..H-1),   x_0 given,
//!            lx <= x_k <= ux  (k = 1..H),    lu <= u_k <= uu  (k = 0..H-1),
//! ```
//!
//! with `Q_k = Q` for `k < H` and `Q_H = Q_terminal`. `H = N - 1` is the
//! number of inputs of a horizon of `N` state knots. `A`, `B`, `Q`,
//! `Q_terminal`, `R` and the bounds are the [`Model`]; `x_0`, `q_k`, `r_k`
//! and `c_k` are the runtime data of [`Solver`]. A bound may be absent
//! (`None`): it then has no slack, no multiplier and no row.
//!
//! The method is Mehrotra's predictor-corrector on the slack form
//! `x + s_u = ux`, `x - s_l = lx`; each Newton step is an unconstrained
//! linear-quadratic problem in the step, with the barrier diagonal
//! `z_u / s_u + z_l / s_l` added to `Q_k` and `R`, solved by one backward
//! Riccati recursion (factor) and two backward/forward passes (predictor,
//! corrector). Once the complementarity is small, each iteration first
//! tries the polished point: the bounds the iterate marks active held as
//! equalities, the active set corrected by a few Newton steps (a
//! primal-dual active-set iteration whose input bounds are predicted from
//! the factor by the stages' box-constrained input problems), kept only
//! when it meets the stopping rules. From the shifted start of a
//! receding-horizon step this usually ends the solve in one
//! factorization, and in two when the active set moves. The initial
//! point's system depends on the model only; its factor is kept between
//! solves until [`Solver::model_mut`] is called.
//! All blocks are fixed-size (`NX x NX`, `NU x NX`, `NU x NU`), so the
//! compiler unrolls and vectorizes the kernels. Every product with `A`
//! and `B` goes through a [`Dynamics`]: [`Dense`] forms them from the
//! model's arrays (skipping exact zeros of `A` in `A'SA`); a generated
//! crate supplies straight-line code over the nonzeros of its fixed `A`
//! and `B`. Work per iteration is `O(H NX (nnz(A) + NX NU))`; storage is
//! `O(H NX^2)`.
//!
//! `Q`, `Q_terminal` and `R` are dense symmetric matrices; `R` must be
//! positive definite and `Q`, `Q_terminal` positive semidefinite (a
//! failing factorization ends [`Status::NumericalError`]). Unboundedness
//! (`DualInfeasible`) is not detected: with `R` positive definite it needs
//! an unbounded direction in the states alone.

// The kernels walk several parallel fixed-size arrays with one index; the
// bounds are constants, so the index form compiles to unchecked, unrolled
// loops and reads like the formulas.
#![allow(clippy::needless_range_loop)]

mod boxqp;
mod dynamics;
mod riccati;
mod slacks;
mod solver;

pub use crate::conic::Status;
pub use dynamics::{Dense, Dynamics};
pub use solver::Solver;

use crate::float::Float;

/// Elementwise bounds of one vector; `None` is an absent bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds<T, const N: usize> {
    /// Lower bounds.
    pub lower: [Option<T>; N],
    /// Upper bounds.
    pub upper: [Option<T>; N],
}

impl<T: Float, const N: usize> Bounds<T, N> {
    /// No bound at all.
    pub const NONE: Self = Bounds {
        lower: [None; N],
        upper: [None; N],
    };

    /// True when every bound is finite and no lower bound exceeds its
    /// upper bound.
    pub fn is_valid(&self) -> bool {
        self.lower
            .iter()
            .zip(&self.upper)
            .all(|(l, u)| match (l, u) {
                (Some(l), Some(u)) => l.is_finite() && u.is_finite() && !(*l > *u),
                (Some(v), None) | (None, Some(v)) => v.is_finite(),
                (None, None) => true,
            })
    }

    /// Number of bounds present.
    pub fn count(&self) -> usize {
        self.lower.iter().filter(|b| b.is_some()).count()
            + self.upper.iter().filter(|b| b.is_some()).count()
    }
}

/// The structural data: dynamics, quadratic weights and bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model<T, const NX: usize, const NU: usize> {
    /// State matrix `A` (row-major).
    pub a: [[T; NX]; NX],
    /// Input matrix `B` (row-major, `NX x NU`).
    pub b: [[T; NU]; NX],
    /// Stage state weight `Q` (symmetric).
    pub q: [[T; NX]; NX],
    /// Terminal state weight on `x_H` (symmetric).
    pub q_terminal: [[T; NX]; NX],
    /// Input weight `R` (symmetric positive definite).
    pub r: [[T; NU]; NU],
    /// Bounds on `x_1..x_H`.
    pub x_bounds: Bounds<T, NX>,
    /// Bounds on `u_0..u_{H-1}`.
    pub u_bounds: Bounds<T, NU>,
}

impl<T: Float, const NX: usize, const NU: usize> Model<T, NX, NU> {
    /// True when every entry is finite, the weights are symmetric and the
    /// bounds are valid ([`Bounds::is_valid`]).
    pub fn is_valid(&self) -> bool {
        fn finite<T: Float, const C: usize>(m: &[[T; C]]) -> bool {
            m.iter().all(|row| row.iter().all(|v| v.is_finite()))
        }
        fn symmetric<T: Float, const C: usize>(m: &[[T; C]; C]) -> bool {
            m.iter()
                .enumerate()
                .all(|(i, row)| row.iter().enumerate().all(|(j, v)| *v == m[j][i]))
        }
        finite(&self.a)
            && finite(&self.b)
            && finite(&self.q)
            && finite(&self.q_terminal)
            && finite(&self.r)
            && symmetric(&self.q)
            && symmetric(&self.q_terminal)
            && symmetric(&self.r)
            && self.x_bounds.is_valid()
            && self.u_bounds.is_valid()
    }
}

/// Stopping rules and step control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings<T> {
    /// Hard limit on interior-point iterations.
    pub max_iter: usize,
    /// Fraction of the step to the boundary of the positive orthant; the
    /// method takes `max(max_step_fraction, 1 - mu)` of it, so the steps
    /// approach the boundary as the mean complementarity `mu` vanishes.
    pub max_step_fraction: T,
    /// Relative primal and dual residual tolerance.
    pub tol_feas: T,
    /// Absolute complementarity (duality-gap) tolerance.
    pub tol_gap_abs: T,
    /// Complementarity relative to `max(1, |objective|)`.
    pub tol_gap_rel: T,
    /// Relative tolerance of the primal infeasibility certificate.
    pub tol_infeas: T,
    /// Smallest step length before the solve ends
    /// [`Status::NumericalError`].
    pub min_step: T,
    /// Smallest slack and multiplier of a present bound at the start of
    /// [`Solver::solve_shifted`].
    pub warm_start_floor: T,
    /// Mean complementarity at or below which an iteration first tries
    /// the polished point (the active bounds as equalities, see
    /// [`Solver::solve`]); after a failed try the next waits until the
    /// mean complementarity is 100 times lower. `0` turns polishing off.
    pub polish_mu: T,
    /// Most Newton steps (rounds, one factorization each) of one polish.
    pub polish_rounds: usize,
}

impl<T: Float> Settings<T> {
    /// Double-precision defaults: residuals and gap at `1e-8`, at most 100
    /// iterations, polishing from mean complementarity `1e-2` with up to 5
    /// rounds.
    pub fn new() -> Self {
        let f = T::from_f64;
        Settings {
            max_iter: 100,
            max_step_fraction: f(0.99),
            tol_feas: f(1e-8),
            tol_gap_abs: f(1e-8),
            tol_gap_rel: f(1e-8),
            tol_infeas: f(1e-8),
            min_step: f(1e-10),
            warm_start_floor: f(1e-3),
            polish_mu: f(1e-2),
            polish_rounds: 5,
        }
    }

    /// Single-precision defaults: residuals and gap at `1e-5`.
    pub fn single_precision() -> Self {
        let f = T::from_f64;
        Settings {
            tol_feas: f(1e-5),
            tol_gap_abs: f(1e-5),
            tol_gap_rel: f(1e-5),
            tol_infeas: f(1e-5),
            min_step: f(1e-6),
            ..Self::new()
        }
    }
}

impl<T: Float> Default for Settings<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// How a solve ended and the measures at the returned iterate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Info<T> {
    /// [`Status::Solved`]: optimal to the tolerances. [`Status::MaxIterations`]:
    /// the limit was reached, the last iterate is kept.
    /// [`Status::PrimalInfeasible`]: the multipliers form a certificate
    /// (see [`Solver::solve`]). [`Status::NumericalError`]: a factorization
    /// failed or the step collapsed, the last iterate is kept.
    /// [`Status::InvalidInput`]: NaN/infinity, asymmetric weights, a lower
    /// bound above its upper bound, or no stage; nothing was computed.
    pub status: Status,
    /// Interior-point iterations taken.
    pub iterations: usize,
    /// Objective at the returned iterate (without constants).
    pub objective: T,
    /// Relative primal residual (dynamics and bounds, infinity norm).
    pub res_primal: T,
    /// Relative dual residual (infinity norm).
    pub res_dual: T,
    /// Complementarity `sum s z`.
    pub gap: T,
}

impl<T: Float> Info<T> {
    pub(crate) fn invalid() -> Self {
        Info {
            status: Status::InvalidInput,
            iterations: 0,
            objective: T::ZERO,
            res_primal: T::ZERO,
            res_dual: T::ZERO,
            gap: T::ZERO,
        }
    }
}

/// `y += a x`.
#[inline(always)]
fn axpy<T: Float, const N: usize>(y: &mut [T; N], a: T, x: &[T; N]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * *xi;
    }
}

/// `x'y`.
#[inline(always)]
fn dot<T: Float, const N: usize>(x: &[T; N], y: &[T; N]) -> T {
    let mut s = T::ZERO;
    for (a, b) in x.iter().zip(y) {
        s += *a * *b;
    }
    s
}

/// `sum_j v_j m[j]`: `M v` for `m` the rows of `M'` (for a symmetric `M`,
/// its own rows), `M' v` for `m` the rows of `M`. Row updates, so the
/// compiler vectorizes them.
#[inline(always)]
fn mul_rows<T: Float, const R: usize, const C: usize>(m: &[[T; R]; C], v: &[T; C]) -> [T; R] {
    let mut out = [T::ZERO; R];
    for (row, vj) in m.iter().zip(v) {
        axpy(&mut out, *vj, row);
    }
    out
}

/// Per-lane accumulators: `N` independent running maxima or sums, so the
/// reductions over stages vectorize instead of forming one serial chain.
#[derive(Clone, Copy)]
struct Lanes<T, const N: usize> {
    acc: [T; N],
}

impl<T: Float, const N: usize> Lanes<T, N> {
    #[inline(always)]
    fn new() -> Self {
        Lanes { acc: [T::ZERO; N] }
    }

    /// Running maximum of `|v|`.
    #[inline(always)]
    fn max_abs(&mut self, v: &[T; N]) {
        for (a, x) in self.acc.iter_mut().zip(v) {
            *a = a.max(x.abs());
        }
    }

    /// Adds `w x y` elementwise.
    #[inline(always)]
    fn add_product(&mut self, x: &[T; N], y: &[T; N], w: T) {
        for ((a, xi), yi) in self.acc.iter_mut().zip(x).zip(y) {
            *a += w * *xi * *yi;
        }
    }

    /// Subtracts `x y` elementwise.
    #[inline(always)]
    fn sub_product(&mut self, x: &[T; N], y: &[T; N]) {
        for ((a, xi), yi) in self.acc.iter_mut().zip(x).zip(y) {
            *a -= *xi * *yi;
        }
    }

    /// Largest lane.
    #[inline(always)]
    fn finish(&self) -> T {
        self.acc.iter().fold(T::ZERO, |m, v| m.max(*v))
    }

    /// Sum of the lanes.
    #[inline(always)]
    fn total(&self) -> T {
        self.acc.iter().fold(T::ZERO, |s, v| s + *v)
    }
}

/// Infinity norm of a block array.
fn norm_inf<T: Float, const C: usize>(m: &[[T; C]]) -> T {
    let mut lanes = Lanes::<T, C>::new();
    for row in m {
        lanes.max_abs(row);
    }
    lanes.finish()
}

/// Infinity norm of a vector.
fn norm_inf_vec<T: Float>(v: &[T]) -> T {
    v.iter().fold(T::ZERO, |n, x| n.max(x.abs()))
}

/// Transpose of a row-major matrix.
fn transpose<T: Float, const R: usize, const C: usize>(m: &[[T; C]; R]) -> [[T; R]; C] {
    let mut t = [[T::ZERO; R]; C];
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            if let Some(dst) = t.get_mut(j).and_then(|r| r.get_mut(i)) {
                *dst = *v;
            }
        }
    }
    t
}
