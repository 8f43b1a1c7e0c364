//! The generated SCvx solver of the 6-DoF minimum-time flight past three
//! ellipsoidal keep-out zones (CTCS), with the problem file's settings: the
//! controls propagated through an independent, hand-written quadrotor model
//! must reach the nodes, and the continuous trajectory, not only the nodes,
//! must stay out of every zone and inside the state boxes.
//!
//! The peer reports tf = 1.50569 s for this problem. Its initial attitude and
//! rates are free and its final velocity is free, so a flight from rest at
//! the thrust limit covers the 20 m in about 1.0 s; the dilation lower bound
//! 1.2 (tf = mean dilation >= 1.2) is then the binding limit and this solver
//! finds a feasible flight at exactly that bound, below the peer's value.

use host_tests::scvx_check::{
    IterationLog, Propagation, Trajectory, big_stack, box_violation, propagate_with_ctcs,
};
use obstacle_avoidance::model::{self, NU, NX, Params};
use obstacle_avoidance::solver::Solver;
use solver_core::scvx::{Hold, NoObserver, Status};

const PEER_TF: f64 = 1.50569;

/// `1 - (r - c)' A (r - c)`, positive inside the zone.
fn inside(r: &[f64], c: &[f64; 3], a: &[[f64; 3]; 3]) -> f64 {
    let d = [r[0] - c[0], r[1] - c[1], r[2] - c[2]];
    let mut q = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            q += d[i] * a[i][j] * d[j];
        }
    }
    1.0 - q
}

fn zones(p: &Params, x: &[f64]) -> f64 {
    (0..3)
        .map(|i| inside(x, &p.centers[i], &p.shapes[i]))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The quadrotor of the problem description written out by hand (scalar
/// first quaternion, body to inertial; body rates; m = 1, J = I, gravity
/// -9.18), dilated by `s`; the last state integrates the squared excess of
/// the zones and the state boxes.
fn quadrotor(p: &Params, x: &[f64], u: &[f64], s: f64, f: &mut [f64]) {
    let (v, q, w) = (&x[3..6], &x[6..10], &x[10..13]);
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let (qw, qx, qy, qz) = (q[0] / n, q[1] / n, q[2] / n, q[3] / n);
    let c = [
        [
            1.0 - 2.0 * (qy * qy + qz * qz),
            2.0 * (qx * qy - qw * qz),
            2.0 * (qx * qz + qw * qy),
        ],
        [
            2.0 * (qx * qy + qw * qz),
            1.0 - 2.0 * (qx * qx + qz * qz),
            2.0 * (qy * qz - qw * qx),
        ],
        [
            2.0 * (qx * qz - qw * qy),
            2.0 * (qy * qz + qw * qx),
            1.0 - 2.0 * (qx * qx + qy * qy),
        ],
    ];
    let thrust = &u[0..3];
    let (wx, wy, wz) = (w[0], w[1], w[2]);
    let mut d = [0.0; NX];
    d[0..3].copy_from_slice(v);
    for i in 0..3 {
        d[3 + i] = (0..3).map(|j| c[i][j] * thrust[j]).sum::<f64>();
    }
    d[5] -= 9.18;
    d[6] = 0.5 * (-qx * wx - qy * wy - qz * wz);
    d[7] = 0.5 * (qw * wx + qy * wz - qz * wy);
    d[8] = 0.5 * (qw * wy - qx * wz + qz * wx);
    d[9] = 0.5 * (qw * wz + qx * wy - qy * wx);
    // J = I: w x (J w) = 0
    d[10..13].copy_from_slice(&u[3..6]);
    let mut y = 0.0;
    for i in 0..3 {
        y += inside(x, &p.centers[i], &p.shapes[i]).max(0.0).powi(2);
    }
    for ((&xi, lo), hi) in x
        .iter()
        .zip(model::STATE_LOWER)
        .zip(model::STATE_UPPER)
        .take(13)
    {
        if let Some(lo) = lo {
            y += (lo - xi).max(0.0).powi(2);
        }
        if let Some(hi) = hi {
            y += (xi - hi).max(0.0).powi(2);
        }
    }
    d[13] = y;
    for (fi, di) in f.iter_mut().zip(d) {
        *fi = s * di;
    }
}

fn propagate(s: &Solver, path: impl Fn(&[f64]) -> f64) -> Propagation {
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
        4000,
        &model::CTCS_STATES,
        |x, u, sd, f| quadrotor(&p, x, u, sd, f),
        |x, _| path(x),
    )
}

#[test]
fn flight_stays_out_of_the_zones_between_nodes() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let mut log = IterationLog::default();
        let sum = s.solve(&mut log);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert_eq!(log.0.len(), sum.iterations);
        assert_eq!(model::CTCS_STATES, [13]);
        let p = s.params;
        let prop = propagate(&s, |x| zones(&p, x));
        let boxes = propagate(&s, |x| {
            box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..13)
        });
        eprintln!("{prop:?}\nboxes: {}", boxes.max_path_violation);
        let nodes_in = (0..model::NODES)
            .map(|k| zones(&p, s.state(k).unwrap()))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(nodes_in <= 1e-6, "a node inside a zone: {nodes_in}");
        // the hand-written model reaches every node from the previous one
        assert!(prop.max_defect < 1e-5, "{prop:?}");
        // the integral of the squared excess stays within its allowance
        let eps = s.settings.ctcs_tolerance;
        assert!(prop.max_ctcs_increment < 2.0 * eps * 1.5, "{prop:?}");
        // the continuous trajectory enters no zone by more than 1e-3
        assert!(prop.max_path_violation <= 1e-3, "{prop:?}");
        assert!(boxes.max_path_violation <= 1e-3, "{boxes:?}");
        for i in 0..3 {
            let end = model::FINAL_STATE[i].unwrap();
            assert!((prop.final_state[i] - end).abs() < 1e-5);
        }
        // the dilation bound caps the final time from below; the flight is
        // feasible there, below the peer's local solution
        assert!(sum.final_time >= 1.2 - 1e-6, "{sum:?}");
        assert!(sum.final_time <= PEER_TF * 1.02, "{sum:?}");
    });
}

