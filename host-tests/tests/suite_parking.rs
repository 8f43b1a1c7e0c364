//! The generated SCvx solver of kinematic-bicycle parallel parking: it
//! converges to a reverse maneuver into the gap, and the solution,
//! propagated through the bicycle equations written out here, ends parked
//! with every disc of the car clear of the parked cars and above the curb
//! between the nodes.

use host_tests::scvx_check::{IterationLog, Trajectory, big_stack, box_violation, propagate};
use parking::model::{self, NU, NX};
use parking::solver::Solver;
use solver_core::scvx::{Hold, NoObserver, Status};

const WHEELBASE: f64 = 2.5;
const CLEARANCE: f64 = 2.0;

/// Rear-axle position, heading and speed under acceleration and steering
/// angle, dilated by `s`; the CTCS state is left constant.
fn bicycle(x: &[f64], u: &[f64], s: f64, f: &mut [f64]) {
    f.fill(0.0);
    f[0] = s * x[3] * x[2].cos();
    f[1] = s * x[3] * x[2].sin();
    f[2] = s * x[3] * u[1].tan() / WHEELBASE;
    f[3] = s * u[0];
}

/// Worst of the keep-out, curb and state-box constraints (positive:
/// violated).
fn path(x: &[f64], p: &model::Params) -> f64 {
    let rear = [x[0], x[1]];
    let front = [x[0] + WHEELBASE * x[2].cos(), x[1] + WHEELBASE * x[2].sin()];
    let boxes = box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..4);
    let mut worst = (p.curb - rear[1]).max(p.curb - front[1]).max(boxes);
    for o in &p.obstacles {
        for c in [rear, front] {
            let d = ((c[0] - o[0]).powi(2) + (c[1] - o[1]).powi(2)).sqrt();
            worst = worst.max(CLEARANCE - d);
        }
    }
    worst
}

#[test]
fn car_parks_in_the_gap_without_touching_the_parked_cars() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let sum = s.solve(&mut IterationLog::default());
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.iterations <= 60, "{sum:?}");
        assert!(sum.max_violation < 1e-6, "{sum:?}");
        // the car backs in: the speed is negative along the way and the
        // nose turns away from the curb before straightening
        let x = s.states();
        let nodes = || (0..model::NODES).map(|k| s.state(k).unwrap());
        assert!(nodes().any(|n| n[3] < -1.0), "never reverses");
        assert!(nodes().any(|n| n[2] > 0.3), "never turns in");
        let params = s.params;
        let prop = propagate(
            &Trajectory {
                nx: NX,
                nu: NU,
                x,
                u: s.controls(),
                s: s.dilations(),
                foh: s.settings.hold == Hold::Foh,
            },
            2000,
            bicycle,
            |x, _| path(x, &params),
        );
        eprintln!("{prop:?}");
        assert!(prop.max_defect < 1e-3, "{prop:?}");
        let end = &prop.final_state;
        assert!(
            (end[0] - 1.75).abs() < 1e-3 && end[1].abs() < 1e-3,
            "{end:?}"
        );
        assert!(end[2].abs() < 1e-3 && end[3].abs() < 1e-3, "{end:?}");
        assert!(prop.max_path_violation < 1e-2, "{prop:?}");
    });
}

#[test]
fn warm_re_solve_never_makes_the_maneuver_slower() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let first = s.solve(&mut NoObserver);
        assert_eq!(first.status, Status::Converged);
        // the step tolerance stops the loop while the final time can still
        // creep down; a warm re-solve continues from there
        let again = s.solve(&mut NoObserver);
        eprintln!("{first:?}\n{again:?}");
        assert_eq!(again.status, Status::Converged);
        assert!(again.final_time <= first.final_time + 1e-9, "{again:?}");
    });
}

#[test]
fn nan_curb_is_invalid_input() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.params.curb = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}
