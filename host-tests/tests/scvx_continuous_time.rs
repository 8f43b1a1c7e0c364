//! Continuous-time accuracy of converged SCvx solutions: the node controls
//! propagated interval by interval with 2000 RK4 steps (independent of the
//! solver's discretization) must reach the next node within the defect
//! tolerance, each state scaled by its bounds as the solver scales it.
//!
//! The loop's accuracy check at convergence (the convergence test repeated
//! on the integration with twice the substeps, the substeps doubled when it
//! fails, see `solver_core::scvx::MAX_SUBSTEP_FACTOR`) is what these tests
//! exercise: the race from the flatness guess ends at a trajectory that the
//! problem file's 10 substeps integrate to within 1e-5 of its nodes while
//! the exact flow misses them by metres.

use host_tests::scvx_check::{Trajectory, big_stack, propagate};
use solver_core::scvx::{Hold, NoObserver, Status};

/// Steps per interval of the independent propagation.
const FINE: usize = 2000;

/// Largest nodal defect over all intervals and states, each state over its
/// scale `max(1, (hi - lo) / 2)`, of the node controls propagated with
/// `steps` RK4 steps per interval.
fn scaled_defect(
    traj: &Trajectory<'_>,
    steps: usize,
    lower: &[Option<f64>],
    upper: &[Option<f64>],
    dynamics: &dyn Fn(&[f64], &[f64], f64, &mut [f64]),
) -> f64 {
    let (nx, nu) = (traj.nx, traj.nu);
    let n1 = traj.s.len();
    let scale: Vec<f64> = lower
        .iter()
        .zip(upper)
        .map(|(l, h)| match (l, h) {
            (Some(l), Some(h)) => ((h - l) / 2.0).max(1.0),
            _ => 1.0,
        })
        .collect();
    let mut worst: f64 = 0.0;
    for k in 0..n1 {
        // one interval on its own: the dilation carries the interval length
        let s = [traj.s[k] / n1 as f64];
        let p = propagate(
            &Trajectory {
                nx,
                nu,
                x: &traj.x[k * nx..(k + 2) * nx],
                u: &traj.u[k * nu..(k + 2) * nu],
                s: &s,
                foh: traj.foh,
            },
            steps,
            |x, u, sd, f| dynamics(x, u, sd, f),
            |_, _| f64::NEG_INFINITY,
        );
        let next = &traj.x[(k + 1) * nx..(k + 2) * nx];
        for i in 0..nx {
            worst = worst.max((p.final_state[i] - next[i]).abs() / scale[i]);
        }
    }
    worst
}

/// The race from the minimum-snap flatness guess: before the accuracy
/// check it ended `Converged` with the nodes up to 9 m off the exact flow
/// (the 10 substeps integrated its fast rotations wrongly); now the loop
/// refines the integration and the exact flow reaches the nodes.
#[test]
fn the_race_from_the_flatness_guess_reaches_its_nodes_under_fine_integration() {
    use quadrotor_racing::model::{self, NU, NX};
    big_stack(|| {
        let mut s = Box::new(quadrotor_racing::solver::Solver::new());
        host_tests::flat_guess::apply(&mut s).expect("flatness guess");
        let sum = s.solve(&mut NoObserver);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged, "{sum:?}");
        let p = s.params;
        let dynamics = |x: &[f64], u: &[f64], sd: f64, f: &mut [f64]| {
            let (x, u, f): (&[f64; NX], &[f64; NU], &mut [f64; NX]) = (
                x.try_into().unwrap(),
                u.try_into().unwrap(),
                f.try_into().unwrap(),
            );
            model::dynamics(x, u, sd, &p, f);
        };
        let traj = Trajectory {
            nx: NX,
            nu: NU,
            x: s.states(),
            u: s.controls(),
            s: s.dilations(),
            foh: s.settings.hold == Hold::Foh,
        };
        let (lo, hi) = (&model::STATE_LOWER, &model::STATE_UPPER);
        let fine = scaled_defect(&traj, FINE, lo, hi, &dynamics);
        let coarse = scaled_defect(&traj, s.settings.substeps, lo, hi, &dynamics);
        eprintln!("scaled defect: {fine:.3e} with {FINE} steps, {coarse:.3e} with the setting's");
        // the exact flow: within the defect tolerance (twice, for the
        // truncation error left in the doubled integration)
        assert!(fine <= 2.0 * s.settings.tol_defect, "{fine:.3e}");
        // and the setting's substeps alone would not have seen it: they
        // integrate this trajectory wrongly by more than the tolerance
        assert!(coarse > 10.0 * s.settings.tol_defect, "{coarse:.3e}");
        // every gate passed, within the bounds, minimum time in the range of
        // the straight-line guess's solve
        assert!(sum.max_violation < 1e-6, "{sum:?}");
        assert!(
            sum.final_time > 20.0 && sum.final_time <= 24.0 + 1e-9,
            "{sum:?}"
        );
    });
}
