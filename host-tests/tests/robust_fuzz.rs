//! Fuzz targets on stable: proptest drives each front door and solver with
//! arbitrary and mutated inputs, and every case must return (no panic), give
//! a status or a located error, and stay within its iteration limit.
//!
//! * the problem language (`codegen::problem::parse_str`, then lowering):
//!   arbitrary text, token soup, and the committed `.traj` files after byte
//!   flips, insertions, deletions, truncations and token swaps;
//! * the conic JSON reader (`SocpProblem::from_json_str`, then analysis and
//!   a bounded solve): arbitrary text and the committed `.json` problems
//!   after the same mutations;
//! * the conic solve of two generated crates (`linear_mpc`,
//!   `powered_descent_socp`) with data mixing ordinary numbers, NaN, +-Inf,
//!   +-1e300, subnormals and zeros on their fixed patterns;
//! * two generated SCvx solvers (`dubins_car`, `brachistochrone`) with
//!   arbitrary parameters, boundary states, guesses and iteration limits.
//!
//! Case counts are the CI counts below times `ROBUST_SCALE` (see
//! `host_tests::robust`); the runs are reproducible (fixed seed,
//! `PROPTEST_RNG_SEED` picks another). The longer campaign:
//!
//! ```text
//! ROBUST_SCALE=20 cargo test -p host-tests --test robust_fuzz -- --test-threads=2
//! ```

use codegen::problem::{emit, lower, parse_str};
use codegen::socp::{HostSolver, SocpError, SocpProblem};
use host_tests::robust::{
    HOSTILE_NUMBERS, HOSTILE_TOKENS, Mutation, SPECIAL_F64, VectorEdit, all_finite,
    committed_inputs, mutate,
};
use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestRunner};
use solver_core::conic::{self, Status};
use solver_core::scvx::{self, NoObserver};
use std::sync::OnceLock;

/// CI case counts per target (times `ROBUST_SCALE`).
const PARSER_ARBITRARY_CASES: u32 = 3000;
const PARSER_MUTATED_CASES: u32 = 4000;
const PARSER_EMITTED_CASES: u32 = 100;
const JSON_ARBITRARY_CASES: u32 = 3000;
const JSON_MUTATED_CASES: u32 = 3000;
const CONIC_MPC_CASES: u32 = 600;
const CONIC_PDG_CASES: u32 = 1000;
const SCVX_DUBINS_CASES: u32 = 400;
const SCVX_BRACHISTOCHRONE_CASES: u32 = 150;
const SCVX_RACE_CASES: u32 = 1;

/// Conic iteration limit of the JSON target's solves.
const JSON_SOLVE_MAX_ITER: usize = 40;

fn config(ci_cases: u32) -> ProptestConfig {
    let mut config = ProptestConfig::with_cases(host_tests::robust::cases(ci_cases));
    if config.rng_seed == RngSeed::Random {
        config.rng_seed = RngSeed::Fixed(0x0b57_ac1e);
    }
    config.failure_persistence = None;
    config
}

/// Runs `case` on `cases(ci_cases)` values of `strategy`, counting the
/// outcome label each case returns, and prints the tally (the figures of
/// the README's reliability section).
fn run<S: Strategy>(
    target: &str,
    ci_cases: u32,
    strategy: S,
    case: impl Fn(S::Value) -> Result<String, TestCaseError>,
) where
    S::Value: std::fmt::Debug,
{
    let tally = std::cell::RefCell::new(std::collections::BTreeMap::<String, u32>::new());
    let mut runner = TestRunner::new(config(ci_cases));
    let result = runner.run(&strategy, |v| {
        let label = case(v)?;
        *tally.borrow_mut().entry(label).or_default() += 1;
        Ok(())
    });
    if let Err(e) = result {
        panic!("{target}: {e}");
    }
    let tally = tally.into_inner();
    let total: u32 = tally.values().sum();
    let parts: Vec<String> = tally.iter().map(|(k, v)| format!("{k} {v}")).collect();
    println!("{target}: {total} cases, 0 failures; {}", parts.join(", "));
}

