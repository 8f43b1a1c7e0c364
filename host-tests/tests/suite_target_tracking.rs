//! The generated SCvx solver of minimum-fuel target tracking (OpenSCvx
//! `cinema_vp` data): it converges to about the peer's fuel, and the
//! propagated trajectory keeps the moving target inside the asymmetric
//! infinity-norm sensor cone and the range band between the nodes (the
//! peer's solution leaves them by 0.297).

use host_tests::scvx_check::{IterationLog, Trajectory, big_stack, propagate_with_ctcs};
use solver_core::scvx::{Hold, NoObserver, Status};
use target_tracking::model::{self, NU, NX};
use target_tracking::solver::Solver;

/// The peer's fuel (converged at the nodes only).
const PEER_FUEL: f64 = 368.534;

/// The target path at time `t`, written out from the problem statement.
fn target(t: f64) -> [f64; 3] {
    let a = 2.0 * std::f64::consts::PI * t / 40.0;
    [
        20.0 * a.sin() + 13.0,
        20.0 * a.sin() * a.cos(),
        10.0 * a.sin() * a.sin() + 2.0,
    ]
}

/// The three path constraints as `g <= 0`: line of sight
/// sqrt(20) (||A p_s||_inf - p_s[2]) with p_s = R_sb C(q)' (p_t - r), and
/// the range band 4 <= ||p_t - r|| <= 16; the worst of them.
fn path(x: &[f64]) -> f64 {
    let q = &x[6..10];
    let n = (q.iter().map(|v| v * v).sum::<f64>()).sqrt();
    let (w, a, b, c) = (q[0] / n, q[1] / n, q[2] / n, q[3] / n);
    // columns of the body-to-inertial rotation: body x, y, z in inertial axes
    let ex = [
        1.0 - 2.0 * (b * b + c * c),
        2.0 * (a * b + w * c),
        2.0 * (a * c - w * b),
    ];
    let ey = [
        2.0 * (a * b - w * c),
        1.0 - 2.0 * (a * a + c * c),
        2.0 * (b * c + w * a),
    ];
    let ez = [
        2.0 * (a * c + w * b),
        2.0 * (b * c - w * a),
        1.0 - 2.0 * (a * a + b * b),
    ];
    let p = target(x[model::STATE_T.start]);
    let d = [p[0] - x[0], p[1] - x[1], p[2] - x[2]];
    let dot = |e: [f64; 3]| e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
    // sensor frame: [body y, body z, body x]
    let ps = [dot(ey), dot(ez), dot(ex)];
    let pi = std::f64::consts::PI;
    let cone = (ps[0] / (pi / 6.0).tan())
        .abs()
        .max((ps[1] / (pi / 8.0).tan()).abs());
    let sight = 20f64.sqrt() * (cone - ps[2]);
    let range = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    sight.max(4.0 - range).max(range - 16.0)
}

#[test]
fn tracking_keeps_the_target_in_view_and_in_range_between_the_nodes() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let sum = s.solve(&mut IterationLog::default());
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        assert!(sum.iterations <= 40, "{sum:?}");
        assert!((s.final_time() - 40.0).abs() < 1e-9);
        // minimum fuel: the objective is the fuel state at the last node
        let last = s.state(model::NODES - 1).unwrap();
        let fuel = last[model::STATE_FUEL.start];
        assert!((sum.objective - fuel).abs() < 1e-9, "{sum:?}");
        // within 2% of the peer's figure on the same problem
        assert!((fuel - PEER_FUEL).abs() < 0.02 * PEER_FUEL, "fuel {fuel}");
        let p = s.params;
        let prop = propagate_with_ctcs(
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
            |x, _| path(x),
        );
        eprintln!("{prop:?}");
        assert!(prop.max_defect < 1e-3, "{prop:?}");
        // the propagated fuel agrees with the solver's
        let fuel_end = prop.final_state[model::STATE_FUEL.start];
        assert!(
            (fuel_end - fuel).abs() < 1e-3 * fuel,
            "{fuel_end} vs {fuel}"
        );
        // the time state is the clock
        assert!((prop.final_state[model::STATE_T.start] - 40.0).abs() < 1e-6);
        assert!(prop.max_path_violation < 1e-3, "{prop:?}");
    });
}

#[test]
fn a_wider_range_band_needs_no_more_fuel() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let first = s.solve(&mut NoObserver);
        assert_eq!(first.status, Status::Converged);
        s.params.range_max = 20.0;
        s.params.range_min = 3.0;
        let wider = s.solve(&mut NoObserver);
        eprintln!("{first:?}\n{wider:?}");
        assert_eq!(wider.status, Status::Converged);
        assert!(wider.objective <= first.objective + 1e-6, "{wider:?}");
    });
}

#[test]
fn nan_range_is_invalid_input() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        s.params.range_min = f64::NAN;
        assert_eq!(s.solve(&mut NoObserver).status, Status::InvalidInput);
    });
}
