//! The stage-wise Riccati interior-point method (`solver_core::lqip`) on
//! the MPC problem, as a [`StepSolver`] of any horizon `H + 1`.

use solver_core::lqip::{Bounds, Dynamics, Model, Settings, Solver};

use super::step::{StepOutcome, StepSolver};
use super::{A, B, NU, NX, Q_DIAG, R_DIAG, U_MAX, X_MAX, u_index, x_index};

/// The model of `linear_mpc.md` (canonical terminal weight `Q`) in
/// the scalar `T`.
pub fn model<T: solver_core::Float>() -> Model<T, NX, NU> {
    let f = T::from_f64;
    let mut a = [[T::ZERO; NX]; NX];
    let mut b = [[T::ZERO; NU]; NX];
    let mut q = [[T::ZERO; NX]; NX];
    let mut r = [[T::ZERO; NU]; NU];
    for i in 0..NX {
        for j in 0..NX {
            a[i][j] = f(A[i][j]);
        }
        for j in 0..NU {
            b[i][j] = f(B[i][j]);
        }
        q[i][i] = f(Q_DIAG[i]);
    }
    for i in 0..NU {
        r[i][i] = f(R_DIAG[i]);
    }
    Model {
        a,
        b,
        q,
        q_terminal: q,
        r,
        x_bounds: Bounds {
            lower: [Some(f(-X_MAX)); NX],
            upper: [Some(f(X_MAX)); NX],
        },
        u_bounds: Bounds {
            lower: [Some(f(-U_MAX)); NU],
            upper: [Some(f(U_MAX)); NU],
        },
    }
}

/// The per-step settings: complementarity at `1e-13`, residuals at
/// `1e-10`. The cost is flat along weakly active input bounds, so without
/// polishing the inputs of the saturated hover transient (N = 20) are only
/// as accurate as the complementarity (2.3e-6 from Clarabel at 1e-12 with
/// a gap of `1e-11`). In the closed loops every step ends on a polished
/// point (zero complementarity): the inputs lie within 5.1e-8 of Clarabel
/// at 1e-12, shifted or cold, at these settings and at `1e-8` alike.
pub fn step_settings() -> Settings<f64> {
    Settings {
        tol_feas: 1e-10,
        tol_gap_abs: 1e-13,
        tol_gap_rel: 1e-13,
        ..Settings::new()
    }
}

/// `solver_core::lqip` with `H` stages (horizon `H + 1`), on the heap.
/// Each step after the first starts from the last solution shifted one
/// stage ([`Solver::solve_shifted`]) unless made [`RiccatiStep::cold`].
pub struct RiccatiStep<const H: usize> {
    solver: Box<Solver<f64, NX, NU, H>>,
    z: Vec<f64>,
    shifted: bool,
    /// The next step starts cold (a new closed loop).
    fresh: bool,
}

impl<const H: usize> RiccatiStep<H> {
    /// A solver of the MPC model with [`step_settings`].
    pub fn new() -> Self {
        Self::with_settings(step_settings())
    }

    /// As [`RiccatiStep::new`] with `settings`.
    pub fn with_settings(settings: Settings<f64>) -> Self {
        RiccatiStep {
            solver: Box::new(Solver::new(model(), settings)),
            z: vec![0.0; (NX + NU) * H],
            shifted: true,
            fresh: true,
        }
    }

    /// Every step starts cold ([`Solver::solve`]).
    pub fn cold(mut self) -> Self {
        self.shifted = false;
        self
    }

    /// The solver.
    pub fn solver_mut(&mut self) -> &mut Solver<f64, NX, NU, H> {
        &mut self.solver
    }
}

impl<const H: usize> Default for RiccatiStep<H> {
    fn default() -> Self {
        Self::new()
    }
}

/// Writes the runtime data of one step into an `lqip` solver: `x_0` and
/// `q_k = -Q r_k` (missing references count as zero).
pub fn set_step_data<T: solver_core::Float, const H: usize, D: Dynamics<T, NX, NU>>(
    solver: &mut Solver<T, NX, NU, H, D>,
    x0: &[f64; NX],
    refs: &[[f64; NX]],
) {
    for (dst, v) in solver.x0_mut().iter_mut().zip(x0) {
        *dst = T::from_f64(*v);
    }
    let q_lin = solver.q_lin_mut();
    for (k, q) in q_lin.iter_mut().enumerate() {
        let r = refs.get(k).copied().unwrap_or([0.0; NX]);
        for ((dst, w), ri) in q.iter_mut().zip(Q_DIAG).zip(r) {
            *dst = T::from_f64(-w * ri);
        }
    }
}