/// Ordinary numbers of many magnitudes and the adversarial values of
/// [`SPECIAL_F64`] (only its finite ones when `finite`).
fn special_f64(finite: bool) -> impl Strategy<Value = f64> {
    let pool: Vec<f64> = SPECIAL_F64
        .iter()
        .copied()
        .filter(|v| !finite || v.is_finite())
        .collect();
    prop_oneof![
        3 => -10.0f64..10.0,
        2 => (-1.0f64..1.0, -300i32..300).prop_map(|(m, e)| m * 10f64.powi(e)),
        3 => prop::sample::select(pool),
    ]
}

/// Mostly a few entries changed, sometimes the whole vector.
fn vector_edit(finite: bool) -> impl Strategy<Value = VectorEdit> {
    prop_oneof![
        4 => Just(VectorEdit::Keep),
        1 => Just(VectorEdit::Zeros),
        1 => special_f64(finite).prop_map(VectorEdit::Constant),
        4 => prop::collection::vec((any::<usize>(), special_f64(finite)), 1..6)
            .prop_map(VectorEdit::Entries),
        1 => special_f64(finite).prop_map(VectorEdit::Scale),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let byte = prop_oneof![
        3 => prop::sample::select(b" \n\t{}[]();:,.-+*/^=<>!\"'0123456789eE_aNzx#".to_vec()),
        1 => any::<u8>(),
    ];
    prop_oneof![
        3 => (any::<usize>(), byte.clone()).prop_map(|(at, byte)| Mutation::Flip { at, byte }),
        2 => (any::<usize>(), byte).prop_map(|(at, byte)| Mutation::Insert { at, byte }),
        1 => any::<usize>().prop_map(|at| Mutation::Truncate { at }),
        2 => (any::<usize>(), 1usize..40).prop_map(|(at, count)| Mutation::Delete { at, count }),
        2 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapTokens { a, b }),
        2 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::CopyToken { a, b }),
        3 => (any::<usize>(), prop::sample::select(HOSTILE_TOKENS))
            .prop_map(|(a, t)| Mutation::ReplaceToken { a, text: t.to_string() }),
        6 => (any::<usize>(), prop::sample::select(HOSTILE_NUMBERS))
            .prop_map(|(a, t)| Mutation::ReplaceNumber { a, text: t.to_string() }),
    ]
}

// ---------------------------------------------------------------------------
// Problem language

fn traj_files() -> &'static [(String, String)] {
    static FILES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    FILES.get_or_init(|| {
        let files = committed_inputs("traj");
        assert!(files.len() >= 10, "committed problem files not found");
        files
    })
}

/// Words of the problem language, for token soup.
const TRAJ_WORDS: &[&str] = &[
    "problem",
    "settings",
    "nodes",
    "const",
    "param",
    "state",
    "control",
    "time",
    "final",
    "initial",
    "bounds",
    "guess",
    "free",
    "minimize",
    "maximize",
    "dynamics",
    "d/dt",
    "constraint",
    "at",
    "all",
    "ctcs",
    "convex",
    "let",
    "integral",
    "keyframes",
    "norm2",
    "sin",
    "qdcm",
    "N",
    "pi",
    "x",
    "u",
    "p",
    "{",
    "}",
    "[",
    "]",
    "(",
    ")",
    ":",
    ";",
    ",",
    "=",
    "==",
    "<=",
    ">=",
    "..=",
    "..",
    "+",
    "-",
    "*",
    "/",
    "^",
    "0",
    "1",
    "2.5",
    "1e309",
    "-1",
    "[2]",
    "[[3]; 10]",
    "in",
    "i",
    "foh",
    "zoh",
    "discretization",
];

