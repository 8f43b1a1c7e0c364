//! The SCvx end-game (`endgame_step`, `endgame_tolerance`,
//! `endgame_refine`): the subproblem after a small step is solved to the
//! end-game tolerance on the integration with twice the substeps. The host
//! runtime (the generated crates' loop) is checked in lockstep against the
//! reference, against the reference running the same end-game rule with
//! RK4, and against the adaptive reference, which the end-game must
//! approach more closely than the plain loop.

use host_tests::reference::lockstep::{Capture, Tolerances, compare_iterations};
use host_tests::reference::problem::Integrator;
use host_tests::reference::{self, Problem};
use host_tests::registry::source_path;
use host_tests::tool::host::HostProblem;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-12)
}

#[test]
fn the_endgame_refines_the_last_subproblems_and_matches_the_reference() {
    let file = source_path("brachistochrone");
    let mut host = HostProblem::from_file(&file).expect("problem");
    let substeps = host.settings.substeps;

    let mut plain = host.initial_state();
    let plain_summary = host.solve(&mut plain, &mut Capture::default());

    let endgame_step = 100.0 * host.settings.tol_trust_region;
    host.settings.endgame_step = endgame_step;
    host.settings.endgame_conic = host.settings.conic.with_tolerance(1e-10);
    host.settings.endgame_refine = true;
    let mut state = host.initial_state();
    let mut cap = Capture::default();
    let summary = host.solve(&mut state, &mut cap);
    assert_eq!(summary.status.as_str(), "Converged");

    // the subproblem after a step at most endgame_step is built on twice
    // the substeps, every other one on the setting
    assert_eq!(cap.snapshots.len(), cap.records.len());
    let mut refined = 0;
    for (t, snap) in cap.snapshots.iter().enumerate() {
        let after_small_step = t > 0 && cap.records[t - 1].step <= endgame_step;
        let expected = if after_small_step {
            2 * substeps
        } else {
            substeps
        };
        assert_eq!(snap.substeps, expected, "iteration {}", snap.iteration);
        refined += usize::from(after_small_step);
    }
    assert!(refined >= 2, "{refined} end-game subproblems");

    // every iteration, refined or not, against the reference's own
    // integration at the recorded substeps and its Clarabel solve
    let pb = Problem::from_file(&file).expect("reference problem");
    let rep = host
        .structure
        .layout
        .with_layout(|lay| compare_iterations(&pb, lay, &cap, &Tolerances::default(), None));
    assert!(
        rep.first.is_none(),
        "{}",
        rep.first.map(|d| d.to_string()).unwrap_or_default()
    );

    // the reference loop with RK4 and the same end-game rule takes the same
    // path
    let mut rk4 = pb.clone();
    rk4.settings.integrator = Integrator::Rk4 { substeps };
    rk4.settings.endgame_step = endgame_step;
    rk4.settings.endgame_refine = true;
    let same = reference::solve(&rk4, None);
    assert_eq!(same.status.as_str(), "Converged");
    assert_eq!(same.iterations, summary.iterations);
    let path = rel(summary.objective, same.objective);
    assert!(path < 1e-9, "objective {path:.2e} from the RK4 reference");

    // against the adaptive reference (measured: 1.6e-9 plain, 2.6e-11
    // with the end-game, in the same 19 iterations)
    let exact = reference::solve(&pb, None);
    assert_eq!(exact.status.as_str(), "Converged");
    let before = rel(plain_summary.objective, exact.objective);
    let after = rel(summary.objective, exact.objective);
    println!(
        "objective vs the adaptive reference: plain {before:.2e} in {} iterations, end-game {after:.2e} in {}",
        plain_summary.iterations, summary.iterations
    );
    assert!(
        after < 0.1 * before && after < 1e-10,
        "plain {before:.2e}, end-game {after:.2e}"
    );
    assert!(summary.iterations <= plain_summary.iterations);
}

#[test]
fn without_an_endgame_step_every_subproblem_uses_the_setting() {
    let host = HostProblem::from_file(&source_path("brachistochrone")).expect("problem");
    assert_eq!(
        host.settings.endgame_step, 0.0,
        "off unless the file sets it"
    );
    let mut state = host.initial_state();
    let mut cap = Capture::default();
    let summary = host.solve(&mut state, &mut cap);
    assert_eq!(summary.status.as_str(), "Converged");
    assert!(
        cap.snapshots
            .iter()
            .all(|s| s.substeps == host.settings.substeps)
    );
}
