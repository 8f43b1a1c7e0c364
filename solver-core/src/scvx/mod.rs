//! Successive convexification with a penalized trust region (PTR).
//!
//! Each iteration linearizes the problem about the reference trajectory
//! (exact FOH/ZOH discretization of the dilated dynamics, see
//! [`crate::discretize`]; nonconvex constraints linearized), fills the
//! values of the convex subproblem in its static layout ([`layout`]) and
//! solves it with [`crate::conic::solve`]:
//!
//! ```text
//! minimize  w_cost J(x, s) + w_tr sum_k ||[xh_k - xh_k'; uh_k - uh_k'; sh_k - sh_k']||^2
//!           + w_vc ||nu||_1 + w_vb ||b||_1
//! subject to linearized dynamics with virtual control nu, boundary values,
//!           node boxes, dilation and final-time bounds, CTCS increments
//!           y_{k+1} - y_k <= eps, convex constraints exactly, linearized
//!           nonconvex constraints relaxed by buffers b >= 0
//! ```
//!
//! in variables scaled from the bounds (`S = max(1, (hi - lo) / 2)`,
//! `c = (hi + lo) / 2`). The solution becomes the next reference. The loop
//! stops when the trust-region step, the virtual control and the virtual
//! buffers are all below their tolerances and a final discretization
//! confirms that the solution's nonlinear defects and CTCS increments are
//! too, or at the iteration limit. Two rules guard that confirmation:
//!
//! * accuracy: the confirming test is repeated on the integration with
//!   twice the RK4 substeps (step doubling); when that one fails, the loop
//!   goes on with the doubled substeps, up to [`MAX_SUBSTEP_FACTOR`] times
//!   the setting, so a trajectory the integrator steps over is not
//!   reported converged;
//! * restoration: when only the nonlinear CTCS increments fail (beyond
//!   [`CTCS_SLACK`] allowances), the next subproblem drops the objective,
//!   so its step removes the linearization error of the last one instead
//!   of pulling onto the constraint again.
//!
//! The trust-region weight adapts to the ratio of the actual to the
//! predicted decrease of the penalized merit function.
//!
//! Accuracy matters for the returned iterate only: after a step below
//! [`Settings::endgame_step`] the next subproblem is solved to the
//! end-game's conic tolerances and, optionally, on the integration with
//! twice the substeps (an inexact end-game); the iterations far from
//! convergence keep the cheaper settings.

pub mod layout;
mod solve;

pub use layout::{
    Class, ConstraintLayout, Form, Layout, Sink, SubproblemDims, TimeLayout, Values, ZeroValues,
    assemble,
};
pub use solve::{Buffers, CTCS_SLACK, MAX_SUBSTEP_FACTOR, SubproblemPattern, Workspace, solve};

use crate::conic;
pub use crate::discretize::Hold;

/// The model the loop linearizes: dilated dynamics with Jacobians (see
/// [`crate::discretize::Dynamics`]) and the nodal constraint maps.
pub trait Model<F>: crate::discretize::Dynamics<F> {
    /// Evaluates constraint `index` (position in [`Layout::constraints`]) at
    /// loop element `element`: its map `c` and the sparse Jacobians; false
    /// when it cannot.
    #[allow(clippy::too_many_arguments)]
    fn constraint(
        &self,
        index: usize,
        element: usize,
        x: &[F],
        u: &[F],
        c: &mut [F],
        jx: &mut [F],
        ju: &mut [F],
    ) -> bool;
}

/// Settings of the SCvx loop.
#[derive(Clone, Copy, Debug)]
pub struct Settings<F> {
    /// Control hold (the subproblem pattern covers both).
    pub hold: Hold,
    /// RK4 substeps per interval (the loop doubles them when the accuracy
    /// check at convergence fails, up to [`MAX_SUBSTEP_FACTOR`] times).
    pub substeps: usize,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Initial trust-region weight.
    pub trust_region_weight: F,
    /// Virtual-control weight.
    pub virtual_control_weight: F,
    /// Virtual-buffer weight.
    pub virtual_buffer_weight: F,
    /// Objective weight.
    pub cost_weight: F,
    /// Convergence tolerance on the trust-region step (sum of squares of the
    /// scaled step).
    pub tol_trust_region: F,
    /// Convergence tolerance on the virtual control (scaled 1-norm).
    pub tol_virtual_control: F,
    /// Convergence tolerance on the virtual buffers (1-norm).
    pub tol_virtual_buffer: F,
    /// Convergence tolerance on the largest nonlinear defect of the returned
    /// trajectory, each state scaled by its bounds (checked by one more
    /// discretization after the subproblem met the other tolerances; the
    /// same check requires every nonlinear CTCS increment to stay within
    /// twice `ctcs_tolerance` plus `tol_defect` (scaled) and within
    /// [`CTCS_SLACK`] times `ctcs_tolerance`).
    pub tol_defect: F,
    /// Allowed increment of each CTCS state per interval.
    pub ctcs_tolerance: F,
    /// Growth and shrink factor of the adaptive trust-region weight.
    pub trust_region_factor: F,
    /// Largest ratio of the adapted to the initial weight (and of the
    /// initial to the adapted one).
    pub max_weight_scaling: F,
    /// Adapt the trust-region weight (off: it stays at its initial value).
    pub adaptive: bool,
    /// Settings of the conic subproblem solver.
    pub conic: conic::Settings<F>,
    /// End-game threshold on the trust-region step (sum of squares of the
    /// scaled step; zero: no end-game): the subproblem after a step at most
    /// this large is solved with [`Settings::endgame_conic`] and, with
    /// [`Settings::endgame_refine`], built on the integration with twice
    /// the substeps, so the returned iterate gets the accuracy without the
    /// iterations far from convergence paying for it.
    pub endgame_step: F,
    /// Settings of the conic subproblem solver in the end-game.
    pub endgame_conic: conic::Settings<F>,
    /// Linearize the end-game subproblems with twice the RK4 substeps
    /// (the convergence test still evaluates both the substeps and twice
    /// them).
    pub endgame_refine: bool,
}

