//! Every problem-family instance solved by Clarabel and by our solver:
//! status, objective and residual checks, plus analytic anchors of the
//! families themselves.

use codegen::socp::SocpProblem;
use host_tests::conic_checks::{Residuals, cone_violation, norm_inf};
use host_tests::families::{self, Size, mpc, pdg};
use host_tests::{clarabel_ref, compare};
use solver_core::conic::Status;

/// Residuals relative to the data and iterate scale (see `Residuals::check`).
const RESIDUAL_TOL: f64 = 1e-6;
/// Relative objective gap to Clarabel.
const GAP_TOL: f64 = 1e-6;

#[test]
fn instances_span_the_requested_sizes() {
    let all = families::all();
    assert_eq!(all.len(), 12);
    for family in ["mpc", "pdg", "portfolio", "lp"] {
        let sizes: Vec<usize> = Size::ALL
            .iter()
            .map(|s| {
                let name = format!("{family}_{}", s.suffix());
                let p = families::by_name(&name).expect("instance exists");
                assert!(all.iter().any(|(n, q)| *n == name && *q == p));
                p.n
            })
            .collect();
        assert!(sizes[0] >= 50 && sizes[0] <= 160, "{family}: {sizes:?}");
        assert!(sizes[1] >= 400 && sizes[1] <= 700, "{family}: {sizes:?}");
        assert!(sizes[2] >= 2500 && sizes[2] <= 3000, "{family}: {sizes:?}");
    }
    assert!(families::by_name("mpc_x").is_none());
    assert!(families::by_name("nothing_s").is_none());
}

#[test]
fn clarabel_solves_every_instance_and_passes_the_checks() {
    for (name, problem) in families::all() {
        let r = clarabel_ref::solve(&problem);
        assert_eq!(r.status, Status::Solved, "{name}: {:?}", r.clarabel_status);
        let res = Residuals::of(&problem, &r.x, &r.y, &r.z, &r.s);
        if let Err(e) = res.check(RESIDUAL_TOL) {
            panic!("{name}: Clarabel's answer fails the checks: {e}");
        }
        let gap = (res.objective - r.objective).abs() / r.objective.abs().max(1.0);
        assert!(
            gap < 1e-9,
            "{name}: objective {} vs {}",
            res.objective,
            r.objective
        );
    }
}

/// The cold-solve optima of `shared/problems/linear_mpc.md` (Clarabel at
/// 1e-10, objective including the constant `1/2 r'Qr` terms).
#[test]
fn mpc_hover_matches_the_published_optimum() {
    for (horizon, optimum) in [(10, 2166.158745), (20, 4004.949602), (30, 4987.126581)] {
        let problem = mpc::hover(horizon, &mpc::HOVER_X0, &mpc::HOVER_REFERENCE);
        assert_eq!(problem.n, 16 * (horizon - 1));
        let r = clarabel_ref::solve(&problem);
        assert_eq!(r.status, Status::Solved);
        let value = r.objective + mpc::reference_constant(horizon, &mpc::HOVER_REFERENCE);
        assert!(
            (value - optimum).abs() < 1e-5 * optimum,
            "N = {horizon}: {value} vs {optimum}"
        );
        // The first input saturates at the upper bound in every entry for N = 10.
        if horizon == 10 {
            for &u in &r.x[..4] {
                assert!((u - 0.5).abs() < 1e-6, "u0 = {:?}", &r.x[..4]);
            }
        }
    }
}

/// Lossless convexification: at the optimum the slack equals the thrust
/// magnitude, so the thrust honours the (nonconvex) lower bound; the lander
/// ends at rest at the origin, above the glide slope throughout.
#[test]
fn pdg_optimum_is_a_physical_landing() {
    for size in Size::ALL {
        let spec = pdg::PoweredDescent::mars(pdg::intervals(size), 0);
        let problem = spec.problem();
        let r = clarabel_ref::solve(&problem);
        assert_eq!(r.status, Status::Solved);
        let nn = spec.intervals;
        for k in 0..nn {
            let t = &r.x[10 * k + 6..10 * k + 9];
            let gamma = r.x[10 * k + 9];
            let mag = t.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(
                (mag - gamma).abs() < 1e-4 * spec.rho_max,
                "node {k}: |T| = {mag}, Gamma = {gamma}"
            );
            assert!(mag > spec.rho_min * (1.0 - 1e-4) && mag < spec.rho_max * (1.0 + 1e-6));
        }
        let final_state = &r.x[10 * nn..10 * nn + 6];
        assert!(norm_inf(final_state) < 1e-6, "{final_state:?}");
        assert!(cone_violation(&problem, &r.s) < 1e-8);
        // Fuel use is between the free-fall bound (hover thrust over t_f) and rho_max t_f.
        let fuel: f64 = (0..nn).map(|k| r.x[10 * k + 9]).sum::<f64>() * spec.final_time / nn as f64;
        assert!(fuel > spec.rho_min * spec.final_time && fuel < spec.rho_max * spec.final_time);
    }
}

