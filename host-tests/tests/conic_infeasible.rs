//! Infeasible and unbounded programs return the right status and a valid
//! certificate (Clarabel agreeing on the status), and bad data returns
//! `InvalidInput`.

use codegen::socp::{Csc, HostSolver, SocpProblem};
use host_tests::clarabel_ref;
use host_tests::compare::solve_ours;
use host_tests::conic_checks::{check_dual_infeasibility, check_primal_infeasibility};
use host_tests::families::{self, random};
use solver_core::conic::{Settings, Status};

/// Our certificate residuals, relative to the certificate's size.
const CERT_TOL: f64 = 1e-6;
/// Clarabel's certificate residuals on the unscaled data (its own test is
/// 1e-8 in its equilibrated space, up to 1e4 away).
const CLARABEL_CERT_TOL: f64 = 1e-4;

/// `x >= 0`, `sum x = -1` (an LP with no feasible point).
fn infeasible_lp(n: usize) -> SocpProblem {
    let ones: Vec<f64> = vec![1.0; n];
    let minus_identity: Vec<(usize, usize, f64)> = (0..n).map(|i| (i, i, -1.0)).collect();
    SocpProblem {
        n,
        m: n,
        p: 1,
        l: n,
        q: vec![],
        p_upper: None,
        c: (0..n).map(|i| i as f64 + 1.0).collect(),
        a: Csc::from_dense(1, n, &ones),
        b: vec![-1.0],
        g: Csc::from_triplets(n, n, &minus_identity),
        h: vec![0.0; n],
    }
}

/// `(t, x) in Q^3` and `t <= -1`.
fn infeasible_socp() -> SocpProblem {
    let mut t = vec![(0, 0, 1.0)];
    t.extend((0..3).map(|i| (i + 1, i, -1.0)));
    SocpProblem {
        n: 3,
        m: 4,
        p: 0,
        l: 1,
        q: vec![3],
        p_upper: Some(Csc::from_triplets(3, 3, &[(1, 1, 1.0), (2, 2, 1.0)])),
        c: vec![1.0, 0.0, 0.0],
        a: Csc::zeros(0, 3),
        b: vec![],
        g: Csc::from_triplets(4, 3, &t),
        h: vec![-1.0, 0.0, 0.0, 0.0],
    }
}

/// `minimize -x1 - x2` over `x >= 0`, `x1 - x2 = 0`.
fn unbounded_lp() -> SocpProblem {
    SocpProblem {
        n: 2,
        m: 2,
        p: 1,
        l: 2,
        q: vec![],
        p_upper: None,
        c: vec![-1.0, -1.0],
        a: Csc::from_dense(1, 2, &[1.0, -1.0]),
        b: vec![0.0],
        g: Csc::from_dense(2, 2, &[-1.0, 0.0, 0.0, -1.0]),
        h: vec![0.0, 0.0],
    }
}

/// `minimize x2^2 - t` over `(t, x1, x2) in Q^3`: along the ray
/// `(1, 1, 0)` the cost falls without bound.
fn unbounded_socp() -> SocpProblem {
    let t: Vec<(usize, usize, f64)> = (0..3).map(|i| (i, i, -1.0)).collect();
    SocpProblem {
        n: 3,
        m: 3,
        p: 0,
        l: 0,
        q: vec![3],
        p_upper: Some(Csc::from_triplets(3, 3, &[(2, 2, 2.0)])),
        c: vec![-1.0, 0.0, 0.0],
        a: Csc::zeros(0, 3),
        b: vec![],
        g: Csc::from_triplets(3, 3, &t),
        h: vec![0.0; 3],
    }
}

fn expect_primal_infeasible(name: &str, problem: &SocpProblem) {
    let theirs = clarabel_ref::solve(problem);
    assert_eq!(
        theirs.status,
        Status::PrimalInfeasible,
        "{name}: Clarabel {:?}",
        theirs.clarabel_status
    );
    check_primal_infeasibility(problem, &theirs.y, &theirs.z, CLARABEL_CERT_TOL)
        .unwrap_or_else(|e| panic!("{name}: Clarabel's certificate: {e}"));
    let ours = solve_ours(problem, &Settings::default()).expect("valid structure");
    assert_eq!(ours.info.status, Status::PrimalInfeasible, "{name}: ours");
    check_primal_infeasibility(problem, &ours.y, &ours.z, CERT_TOL)
        .unwrap_or_else(|e| panic!("{name}: our certificate: {e}"));
}

