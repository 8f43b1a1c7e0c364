//! Measures every registered generated solver against the limits of
//! `host-tests/budgets.toml` and prints a pass/fail table; exits 1 when a
//! limit is exceeded or a problem has no budget, 2 on a usage or setup
//! error.
//!
//! ```text
//! cargo run --release -p host-tests --bin budgets                  # all measures
//! cargo run --release -p host-tests --bin budgets -- --deterministic
//! cargo run --release -p host-tests --bin budgets -- --problem brachistochrone
//! ```
//!
//! Measures (the method is also recorded in the budgets file):
//! * `instructions`: instructions executed by one cold-start solve, counted
//!   by `valgrind --tool=callgrind` as the difference between a child
//!   process that builds the solver and solves once and one that only
//!   builds it (deterministic: same binary, same count);
//! * `solver_bytes`: `SOLVER_BYTES`, the size of the solver struct that
//!   holds all of its storage (deterministic);
//! * `stack_bytes`: the smallest thread stack (4 KiB resolution) on which a
//!   child process completes the solve, found by bisection (the solver
//!   itself lives on the heap here; the thread's own start-up use is
//!   included, so this is an upper bound);
//! * `iterations`: SCvx iterations of the cold start;
//! * `time_ratio`: median wall time of 5 cold-start solves of the
//!   generated solver (after one warm-up) over the wall time of one
//!   reference solve (`host_tests::reference`), measured in the same run;
//!   per iteration for a problem whose budget sets `reference_iterations`
//!   (the reference then runs only that many iterations).
//!
//! `--deterministic` limits the run to instructions and bytes (what CI can
//! check without flaking).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::{Command, ExitCode};
use std::time::Instant;

use host_tests::reference::{self, Problem};
use host_tests::registry::{self, source_path};
use solver_core::scvx::{NoObserver, Status};

/// What the parent needs from one generated crate.
struct Entry {
    name: &'static str,
    bytes: usize,
    /// (iterations, converged, objective)
    solve: fn() -> (usize, bool, f64),
    /// Wall time of one cold solve, seconds.
    timed: fn() -> f64,
    /// Child mode: build the solver, then solve `n` times on a thread with
    /// `stack` bytes; true when it finished.
    child: fn(usize, usize) -> bool,
}

macro_rules! entry {
    ($name:literal, $krate:ident, $v:ident) => {
        $v.push(Entry {
            name: $name,
            bytes: $krate::solver::SOLVER_BYTES,
            solve: || {
                let mut s = Box::new($krate::solver::Solver::new());
                let r = s.solve(&mut NoObserver);
                (r.iterations, r.status == Status::Converged, r.objective)
            },
            timed: || {
                let mut s = Box::new($krate::solver::Solver::new());
                let t = Instant::now();
                let _ = s.solve(&mut NoObserver);
                t.elapsed().as_secs_f64()
            },
            child: |n, stack| {
                let mut s = Box::new($krate::solver::Solver::new());
                std::thread::Builder::new()
                    .stack_size(stack)
                    .spawn(move || {
                        for _ in 0..n {
                            let _ = s.solve(&mut NoObserver);
                        }
                    })
                    .map(|h| h.join().is_ok())
                    .unwrap_or(false)
            },
        });
    };
}

fn entries() -> Vec<Entry> {
    let mut v = Vec::new();
    host_tests::for_each_problem!(entry, v);
    v
}

