//! A worst-case instruction bound per generated problem, by construction,
//! checked against measured solves.
//!
//! A generated SCvx solve does at most `S` iterations (its
//! `max_iterations`), each one discretization and assembly and one conic
//! solve of at most `K` interior-point iterations (`conic.max_iter`), plus
//! one final linearization. With the work of each unit measured
//! deterministically (instructions counted by `valgrind --tool=callgrind`
//! in a child process running this test binary):
//!
//! ```text
//! bound(S, K) = R * (base + S * per_scvx + S * K * per_conic)
//! ```
//!
//! where `R` = [`RUNS`]: a conic solve that ends without a solution may run
//! the method a second time from a fresh start (the recovery with scaled
//! right-hand sides, `solver_core::conic::Settings::equilibrate_rhs`), at
//! most repeating its set-up and its `K` iterations, so every term doubles
//! (a loose bound, but one by construction).
//!
//! * `per_conic`: instructions of one interior-point iteration with
//!   iterative refinement forced to its limit on every KKT solve (zero
//!   refinement tolerances, stop ratio 0), the most the linear algebra of an
//!   iteration can do: the difference between two single-subproblem runs
//!   with zero conic tolerances (so every conic solve runs to its limit,
//!   in one run: the right-hand sides scaled from the start, no recovery)
//!   of `K2` and `K1` iterations, over `K2 - K1`;
//! * `per_scvx`: the rest of one SCvx iteration (discretization, assembly,
//!   equilibration, initial point, the solve's set-up and unscaling), from
//!   two runs of `S2` and `S1` SCvx iterations with zero SCvx tolerances
//!   (refinement forced), less their conic iterations times `per_conic`;
//! * `base`: what remains of the `S1` run (input checks, guess handling,
//!   the final linearization), after the instructions of a child that only
//!   builds the solver are subtracted.
//!
//! For a generated conic crate the bound is `base + K * per_conic`, with
//! the conic setup in `base`.
//!
//! Not forced, so not covered by construction: the step back-off loop
//! (at most 20 cone-interior tests per iteration, entered only when
//! rounding puts a step on the cone boundary) and argument-dependent costs
//! inside `libm` (trigonometric reductions of large arguments). The check
//! below measures whether they matter: every observed solve must stay
//! below the bound evaluated at its own iteration counts.
//!
//! CI runs [`bound_holds_for_dubins_car`] (eight callgrind runs, about 10 s).
//! The full table (every generated problem, the README figures) is
//!
//! ```text
//! cargo test -p host-tests --test robust_bound -- --ignored --nocapture worst_case_table
//! ```
//!
//! Both need valgrind (installed by `.ci/run`). Counts are for the test
//! profile (opt-level 2) that builds this binary.

use solver_core::conic::{Settings, Status};
use solver_core::scvx::{self, IterationRecord, Observer};
use std::process::Command;

/// Conic iteration counts of the two per-iteration runs.
const K1: usize = 3;
const K2: usize = 9;
/// SCvx iteration counts of the two per-iteration runs.
const S1: usize = 2;
const S2: usize = 5;

/// Runs of the interior-point method per conic solve at most (the first
/// and a recovery).
const RUNS: usize = 2;

/// Environment variable that selects the child's work.
const CHILD_VAR: &str = "ROBUST_BOUND_CHILD";

// ---------------------------------------------------------------------------
// Child process

/// SCvx and conic iteration counts reported by the observer.
#[derive(Default)]
struct Count {
    scvx: usize,
    conic: usize,
    max_conic: usize,
}

impl Observer<f64> for Count {
    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        self.scvx += 1;
        self.conic += r.conic_iterations;
        self.max_conic = self.max_conic.max(r.conic_iterations);
    }
}

/// Refinement runs to its iteration limit on every KKT solve.
fn force_refinement(s: &mut Settings<f64>) {
    s.iterative_refinement_reltol = 0.0;
    s.iterative_refinement_abstol = 0.0;
    s.iterative_refinement_stop_ratio = 0.0;
}

