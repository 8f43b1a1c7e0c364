//! Bound rows (orthant rows of `G` with one entry) eliminated from the
//! factored KKT system, the analysis default (the default-tolerance
//! agreement with Clarabel is `conic_families`): at tight tolerances, where
//! refining against the reduced system alone had ended `AlmostSolved`, and
//! against the solve that keeps every row.

use codegen::socp::{HostSolver, Ordering, analyze, analyze_with};
use host_tests::{compare, families};
use solver_core::conic::{Settings, Status};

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
        let nb = analyze(&problem).expect("analysis").dims().nb;
        let c = compare::solve_both_with(&problem, &settings).expect("solve");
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

/// The same answer with the rows eliminated (the default) and kept.
#[test]
fn eliminated_and_kept_bounds_give_the_same_solution() {
    let mut eliminated = 0;
    for (name, problem) in families::all() {
        let nb = analyze(&problem).expect("analysis").dims().nb;
        if nb == 0 {
            continue;
        }
        eliminated += nb;
        let mut elim = HostSolver::new(problem.clone()).expect("solver");
        let info_elim = elim.solve();
        let every_row = analyze_with(&problem, &Ordering::Amd).expect("analysis");
        assert_eq!(every_row.dims().nb, 0);
        let mut kept = HostSolver::with_analysis(problem.clone(), every_row).expect("solver");
        let info = kept.solve();
        assert_eq!(info_elim.status, info.status, "{name}");
        let scale = kept.x().iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let dx = elim
            .x()
            .iter()
            .zip(kept.x())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            dx <= 1e-5 * scale,
            "{name}: |dx| {dx:.2e} (|x| {scale:.2e})"
        );
    }
    assert!(eliminated > 1000, "only {eliminated} bound rows eliminated");
}
