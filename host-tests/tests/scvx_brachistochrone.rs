//! The generated SCvx solver of the brachistochrone against the cycloid.

use host_tests::scvx_check::{IterationLog, big_stack};
use solver_core::scvx::{Hold, Status};

/// Minimum descent time from (0, 0) to a point `dx` across and `dy` below
/// under gravity `g`: the cycloid `x = a (t - sin t)`, `y = a (1 - cos t)`
/// through the target, time `sqrt(a / g) * t_end`.
fn cycloid_time(dx: f64, dy: f64, g: f64) -> f64 {
    // solve (t - sin t) / (1 - cos t) = dx / dy for t in (0, 2 pi) by bisection
    let ratio = dx / dy;
    let (mut lo, mut hi) = (1e-9, 2.0 * std::f64::consts::PI - 1e-9);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let f = (mid - mid.sin()) / (1.0 - mid.cos()) - ratio;
        if f > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    let a = dy / (1.0 - t.cos());
    (a / g).sqrt() * t
}

#[test]
fn cycloid_reference_matches_the_published_value() {
    let t = cycloid_time(10.0, 5.0, 9.81);
    assert!((t - 1.801295).abs() < 1e-6, "{t}");
}

macro_rules! solve_with {
    ($krate:ident, $hold:expr) => {
        big_stack(move || {
            let mut s = Box::new($krate::solver::Solver::new());
            // the problem files' own settings; only the hold varies
            s.settings.hold = $hold;
            let sum = s.solve(&mut IterationLog::default());
            eprintln!("{} {:?}: {sum:?}", stringify!($krate), $hold);
            (sum.status, sum.final_time, sum.iterations)
        })
    };
}

fn check_foh(result: (Status, f64, usize)) {
    let exact = cycloid_time(10.0, 5.0, 9.81);
    let (status, tf, iterations) = result;
    assert_eq!(status, Status::Converged);
    let rel = (tf - exact).abs() / exact;
    assert!(rel < 1e-3, "tf {tf} vs {exact}: {rel:.2e}");
    // measured 12, 19 and 25 for 10, 20 and 40 nodes; a loop that creeps
    // towards the optimum takes 45 to 130
    assert!(iterations <= 35, "{iterations} iterations");
}

#[test]
fn foh_matches_the_cycloid_with_10_nodes() {
    check_foh(solve_with!(brachistochrone_n10, Hold::Foh));
}

#[test]
fn foh_matches_the_cycloid_with_20_nodes() {
    check_foh(solve_with!(brachistochrone, Hold::Foh));
}

#[test]
fn foh_matches_the_cycloid_with_40_nodes() {
    check_foh(solve_with!(brachistochrone_n40, Hold::Foh));
}

/// Zero-order hold restricts the control to steps, so its optimum lies
/// above the cycloid's and approaches it as the grid refines.
#[test]
fn zoh_approaches_the_cycloid_from_above() {
    let exact = cycloid_time(10.0, 5.0, 9.81);
    let mut prev = f64::INFINITY;
    for r in [
        solve_with!(brachistochrone_n10, Hold::Zoh),
        solve_with!(brachistochrone, Hold::Zoh),
        solve_with!(brachistochrone_n40, Hold::Zoh),
    ] {
        let (status, tf, _) = r;
        assert_eq!(status, Status::Converged);
        assert!(
            tf > exact * (1.0 - 1e-4),
            "ZOH {tf} below the cycloid {exact}"
        );
        assert!(tf < prev, "ZOH {tf} did not improve on {prev}");
        prev = tf;
    }
    assert!((prev - exact) / exact < 1e-2, "ZOH with 40 nodes: {prev}");
}