/// Parses `text`; an error must carry at least one diagnostic located in
/// the text, rendered as `fuzz.traj:line:col: error:`. A valid description
/// must also lower.
fn check_traj(text: &str) -> Result<String, TestCaseError> {
    match parse_str(text, "fuzz.traj") {
        Ok(spec) => {
            let model = lower::lower(&spec);
            prop_assert!(
                model.nx >= 1 && model.settings.nodes >= 2 && model.f.len() == model.nx,
                "lowered model of {} states, {} nodes",
                model.nx,
                model.settings.nodes
            );
            Ok("valid".into())
        }
        Err(e) => {
            prop_assert!(!e.diagnostics.0.is_empty(), "error without a diagnostic");
            let lines = text.lines().count().max(1) + 1;
            for d in &e.diagnostics.0 {
                let (line, col) = d.line_col();
                prop_assert!(
                    (1..=lines).contains(&line) && col >= 1,
                    "diagnostic outside the text at {line}:{col}: {}",
                    d.message
                );
            }
            prop_assert!(
                e.rendered.starts_with("fuzz.traj:") && e.rendered.contains(": error: "),
                "unlocated message: {}",
                e.rendered
            );
            Ok("located error".into())
        }
    }
}

#[test]
fn problem_language_arbitrary_text() {
    let text = prop_oneof![
        1 => ".{0,300}",
        2 => prop::collection::vec(prop::sample::select(TRAJ_WORDS), 0..80)
            .prop_map(|w| w.join(" ")),
    ];
    run(
        "problem language, arbitrary text",
        PARSER_ARBITRARY_CASES,
        text,
        |t| check_traj(&t),
    );
}

#[test]
fn problem_language_mutated_files() {
    let files = traj_files();
    let input = (
        any::<prop::sample::Index>(),
        prop::collection::vec(mutation(), 1..5),
    );
    run(
        "problem language, mutated files",
        PARSER_MUTATED_CASES,
        input,
        |(file, mutations)| {
            let (_, text) = &files[file.index(files.len())];
            check_traj(&mutate(text, &mutations))
        },
    );
}

/// Mutated small descriptions that still check are lowered and emitted as
/// a whole crate (what `trajgen generate` writes): the emitter must not
/// panic on anything the checker accepts.
#[test]
fn problem_language_mutated_files_emitted() {
    let small: Vec<&(String, String)> = traj_files()
        .iter()
        .filter(|(_, t)| t.len() < 3000)
        .collect();
    let input = (
        any::<prop::sample::Index>(),
        prop::collection::vec(mutation(), 1..3),
    );
    run(
        "problem language, mutated files, emitted",
        PARSER_EMITTED_CASES,
        input,
        |(file, mutations)| {
            let (name, text) = small[file.index(small.len())];
            let label = check_traj(&mutate(text, &mutations))?;
            if label == "valid" {
                let spec = parse_str(&mutate(text, &mutations), name)
                    .map_err(|e| TestCaseError::fail(e.to_string()))?;
                let model = lower::lower(&spec);
                let files = emit::crate_files(&model, emit::scalar_of(&model), name);
                prop_assert!(files.iter().any(|(path, _)| path.ends_with("lib.rs")));
                return Ok("valid, emitted".into());
            }
            Ok(label)
        },
    );
}

#[test]
fn committed_problem_files_parse() {
    for (name, text) in traj_files() {
        let spec = parse_str(text, name).unwrap_or_else(|e| panic!("{e}"));
        let _ = lower::lower(&spec);
    }
}

// ---------------------------------------------------------------------------
// Conic JSON reader

fn json_files() -> &'static [(String, String)] {
    static FILES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    FILES.get_or_init(|| {
        let mut files = committed_inputs("json");
        assert!(files.len() >= 2, "committed conic problems not found");
        // a small problem too, so that mutated sizes still meet their data
        files.push(("tiny.json".into(), TINY_JSON.into()));
        files
    })
}

