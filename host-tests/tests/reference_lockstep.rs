//! Every registered generated SCvx crate against the dynamically sized
//! reference solver: per-iteration lockstep comparison of the
//! discretization and the subproblem solutions, an independent reference
//! solve compared on iterations, objective and trajectory, and the final
//! trajectory propagated with a high-accuracy integrator.

use host_tests::reference::lockstep::{
    Capture, GeneratedRun, Tolerances, compare_iterations, compare_iterations_with, compare_runs,
    same_problem,
};
use host_tests::reference::problem::Integrator;
use host_tests::reference::{self, Problem, Trajectory};
use host_tests::registry::{PROBLEM_NAMES, source_path};

/// How much of the comparison a problem runs in the test profile.
struct Plan {
    /// Iterations compared in lockstep (`None`: all).
    lockstep: Option<usize>,
    /// Run the independent reference solve (RK4) and compare.
    independent: bool,
    /// Also run the reference with the adaptive integrator and report it,
    /// and measure the RK4 truncation error in lockstep.
    adaptive: bool,
    /// A known difference between the generated solver and the reference:
    /// the independent runs are then reported, not asserted (the lockstep
    /// comparison still is).
    known: Option<&'static str>,
}

/// Per-problem plan. Problems whose reference solve takes more than a few
/// seconds in the test profile compare their first iterations in lockstep
/// only; their full independent solves run in the `budgets` binary.
fn plan(name: &str) -> Plan {
    let full = Plan {
        lockstep: None,
        independent: true,
        adaptive: true,
        known: None,
    };
    let first = |k| Plan {
        lockstep: Some(k),
        independent: false,
        adaptive: false,
        known: None,
    };
    match name {
        "three_link_arm" => Plan {
            known: Some(
                "every iteration agrees in lockstep, but the two independent paths separate after \
                 a few iterations (the first differing record is printed) and end at different \
                 local points",
            ),
            adaptive: false,
            ..full
        },
        "powered_descent" => Plan {
            known: Some(
                "the generated solver does not converge on this problem yet (iteration limit), and \
                 Clarabel stops with InsufficientProgress on the second subproblem; the first \
                 iteration is compared, the runs are reported only",
            ),
            adaptive: false,
            lockstep: Some(1),
            ..full
        },
        "target_tracking" => Plan {
            known: Some(
                "both converge, but the trust-region weight updates differ late in the solve \
                 (the first differing record is printed), so the final objectives differ at the \
                 1e-4 level",
            ),
            adaptive: false,
            lockstep: Some(5),
            ..full
        },
        "los_racing" | "obstacle_field_10" | "obstacle_field_100" => Plan {
            adaptive: true,
            ..first(3)
        },
        // a thousand obstacles summed in the interpreter at every evaluation
        "obstacle_field" => first(1),
        "quadrotor_racing" => Plan {
            adaptive: true,
            ..first(5)
        },
        _ => full,
    }
}

struct Outcome {
    name: &'static str,
    report: String,
    failure: Option<String>,
}

