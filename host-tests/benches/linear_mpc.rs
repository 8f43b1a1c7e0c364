//! Linear MPC benchmark (`shared/problems/linear_mpc.md`): per-step solve
//! time of the closed loops on the figure-eight (`fig8v`, `fig8`) and the saturated
//! hover recovery, ours and Clarabel (its Rust crate, set up once, `q` and
//! `b` updated in place) in the same run, at the peers' tolerance (1e-8,
//! the runtime's and Clarabel's default) and at the per-step settings of
//! the tests (1e-10). N = 20 runs the generated crate `linear_mpc`; N = 10
//! and 30 run the same runtime over host-side pattern slices.
//!
//! Each closed loop runs `RUNS` times; a step's time is its median over the
//! runs, and the table gives the median, 99th percentile and maximum over
//! the 200 steps (the peers: median of 5 runs). The Riccati solver starts
//! each step from the last solution shifted one stage (`solve_shifted`;
//! the rows "cold starts" solve from its own initial point) and polishes
//! (the rows "no polishing": `polish_mu = 0`, interior-point iterations
//! only); the conic crate and Clarabel start from their own points.
//!
//! ```text
//! cargo bench -p host-tests --bench linear_mpc [-- [--riccati-only] [--horizon N]]
//! cargo bench -p host-tests --bench linear_mpc -- --callgrind [fig8v|fig8|hover]
//!     [--no-equilibrate] [--no-refine] [--tol-1e-8]
//!     [--riccati [--floor F] | --riccati-cold] [--gap G] [--no-polish]
//! ```
//!
//! The `--callgrind` mode runs one closed loop of the generated crate at the
//! per-step settings (or with equilibration or refinement off, or the
//! default tolerances), or of the Riccati crate `linear_mpc_riccati` at
//! the per-step settings of the tests (shifted starts, optionally with the
//! warm-start floor `F`, or cold starts; `G` replaces the gap tolerances), then checks each step's input against Clarabel's for the same
//! state; under `valgrind --tool=callgrind
//! --toggle-collect='linear_mpc::Solver::solve'` (Riccati:
//! `--toggle-collect='*lqip*Solver*run*'`) it counts the instructions of the
//! 200 solves only.

use host_tests::mpc::generated::{GENERATED_HORIZON, GeneratedStep};
use host_tests::mpc::report::{TimedLoop, timed};
use host_tests::mpc::riccati::{self, GeneratedRiccatiStep, RiccatiStep};
use host_tests::mpc::scenario::{STEPS, Scenario, simulate, window};
use host_tests::mpc::step::{ClarabelStep, HostStep, StepSolver};
use host_tests::mpc::step_settings;
use solver_core::conic::Settings;

const RUNS: usize = 5;

fn row(solver: &str, horizon: usize, tol: &str, l: &TimedLoop) {
    println!(
        "| {horizon} | {} | {solver} | {tol} | {:.1} / {:.1} / {:.1} | {} / {} | {} | {:.4} |",
        l.scenario.name(),
        l.median_s * 1e6,
        l.p99_s * 1e6,
        l.max_s * 1e6,
        l.median_iterations(),
        l.run.max_iterations(),
        l.unsolved(),
        l.run.tracking_rms
    );
}

/// The Riccati solver's settings with the gap and feasibility tolerances
/// of `settings`.
fn riccati_settings(settings: &Settings<f64>) -> solver_core::lqip::Settings<f64> {
    let mut lq = riccati::step_settings();
    lq.tol_feas = settings.tol_feas;
    lq.tol_gap_abs = settings.tol_gap_abs;
    lq.tol_gap_rel = settings.tol_gap_rel;
    lq
}

/// The Riccati solver of the horizon (the generated crate at N = 20),
/// shifted or cold starts.
fn riccati_step(
    horizon: usize,
    lq: solver_core::lqip::Settings<f64>,
    cold: bool,
) -> Box<dyn StepSolver> {
    match (horizon, cold) {
        (10, false) => Box::new(RiccatiStep::<9>::with_settings(lq)),
        (10, true) => Box::new(RiccatiStep::<9>::with_settings(lq).cold()),
        (20, false) => Box::new(GeneratedRiccatiStep::with_settings(lq)),
        (20, true) => Box::new(GeneratedRiccatiStep::with_settings(lq).cold()),
        (_, false) => Box::new(RiccatiStep::<29>::with_settings(lq)),
        (_, true) => Box::new(RiccatiStep::<29>::with_settings(lq).cold()),
    }
}

/// Polishing off ([`solver_core::lqip::Settings::polish_mu`] = 0).
fn unpolished(mut lq: solver_core::lqip::Settings<f64>) -> solver_core::lqip::Settings<f64> {
    lq.polish_mu = 0.0;
    lq
}

