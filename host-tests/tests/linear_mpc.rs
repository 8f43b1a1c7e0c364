//! Linear MPC (`shared/problems/linear_mpc.md`): the cold hover solve
//! against the published optimum and Clarabel, and the closed loops
//! (figure-eight with and without velocity, saturated hover recovery) with
//! the solver re-solved at every step on runtime data, each step's input
//! checked against Clarabel's answer for the same measured state.

use host_tests::clarabel_ref;
use host_tests::mpc::generated::{GENERATED_HORIZON, GeneratedStep};
use host_tests::mpc::scenario::{STEPS, Scenario, simulate};
use host_tests::mpc::step::{ClarabelStep, HostStep, StepOutcome, StepSolver};
use host_tests::mpc::{self, NU, NX, U_MAX};
use solver_core::conic::{Settings, Status};

/// Clarabel's settings for the reference answers: ours (the per-step
/// settings, every tolerance at 1e-10).
fn reference_settings() -> Settings<f64> {
    mpc::step_settings()
}

/// Published optimum of the cold hover solve (Clarabel at 1e-10): N, J*,
/// u0*, active input bounds.
const COLD: [(usize, f64, [f64; NU], usize); 3] = [
    (10, 2166.158745, [0.5, 0.5, 0.5, 0.5], 20),
    (20, 4004.949602, [0.491296, 0.470525, 0.5, 0.5], 38),
    (30, 4987.126581, [0.489948, 0.454590, 0.5, 0.5], 50),
];

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn cold_hover_solve_matches_the_published_optimum_and_clarabel() {
    for (horizon, j_star, u0_star, active) in COLD {
        let mut ours = HostStep::new(horizon).expect("analysis");
        let refs = vec![mpc::HOVER_REFERENCE; horizon - 1];
        let out = ours.step(&mpc::HOVER_X0, &refs);
        assert_eq!(out.status, Status::Solved, "N = {horizon}");
        // J* counts the reference term 1/2 r'Qr that the QP leaves out; it
        // is printed to 6 decimals, and the solve stops at a 1e-8 relative gap
        let constant = mpc::reference_constant(horizon, &mpc::HOVER_REFERENCE);
        let j = out.objective + constant;
        assert!(
            (j - j_star).abs() < 1e-4,
            "N = {horizon}: J = {j} against {j_star}"
        );
        assert!(
            max_abs_diff(&out.u0, &u0_star) < 1e-6,
            "N = {horizon}: u0 = {:?} against {u0_star:?}",
            out.u0
        );
        // the solve leaves active inputs within 2e-6 of the bound, the next largest
        // is 0.19 inside (N = 10)
        let (on_bound, inputs) = mpc::active_input_bounds(horizon, ours.solution(), 1e-5);
        assert_eq!(on_bound, active, "N = {horizon}: active input bounds");
        assert_eq!(inputs, NU * (horizon - 1));

        let reference = clarabel_ref::solve_with(&mpc::hover_qp(horizon), &reference_settings());
        assert_eq!(reference.status, Status::Solved);
        assert!((reference.objective + constant - j_star).abs() < 1e-5);
        let dz = max_abs_diff(ours.solution(), &reference.x);
        assert!(dz < 1e-6, "N = {horizon}: max |z - z_clarabel| = {dz:e}");
    }
}

#[test]
fn generated_crate_solves_the_cold_problem_like_the_host_runtime() {
    // the crate's default data is the cold hover problem of N = 20
    let mut generated = GeneratedStep::new();
    let info = generated.solver_mut().solve();
    assert_eq!(info.status, Status::Solved);
    let mut host = HostStep::new(GENERATED_HORIZON).expect("analysis");
    let refs = vec![mpc::HOVER_REFERENCE; GENERATED_HORIZON - 1];
    let out = host.step(&mpc::HOVER_X0, &refs);
    assert_eq!(out.iterations, info.iterations);
    assert!(max_abs_diff(generated.solution(), host.solution()) < 1e-12);
    // and setting the same data through the step API changes nothing
    let again = generated.step(&mpc::HOVER_X0, &refs);
    assert_eq!(again.iterations, info.iterations);
    let constant = mpc::reference_constant(GENERATED_HORIZON, &mpc::HOVER_REFERENCE);
    assert!((again.objective + constant - 4004.949602).abs() < 1e-4);
}

/// Runs `ours` and, at every step and for the same measured state and
/// window, Clarabel at 1e-10; records the largest input difference.
struct Checked<S> {
    ours: S,
    clarabel: ClarabelStep,
    worst_du: f64,
    clarabel_iterations: Vec<usize>,
}

impl<S: StepSolver> StepSolver for Checked<S> {
    fn horizon(&self) -> usize {
        self.ours.horizon()
    }

    fn step(&mut self, x0: &[f64; NX], refs: &[[f64; NX]]) -> StepOutcome {
        let ours = self.ours.step(x0, refs);
        let theirs = self.clarabel.step(x0, refs);
        assert_eq!(theirs.status, Status::Solved, "Clarabel step");
        self.worst_du = self.worst_du.max(max_abs_diff(&ours.u0, &theirs.u0));
        self.clarabel_iterations.push(theirs.iterations);
        ours
    }

    fn solution(&self) -> &[f64] {
        self.ours.solution()
    }
}

fn checked<S: StepSolver>(ours: S) -> Checked<S> {
    let horizon = ours.horizon();
    Checked {
        ours,
        clarabel: ClarabelStep::new(horizon, &reference_settings()).expect("Clarabel setup"),
        worst_du: 0.0,
        clarabel_iterations: Vec::new(),
    }
}

/// Ideal closed-loop position RMS of `linear_mpc.md` (exact canonical MPC).
fn ideal_rms(horizon: usize, scenario: Scenario) -> f64 {
    let row = match horizon {
        10 => [0.4427, 0.5803, 1.5958],
        20 => [0.0547, 0.2012, 0.6864],
        30 => [0.0513, 0.1494, 0.6830],
        _ => unreachable!("no published figure for N = {horizon}"),
    };
    match scenario {
        Scenario::Fig8v => row[0],
        Scenario::Fig8 => row[1],
        Scenario::Hover => row[2],
    }
}

fn check_closed_loop<S: StepSolver>(ours: S, scenario: Scenario, du_tol: f64) {
    let horizon = ours.horizon();
    let mut solver = checked(ours);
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
    let ideal = ideal_rms(horizon, scenario);
    assert!(
        (run.tracking_rms - ideal).abs() < 1e-3,
        "N = {horizon} {name}: tracking RMS {} against {ideal}",
        run.tracking_rms
    );
    // every applied input stays within its box (up to the solve tolerance)
    for s in &run.steps {
        assert!(s.u0.iter().all(|u| u.abs() <= U_MAX + 1e-7));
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
}

#[test]
fn generated_crate_closed_loop_fig8v() {
    check_closed_loop(GeneratedStep::new(), Scenario::Fig8v, 1e-6);
}

#[test]
fn generated_crate_closed_loop_fig8() {
    check_closed_loop(GeneratedStep::new(), Scenario::Fig8, 1e-6);
}

#[test]
fn generated_crate_closed_loop_hover_recovery() {
    check_closed_loop(GeneratedStep::new(), Scenario::Hover, 1e-6);
}

#[test]
fn runtime_closed_loops_at_horizons_10_and_30() {
    for horizon in [10, 30] {
        for scenario in Scenario::ALL {
            // N = 30's hover transient agrees to 3e-6 (measured), the others to 1e-6
            check_closed_loop(HostStep::new(horizon).expect("analysis"), scenario, 1e-5);
        }
    }
}