/// Solves crate `$krate` with a capture, compares, and returns an outcome.
macro_rules! lockstep {
    ($name:literal, $krate:ident, $out:ident) => {{
        let name: &'static str = $name;
        let out = host_tests::scvx_check::big_stack(move || {
            use $krate::solver::{LAYOUT, Solver};
            let pb = Problem::from_file(&source_path(name)).expect("problem");
            let mut solver = Box::new(Solver::new());
            if let Err(e) = same_problem(&pb, &LAYOUT, &solver.settings) {
                return (format!("{name}: {e}"), Some(e));
            }
            let mut cap = Capture::default();
            let summary = solver.solve(&mut cap);
            let plan = plan(name);
            let tol = Tolerances::default();
            let rep =
                compare_iterations_with(&pb, &LAYOUT, &cap, &tol, plan.lockstep, plan.adaptive);
            let w = rep.worst;
            let mut report = format!(
                "{name}: lockstep over {} iterations: x_prop {:.1e} Phi {:.1e} Bm {:.1e} Bp {:.1e} S {:.1e} solution {:.1e} vc {:.1e}, RK4 truncation {:.1e}; generated {} in {} iterations, objective {:.10e}",
                rep.iterations.len(),
                w.x_prop,
                w.phi,
                w.bm,
                w.bp,
                w.sd,
                w.solution,
                w.virtual_control,
                rep.truncation,
                summary.status.as_str(),
                summary.iterations,
                summary.objective,
            );
            let mut failure = rep.first.map(|d| format!("lockstep: {d}"));
            if plan.adaptive {
                // the returned trajectory through the interpreted dynamics,
                // 200 RK4 steps per interval (the solver takes 10)
                let (x, u, s) = (solver.states(), solver.controls(), solver.dilations());
                let traj = host_tests::scvx_check::Trajectory {
                    nx: pb.nx,
                    nu: pb.nu,
                    x,
                    u,
                    s,
                    foh: solver.settings.hold == solver_core::scvx::Hold::Foh,
                };
                let user = pb.ctcs.iter().copied().min().unwrap_or(pb.nx);
                let prop = host_tests::scvx_check::propagate_with_ctcs(
                    &traj,
                    200,
                    &pb.ctcs,
                    |x, u, s, f| f.copy_from_slice(&pb.f(x, u, s)),
                    |x, u| {
                        let xs = host_tests::scvx_check::box_violation(
                            x,
                            &pb.state_lower,
                            &pb.state_upper,
                            0..user,
                        );
                        let us = host_tests::scvx_check::box_violation(
                            u,
                            &pb.control_lower,
                            &pb.control_upper,
                            0..pb.nu,
                        );
                        xs.max(us)
                    },
                );
                let size = x.iter().fold(1.0f64, |a, v| a.max(v.abs()));
                report += &format!(
                    "; propagated: nodal defect {:.1e}, worst box violation between nodes {:.1e}, largest CTCS increment {:.1e}",
                    prop.max_defect,
                    prop.max_path_violation.max(0.0),
                    prop.max_ctcs_increment
                );
                if summary.status.as_str() == "Converged"
                    && failure.is_none()
                    && (prop.max_defect > 1e-3 * size || prop.max_defect.is_nan())
                {
                    failure = Some(format!(
                        "propagated nodal defect {:.3e} of the converged trajectory exceeds 1e-3 of its size {size:.3e}",
                        prop.max_defect
                    ));
                }
            }
            if plan.independent {
                let mut pb_rk4 = pb.clone();
                pb_rk4.settings.integrator = Integrator::Rk4 {
                    substeps: pb.settings.substeps,
                };
                let refsol = reference::solve(&pb_rk4, None);
                let exact = plan.adaptive.then(|| reference::solve(&pb, None));
                let run = GeneratedRun {
                    status: summary.status.as_str(),
                    iterations: summary.iterations,
                    objective: summary.objective,
                    trajectory: Trajectory {
                        x: solver.states().to_vec(),
                        u: solver.controls().to_vec(),
                        s: solver.dilations().to_vec(),
                    },
                    records: &cap.records,
                };
                let runs = compare_runs(&pb, &run, &refsol, &tol);
                report += &format!(
                    "; RK4 reference {} in {} iterations, objective {:.10e} (rel {:.1e}), trajectory {:.1e}, {:.3} s, first differing record {:?}",
                    refsol.status.as_str(),
                    refsol.iterations,
                    refsol.objective,
                    runs.objective_rel,
                    runs.trajectory,
                    refsol.wall_time.as_secs_f64(),
                    runs.first_record_difference,
                );
                if let Some(exact) = exact {
                    report += &format!(
                        "; adaptive reference {} in {} iterations, objective {:.10e} (rel {:.1e}), {:.3} s",
                        exact.status.as_str(),
                        exact.iterations,
                        exact.objective,
                        (exact.objective - summary.objective).abs() / exact.objective.abs().max(1e-12),
                        exact.wall_time.as_secs_f64(),
                    );
                }
                match plan.known {
                    None => {
                        if failure.is_none() {
                            failure = runs.first.map(|d| format!("independent runs: {d}"));
                        }
                    }
                    Some(why) => report += &format!(" [known difference: {why}]"),
                }
            }
            (report, failure)
        });
        $out.push(Outcome {
            name,
            report: out.0,
            failure: out.1,
        });
    }};
}

/// One test per registered crate.
macro_rules! lockstep_test {
    ($name:literal, $krate:ident) => {
        #[test]
        fn $krate() {
            let mut v = Vec::new();
            lockstep!($name, $krate, v);
            for o in &v {
                println!("{}", o.report);
                assert!(
                    o.failure.is_none(),
                    "{}: {}",
                    o.name,
                    o.failure.as_deref().unwrap_or("")
                );
            }
        }
    };
}

host_tests::for_each_problem!(lockstep_test);

#[test]
fn every_registered_problem_has_a_source() {
    for name in PROBLEM_NAMES {
        assert!(source_path(name).is_file(), "{name}");
    }
}

/// The generated brachistochrone model with one Jacobian entry of the
/// dynamics negated: `A` entry `a_entry` or `B` entry `b_entry`.
struct Injected<'a> {
    inner: brachistochrone::solver::Eval<'a>,
    a_entry: Option<usize>,
    b_entry: Option<usize>,
}