/// A two-variable SOCP in the JSON format.
const TINY_JSON: &str = r#"{"n": 2, "m": 3, "p": 1, "l": 0, "q": [3],
    "P": {"colptr": [0, 1, 2], "rowval": [0, 1], "nzval": [1.0, 2.0]},
    "c": [1.0, -1.0],
    "A": {"colptr": [0, 1, 2], "rowval": [0, 0], "nzval": [1.0, 1.0]},
    "b": [1.0],
    "G": {"colptr": [0, 1, 2], "rowval": [1, 2], "nzval": [-1.0, -1.0]},
    "h": [2.0, 0.0, 0.0]}"#;

/// Reads `text`; a syntax error must be located inside the text; a valid
/// problem is analysed and solved with a small iteration limit.
fn check_json(text: &str) -> Result<String, TestCaseError> {
    match SocpProblem::from_json_str(text) {
        Ok(problem) => {
            prop_assert!(all_finite(&problem.c) && all_finite(&problem.h));
            match HostSolver::new(problem) {
                Ok(mut solver) => {
                    solver.settings.max_iter = JSON_SOLVE_MAX_ITER;
                    let info = solver.solve();
                    // a run and at most one recovery run (Settings::equilibrate_rhs)
                    prop_assert!(info.iterations <= 2 * JSON_SOLVE_MAX_ITER);
                    prop_assert!(info.status != Status::InvalidInput, "finite data rejected");
                    Ok(format!("read and solved ({})", info.status.as_str()))
                }
                Err(e) => Ok(format!("read, rejected by the analysis ({e:.30})")),
            }
        }
        Err(SocpError::Syntax { line, column, .. }) => {
            let lines = text.lines().count().max(1) + 1;
            prop_assert!(
                (1..=lines).contains(&line) && column >= 1,
                "syntax error outside the text at {line}:{column}"
            );
            Ok("syntax error".into())
        }
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            Ok("field error".into())
        }
    }
}

/// Words of JSON, for token soup.
const JSON_WORDS: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "\"n\"",
    "\"m\"",
    "\"p\"",
    "\"l\"",
    "\"q\"",
    "\"P\"",
    "\"A\"",
    "\"G\"",
    "\"c\"",
    "\"b\"",
    "\"h\"",
    "\"colptr\"",
    "\"rowval\"",
    "\"nzval\"",
    "0",
    "1",
    "2",
    "-1",
    "1e999",
    "1.5",
    "null",
    "true",
    "\"x\"",
    "-0",
    "01",
    "1e",
    "\\u0000",
];

#[test]
fn conic_json_arbitrary_text() {
    let text = prop_oneof![
        1 => ".{0,300}",
        2 => prop::collection::vec(prop::sample::select(JSON_WORDS), 0..80)
            .prop_map(|w| w.join(" ")),
    ];
    run(
        "conic JSON, arbitrary text",
        JSON_ARBITRARY_CASES,
        text,
        |t| check_json(&t),
    );
}

#[test]
fn conic_json_mutated_files() {
    let files = json_files();
    let input = (
        any::<prop::sample::Index>(),
        prop::collection::vec(mutation(), 1..4),
    );
    run(
        "conic JSON, mutated files",
        JSON_MUTATED_CASES,
        input,
        |(file, mutations)| {
            let (_, text) = &files[file.index(files.len())];
            check_json(&mutate(text, &mutations))
        },
    );
}

// ---------------------------------------------------------------------------
// Conic solve on generated patterns