fn expect_dual_infeasible(name: &str, problem: &SocpProblem) {
    let theirs = clarabel_ref::solve(problem);
    assert_eq!(
        theirs.status,
        Status::DualInfeasible,
        "{name}: Clarabel {:?}",
        theirs.clarabel_status
    );
    check_dual_infeasibility(problem, &theirs.x, CLARABEL_CERT_TOL)
        .unwrap_or_else(|e| panic!("{name}: Clarabel's certificate: {e}"));
    let ours = solve_ours(problem, &Settings::default()).expect("valid structure");
    assert_eq!(ours.info.status, Status::DualInfeasible, "{name}: ours");
    check_dual_infeasibility(problem, &ours.x, CERT_TOL)
        .unwrap_or_else(|e| panic!("{name}: our certificate: {e}"));
}

#[test]
fn small_primal_infeasible_lp_and_socp() {
    for n in [1, 2, 5] {
        expect_primal_infeasible(&format!("lp n={n}"), &infeasible_lp(n));
    }
    expect_primal_infeasible("socp", &infeasible_socp());
}

#[test]
fn small_unbounded_lp_and_socp() {
    expect_dual_infeasible("lp", &unbounded_lp());
    expect_dual_infeasible("socp", &unbounded_socp());
}

/// Random primal-infeasible LPs and QPs, with orthant rows and cones of
/// sizes `cones(seed)`.
fn random_primal_infeasible(cones: impl Fn(u64) -> Vec<usize>) {
    for seed in 0..40u64 {
        let lp = seed % 2 == 0;
        let n = 2 + (seed as usize * 7) % 20;
        let q = if seed % 3 == 0 { vec![] } else { cones(seed) };
        let (problem, y0, z0) =
            random::primal_infeasible(seed, n, 1 + seed as usize % 4, n / 2, &q, lp);
        check_primal_infeasibility(&problem, &y0, &z0, 1e-10).expect("constructed certificate");
        expect_primal_infeasible(&format!("seed {seed}, q {q:?}"), &problem);
    }
}

#[test]
fn random_primal_infeasible_problems() {
    random_primal_infeasible(|seed| vec![2, 3, 2 + seed as usize % 6]);
}

#[test]
fn random_primal_infeasible_problems_with_size_one_cones() {
    random_primal_infeasible(|seed| vec![1, 3, 2 + seed as usize % 6]);
}

#[test]
fn random_unbounded_problems() {
    for seed in 0..40u64 {
        let lp = seed % 2 == 0;
        let n = 2 + (seed as usize * 5) % 15;
        let q: Vec<usize> = if seed % 3 == 0 {
            vec![]
        } else {
            vec![2, 3 + seed as usize % 4]
        };
        let (problem, d) = random::dual_infeasible(seed, n, seed as usize % 3, n / 2, &q, lp);
        check_dual_infeasibility(&problem, &d, 1e-10).expect("constructed ray");
        expect_dual_infeasible(&format!("seed {seed}"), &problem);
    }
}

/// Every data vector of a solvable instance, one entry at a time made NaN,
/// +inf or -inf.
#[test]
fn nan_or_inf_in_any_data_vector_is_invalid_input() {
    let base = families::by_name("pdg_s").expect("instance");
    let mut solver = HostSolver::new(base.clone()).expect("valid structure");
    assert!(solver.solve().status.is_solved());
    type Field = fn(&mut SocpProblem) -> &mut Vec<f64>;
    let fields: [(&str, Field); 6] = [
        ("c", |p| &mut p.c),
        ("b", |p| &mut p.b),
        ("h", |p| &mut p.h),
        ("P", |p| &mut p.p_upper.as_mut().expect("QP").nzval),
        ("A", |p| &mut p.a.nzval),
        ("G", |p| &mut p.g.nzval),
    ];
    for (name, field) in fields {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for position in [0, 1, usize::MAX] {
                *solver.problem_mut() = base.clone();
                let v = field(solver.problem_mut());
                let i = position.min(v.len() - 1);
                v[i] = bad;
                let info = solver.solve();
                assert_eq!(info.status, Status::InvalidInput, "{name}[{i}] = {bad}");
                assert_eq!(info.iterations, 0);
            }
        }
    }
    // The solver recovers once the data are finite again.
    *solver.problem_mut() = base;
    assert!(solver.solve().status.is_solved());
}

