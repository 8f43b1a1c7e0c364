//! The stage-wise Riccati interior-point method (`solver_core::lqip`) and
//! its generated crate `linear_mpc_riccati` on linear MPC
//! (`shared/problems/linear_mpc.md`): the cold hover solve against the
//! published optimum and Clarabel at N = 10, 20, 30; the closed loops with
//! every step's input checked against Clarabel's for the same measured
//! state, with shifted and with cold starts; the crate's unrolled products
//! against the dense ones; absent bounds and affine dynamics against
//! Clarabel; bad input; single precision.

// index loops over the matrices read like the formulas they check
#![allow(clippy::needless_range_loop)]
use host_tests::clarabel_ref;
use host_tests::mpc::check;
use host_tests::mpc::riccati::{
    GENERATED_RICCATI_HORIZON, GeneratedRiccatiStep, RiccatiStep, decision_vector, model,
    set_step_data, step_settings,
};
use host_tests::mpc::scenario::{STEPS, Scenario};
use host_tests::mpc::step::{ClarabelStep, StepSolver};
use host_tests::mpc::{self, A, B, NU, NX, Q_DIAG, R_DIAG, U_MAX, X_MAX};
use solver_core::lqip::{Bounds, Dense, Dynamics, Settings, Solver, Status};

/// Published optimum of the cold hover solve (Clarabel at 1e-10): N, J*,
/// u0*, active input bounds.
const COLD: [(usize, f64, [f64; NU], usize); 3] = [
    (10, 2166.158745, [0.5, 0.5, 0.5, 0.5], 20),
    (20, 4004.949602, [0.491296, 0.470525, 0.5, 0.5], 38),
    (30, 4987.126581, [0.489948, 0.454590, 0.5, 0.5], 50),
];

