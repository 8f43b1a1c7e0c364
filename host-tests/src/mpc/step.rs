//! Per-step MPC solvers: each keeps its problem set up and changes only the
//! runtime data (`b` from the measured state, `c` from the reference
//! window) before every solve.

use clarabel::solver::{DefaultSolver, IPSolver};
use codegen::socp::{HostSolver, SocpProblem};
use solver_core::conic::{Settings, Status};

use super::{NU, NX, fill_b, fill_c, first_input, hover_qp, step_settings};
use crate::clarabel_ref;

/// What one MPC step returns.
#[derive(Clone, Copy, Debug)]
pub struct StepOutcome {
    /// Solver status.
    pub status: Status,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Objective (without the constant reference term).
    pub objective: f64,
    /// First input `u_0`, applied to the plant.
    pub u0: [f64; NU],
}

/// A solver of the MPC QP of one horizon, re-solved every step.
pub trait StepSolver {
    /// Number of state knots `N`.
    fn horizon(&self) -> usize;
    /// Solves for measured state `x0` and references `refs[k - 1] = r_k`.
    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome;
    /// Decision vector of the last step.
    fn solution(&self) -> &[f64];
    /// A new closed loop begins: the next step must not start from the
    /// last one's solution.
    fn restart(&mut self) {}
}

/// Clarabel (through its Rust crate), set up once; each step updates `q`
/// and `b` in place (no new factorization analysis).
pub struct ClarabelStep {
    horizon: usize,
    solver: DefaultSolver<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    p: usize,
}

impl ClarabelStep {
    /// Sets up Clarabel for the horizon with `settings` (ours, copied
    /// field by field).
    ///
    /// # Errors
    /// Clarabel's message when it rejects the problem.
    pub fn new(horizon: usize, settings: &Settings<f64>) -> Result<Self, String> {
        let problem = hover_qp(horizon);
        let p = problem.p;
        let solver = clarabel_ref::setup(&problem, settings)?;
        Ok(ClarabelStep {
            horizon,
            b: problem.b.iter().chain(&problem.h).copied().collect(),
            c: problem.c.clone(),
            solver,
            p,
        })
    }
}

impl StepSolver for ClarabelStep {
    fn horizon(&self) -> usize {
        self.horizon
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        fill_b(x0, &mut self.b[..self.p]);
        fill_c(refs, &mut self.c);
        let updated = self
            .solver
            .update_q(&self.c)
            .and_then(|()| self.solver.update_b(&self.b));
        if updated.is_err() {
            return StepOutcome {
                status: Status::InvalidInput,
                iterations: 0,
                objective: f64::NAN,
                u0: [0.0; NU],
            };
        }
        self.solver.solve();
        let sol = &self.solver.solution;
        StepOutcome {
            status: clarabel_ref::map_status(sol.status),
            iterations: sol.iterations as usize,
            objective: sol.obj_val,
            u0: first_input(&sol.x),
        }
    }

    fn solution(&self) -> &[f64] {
        &self.solver.solution.x
    }
}

/// The `solver-core` runtime over heap-backed pattern slices (any horizon,
/// the same method and settings as a generated crate).
pub struct HostStep {
    horizon: usize,
    solver: HostSolver,
}

impl HostStep {
    /// Analyzes the horizon's KKT pattern; solves with [`step_settings`].
    ///
    /// # Errors
    /// The analysis error, which would be a defect of the builder.
    pub fn new(horizon: usize) -> Result<Self, String> {
        Self::with_settings(horizon, step_settings())
    }

    /// As [`HostStep::new`], with `settings`.
    ///
    /// # Errors
    /// The analysis error, which would be a defect of the builder.
    pub fn with_settings(horizon: usize, settings: Settings<f64>) -> Result<Self, String> {
        let mut solver = HostSolver::new(hover_qp(horizon)).map_err(|e| e.to_string())?;
        solver.settings = settings;
        Ok(HostStep { horizon, solver })
    }

    /// The underlying solver (settings, problem).
    pub fn solver_mut(&mut self) -> &mut HostSolver {
        &mut self.solver
    }
}

impl StepSolver for HostStep {
    fn horizon(&self) -> usize {
        self.horizon
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        let problem: &mut SocpProblem = self.solver.problem_mut();
        fill_b(x0, &mut problem.b);
        fill_c(refs, &mut problem.c);
        let info = self.solver.solve();
        StepOutcome {
            status: info.status,
            iterations: info.iterations,
            objective: info.objective,
            u0: first_input(self.solver.x()),
        }
    }

    fn solution(&self) -> &[f64] {
        self.solver.x()
    }
}
