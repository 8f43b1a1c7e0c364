//! The main job: solve a committed generated problem with its no_std
//! solver, print the live iteration table and a summary, check the result
//! against the reference solver, write the pictures, and end with one JSON
//! line.
//!
//! ```text
//! cargo run --release                               # the 6-DoF quadrotor gate race
//! cargo run --release -- --problem NAME [--out DIR] [--json] [--quiet]
//! ```
//!
//! Problems: every registered SCvx crate (`host_tests::registry`; the
//! quadrotor race is the default), `powered_descent_socp` (a conic program
//! solved by the generated fixed-pattern interior-point crate) and
//! `linear_mpc` (closed-loop MPC on the generated stage-wise Riccati crate,
//! with the generated conic crate and Clarabel timed in the same run).
//!
//! The pictures (`path.svg`, `timeseries.svg`, `violation.svg`,
//! `convergence.svg`, see [`host_tests::plots`]) go to `--out`, by default
//! `target/trajopt-out/<problem>/` under the workspace.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use host_tests::reference::lockstep::Capture;
use host_tests::registry;
use host_tests::tool::table::{DynObserver, LiveTable, median};
use host_tests::tool::verify::{self, Tee};
use host_tests::tool::{PROPAGATION_STEPS, Solved, propagate_solution};
use serde_json::json;
use solver_core::scvx::{Hold, Layout, NoObserver};

/// The main job: solve a committed generated problem with its no_std
/// solver, check it against the reference solver and draw it.
#[derive(Parser, Debug)]
#[command(name = "demo")]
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
    /// Directory of the pictures (default: target/trajopt-out/PROBLEM).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write no pictures.
    #[arg(long)]
    no_pictures: bool,
    /// Skip the comparison with the reference solver.
    #[arg(long)]
    no_reference: bool,
    /// Initial guess of the quadrotor race: `straight` (the problem
    /// description's keyframes) or `flatness` (minimum snap through the
    /// gates mapped through differential flatness).
    #[arg(long, default_value = "straight")]
    guess: host_tests::flat_guess::Guess,
}

impl Args {
    fn out_dir(&self) -> PathBuf {
        self.out.clone().unwrap_or_else(|| {
            registry::workspace_root()
                .join("target/trajopt-out")
                .join(&self.problem)
        })
    }
}

/// Runs the SCvx crate `$krate` when `$args.problem` names it: live table,
/// timed cold starts, the propagated continuous-time check of the state and
/// control boxes, the pictures and the JSON line.
macro_rules! scvx_problem {
    ($name:literal, $krate:ident, $args:ident) => {
        if $args.problem == $name {
            let guess = $args.guess;
            return scvx_run::<$krate::solver::Solver>(
                &$args,
                $name,
                move || {
                    let mut s = Box::new($krate::solver::Solver::new());
                    if let Err(e) = host_tests::flat_guess::apply_to(&mut *s, guess) {
                        eprintln!("warning: flatness guess not applied: {e:?}");
                    }
                    s
                },
                |s, o| {
                    let r = s.solve(o);
                    ScvxResult {
                        status: r.status,
                        iterations: r.iterations,
                        objective: f64::from(r.objective),
                        final_time: f64::from(r.final_time),
                        max_virtual_control: f64::from(r.max_virtual_control),
                    }
                },
                |s| {
                    let p = s.params;
                    let x: Vec<f64> = s.states().iter().map(|&v| f64::from(v)).collect();
                    let u: Vec<f64> = s.controls().iter().map(|&v| f64::from(v)).collect();
                    let d: Vec<f64> = s.dilations().iter().map(|&v| f64::from(v)).collect();
                    let dynamics = move |x: &[f64], u: &[f64], sd: f64, f: &mut [f64]| {
                        type R = $krate::model::Real;
                        let mut xr = [0.0 as R; $krate::model::NX];
                        let mut ur = [0.0 as R; $krate::model::NU];
                        let mut fr = [0.0 as R; $krate::model::NX];
                        for (t, v) in xr.iter_mut().zip(x) {
                            *t = *v as R;
                        }
                        for (t, v) in ur.iter_mut().zip(u) {
                            *t = *v as R;
                        }
                        $krate::model::dynamics(&xr, &ur, sd as R, &p, &mut fr);
                        for (t, v) in f.iter_mut().zip(&fr) {
                            *t = f64::from(*v);
                        }
                    };
                    (
                        x,
                        u,
                        d,
                        s.settings.hold == Hold::Foh,
                        Box::new(dynamics) as DynFn,
                    )
                },
                (
                    $krate::model::NX,
                    $krate::model::NU,
                    $krate::model::NODES,
                    $krate::solver::SOLVER_BYTES,
                ),
                &$krate::solver::LAYOUT,
            );
        }
    };
}

/// The dilated dynamics of a generated crate at its parameters.
type DynFn = Box<dyn Fn(&[f64], &[f64], f64, &mut [f64]) + Send>;

/// What the summary needs from a generated crate's `Summary`.
struct ScvxResult {
    status: solver_core::scvx::Status,
    iterations: usize,
    objective: f64,
    final_time: f64,
    max_virtual_control: f64,
}

/// The trajectory of a solved generated crate: states, controls,
/// dilations, first-order hold, its dynamics.
type Extracted = (Vec<f64>, Vec<f64>, Vec<f64>, bool, DynFn);

