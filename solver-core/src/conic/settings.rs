//! Solver settings, with defaults matching Clarabel's.

use crate::float::Float;

/// Tolerances, limits and regularization of the interior-point method.
///
/// The defaults equal Clarabel's (version 0.11) so that results can be
/// compared one to one.
#[derive(Clone, Copy, Debug)]
pub struct Settings<F> {
    /// Hard limit on interior-point iterations of one run of the method (a
    /// recovery, see [`Settings::equilibrate_rhs`], runs it twice).
    pub max_iter: usize,
    /// Largest fraction of the step to the cone boundary.
    pub max_step_fraction: F,
    /// Absolute duality-gap tolerance.
    pub tol_gap_abs: F,
    /// Relative duality-gap tolerance.
    pub tol_gap_rel: F,
    /// Primal and dual feasibility tolerance.
    pub tol_feas: F,
    /// Absolute infeasibility-certificate tolerance.
    pub tol_infeas_abs: F,
    /// Relative infeasibility-certificate tolerance.
    pub tol_infeas_rel: F,
    /// Tolerance on `kappa / tau` for declaring a solution.
    pub tol_ktratio: F,
    /// Reduced absolute gap tolerance for [`Status::AlmostSolved`](super::Status::AlmostSolved).
    pub reduced_tol_gap_abs: F,
    /// Reduced relative gap tolerance.
    pub reduced_tol_gap_rel: F,
    /// Reduced feasibility tolerance.
    pub reduced_tol_feas: F,
    /// Reduced absolute infeasibility tolerance.
    pub reduced_tol_infeas_abs: F,
    /// Reduced relative infeasibility tolerance.
    pub reduced_tol_infeas_rel: F,
    /// Reduced `kappa / tau` tolerance.
    pub reduced_tol_ktratio: F,
    /// Ruiz equilibration on or off.
    pub equilibrate_enable: bool,
    /// Ruiz equilibration passes.
    pub equilibrate_max_iter: usize,
    /// Smallest equilibration scaling factor.
    pub equilibrate_min_scaling: F,
    /// Largest equilibration scaling factor.
    pub equilibrate_max_scaling: F,
    /// After equilibration, scale the right-hand sides `b, h` to unit
    /// infinity norm (and the primal variables with them). Off by default;
    /// on in [`Settings::single_precision`], where large right-hand sides
    /// exhaust the precision of the cone iterates.
    ///
    /// When off, a run that ends [`AlmostSolved`](super::Status::AlmostSolved),
    /// [`MaxIterations`](super::Status::MaxIterations) or
    /// [`NumericalError`](super::Status::NumericalError) while `|b, h|`
    /// exceeds 1 after the equilibration is followed by a second run from
    /// a fresh start with this scaling (a recovery: right-hand sides many
    /// orders above the other data can stall the method); the better of
    /// the two answers is returned. When on, there is no second run.
    pub equilibrate_rhs: bool,
    /// Static regularization added to (subtracted from) the KKT diagonal.
    pub static_regularization_constant: F,
    /// Static regularization proportional to the largest KKT diagonal entry.
    pub static_regularization_proportional: F,
    /// Pivots below this magnitude (or of the wrong sign) are replaced.
    pub dynamic_regularization_eps: F,
    /// Replacement magnitude for a bad pivot.
    pub dynamic_regularization_delta: F,
    /// Iterative refinement on or off.
    pub iterative_refinement_enable: bool,
    /// Relative residual tolerance of iterative refinement.
    pub iterative_refinement_reltol: F,
    /// Absolute residual tolerance of iterative refinement.
    pub iterative_refinement_abstol: F,
    /// Refinement passes at most.
    pub iterative_refinement_max_iter: usize,
    /// Stop refining when the residual shrinks by less than this factor.
    pub iterative_refinement_stop_ratio: F,
}

impl<F: Float> Default for Settings<F> {
    fn default() -> Self {
        let f = F::from_f64;
        Settings {
            max_iter: 200,
            max_step_fraction: f(0.99),
            tol_gap_abs: f(1e-8),
            tol_gap_rel: f(1e-8),
            tol_feas: f(1e-8),
            tol_infeas_abs: f(1e-8),
            tol_infeas_rel: f(1e-8),
            tol_ktratio: f(1e-6),
            reduced_tol_gap_abs: f(5e-5),
            reduced_tol_gap_rel: f(5e-5),
            reduced_tol_feas: f(1e-4),
            reduced_tol_infeas_abs: f(5e-12),
            reduced_tol_infeas_rel: f(5e-5),
            reduced_tol_ktratio: f(1e-4),
            equilibrate_enable: true,
            equilibrate_max_iter: 10,
            equilibrate_min_scaling: f(1e-4),
            equilibrate_max_scaling: f(1e4),
            equilibrate_rhs: false,
            static_regularization_constant: f(1e-8),
            static_regularization_proportional: F::EPSILON * F::EPSILON,
            dynamic_regularization_eps: f(1e-13),
            dynamic_regularization_delta: f(2e-7),
            iterative_refinement_enable: true,
            iterative_refinement_reltol: f(1e-13),
            iterative_refinement_abstol: f(1e-12),
            iterative_refinement_max_iter: 10,
            iterative_refinement_stop_ratio: f(5.0),
        }
    }
}

impl<F: Float> Settings<F> {
    /// These settings with the absolute and relative gap tolerances and the
    /// feasibility tolerance all set to `tol`.
    #[must_use]
    pub fn with_tolerance(self, tol: F) -> Self {
        Settings {
            tol_gap_abs: tol,
            tol_gap_rel: tol,
            tol_feas: tol,
            ..self
        }
    }

    /// These settings with iterative refinement stopping once the residual
    /// of a Newton solve is at most `tol * (1 + |rhs|)` (relative and
    /// absolute tolerance `tol`), for callers such as successive
    /// convexification whose subproblems need less than the default
    /// `1e-13` relative accuracy of every direction.
    #[must_use]
    pub fn with_refinement_tolerance(self, tol: F) -> Self {
        Settings {
            iterative_refinement_reltol: tol,
            iterative_refinement_abstol: tol,
            ..self
        }
    }

    /// Looser defaults for single precision: gap and feasibility 1e-4
    /// (reduced 1e-2), regularization scaled to `f32` resolution.
    pub fn single_precision() -> Self {
        let f = F::from_f64;
        Settings {
            tol_gap_abs: f(1e-4),
            tol_gap_rel: f(1e-4),
            tol_feas: f(1e-4),
            tol_infeas_abs: f(1e-4),
            tol_infeas_rel: f(1e-4),
            tol_ktratio: f(1e-3),
            reduced_tol_gap_abs: f(1e-2),
            reduced_tol_gap_rel: f(1e-2),
            reduced_tol_feas: f(1e-2),
            reduced_tol_infeas_abs: f(1e-6),
            reduced_tol_infeas_rel: f(1e-2),
            reduced_tol_ktratio: f(1e-2),
            static_regularization_constant: f(1e-5),
            dynamic_regularization_eps: f(1e-8),
            dynamic_regularization_delta: f(1e-4),
            iterative_refinement_reltol: f(1e-6),
            iterative_refinement_abstol: f(1e-6),
            equilibrate_rhs: true,
            ..Self::default()
        }
    }
}