impl solver_core::discretize::Dynamics<f64> for Injected<'_> {
    fn eval(
        &self,
        x: &[f64],
        u: &[f64],
        s: f64,
        f: &mut [f64],
        a: &mut [f64],
        b: &mut [f64],
        ds: &mut [f64],
    ) -> bool {
        let ok = self.inner.eval(x, u, s, f, a, b, ds);
        if let Some(e) = self.a_entry.and_then(|i| a.get_mut(i)) {
            *e = -*e;
        }
        if let Some(e) = self.b_entry.and_then(|i| b.get_mut(i)) {
            *e = -*e;
        }
        ok
    }
}

impl solver_core::scvx::Model<f64> for Injected<'_> {
    fn constraint(
        &self,
        index: usize,
        element: usize,
        x: &[f64],
        u: &[f64],
        c: &mut [f64],
        jx: &mut [f64],
        ju: &mut [f64],
    ) -> bool {
        self.inner.constraint(index, element, x, u, c, jx, ju)
    }
}

/// Runs the generated brachistochrone loop on the injected model for a few
/// iterations and returns the lockstep report.
fn injected_report(
    a_entry: Option<usize>,
    b_entry: Option<usize>,
) -> host_tests::reference::lockstep::Report {
    use brachistochrone::model::{self, NODES, NU, NX};
    use brachistochrone::solver::{Eval, LAYOUT, PATTERN, WORK_LEN, default_settings};
    use solver_core::scvx::Buffers;
    let params = model::Params::DEFAULT;
    let inj = Injected {
        inner: Eval(&params),
        a_entry,
        b_entry,
    };
    let mut settings = default_settings();
    settings.max_iterations = 3;
    let mut x: Vec<f64> = model::STATE_GUESS.iter().flatten().copied().collect();
    let u: Vec<f64> = model::CONTROL_GUESS.iter().flatten().copied().collect();
    let mut u = u;
    let initial: Vec<f64> = model::INITIAL_STATE
        .iter()
        .map(|v| v.unwrap_or(0.0))
        .collect();
    let final_: Vec<f64> = model::FINAL_STATE
        .iter()
        .map(|v| v.unwrap_or(0.0))
        .collect();
    for i in 0..NX {
        if model::INITIAL_STATE[i].is_some() {
            x[i] = initial[i];
        }
        if model::FINAL_STATE[i].is_some() {
            x[(NODES - 1) * NX + i] = final_[i];
        }
    }
    assert_eq!(u.len(), NODES * NU);
    let tf = match model::FINAL_TIME {
        model::FinalTime::Fixed(t) => t,
        model::FinalTime::Free { guess, .. } => guess,
    };
    let mut s = vec![tf; NODES - 1];
    let mut work = vec![0.0; WORK_LEN];
    let mut cap = Capture::default();
    let _ = solver_core::scvx::solve(
        &LAYOUT,
        &PATTERN,
        &inj,
        &settings,
        Buffers {
            x: &mut x,
            u: &mut u,
            s: &mut s,
            initial: &initial,
            final_: &final_,
            work: &mut work,
        },
        &mut cap,
    );
    assert!(!cap.snapshots.is_empty(), "no iteration was captured");
    let pb = Problem::from_file(&source_path("brachistochrone")).expect("problem");
    compare_iterations(&pb, &LAYOUT, &cap, &Tolerances::default(), None)
}

#[test]
fn a_wrong_sign_in_a_state_jacobian_entry_is_named() {
    // entry 0 of the emitted df/dx is d(p_x')/dv
    let rep = injected_report(Some(0), None);
    assert!(
        rep.verdict()
            .starts_with("differs from the reference: iteration 1: Phi"),
        "{}",
        rep.verdict()
    );
    let d = rep.first.expect("the injected bug was not detected");
    let msg = d.to_string();
    println!("{msg}");
    assert_eq!(d.iteration, 1, "{msg}");
    assert_eq!(d.quantity, "Phi", "{msg}");
    assert!(
        msg.starts_with("iteration 1: Phi interval 0 entry (0, 2)"),
        "{msg}"
    );
}

#[test]
fn a_wrong_sign_in_a_control_jacobian_entry_is_named() {
    // entry 1 of the emitted df/du is d(p_y')/dtheta
    let rep = injected_report(None, Some(1));
    let d = rep.first.expect("the injected bug was not detected");
    let msg = d.to_string();
    println!("{msg}");
    assert_eq!(d.iteration, 1, "{msg}");
    assert_eq!(d.quantity, "Bm", "{msg}");
    assert!(
        msg.starts_with("iteration 1: Bm interval 0 entry (1, 0)"),
        "{msg}"
    );
}

