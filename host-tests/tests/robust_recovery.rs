//! Recovery after failure: a solver object that has just failed (infeasible
//! data, NaN input, an iteration limit forced through the settings) gives,
//! once its valid data are restored, exactly the result of a fresh solver.
//!
//! The comparison is bitwise (every float of the solution and of the
//! summary by `to_bits`): each solve recomputes all of its state from the
//! data, the settings and, for SCvx, the stored trajectory, so nothing of
//! the failed solve may leak into the next. A generated SCvx solver warm
//! starts from its stored trajectory by design (after a solve that ran,
//! the best iterate of the failed run); recovery there is
//! `reset_guess()`, documented as the cold start. A solve rejected with
//! `InvalidInput` computes nothing, so the next one needs no reset.

use solver_core::conic::{Info, Status};
use solver_core::scvx::{self, NoObserver, Summary};

/// The bit patterns of a conic summary's numbers.
fn info_bits(i: &Info<f64>) -> (Status, usize, [u64; 7]) {
    (
        i.status,
        i.iterations,
        [
            i.objective,
            i.dual_objective,
            i.gap_abs,
            i.gap_rel,
            i.res_primal,
            i.res_dual,
            0.0,
        ]
        .map(f64::to_bits),
    )
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Status, summary and every output of a generated conic solver.
macro_rules! conic_result {
    ($s:expr, $info:expr) => {{
        let s = &$s;
        (
            info_bits(&$info),
            bits(s.x()),
            bits(s.y()),
            bits(s.z()),
            bits(s.s()),
        )
    }};
}

/// Runs the three failures on one generated conic solver, restoring the
/// committed data after each, and compares with a fresh solver.
macro_rules! conic_recovery {
    ($krate:ident, $infeasible_h:expr) => {{
        use $krate as k;
        let mut fresh = Box::new(k::Solver::new());
        let fresh_info = fresh.solve();
        assert_eq!(fresh_info.status, Status::Solved);
        let expected = conic_result!(fresh, fresh_info);

        let mut s = Box::new(k::Solver::new());
        // 1. infeasible right-hand side
        let h: Vec<f64> = $infeasible_h;
        s.set_h(&h).expect("length");
        let failed = s.solve();
        assert_eq!(failed.status, Status::PrimalInfeasible, "{failed:?}");
        s.set_h(&k::DEFAULT_H).expect("length");
        let info = s.solve();
        assert_eq!(conic_result!(s, info), expected, "after PrimalInfeasible");

        // 2. NaN in the cost
        let mut c = k::DEFAULT_C.to_vec();
        c[0] = f64::NAN;
        s.set_c(&c).expect("length");
        assert_eq!(s.solve().status, Status::InvalidInput);
        s.set_c(&k::DEFAULT_C).expect("length");
        let info = s.solve();
        assert_eq!(conic_result!(s, info), expected, "after InvalidInput");

        // 3. iteration limit
        s.settings_mut().max_iter = 2;
        let failed = s.solve();
        assert_eq!(failed.status, Status::MaxIterations, "{failed:?}");
        *s.settings_mut() = k::DEFAULT_SETTINGS;
        let info = s.solve();
        assert_eq!(conic_result!(s, info), expected, "after MaxIterations");

        // 4. all three in a row, then the valid data
        s.set_h(&h).expect("length");
        let _ = s.solve();
        s.set_c(&c).expect("length");
        let _ = s.solve();
        s.set_h(&k::DEFAULT_H).expect("length");
        s.set_c(&k::DEFAULT_C).expect("length");
        s.settings_mut().max_iter = 1;
        let _ = s.solve();
        *s.settings_mut() = k::DEFAULT_SETTINGS;
        let info = s.solve();
        assert_eq!(
            conic_result!(s, info),
            expected,
            "after a sequence of failures"
        );
        fresh_info
    }};
}

/// `linear_mpc`: every conic row is one side of a box on one variable
/// (`G` is `+-I` in pairs), so a right-hand side of -1 on all of them asks
/// for `x <= -1` and `x >= 1` at once.
#[test]
fn generated_conic_solver_recovers() {
    let info = conic_recovery!(linear_mpc, vec![-1.0; linear_mpc::M]);
    println!(
        "linear_mpc: {:?} in {} iterations",
        info.status, info.iterations
    );
}

/// `powered_descent_socp`: its orthant rows (the first `L`) with the
/// right-hand side -1e3 (the solver reports a certificate of infeasibility,
/// asserted in the macro).
#[test]
fn generated_socp_solver_recovers() {
    use powered_descent_socp as k;
    let mut h = k::DEFAULT_H.to_vec();
    h.iter_mut().take(k::L).for_each(|v| *v = -1e3);
    let info = conic_recovery!(powered_descent_socp, h);
    println!(
        "powered_descent_socp: {:?} in {} iterations",
        info.status, info.iterations
    );
}

fn summary_bits(r: &Summary<f64>) -> (scvx::Status, usize, [u64; 4]) {
    (
        r.status,
        r.iterations,
        [
            r.objective,
            r.final_time,
            r.max_virtual_control,
            r.max_violation,
        ]
        .map(f64::to_bits),
    )
}

/// Status, summary and the whole returned trajectory of a generated SCvx
/// solver.
macro_rules! scvx_result {
    ($s:expr, $r:expr) => {{
        let s = &$s;
        (
            summary_bits(&$r),
            bits(s.states()),
            bits(s.controls()),
            bits(s.dilations()),
        )
    }};
}

/// Runs the failures on one generated SCvx solver and compares each
/// recovered solve with a fresh solver's.
macro_rules! scvx_recovery {
    ($krate:ident, $unreachable_final:expr, $nan_params:expr) => {{
        use $krate::{model, solver};
        let mut fresh = Box::new(solver::Solver::new());
        let fresh_r = fresh.solve(&mut NoObserver);
        assert_eq!(fresh_r.status, scvx::Status::Converged);
        let expected = scvx_result!(fresh, fresh_r);
        let default_final: [f64; model::NX] = model::FINAL_STATE.map(|v| v.unwrap_or(0.0));

        let mut s = Box::new(solver::Solver::new());
        // 1. a target outside the state bounds
        let xf: [f64; model::NX] = $unreachable_final;
        s.set_final_state(&xf);
        s.reset_guess();
        let failed = s.solve(&mut NoObserver);
        assert_ne!(failed.status, scvx::Status::Converged, "{failed:?}");
        s.set_final_state(&default_final);
        s.reset_guess();
        let r = s.solve(&mut NoObserver);
        assert_eq!(scvx_result!(s, r), expected, "after {:?}", failed.status);

        // 2. NaN input: rejected before anything is computed, so the
        // stored trajectory is still the cold-start guess
        s.reset_guess();
        let mut nan_initial = model::INITIAL_STATE.map(|v| v.unwrap_or(0.0));
        nan_initial[0] = f64::NAN;
        s.set_initial_state(&nan_initial);
        let failed = s.solve(&mut NoObserver);
        assert_eq!(failed.status, scvx::Status::InvalidInput);
        assert_eq!(failed.iterations, 0);
        s.set_initial_state(&model::INITIAL_STATE.map(|v| v.unwrap_or(0.0)));
        let set_nan: fn(&mut model::Params) -> bool = $nan_params;
        if set_nan(&mut s.params) {
            let failed = s.solve(&mut NoObserver);
            assert_eq!(failed.status, scvx::Status::InvalidInput);
            s.params = model::Params::DEFAULT;
        }
        let r = s.solve(&mut NoObserver);
        assert_eq!(scvx_result!(s, r), expected, "after InvalidInput, no reset");

        // 3. SCvx iteration limit
        s.reset_guess();
        s.settings.max_iterations = 2;
        let failed = s.solve(&mut NoObserver);
        assert_eq!(failed.status, scvx::Status::IterationLimit, "{failed:?}");
        s.settings = solver::default_settings();
        s.reset_guess();
        let r = s.solve(&mut NoObserver);
        assert_eq!(scvx_result!(s, r), expected, "after IterationLimit");

        // 4. conic iteration limit inside the subproblems
        s.reset_guess();
        s.settings.conic.max_iter = 3;
        let failed = s.solve(&mut NoObserver);
        assert_eq!(
            failed.status,
            scvx::Status::SubproblemFailure(Status::MaxIterations),
            "{failed:?}"
        );
        s.settings = solver::default_settings();
        s.reset_guess();
        let r = s.solve(&mut NoObserver);
        assert_eq!(scvx_result!(s, r), expected, "after SubproblemFailure");
        fresh_r
    }};
}

#[test]
fn generated_scvx_solver_recovers_dubins_car() {
    let r = scvx_recovery!(dubins_car, [0.0, 100.0, 0.0, 0.0], |p| {
        p.radius = f64::NAN;
        true
    });
    println!("dubins_car: {:?} in {} iterations", r.status, r.iterations);
}

#[test]
fn generated_scvx_solver_recovers_brachistochrone() {
    // no runtime parameters
    let r = scvx_recovery!(brachistochrone, [1e3, -1e3, 0.0], |_| false);
    println!(
        "brachistochrone: {:?} in {} iterations",
        r.status, r.iterations
    );
}
