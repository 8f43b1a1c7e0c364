//! Bad input fed to a generated solver and to the reference alike: both
//! must report the same failure status (never a panic, never "converged").

use host_tests::reference::problem::Time;
use host_tests::reference::{self, Problem};
use host_tests::registry::source_path;
use solver_core::scvx::{self, Buffers, Layout, NoObserver, Status, TimeLayout};

fn problem(name: &str) -> Problem {
    Problem::from_file(&source_path(name)).expect("problem")
}

/// The generated brachistochrone solved over a layout with changed data
/// (the runtime takes the layout by reference; the pattern is unchanged).
fn brachistochrone_with(
    lay: &Layout<'_, f64>,
    final_state: Option<[f64; 3]>,
    max_iterations: usize,
) -> Status {
    use brachistochrone::model::{self, NODES, NU, NX};
    use brachistochrone::solver::{Eval, PATTERN, WORK_LEN, default_settings};
    let mut settings = default_settings();
    settings.max_iterations = max_iterations;
    let mut x = vec![0.0; NODES * NX];
    let mut u = vec![0.0; NODES * NU];
    for k in 0..NODES {
        x[k * NX..(k + 1) * NX].copy_from_slice(&model::STATE_GUESS[k]);
        u[k * NU..(k + 1) * NU].copy_from_slice(&model::CONTROL_GUESS[k]);
    }
    let initial: Vec<f64> = model::INITIAL_STATE
        .iter()
        .map(|v| v.unwrap_or(0.0))
        .collect();
    let final_: Vec<f64> = match final_state {
        Some(f) => f.to_vec(),
        None => model::FINAL_STATE
            .iter()
            .map(|v| v.unwrap_or(0.0))
            .collect(),
    };
    for i in 0..NX {
        if model::INITIAL_STATE[i].is_some() {
            x[i] = initial[i];
        }
        if model::FINAL_STATE[i].is_some() {
            x[(NODES - 1) * NX + i] = final_[i];
        }
    }
    let tf = match model::FINAL_TIME {
        model::FinalTime::Fixed(t) => t,
        model::FinalTime::Free { guess, .. } => guess,
    };
    let mut s = vec![tf; NODES - 1];
    let mut work = vec![0.0; WORK_LEN];
    let params = model::Params::DEFAULT;
    scvx::solve(
        lay,
        &PATTERN,
        &Eval(&params),
        &settings,
        Buffers {
            x: &mut x,
            u: &mut u,
            s: &mut s,
            initial: &initial,
            final_: &final_,
            work: &mut work,
        },
        &mut NoObserver,
    )
    .status
}

fn agree(what: &str, generated: Status, reference: &reference::Status, expected: &str) {
    println!(
        "{what}: generated {}, reference {}",
        generated.as_str(),
        reference.as_str()
    );
    assert_eq!(
        generated.as_str(),
        reference.as_str(),
        "{what}: the generated solver and the reference disagree"
    );
    assert_eq!(generated.as_str(), expected, "{what}");
}

#[test]
fn nan_parameter_is_invalid_input_for_both() {
    let mut solver = Box::new(dubins_car::solver::Solver::new());
    solver.params.radius = f64::NAN;
    let generated = solver.solve(&mut NoObserver).status;
    let mut pb = problem("dubins_car");
    pb.set_param("radius", &[f64::NAN]).expect("parameter");
    let r = reference::solve(&pb, None);
    agree("NaN parameter", generated, &r.status, "InvalidInput");
}

#[test]
fn nan_initial_state_is_invalid_input_for_both() {
    let mut solver = Box::new(brachistochrone::solver::Solver::new());
    solver.set_initial_state(&[f64::NAN, 10.0, 0.0]);
    let generated = solver.solve(&mut NoObserver).status;
    let mut pb = problem("brachistochrone");
    pb.initial[0] = Some(f64::NAN);
    let r = reference::solve(&pb, None);
    agree("NaN initial state", generated, &r.status, "InvalidInput");
}

#[test]
fn unreachable_final_state_fails_alike() {
    // the end point lies above the start: no energy-conserving slide
    // reaches it, the virtual control cannot vanish
    let iterations = 15;
    let lay = brachistochrone::solver::LAYOUT;
    let generated = brachistochrone_with(&lay, Some([10.0, 12.0, 0.0]), iterations);
    let mut pb = problem("brachistochrone");
    pb.final_[1] = Some(12.0);
    pb.settings.max_iterations = iterations;
    let r = reference::solve(&pb, None);
    agree(
        "unreachable final state",
        generated,
        &r.status,
        "IterationLimit",
    );
}

#[test]
fn final_time_below_the_minimum_fails_alike() {
    // the analytical minimum is 1.8 s; allow 1 s
    let iterations = 15;
    let mut lay = brachistochrone::solver::LAYOUT;
    lay.time = TimeLayout::Free {
        lower: 0.0,
        upper: Some(1.0),
    };
    let generated = brachistochrone_with(&lay, None, iterations);
    let mut pb = problem("brachistochrone");
    pb.time = Time::Free {
        lower: 0.0,
        upper: 1.0,
    };
    pb.settings.max_iterations = iterations;
    let r = reference::solve(&pb, None);
    agree(
        "final time below the minimum",
        generated,
        &r.status,
        "IterationLimit",
    );
}

#[test]
fn empty_time_window_is_invalid_input_for_both() {
    let mut lay = brachistochrone::solver::LAYOUT;
    lay.time = TimeLayout::Free {
        lower: 0.0,
        upper: Some(-1.0),
    };
    let generated = brachistochrone_with(&lay, None, 10);
    let mut pb = problem("brachistochrone");
    pb.time = Time::Free {
        lower: 0.0,
        upper: -1.0,
    };
    let r = reference::solve(&pb, None);
    agree("empty time window", generated, &r.status, "InvalidInput");
}