/// No conic solve can stop before its iteration limit, and each runs the
/// method once (scaled right-hand sides from the start: no recovery).
fn never_converge(s: &mut Settings<f64>) {
    s.equilibrate_rhs = true;
    s.tol_gap_abs = 0.0;
    s.tol_gap_rel = 0.0;
    s.tol_feas = 0.0;
    s.tol_infeas_abs = 0.0;
    s.tol_infeas_rel = 0.0;
    s.tol_ktratio = 0.0;
    s.reduced_tol_gap_abs = 0.0;
    s.reduced_tol_gap_rel = 0.0;
    s.reduced_tol_feas = 0.0;
    s.reduced_tol_infeas_abs = 0.0;
    s.reduced_tol_infeas_rel = 0.0;
    s.reduced_tol_ktratio = 0.0;
}

/// One child run of a generated SCvx crate. Modes: `build` (no solve),
/// `conic K`, `scvx S` (the measurement runs), `default`, `absurd` (every
/// state and control far outside its bounds), `far` (a final state 1e3
/// outside the state bounds).
macro_rules! scvx_child {
    ($name:literal, $krate:ident, $problem:ident, $mode:ident, $arg:ident) => {
        if $problem == $name {
            use $krate::{model, solver};
            let mut s = Box::new(solver::Solver::new());
            let mut count = Count::default();
            let summary = match $mode {
                "build" => {
                    std::hint::black_box(&mut s);
                    None
                }
                "conic" => {
                    force_refinement(&mut s.settings.conic);
                    never_converge(&mut s.settings.conic);
                    s.settings.conic.max_iter = $arg;
                    s.settings.max_iterations = 1;
                    Some(s.solve(&mut count))
                }
                "scvx" => {
                    force_refinement(&mut s.settings.conic);
                    s.settings.tol_trust_region = 0.0;
                    s.settings.tol_virtual_control = 0.0;
                    s.settings.tol_virtual_buffer = 0.0;
                    s.settings.tol_defect = 0.0;
                    s.settings.max_iterations = $arg;
                    Some(s.solve(&mut count))
                }
                "default" => Some(s.solve(&mut count)),
                "absurd" => {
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
                    s.set_guess(&x, &u, 1e3);
                    Some(s.solve(&mut count))
                }
                "far" => {
                    let xf = model::FINAL_STATE.map(|v| v.unwrap_or(0.0));
                    let far = core::array::from_fn(|i| {
                        xf[i] + model::STATE_UPPER[i].map_or(0.0, |u| u.abs() + 1e3)
                    });
                    s.set_final_state(&far);
                    s.reset_guess();
                    Some(s.solve(&mut count))
                }
                other => panic!("unknown mode {other}"),
            };
            let (status, iterations) = summary.map_or(("Built".to_string(), 0), |r| {
                (format!("{:?}", r.status), r.iterations)
            });
            let limits = (s.settings.max_iterations, s.settings.conic.max_iter);
            println!(
                "ROBUST_BOUND status={status} scvx={iterations} observed_scvx={} conic={} \
                 max_conic={} limit_scvx={} limit_conic={}",
                count.scvx, count.conic, count.max_conic, limits.0, limits.1
            );
            return;
        }
    };
}

