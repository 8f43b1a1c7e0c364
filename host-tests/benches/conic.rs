//! Conic solver benchmark: our solver against Clarabel on the same
//! instances, same tolerances, in the same run.
//!
//! Every family instance with 100 to 3000 variables is solved by
//! `HostSolver::solve` and by Clarabel's `solve()`; only the solve call is
//! timed (Clarabel's solver is rebuilt before each timed solve, outside the
//! timed region; ours reuses its analysis and workspace, as a generated
//! crate does). Criterion reports each solver on its own; the closing
//! markdown table comes from a second, interleaved pass (our solve and
//! Clarabel's alternate, at least 15 pairs and about 1 s per instance), so
//! that load on a shared machine hits both sides alike: iterations, the
//! median solve time of each and the ratio ours / Clarabel.
//!
//! Run with `cargo bench -p host-tests --bench conic`.
//!
//! `-- --callgrind NAME ours|clarabel` builds the named instance's solver
//! and runs one solve in a function of its own (`counted_solve_ours` or
//! `counted_solve_clarabel`), so that
//! `valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*counted_solve*'`
//! counts the instructions of that solve alone.

use std::time::{Duration, Instant};

use codegen::socp::{HostSolver, SocpProblem};
use criterion::{Criterion, SamplingMode};
use host_tests::{clarabel_ref, families};
use solver_core::conic::Settings;

struct Row {
    name: String,
    n: usize,
    rows: usize,
    ours_iterations: usize,
    theirs_iterations: usize,
    ours: Vec<Duration>,
    theirs: Vec<Duration>,
    status: String,
}

fn median(samples: &mut [Duration]) -> Duration {
    if samples.is_empty() {
        return Duration::ZERO;
    }
    samples.sort_unstable();
    let mid = samples.len() / 2;
    if samples.len().is_multiple_of(2) {
        (samples[mid - 1] + samples[mid]) / 2
    } else {
        samples[mid]
    }
}

fn format_time(d: Duration) -> String {
    let us = d.as_secs_f64() * 1e6;
    if us >= 1000.0 {
        format!("{:.2} ms", us / 1000.0)
    } else {
        format!("{us:.1} us")
    }
}

/// One timed solve of ours.
fn time_ours(solver: &mut HostSolver) -> Duration {
    let start = Instant::now();
    let info = solver.solve();
    let elapsed = start.elapsed();
    std::hint::black_box(info);
    elapsed
}

/// One timed Clarabel solve, its setup done (untimed) first.
fn time_clarabel(problem: &SocpProblem, settings: &Settings<f64>) -> Duration {
    let mut solver = clarabel_ref::setup(problem, settings).expect("Clarabel accepts the instance");
    let start = Instant::now();
    clarabel::solver::IPSolver::solve(&mut solver);
    let elapsed = start.elapsed();
    std::hint::black_box(&solver.solution.obj_val);
    elapsed
}

#[inline(never)]
fn counted_solve_ours(solver: &mut HostSolver) -> solver_core::conic::Info<f64> {
    solver.solve()
}

#[inline(never)]
fn counted_solve_clarabel(
    solver: &mut clarabel::solver::DefaultSolver<f64>,
) -> clarabel::solver::SolverStatus {
    clarabel::solver::IPSolver::solve(solver);
    solver.solution.status
}

/// One solve of one instance by one solver, for instruction counting.
fn callgrind(name: &str, which: &str) {
    let settings = Settings::<f64>::default();
    let Some((_, problem)) = families::all().into_iter().find(|(n, _)| n == name) else {
        eprintln!("no instance named {name}");
        std::process::exit(2);
    };
    match which {
        "ours" => {
            let mut solver = HostSolver::new(problem).expect("family instances are valid");
            solver.settings = settings;
            let info = counted_solve_ours(&mut solver);
            println!(
                "{name} ours: {:?}, {} iterations, objective {:.12e}",
                info.status, info.iterations, info.objective
            );
        }
        _ => {
            let mut solver =
                clarabel_ref::setup(&problem, &settings).expect("Clarabel accepts the instance");
            let status = counted_solve_clarabel(&mut solver);
            println!(
                "{name} clarabel: {status:?}, {} iterations, objective {:.12e}",
                solver.info.iterations, solver.solution.obj_val
            );
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(at) = args.iter().position(|a| a == "--callgrind") {
        let name = args.get(at + 1).map_or("mpc_m", String::as_str);
        let which = args.get(at + 2).map_or("ours", String::as_str);
        callgrind(name, which);
        return;
    }
    let mut criterion = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .configure_from_args();
    let settings = Settings::<f64>::default();
    let mut table = Vec::new();

    for (name, problem) in families::all() {
        if problem.n < 100 || problem.n > 3000 {
            continue;
        }
        let mut ours = HostSolver::new(problem.clone()).expect("family instances are valid");
        ours.settings = settings;
        let info = ours.solve();
        let reference = clarabel_ref::solve_with(&problem, &settings);
        let mut row = Row {
            name: name.clone(),
            n: problem.n,
            rows: problem.m + problem.p,
            ours_iterations: info.iterations,
            theirs_iterations: reference.iterations,
            ours: Vec::new(),
            theirs: Vec::new(),
            status: format!("{:?} / {:?}", info.status, reference.clarabel_status),
        };

        let mut group = criterion.benchmark_group(name.as_str());
        group.sampling_mode(SamplingMode::Flat);
        group.bench_function("ours", |b| {
            b.iter_custom(|iters| (0..iters).map(|_| time_ours(&mut ours)).sum())
        });
        group.bench_function("clarabel", |b| {
            b.iter_custom(|iters| (0..iters).map(|_| time_clarabel(&problem, &settings)).sum())
        });
        group.finish();

        let start = Instant::now();
        while row.ours.len() < 15 || start.elapsed() < Duration::from_secs(1) {
            row.ours.push(time_ours(&mut ours));
            row.theirs.push(time_clarabel(&problem, &settings));
            if row.ours.len() >= 1000 {
                break;
            }
        }
        table.push(row);
    }
    criterion.final_summary();

    println!();
    println!(
        "| instance | n | m+p | ours it | Clarabel it | ours median | Clarabel median | ratio | pairs | status (ours / Clarabel) |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    for mut row in table {
        let pairs = row.ours.len();
        let ours = median(&mut row.ours);
        let theirs = median(&mut row.theirs);
        let ratio = if theirs.is_zero() {
            f64::NAN
        } else {
            ours.as_secs_f64() / theirs.as_secs_f64()
        };
        println!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {} | {} |",
            row.name,
            row.n,
            row.rows,
            row.ours_iterations,
            row.theirs_iterations,
            format_time(ours),
            format_time(theirs),
            ratio,
            pairs,
            row.status
        );
    }
}
