//! The flatness guess of the 6-DoF race against the straight-line guess:
//! both solves converge, and the iteration counts and final times are
//! printed (they are reported in the README).

use host_tests::flat_guess;
use quadrotor_racing::model::{self, NODES};
use quadrotor_racing::solver::Solver;
use solver_core::scvx::{NoObserver, Status};

#[test]
fn flatness_guess_passes_the_gates_and_respects_the_limits() {
    let params = model::Params::DEFAULT;
    // at the race's fixed node timing the limits need a longer flight than
    // the time bound allows, so the guess takes the bound
    let tf = flat_guess::final_time(&params).unwrap();
    let ratio =
        flat_guess::limit_ratio(&flat_guess::race_polynomial(&params, tf).unwrap(), 4000).unwrap();
    let feasible = flat_guess::limit_feasible_time(&params, 100.0)
        .unwrap()
        .unwrap();
    let at = flat_guess::limit_ratio(
        &flat_guess::race_polynomial(&params, feasible).unwrap(),
        4000,
    )
    .unwrap();
    println!(
        "flat guess: tf = {tf:.3} s, limit ratio {ratio:.1}; limit-feasible from {feasible:.3} s (ratio {at:.5})"
    );
    assert_eq!(tf, flat_guess::TIME_MAX);
    assert!(ratio > 1.0 && feasible > flat_guess::TIME_MAX);
    assert!(at <= 1.0 + 1e-6 && at > 0.99, "ratio {at}");
    let poly = flat_guess::race_polynomial(&params, tf).unwrap();
    let (x, u) = flat_guess::race_guess(&params, tf).unwrap();
    for (i, g) in params.gates.iter().enumerate() {
        let r = &x[2 * (i + 1)][model::STATE_R];
        for a in 0..3 {
            assert!((r[a] - g[a]).abs() < 1e-9, "gate {i}");
        }
    }
    // the nodes satisfy the flat dynamics: thrust along body z gives the
    // acceleration of the polynomial (checked through the generated model)
    for k in 0..NODES {
        let mut f = [0.0; model::NX];
        model::dynamics(&x[k], &u[k], 1.0, &params, &mut f);
        let t = tf * k as f64 / (NODES - 1) as f64;
        let acc = poly.evaluate(t, 2).unwrap();
        for a in 0..3 {
            assert!((f[3 + a] - acc[a]).abs() < 1e-9, "node {k}");
        }
    }
}

/// Runs `f` on a thread with a stack large enough for the solver struct.
fn big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn race_from_flatness_and_straight_guesses() {
    big_stack(race_both_ways);
}

fn race_both_ways() {
    let run = |guess: flat_guess::Guess| {
        let mut s = Box::new(Solver::new());
        let tf0 = flat_guess::apply_to(&mut *s, guess).unwrap();
        let r = s.solve(&mut NoObserver);
        println!(
            "{guess:?}: guess tf {tf0:?}, status {:?}, {} iterations, tf = {:.4} s, max virtual control {:.2e}",
            r.status, r.iterations, r.final_time, r.max_virtual_control
        );
        r
    };
    let straight = run(flat_guess::Guess::Straight);
    let flat = run(flat_guess::Guess::Flatness);
    assert_eq!(straight.status, Status::Converged);
    assert_eq!(flat.status, Status::Converged);
    assert!(flat.final_time <= flat_guess::TIME_MAX + 1e-6);
    // the flat guess at shorter final times
    for tf in [22.0, 20.0] {
        let params = model::Params::DEFAULT;
        let (x, u) = flat_guess::race_guess(&params, tf).unwrap();
        let mut s = Box::new(Solver::new());
        s.set_guess(&x, &u, tf);
        let r = s.solve(&mut NoObserver);
        println!(
            "Flatness at tf {tf}: status {:?}, {} iterations, tf = {:.4} s",
            r.status, r.iterations, r.final_time
        );
    }
}