/// One child run of a generated conic crate. Modes: `build`, `conic K`
/// (zero tolerances, refinement forced), `default`, `zeros` (all data
/// zero), `flipped` (every conic right-hand side negated).
macro_rules! conic_child {
    ($name:literal, $krate:ident, $problem:ident, $mode:ident, $arg:ident) => {
        if $problem == $name {
            use $krate as k;
            let mut s = Box::new(k::Solver::new());
            let info = match $mode {
                "build" => {
                    std::hint::black_box(&mut s);
                    None
                }
                "conic" => {
                    force_refinement(s.settings_mut());
                    never_converge(s.settings_mut());
                    s.settings_mut().max_iter = $arg;
                    Some(s.solve())
                }
                "default" => Some(s.solve()),
                "zeros" => {
                    s.set_p_values(&[0.0; k::NNZ_P]).expect("length");
                    s.set_c(&[0.0; k::N]).expect("length");
                    s.set_a_values(&[0.0; k::NNZ_A]).expect("length");
                    s.set_b(&[0.0; k::P]).expect("length");
                    s.set_g_values(&[0.0; k::NNZ_G]).expect("length");
                    s.set_h(&[0.0; k::M]).expect("length");
                    Some(s.solve())
                }
                "flipped" => {
                    s.set_h(&k::DEFAULT_H.map(|v| -v)).expect("length");
                    Some(s.solve())
                }
                other => panic!("unknown mode {other}"),
            };
            let (status, iterations) = info.map_or(("Built".to_string(), 0), |i| {
                (format!("{:?}", i.status), i.iterations)
            });
            println!(
                "ROBUST_BOUND status={status} scvx=0 observed_scvx=0 conic={iterations} \
                 max_conic={iterations} limit_scvx=0 limit_conic={}",
                s.settings().max_iter
            );
            return;
        }
    };
}

/// The generated conic crates.
macro_rules! for_each_conic_problem {
    ($m:ident $(, $arg:tt)*) => {
        $m!("linear_mpc", linear_mpc $(, $arg)*);
        $m!("powered_descent_socp", powered_descent_socp $(, $arg)*);
    };
}

const CONIC_NAMES: &[&str] = &["linear_mpc", "powered_descent_socp"];

/// The child side: does the work named by `ROBUST_BOUND_CHILD` and prints
/// the counts. Run by [`callgrind`]; without the variable it does nothing.
#[test]
#[ignore = "child process of the bound measurement (run through callgrind by the tests below)"]
fn bound_child() {
    let Ok(spec) = std::env::var(CHILD_VAR) else {
        return;
    };
    // the larger solvers are built on the stack before they are boxed
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(move || child_work(&spec))
        .expect("spawn the child thread")
        .join()
        .expect("child work");
}

/// `problem mode arg`: see [`scvx_child`] and [`conic_child`].
fn child_work(spec: &str) {
    let mut words = spec.split_whitespace();
    let problem = words.next().unwrap_or_default();
    let mode = words.next().unwrap_or_default();
    let arg: usize = words.next().and_then(|w| w.parse().ok()).unwrap_or(0);
    host_tests::for_each_problem!(scvx_child, problem, mode, arg);
    for_each_conic_problem!(conic_child, problem, mode, arg);
    panic!("unknown problem {problem}");
}

// ---------------------------------------------------------------------------
// Parent

/// What one child run counted.
#[derive(Clone, Debug)]
struct Run {
    instructions: u64,
    status: String,
    /// SCvx iterations (the summary's count).
    scvx: usize,
    /// SCvx iterations whose subproblem was solved (observer records).
    observed_scvx: usize,
    /// Conic iterations over the solved subproblems.
    conic: usize,
    limit_scvx: usize,
    limit_conic: usize,
}

fn field<T: std::str::FromStr>(line: &str, key: &str) -> T {
    line.split_whitespace()
        .find_map(|w| w.strip_prefix(key)?.strip_prefix('='))
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no {key} in {line}"))
}

/// Runs the child for `problem mode arg` under callgrind.
fn callgrind(problem: &str, mode: &str, arg: usize) -> Run {
    let dir = tempfile::tempdir().expect("temporary directory");
    let out_file = dir.path().join("callgrind.out");
    let exe = std::env::current_exe().expect("test binary");
    let out = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", out_file.display()))
        .arg(&exe)
        .args([
            "bound_child",
            "--exact",
            "--ignored",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD_VAR, format!("{problem} {mode} {arg}"))
        .output()
        .expect("run valgrind (install valgrind)");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "child {problem} {mode} {arg} failed:\n{stdout}\n{stderr}"
    );
    let instructions = stderr
        .lines()
        .find_map(|l| l.split("Collected :").nth(1))
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no `Collected :` in\n{stderr}"));
    let line = stdout
        .lines()
        .find_map(|l| l.find("ROBUST_BOUND ").map(|i| &l[i..]))
        .unwrap_or_else(|| panic!("no counts in\n{stdout}"));
    Run {
        instructions,
        status: field(line, "status"),
        scvx: field(line, "scvx"),
        observed_scvx: field(line, "observed_scvx"),
        conic: field(line, "conic"),
        limit_scvx: field(line, "limit_scvx"),
        limit_conic: field(line, "limit_conic"),
    }
}

