//! The closed loop both runners drive: the hover recovery of
//! `shared/problems/linear_mpc.md` (start `[0, 1, 0, 0.2, 0, 0, 0.1, 0, ...]`,
//! reference `[0, 0, 2, 0, ...]` at every knot) for [`STEPS`] steps. The
//! first step solves from a cold start, the others warm-start from the
//! shifted previous solution; the plant advances with the crate's own `A`
//! and `B` and the first input of each solve.

use case::{A, B, NU, NX, Real, STAGES, Solver};
use solver_core::lqip::{Info, Status};

/// Closed-loop steps per run.
pub const STEPS: usize = 10;

/// Outcome of one closed-loop step.
#[derive(Clone, Copy)]
pub struct Step {
    /// Solver information of the step's solve.
    pub info: Info<Real>,
    /// The input applied to the plant.
    pub u0: [Real; NU],
}

/// Runs the loop on `solver` (the crate's data: model, settings).
pub fn run(solver: &mut Solver) -> [Option<Step>; STEPS] {
    let mut x: [Real; NX] = [0.0; NX];
    x[1] = 1.0;
    x[3] = 0.2;
    x[6] = 0.1;
    let mut goal: [Real; NX] = [0.0; NX];
    goal[2] = 2.0;
    let reference = [goal; STAGES];
    let mut out = [None; STEPS];
    for (k, slot) in out.iter_mut().enumerate() {
        solver.set_tracking(&x, &reference);
        let info = if k == 0 {
            solver.solve()
        } else {
            solver.solve_shifted()
        };
        let u0 = solver.first_input();
        let mut next = [0.0; NX];
        for ((n, a), b) in next.iter_mut().zip(&A).zip(&B) {
            let ax: Real = a.iter().zip(&x).map(|(p, q)| p * q).sum();
            let bu: Real = b.iter().zip(&u0).map(|(p, q)| p * q).sum();
            *n = ax + bu;
        }
        x = next;
        *slot = Some(Step { info, u0 });
    }
    out
}

/// Overall status: `Solved` when every step is, else the first other one
/// (`AlmostSolved` included).
pub fn status(steps: &[Option<Step>; STEPS]) -> &'static str {
    steps
        .iter()
        .flatten()
        .map(|s| s.info.status)
        .find(|s| *s != Status::Solved)
        .map_or("Solved", |s| s.as_str())
}

/// Interior-point iterations over all steps.
pub fn iterations(steps: &[Option<Step>; STEPS]) -> usize {
    steps.iter().flatten().map(|s| s.info.iterations).sum()
}

/// Objective of the last step.
pub fn objective(steps: &[Option<Step>; STEPS]) -> Real {
    steps
        .iter()
        .flatten()
        .last()
        .map_or(Real::NAN, |s| s.info.objective)
}
