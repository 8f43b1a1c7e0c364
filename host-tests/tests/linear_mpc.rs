//! Linear MPC (`shared/problems/linear_mpc.md`): the cold hover solve
//! against the published optimum and Clarabel, and the closed loops
//! (figure-eight with and without velocity, saturated hover recovery) with
//! the solver re-solved at every step on runtime data, each step's input
//! checked against Clarabel's answer for the same measured state.

use host_tests::clarabel_ref;
use host_tests::mpc::check;
use host_tests::mpc::generated::{GENERATED_HORIZON, GeneratedStep};
use host_tests::mpc::scenario::Scenario;
use host_tests::mpc::step::{HostStep, StepSolver};
use host_tests::mpc::{self, NU};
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

/// The closed loop of `ours` on `scenario` against Clarabel at
/// [`reference_settings`] ([`check::check_closed_loop`]).
fn check_closed_loop<S: StepSolver>(ours: S, scenario: Scenario, du_tol: f64) {
    check::check_closed_loop(ours, scenario, &reference_settings(), du_tol, 1e-7);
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