/// Data whose sparsity differs from the analysed one.
#[test]
fn data_with_another_pattern_is_invalid_input() {
    let base = families::by_name("lp_s").expect("instance");
    let mut solver = HostSolver::new(base.clone()).expect("valid structure");
    assert!(solver.solve().status.is_solved());

    // An extra stored entry in G.
    let mut changed = base.clone();
    let mut t = Vec::new();
    for j in 0..changed.g.ncols {
        for k in changed.g.colptr[j]..changed.g.colptr[j + 1] {
            t.push((changed.g.rowval[k], j, changed.g.nzval[k]));
        }
    }
    let extra = (0..changed.g.nrows)
        .find(|&r| !t.iter().any(|&(i, j, _)| i == r && j == 0))
        .expect("a free slot in column 0");
    t.push((extra, 0, 0.5));
    changed.g = Csc::from_triplets(changed.g.nrows, changed.g.ncols, &t);
    *solver.problem_mut() = changed;
    assert_eq!(solver.solve().status, Status::InvalidInput);

    // The same number of entries in A, one moved to another row.
    let mut moved = base.clone();
    let last = moved.a.nnz() - 1;
    let col = moved.a.ncols - 1;
    let row = moved.a.rowval[last];
    let free = (0..moved.a.nrows)
        .rev()
        .find(|&r| !moved.a.rowval[moved.a.colptr[col]..].contains(&r) && r > row)
        .or_else(|| {
            (0..row)
                .rev()
                .find(|&r| !moved.a.rowval[moved.a.colptr[col]..].contains(&r))
        })
        .expect("a free row in the last column");
    moved.a.rowval[last] = free;
    moved.a.rowval[moved.a.colptr[col]..].sort_unstable();
    *solver.problem_mut() = moved;
    assert_eq!(solver.solve().status, Status::InvalidInput);

    // A QP term where the analysis saw an LP.
    let mut with_p = base.clone();
    with_p.p_upper = Some(Csc::from_triplets(base.n, base.n, &[(0, 0, 1.0)]));
    *solver.problem_mut() = with_p;
    assert_eq!(solver.solve().status, Status::InvalidInput);

    *solver.problem_mut() = base;
    assert!(solver.solve().status.is_solved());
}

/// The runtime itself (not only the host wrapper) rejects data whose
/// sparsity differs from the pattern, short workspaces and short outputs.
#[test]
fn runtime_rejects_mismatched_data_and_short_buffers() {
    use solver_core::conic::{NoObserver, SolutionMut, solve};
    let base = families::by_name("pdg_s").expect("instance");
    let analysis = codegen::socp::analyze(&base).expect("valid structure");
    let pattern = analysis.pattern();
    let dims = analysis.dims();
    let settings = Settings::default();
    let mut work = vec![0.0; dims.workspace_len()];
    let (mut x, mut y, mut z, mut s) = (
        vec![0.0; base.n],
        vec![0.0; base.p],
        vec![0.0; base.m],
        vec![0.0; base.m],
    );
    let mut run = |problem: &SocpProblem, work: &mut [f64], x: &mut [f64]| {
        let mut out = SolutionMut {
            x,
            y: &mut y,
            z: &mut z,
            s: &mut s,
        };
        solve(
            &pattern,
            &problem.as_problem(),
            &settings,
            work,
            &mut out,
            &mut NoObserver,
        )
        .status
    };
    assert!(run(&base, &mut work, &mut x).is_solved());

    // G with one entry moved to another row of the same column.
    let mut moved = base.clone();
    let col = (0..moved.g.ncols)
        .find(|&j| moved.g.colptr[j + 1] - moved.g.colptr[j] == 1)
        .expect("a column of G with one entry");
    let k = moved.g.colptr[col];
    moved.g.rowval[k] = (moved.g.rowval[k] + 1) % moved.g.nrows;
    assert_eq!(run(&moved, &mut work, &mut x), Status::InvalidInput);

    // A missing P.
    let mut no_p = base.clone();
    no_p.p_upper = None;
    assert_eq!(run(&no_p, &mut work, &mut x), Status::InvalidInput);

    // c one entry short.
    let mut short_c = base.clone();
    short_c.c.pop();
    assert_eq!(run(&short_c, &mut work, &mut x), Status::InvalidInput);

    // NaN in h.
    let mut nan_h = base.clone();
    nan_h.h[3] = f64::NAN;
    assert_eq!(run(&nan_h, &mut work, &mut x), Status::InvalidInput);

    // Workspace and output one entry short.
    let short = dims.workspace_len() - 1;
    assert_eq!(run(&base, &mut work[..short], &mut x), Status::InvalidInput);
    let n = base.n;
    assert_eq!(run(&base, &mut work, &mut x[..n - 1]), Status::InvalidInput);

    // And it still solves afterwards.
    assert!(run(&base, &mut work, &mut x).is_solved());
}