struct Args {
    deterministic: bool,
    problem: Option<String>,
    budgets: PathBuf,
    child: Option<(String, usize, usize)>,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        deterministic: false,
        problem: None,
        budgets: registry::workspace_root().join("host-tests/budgets.toml"),
        child: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--deterministic" => a.deterministic = true,
            "--problem" => a.problem = Some(it.next().ok_or("--problem needs a name")?),
            "--budgets" => a.budgets = it.next().ok_or("--budgets needs a path")?.into(),
            "--child" => {
                let name = it.next().ok_or("--child NAME SOLVES STACK")?;
                let n = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .ok_or("--child: solves")?;
                let st = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .ok_or("--child: stack")?;
                a.child = Some((name, n, st));
            }
            "-h" | "--help" => {
                println!(
                    "budgets [--deterministic] [--problem NAME] [--budgets FILE]\n\
                     Measures the generated solvers against host-tests/budgets.toml."
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    Ok(a)
}

/// Instructions counted by callgrind for `--child NAME SOLVES STACK`.
fn callgrind(name: &str, solves: usize) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let out_file = std::env::temp_dir().join(format!(
        "budgets-callgrind-{}-{name}-{solves}.out",
        std::process::id()
    ));
    let out = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", out_file.display()))
        .arg(&exe)
        .args([
            "--child",
            name,
            &solves.to_string(),
            &(64usize << 20).to_string(),
        ])
        .output()
        .map_err(|e| format!("cannot run valgrind ({e}); install valgrind"))?;
    let _ = std::fs::remove_file(&out_file);
    let err = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(format!("valgrind run failed: {err}"));
    }
    err.lines()
        .find_map(|l| {
            let (_, rest) = l.split_once("Collected :")?;
            rest.trim().parse::<u64>().ok()
        })
        .ok_or_else(|| format!("no `Collected :` line in the callgrind output: {err}"))
}

/// Smallest thread stack (4 KiB steps) on which one solve completes.
fn min_stack(name: &str) -> Result<usize, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let runs = |stack: usize| -> bool {
        Command::new(&exe)
            .args(["--child", name, "1", &stack.to_string()])
            .stderr(std::process::Stdio::null())
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
    };
    let (mut lo, mut hi) = (4usize, 16384usize); // in 4 KiB pages
    if !runs(hi * 4096) {
        return Err("the solve does not finish on a 64 MiB stack".into());
    }
    if runs(lo * 4096) {
        return Ok(lo * 4096);
    }
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if runs(mid * 4096) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi * 4096)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

struct Row {
    problem: String,
    measure: &'static str,
    value: String,
    limit: String,
    pass: bool,
}

