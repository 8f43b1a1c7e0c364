//! The reference: a [`SocpProblem`] solved by the Clarabel crate.
//!
//! Our standard form is `Ax = b, Gx + s = h, s in K`; Clarabel's is
//! `A_c x + s_c = b_c, s_c in K_c`. The constraints are stacked as
//! `A_c = [A; G]`, `b_c = [b; h]`, `K_c = {0}^p x R_+^l x Q^{q_1} x ...`.
//!
//! Sign convention: both solvers use the Lagrangian
//! `1/2 x'Px + c'x + z_c'(A_c x - b_c)` (Clarabel's dual residual is
//! `Px + c + A_c'z_c`, ours `Px + c + A'y + G'z`), so no sign flips:
//! `y = z_c[..p]`, `z = z_c[p..]`, `s = s_c[p..]` (the first `p` entries of
//! `s_c` are zero). The suites check this mapping by evaluating our
//! residuals on Clarabel's answer.

use std::time::{Duration, Instant};

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus,
    SupportedConeT, ZeroConeT,
};
use codegen::socp::{Csc, SocpProblem};
use solver_core::conic::{Settings, Status};

/// Clarabel's answer, in our names and sign convention.
#[derive(Clone, Debug)]
pub struct ClarabelResult {
    /// Status mapped to ours (the `Almost` infeasibility statuses map to the
    /// plain ones, `MaxTime` to `MaxIterations`, `InsufficientProgress` to
    /// `NumericalError`, a rejected setup to `InvalidInput`).
    pub status: Status,
    /// Clarabel's own status.
    pub clarabel_status: SolverStatus,
    /// Primal objective.
    pub objective: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Primal variables.
    pub x: Vec<f64>,
    /// Equality multipliers.
    pub y: Vec<f64>,
    /// Conic multipliers.
    pub z: Vec<f64>,
    /// Conic slacks.
    pub s: Vec<f64>,
    /// Wall time of the `solve` call alone (setup excluded).
    pub solve_time: Duration,
}

/// Clarabel settings equal to our [`Settings`] (tolerances, equilibration,
/// regularization and refinement copied field by field), verbose off.
pub fn settings_from(ours: &Settings<f64>) -> DefaultSettings<f64> {
    DefaultSettings {
        max_iter: ours.max_iter as u32,
        verbose: false,
        max_step_fraction: ours.max_step_fraction,
        tol_gap_abs: ours.tol_gap_abs,
        tol_gap_rel: ours.tol_gap_rel,
        tol_feas: ours.tol_feas,
        tol_infeas_abs: ours.tol_infeas_abs,
        tol_infeas_rel: ours.tol_infeas_rel,
        tol_ktratio: ours.tol_ktratio,
        reduced_tol_gap_abs: ours.reduced_tol_gap_abs,
        reduced_tol_gap_rel: ours.reduced_tol_gap_rel,
        reduced_tol_feas: ours.reduced_tol_feas,
        reduced_tol_infeas_abs: ours.reduced_tol_infeas_abs,
        reduced_tol_infeas_rel: ours.reduced_tol_infeas_rel,
        reduced_tol_ktratio: ours.reduced_tol_ktratio,
        equilibrate_enable: ours.equilibrate_enable,
        equilibrate_max_iter: ours.equilibrate_max_iter as u32,
        equilibrate_min_scaling: ours.equilibrate_min_scaling,
        equilibrate_max_scaling: ours.equilibrate_max_scaling,
        static_regularization_constant: ours.static_regularization_constant,
        static_regularization_proportional: ours.static_regularization_proportional,
        dynamic_regularization_eps: ours.dynamic_regularization_eps,
        dynamic_regularization_delta: ours.dynamic_regularization_delta,
        iterative_refinement_enable: ours.iterative_refinement_enable,
        iterative_refinement_reltol: ours.iterative_refinement_reltol,
        iterative_refinement_abstol: ours.iterative_refinement_abstol,
        iterative_refinement_max_iter: ours.iterative_refinement_max_iter as u32,
        iterative_refinement_stop_ratio: ours.iterative_refinement_stop_ratio,
        ..DefaultSettings::default()
    }
}