/// Solves one step, from the last solution shifted one stage when
/// `shifted` and not `fresh` (the first step of a loop), and writes the
/// decision vector into `z`.
fn solve_step<const H: usize, D: Dynamics<f64, NX, NU>>(
    solver: &mut Solver<f64, NX, NU, H, D>,
    shifted: bool,
    fresh: &mut bool,
    z: &mut Vec<f64>,
) -> StepOutcome {
    let info = if shifted && !*fresh {
        solver.solve_shifted()
    } else {
        solver.solve()
    };
    *fresh = false;
    decision_vector(solver, z);
    StepOutcome {
        status: info.status,
        iterations: info.iterations,
        objective: info.objective,
        u0: solver.first_input(),
    }
}

/// The decision vector `z = [u_0, x_1, ..., u_{N-2}, x_{N-1}]` of an
/// `lqip` solution.
pub fn decision_vector<T: solver_core::Float, const H: usize, D: Dynamics<T, NX, NU>>(
    solver: &Solver<T, NX, NU, H, D>,
    z: &mut Vec<f64>,
) {
    z.clear();
    z.resize((NX + NU) * H, 0.0);
    for k in 0..H {
        for i in 0..NU {
            z[u_index(k) + i] = solver.inputs()[k][i].to_f64();
        }
        for i in 0..NX {
            z[x_index(k + 1) + i] = solver.states()[k][i].to_f64();
        }
    }
}

impl<const H: usize> StepSolver for RiccatiStep<H> {
    fn horizon(&self) -> usize {
        H + 1
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        set_step_data(&mut self.solver, x0, refs);
        solve_step(&mut self.solver, self.shifted, &mut self.fresh, &mut self.z)
    }

    fn solution(&self) -> &[f64] {
        &self.z
    }

    fn restart(&mut self) {
        self.fresh = true;
    }
}

/// The committed generated crate `linear_mpc_riccati` (N = 20) as a
/// [`StepSolver`], with its default settings tightened to the per-step
/// tolerances ([`step_settings`]); shifted starts as [`RiccatiStep`].
pub struct GeneratedRiccatiStep {
    solver: Box<linear_mpc_riccati::Solver>,
    z: Vec<f64>,
    shifted: bool,
    /// The next step starts cold (a new closed loop).
    fresh: bool,
}

/// Horizon of the generated crate `linear_mpc_riccati`.
pub const GENERATED_RICCATI_HORIZON: usize = linear_mpc_riccati::HORIZON;

impl GeneratedRiccatiStep {
    /// The crate's solver with [`step_settings`].
    pub fn new() -> Self {
        Self::with_settings(step_settings())
    }

    /// The crate's solver with `settings`.
    pub fn with_settings(settings: Settings<f64>) -> Self {
        let mut solver = Box::new(linear_mpc_riccati::new_solver());
        *solver.settings_mut() = settings;
        GeneratedRiccatiStep {
            solver,
            z: Vec::new(),
            shifted: true,
            fresh: true,
        }
    }

    /// Every step starts cold ([`Solver::solve`]).
    pub fn cold(mut self) -> Self {
        self.shifted = false;
        self
    }

    /// The crate's solver with its own default settings (1e-8).
    pub fn with_crate_settings() -> Self {
        Self::with_settings(linear_mpc_riccati::SETTINGS)
    }

    /// The generated solver.
    pub fn solver_mut(&mut self) -> &mut linear_mpc_riccati::Solver {
        &mut self.solver
    }
}

impl Default for GeneratedRiccatiStep {
    fn default() -> Self {
        Self::new()
    }
}

impl StepSolver for GeneratedRiccatiStep {
    fn horizon(&self) -> usize {
        GENERATED_RICCATI_HORIZON
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        let mut reference = [[0.0; NX]; linear_mpc_riccati::STAGES];
        for (dst, r) in reference.iter_mut().zip(refs) {
            *dst = *r;
        }
        self.solver.set_tracking(x0, &reference);
        solve_step(&mut self.solver, self.shifted, &mut self.fresh, &mut self.z)
    }

    fn solution(&self) -> &[f64] {
        &self.z
    }

    fn restart(&mut self) {
        self.fresh = true;
    }
}