/// The measured unit costs of one problem.
#[derive(Clone, Debug)]
struct Units {
    build: u64,
    base: f64,
    per_scvx: f64,
    per_conic: f64,
    limit_scvx: usize,
    limit_conic: usize,
}

impl Units {
    /// The bound at `s` SCvx iterations and `c` conic iterations in all,
    /// each conic solve's set-up counted [`RUNS`] times (a recovery is not
    /// visible in the counts).
    fn at(&self, s: usize, c: usize) -> f64 {
        RUNS as f64 * (self.base + s as f64 * self.per_scvx) + c as f64 * self.per_conic
    }

    /// The bound at the iteration limits: [`RUNS`] runs of the limit in
    /// every conic solve.
    fn worst(&self) -> f64 {
        let s = self.limit_scvx.max(1);
        self.at(
            if self.limit_scvx == 0 { 0 } else { s },
            RUNS * s * self.limit_conic,
        )
    }

    /// The bound at the iteration counts of an observed run: its solved
    /// subproblems' conic iterations (of both runs after a recovery), plus
    /// [`RUNS`] times the limit for a subproblem that failed (its count is
    /// not reported).
    fn at_run(&self, r: &Run) -> f64 {
        let failed = r.scvx.saturating_sub(r.observed_scvx);
        self.at(r.scvx, r.conic + failed * RUNS * self.limit_conic)
    }
}

/// Measures the unit costs of an SCvx problem.
fn scvx_units(problem: &str) -> Units {
    let build = callgrind(problem, "build", 0);
    let k1 = callgrind(problem, "conic", K1);
    let k2 = callgrind(problem, "conic", K2);
    for (r, k) in [(&k1, K1), (&k2, K2)] {
        assert_eq!(
            r.status, "SubproblemFailure(MaxIterations)",
            "{problem}: the conic run of {k} iterations ended early: {r:?}"
        );
    }
    let per_conic = (k2.instructions as f64 - k1.instructions as f64) / (K2 - K1) as f64;
    let s1 = callgrind(problem, "scvx", S1);
    let s2 = callgrind(problem, "scvx", S2);
    for (r, s) in [(&s1, S1), (&s2, S2)] {
        assert!(
            r.status == "IterationLimit" && r.scvx == s && r.observed_scvx == s,
            "{problem}: the SCvx run of {s} iterations ended early: {r:?}"
        );
    }
    let per_scvx = (s2.instructions as f64
        - s1.instructions as f64
        - (s2.conic as f64 - s1.conic as f64) * per_conic)
        / (S2 - S1) as f64;
    let base = s1.instructions as f64
        - build.instructions as f64
        - S1 as f64 * per_scvx
        - s1.conic as f64 * per_conic;
    let defaults = callgrind(problem, "default", 0);
    Units {
        build: build.instructions,
        base: base.max(0.0),
        per_scvx,
        per_conic,
        limit_scvx: defaults.limit_scvx,
        limit_conic: defaults.limit_conic,
    }
}

/// Measures the unit costs of a conic problem.
fn conic_units(problem: &str) -> Units {
    let build = callgrind(problem, "build", 0);
    let k1 = callgrind(problem, "conic", K1);
    let k2 = callgrind(problem, "conic", K2);
    for (r, k) in [(&k1, K1), (&k2, K2)] {
        assert!(
            r.status == "MaxIterations" && r.conic == k,
            "{problem}: the conic run of {k} iterations ended early: {r:?}"
        );
    }
    let per_conic = (k2.instructions as f64 - k1.instructions as f64) / (K2 - K1) as f64;
    let base = k1.instructions as f64 - build.instructions as f64 - K1 as f64 * per_conic;
    let defaults = callgrind(problem, "default", 0);
    Units {
        build: build.instructions,
        base: base.max(0.0),
        per_scvx: 0.0,
        per_conic,
        limit_scvx: 0,
        limit_conic: defaults.limit_conic,
    }
}

