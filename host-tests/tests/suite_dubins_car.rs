//! The generated SCvx solver of the minimum-time Dubins car (OpenSCvx data):
//! the straight line x = 0 clears the obstacle, so the minimum time is the
//! 4 m distance at the top speed, 0.4 s; the solver reaches it, below the
//! peer's 0.407531 s, and the propagated path stays clear of the obstacle.

use dubins_car::model::{self, NU, NX};
use dubins_car::solver::Solver;
use host_tests::scvx_check::{IterationLog, Trajectory, big_stack, propagate_with_ctcs};
use solver_core::scvx::{Hold, NoObserver, Status};

/// Distance over top speed: the straight path is feasible.
const ANALYTIC_TF: f64 = 0.4;
const PEER_TF: f64 = 0.407531;

fn propagated(s: &Solver) -> host_tests::scvx_check::Propagation {
    let p = s.params;
    propagate_with_ctcs(
        &Trajectory {
            nx: NX,
            nu: NU,
            x: s.states(),
            u: s.controls(),
            s: s.dilations(),
            foh: s.settings.hold == Hold::Foh,
        },
        2000,
        &model::CTCS_STATES,
        |x, u, sd, f| {
            let (x, u, f): (&[f64; NX], &[f64; NU], &mut [f64; NX]) = (
                x.try_into().unwrap(),
                u.try_into().unwrap(),
                f.try_into().unwrap(),
            );
            model::dynamics(x, u, sd, &p, f);
        },
        |x, _| {
            let d = ((x[0] - p.obstacle[0]).powi(2) + (x[1] - p.obstacle[1]).powi(2)).sqrt();
            p.radius - d
        },
    )
}

#[test]
fn car_reaches_the_analytic_minimum_time() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let sum = s.solve(&mut IterationLog::default());
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.iterations <= 30, "{sum:?}");
        assert!(
            (sum.final_time - ANALYTIC_TF).abs() < 1e-4,
            "tf {} (analytic {ANALYTIC_TF}, peer {PEER_TF})",
            sum.final_time
        );
        let prop = propagated(&s);
        eprintln!("{prop:?}");
        assert!(prop.max_defect < 1e-4, "{prop:?}");
        assert!(prop.max_path_violation < 0.0, "{prop:?}");
        assert!((prop.final_state[0]).abs() < 1e-4 && (prop.final_state[1] - 2.0).abs() < 1e-4);
    });
}

#[test]
fn an_obstacle_on_the_line_forces_a_detour_that_stays_clear() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        // centred just beside the straight line: the car must go around
        s.params.obstacle = [-0.8, 0.0];
        // the keep-out is active: a virtual-control weight well above the
        // cost weight keeps the penalty exact
        s.settings.virtual_control_weight = 1e3;
        let sum = s.solve(&mut NoObserver);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.final_time > ANALYTIC_TF + 1e-3, "{sum:?}");
        let prop = propagated(&s);
        eprintln!("{prop:?}");
        assert!(prop.max_defect < 1e-3, "{prop:?}");
        assert!(prop.max_path_violation < 1e-2, "{prop:?}");
    });
}
