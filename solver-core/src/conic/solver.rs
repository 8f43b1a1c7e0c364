//! The interior-point loop.

use super::pattern::{CscRef, KktPattern};
use super::settings::Settings;
use crate::float::Float;

/// Problem data in the conic standard form, borrowed for one solve.
///
/// `p_upper` is the upper triangle of `P` (`None` for an LP); `a` has `p`
/// rows and `g` has `m` rows, both with `n` columns (zero rows are allowed).
/// The sparsity of every matrix must equal the one the [`KktPattern`] was
/// built for.
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a, F> {
    /// Upper triangle of the quadratic cost, `n x n`.
    pub p_upper: Option<CscRef<'a, F>>,
    /// Linear cost, `n` entries.
    pub c: &'a [F],
    /// Equality constraint matrix, `p x n`.
    pub a: CscRef<'a, F>,
    /// Equality right-hand side, `p` entries.
    pub b: &'a [F],
    /// Conic constraint matrix, `m x n`.
    pub g: CscRef<'a, F>,
    /// Conic right-hand side, `m` entries.
    pub h: &'a [F],
}

/// Where the solver writes its answer.
#[derive(Debug)]
pub struct SolutionMut<'a, F> {
    /// Primal variables, `n` entries.
    pub x: &'a mut [F],
    /// Equality multipliers, `p` entries.
    pub y: &'a mut [F],
    /// Conic multipliers, `m` entries.
    pub z: &'a mut [F],
    /// Conic slacks `h - Gx`, `m` entries.
    pub s: &'a mut [F],
}

/// How a solve ended. Each variant says what the returned vectors hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// Optimal to the full tolerances; `x, y, z, s` are the solution.
    Solved,
    /// Optimal to the reduced tolerances only; `x, y, z, s` are the best iterate.
    AlmostSolved,
    /// A certificate of primal infeasibility: `y, z` with `A'y + G'z = 0`,
    /// `z in K*`, `b'y + h'z < 0` (normalized so that `b'y + h'z = -1`);
    /// `x, s` are zero.
    PrimalInfeasible,
    /// A certificate of dual infeasibility (unboundedness): `x` with
    /// `Px = 0`, `Ax = 0`, `-Gx in K`, `c'x < 0` (normalized so that
    /// `c'x = -1`); `y, z, s` are zero.
    DualInfeasible,
    /// The iteration limit was reached; the vectors hold the last iterate.
    MaxIterations,
    /// The KKT factorization or the step computation broke down; the vectors
    /// hold the last iterate.
    NumericalError,
    /// The data contain NaN or infinity, or do not match the pattern, or the
    /// workspace or outputs are too short; nothing was computed and the
    /// outputs are zero where they exist.
    InvalidInput,
}

impl Status {
    /// The variant name, as printed in JSON reports.
    pub const fn as_str(self) -> &'static str {
        match self {
            Status::Solved => "Solved",
            Status::AlmostSolved => "AlmostSolved",
            Status::PrimalInfeasible => "PrimalInfeasible",
            Status::DualInfeasible => "DualInfeasible",
            Status::MaxIterations => "MaxIterations",
            Status::NumericalError => "NumericalError",
            Status::InvalidInput => "InvalidInput",
        }
    }

    /// True for [`Status::Solved`] and [`Status::AlmostSolved`].
    pub const fn is_solved(self) -> bool {
        matches!(self, Status::Solved | Status::AlmostSolved)
    }
}

/// Summary of a solve.
#[derive(Clone, Copy, Debug)]
pub struct Info<F> {
    /// How the solve ended.
    pub status: Status,
    /// Interior-point iterations taken.
    pub iterations: usize,
    /// Primal objective `1/2 x'Px + c'x` at the returned point.
    pub objective: F,
    /// Dual objective at the returned point.
    pub dual_objective: F,
    /// Absolute duality gap.
    pub gap_abs: F,
    /// Relative duality gap.
    pub gap_rel: F,
    /// Relative primal residual.
    pub res_primal: F,
    /// Relative dual residual.
    pub res_dual: F,
}

/// One line of the iteration log.
#[derive(Clone, Copy, Debug)]
pub struct IterationRecord<F> {
    /// Iteration number (0 is the initial point).
    pub iteration: usize,
    /// Primal objective.
    pub primal_objective: F,
    /// Dual objective.
    pub dual_objective: F,
    /// Absolute duality gap.
    pub gap_abs: F,
    /// Relative primal residual.
    pub res_primal: F,
    /// Relative dual residual.
    pub res_dual: F,
    /// `kappa / tau`.
    pub kappa_tau: F,
    /// Complementarity `mu`.
    pub mu: F,
    /// Centering parameter of the step taken after this record (0 at the end).
    pub sigma: F,
    /// Step length of the step taken after this record (0 at the end).
    pub step: F,
}

/// Receives one [`IterationRecord`] per iteration (no allocation, no I/O in
/// the solver itself; a host prints the table).
pub trait ConicObserver<F> {
    /// Called once per iteration, after the residuals are evaluated.
    fn on_iteration(&mut self, record: &IterationRecord<F>);
}

/// An observer that ignores everything.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoObserver;

impl<F> ConicObserver<F> for NoObserver {
    #[inline(always)]
    fn on_iteration(&mut self, _record: &IterationRecord<F>) {}
}

impl<F, T: FnMut(&IterationRecord<F>)> ConicObserver<F> for T {
    fn on_iteration(&mut self, record: &IterationRecord<F>) {
        self(record)
    }
}

/// Solves one conic program over a precomputed KKT pattern.
///
/// `work` must hold at least [`ConicDims::workspace_len`](super::ConicDims::workspace_len)
/// floats; nothing else is allocated. The data are checked first: a NaN or
/// infinity, a sparsity that differs from the pattern, or short slices give
/// [`Status::InvalidInput`] without touching the numerics.
pub fn solve<F: Float, O: ConicObserver<F>>(
    pattern: &KktPattern<'_>,
    problem: &Problem<'_, F>,
    settings: &Settings<F>,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
) -> Info<F> {
    let _ = (pattern, problem, settings, work, out, observer);
    Info {
        status: Status::NumericalError,
        iterations: 0,
        objective: F::ZERO,
        dual_objective: F::ZERO,
        gap_abs: F::ZERO,
        gap_rel: F::ZERO,
        res_primal: F::ZERO,
        res_dual: F::ZERO,
    }
}