/// One observed run beside its bounds.
struct Observed {
    mode: &'static str,
    run: Run,
    /// Instructions of the solve (the build-only child subtracted).
    solve: f64,
    /// The bound at the run's own iteration counts.
    at_counts: f64,
}

/// Runs the observed modes and checks each against the bounds.
fn observe(problem: &str, units: &Units, modes: &[&'static str]) -> Vec<Observed> {
    modes
        .iter()
        .map(|&mode| {
            let run = callgrind(problem, mode, 0);
            let solve = run.instructions as f64 - units.build as f64;
            let at_counts = units.at_run(&run);
            assert!(
                solve <= at_counts,
                "{problem} {mode}: {solve:.0} instructions over the bound {at_counts:.0} at its \
                 iteration counts ({run:?}, {units:?})"
            );
            assert!(
                solve <= units.worst(),
                "{problem} {mode}: over the worst-case bound"
            );
            Observed {
                mode,
                run,
                solve,
                at_counts,
            }
        })
        .collect()
}

fn report(problem: &str, units: &Units, observed: &[Observed]) {
    println!(
        "{problem}: per conic iteration {:.0}, per SCvx iteration {:.0}, base {:.0}; limits {} x {}; \
         worst-case bound {:.4e}",
        units.per_conic,
        units.per_scvx,
        units.base,
        units.limit_scvx,
        units.limit_conic,
        units.worst()
    );
    for o in observed {
        println!(
            "  {:8} {:32} {:>3} SCvx, {:>5} conic iterations: {:.4e} instructions, bound at \
             these counts {:.4e} ({:.0}%)",
            o.mode,
            o.run.status,
            o.run.scvx,
            o.run.conic,
            o.solve,
            o.at_counts,
            100.0 * o.solve / o.at_counts
        );
    }
}

/// The CI check: the unit costs of the Dubins car, and its default and
/// absurd-guess solves below the bound at their own iteration counts and
/// below the worst-case bound.
#[test]
fn bound_holds_for_dubins_car() {
    let units = scvx_units("dubins_car");
    assert!(units.per_conic > 0.0 && units.per_scvx > 0.0, "{units:?}");
    let observed = observe("dubins_car", &units, &["default", "absurd"]);
    report("dubins_car", &units, &observed);
}

/// The full table: every generated problem's unit costs, worst-case bound
/// and observed solves (the README's reliability figures).
#[test]
#[ignore = "about 40 minutes of callgrind runs (ROBUST_BOUND_PROBLEMS=a,b selects problems); the README's figures"]
fn worst_case_table() {
    let only = std::env::var("ROBUST_BOUND_PROBLEMS").ok();
    let wanted = |name: &str| {
        only.as_deref()
            .is_none_or(|list| list.split(',').any(|n| n == name))
    };
    for &name in host_tests::registry::PROBLEM_NAMES {
        if !wanted(name) {
            continue;
        }
        let units = scvx_units(name);
        // the unreachable target runs to the SCvx limit: only on the small
        // problems; the three largest (6-8 G instructions cold) cold only
        let modes: &[&'static str] = match name {
            "brachistochrone" | "brachistochrone_n10" | "brachistochrone_n40" | "dubins_car" => {
                &["default", "absurd", "far"]
            }
            "los_racing" | "powered_descent" | "quadrotor_racing" => &["default"],
            _ => &["default", "absurd"],
        };
        let observed = observe(name, &units, modes);
        report(name, &units, &observed);
    }
    for &name in CONIC_NAMES {
        if !wanted(name) {
            continue;
        }
        let units = conic_units(name);
        let observed = observe(name, &units, &["default", "zeros", "flipped"]);
        report(name, &units, &observed);
    }
    assert!(Status::Solved.is_solved());
    let _ = scvx::Status::Converged;
}
