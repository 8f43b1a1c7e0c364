//! The generated SCvx solver of the 3-DoF powered descent (free final time,
//! maximum final mass, CTCS thrust bounds, pointing and glide slope; zero-
//! order hold): it lands, and the landing holds up under an independent
//! propagation.

use host_tests::scvx_check::{Trajectory, propagate_with_ctcs};
use powered_descent::model::{self, NU, NX};
use powered_descent::solver::Solver;
use solver_core::scvx::{NoObserver, Status};

#[test]
fn rocket_lands_with_the_path_constraints_holding_between_nodes() {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            // the file's settings: its path constraints are dimensionless,
            // so the default tolerances hold for the CTCS states too
            let mut s = Box::new(Solver::new());
            let sum = s.solve(&mut NoObserver);
            eprintln!("{sum:?}");
            assert_eq!(sum.status, Status::Converged);
            // maximizing the final mass: the objective is minus the mass
            let last = s.state(model::NODES - 1).unwrap();
            assert!((sum.objective + last[6]).abs() < 1e-9);
            assert!(last[6] > 1505.0 && last[6] < 1905.0, "mass {}", last[6]);
            let p = s.params;
            let prop = propagate_with_ctcs(
                &Trajectory {
                    nx: NX,
                    nu: NU,
                    x: s.states(),
                    u: s.controls(),
                    s: s.dilations(),
                    foh: s.settings.hold == solver_core::scvx::Hold::Foh,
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
                |x, u| {
                    // the four CTCS path constraints, relative to their scale
                    let t = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                    let upper = (t - 13258.1771) / 13258.1771;
                    let lower = (4971.8164 - t) / 4971.8164;
                    let pointing = ((40.0f64).to_radians().cos() * t - u[2]) / 13258.1771;
                    let glide = ((x[0] * x[0] + x[1] * x[1]).sqrt()
                        - (86.0f64).to_radians().tan() * x[2])
                        / 3000.0;
                    upper.max(lower).max(pointing).max(glide)
                },
            );
            eprintln!("{prop:?}");
            // lands at the origin at rest, with the nodal defects small
            for i in 0..6 {
                assert!(prop.final_state[i].abs() < 1e-4, "{prop:?}");
            }
            // nodal defects (position in m, speed in m/s, mass in kg, the
            // CTCS states dimensionless) within the integration error
            assert!(prop.max_defect < 1e-2, "{prop:?}");
            // the converged solution needs few iterations from the guess
            assert!(sum.iterations <= 50, "{sum:?}");
            // between the nodes, thrust magnitude, pointing and glide slope
            // hold to 1e-3 of their scale (the CTCS allowance of 1e-6 per
            // interval of ~7 s admits about 4e-4)
            assert!(prop.max_path_violation < 1e-3, "{prop:?}");
        })
        .unwrap()
        .join()
        .unwrap();
}
