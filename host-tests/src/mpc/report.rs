//! Timed closed loops for the demo and the benchmark: every scenario run
//! several times, each step's time taken as its median over the runs, then
//! the median, 99th percentile and maximum over the steps.

use std::time::Duration;

use serde_json::{Value, json};

use super::generated::{GENERATED_HORIZON, GeneratedStep};
use super::riccati::{GENERATED_RICCATI_HORIZON, GeneratedRiccatiStep};
use super::scenario::{ClosedLoop, STEPS, Scenario, percentiles, simulate};
use super::step::{ClarabelStep, StepSolver};
use super::{HOVER_REFERENCE, HOVER_X0, reference_constant, step_settings};

/// Per-step timing and outcome of one scenario.
#[derive(Clone, Debug)]
pub struct TimedLoop {
    /// Scenario run.
    pub scenario: Scenario,
    /// The first run (states, outcomes, tracking).
    pub run: ClosedLoop,
    /// Per-step time, the median over the runs.
    pub step_times: Vec<Duration>,
    /// Median, 99th percentile and maximum per-step time (s).
    pub median_s: f64,
    /// 99th percentile (s).
    pub p99_s: f64,
    /// Maximum (s).
    pub max_s: f64,
}

impl TimedLoop {
    /// Median iteration count over the steps.
    pub fn median_iterations(&self) -> usize {
        let mut it: Vec<usize> = self.run.steps.iter().map(|s| s.iterations).collect();
        it.sort_unstable();
        it.get(it.len() / 2).copied().unwrap_or(0)
    }

    /// Steps that did not end `Solved`.
    pub fn unsolved(&self) -> usize {
        self.run
            .steps
            .iter()
            .filter(|s| s.status != solver_core::conic::Status::Solved)
            .count()
    }
}

/// Runs `scenario` `runs` times (at least once) with `solver`.
pub fn timed<S: StepSolver + ?Sized>(solver: &mut S, scenario: Scenario, runs: usize) -> TimedLoop {
    let runs = runs.max(1);
    let first = simulate(solver, scenario, STEPS);
    let mut per_step: Vec<Vec<Duration>> = first.times.iter().map(|t| vec![*t]).collect();
    for _ in 1..runs {
        let again = simulate(solver, scenario, STEPS);
        for (acc, t) in per_step.iter_mut().zip(&again.times) {
            acc.push(*t);
        }
    }
    let step_times: Vec<Duration> = per_step
        .into_iter()
        .map(|mut v| {
            v.sort_unstable();
            v[v.len() / 2]
        })
        .collect();
    let (median_s, p99_s, max_s) = percentiles(&step_times);
    TimedLoop {
        scenario,
        run: first,
        step_times,
        median_s,
        p99_s,
        max_s,
    }
}

/// Target of the issue on the per-step median at N = 20 (s).
pub const TARGET_STEP_MEDIAN_S: f64 = 70e-6;

fn loop_json(l: &TimedLoop) -> Value {
    json!({
        "step_time_median_s": l.median_s,
        "step_time_p99_s": l.p99_s,
        "step_time_max_s": l.max_s,
        "tracking_rms_m": l.run.tracking_rms,
        "median_step_iterations": l.median_iterations(),
        "max_step_iterations": l.run.max_iterations(),
        "unsolved_steps": l.unsolved(),
    })
}

fn print_row(solver: &str, l: &TimedLoop) {
    println!(
        "{:>30} {:>7} {:>10.1} {:>9.1} {:>9.1} {:>9} {:>9} {:>10.4}",
        solver,
        l.scenario.name(),
        l.median_s * 1e6,
        l.p99_s * 1e6,
        l.max_s * 1e6,
        l.median_iterations(),
        l.run.max_iterations(),
        l.run.tracking_rms
    );
}

