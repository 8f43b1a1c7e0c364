//! One problem solved by our solver ([`HostSolver`]) and by Clarabel, with
//! every agreement check of the suites in one place.

use codegen::socp::{HostSolver, SocpProblem};
use solver_core::conic::{Info, Settings, Status};

use crate::clarabel_ref::{self, ClarabelResult};
use crate::conic_checks::{Residuals, relative_gap, within};

/// Our answer.
#[derive(Clone, Debug)]
pub struct OurResult {
    /// Solver summary.
    pub info: Info<f64>,
    /// Primal variables.
    pub x: Vec<f64>,
    /// Equality multipliers.
    pub y: Vec<f64>,
    /// Conic multipliers.
    pub z: Vec<f64>,
    /// Conic slacks.
    pub s: Vec<f64>,
}

/// Solves `problem` with [`HostSolver`] at `settings`.
///
/// # Errors
/// The analysis error when the problem structure is rejected.
pub fn solve_ours(problem: &SocpProblem, settings: &Settings<f64>) -> Result<OurResult, String> {
    let mut solver = HostSolver::new(problem.clone()).map_err(|e| e.to_string())?;
    solver.settings = *settings;
    let info = solver.solve();
    Ok(OurResult {
        info,
        x: solver.x().to_vec(),
        y: solver.y().to_vec(),
        z: solver.z().to_vec(),
        s: solver.s().to_vec(),
    })
}

/// Both answers and how they compare.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Ours.
    pub ours: OurResult,
    /// Clarabel's.
    pub theirs: ClarabelResult,
    /// Our residuals.
    pub residuals: Residuals,
    /// `|ours - theirs| / max(1, |theirs|)` of the objectives.
    pub gap: f64,
}

/// Solves `problem` with both solvers at default settings.
///
/// # Errors
/// The analysis error when our solver rejects the problem structure.
pub fn solve_both(problem: &SocpProblem) -> Result<Comparison, String> {
    solve_both_with(problem, &Settings::default())
}

/// Solves `problem` with both solvers at `settings`.
///
/// # Errors
/// The analysis error when our solver rejects the problem structure.
pub fn solve_both_with(
    problem: &SocpProblem,
    settings: &Settings<f64>,
) -> Result<Comparison, String> {
    let ours = solve_ours(problem, settings)?;
    let theirs = clarabel_ref::solve_with(problem, settings);
    let residuals = Residuals::of(problem, &ours.x, &ours.y, &ours.z, &ours.s);
    let gap = relative_gap(ours.info.objective, theirs.objective);
    Ok(Comparison {
        ours,
        theirs,
        residuals,
        gap,
    })
}

impl Comparison {
    /// Both statuses, iteration counts and objectives, for messages.
    pub fn summary(&self) -> String {
        format!(
            "ours: {:?} in {} it, obj {:.12e}; Clarabel: {:?} in {} it, obj {:.12e}",
            self.ours.info.status,
            self.ours.info.iterations,
            self.ours.info.objective,
            self.theirs.clarabel_status,
            self.theirs.iterations,
            self.theirs.objective
        )
    }

    /// The strict agreement checks: the same status, and when Clarabel
    /// solved, a relative objective gap at most `gap_tol`; when we solved,
    /// our residuals within `residual_tol` (see [`Residuals::check`]).
    ///
    /// # Errors
    /// Every failed check and [`Comparison::summary`].
    pub fn check(&self, gap_tol: f64, residual_tol: f64) -> Result<(), String> {
        let mut failures = Vec::new();
        let ours = self.ours.info.status;
        if ours != self.theirs.status {
            failures.push(format!(
                "status {ours:?} vs Clarabel {:?}",
                self.theirs.clarabel_status
            ));
        }
        if self.theirs.status == Status::Solved && ours.is_solved() && !within(self.gap, gap_tol) {
            failures.push(format!("objective gap {:.2e}", self.gap));
        }
        if ours.is_solved()
            && let Err(e) = self.residuals.check(residual_tol)
        {
            failures.push(format!("residuals: {e}"));
        }
        if failures.is_empty() {
            Ok(())
        } else {
            Err(format!("{} ({})", failures.join("; "), self.summary()))
        }
    }
}

/// [`solve_both`] followed by [`Comparison::check`].
///
/// # Errors
/// The analysis error or every failed check.
pub fn solve_and_compare(
    problem: &SocpProblem,
    gap_tol: f64,
    residual_tol: f64,
) -> Result<Comparison, String> {
    let c = solve_both(problem)?;
    c.check(gap_tol, residual_tol)?;
    Ok(c)
}