fn ours(horizon: usize, settings: Settings<f64>) -> Box<dyn StepSolver> {
    if horizon == 20 {
        Box::new(GeneratedStep::with_settings(settings))
    } else {
        Box::new(HostStep::with_settings(horizon, settings).expect("analysis"))
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(at) = args.iter().position(|a| a == "--callgrind") {
        let scenario = args
            .get(at + 1)
            .and_then(|n| Scenario::from_name(n))
            .unwrap_or(Scenario::Fig8v);
        let mut settings = step_settings();
        if args.iter().any(|a| a == "--no-equilibrate") {
            settings.equilibrate_enable = false;
        }
        if args.iter().any(|a| a == "--no-refine") {
            settings.iterative_refinement_enable = false;
        }
        if args.iter().any(|a| a == "--tol-1e-8") {
            let d = Settings::<f64>::default();
            settings.tol_gap_abs = d.tol_gap_abs;
            settings.tol_gap_rel = d.tol_gap_rel;
            settings.tol_feas = d.tol_feas;
        }
        // the Riccati crate at the per-step settings of the tests
        let mut lq = riccati::step_settings();
        if args.iter().any(|a| a == "--tol-1e-8") {
            let d = solver_core::lqip::Settings::<f64>::new();
            lq.tol_gap_abs = d.tol_gap_abs;
            lq.tol_gap_rel = d.tol_gap_rel;
            lq.tol_feas = d.tol_feas;
        }
        let value = |flag: &str| -> Option<f64> {
            args.iter()
                .position(|a| a == flag)
                .and_then(|i| args.get(i + 1))
                .and_then(|v| v.parse().ok())
        };
        if let Some(v) = value("--floor") {
            lq.warm_start_floor = v;
        }
        if let Some(v) = value("--gap") {
            lq.tol_gap_abs = v;
            lq.tol_gap_rel = v;
        }
        if args.iter().any(|a| a == "--no-polish") {
            lq = unpolished(lq);
        }
        let mut s: Box<dyn StepSolver> = if args.iter().any(|a| a == "--riccati-cold") {
            Box::new(GeneratedRiccatiStep::with_settings(lq).cold())
        } else if args.iter().any(|a| a == "--riccati") {
            Box::new(GeneratedRiccatiStep::with_settings(lq))
        } else {
            Box::new(GeneratedStep::with_settings(settings))
        };
        let run = simulate(s.as_mut(), scenario, STEPS);
        // Clarabel at 1e-12, the reference of the tests
        let tight = Settings {
            tol_gap_abs: 1e-12,
            tol_gap_rel: 1e-12,
            tol_feas: 1e-12,
            ..step_settings()
        };
        let mut reference = ClarabelStep::new(GENERATED_HORIZON, &tight).expect("Clarabel setup");
        let mut refs = Vec::new();
        let path = scenario.path();
        let mut worst_du: f64 = 0.0;
        for (k, (x, out)) in run.states.iter().zip(&run.steps).enumerate() {
            window(&path, k, GENERATED_HORIZON, &mut refs);
            let theirs = reference.step(x, &refs);
            for (a, b) in out.u0.iter().zip(&theirs.u0) {
                worst_du = worst_du.max((a - b).abs());
            }
        }
        println!(
            "{}: {} steps, {} solved, {} iterations in all, max {}, max |u0 - u0_clarabel| {:.1e}",
            scenario.name(),
            run.steps.len(),
            run.steps
                .iter()
                .filter(|s| s.status == solver_core::conic::Status::Solved)
                .count(),
            run.steps.iter().map(|s| s.iterations).sum::<usize>(),
            run.max_iterations(),
            worst_du
        );
        let per_step: Vec<String> = run.steps.iter().map(|s| s.iterations.to_string()).collect();
        println!("iterations per step: {}", per_step.join(" "));
        return;
    }
    let only_riccati = args.iter().any(|a| a == "--riccati-only");
    let only_horizon: Option<usize> = args
        .iter()
        .position(|a| a == "--horizon")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok());
    let tolerances = [("1e-8", Settings::default()), ("1e-10", step_settings())];
    println!(
        "| N | loop | solver | tol | per step median / p99 / max [us] | iterations median / max | unsolved | position RMS [m] |"
    );
    println!("|---:|---|---|---|---|---|---:|---:|");
    for horizon in [10, 20, 30] {
        if only_horizon.is_some_and(|h| h != horizon) {
            continue;
        }
        for scenario in Scenario::ALL {
            for (tol, settings) in &tolerances {
                let name = if horizon == 20 {
                    "Riccati (generated crate)"
                } else {
                    "Riccati (lqip runtime)"
                };
                let lq = riccati_settings(settings);
                // the per-step settings of the tests: gap 1e-13, residuals 1e-10
                let per_step = riccati::step_settings();
                let mut rows = vec![(name.to_string(), *tol, lq, false)];
                if *tol == "1e-8" {
                    rows.push((format!("{name}, no polishing"), *tol, unpolished(lq), false));
                } else {
                    rows.push((name.to_string(), "gap 1e-13", per_step, false));
                    rows.push((
                        format!("{name}, no polishing"),
                        "gap 1e-13",
                        unpolished(per_step),
                        false,
                    ));
                    rows.push((format!("{name}, cold starts"), "gap 1e-13", per_step, true));
                }
                for (label, tol, lq, cold) in rows {
                    let mut r = riccati_step(horizon, lq, cold);
                    let l = timed(r.as_mut(), scenario, RUNS);
                    row(&label, horizon, tol, &l);
                }
                if only_riccati {
                    continue;
                }
                let name = if horizon == 20 {
                    "ours (generated crate)"
                } else {
                    "ours (runtime)"
                };
                let mut s = ours(horizon, *settings);
                let l = timed(s.as_mut(), scenario, RUNS);
                row(name, horizon, tol, &l);
                let mut c = ClarabelStep::new(horizon, settings).expect("Clarabel setup");
                let l = timed(&mut c, scenario, RUNS);
                row("Clarabel (Rust crate)", horizon, tol, &l);
            }
        }
    }
}
