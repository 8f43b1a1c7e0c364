//! The generated SCvx solver of the quadrotor gate race: convergence to the
//! published time, the propagated trajectory, warm start, runtime
//! parameters and invalid input.

use host_tests::scvx_check::{
    IterationLog, Propagation, Trajectory, big_stack, box_violation, propagate_with_ctcs,
};
use quadrotor_racing::model::{self, NODES, NU, NX};
use quadrotor_racing::solver::{self, Eval, Solver};
use solver_core::scvx::{self, Buffers, Hold, NoObserver, Status};

const PUBLISHED_TF: f64 = 23.5961;

fn check(s: &Solver) -> Propagation {
    let p = s.params;
    let traj = Trajectory {
        nx: NX,
        nu: NU,
        x: s.states(),
        u: s.controls(),
        s: s.dilations(),
        foh: s.settings.hold == Hold::Foh,
    };
    // the CTCS path constraints of this problem: the boxes of the user states
    propagate_with_ctcs(
        &traj,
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
        |x, _| box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..13),
    )
}

#[test]
fn race_converges_to_the_published_time_and_holds_between_nodes() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let mut t = IterationLog::default();
        let sum = s.solve(&mut t);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert_eq!(t.0.len(), sum.iterations);
        let rel = (sum.final_time - PUBLISHED_TF).abs() / PUBLISHED_TF;
        assert!(rel < 0.01, "final time {} ({rel:.2e} off)", sum.final_time);
        assert!((s.final_time() - sum.final_time).abs() < 1e-12);
        assert!(sum.max_violation < 1e-6, "{sum:?}");
        // every gate is passed at its node, as the convex constraint says
        for (g, &(node, elem)) in model::CONSTRAINTS[0].at.iter().enumerate() {
            let x = s.state(node).unwrap();
            let c = s.params.gates[elem];
            assert_eq!(g, elem);
            assert!((x[0] - c[0]).abs() <= 1e-4 + 1e-7, "gate {g}: x {}", x[0]);
            assert!((x[1] - c[1]).abs() <= 2.5 + 1e-7, "gate {g}: y {}", x[1]);
            assert!((x[2] - c[2]).abs() <= 2.5 + 1e-7, "gate {g}: z {}", x[2]);
        }
        let prop = check(&s);
        eprintln!("{prop:?}");
        // nodal defects from an independent fine integration
        assert!(prop.max_defect < 1e-3, "nodal defect {}", prop.max_defect);
        // true inter-node violation of the CTCS boxes (the CTCS tolerance
        // admits an integral of 1e-4 of the squared excess per interval)
        assert!(
            prop.max_path_violation < 2e-3,
            "path violation {} at t = {}",
            prop.max_path_violation,
            prop.worst_time
        );
        assert!(prop.max_ctcs_increment < 1e-3, "{prop:?}");
        // closed loop: back at the start
        for i in 0..3 {
            assert!((prop.final_state[i] - model::FINAL_STATE[i].unwrap()).abs() < 1e-3);
        }
    });
}

#[test]
fn warm_start_from_a_converged_solution_takes_at_most_two_iterations() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let first = s.solve(&mut NoObserver);
        assert_eq!(first.status, Status::Converged);
        let again = s.solve(&mut NoObserver);
        eprintln!("{first:?}\n{again:?}");
        assert_eq!(again.status, Status::Converged);
        assert!(again.iterations <= 2, "{again:?}");
        // the step tolerance stops the loop while the time still creeps
        // down slowly, so the warm solve may shave a little more off
        let change = (again.final_time - first.final_time) / first.final_time;
        assert!((-5e-3..=1e-9).contains(&change), "{change:.2e}");
    });
}

#[test]
fn moving_a_gate_and_resolving_passes_the_moved_gate() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        assert_eq!(s.solve(&mut NoObserver).status, Status::Converged);
        // move gate 4 (node 10) by 5 m in y and re-solve from the old solution
        s.params.gates[4][1] += 5.0;
        let sum = s.solve(&mut IterationLog::default());
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let x = s.state(10).unwrap();
        let c = s.params.gates[4];
        assert!((x[0] - c[0]).abs() <= 1e-4 + 1e-7);
        assert!((x[1] - c[1]).abs() <= 2.5 + 1e-7, "y {} vs {}", x[1], c[1]);
        assert!(sum.max_violation < 1e-6);
        let prop = check(&s);
        assert!(prop.max_defect < 1e-3, "{prop:?}");
    });
}

#[test]
fn zero_order_hold_converges_too() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.settings.hold = Hold::Zoh;
        let sum = s.solve(&mut NoObserver);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let prop = check(&s);
        assert!(prop.max_defect < 1e-3, "{prop:?}");
        assert!(prop.max_path_violation < 2e-3, "{prop:?}");
    });
}

#[test]
fn nan_parameter_is_invalid_input() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.params.gates[2][0] = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
        let mut s = Box::new(Solver::new());
        s.set_initial_state(&[f64::INFINITY; NX]);
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
        let mut s = Box::new(Solver::new());
        s.settings.trust_region_weight = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}

#[test]
fn lower_above_upper_is_invalid_input() {
    big_stack(|| {
        let mut bad = model::STATE_UPPER;
        bad[2] = Some(10.0); // z upper below its lower bound 15
        let mut lay = solver::LAYOUT;
        lay.state_upper = &bad;
        let params = model::Params::DEFAULT;
        let mut x: Vec<f64> = model::STATE_GUESS.iter().flatten().copied().collect();
        let mut u: Vec<f64> = model::CONTROL_GUESS.iter().flatten().copied().collect();
        let mut sd = vec![24.0; NODES - 1];
        let mut work = vec![0.0; solver::WORK_LEN];
        let x0: Vec<f64> = model::INITIAL_STATE
            .iter()
            .map(|v| v.unwrap_or(0.0))
            .collect();
        let xf: Vec<f64> = model::FINAL_STATE
            .iter()
            .map(|v| v.unwrap_or(0.0))
            .collect();
        let mut buffers = |work: &mut Vec<f64>| {
            let b = Buffers {
                x: &mut x,
                u: &mut u,
                s: &mut sd,
                initial: &x0,
                final_: &xf,
                work,
            };
            scvx::solve(
                &lay,
                &solver::PATTERN,
                &Eval(&params),
                &solver::default_settings(),
                b,
                &mut NoObserver,
            )
            .status
        };
        assert_eq!(buffers(&mut work), Status::InvalidInput);
        // a short workspace is invalid input as well, never a panic
        let mut short = vec![0.0; 10];
        assert_eq!(buffers(&mut short), Status::InvalidInput);
    });
}