#[allow(clippy::too_many_lines)]
fn scvx_run<S: 'static>(
    args: &Args,
    name: &'static str,
    init: impl Fn() -> Box<S> + Send + 'static,
    solve: fn(&mut S, &mut DynObserver<'_>) -> ScvxResult,
    extract: fn(&S) -> Extracted,
    sizes: (usize, usize, usize, usize),
    layout: &'static Layout<'static, f64>,
) -> ExitCode {
    let (nx, nu, nodes, bytes) = sizes;
    let quiet = args.quiet;
    let repeat = args.repeat.max(1);
    let model = match codegen::problem::parse_file(&registry::source_path(name)) {
        Ok(spec) => codegen::problem::lower::lower(&spec),
        Err(e) => {
            eprint!("{e}");
            return ExitCode::from(2);
        }
    };
    // the solver struct holds all storage; give it a thread with room
    let run = std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(move || {
            let mut solver = init();
            if !quiet {
                println!(
                    "{name}: {nx} states, {nu} controls, {nodes} nodes; solver storage {bytes} bytes (no heap)"
                );
            }
            let mut table = LiveTable::new(quiet);
            table.header();
            let mut capture = Capture::default();
            let summary = solve(
                &mut solver,
                &mut DynObserver(&mut Tee(&mut table, &mut capture)),
            );
            let mut times = Vec::new();
            for _ in 0..repeat {
                let mut cold = init();
                let t = Instant::now();
                let _ = solve(&mut cold, &mut DynObserver(&mut NoObserver));
                times.push(t.elapsed().as_secs_f64());
            }
            (summary, times, table, capture, extract(&solver))
        });
    let Ok(Ok((summary, times, table, capture, (x, u, s, foh, dynamics)))) = run.map(|h| h.join())
    else {
        eprintln!("error: the solver thread failed");
        return ExitCode::FAILURE;
    };
    let (prop, solution) = propagate_solution(
        &model,
        Solved {
            x: &x,
            u: &u,
            s: &s,
            foh,
        },
        &table.rows,
        &*dynamics,
    );
    let converged = summary.status == solver_core::scvx::Status::Converged;
    let solve_time = median(times);
    let violation = prop.max_path_violation.max(0.0);
    let (disc, sub) = table.phase_totals();
    let its = summary.iterations.max(1) as f64;
    if !quiet {
        println!();
        println!("status                  {}", summary.status.as_str());
        println!("iterations              {}", summary.iterations);
        println!("objective               {:.6}", summary.objective);
        println!("final time              {:.6} s", summary.final_time);
        println!(
            "cold-start solve time   {:.3} ms (median of {repeat})",
            solve_time * 1e3
        );
        println!(
            "time per iteration      discretize {:.3} ms, subproblem {:.3} ms (first solve, observed)",
            disc / its * 1e3,
            sub / its * 1e3
        );
        println!(
            "max virtual control     {:.3e}",
            summary.max_virtual_control
        );
        println!(
            "nodal defect, propagated {:.3e} ({PROPAGATION_STEPS} RK4 steps per interval)",
            prop.max_defect
        );
        println!(
            "worst continuous-time violation of the path constraints {violation:.3e} (at t = {:.3} s)",
            prop.worst_time
        );
    }
    let verdict = if args.no_reference {
        serde_json::Value::Null
    } else {
        let solved = verify::Solved {
            status: summary.status.as_str(),
            iterations: summary.iterations,
            objective: summary.objective,
            trajectory: host_tests::reference::Trajectory {
                x: x.clone(),
                u: u.clone(),
                s: s.clone(),
            },
        };
        match verify::verify(&registry::source_path(name), layout, &capture, solved, None) {
            Ok(v) => {
                if !quiet {
                    println!();
                    println!(
                        "against the reference solver (its own integrator, subproblem and Clarabel):"
                    );
                    print!("{}", v.text());
                }
                v.json()
            }
            Err(e) => {
                eprintln!("error: reference comparison: {e}");
                serde_json::Value::Null
            }
        }
    };
    let mut pictures: Vec<String> = Vec::new();
    if !args.no_pictures {
        let dir = args.out_dir();
        match host_tests::plots::write_all(&solution, &dir) {
            Ok(figs) => {
                pictures = figs.iter().map(|f| f.path.display().to_string()).collect();
                if !quiet {
                    println!("pictures                {}", dir.display());
                    for f in &figs {
                        if let Some(n) = f.path.file_name() {
                            println!("                          {}", n.to_string_lossy());
                        }
                    }
                }
            }
            Err(e) => eprintln!("error: pictures: {e}"),
        }
    }
    if args.json {
        println!(
            "{}",
            json!({
                "problem": name,
                "status": summary.status.as_str(),
                "converged": converged,
                "iterations": summary.iterations,
                "objective": summary.objective,
                "final_time": summary.final_time,
                "solve_time_s": solve_time,
                "max_virtual_control": summary.max_virtual_control,
                "max_continuous_violation": violation,
                "max_nodal_defect": prop.max_defect,
                "discretize_time_s": disc,
                "subproblem_time_s": sub,
                "reference": verdict,
                "pictures": pictures,
            })
        );
    }
    if converged {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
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
    if args.guess == host_tests::flat_guess::Guess::Flatness && args.problem != "quadrotor_racing" {
        eprintln!("error: --guess flatness is for the quadrotor race only");
        return ExitCode::from(2);
    }
    host_tests::for_each_problem!(scvx_problem, args);
    match args.problem.as_str() {
        "powered_descent_socp" => conic_problem(&args),
        "linear_mpc" => {
            let (report, ok) = host_tests::mpc::report::demo(args.repeat, args.quiet);
            if args.json {
                println!("{report}");
            }
            if ok {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            }
        }
        other => {
            eprintln!(
                "unknown problem `{other}`; choose one of: {}, powered_descent_socp, linear_mpc",
                registry::PROBLEM_NAMES.join(", ")
            );
            ExitCode::from(2)
        }
    }
}
