//! A heap-backed solver for one conic problem, over the same `solver-core`
//! runtime that generated crates use.

use super::analysis::{KktAnalysis, analyze};
use super::error::SocpError;
use super::problem::SocpProblem;
use solver_core::conic::{self, ConicObserver, Info, NoObserver, Settings, SolutionMut, Status};

/// Owns a problem, its KKT analysis, the workspace and the outputs; every
/// solve reuses them, so [`HostSolver::solve`] allocates nothing.
#[derive(Clone, Debug)]
pub struct HostSolver {
    problem: SocpProblem,
    /// Copy of the problem the analysis was made for (its structure is
    /// compared before every solve).
    structure: SocpProblem,
    analysis: KktAnalysis,
    work: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    s: Vec<f64>,
    /// Settings used by the next solve (Clarabel's defaults initially).
    pub settings: Settings<f64>,
}

impl HostSolver {
    /// Analyzes the problem's KKT structure and allocates all storage.
    /// Values are not checked here: a NaN or infinity gives
    /// [`Status::InvalidInput`](conic::Status::InvalidInput) at solve time.
    ///
    /// # Errors
    /// A [`SocpError`] when the problem structure is invalid.
    pub fn new(problem: SocpProblem) -> Result<Self, SocpError> {
        let analysis = analyze(&problem)?;
        Ok(Self::build(problem, analysis))
    }

    /// Uses a precomputed analysis (for example one with another ordering).
    ///
    /// # Errors
    /// [`SocpError::Pattern`] when the analysis does not fit the problem's
    /// dimensions.
    pub fn with_analysis(problem: SocpProblem, analysis: KktAnalysis) -> Result<Self, SocpError> {
        problem.check_structure()?;
        let d = analysis.dims();
        let fits = d.n == problem.n
            && d.p == problem.p
            && d.m == problem.m
            && d.l == problem.l
            && d.num_soc == problem.q.len()
            && d.nnz_p == problem.p_upper.as_ref().map_or(0, |p| p.nnz())
            && d.nnz_a == problem.a.nnz()
            && d.nnz_g == problem.g.nnz();
        if !fits {
            return Err(SocpError::Pattern(conic::PatternError::Mismatch));
        }
        Ok(Self::build(problem, analysis))
    }

    fn build(problem: SocpProblem, analysis: KktAnalysis) -> Self {
        let d = analysis.dims();
        HostSolver {
            work: vec![0.0; d.workspace_len()],
            x: vec![0.0; d.n],
            y: vec![0.0; d.p],
            z: vec![0.0; d.m],
            s: vec![0.0; d.m],
            structure: problem.clone(),
            problem,
            analysis,
            settings: Settings::default(),
        }
    }

    /// Solves with the current data and settings.
    pub fn solve(&mut self) -> Info<f64> {
        self.solve_with(&mut NoObserver)
    }

    /// Solves, reporting every iteration to `observer`.
    pub fn solve_with<O: ConicObserver<f64>>(&mut self, observer: &mut O) -> Info<f64> {
        if !self.problem.same_structure(&self.structure) {
            for v in [&mut self.x, &mut self.y, &mut self.z, &mut self.s] {
                v.fill(0.0);
            }
            return Info {
                status: Status::InvalidInput,
                iterations: 0,
                objective: 0.0,
                dual_objective: 0.0,
                gap_abs: 0.0,
                gap_rel: 0.0,
                res_primal: 0.0,
                res_dual: 0.0,
            };
        }
        let pattern = self.analysis.pattern();
        let mut out = SolutionMut {
            x: &mut self.x,
            y: &mut self.y,
            z: &mut self.z,
            s: &mut self.s,
        };
        conic::solve(
            &pattern,
            &self.problem.as_problem(),
            &self.settings,
            &mut self.work,
            &mut out,
            observer,
        )
    }

    /// Primal solution of the last solve.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// Equality multipliers of the last solve.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Conic multipliers of the last solve.
    pub fn z(&self) -> &[f64] {
        &self.z
    }

    /// Conic slacks of the last solve.
    pub fn s(&self) -> &[f64] {
        &self.s
    }

    /// The problem being solved.
    pub fn problem(&self) -> &SocpProblem {
        &self.problem
    }

    /// Mutable access to the data values. The sparsity, sizes and cones
    /// must stay as they are; a changed structure gives
    /// [`Status::InvalidInput`] at the next solve.
    pub fn problem_mut(&mut self) -> &mut SocpProblem {
        &mut self.problem
    }

    /// The KKT analysis in use.
    pub fn analysis(&self) -> &KktAnalysis {
        &self.analysis
    }
}