/// Maps Clarabel's status to ours.
pub fn map_status(status: SolverStatus) -> Status {
    match status {
        SolverStatus::Solved => Status::Solved,
        SolverStatus::AlmostSolved => Status::AlmostSolved,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Status::PrimalInfeasible
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => Status::DualInfeasible,
        SolverStatus::MaxIterations | SolverStatus::MaxTime => Status::MaxIterations,
        SolverStatus::NumericalError
        | SolverStatus::InsufficientProgress
        | SolverStatus::Unsolved
        | SolverStatus::CallbackTerminated => Status::NumericalError,
    }
}

/// A Clarabel solver set up (equilibrated, factorization analysed) for
/// `problem`, ready for `solve()`.
///
/// # Errors
/// Clarabel's message when it rejects the data.
pub fn setup(
    problem: &SocpProblem,
    settings: &Settings<f64>,
) -> Result<DefaultSolver<f64>, String> {
    let n = problem.n;
    let p_upper = match &problem.p_upper {
        Some(p) => to_clarabel(p),
        None => CscMatrix::zeros((n, n)),
    };
    let stacked = stack(&problem.a, &problem.g);
    let mut rhs = problem.b.clone();
    rhs.extend_from_slice(&problem.h);
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    if problem.p > 0 {
        cones.push(ZeroConeT(problem.p));
    }
    if problem.l > 0 {
        cones.push(NonnegativeConeT(problem.l));
    }
    cones.extend(
        problem
            .q
            .iter()
            .filter(|&&q| q > 0)
            .map(|&q| SecondOrderConeT(q)),
    );
    DefaultSolver::new(
        &p_upper,
        &problem.c,
        &stacked,
        &rhs,
        &cones,
        settings_from(settings),
    )
    .map_err(|e| e.to_string())
}

/// Solves `problem` with Clarabel at the tolerances of `settings`.
pub fn solve_with(problem: &SocpProblem, settings: &Settings<f64>) -> ClarabelResult {
    let mut solver = match setup(problem, settings) {
        Ok(s) => s,
        Err(_) => {
            return ClarabelResult {
                status: Status::InvalidInput,
                clarabel_status: SolverStatus::Unsolved,
                objective: f64::NAN,
                iterations: 0,
                x: vec![0.0; problem.n],
                y: vec![0.0; problem.p],
                z: vec![0.0; problem.m],
                s: vec![0.0; problem.m],
                solve_time: Duration::ZERO,
            };
        }
    };
    let start = Instant::now();
    solver.solve();
    let solve_time = start.elapsed();
    let sol = &solver.solution;
    let p = problem.p;
    ClarabelResult {
        status: map_status(sol.status),
        clarabel_status: sol.status,
        objective: sol.obj_val,
        iterations: sol.iterations as usize,
        x: sol.x.clone(),
        y: sol.z[..p].to_vec(),
        z: sol.z[p..].to_vec(),
        s: sol.s[p..].to_vec(),
        solve_time,
    }
}

/// Solves `problem` with Clarabel at our default tolerances.
pub fn solve(problem: &SocpProblem) -> ClarabelResult {
    solve_with(problem, &Settings::default())
}

fn to_clarabel(m: &Csc) -> CscMatrix<f64> {
    CscMatrix::new(
        m.nrows,
        m.ncols,
        m.colptr.clone(),
        m.rowval.clone(),
        m.nzval.clone(),
    )
}

/// `[top; bottom]` in compressed sparse columns.
fn stack(top: &Csc, bottom: &Csc) -> CscMatrix<f64> {
    let n = top.ncols.max(bottom.ncols);
    let mut colptr = Vec::with_capacity(n + 1);
    let mut rowval = Vec::with_capacity(top.nnz() + bottom.nnz());
    let mut nzval = Vec::with_capacity(top.nnz() + bottom.nnz());
    colptr.push(0);
    for j in 0..n {
        for (m, offset) in [(top, 0), (bottom, top.nrows)] {
            if j < m.ncols {
                for k in m.colptr[j]..m.colptr[j + 1] {
                    rowval.push(m.rowval[k] + offset);
                    nzval.push(m.nzval[k]);
                }
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(top.nrows + bottom.nrows, n, colptr, rowval, nzval)
}