/// Clarabel's settings for the reference answers: every tolerance at
/// 1e-12. At 1e-10 Clarabel's inputs in the saturated hover transient lie
/// up to 5.3e-6 from the exact optimum (the cost is flat along weakly
/// active bounds); at 1e-12 within 5e-8 of this solver run at 1e-14.
fn reference_settings() -> solver_core::conic::Settings<f64> {
    solver_core::conic::Settings {
        tol_gap_abs: 1e-12,
        tol_gap_rel: 1e-12,
        tol_feas: 1e-12,
        ..mpc::step_settings()
    }
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn runtime(horizon: usize) -> Box<dyn StepSolver> {
    match horizon {
        10 => Box::new(RiccatiStep::<9>::new()),
        20 => Box::new(RiccatiStep::<19>::new()),
        30 => Box::new(RiccatiStep::<29>::new()),
        _ => unreachable!("no instance for N = {horizon}"),
    }
}

#[test]
fn cold_hover_solve_matches_the_published_optimum_and_clarabel() {
    for (horizon, j_star, u0_star, active) in COLD {
        let mut ours = runtime(horizon);
        let refs = vec![mpc::HOVER_REFERENCE; horizon - 1];
        let out = ours.step(&mpc::HOVER_X0, &refs);
        assert_eq!(out.status, Status::Solved, "N = {horizon}");
        let constant = mpc::reference_constant(horizon, &mpc::HOVER_REFERENCE);
        let j = out.objective + constant;
        assert!(
            (j - j_star).abs() < 1e-4,
            "N = {horizon}: J = {j} against {j_star}"
        );
        assert!(
            max_abs_diff(&out.u0, &u0_star) < 1e-6,
            "N = {horizon}: u0 = {:?} against {u0_star:?}",
            out.u0
        );
        let (on_bound, inputs) = mpc::active_input_bounds(horizon, ours.solution(), 1e-5);
        assert_eq!(on_bound, active, "N = {horizon}: active input bounds");
        assert_eq!(inputs, NU * (horizon - 1));

        let reference = clarabel_ref::solve_with(&mpc::hover_qp(horizon), &reference_settings());
        assert_eq!(reference.status, solver_core::conic::Status::Solved);
        let dz = max_abs_diff(ours.solution(), &reference.x);
        assert!(dz < 1e-6, "N = {horizon}: max |z - z_clarabel| = {dz:e}");
        assert!((reference.objective - out.objective).abs() < 1e-6 * j_star);
    }
}

#[test]
fn generated_crate_holds_the_problem_data_and_solves_like_the_runtime() {
    for i in 0..NX {
        for j in 0..NX {
            assert_eq!(linear_mpc_riccati::A[i][j], A[i][j]);
            let q = if i == j { Q_DIAG[i] } else { 0.0 };
            assert_eq!(linear_mpc_riccati::Q[i][j], q);
            assert_eq!(linear_mpc_riccati::Q_TERMINAL[i][j], q);
        }
        assert_eq!(linear_mpc_riccati::B[i], B[i]);
        assert_eq!(linear_mpc_riccati::X_BOUNDS.lower[i], Some(-X_MAX));
        assert_eq!(linear_mpc_riccati::X_BOUNDS.upper[i], Some(X_MAX));
    }
    for i in 0..NU {
        for j in 0..NU {
            let r = if i == j { R_DIAG[i] } else { 0.0 };
            assert_eq!(linear_mpc_riccati::R[i][j], r);
        }
        assert_eq!(linear_mpc_riccati::U_BOUNDS.lower[i], Some(-U_MAX));
        assert_eq!(linear_mpc_riccati::U_BOUNDS.upper[i], Some(U_MAX));
    }
    assert_eq!(GENERATED_RICCATI_HORIZON, 20);

    let refs = vec![mpc::HOVER_REFERENCE; 19];
    let mut generated = GeneratedRiccatiStep::new();
    let a = generated.step(&mpc::HOVER_X0, &refs);
    let mut host = RiccatiStep::<19>::new();
    let b = host.step(&mpc::HOVER_X0, &refs);
    assert_eq!(a.status, Status::Solved);
    assert_eq!(a.iterations, b.iterations);
    // the crate's unrolled products round differently from the dense ones
    let dz = max_abs_diff(generated.solution(), host.solution());
    assert!(dz < 1e-9, "max |z_generated - z_runtime| = {dz:e}");

    // the crate's own settings (1e-8) solve it too, to the published J*
    let mut default = GeneratedRiccatiStep::with_crate_settings();
    let c = default.step(&mpc::HOVER_X0, &refs);
    assert_eq!(c.status, Status::Solved);
    let constant = mpc::reference_constant(20, &mpc::HOVER_REFERENCE);
    assert!((c.objective + constant - 4004.949602).abs() < 1e-3);
    assert!(c.iterations <= a.iterations);
}

/// The closed loop of `ours` on `scenario` against Clarabel at
/// [`reference_settings`] ([`check::check_closed_loop`]); the iterations
/// per step.
fn check_closed_loop<S: StepSolver>(ours: S, scenario: Scenario, du_tol: f64) -> Vec<usize> {
    check::check_closed_loop(ours, scenario, &reference_settings(), du_tol, 1e-9)
}

#[test]
fn generated_crate_closed_loop_fig8v() {
    let it = check_closed_loop(GeneratedRiccatiStep::new(), Scenario::Fig8v, 1e-6);
    assert!(it.iter().all(|&n| n <= 10), "{it:?}");
}

#[test]
fn generated_crate_closed_loop_fig8() {
    check_closed_loop(GeneratedRiccatiStep::new(), Scenario::Fig8, 1e-6);
}

/// Shifted starts through the saturation transients: after the cold
/// first step no step takes more than three polishing rounds.
#[test]
fn generated_crate_closed_loop_hover_recovery() {
    let it = check_closed_loop(GeneratedRiccatiStep::new(), Scenario::Hover, 1e-6);
    assert!(it.iter().all(|&n| n <= 20), "{it:?}");
    assert!(it.iter().skip(1).all(|&n| n <= 3), "{it:?}");
}

/// Cold starts: through the saturated hover transient the polish tried
/// from the interior-point iterates ends every solve within 10 iterations.
#[test]
fn generated_crate_closed_loops_with_cold_starts() {
    check_closed_loop(GeneratedRiccatiStep::new().cold(), Scenario::Fig8v, 1e-6);
    let it = check_closed_loop(GeneratedRiccatiStep::new().cold(), Scenario::Hover, 1e-6);
    assert!(it.iter().all(|&n| n <= 10), "{it:?}");
}

/// The cold hover solve at N = 10, 20, 30 ends on a polished point (zero
/// complementarity) whose decision vector and objective match Clarabel's
/// at 1e-12 (5e-7, which covers Clarabel's own error on the weakly active
/// bounds, 1.9e-7 at N = 30; 1e-9 relative); with polishing off the
/// interior-point iterate matches within the per-step tolerance (1e-6) and
/// has a positive gap.
#[test]
fn polished_and_unpolished_cold_solves_match_clarabel() {
    fn solve<const H: usize>(polish: bool) -> (solver_core::lqip::Info<f64>, Vec<f64>) {
        let mut settings = step_settings();
        if !polish {
            settings.polish_mu = 0.0;
        }
        let mut s = Box::new(Solver::<f64, NX, NU, H>::new(model(), settings));
        set_step_data(&mut s, &mpc::HOVER_X0, &vec![mpc::HOVER_REFERENCE; H]);
        let info = s.solve();
        let mut z = Vec::new();
        decision_vector(&s, &mut z);
        (info, z)
    }
    for horizon in [10, 20, 30] {
        let reference = clarabel_ref::solve_with(&mpc::hover_qp(horizon), &reference_settings());
        assert_eq!(reference.status, solver_core::conic::Status::Solved);
        for polish in [true, false] {
            let (info, z) = match horizon {
                10 => solve::<9>(polish),
                20 => solve::<19>(polish),
                _ => solve::<29>(polish),
            };
            assert_eq!(
                info.status,
                Status::Solved,
                "N = {horizon}, polish {polish}"
            );
            let dz = max_abs_diff(&z, &reference.x);
            let dj = (info.objective - reference.objective).abs() / reference.objective.abs();
            if polish {
                assert_eq!(info.gap, 0.0, "N = {horizon}: not a polished point");
                assert!(dz < 5e-7, "N = {horizon}: max |z - z_clarabel| = {dz:e}");
                assert!(dj < 1e-9, "N = {horizon}: objective {dj:e} off");
            } else {
                assert!(info.gap > 0.0, "N = {horizon}");
                assert!(dz < 1e-6, "N = {horizon}: max |z - z_clarabel| = {dz:e}");
            }
        }
    }
}

/// Without polishing, the shifted closed loop of the hover recovery still
/// matches Clarabel step by step.
#[test]
fn generated_crate_closed_loop_hover_recovery_without_polishing() {
    let mut settings = step_settings();
    settings.polish_mu = 0.0;
    let it = check_closed_loop(
        GeneratedRiccatiStep::with_settings(settings),
        Scenario::Hover,
        1e-6,
    );
    assert!(it.iter().all(|&n| n <= 20), "{it:?}");
}

/// Deterministic pseudo-random values in [-1, 1].
fn values(seed: u64, n: usize) -> Vec<f64> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

/// The crate's unrolled products against the dense products of the same
/// `A` and `B` (and against the defining sums written out here).
#[test]
fn generated_products_match_the_dense_products() {
    let mut fixed = linear_mpc_riccati::FixedDynamics;
    let mut dense = Dense::<f64, NX, NU>::ZERO;
    let model = linear_mpc_riccati::MODEL;
    assert!(dense.prepare(&model));
    assert!(fixed.prepare(&model));
    for seed in 0..20 {
        let v = values(seed, NX * NX + NX + NU + NU * NX);
        let x: [f64; NX] = std::array::from_fn(|i| v[i]);
        let u: [f64; NU] = std::array::from_fn(|i| v[NX + i]);
        let mut s = [[0.0; NX]; NX];
        for i in 0..NX {
            for j in 0..=i {
                s[i][j] = v[2 * NX + NU + i * NX + j];
                s[j][i] = s[i][j];
            }
        }
        let m: [[f64; NX]; NU] =
            std::array::from_fn(|c| std::array::from_fn(|j| v[NX * NX + NX + NU + c * NX + j]));
        let close = |a: &[f64], b: &[f64]| max_abs_diff(a, b) < 1e-13;
        // A x and A'x by the defining sums
        let ax: Vec<f64> = (0..NX)
            .map(|i| (0..NX).map(|j| A[i][j] * x[j]).sum())
            .collect();
        let atx: Vec<f64> = (0..NX)
            .map(|j| (0..NX).map(|i| A[i][j] * x[i]).sum())
            .collect();
        assert!(close(&fixed.a_x(&x), &ax));
        assert!(close(&fixed.at_x(&x), &atx));
        assert!(close(&fixed.b_u(&u), &dense.b_u(&u)));
        assert!(close(&fixed.bt_x(&x), &dense.bt_x(&x)));
        let flat = |m: &[[f64; NX]]| m.iter().flatten().copied().collect::<Vec<_>>();
        assert!(close(&flat(&fixed.bt_m(&s)), &flat(&dense.bt_m(&s))));
        let fm = fixed.m_b(&m);
        let dm = dense.m_b(&m);
        assert!(close(
            &fm.iter().flatten().copied().collect::<Vec<_>>(),
            &dm.iter().flatten().copied().collect::<Vec<_>>()
        ));
        let mut fo = [[0.0; NX]; NX];
        let mut d_o = [[0.0; NX]; NX];
        fixed.at_s_a(&s, &mut fo);
        dense.at_s_a(&s, &mut d_o);
        let mut atsa = [[0.0; NX]; NX];
        for i in 0..NX {
            for j in 0..NX {
                for k in 0..NX {
                    for l in 0..NX {
                        atsa[i][j] += A[k][i] * s[k][l] * A[l][j];
                    }
                }
            }
        }
        assert!(close(&flat(&fo), &flat(&atsa)));
        assert!(close(&flat(&d_o), &flat(&atsa)));
    }
}

/// The crate's products are those of its own `A` and `B` only: a solver
/// whose model changed ends `InvalidInput`, and solves again once the
/// model is restored.
#[test]
fn generated_solver_rejects_a_changed_model() {
    let mut s = Box::new(linear_mpc_riccati::new_solver());
    let refs = [mpc::HOVER_REFERENCE; linear_mpc_riccati::STAGES];
    s.set_tracking(&mpc::HOVER_X0, &refs);
    assert_eq!(s.solve().status, Status::Solved);
    s.model_mut().a[0][4] *= 2.0;
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.model_mut().a[0][4] = A[0][4];
    s.model_mut().b[11][2] = 0.0;
    assert_eq!(s.solve_shifted().status, Status::InvalidInput);
    s.model_mut().b[11][2] = B[11][2];
    assert_eq!(s.solve().status, Status::Solved);
}

/// A shifted start without a solved last step is the cold start, and a
/// shifted start from the optimum of the same data ends at that optimum.
#[test]
fn shifted_start_falls_back_to_the_cold_start() {
    let mut a = hover_solver::<19>();
    let mut b = hover_solver::<19>();
    let ia = a.solve();
    let ib = b.solve_shifted();
    assert_eq!(ia, ib);
    assert_eq!(a.inputs(), b.inputs());
    // an unsolved step: the next shifted start is cold again
    b.settings_mut().max_iter = 1;
    assert_eq!(b.solve_shifted().status, Status::MaxIterations);
    b.settings_mut().max_iter = 100;
    let ic = b.solve_shifted();
    assert_eq!(ic, ia);
    // the hover reference is constant: after the shift the optimum is
    // that of x_0 = x_1, which Clarabel gives
    let x1 = b.states()[0];
    *b.x0_mut() = x1;
    let info = b.solve_shifted();
    assert_eq!(info.status, Status::Solved);
    let mut z = Vec::new();
    decision_vector(&b, &mut z);
    let mut problem = mpc::hover_qp(20);
    mpc::fill_b(&x1, &mut problem.b);
    let reference = clarabel_ref::solve_with(&problem, &reference_settings());
    let dz = max_abs_diff(&z, &reference.x);
    assert!(dz < 1e-6, "max |z - z_clarabel| = {dz:e}");
}

#[test]
fn runtime_closed_loops_at_horizons_10_and_30() {
    for scenario in Scenario::ALL {
        check_closed_loop(RiccatiStep::<9>::new(), scenario, 1e-5);
        check_closed_loop(RiccatiStep::<29>::new(), scenario, 1e-5);
    }
}

/// The hover problem with affine terms `c_k` and with the state bounds
/// absent (they are inactive at its optimum), against Clarabel on the same
/// data.
#[test]
fn affine_dynamics_and_absent_bounds_match_clarabel() {
    const H: usize = 19;
    let mut c = [[0.0; NX]; H];
    for (k, ck) in c.iter_mut().enumerate() {
        for (i, v) in ck.iter_mut().enumerate() {
            *v = 1e-3 * ((k * NX + i) as f64 * 0.7).sin();
        }
    }
    let mut problem = mpc::hover_qp(H + 1);
    for (k, ck) in c.iter().enumerate() {
        for (i, v) in ck.iter().enumerate() {
            problem.b[k * NX + i] += v;
        }
    }
    let reference = clarabel_ref::solve_with(&problem, &reference_settings());
    assert_eq!(reference.status, solver_core::conic::Status::Solved);

    let mut m = model::<f64>();
    m.x_bounds = Bounds::NONE;
    // absent lower bounds on the inputs: the optimum has none active
    let (_, inputs) = mpc::active_input_bounds(H + 1, &reference.x, 1e-5);
    assert_eq!(inputs, NU * H);
    let lower_active = (0..H)
        .flat_map(|k| (0..NU).map(move |i| (k, i)))
        .any(|(k, i)| (reference.x[mpc::u_index(k) + i] + U_MAX).abs() < 1e-5);
    if !lower_active {
        m.u_bounds.lower = [None; NU];
    }
    let mut solver = Box::new(Solver::<f64, NX, NU, H>::new(m, step_settings()));
    let refs = vec![mpc::HOVER_REFERENCE; H];
    set_step_data(&mut solver, &mpc::HOVER_X0, &refs);
    *solver.affine_mut() = c;
    let info = solver.solve();
    assert_eq!(info.status, Status::Solved);
    let mut z = Vec::new();
    decision_vector(&solver, &mut z);
    let dz = max_abs_diff(&z, &reference.x);
    assert!(dz < 1e-6, "max |z - z_clarabel| = {dz:e}");
    // absent bounds have no multiplier
    let (zu, zl) = solver.state_bound_multipliers();
    assert!(zu.iter().chain(zl).flatten().all(|v| *v == 0.0));
}

fn hover_solver<const H: usize>() -> Box<Solver<f64, NX, NU, H>> {
    let mut s = Box::new(Solver::new(model::<f64>(), step_settings()));
    let refs = vec![mpc::HOVER_REFERENCE; H];
    set_step_data(&mut s, &mpc::HOVER_X0, &refs);
    s
}

#[test]
fn bad_input_gives_invalid_input() {
    let mut s = hover_solver::<9>();
    assert_eq!(s.solve().status, Status::Solved);

    s.x0_mut()[3] = f64::NAN;
    assert_eq!(s.solve().status, Status::InvalidInput);
    assert!(s.inputs().iter().flatten().all(|v| *v == 0.0));
    s.x0_mut()[3] = 0.2;
    assert_eq!(s.solve().status, Status::Solved);

    s.q_lin_mut()[4][2] = f64::INFINITY;
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.q_lin_mut()[4][2] = 0.0;

    s.model_mut().a[0][4] = f64::NEG_INFINITY;
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.model_mut().a[0][4] = A[0][4];

    s.model_mut().u_bounds.lower[1] = Some(0.6);
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.model_mut().u_bounds.lower[1] = Some(-U_MAX);

    s.model_mut().x_bounds.upper[5] = Some(f64::NAN);
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.model_mut().x_bounds.upper[5] = Some(X_MAX);

    s.model_mut().q[0][1] = 1.0;
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.model_mut().q[0][1] = 0.0;

    s.settings_mut().max_step_fraction = 0.0;
    assert_eq!(s.solve().status, Status::InvalidInput);
    s.settings_mut().max_step_fraction = 0.99;

    assert_eq!(s.solve().status, Status::Solved);
}

#[test]
fn statuses_for_limits_infeasibility_and_indefinite_weights() {
    let mut s = hover_solver::<19>();
    s.settings_mut().max_iter = 2;
    let info = s.solve();
    assert_eq!(info.status, Status::MaxIterations);
    assert_eq!(info.iterations, 2);
    s.settings_mut().max_iter = 100;

    // x-velocity 300 m/s: x_1 = 6 m whatever the input, above the 5 m bound
    s.x0_mut()[6] = 300.0;
    let info = s.solve();
    assert_eq!(info.status, Status::PrimalInfeasible, "{info:?}");
    s.x0_mut()[6] = 0.1;

    // an indefinite input weight with no input bounds: the Riccati block
    // B'PB + R is not positive definite
    s.model_mut().u_bounds = Bounds::NONE;
    for i in 0..NU {
        s.model_mut().r[i][i] = -1e3;
    }
    assert_eq!(s.solve().status, Status::NumericalError);
}

/// Single precision: the f32 solver at its settings (1e-5) solves the
/// cold problem (every variable within 5e-4 of Clarabel's double-precision
/// answer) and every step of the saturated hover recovery, its inputs
/// within 1e-2 of Clarabel's (measured 6.0e-3: f32 resolves about 1e-7 of
/// the cost's scale, and the cost is flat along weakly active bounds).
#[test]
fn single_precision_converges_with_a_looser_tolerance() {
    let mut s = Box::new(Solver::<f32, NX, NU, 19>::new(
        model::<f32>(),
        Settings::single_precision(),
    ));
    let refs = vec![mpc::HOVER_REFERENCE; 19];
    set_step_data(&mut s, &mpc::HOVER_X0, &refs);
    let info = s.solve();
    assert_eq!(info.status, Status::Solved, "{info:?}");
    let mut z = Vec::new();
    decision_vector(&s, &mut z);
    let reference = clarabel_ref::solve_with(&mpc::hover_qp(20), &reference_settings());
    let dz = max_abs_diff(&z, &reference.x);
    assert!(dz < 5e-4, "max |z - z_clarabel| = {dz:e}");
    let constant = mpc::reference_constant(20, &mpc::HOVER_REFERENCE);
    let j = f64::from(info.objective) + constant;
    assert!((j - 4004.949602).abs() < 1e-4 * 4004.95, "J = {j}");

    // the hover recovery closed loop in f32, inputs checked step by step
    let mut clarabel = ClarabelStep::new(20, &reference_settings()).expect("Clarabel setup");
    let path = Scenario::Hover.path();
    let mut x = Scenario::Hover.start();
    let mut window = Vec::new();
    let mut worst: f64 = 0.0;
    for k in 0..STEPS {
        host_tests::mpc::scenario::window(&path, k, 20, &mut window);
        set_step_data(&mut s, &x, &window);
        let info = s.solve();
        assert_eq!(info.status, Status::Solved, "step {k}: {info:?}");
        let u: Vec<f64> = s.first_input().iter().map(|v| f64::from(*v)).collect();
        let theirs = clarabel.step(&x, &window);
        worst = worst.max(max_abs_diff(&u, &theirs.u0));
        x = mpc::propagate(&x, &theirs.u0);
    }
    assert!(worst < 1e-2, "max |u0 - u0_clarabel| in f32: {worst:e}");
}
