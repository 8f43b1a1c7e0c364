//! Bound rows (orthant rows of `G` with one entry) eliminated from the
//! factored KKT system, the analysis default: every family instance solves
//! to Clarabel's answer, at the default tolerances and at tight ones (where
//! refining against the reduced system alone had ended `AlmostSolved`), and
//! to the answer with every row kept.

use codegen::socp::{
    AnalysisOptions, HostSolver, Ordering, SocpProblem, analyze_with, analyze_with_options,
};
use host_tests::compare::{Comparison, OurResult};
use host_tests::conic_checks::{Residuals, relative_gap};
use host_tests::{clarabel_ref, families};
use solver_core::conic::{Settings, Status};

/// Solves with the bound rows eliminated; returns the answer and the
/// number of eliminated rows.
fn solve_eliminated(problem: &SocpProblem, settings: &Settings<f64>) -> (OurResult, usize) {
    let options = AnalysisOptions {
        eliminate_bounds: true,
        ..AnalysisOptions::default()
    };
    let analysis = analyze_with_options(problem, &options).expect("analysis");
    let nb = analysis.dims().nb;
    let mut solver = HostSolver::with_analysis(problem.clone(), analysis).expect("solver");
    solver.settings = *settings;
    let info = solver.solve();
    let ours = OurResult {
        info,
        x: solver.x().to_vec(),
        y: solver.y().to_vec(),
        z: solver.z().to_vec(),
        s: solver.s().to_vec(),
    };
    (ours, nb)
}

/// Ours with the bounds eliminated against Clarabel at `settings`.
fn compare(problem: &SocpProblem, settings: &Settings<f64>) -> (Comparison, usize) {
    let (ours, nb) = solve_eliminated(problem, settings);
    let theirs = clarabel_ref::solve_with(problem, settings);
    let residuals = Residuals::of(problem, &ours.x, &ours.y, &ours.z, &ours.s);
    let gap = relative_gap(ours.info.objective, theirs.objective);
    let c = Comparison {
        ours,
        theirs,
        residuals,
        gap,
    };
    (c, nb)
}

#[test]
fn every_family_instance_agrees_with_clarabel() {
    let settings = Settings::default();
    let mut failures = Vec::new();
    let mut eliminated = 0;
    for (name, problem) in families::all() {
        let (c, nb) = compare(&problem, &settings);
        eliminated += nb;
        println!(
            "{name:14} {nb:5} bound rows  ours {:?} {:2} it  Clarabel {:2} it  gap {:.1e}",
            c.ours.info.status, c.ours.info.iterations, c.theirs.iterations, c.gap
        );
        if let Err(e) = c.check(1e-6, 1e-6) {
            failures.push(format!("{name}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(eliminated > 1000, "only {eliminated} bound rows eliminated");
}

/// At gap and feasibility tolerances of 1e-10 the multipliers of active
/// bounds must be recovered to that accuracy: each instance with bound
/// rows ends `Solved` within 1e-9 of Clarabel's objective.
#[test]
fn tight_tolerances_solve_with_the_bounds_eliminated() {
    let settings = Settings {
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        ..Settings::default()
    };
    let mut failures = Vec::new();
    for (name, problem) in families::all() {
        let (c, nb) = compare(&problem, &settings);
        if nb == 0 || c.theirs.status != Status::Solved {
            continue;
        }
        println!(
            "{name:14} {nb:5} bound rows  ours {:?} {:2} it  Clarabel {:?} {:2} it  gap {:.1e}",
            c.ours.info.status, c.ours.info.iterations, c.theirs.status, c.theirs.iterations, c.gap
        );
        if c.ours.info.status != Status::Solved || c.gap.is_nan() || c.gap > 1e-9 {
            failures.push(format!("{name}: {}", c.summary()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The same answer with the rows kept and eliminated.
#[test]
fn eliminated_and_kept_bounds_give_the_same_solution() {
    let settings = Settings::default();
    for (name, problem) in families::all() {
        let (elim, nb) = solve_eliminated(&problem, &settings);
        if nb == 0 {
            continue;
        }
        let every_row = analyze_with(&problem, &Ordering::Amd).expect("analysis");
        assert_eq!(every_row.dims().nb, 0);
        let mut kept = HostSolver::with_analysis(problem.clone(), every_row).expect("solver");
        let info = kept.solve();
        assert_eq!(elim.info.status, info.status, "{name}");
        let scale = kept.x().iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let dx = elim
            .x
            .iter()
            .zip(kept.x())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            dx <= 1e-5 * scale,
            "{name}: |dx| {dx:.2e} (|x| {scale:.2e})"
        );
    }
}
