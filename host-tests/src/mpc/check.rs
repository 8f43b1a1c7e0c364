//! The closed-loop check of the MPC test suites: a per-step solver run on a
//! scenario beside Clarabel, with the properties of `linear_mpc.md`
//! asserted (every step `Solved`, `u0` against Clarabel's, tracking RMS
//! against the ideal closed loop, input boxes, saturation share).

use solver_core::conic::{Settings, Status};

use super::scenario::{STEPS, Scenario, simulate};
use super::step::{ClarabelStep, StepOutcome, StepSolver};
use super::{NU, NX, U_MAX};

/// Ideal closed-loop position RMS of `linear_mpc.md` (exact canonical MPC);
/// `None` for a horizon without a published figure.
pub fn ideal_rms(horizon: usize, scenario: Scenario) -> Option<f64> {
    let row = match horizon {
        10 => [0.4427, 0.5803, 1.5958],
        20 => [0.0547, 0.2012, 0.6864],
        30 => [0.0513, 0.1494, 0.6830],
        _ => return None,
    };
    Some(match scenario {
        Scenario::Fig8v => row[0],
        Scenario::Fig8 => row[1],
        Scenario::Hover => row[2],
    })
}

/// Runs `ours` and, at every step and for the same measured state and
/// window, Clarabel; records the largest input difference.
struct Checked<S> {
    ours: S,
    clarabel: ClarabelStep,
    worst_du: f64,
}

impl<S: StepSolver> StepSolver for Checked<S> {
    fn horizon(&self) -> usize {
        self.ours.horizon()
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        let ours = self.ours.step(x0, refs);
        let theirs = self.clarabel.step(x0, refs);
        assert_eq!(theirs.status, Status::Solved, "Clarabel step");
        let du = ours
            .u0
            .iter()
            .zip(&theirs.u0)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        self.worst_du = self.worst_du.max(du);
        ours
    }

    fn solution(&self) -> &[f64] {
        self.ours.solution()
    }

    fn restart(&mut self) {
        self.ours.restart();
    }
}

/// Runs the closed loop of `ours` on `scenario` with Clarabel at
/// `clarabel` beside it and asserts: every step `Solved`, `|u0 -
/// u0_clarabel| < du_tol`, tracking RMS within 1e-3 of the ideal closed
/// loop, every applied input within its box up to `box_tol`, no input on a
/// bound on the figure-eights and 6-9 % on the hover recovery. Returns the
/// iterations per step.
///
/// # Panics
/// When a property fails (this is a test helper).
pub fn check_closed_loop<S: StepSolver>(
    ours: S,
    scenario: Scenario,
    clarabel: &Settings<f64>,
    du_tol: f64,
    box_tol: f64,
) -> Vec<usize> {
    let horizon = ours.horizon();
    let mut solver = Checked {
        ours,
        clarabel: ClarabelStep::new(horizon, clarabel).expect("Clarabel setup"),
        worst_du: 0.0,
    };
    let run = simulate(&mut solver, scenario, STEPS);
    let name = scenario.name();
    assert_eq!(run.steps.len(), STEPS);
    for (k, s) in run.steps.iter().enumerate() {
        assert_eq!(s.status, Status::Solved, "N = {horizon} {name}: step {k}");
    }
    assert!(
        solver.worst_du < du_tol,
        "N = {horizon} {name}: max |u0 - u0_clarabel| = {:e}",
        solver.worst_du
    );
    let ideal = ideal_rms(horizon, scenario)
        .unwrap_or_else(|| panic!("no published figure for N = {horizon}"));
    assert!(
        (run.tracking_rms - ideal).abs() < 1e-3,
        "N = {horizon} {name}: tracking RMS {} against {ideal}",
        run.tracking_rms
    );
    for s in &run.steps {
        assert!(s.u0.iter().all(|u| u.abs() <= U_MAX + box_tol));
    }
    let saturated = run
        .steps
        .iter()
        .flat_map(|s| s.u0)
        .filter(|u| u.abs() > U_MAX - 1e-6)
        .count();
    let fraction = saturated as f64 / (NU * STEPS) as f64;
    match scenario {
        // "No input bound is reached."
        Scenario::Fig8v | Scenario::Fig8 => assert_eq!(saturated, 0, "{name}"),
        // "6-9 % of the applied inputs lie on a bound."
        Scenario::Hover => assert!(
            (0.06..=0.09).contains(&fraction),
            "N = {horizon} hover: {fraction} of the inputs on a bound"
        ),
    }
    run.steps.iter().map(|s| s.iterations).collect()
}
