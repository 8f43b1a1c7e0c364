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
//! the exact flow misses them by metres, and every other cold start passes
//! the check with its own substeps.

use host_tests::scvx_check::{Trajectory, big_stack, propagate};
use solver_core::scvx::{Hold, NoObserver, Status};

/// Steps per interval of the independent propagation.
const FINE: usize = 2000;

/// The dilated dynamics `f(x, u, s)` written into the last argument.
type DynamicsFn<'a> = &'a dyn Fn(&[f64], &[f64], f64, &mut [f64]);

/// Largest nodal defect over all intervals and states, each state over its
/// scale `max(1, (hi - lo) / 2)`, of the node controls propagated with
/// `steps` RK4 steps per interval.
fn scaled_defect(
    traj: &Trajectory<'_>,
    steps: usize,
    lower: &[Option<f64>],
    upper: &[Option<f64>],
    dynamics: DynamicsFn<'_>,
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

/// The largest RK4 substeps any subproblem of a solve was built with.
#[derive(Default)]
struct Substeps(usize);

impl solver_core::scvx::Observer<f64> for Substeps {
    fn on_iteration(&mut self, _: &solver_core::scvx::IterationRecord<f64>) {}
    fn on_subproblem(&mut self, r: &solver_core::scvx::SubproblemRecord<'_, f64>) {
        self.0 = self.0.max(r.substeps);
    }
}

/// Cold start of `$krate`: (status, largest substeps used, the setting).
macro_rules! substeps_of {
    ($krate:ident) => {
        big_stack(|| {
            let mut s = Box::new($krate::solver::Solver::new());
            let mut seen = Substeps::default();
            let sum = s.solve(&mut seen);
            (sum.status, seen.0, s.settings.substeps)
        })
    };
}

/// Every problem's cold start but the 1000-obstacle field passes the
/// accuracy check with its file's substeps: the check changes no result
/// there (it refines only where the integration is too coarse, as for the
/// race from the flatness guess).
#[test]
fn every_cold_start_passes_the_accuracy_check_with_its_own_substeps() {
    let runs = [
        ("quadrotor_racing", substeps_of!(quadrotor_racing)),
        ("los_racing", substeps_of!(los_racing)),
        ("target_tracking", substeps_of!(target_tracking)),
        ("obstacle_avoidance", substeps_of!(obstacle_avoidance)),
        ("brachistochrone", substeps_of!(brachistochrone)),
        ("brachistochrone_n10", substeps_of!(brachistochrone_n10)),
        ("brachistochrone_n40", substeps_of!(brachistochrone_n40)),
        ("dubins_car", substeps_of!(dubins_car)),
        ("parking", substeps_of!(parking)),
        ("three_link_arm", substeps_of!(three_link_arm)),
        ("powered_descent", substeps_of!(powered_descent)),
        ("obstacle_field_10", substeps_of!(obstacle_field_10)),
        ("obstacle_field_100", substeps_of!(obstacle_field_100)),
    ];
    for (name, (status, used, setting)) in runs {
        eprintln!("{name}: {status:?}, substeps used {used}, setting {setting}");
        assert_eq!(status, Status::Converged, "{name}");
        assert_eq!(used, setting, "{name}");
    }
}

/// The 1000-obstacle field's brief grazes of the allowance (1e-10) need
/// finer steps than its file's 10 (measured: 80).
#[test]
fn the_obstacle_field_is_refined() {
    let (status, used, setting) = substeps_of!(obstacle_field);
    eprintln!("{status:?}, substeps used {used}, setting {setting}");
    assert_eq!(status, Status::Converged);
    assert!(used > setting && used <= setting * solver_core::scvx::MAX_SUBSTEP_FACTOR);
}

/// The race from the flatness guess does need the refinement (measured:
/// up to the limit, 160).
#[test]
fn the_race_from_the_flatness_guess_is_refined() {
    let (status, used, setting) = big_stack(|| {
        let mut s = Box::new(quadrotor_racing::solver::Solver::new());
        host_tests::flat_guess::apply(&mut s).expect("flatness guess");
        let mut seen = Substeps::default();
        let sum = s.solve(&mut seen);
        (sum.status, seen.0, s.settings.substeps)
    });
    eprintln!("{status:?}, substeps used {used}, setting {setting}");
    assert_eq!(status, Status::Converged);
    assert!(used > setting && used <= setting * solver_core::scvx::MAX_SUBSTEP_FACTOR);
}