#[test]
fn ours_agrees_with_clarabel_on_every_instance() {
    let mut failures = Vec::new();
    for (name, problem) in families::all() {
        match compare::solve_and_compare(&problem, GAP_TOL, RESIDUAL_TOL) {
            Ok(c) => println!(
                "{name:14} ours {:?} {:2} it  Clarabel {:2} it  gap {:.1e}",
                c.ours.info.status, c.ours.info.iterations, c.theirs.iterations, c.gap
            ),
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The committed problem file of the generated powered-descent crate is
/// the `pdg_s` instance, value for value.
#[test]
fn committed_powered_descent_file_is_pdg_s() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../generated/problems/powered_descent_socp.json"
    );
    let text = std::fs::read_to_string(path).expect("committed problem file");
    let problem = codegen::socp::SocpProblem::from_json_str(&text).expect("valid file");
    assert_eq!(problem, families::by_name("pdg_s").expect("instance"));
}

/// The checks can fail: Clarabel's answer with a perturbed `x`, with the
/// opposite sign convention for `y` or `z`, or with `s` moved outside the
/// cone is rejected.
#[test]
fn checks_reject_perturbed_answers() {
    let problem = families::by_name("pdg_s").expect("instance");
    let r = clarabel_ref::solve(&problem);
    let ok = |x: &[f64], y: &[f64], z: &[f64], s: &[f64]| {
        Residuals::of(&problem, x, y, z, s)
            .check(RESIDUAL_TOL)
            .is_ok()
    };
    assert!(ok(&r.x, &r.y, &r.z, &r.s));
    let mut x = r.x.clone();
    x[3] += 0.1;
    assert!(!ok(&x, &r.y, &r.z, &r.s));
    let minus_y: Vec<f64> = r.y.iter().map(|v| -v).collect();
    assert!(!ok(&r.x, &minus_y, &r.z, &r.s));
    let minus_z: Vec<f64> = r.z.iter().map(|v| -v).collect();
    assert!(!ok(&r.x, &r.y, &minus_z, &r.s));
    let mut s = r.s.clone();
    s[0] = -1.0;
    assert!(!ok(&r.x, &r.y, &r.z, &s));
    let mut nan = r.x.clone();
    nan[1] = f64::NAN;
    assert!(!ok(&nan, &r.y, &r.z, &r.s));
}

/// Solves every problem and collects the disagreements.
fn agree_all(problems: impl IntoIterator<Item = (String, SocpProblem)>) {
    let failures: Vec<String> = problems
        .into_iter()
        .filter_map(|(name, problem)| {
            compare::solve_and_compare(&problem, GAP_TOL, RESIDUAL_TOL)
                .err()
                .map(|e| format!("{name}: {e}"))
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Other seeds of the MPC, portfolio and LP families (perturbed initial
/// state, other random data), medium-small sizes.
#[test]
fn seeded_variants_agree_with_clarabel() {
    use host_tests::families::{lp, portfolio};
    agree_all((1..=4u64).flat_map(|seed| {
        [
            (format!("mpc seed {seed}"), mpc::perturbed(20, seed)),
            (
                format!("portfolio seed {seed}"),
                portfolio::portfolio(120, 10, 0.3, seed),
            ),
            (format!("lp seed {seed}"), lp::transport(12, 15, seed)),
        ]
    }));
}

/// Perturbed initial states of the powered-descent family (30 intervals).
#[test]
fn seeded_powered_descent_variants_agree_with_clarabel() {
    agree_all((1..=4u64).map(|seed| {
        (
            format!("pdg seed {seed}"),
            pdg::PoweredDescent::mars(30, seed).problem(),
        )
    }));
}
