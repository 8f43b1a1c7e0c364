//! The generated SCvx solver of the planar 3-link arm (point to point, fixed
//! time, minimum effort): it converges with the settings of its problem
//! file, and the solution, propagated through dynamics written out here
//! independently of the generator, reaches the target at rest with the
//! joint limits and the floor holding between the nodes.

use host_tests::scvx_check::{IterationLog, Trajectory, big_stack, propagate};
use solver_core::scvx::{Hold, NoObserver, Status};
use three_link_arm::model::{self, NU, NX};
use three_link_arm::solver::Solver;

const L: [f64; 3] = [1.0, 0.8, 0.5];
const Q_LIMIT: [f64; 3] = [std::f64::consts::PI, 2.4, 2.0];
const RATE_LIMIT: f64 = 5.0;

fn tip(q: &[f64]) -> [f64; 2] {
    let (a1, a12, a123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
    [
        L[0] * a1.cos() + L[1] * a12.cos() + L[2] * a123.cos(),
        L[0] * a1.sin() + L[1] * a12.sin() + L[2] * a123.sin(),
    ]
}

/// The arm's equations of motion (joint states and the effort integral),
/// dilated by `s`; the CTCS state is not integrated (its rate is left 0).
fn arm(x: &[f64], u: &[f64], s: f64, f: &mut [f64]) {
    let (a1, a12, a123) = (x[0], x[0] + x[1], x[0] + x[1] + x[2]);
    let g = 9.81;
    let gravity = [
        g * (3.0 * L[0] * a1.cos() + 2.0 * L[1] * a12.cos() + L[2] * a123.cos()),
        g * (2.0 * L[1] * a12.cos() + L[2] * a123.cos()),
        g * L[2] * a123.cos(),
    ];
    f.fill(0.0);
    for j in 0..3 {
        f[j] = s * x[3 + j];
        f[3 + j] = s * (u[j] - gravity[j] - 0.1 * x[3 + j]);
    }
    f[model::STATE_RUNNING_COST.start] = s * 1e-3 * u.iter().map(|t| t * t).sum::<f64>();
}

#[test]
fn arm_reaches_the_target_at_rest_within_its_limits() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let mut log = IterationLog::default();
        let sum = s.solve(&mut log);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.iterations <= 40, "{sum:?}");
        assert!(sum.max_violation < 1e-6, "{sum:?}");
        assert!(sum.max_virtual_control < 1e-6, "{sum:?}");
        let x = s.states();
        let cost = model::STATE_RUNNING_COST.start;
        // the objective is the effort integral at the last node
        let last = s.state(model::NODES - 1).unwrap();
        assert!((sum.objective - last[cost]).abs() < 1e-9);
        // the tip is at the target (nodal), the arm at rest
        let t = tip(last);
        let target = s.params.target;
        assert!(
            (t[0] - target[0]).abs() < 1e-6 && (t[1] - target[1]).abs() < 1e-6,
            "{t:?}"
        );
        let traj = Trajectory {
            nx: NX,
            nu: NU,
            x,
            u: s.controls(),
            s: s.dilations(),
            foh: s.settings.hold == Hold::Foh,
        };
        let floor = s.params.floor;
        let prop = propagate(&traj, 2000, arm, |x, u| {
            let mut worst = floor - tip(x)[1];
            for j in 0..3 {
                worst = worst.max(x[j].abs() - Q_LIMIT[j]);
                worst = worst.max(x[3 + j].abs() - RATE_LIMIT);
                worst = worst.max(u[j].abs() - model::CONTROL_UPPER[j].unwrap());
            }
            worst
        });
        eprintln!("{prop:?}");
        // nodal defects of the independent propagation (the CTCS state is
        // not integrated here: its defect is its increment, below 1e-3)
        assert!(prop.max_defect < 1e-3, "{prop:?}");
        let end = &prop.final_state;
        let t = tip(end);
        assert!(
            (t[0] - target[0]).abs() < 1e-3 && (t[1] - target[1]).abs() < 1e-3,
            "{t:?}"
        );
        for rate in &end[3..6] {
            assert!(rate.abs() < 1e-3, "final rate {rate}");
        }
        assert!(
            (end[cost] - last[cost]).abs() < 1e-3 * last[cost],
            "{prop:?}"
        );
        // between the nodes: joint and rate limits and the floor (the CTCS
        // tolerance 1e-9 on the integral of the squared excess admits a
        // brief excursion of a few milliradians past a joint limit)
        assert!(prop.max_path_violation < 1e-2, "{prop:?}");
    });
}

#[test]
fn a_moved_target_is_reached_after_a_warm_re_solve() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        assert_eq!(s.solve(&mut NoObserver).status, Status::Converged);
        s.params.target = [-1.0, 1.4];
        let sum = s.solve(&mut NoObserver);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let t = tip(s.state(model::NODES - 1).unwrap());
        assert!(
            (t[0] + 1.0).abs() < 1e-6 && (t[1] - 1.4).abs() < 1e-6,
            "{t:?}"
        );
    });
}

#[test]
fn unreachable_target_never_converges_and_nan_is_invalid_input() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.settings.max_iterations = 30;
        // farther than the arm's length 2.3
        s.params.target = [0.0, 3.0];
        let sum = s.solve(&mut NoObserver);
        assert_ne!(sum.status, Status::Converged, "{sum:?}");
        let mut s = Box::new(Solver::new());
        s.params.floor = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}