fn check_int(
    rows: &mut Vec<Row>,
    problem: &str,
    measure: &'static str,
    value: Result<u64, String>,
    limit: Option<&toml::Value>,
) {
    let lim = limit.and_then(toml::Value::as_integer);
    let (value, pass) = match (&value, lim) {
        (Ok(v), Some(l)) => (v.to_string(), i128::from(*v) <= i128::from(l)),
        (Ok(v), None) => (v.to_string(), false),
        (Err(e), _) => (format!("error: {e}"), false),
    };
    rows.push(Row {
        problem: problem.to_string(),
        measure,
        value,
        limit: lim.map_or("none".into(), |l| l.to_string()),
        pass,
    });
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("budgets: {e}");
            return ExitCode::from(2);
        }
    };
    let all = entries();
    if let Some((name, n, stack)) = &args.child {
        let Some(e) = all.iter().find(|e| e.name == name) else {
            eprintln!("budgets: unknown problem `{name}`");
            return ExitCode::from(2);
        };
        return if (e.child)(*n, *stack) {
            ExitCode::SUCCESS
        } else {
            ExitCode::FAILURE
        };
    }
    let text = match std::fs::read_to_string(&args.budgets) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("budgets: cannot read {}: {e}", args.budgets.display());
            return ExitCode::from(2);
        }
    };
    let table: toml::Table = match text.parse() {
        Ok(t) => t,
        Err(e) => {
            eprintln!("budgets: {}: {e}", args.budgets.display());
            return ExitCode::from(2);
        }
    };
    let limits: BTreeMap<String, toml::Table> = table
        .get("problems")
        .and_then(toml::Value::as_table)
        .map(|t| {
            t.iter()
                .filter_map(|(k, v)| Some((k.clone(), v.as_table()?.clone())))
                .collect()
        })
        .unwrap_or_default();
    let selected: Vec<&Entry> = all
        .iter()
        .filter(|e| args.problem.as_deref().is_none_or(|p| p == e.name))
        .collect();
    if selected.is_empty() {
        eprintln!(
            "budgets: unknown problem `{}`; choose one of: {}",
            args.problem.as_deref().unwrap_or(""),
            registry::PROBLEM_NAMES.join(", ")
        );
        return ExitCode::from(2);
    }
    let mut rows = Vec::new();
    let mut comparison: Vec<String> = Vec::new();
    for e in selected {
        let empty = toml::Table::new();
        let lim = limits.get(e.name).unwrap_or(&empty);
        if !limits.contains_key(e.name) {
            rows.push(Row {
                problem: e.name.into(),
                measure: "budget",
                value: "missing".into(),
                limit: "a [problems.NAME] table".into(),
                pass: false,
            });
        }
        let instructions = callgrind(e.name, 1).and_then(|with| {
            let without = callgrind(e.name, 0)?;
            Ok(with.saturating_sub(without))
        });
        check_int(
            &mut rows,
            e.name,
            "instructions",
            instructions,
            lim.get("max_instructions"),
        );
        check_int(
            &mut rows,
            e.name,
            "solver_bytes",
            Ok(e.bytes as u64),
            lim.get("max_solver_bytes"),
        );
        if args.deterministic {
            continue;
        }
        check_int(
            &mut rows,
            e.name,
            "stack_bytes",
            min_stack(e.name).map(|v| v as u64),
            lim.get("max_stack_bytes"),
        );
        let (iterations, converged, objective) = (e.solve)();
        check_int(
            &mut rows,
            e.name,
            "iterations",
            if converged {
                Ok(iterations as u64)
            } else {
                Err(format!("not converged after {iterations} iterations"))
            },
            lim.get("max_iterations"),
        );
        let _ = (e.timed)();
        let generated = median((0..5).map(|_| (e.timed)()).collect());
        let cap = lim
            .get("reference_iterations")
            .and_then(toml::Value::as_integer)
            .and_then(|v| usize::try_from(v).ok());
        let ratio = Problem::from_file(&source_path(e.name))
            .map_err(|err| err.to_string())
            .map(|mut pb| {
                if let Some(k) = cap {
                    pb.settings.max_iterations = k;
                }
                let r = reference::solve(&pb, None);
                let rt = r.wall_time.as_secs_f64();
                comparison.push(format!(
                    "{:<22} {:>4} {:>4} {:>18.10e} {:>18.10e} {:>9.1e} {:>10.3} {:>10.1} {:>8.4}{}",
                    e.name,
                    iterations,
                    r.iterations,
                    objective,
                    r.objective,
                    (objective - r.objective).abs() / r.objective.abs().max(1e-12),
                    generated * 1e3,
                    rt * 1e3,
                    generated / rt,
                    if cap.is_some() {
                        format!(" (reference stopped after {} iterations)", r.iterations)
                    } else if r.status != reference::Status::Converged || !converged {
                        format!(
                            " (generated converged: {converged}, reference {})",
                            r.status.as_str()
                        )
                    } else {
                        String::new()
                    }
                ));
                match cap {
                    // per iteration when the reference runs only its first iterations
                    Some(_) => {
                        let per_gen = generated / iterations.max(1) as f64;
                        let per_ref = rt / r.iterations.max(1) as f64;
                        (per_gen / per_ref, rt)
                    }
                    None => (generated / rt, rt),
                }
            });
        let lim_ratio = lim.get("max_time_ratio").and_then(toml::Value::as_float);
        let (value, pass) = match &ratio {
            Ok((r, rt)) => (
                format!("{r:.5} ({:.3} ms / {:.1} ms)", generated * 1e3, rt * 1e3),
                lim_ratio.is_some_and(|l| *r <= l),
            ),
            Err(err) => (format!("error: {err}"), false),
        };
        rows.push(Row {
            problem: e.name.into(),
            measure: "time_ratio",
            value,
            limit: lim_ratio.map_or("none".into(), |l| l.to_string()),
            pass,
        });
    }
    println!(
        "{:<22} {:<14} {:>34} {:>14}  result",
        "problem", "measure", "value", "limit"
    );
    for r in &rows {
        println!(
            "{:<22} {:<14} {:>34} {:>14}  {}",
            r.problem,
            r.measure,
            r.value,
            r.limit,
            if r.pass { "pass" } else { "FAIL" }
        );
    }
    if !comparison.is_empty() {
        println!();
        println!(
            "{:<22} {:>4} {:>4} {:>18} {:>18} {:>9} {:>10} {:>10} {:>8}",
            "generated vs reference",
            "it",
            "ref",
            "objective",
            "ref objective",
            "rel diff",
            "gen ms",
            "ref ms",
            "ratio"
        );
        for line in &comparison {
            println!("{line}");
        }
        println!();
    }
    let failed = rows.iter().filter(|r| !r.pass).count();
    println!("{} limits checked, {} exceeded", rows.len(), failed);
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