/// How an SCvx solve ended. Each variant says what the trajectory holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Step, virtual control and buffers below their tolerances, and the
    /// nonlinear defects, CTCS increments and constraint violations of the
    /// last subproblem solution (the returned trajectory) below theirs,
    /// under the integration with the current substeps and with twice them.
    Converged,
    /// The iteration limit was reached; the trajectory is the best iterate
    /// (lowest penalized merit) seen.
    IterationLimit,
    /// A subproblem was not solved (its conic status inside); the
    /// trajectory is the best iterate seen.
    SubproblemFailure(conic::Status),
    /// The dynamics or a constraint could not be evaluated, or the
    /// integration left the finite numbers; the trajectory is the best
    /// iterate seen (the initial guess if none).
    EvaluationFailure,
    /// NaN or infinity in parameters, boundary values, weights or guess, a
    /// bound with lower > upper, or storage that does not match the layout;
    /// nothing was computed.
    InvalidInput,
}

impl Status {
    /// The variant name, as printed in JSON reports.
    pub const fn as_str(self) -> &'static str {
        match self {
            Status::Converged => "Converged",
            Status::IterationLimit => "IterationLimit",
            Status::SubproblemFailure(_) => "SubproblemFailure",
            Status::EvaluationFailure => "EvaluationFailure",
            Status::InvalidInput => "InvalidInput",
        }
    }
}

/// One record per SCvx iteration.
#[derive(Clone, Copy, Debug)]
pub struct IterationRecord<F> {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Objective of the subproblem solution (unweighted, physical).
    pub objective: F,
    /// Final time of the subproblem solution.
    pub final_time: F,
    /// Trust-region step: sum of squares of the scaled step.
    pub step: F,
    /// Scaled 1-norm of the virtual control.
    pub virtual_control: F,
    /// 1-norm of the virtual buffers.
    pub virtual_buffer: F,
    /// Scaled 1-norm of the nonlinear defects of the reference.
    pub defect: F,
    /// Trust-region weight used.
    pub weight: F,
    /// Ratio of the actual to the predicted decrease of the penalized merit
    /// for the previous step (zero on the first iteration).
    pub ratio: F,
    /// Conic status.
    pub conic_status: conic::Status,
    /// Conic iterations.
    pub conic_iterations: usize,
}

/// Phases of one iteration, reported to [`Observer::on_phase`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Discretization and constraint linearization begin.
    Discretize,
    /// Subproblem assembly and conic solve begin.
    Subproblem,
    /// The iteration's update is done.
    Done,
}

/// Receives one record per iteration and the phase boundaries (a host can
/// time them; the solver itself never reads a clock).
pub trait Observer<F> {
    /// Called once per iteration after the subproblem solve.
    fn on_iteration(&mut self, record: &IterationRecord<F>);
    /// Called at each phase boundary.
    fn on_phase(&mut self, phase: Phase) {
        let _ = phase;
    }
    /// Called after each solved subproblem, before the reference is
    /// updated (host-side verification reads the linearization here).
    fn on_subproblem(&mut self, record: &SubproblemRecord<'_, F>) {
        let _ = record;
    }
}

/// What one subproblem was built from and what it returned.
#[derive(Clone, Copy, Debug)]
pub struct SubproblemRecord<'a, F> {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Trust-region weight used.
    pub weight: F,
    /// Objective weight used: the settings' one, zero in a restoration
    /// step (see [`solve`]).
    pub cost_weight: F,
    /// RK4 substeps of the discretization (the setting, or a multiple of
    /// it after the accuracy check refined it).
    pub substeps: usize,
    /// Reference states, node-major.
    pub x: &'a [F],
    /// Reference controls, node-major.
    pub u: &'a [F],
    /// Reference dilations.
    pub s: &'a [F],
    /// Interval results `[x | Phi | Bm | Bp | S]` of
    /// [`crate::discretize::integrate`], interval after interval.
    pub discretization: &'a [F],
    /// Primal solution of the subproblem in the scaled columns of the
    /// [`Layout`].
    pub solution: &'a [F],
}

/// An observer that ignores everything.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoObserver;

impl<F> Observer<F> for NoObserver {
    fn on_iteration(&mut self, _record: &IterationRecord<F>) {}
}

/// Summary of a solve.
#[derive(Clone, Copy, Debug)]
pub struct Summary<F> {
    /// How it ended.
    pub status: Status,
    /// Iterations taken.
    pub iterations: usize,
    /// Objective of the returned trajectory (unweighted).
    pub objective: F,
    /// Final time of the returned trajectory.
    pub final_time: F,
    /// Largest virtual-control entry of the last subproblem (physical units).
    pub max_virtual_control: F,
    /// Largest nodal violation of the returned trajectory: bounds, boundary
    /// values and nodal constraints.
    pub max_violation: F,
}

impl<F: Float> Summary<F> {
    pub(crate) fn with_status(status: Status) -> Self {
        Summary {
            status,
            iterations: 0,
            objective: F::ZERO,
            final_time: F::ZERO,
            max_virtual_control: F::ZERO,
            max_violation: F::ZERO,
        }
    }
}

use crate::Float;