/// Applies the six edits (P, c, A, b, G, h) to a generated conic solver,
/// solves, and checks the status against the finiteness of the data.
macro_rules! conic_case {
    ($krate:ident, $edits:expr, $max_iter:expr) => {{
        use $krate as k;
        let edits: &[VectorEdit; 6] = $edits;
        let mut solver = Box::new(k::Solver::new());
        let mut data = [
            k::DEFAULT_P_VALUES.to_vec(),
            k::DEFAULT_C.to_vec(),
            k::DEFAULT_A_VALUES.to_vec(),
            k::DEFAULT_B.to_vec(),
            k::DEFAULT_G_VALUES.to_vec(),
            k::DEFAULT_H.to_vec(),
        ];
        for (v, e) in data.iter_mut().zip(edits) {
            e.apply(v);
        }
        let finite = data.iter().all(|v| all_finite(v));
        solver.set_p_values(&data[0]).expect("length");
        solver.set_c(&data[1]).expect("length");
        solver.set_a_values(&data[2]).expect("length");
        solver.set_b(&data[3]).expect("length");
        solver.set_g_values(&data[4]).expect("length");
        solver.set_h(&data[5]).expect("length");
        let max_iter: Option<usize> = $max_iter;
        if let Some(m) = max_iter {
            solver.settings_mut().max_iter = m;
        }
        let limit = solver.settings().max_iter;
        let info = solver.solve();
        // a run and at most one recovery run (Settings::equilibrate_rhs)
        prop_assert!(
            info.iterations <= 2 * limit,
            "{} iterations",
            info.iterations
        );
        if finite {
            prop_assert!(info.status != Status::InvalidInput, "finite data rejected");
            if info.status.is_solved() {
                prop_assert!(
                    all_finite(solver.x()) && all_finite(solver.z()) && all_finite(solver.s()),
                    "{:?} with a non-finite solution",
                    info.status
                );
                prop_assert!(info.objective.is_finite());
            }
        } else {
            prop_assert_eq!(info.status, Status::InvalidInput);
            prop_assert_eq!(info.iterations, 0);
        }
        Ok::<(conic::Info<f64>, bool), TestCaseError>((info, finite))
    }};
}

/// Six edits: a third with non-finite values allowed, a third with
/// extreme finite values (a scaling may still overflow), a third with mild
/// relative perturbations of the committed data.
fn six_edits() -> impl Strategy<Value = [VectorEdit; 6]> {
    prop_oneof![
        2 => prop::bool::ANY.prop_flat_map(|finite| {
            [
                vector_edit(finite),
                vector_edit(finite),
                vector_edit(finite),
                vector_edit(finite),
                vector_edit(finite),
                vector_edit(finite),
            ]
        }),
        1 => [mild_edit(), mild_edit(), mild_edit(), mild_edit(), mild_edit(), mild_edit()],
    ]
}

/// Each entry multiplied by a factor in 0.5..2, or a few entries moved.
fn mild_edit() -> impl Strategy<Value = VectorEdit> {
    prop_oneof![
        2 => Just(VectorEdit::Keep),
        1 => (0.5f64..2.0).prop_map(VectorEdit::Scale),
        1 => prop::collection::vec((any::<usize>(), -2.0f64..2.0), 1..4)
            .prop_map(VectorEdit::Entries),
    ]
}

fn label(finite_data: bool, status: &str) -> String {
    let kind = if finite_data { "finite" } else { "non-finite" };
    format!("{kind} data: {status}")
}

#[test]
fn conic_solve_linear_mpc_pattern() {
    let input = (six_edits(), prop::option::weighted(0.5, 1usize..60));
    run(
        "conic solve, linear_mpc",
        CONIC_MPC_CASES,
        input,
        |(edits, max_iter)| {
            let (info, finite) = conic_case!(linear_mpc, &edits, max_iter)?;
            Ok(label(finite, info.status.as_str()))
        },
    );
}

#[test]
fn conic_solve_powered_descent_pattern() {
    let input = (six_edits(), prop::option::weighted(0.5, 1usize..60));
    run(
        "conic solve, powered_descent_socp",
        CONIC_PDG_CASES,
        input,
        |(edits, max_iter)| {
            let (info, finite) = conic_case!(powered_descent_socp, &edits, max_iter)?;
            Ok(label(finite, info.status.as_str()))
        },
    );
}

