//! The SCvx subproblems with their bound rows eliminated from the KKT
//! system (`ScvxStructure::from_model`, what the generated crates use)
//! against every row kept (`ScvxStructure::from_model_with`,
//! `eliminate_bounds: false`), through the host runtime: the elimination is an exact reformulation, so
//! every registered problem's cold start ends with the same status after
//! the same iterations, each iteration's objective agreeing to
//! [`ITERATE_TOL`] and the returned objective to [`OBJECTIVE_TOL`]. The
//! steps are printed, not compared: a step is the difference of two
//! subproblem solutions, each solved to a gap of 1e-8, and three_link_arm
//! amplifies that to a relative 1.9e-2 in one of its steps (every other
//! problem: at most 5.6e-6).

use codegen::problem::lower::Model;
use codegen::scvx::ScvxStructure;
use codegen::socp::{AnalysisOptions, Ordering};
use host_tests::registry::{PROBLEM_NAMES, source_path};
use host_tests::scvx_check::big_stack;
use host_tests::tool::host::{HostProblem, HostState};
use solver_core::scvx::{IterationRecord, Observer, Summary};

/// Relative agreement of the objective of every iteration (measured worst
/// 7.9e-7, three_link_arm; 4.8e-9 parking; below 3e-10 elsewhere).
const ITERATE_TOL: f64 = 1e-5;

/// Relative agreement of the returned objectives: a converged iterate is
/// fixed only to the loop's step tolerance (measured worst 6.9e-7,
/// three_link_arm).
const OBJECTIVE_TOL: f64 = 1e-5;

#[derive(Default)]
struct Records(Vec<IterationRecord<f64>>);

impl Observer<f64> for Records {
    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        self.0.push(*r);
    }
}

fn keeping(model: &Model) -> ScvxStructure {
    ScvxStructure::from_model_with(
        model,
        &AnalysisOptions {
            ordering: Ordering::Amd,
            eliminate_bounds: false,
        },
    )
    .expect("structure")
}

/// The summary and the iteration records of one solve.
type Run = (Summary<f64>, Records);

fn run(host: &HostProblem, start: &dyn Fn(&HostProblem) -> HostState) -> Run {
    let mut state = start(host);
    let mut log = Records::default();
    let r = host.solve(&mut state, &mut log);
    (r, log)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// The two runs of `name` from `start`: (kept rows, eliminated rows).
fn both(
    name: &str,
    start: impl Fn(&HostProblem) -> HostState + Send + 'static,
) -> (Run, Run, usize) {
    let name = name.to_string();
    big_stack(move || {
        let mut host = HostProblem::from_file(&source_path(&name)).expect("problem file");
        let eliminated = host.structure.analysis.pattern().bound_row.len();
        assert!(eliminated > 0, "{name}: no bound row eliminated");
        let elim = run(&host, &start);
        host.structure = keeping(&host.model);
        assert!(host.structure.analysis.pattern().bound_row.is_empty());
        let kept = run(&host, &start);
        (kept, elim, eliminated)
    })
}

#[test]
fn every_cold_start_takes_the_same_iterations_with_the_bounds_eliminated() {
    // the two largest (los_racing: 4.5 G instructions per generated solve;
    // the 1000-sphere obstacle field) are left to `budgets`, which solves
    // the crates: the interpreted host runtime takes minutes on them
    for &name in PROBLEM_NAMES
        .iter()
        .filter(|&&n| n != "los_racing" && n != "obstacle_field")
    {
        let ((r0, log0), (r1, log1), eliminated) = both(name, |h| h.initial_state());
        println!(
            "{name}: {eliminated} bound rows eliminated; kept {:?} in {} it, objective {:.10e}; \
             eliminated {:?} in {} it, objective {:.10e}",
            r0.status, r0.iterations, r0.objective, r1.status, r1.iterations, r1.objective
        );
        assert_eq!(r0.status, r1.status, "{name}");
        assert_eq!(r0.iterations, r1.iterations, "{name}");
        assert!(
            rel(r0.objective, r1.objective) <= OBJECTIVE_TOL,
            "{name}: objective {} vs {}",
            r0.objective,
            r1.objective
        );
        let mut worst = (0.0f64, 0.0f64);
        for (a, b) in log0.0.iter().zip(&log1.0) {
            worst.0 = worst.0.max(rel(a.objective, b.objective));
            worst.1 = worst.1.max(rel(a.step, b.step));
            assert!(
                rel(a.objective, b.objective) <= ITERATE_TOL,
                "{name}, iteration {}: objective {:e} vs {:e}",
                a.iteration,
                a.objective,
                b.objective
            );
        }
        println!(
            "{name}: largest relative difference of an iteration's objective {:.1e}, step {:.1e}",
            worst.0, worst.1
        );
    }
}
