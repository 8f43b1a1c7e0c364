//! The main job: solve a committed generated problem with its no_std
//! solver, print the live iteration table and a summary, and end with one
//! JSON line.
//!
//! ```text
//! cargo run --release                               # the 6-DoF quadrotor gate race
//! cargo run --release -- --problem NAME [--json] [--quiet]
//! ```
//!
//! Problems: `quadrotor_racing` (default), `brachistochrone`,
//! `powered_descent_socp` (a conic program solved by the generated
//! fixed-pattern interior-point crate).

use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::Parser;
use host_tests::scvx_check::{Trajectory, box_violation, propagate};
use serde_json::json;
use solver_core::scvx::{Hold, IterationRecord, NoObserver, Observer, Phase};

/// Solve a committed generated problem and report.
#[derive(Parser, Debug)]
#[command(name = "demo", about)]
struct Args {
    /// Problem to solve.
    #[arg(long, default_value = "quadrotor_racing")]
    problem: String,
    /// Print the machine-readable summary as the last line.
    #[arg(long)]
    json: bool,
    /// No iteration table, no summary text.
    #[arg(long)]
    quiet: bool,
    /// Cold-start solves timed after one warm-up (median reported).
    #[arg(long, default_value_t = 5)]
    repeat: usize,
}

/// Prints one table line per SCvx iteration and accumulates the time spent
/// per phase.
struct LiveTable {
    quiet: bool,
    since: Instant,
    current: Option<Phase>,
    discretize: Duration,
    subproblem: Duration,
    records: Vec<IterationRecord<f64>>,
}

impl LiveTable {
    fn new(quiet: bool) -> Self {
        LiveTable {
            quiet,
            since: Instant::now(),
            current: None,
            discretize: Duration::ZERO,
            subproblem: Duration::ZERO,
            records: Vec::new(),
        }
    }

    fn header(&self) {
        if !self.quiet {
            println!(
                "{:>4} {:>13} {:>10} {:>10} {:>10} {:>10} {:>8} {:>13} {:>9} {:>9}",
                "iter",
                "objective",
                "tf [s]",
                "tr step",
                "virt ctrl",
                "virt buf",
                "weight",
                "subproblem",
                "disc ms",
                "conic ms"
            );
        }
    }
}

impl Observer<f64> for LiveTable {
    fn on_phase(&mut self, phase: Phase) {
        let now = Instant::now();
        match self.current {
            Some(Phase::Discretize) => self.discretize += now - self.since,
            Some(Phase::Subproblem) => self.subproblem += now - self.since,
            _ => {}
        }
        self.current = Some(phase);
        self.since = now;
    }

    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        // close the phase that is still open when the record arrives
        self.on_phase(Phase::Done);
        if !self.quiet {
            println!(
                "{:>4} {:>13.6e} {:>10.5} {:>10.3e} {:>10.3e} {:>10.3e} {:>8.3} {:>13} {:>9.3} {:>9.3}",
                r.iteration,
                r.objective,
                r.final_time,
                r.step,
                r.virtual_control,
                r.virtual_buffer,
                r.weight,
                format!("{} ({})", r.conic_status.as_str(), r.conic_iterations),
                self.discretize.as_secs_f64() * 1e3,
                self.subproblem.as_secs_f64() * 1e3,
            );
        }
        self.discretize = Duration::ZERO;
        self.subproblem = Duration::ZERO;
        self.records.push(*r);
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

/// Runs the SCvx crate `$krate`: live table, timed cold starts, the
/// propagated continuous-time check of the state boxes, and the JSON line.
macro_rules! scvx_problem {
    ($args:expr, $name:literal, $krate:ident) => {{
        use $krate::model::{self, NU, NX};
        use $krate::solver::Solver;
        let args: &Args = $args;
        let quiet = args.quiet;
        let repeat = args.repeat.max(1);
        // the solver struct holds all storage; give it a thread with room
        let out = std::thread::Builder::new()
            .stack_size(256 << 20)
            .spawn(move || {
                let mut solver = Box::new(Solver::new());
                if !quiet {
                    println!(
                        "{}: {} states, {} controls, {} nodes; solver storage {} bytes (no heap)",
                        $name,
                        NX,
                        NU,
                        model::NODES,
                        $krate::solver::SOLVER_BYTES
                    );
                }
                let mut table = LiveTable::new(quiet);
                table.header();
                let summary = solver.solve(&mut table);
                let mut times = Vec::new();
                for _ in 0..repeat {
                    let mut cold = Box::new(Solver::new());
                    let t = Instant::now();
                    let _ = cold.solve(&mut NoObserver);
                    times.push(t.elapsed().as_secs_f64());
                }
                let p = solver.params;
                let traj = Trajectory {
                    nx: NX,
                    nu: NU,
                    x: solver.states(),
                    u: solver.controls(),
                    s: solver.dilations(),
                    foh: solver.settings.hold == Hold::Foh,
                };
                let prop = propagate(
                    &traj,
                    2000,
                    |x, u, sd, f| {
                        let x: &[f64; NX] = x.try_into().expect("state size");
                        let u: &[f64; NU] = u.try_into().expect("control size");
                        let f: &mut [f64; NX] = f.try_into().expect("state size");
                        model::dynamics(x, u, sd, &p, f);
                    },
                    |x, u| {
                        let xs = box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..model::CTCS_STATES.first().copied().unwrap_or(NX));
                        let us = box_violation(u, &model::CONTROL_LOWER, &model::CONTROL_UPPER, 0..NU);
                        xs.max(us)
                    },
                );
                (summary, times, prop)
            })
            .expect("spawn")
            .join()
            .expect("solver thread");
        let (summary, times, prop) = out;
        let converged = summary.status == solver_core::scvx::Status::Converged;
        let solve_time = median(times);
        let violation = prop.max_path_violation.max(0.0);
        if !args.quiet {
            println!();
            println!("status                  {}", summary.status.as_str());
            println!("iterations              {}", summary.iterations);
            println!("objective               {:.6}", summary.objective);
            println!("final time              {:.6} s", summary.final_time);
            println!("cold-start solve time   {:.3} ms (median of {})", solve_time * 1e3, repeat);
            println!("max virtual control     {:.3e}", summary.max_virtual_control);
            println!("nodal defect, propagated {:.3e}", prop.max_defect);
            println!("worst continuous-time violation of the path constraints {:.3e}", violation);
        }
        if args.json {
            println!(
                "{}",
                json!({
                    "problem": $name,
                    "status": summary.status.as_str(),
                    "converged": converged,
                    "iterations": summary.iterations,
                    "objective": summary.objective,
                    "final_time": summary.final_time,
                    "solve_time_s": solve_time,
                    "max_virtual_control": summary.max_virtual_control,
                    "max_continuous_violation": violation,
                    "max_nodal_defect": prop.max_defect,
                })
            );
        }
        if converged { ExitCode::SUCCESS } else { ExitCode::FAILURE }
    }};
}