/// Every vector zero at once (no cost, zero right-hand sides, zero `P`,
/// `A` and `G`).
#[test]
fn conic_solve_all_zero_data() {
    let zeros = [
        VectorEdit::Zeros,
        VectorEdit::Zeros,
        VectorEdit::Zeros,
        VectorEdit::Zeros,
        VectorEdit::Zeros,
        VectorEdit::Zeros,
    ];
    let run = || -> Result<(), TestCaseError> {
        let (a, _) = conic_case!(linear_mpc, &zeros, None)?;
        let (b, _) = conic_case!(powered_descent_socp, &zeros, None)?;
        println!(
            "all zeros: linear_mpc {:?} in {} it, powered_descent_socp {:?} in {} it",
            a.status, a.iterations, b.status, b.iterations
        );
        Ok(())
    };
    run().expect("all-zero data");
}

// ---------------------------------------------------------------------------
// Generated SCvx solvers

/// A state or parameter vector: the default with a few entries replaced,
/// or every entry replaced.
fn state_edit(finite: bool) -> impl Strategy<Value = VectorEdit> {
    prop_oneof![
        3 => Just(VectorEdit::Keep),
        4 => prop::collection::vec((any::<usize>(), special_f64(finite)), 1..4)
            .prop_map(VectorEdit::Entries),
        2 => prop::collection::vec((any::<usize>(), -20.0f64..20.0), 1..4)
            .prop_map(VectorEdit::Entries),
        1 => special_f64(finite).prop_map(VectorEdit::Constant),
        1 => Just(VectorEdit::Zeros),
    ]
}

/// The guess the next solve starts from.
#[derive(Clone, Debug)]
enum GuessEdit {
    /// The description's guess.
    Default,
    /// The description's guess with some entries replaced and final time `tf`.
    Edited(VectorEdit, VectorEdit, f64),
}

fn guess_edit(finite: bool) -> impl Strategy<Value = GuessEdit> {
    let tf = prop_oneof![3 => 0.01f64..30.0, 1 => special_f64(finite)];
    prop_oneof![
        1 => Just(GuessEdit::Default),
        2 => (state_edit(finite), state_edit(finite), tf)
            .prop_map(|(x, u, tf)| GuessEdit::Edited(x, u, tf)),
    ]
}

/// Edits of parameters, initial state, final state and guess; in about
/// half of the cases every value is finite.
fn scvx_input() -> impl Strategy<Value = (VectorEdit, VectorEdit, VectorEdit, GuessEdit)> {
    prop::bool::weighted(0.5).prop_flat_map(scvx_input_with)
}

/// [`scvx_input`] with finite values only, or with non-finite ones allowed.
fn scvx_input_with(
    finite: bool,
) -> impl Strategy<Value = (VectorEdit, VectorEdit, VectorEdit, GuessEdit)> {
    (
        state_edit(finite),
        state_edit(finite),
        state_edit(finite),
        guess_edit(finite),
    )
}

