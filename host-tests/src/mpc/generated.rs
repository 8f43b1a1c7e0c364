//! The committed generated crate `linear_mpc` (N = 20) as a
//! [`StepSolver`].

use solver_core::conic::{Settings, Status};

use super::step::{StepOutcome, StepSolver};
use super::{NU, NX, fill_b, fill_c, first_input, num_equalities, num_variables, step_settings};

/// The committed generated crate `linear_mpc` (N = 20), its data arrays
/// updated in place. The solver lives on the heap (its storage is
/// [`linear_mpc::STORAGE_BYTES`] bytes).
pub struct GeneratedStep {
    solver: Box<linear_mpc::Solver>,
    b: [f64; linear_mpc::P],
    c: [f64; linear_mpc::N],
}

/// Horizon of the generated crate `linear_mpc`.
pub const GENERATED_HORIZON: usize = 20;

const _: () = assert!(linear_mpc::N == 16 * (GENERATED_HORIZON - 1));

impl GeneratedStep {
    /// A solver holding the crate's default data (the cold hover problem),
    /// solving with [`step_settings`].
    pub fn new() -> Self {
        Self::with_settings(step_settings())
    }

    /// As [`GeneratedStep::new`], with `settings`.
    pub fn with_settings(settings: Settings<f64>) -> Self {
        let mut solver = Box::new(linear_mpc::Solver::new());
        *solver.settings_mut() = settings;
        GeneratedStep {
            solver,
            b: [0.0; linear_mpc::P],
            c: [0.0; linear_mpc::N],
        }
    }

    /// The generated solver.
    pub fn solver_mut(&mut self) -> &mut linear_mpc::Solver {
        &mut self.solver
    }
}

impl Default for GeneratedStep {
    fn default() -> Self {
        Self::new()
    }
}

impl StepSolver for GeneratedStep {
    fn horizon(&self) -> usize {
        GENERATED_HORIZON
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        debug_assert_eq!(num_variables(GENERATED_HORIZON), linear_mpc::N);
        debug_assert_eq!(num_equalities(GENERATED_HORIZON), linear_mpc::P);
        fill_b(x0, &mut self.b);
        fill_c(refs, &mut self.c);
        // lengths are the crate's own constants, so the setters cannot fail
        let set = self
            .solver
            .set_b(&self.b)
            .and_then(|()| self.solver.set_c(&self.c));
        if set.is_err() {
            return StepOutcome {
                status: Status::InvalidInput,
                iterations: 0,
                objective: f64::NAN,
                u0: [0.0; NU],
            };
        }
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