/// The demo's report of `linear_mpc` at N = 20: the generated Riccati
/// crate `linear_mpc_riccati` (the main solver) on the cold hover solve and
/// the figure-eight and hover-recovery closed loops, then, in the same run,
/// the generated conic crate `linear_mpc` and Clarabel on `fig8v` and the
/// hover recovery. Every loop is timed over `runs` runs. Returns the JSON
/// object and whether every solve of the main solver ended `Solved`.
pub fn demo(runs: usize, quiet: bool) -> (Value, bool) {
    let mut step = GeneratedRiccatiStep::new();
    let refs = vec![HOVER_REFERENCE; GENERATED_RICCATI_HORIZON - 1];
    let cold = step.step(&HOVER_X0, &refs);
    let mut cold_times = Vec::with_capacity(runs.max(1));
    for _ in 0..runs.max(1) {
        step.restart();
        let t = std::time::Instant::now();
        let _ = step.step(&HOVER_X0, &refs);
        cold_times.push(t.elapsed());
    }
    let (cold_median, _, _) = percentiles(&cold_times);
    let constant = reference_constant(GENERATED_RICCATI_HORIZON, &HOVER_REFERENCE);
    if !quiet {
        println!(
            "linear_mpc: N = {GENERATED_RICCATI_HORIZON}, {} states, {} inputs, {} stages; stage-wise Riccati interior point (crate linear_mpc_riccati), solver storage {} bytes (no heap)",
            linear_mpc_riccati::NX,
            linear_mpc_riccati::NU,
            linear_mpc_riccati::STAGES,
            linear_mpc_riccati::STORAGE_BYTES
        );
        println!(
            "cold hover solve from x0 = {HOVER_X0:?}: {} in {} iterations, J = {:.6}, {:.1} us (median of {})",
            cold.status.as_str(),
            cold.iterations,
            cold.objective + constant,
            cold_median * 1e6,
            cold_times.len()
        );
        println!(
            "{:>30} {:>7} {:>10} {:>9} {:>9} {:>9} {:>9} {:>10}",
            "solver", "loop", "median us", "p99 us", "max us", "iter med", "iter max", "pos RMS m"
        );
    }
    let loops: Vec<TimedLoop> = Scenario::ALL
        .into_iter()
        .map(|s| timed(&mut step, s, runs))
        .collect();
    let mut ok = cold.status.is_solved();
    let mut per_loop = serde_json::Map::new();
    for l in &loops {
        ok &= l.unsolved() == 0;
        if !quiet {
            print_row("linear_mpc_riccati", l);
        }
        per_loop.insert(l.scenario.name().to_string(), loop_json(l));
    }
    // the same run: the generic conic crate and Clarabel, both at 1e-10
    let mut conic = GeneratedStep::new();
    let mut clarabel =
        ClarabelStep::new(GENERATED_HORIZON, &step_settings()).expect("Clarabel accepts the QP");
    let mut comparison = serde_json::Map::new();
    for (name, solver) in [
        (
            "linear_mpc (conic crate)",
            &mut conic as &mut dyn StepSolver,
        ),
        (
            "Clarabel (Rust crate)",
            &mut clarabel as &mut dyn StepSolver,
        ),
    ] {
        let mut rows = serde_json::Map::new();
        for scenario in [Scenario::Fig8v, Scenario::Hover] {
            let l = timed(solver, scenario, runs);
            if !quiet {
                print_row(name, &l);
            }
            rows.insert(scenario.name().to_string(), loop_json(&l));
        }
        comparison.insert(name.to_string(), Value::Object(rows));
    }
    let fig8v = &loops[0];
    let value = json!({
        "problem": "linear_mpc",
        "solver": "linear_mpc_riccati (stage-wise Riccati interior point)",
        "status": cold.status.as_str(),
        "converged": ok,
        "horizon": GENERATED_RICCATI_HORIZON,
        "iterations": cold.iterations,
        "objective": cold.objective + constant,
        "solve_time_s": cold_median,
        "step_time_median_s": fig8v.median_s,
        "step_time_p99_s": fig8v.p99_s,
        "tracking_rms_m": fig8v.run.tracking_rms,
        "max_step_iterations": loops.iter().map(|l| l.run.max_iterations()).max().unwrap_or(0),
        "target_step_time_median_s": TARGET_STEP_MEDIAN_S,
        "warm_start": false,
        "runs": runs.max(1),
        "steps": STEPS,
        "loops": Value::Object(per_loop),
        "comparison": Value::Object(comparison),
    });
    (value, ok)
}