/// Runs one SCvx case: parameters (through `$params`, which writes the
/// edited flat vector into the generated `Params`), boundary states and
/// guess edited, the iteration limit set; non-finite input must give
/// `InvalidInput` with no iteration, anything else a status within the
/// limit and a finite returned trajectory.
macro_rules! scvx_case {
    ($krate:ident, $input:expr, $max_iter:expr, $params:expr) => {{
        use $krate::{model, solver};
        let (params, x0_edit, xf_edit, guess): &(VectorEdit, VectorEdit, VectorEdit, GuessEdit) =
            $input;
        let max_iter: usize = $max_iter;
        let mut s = Box::new(solver::Solver::new());
        let set_params: fn(&mut model::Params, &VectorEdit) -> bool = $params;
        let mut finite = set_params(&mut s.params, params);
        let mut x0: Vec<f64> = model::INITIAL_STATE
            .iter()
            .map(|v| v.unwrap_or(0.0))
            .collect();
        let mut xf: Vec<f64> = model::FINAL_STATE
            .iter()
            .map(|v| v.unwrap_or(0.0))
            .collect();
        x0_edit.apply(&mut x0);
        xf_edit.apply(&mut xf);
        finite &= all_finite(&x0) && all_finite(&xf);
        s.set_initial_state(&x0.try_into().expect("NX"));
        s.set_final_state(&xf.try_into().expect("NX"));
        s.reset_guess();
        if let GuessEdit::Edited(ex, eu, tf) = guess {
            let mut gx: Vec<f64> = model::STATE_GUESS.iter().flatten().copied().collect();
            let mut gu: Vec<f64> = model::CONTROL_GUESS.iter().flatten().copied().collect();
            ex.apply(&mut gx);
            eu.apply(&mut gu);
            finite &= all_finite(&gx) && all_finite(&gu) && tf.is_finite();
            let mut x = [[0.0; model::NX]; model::NODES];
            let mut u = [[0.0; model::NU]; model::NODES];
            for (k, row) in x.iter_mut().enumerate() {
                row.copy_from_slice(&gx[k * model::NX..(k + 1) * model::NX]);
            }
            for (k, row) in u.iter_mut().enumerate() {
                row.copy_from_slice(&gu[k * model::NU..(k + 1) * model::NU]);
            }
            s.set_guess(&x, &u, *tf);
        }
        s.settings.max_iterations = max_iter;
        let r = s.solve(&mut NoObserver);
        prop_assert!(
            r.iterations <= max_iter,
            "{} iterations over the limit {}",
            r.iterations,
            max_iter
        );
        if finite {
            prop_assert!(
                r.status != scvx::Status::InvalidInput,
                "finite input rejected"
            );
            prop_assert!(
                all_finite(s.states()) && all_finite(s.controls()) && all_finite(s.dilations()),
                "{:?} with a non-finite trajectory",
                r.status
            );
        } else {
            prop_assert_eq!(r.status, scvx::Status::InvalidInput);
            prop_assert_eq!(r.iterations, 0);
        }
        Ok::<String, TestCaseError>(label(finite, r.status.as_str()))
    }};
}

/// Writes the edited `[obstacle, radius]` into the Dubins car parameters.
fn dubins_params(p: &mut dubins_car::model::Params, edit: &VectorEdit) -> bool {
    let mut flat = vec![p.obstacle[0], p.obstacle[1], p.radius];
    edit.apply(&mut flat);
    p.obstacle = [flat[0], flat[1]];
    p.radius = flat[2];
    all_finite(&flat)
}

#[test]
fn scvx_dubins_car_arbitrary_inputs() {
    let input = (scvx_input(), 1usize..=25);
    run(
        "SCvx, dubins_car",
        SCVX_DUBINS_CASES,
        input,
        |(input, max_iter)| scvx_case!(dubins_car, &input, max_iter, dubins_params),
    );
}

#[test]
fn scvx_brachistochrone_arbitrary_inputs() {
    let input = (scvx_input(), 1usize..=15);
    // no runtime parameters
    run(
        "SCvx, brachistochrone",
        SCVX_BRACHISTOCHRONE_CASES,
        input,
        |(input, max_iter)| scvx_case!(brachistochrone, &input, max_iter, |_, _| true),
    );
}

/// Writes the edited gate positions into the race parameters.
fn race_params(p: &mut quadrotor_racing::model::Params, edit: &VectorEdit) -> bool {
    let mut flat: Vec<f64> = p.gates.iter().flatten().copied().collect();
    edit.apply(&mut flat);
    for (gate, chunk) in p.gates.iter_mut().zip(flat.chunks_exact(3)) {
        gate.copy_from_slice(chunk);
    }
    all_finite(&flat)
}

/// The 6-DoF race (slow in the test profile): one case of finite values,
/// at most 3 SCvx iterations, on a thread with room for the solver (built on the stack
/// before it is boxed).
#[test]
fn scvx_quadrotor_racing_arbitrary_inputs() {
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            let input = (scvx_input_with(true), 1usize..=3);
            run(
                "SCvx, quadrotor_racing",
                SCVX_RACE_CASES,
                input,
                |(input, max_iter)| scvx_case!(quadrotor_racing, &input, max_iter, race_params),
            );
        })
        .expect("spawn");
    if let Err(e) = worker.join() {
        std::panic::resume_unwind(e);
    }
}
