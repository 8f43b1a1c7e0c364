//! The first SCvx subproblem of obstacle avoidance about a guess that
//! violates every bound (every state 1e3 outside its bounds, controls 1e2
//! below theirs, dilation 1e3): 265 variables, 92 equalities, 342
//! inequalities, `|A|` up to 1.7e7 and `|b|` up to 4.6e7 against a cost of
//! unit scale. It is feasible (`robust_numerics.rs`,
//! `absurd_guess_obstacle_avoidance_first_subproblem_is_feasible`).
//!
//! Our first run of the method stalls on it: from the 9th iteration the
//! Newton directions miss their own linearized equations by 1e-2 to 1e2
//! of the residuals they are meant to remove (no pivot regularized), the
//! steps shrink to 1e-3 and the dual residual stays at 7e-6, so it ends
//! `AlmostSolved` at the iteration limit 1.5% above the optimum. With the
//! right-hand sides scaled to unit norm the same method solves it in 19
//! iterations; the recovery (`Settings::equilibrate_rhs`) runs exactly
//! that after the stalled run. Clarabel reports it primal infeasible with
//! its equilibration (a certificate that does not hold on the data) and
//! solves it in 24 iterations without.
//!
//! `SUBPROBLEM_JSON=path` writes the subproblem in the conic JSON format
//! (for `trajgen socp solve --input path`).

use clarabel::solver::SupportedConeT;
use codegen::socp::{Csc, SocpProblem};
use host_tests::clarabel_ref;
use host_tests::compare;
use host_tests::conic_checks::{Residuals, relative_gap};
use host_tests::reference;
use host_tests::reference::lockstep::Capture;
use host_tests::reference::problem::Integrator;
use host_tests::reference::solver as rs;
use host_tests::registry::source_path;
use solver_core::conic::{Settings, Status};

/// The reference's subproblem (Clarabel's form) in the conic form of
/// [`SocpProblem`]: zero-cone rows become `A`, the others `G` in order.
fn to_socp(sub: &rs::Subproblem) -> SocpProblem {
    let n = sub.q.len();
    let mut kind = vec![0u8; sub.b.len()];
    let (mut row, mut l, mut q) = (0, 0, vec![]);
    for cone in &sub.cones {
        match *cone {
            SupportedConeT::ZeroConeT(k) => row += k,
            SupportedConeT::NonnegativeConeT(k) => {
                kind[row..row + k].fill(1);
                l += k;
                row += k;
            }
            SupportedConeT::SecondOrderConeT(k) => {
                kind[row..row + k].fill(2);
                q.push(k);
                row += k;
            }
            _ => unreachable!("the subproblem has no other cones"),
        }
    }
    // row maps: equalities in order, then orthant rows, then cones in order
    let mut a_of = vec![usize::MAX; kind.len()];
    let mut g_of = vec![usize::MAX; kind.len()];
    let (mut na, mut ng) = (0, 0);
    for (r, &k) in kind.iter().enumerate() {
        if k == 0 {
            a_of[r] = na;
            na += 1;
        }
    }
    for want in [1u8, 2] {
        for (r, &k) in kind.iter().enumerate() {
            if k == want {
                g_of[r] = ng;
                ng += 1;
            }
        }
    }
    let (mut ta, mut tg) = (vec![], vec![]);
    let a = &sub.a;
    for c in 0..n {
        for t in a.colptr[c]..a.colptr[c + 1] {
            let r = a.rowval[t];
            if kind[r] == 0 {
                ta.push((a_of[r], c, a.nzval[t]));
            } else {
                tg.push((g_of[r], c, a.nzval[t]));
            }
        }
    }
    let mut b = vec![0.0; na];
    let mut h = vec![0.0; ng];
    for (r, &k) in kind.iter().enumerate() {
        if k == 0 {
            b[a_of[r]] = sub.b[r];
        } else {
            h[g_of[r]] = sub.b[r];
        }
    }
    let pt: Vec<(usize, usize, f64)> = (0..n)
        .flat_map(|c| {
            (sub.p.colptr[c]..sub.p.colptr[c + 1])
                .map(move |t| (sub.p.rowval[t], c, sub.p.nzval[t]))
        })
        .collect();
    SocpProblem {
        n,
        m: ng,
        p: na,
        l,
        q,
        p_upper: Some(Csc::from_triplets(n, n, &pt)),
        c: sub.q.clone(),
        a: Csc::from_triplets(na, n, &ta),
        b,
        g: Csc::from_triplets(ng, n, &tg),
        h,
    }
}

