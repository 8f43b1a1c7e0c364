//! The continuous-time violation that the main job and `trajgen solve`
//! print covers the CTCS path constraints: on the powered descent (four
//! path constraints in one CTCS group) it lies between the largest single
//! violation, evaluated here by hand along the same propagation, and twice
//! that (the 2-norm of four values).

use std::cell::Cell;

use codegen::problem::{lower::lower, parse_file};
use host_tests::scvx_check::{Trajectory, propagate};
use host_tests::tool::{Solved, propagate_solution};
use powered_descent::model::{self, NU, NX};
use powered_descent::solver::Solver;
use solver_core::scvx::{Hold, NoObserver, Status};

#[test]
fn the_printed_violation_covers_the_path_constraints() {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
            let spec = parse_file(&root.join("generated/problems/powered_descent.traj"))
                .expect("the committed description parses");
            let m = lower(&spec);
            let mut s = Box::new(Solver::new());
            assert_eq!(s.solve(&mut NoObserver).status, Status::Converged);
            let p = s.params;
            let dynamics = |x: &[f64], u: &[f64], sd: f64, f: &mut [f64]| {
                let (x, u, f): (&[f64; NX], &[f64; NU], &mut [f64; NX]) = (
                    x.try_into().unwrap(),
                    u.try_into().unwrap(),
                    f.try_into().unwrap(),
                );
                model::dynamics(x, u, sd, &p, f);
            };
            let foh = s.settings.hold == Hold::Foh;
            let (printed, _) = propagate_solution(
                &m,
                Solved {
                    x: s.states(),
                    u: s.controls(),
                    s: s.dilations(),
                    foh,
                },
                &[],
                dynamics,
            );
            // by hand: the four constraints of the description, each side
            // over its scale as written there
            let worst = Cell::new(f64::NEG_INFINITY);
            propagate(
                &Trajectory {
                    nx: NX,
                    nu: NU,
                    x: s.states(),
                    u: s.controls(),
                    s: s.dilations(),
                    foh,
                },
                host_tests::tool::PROPAGATION_STEPS,
                dynamics,
                |x, u| {
                    let t = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                    let upper = t / 13258.1771 - 1.0;
                    let lower = 1.0 - t / 4971.8164;
                    let pointing = ((40.0f64).to_radians().cos() * t - u[2]) / 13258.1771;
                    let glide = ((x[0] * x[0] + x[1] * x[1]).sqrt()
                        - (86.0f64).to_radians().tan() * x[2])
                        / 3000.0;
                    let g = upper.max(lower).max(pointing).max(glide);
                    worst.set(worst.get().max(g));
                    g
                },
            );
            let by_hand = worst.get();
            eprintln!(
                "printed {:.3e}, by hand {by_hand:.3e}",
                printed.max_path_violation
            );
            assert!(by_hand > 0.0, "the landing grazes its bounds: {by_hand:e}");
            assert!(printed.max_path_violation >= by_hand * (1.0 - 1e-9));
            assert!(printed.max_path_violation <= 2.0 * by_hand);
        })
        .unwrap()
        .join()
        .unwrap();
}
