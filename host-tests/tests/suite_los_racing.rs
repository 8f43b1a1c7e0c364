//! The generated SCvx solver of the line-of-sight gate race (OpenSCvx
//! `dr_vp` data): it converges, passes every gate at its node, and the
//! propagated trajectory keeps every keypoint inside the sensor cone between
//! the nodes, where the peer's solution leaves it by 1.38.

use host_tests::scvx_check::{
    IterationLog, Propagation, Trajectory, big_stack, box_violation, propagate_with_ctcs,
};
use los_racing::model::{self, NU, NX};
use los_racing::solver::Solver;
use solver_core::scvx::{Hold, NoObserver, Status};

/// The peer's final time (converged at the nodes only).
const PEER_TF: f64 = 39.7012;

/// Body-to-inertial rotation of the normalized quaternion `[w, x, y, z]`.
fn dcm(q: &[f64]) -> [[f64; 3]; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let (w, x, y, z) = (q[0] / n, q[1] / n, q[2] / n, q[3] / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The visibility function of the issue, g = ||diag(alpha) [p_s]_{0,1}||_2 -
/// [p_s]_2 with p_s = R_sb C(q)' (p - r) and R_sb mapping body x to the
/// sensor boresight; returns (g, g / ||p - r||).
fn visibility(x: &[f64], p: &[f64; 3]) -> (f64, f64) {
    let c = dcm(&x[6..10]);
    let d = [p[0] - x[0], p[1] - x[1], p[2] - x[2]];
    let mut b = [0.0; 3];
    for (i, bi) in b.iter_mut().enumerate() {
        *bi = c[0][i] * d[0] + c[1][i] * d[1] + c[2][i] * d[2];
    }
    let slope = 1.0 / (std::f64::consts::PI / 6.0).tan();
    let ps = [b[1], b[2], b[0]];
    let g = ((slope * ps[0]).powi(2) + (slope * ps[1]).powi(2)).sqrt() - ps[2];
    let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    (g, g / dist)
}

fn propagated(s: &Solver, path: impl Fn(&[f64]) -> f64) -> Propagation {
    let p = s.params;
    let traj = Trajectory {
        nx: NX,
        nu: NU,
        x: s.states(),
        u: s.controls(),
        s: s.dilations(),
        foh: s.settings.hold == Hold::Foh,
    };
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
        |x, _| path(x),
    )
}

#[test]
fn race_keeps_every_keypoint_in_view_between_the_nodes() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let mut log = IterationLog::default();
        let sum = s.solve(&mut log);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.iterations <= 40, "{sum:?}");
        assert!(sum.max_violation < 1e-6, "{sum:?}");
        // within the final-time bound, and not far above the peer's time
        // (which holds the line of sight only at the nodes)
        assert!(sum.final_time <= 40.0 + 1e-9, "{sum:?}");
        assert!(sum.final_time > 0.98 * PEER_TF, "{sum:?}");
        for (g, &(node, elem)) in model::CONSTRAINTS[0].at.iter().enumerate() {
            let x = s.state(node).unwrap();
            let c = s.params.gates[elem];
            assert_eq!(node, 3 * g + 3);
            assert!((x[0] - c[0]).abs() <= 1e-4 + 1e-7, "gate {g}: x {}", x[0]);
            assert!((x[1] - c[1]).abs() <= 2.5 + 1e-7, "gate {g}: y {}", x[1]);
            assert!((x[2] - c[2]).abs() <= 2.5 + 1e-7, "gate {g}: z {}", x[2]);
        }
        let keypoints = s.params.keypoints;
        // the peer's measure: the visibility function in metres
        let metres = propagated(&s, |x| {
            keypoints
                .iter()
                .map(|p| visibility(x, p).0)
                .fold(f64::NEG_INFINITY, f64::max)
        });
        let relative = propagated(&s, |x| {
            keypoints
                .iter()
                .map(|p| visibility(x, p).1)
                .fold(f64::NEG_INFINITY, f64::max)
        });
        let boxes = propagated(&s, |x| {
            box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..13)
        });
        eprintln!("line of sight {metres:?}\nrelative {relative:?}\nboxes {boxes:?}");
        assert!(metres.max_defect < 1e-3, "{metres:?}");
        // every keypoint stays in the cone all along the race: the worst
        // excess between the nodes is centimetres at up to 100 m range, a
        // few hundredths of a degree (the peer's solution: 1.38 m)
        assert!(metres.max_path_violation < 0.1, "{metres:?}");
        assert!(relative.max_path_violation < 2e-3, "{relative:?}");
        assert!(boxes.max_path_violation < 2e-3, "{boxes:?}");
        for i in 0..3 {
            assert!((metres.final_state[i] - model::FINAL_STATE[i].unwrap()).abs() < 1e-3);
        }
    });
}

#[test]
fn moved_keypoints_are_kept_in_view_after_a_warm_re_solve() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        assert_eq!(s.solve(&mut NoObserver).status, Status::Converged);
        for p in s.params.keypoints.iter_mut() {
            p[2] += 3.0;
        }
        let sum = s.solve(&mut NoObserver);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let keypoints = s.params.keypoints;
        let relative = propagated(&s, |x| {
            keypoints
                .iter()
                .map(|p| visibility(x, p).1)
                .fold(f64::NEG_INFINITY, f64::max)
        });
        // the warm solve stops after a few iterations, looser than cold
        assert!(relative.max_path_violation < 2e-2, "{relative:?}");
    });
}

#[test]
fn nan_keypoint_is_invalid_input() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.params.keypoints[4][1] = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}