/// The subproblem, built by the reference's assembly about the generated
/// solver's first reference trajectory (its dilations clamped), as in the
/// feasibility test.
fn first_subproblem() -> SocpProblem {
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            use obstacle_avoidance::{model, solver};
            let mut x = [[0.0; model::NX]; model::NODES];
            let mut u = [[0.0; model::NU]; model::NODES];
            for (k, row) in x.iter_mut().enumerate() {
                for (i, v) in row.iter_mut().enumerate() {
                    let sign = if (k + i) % 2 == 0 { 1.0 } else { -1.0 };
                    *v = model::STATE_UPPER[i].unwrap_or(0.0) + sign * 1e3;
                }
            }
            for row in u.iter_mut() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = model::CONTROL_LOWER[j].unwrap_or(0.0) - 1e2;
                }
            }
            let mut s = Box::new(solver::Solver::new());
            s.set_guess(&x, &u, 1e3);
            s.settings.max_iterations = 1;
            let mut cap = Capture::default();
            s.solve(&mut cap);
            let mut pb = reference::Problem::from_file(&source_path("obstacle_avoidance"))
                .expect("problem file");
            pb.settings.integrator = Integrator::Rk4 {
                substeps: pb.settings.substeps,
            };
            let first = cap.snapshots.first().expect("one subproblem");
            let lin = rs::linearize(&pb, &first.reference).expect("integration");
            let sub = rs::assemble(&pb, &lin, &first.reference, first.weight, first.cost_weight);
            to_socp(&sub)
        })
        .expect("spawn");
    worker.join().expect("subproblem")
}

/// Ours ends `Solved` at Clarabel's unequilibrated optimum (both at the
/// default tolerances 1e-8), after the stalled first run and the recovery;
/// with the right-hand sides scaled from the start, in the recovery's
/// iterations alone. Measured: 200 + 19 iterations, objective
/// 2.484850384e8 against Clarabel's 2.484850377e8 (3e-9 apart).
#[test]
fn recovery_solves_the_absurd_guess_subproblem() {
    let problem = first_subproblem();
    if let Ok(path) = std::env::var("SUBPROBLEM_JSON") {
        std::fs::write(path, problem.to_json_string()).expect("write the subproblem");
    }
    let inf = |v: &[f64]| v.iter().fold(0.0f64, |a, e| a.max(e.abs()));
    assert!(inf(&problem.b) > 1e7 && inf(&problem.a.nzval) > 1e7);
    let unequilibrated = Settings {
        equilibrate_enable: false,
        ..Settings::default()
    };
    let theirs = clarabel_ref::solve_with(&problem, &unequilibrated);
    assert_eq!(theirs.status, Status::Solved, "Clarabel: {theirs:?}");
    let equilibrated = clarabel_ref::solve_with(&problem, &Settings::default());
    assert_eq!(equilibrated.status, Status::PrimalInfeasible);

    let defaults = Settings::default();
    let ours = compare::solve_ours(&problem, &defaults).expect("valid structure");
    let scaled = Settings {
        equilibrate_rhs: true,
        ..defaults
    };
    let direct = compare::solve_ours(&problem, &scaled).expect("valid structure");
    println!(
        "ours: {:?} in {} it, obj {:.12e}; right-hand sides scaled from the start: {:?} in {} it, \
         obj {:.12e}; Clarabel without equilibration: {:?} in {} it, obj {:.12e}",
        ours.info.status,
        ours.info.iterations,
        ours.info.objective,
        direct.info.status,
        direct.info.iterations,
        direct.info.objective,
        theirs.status,
        theirs.iterations,
        theirs.objective
    );
    for (what, r) in [("recovered", &ours), ("scaled", &direct)] {
        assert_eq!(r.info.status, Status::Solved, "{what}: {:?}", r.info);
        let gap = relative_gap(r.info.objective, theirs.objective);
        assert!(
            gap <= 1e-7,
            "{what}: objective {:.12e} vs {:.12e}",
            r.info.objective,
            theirs.objective
        );
        Residuals::of(&problem, &r.x, &r.y, &r.z, &r.s)
            .check(1e-6)
            .unwrap_or_else(|e| panic!("{what}: {e}"));
    }
    // the first run stalls to the iteration limit; the recovery is the
    // scaled run, iterate for iterate
    assert!(ours.info.iterations > defaults.max_iter);
    assert_eq!(
        ours.info.iterations,
        defaults.max_iter + direct.info.iterations
    );
    assert_eq!(ours.x, direct.x);
}