fn conic_problem(args: &Args) -> ExitCode {
    use powered_descent_socp::Solver;
    let mut solver = Box::new(Solver::new());
    if !args.quiet {
        println!(
            "powered_descent_socp: {} variables, {} equalities, {} cone rows; solver storage {} bytes (no heap)",
            powered_descent_socp::N,
            powered_descent_socp::P,
            powered_descent_socp::M,
            powered_descent_socp::STORAGE_BYTES
        );
        println!(
            "{:>4} {:>14} {:>14} {:>10} {:>10} {:>10} {:>10} {:>8}",
            "iter", "primal obj", "dual obj", "gap", "res prim", "res dual", "kappa/tau", "step"
        );
    }
    let quiet = args.quiet;
    let info = solver.solve_with(&mut |r: &solver_core::conic::IterationRecord<f64>| {
        if !quiet {
            println!(
                "{:>4} {:>14.6e} {:>14.6e} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e} {:>8.4}",
                r.iteration,
                r.primal_objective,
                r.dual_objective,
                r.gap_abs,
                r.res_primal,
                r.res_dual,
                r.kappa_tau,
                r.step
            );
        }
    });
    let mut times = Vec::new();
    for _ in 0..args.repeat.max(1) {
        let t = Instant::now();
        let _ = solver.solve();
        times.push(t.elapsed().as_secs_f64());
    }
    let solve_time = median(times);
    if !args.quiet {
        println!();
        println!("status       {}", info.status.as_str());
        println!("objective    {:.9}", info.objective);
        println!("iterations   {}", info.iterations);
        println!(
            "solve time   {:.1} us (median of {})",
            solve_time * 1e6,
            args.repeat.max(1)
        );
    }
    if args.json {
        println!(
            "{}",
            json!({
                "problem": "powered_descent_socp",
                "status": info.status.as_str(),
                "converged": info.status.is_solved(),
                "iterations": info.iterations,
                "objective": info.objective,
                "solve_time_s": solve_time,
                "x": solver.x().to_vec(),
            })
        );
    }
    if info.status.is_solved() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

fn main() -> ExitCode {
    let args = Args::parse();
    match args.problem.as_str() {
        "quadrotor_racing" => scvx_problem!(&args, "quadrotor_racing", quadrotor_racing),
        "brachistochrone" => scvx_problem!(&args, "brachistochrone", brachistochrone),
        "powered_descent_socp" => conic_problem(&args),
        other => {
            eprintln!(
                "unknown problem `{other}`; choose one of: quadrotor_racing, brachistochrone, powered_descent_socp"
            );
            ExitCode::from(2)
        }
    }
}