/// With the peer's CTCS allowance (1e-4 per interval) and 10 RK4 substeps
/// instead of the problem file's 1e-11 and 40, a flight that touches a zone
/// grazes it by more than 1e-3 between the nodes.
#[test]
fn the_peer_allowance_admits_deeper_grazes() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.settings.ctcs_tolerance = 1e-4;
        s.settings.trust_region_weight = 1.5;
        s.settings.substeps = 10;
        let sum = s.solve(&mut IterationLog::default());
        assert_eq!(sum.status, Status::Converged);
        let p = s.params;
        let prop = propagate(&s, |x| zones(&p, x));
        eprintln!("{sum:?}\n{prop:?}");
        assert!(prop.max_path_violation > 1e-3, "{prop:?}");
    });
}

/// A re-solve from the converged flight takes at most two iterations.
#[test]
fn warm_start_takes_at_most_two_iterations() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let first = s.solve(&mut IterationLog::default());
        assert_eq!(first.status, Status::Converged);
        let again = s.solve(&mut IterationLog::default());
        eprintln!("{first:?}\n{again:?}");
        assert_eq!(again.status, Status::Converged);
        assert!(again.iterations <= 2, "{again:?}");
        // and it stays at the converged flight time
        let drift = (again.final_time - first.final_time).abs() / first.final_time;
        assert!(drift < 1e-4, "{first:?}\n{again:?}");
    });
}

/// Runtime parameters: with the middle zone moved onto the converged
/// flight's path (no regeneration), a solve from the description's guess
/// stays out of the moved zone between the nodes (measured 5.6e-4 inside
/// with the file's CTCS allowance 1e-11; 6.5e-3 when convergence accepted
/// nonlinear CTCS increments of 1000 allowances of 1e-9).
#[test]
fn a_moved_zone_is_avoided_without_regeneration() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        assert_eq!(s.solve(&mut NoObserver).status, Status::Converged);
        // the middle zone moves to where the flight passed at node 2
        let x2 = s.state(2).unwrap();
        let moved = [x2[0], x2[1], x2[2]];
        let p = s.params;
        assert!(inside(&moved, &p.centers[1], &p.shapes[1]) < 0.0);
        s.params.centers[1] = moved;
        let p = s.params;
        assert!(
            zones(&p, s.state(2).unwrap()) > 0.5,
            "the old flight is inside"
        );
        s.reset_guess();
        let sum = s.solve(&mut IterationLog::default());
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let prop = propagate(&s, |x| zones(&p, x));
        eprintln!("{prop:?}");
        assert!(prop.max_defect < 1e-5, "{prop:?}");
        assert!(prop.max_path_violation <= 1e-3, "{prop:?}");
    });
}

/// Invalid runtime input is a status, never a panic: a NaN zone center, an
/// infinite initial state, a negative weight.
#[test]
fn invalid_input_is_a_status() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.params.shapes[2][1][1] = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
        let mut s = Box::new(Solver::new());
        let mut x0 = [0.0; NX];
        x0[0] = f64::INFINITY;
        s.set_initial_state(&x0);
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
        let mut s = Box::new(Solver::new());
        s.settings.virtual_control_weight = -1.0;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}