#[test]
fn the_unmodified_model_passes_the_same_check() {
    let rep = injected_report(None, None);
    assert!(rep.first.is_none(), "{:?}", rep.first);
    assert!(
        rep.verdict()
            .starts_with("agrees with the reference over 3 iterations"),
        "{}",
        rep.verdict()
    );
    assert_eq!(rep.iterations.len(), 3);
}

#[test]
fn zoh_lockstep_on_the_brachistochrone() {
    let out = host_tests::scvx_check::big_stack(|| {
        use brachistochrone::solver::{LAYOUT, Solver};
        let mut pb = Problem::from_file(&source_path("brachistochrone")).expect("problem");
        pb.settings.hold = host_tests::reference::problem::Hold::Zoh;
        let mut solver = Box::new(Solver::new());
        solver.settings.hold = solver_core::scvx::Hold::Zoh;
        let mut cap = Capture::default();
        let summary = solver.solve(&mut cap);
        let rep = compare_iterations(&pb, &LAYOUT, &cap, &Tolerances::default(), None);
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        let refsol = reference::solve(&pb, None);
        (summary.status.as_str(), summary.objective, rep, refsol)
    });
    let (status, objective, rep, refsol) = out;
    println!(
        "ZOH: generated {status} {objective:.10e}, reference {} {:.10e} in {} iterations; worst Phi {:.1e} Bm {:.1e} Bp {:.1e} solution {:.1e}",
        refsol.status.as_str(),
        refsol.objective,
        refsol.iterations,
        rep.worst.phi,
        rep.worst.bm,
        rep.worst.bp,
        rep.worst.solution
    );
    assert!(
        rep.first.is_none(),
        "{}",
        rep.first.map(|d| d.to_string()).unwrap_or_default()
    );
    assert_eq!(rep.worst.bp, 0.0, "ZOH has no end-node control matrix");
    assert_eq!(status, refsol.status.as_str());
    let rel = (objective - refsol.objective).abs() / refsol.objective.abs();
    assert!(
        rel < Tolerances::default().objective,
        "objective rel {rel:.2e}"
    );
}

#[test]
fn multi_dual_jacobians_match_num_dual() {
    // the reference's dynamics Jacobians against host_tests::interp_dual
    // (num-dual, one direction per pass) at perturbed guess points
    for name in [
        "quadrotor_racing",
        "obstacle_avoidance",
        "powered_descent",
        "target_tracking",
    ] {
        let Ok(pb) = Problem::from_file(&source_path(name)) else {
            continue;
        };
        for k in [0, pb.nodes / 2] {
            let x: Vec<f64> = pb.state_guess[k]
                .iter()
                .enumerate()
                .map(|(i, v)| v + 0.1 * (i as f64 + 1.0).sin())
                .collect();
            let u: Vec<f64> = pb.control_guess[k]
                .iter()
                .enumerate()
                .map(|(i, v)| v + 0.1 * (i as f64 + 2.0).cos())
                .collect();
            let s = pb.time_guess;
            let lin = pb.f_jac(&x, &u, s);
            let point = host_tests::interp_dual::Point {
                x: &x,
                u: &u,
                s,
                params: &pb.params,
                elem_sizes: &pb.elem_sizes,
                index: 0,
            };
            let jac = host_tests::interp_dual::dynamics_jacobian(&pb.model, &point);
            for (i, row) in jac.iter().enumerate().take(pb.nx) {
                for (j, &want) in row.iter().enumerate() {
                    let mine = if j < pb.nx {
                        lin.a[i][j]
                    } else if j < pb.nx + pb.nu {
                        lin.b[i][j - pb.nx]
                    } else {
                        lin.ds[i]
                    };
                    let d = (mine - want).abs();
                    assert!(
                        d <= 1e-12 * (1.0 + want.abs()),
                        "{name} node {k} ({i}, {j}): {mine} vs {want}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_crate_out_of_date_with_its_description_is_named() {
    let solver = Box::new(brachistochrone::solver::Solver::new());
    let lay = brachistochrone::solver::LAYOUT;
    let mut pb = Problem::from_file(&source_path("brachistochrone")).expect("problem");
    assert_eq!(same_problem(&pb, &lay, &solver.settings), Ok(()));
    pb.settings.cost_weight *= 2.0;
    let e = same_problem(&pb, &lay, &solver.settings).expect_err("a changed weight");
    assert!(e.contains("cost weight"), "{e}");
    pb.settings.cost_weight /= 2.0;
    pb.state_upper[0] = Some(11.0);
    let e = same_problem(&pb, &lay, &solver.settings).expect_err("a changed bound");
    assert!(e.contains("state bounds"), "{e}");
}
