//! `HostSolver`: the solve call allocates nothing, repeated solves agree bit
//! for bit, and bad data or a changed structure is a status.

use codegen::socp::{Csc, HostSolver, Ordering, SocpError, SocpProblem, analyze_with};
use solver_core::conic::Status;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of the current thread (tests run in parallel).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// A small SOCP with every kind of row: min 1/2 |x|^2 + c'x subject to
/// sum(x) = 1, x >= -1 (orthant), ||x[1..]|| <= x[0] + 2 (cone).
fn problem() -> SocpProblem {
    let n = 4;
    let mut g = Vec::new();
    for j in 0..n {
        g.push((j, j, -1.0)); // -x_j <= 1
    }
    g.push((n, 0, -1.0)); // t = x0 + 2
    for j in 1..n {
        g.push((n + j, j, -1.0));
    }
    SocpProblem {
        n,
        m: 2 * n,
        p: 1,
        l: n,
        q: vec![n],
        p_upper: Some(Csc::from_triplets(
            n,
            n,
            &(0..n).map(|i| (i, i, 1.0)).collect::<Vec<_>>(),
        )),
        c: vec![0.3, -0.2, 0.1, 0.5],
        a: Csc::from_triplets(1, n, &(0..n).map(|j| (0, j, 1.0)).collect::<Vec<_>>()),
        b: vec![1.0],
        g: Csc::from_triplets(2 * n, n, &g),
        h: vec![1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 0.0, 0.0],
    }
}

#[test]
fn solve_allocates_nothing_and_repeats_bit_for_bit() {
    let mut solver = HostSolver::new(problem()).unwrap();
    let first = solver.solve();
    assert_eq!(first.status, Status::Solved);
    let x0 = solver.x().to_vec();
    // the counter sees allocations of this thread
    let before = allocations();
    let probe = std::hint::black_box(vec![0u8; 16]);
    assert!(allocations() > before);
    drop(probe);
    let before = allocations();
    let again = solver.solve();
    assert_eq!(allocations(), before, "HostSolver::solve allocated");
    assert_eq!(again.iterations, first.iterations);
    assert_eq!(again.objective.to_bits(), first.objective.to_bits());
    let same = solver
        .x()
        .iter()
        .zip(&x0)
        .all(|(a, b)| a.to_bits() == b.to_bits());
    assert!(same);
    // equality constraint holds at the solution
    let sum: f64 = solver.x().iter().sum();
    assert!((sum - 1.0).abs() < 1e-7, "{sum}");
}

#[test]
fn observer_sees_every_iteration() {
    let mut solver = HostSolver::new(problem()).unwrap();
    let mut count = 0usize;
    let info = solver.solve_with(&mut |_: &solver_core::conic::IterationRecord<f64>| count += 1);
    assert!(info.status.is_solved());
    assert!(
        count >= info.iterations,
        "{count} records, {} iterations",
        info.iterations
    );
}

#[test]
fn bad_values_and_changed_structure_are_statuses() {
    let mut solver = HostSolver::new(problem()).unwrap();
    solver.problem_mut().h[2] = f64::NAN;
    assert_eq!(solver.solve().status, Status::InvalidInput);
    solver.problem_mut().h[2] = 1.0;
    assert!(solver.solve().status.is_solved());

    // a moved entry keeps the counts but not the pattern
    solver.problem_mut().g.rowval[0] = 1;
    solver.problem_mut().g.rowval[1] = 2;
    let info = solver.solve();
    assert_eq!(info.status, Status::InvalidInput);
    assert!(solver.x().iter().all(|&v| v == 0.0));
}

#[test]
fn orderings_give_the_same_solution() {
    let p = problem();
    let mut amd = HostSolver::new(p.clone()).unwrap();
    let nat = analyze_with(&p, &Ordering::Natural).unwrap();
    let mut natural = HostSolver::with_analysis(p.clone(), nat).unwrap();
    let (a, b) = (amd.solve(), natural.solve());
    assert!(a.status.is_solved() && b.status.is_solved());
    for (u, v) in amd.x().iter().zip(natural.x()) {
        assert!((u - v).abs() < 1e-7, "{u} vs {v}");
    }

    // an analysis of another problem is refused
    let mut other = p.clone();
    other.h.push(0.0);
    other.m += 1;
    other.l += 1;
    other.g = Csc::from_triplets(other.m, other.n, &[(0, 0, 1.0)]);
    let wrong = analyze_with(&other, &Ordering::Amd).unwrap();
    assert!(matches!(
        HostSolver::with_analysis(p, wrong),
        Err(SocpError::Pattern(_))
    ));
}

#[test]
fn invalid_structure_is_an_error() {
    let mut p = problem();
    p.q = vec![3];
    let e = HostSolver::new(p).unwrap_err().to_string();
    assert!(e.contains("field `q`"), "{e}");
}
