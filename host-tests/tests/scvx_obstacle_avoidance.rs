//! The generated SCvx solver of the 6-DoF minimum-time flight past three
//! ellipsoidal keep-out zones (CTCS): the propagated continuous trajectory,
//! not only the nodes, must stay out of every zone.

use host_tests::scvx_check::{Trajectory, box_violation, propagate_with_ctcs};
use obstacle_avoidance::model::{self, NU, NX};
use obstacle_avoidance::solver::Solver;
use solver_core::scvx::{Hold, NoObserver, Status};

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

#[test]
fn flight_stays_out_of_the_zones_between_nodes() {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            let mut s = Box::new(Solver::new());
            // the description's CTCS allowance (1e-4 per interval) admits a
            // squared excess whose peak is ~0.07 in `1 - (r-c)'A(r-c)`; the
            // kink of max(0, g)^2 also needs finer integration steps to be
            // seen at all (10 substeps miss short grazes)
            s.settings.ctcs_tolerance = 1e-8;
            s.settings.substeps = 40;
            let sum = s.solve(&mut NoObserver);
            eprintln!("{sum:?}");
            assert_eq!(sum.status, Status::Converged);
            let p = s.params;
            let zones = |x: &[f64]| {
                (0..3)
                    .map(|i| inside(x, &p.centers[i], &p.shapes[i]))
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let prop = propagate_with_ctcs(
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
                |x, u, sd, f| {
                    let (x, u, f): (&[f64; NX], &[f64; NU], &mut [f64; NX]) = (
                        x.try_into().unwrap(),
                        u.try_into().unwrap(),
                        f.try_into().unwrap(),
                    );
                    model::dynamics(x, u, sd, &p, f);
                },
                |x, _| zones(x),
            );
            let boxes =
                |x: &[f64]| box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..13);
            assert!(boxes(s.state(0).unwrap()) <= 1e-9);
            let nodes_in = (0..model::NODES)
                .map(|k| zones(s.state(k).unwrap()))
                .fold(f64::NEG_INFINITY, f64::max);
            eprintln!("{prop:?}\nnodes: {nodes_in}");
            assert!(nodes_in <= 1e-6);
            assert!(prop.max_defect < 1e-5, "{prop:?}");
            assert!(prop.max_ctcs_increment < 1e-7, "{prop:?}");
            // measured 2.5e-3 of `1 - (r-c)'A(r-c)` (a graze of about 2 mm)
            assert!(prop.max_path_violation < 3e-3, "{prop:?}");
            // the dilation bound 1.2 caps the final time from below
            assert!(sum.final_time >= 1.2 - 1e-6 && sum.final_time < 1.50569 * 1.02);
        })
        .unwrap()
        .join()
        .unwrap();
}
