//! Adversarial numerics: badly scaled data (1e-8 to 1e8), nearly infeasible
//! and nearly unbounded programs, rank-deficient and duplicated
//! constraints, second-order cones active at their tip, and SCvx started
//! from a guess that violates every constraint.
//!
//! Each conic case is solved by our solver and by Clarabel at the same
//! settings: the statuses must agree; when both solve, the objectives must
//! agree to [`GAP_TOL`] and our residuals pass at [`RESIDUAL_TOL`]; where
//! the optimum is known in closed form it is checked too. The random
//! families with the same themes live in `conic_proptest.rs`; these are
//! the extreme, hand-built corners.

use codegen::socp::{Csc, SocpProblem};
use host_tests::compare::{self, Comparison};
use host_tests::conic_checks::relative_gap;
use host_tests::reference;
use host_tests::reference::problem::Integrator;
use host_tests::registry::source_path;
use solver_core::conic::Status;
use solver_core::scvx::{self, NoObserver};

/// Relative objective gap to Clarabel and to a known optimum.
const GAP_TOL: f64 = 1e-6;
/// Residuals of a solved answer, relative to the data scale.
const RESIDUAL_TOL: f64 = 1e-6;

/// Solves with both solvers, prints the outcome, checks the agreement and
/// returns the comparison. `expected` is the status both must reach.
fn both(name: &str, problem: &SocpProblem, expected: Status) -> Comparison {
    let c = compare::solve_both(problem).expect("valid structure");
    println!("{name}: {}", c.summary());
    assert_eq!(
        c.theirs.status,
        expected,
        "{name}: Clarabel disagrees with the constructed answer: {}",
        c.summary()
    );
    c.check(GAP_TOL, RESIDUAL_TOL)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    c
}

fn identity(n: usize, scale: f64) -> Vec<(usize, usize, f64)> {
    (0..n).map(|i| (i, i, scale)).collect()
}

/// `[I; -I]` over `n` variables: `lo <= x <= hi` as `G x <= h`.
fn box_rows(n: usize, lo: f64, hi: f64) -> (Vec<(usize, usize, f64)>, Vec<f64>) {
    let mut t = identity(n, 1.0);
    t.extend((0..n).map(|i| (n + i, i, -1.0)));
    let mut h = vec![hi; n];
    h.extend(vec![-lo; n]);
    (t, h)
}

// ---------------------------------------------------------------------------
// Badly scaled data

/// `minimize sum d_i (x_i^2 / 2 - t_i x_i)` over `-1 <= x <= 1` with the
/// curvatures `d_i = 10^(-8 + 2i)`, `i = 0..8`: `x_i = clamp(t_i, -1, 1)`.
#[test]
fn diagonal_qp_with_curvatures_from_1e_minus8_to_1e8() {
    let n = 9;
    let d: Vec<f64> = (0..n).map(|i| 10f64.powi(-8 + 2 * i as i32)).collect();
    let t: Vec<f64> = (0..n).map(|i| [-2.0, 0.5, 3.0][i % 3]).collect();
    let (g, h) = box_rows(n, -1.0, 1.0);
    let problem = SocpProblem {
        n,
        m: 2 * n,
        p: 0,
        l: 2 * n,
        q: vec![],
        p_upper: Some(Csc::from_triplets(
            n,
            n,
            &d.iter()
                .enumerate()
                .map(|(i, &v)| (i, i, v))
                .collect::<Vec<_>>(),
        )),
        c: d.iter().zip(&t).map(|(di, ti)| -di * ti).collect(),
        a: Csc::zeros(0, n),
        b: vec![],
        g: Csc::from_triplets(2 * n, n, &g),
        h,
    };
    let x: Vec<f64> = t.iter().map(|v| v.clamp(-1.0, 1.0)).collect();
    let optimum: f64 = (0..n)
        .map(|i| d[i] * (0.5 * x[i] * x[i] - t[i] * x[i]))
        .sum();
    let c = both("curvatures 1e-8..1e8", &problem, Status::Solved);
    assert!(relative_gap(c.ours.info.objective, optimum) <= GAP_TOL);
    // the stopping tests are relative to the largest data entry (1e8), so
    // component i is determined to about tol_feas * 1e8 / d_i: to 1e-6 for
    // the two largest curvatures, and no better than that elsewhere
    for i in 0..n {
        let bound = (1e-8 * 1e8 / d[i]).max(1e-6);
        if bound < 1.0 {
            assert!(
                (c.ours.x[i] - x[i]).abs() <= bound,
                "x[{i}] = {} instead of {} (bound {bound:e})",
                c.ours.x[i],
                x[i]
            );
        }
    }
}

/// An LP whose rows are multiplied by factors from 1e-8 to 1e8 has the
/// optimum of the unscaled LP: `minimize -x1 - 2 x2 - 3 x3` over
/// `x >= 0`, `x1 + x2 + x3 <= 1`, `x3 <= 0.5`, `x1 - x2 = 0`
/// (optimum `x = (0.25, 0.25, 0.5)`, objective -2.25).
#[test]
fn lp_with_rows_scaled_from_1e_minus8_to_1e8() {
    let rows = |s: [f64; 6]| {
        let mut t = vec![];
        for (i, si) in s.iter().take(3).enumerate() {
            t.push((i, i, -si));
        }
        for j in 0..3 {
            t.push((3, j, s[3]));
        }
        t.push((4, 2, s[4]));
        (t, vec![0.0, 0.0, 0.0, s[3], 0.5 * s[4]], s[5])
    };
    let build = |s: [f64; 6]| {
        let (g, h, a) = rows(s);
        SocpProblem {
            n: 3,
            m: 5,
            p: 1,
            l: 5,
            q: vec![],
            p_upper: None,
            c: vec![-1.0, -2.0, -3.0],
            a: Csc::from_dense(1, 3, &[a, -a, 0.0]),
            b: vec![0.0],
            g: Csc::from_triplets(5, 3, &g),
            h,
        }
    };
    let plain = both("LP unscaled", &build([1.0; 6]), Status::Solved);
    let scaled =
        compare::solve_both(&build([1e-8, 1e8, 1e-4, 1e8, 1e-8, 1e-8])).expect("valid structure");
    println!("LP rows scaled 1e-8..1e8: {}", scaled.summary());
    assert!(relative_gap(plain.ours.info.objective, -2.25) <= GAP_TOL);
    for (xi, ei) in plain.ours.x.iter().zip([0.25, 0.25, 0.5]) {
        assert!((xi - ei).abs() <= 1e-6, "x = {:?}", plain.ours.x);
    }
    // scaled, ours reaches the unscaled optimum (its dual residual is
    // relative to the terms of the dual equation); Clarabel stops Solved
    // 1.3e-4 away
    assert_eq!(
        scaled.ours.info.status,
        Status::Solved,
        "{}",
        scaled.summary()
    );
    assert_eq!(scaled.theirs.status, Status::Solved, "{}", scaled.summary());
    let off = relative_gap(scaled.ours.info.objective, -2.25);
    println!("scaled LP: ours {off:.2e} from the unscaled optimum");
    assert!(off <= GAP_TOL, "{}", scaled.summary());
    for (xi, ei) in scaled.ours.x.iter().zip([0.25, 0.25, 0.5]) {
        assert!((xi - ei).abs() <= 1e-6, "x = {:?}", scaled.ours.x);
    }
    let theirs_off = relative_gap(scaled.theirs.objective, -2.25);
    assert!(theirs_off <= 1e-3, "{}", scaled.summary());
}

/// Columns scaled by 1e-4..1e4 inside one cone (the cost then spans
/// 3e-4..1.2e5): `minimize c'y` over `||y|| <= 1` with `y_i = k_i x_i`
/// has the optimum `-||c||`.
#[test]
fn socp_with_columns_scaled_from_1e_minus4_to_1e4() {
    let k = [1e-4, 1.0, 1e4];
    let cy = [3.0, -4.0, 12.0];
    let mut g = vec![];
    for (i, &ki) in k.iter().enumerate() {
        g.push((i + 1, i, -ki));
    }
    let problem = SocpProblem {
        n: 3,
        m: 4,
        p: 0,
        l: 0,
        q: vec![4],
        p_upper: None,
        c: cy.iter().zip(&k).map(|(c, k)| c * k).collect(),
        a: Csc::zeros(0, 3),
        b: vec![],
        g: Csc::from_triplets(4, 3, &g),
        h: vec![1.0, 0.0, 0.0, 0.0],
    };
    let c = both("SOC columns 1e-4..1e4", &problem, Status::Solved);
    assert!(relative_gap(c.ours.info.objective, -13.0) <= GAP_TOL);
}

/// Data entries of 1e-8 and 1e8 in one row and one cone.
#[test]
fn socp_with_entries_1e_minus8_and_1e8() {
    // minimize x1 + x2 over ||(1e8 x1, 1e-8 x2)|| <= 1e8 (a very flat
    // ellipse: |x1| <= 1, |x2| <= 1e16) and x2 >= -1
    let problem = SocpProblem {
        n: 2,
        m: 4,
        p: 0,
        l: 1,
        q: vec![3],
        p_upper: None,
        c: vec![1.0, 1.0],
        a: Csc::zeros(0, 2),
        b: vec![],
        g: Csc::from_triplets(4, 2, &[(0, 1, -1.0), (2, 0, -1e8), (3, 1, -1e-8)]),
        h: vec![1.0, 1e8, 0.0, 0.0],
    };
    // Clarabel stops with InsufficientProgress here; the answer is checked
    // against the closed form instead: x2 = -1 leaves
    // ||(1e8 x1, -1e-8)|| <= 1e8, so x1 = -sqrt(1 - 1e-32) = -1
    let c = compare::solve_both(&problem).expect("valid structure");
    println!("SOC entries 1e-8 and 1e8: {}", c.summary());
    assert_eq!(c.ours.info.status, Status::Solved, "{}", c.summary());
    c.residuals.check(RESIDUAL_TOL).expect("residuals");
    assert!(relative_gap(c.ours.info.objective, -2.0) <= GAP_TOL);
}

// ---------------------------------------------------------------------------
// Nearly infeasible and nearly unbounded

/// `minimize c'x` over `x >= 0`, `sum x = e`: feasible for `e >= 0` (a
/// single point at `e = 0`), infeasible for `e < 0`.
fn simplex(e: f64) -> SocpProblem {
    let n = 4;
    SocpProblem {
        n,
        m: n,
        p: 1,
        l: n,
        q: vec![],
        p_upper: None,
        c: vec![1.0, 2.0, 3.0, 4.0],
        a: Csc::from_dense(1, n, &[1.0; 4]),
        b: vec![e],
        g: Csc::from_triplets(n, n, &identity(n, -1.0)),
        h: vec![0.0; n],
    }
}

#[test]
fn nearly_infeasible_simplex() {
    for e in [1e-6, 1e-9, 0.0] {
        let c = both(&format!("sum x = {e:e}"), &simplex(e), Status::Solved);
        assert!((c.ours.info.objective - e).abs() <= 1e-8, "{}", c.summary());
    }
    for e in [-1e-3, -1e-5] {
        both(
            &format!("sum x = {e:e}"),
            &simplex(e),
            Status::PrimalInfeasible,
        );
    }
}

/// `(t, x) in Q^3`, `t <= r`, `x1 = 1`: feasible exactly when `r >= 1`.
fn tight_ball(r: f64) -> SocpProblem {
    SocpProblem {
        n: 3,
        m: 4,
        p: 1,
        l: 1,
        q: vec![3],
        p_upper: None,
        c: vec![0.0, 0.0, 1.0],
        a: Csc::from_dense(1, 3, &[0.0, 1.0, 0.0]),
        b: vec![1.0],
        g: Csc::from_triplets(
            4,
            3,
            &[(0, 0, 1.0), (1, 0, -1.0), (2, 1, -1.0), (3, 2, -1.0)],
        ),
        h: vec![r, 0.0, 0.0, 0.0],
    }
}

#[test]
fn nearly_infeasible_cone() {
    // r = 1 + 1e-6: x2 in [-1.4e-3, 1.4e-3], minimum x2 = -sqrt(r^2 - 1)
    let r: f64 = 1.0 + 1e-6;
    let c = both("ball radius 1 + 1e-6", &tight_ball(r), Status::Solved);
    let optimum = -(r * r - 1.0).sqrt();
    assert!(
        (c.ours.info.objective - optimum).abs() <= 1e-6,
        "{} vs {optimum:e}",
        c.summary()
    );
    both(
        "ball radius 1 - 1e-3",
        &tight_ball(1.0 - 1e-3),
        Status::PrimalInfeasible,
    );
}

/// Infeasible by the size of the tolerance: the certificate scaled to
/// `|z| = 1` has `b'y + h'z` of about -1e-8, `tol_infeas_abs` itself.
/// Clarabel certifies both, in 14 and 25 iterations.
#[test]
fn infeasible_at_the_tolerance() {
    both("sum x = -1e-8", &simplex(-1e-8), Status::PrimalInfeasible);
    both(
        "ball radius 1 - 1e-8",
        &tight_ball(1.0 - 1e-8),
        Status::PrimalInfeasible,
    );
}

#[test]
fn nearly_unbounded() {
    // minimize -x over 0 <= x <= 1e6: a far bound
    let far = SocpProblem {
        n: 1,
        m: 2,
        p: 0,
        l: 2,
        q: vec![],
        p_upper: None,
        c: vec![-1.0],
        a: Csc::zeros(0, 1),
        b: vec![],
        g: Csc::from_dense(2, 1, &[1.0, -1.0]),
        h: vec![1e6, 0.0],
    };
    let c = both("far bound 1e6", &far, Status::Solved);
    assert!(relative_gap(c.ours.info.objective, -1e6) <= GAP_TOL);
    // minimize 1e-6 x^2 / 2 - x over x >= 0: x = 1e6, objective -5e5
    let flat = SocpProblem {
        n: 1,
        m: 1,
        p: 0,
        l: 1,
        q: vec![],
        p_upper: Some(Csc::from_dense(1, 1, &[1e-6])),
        c: vec![-1.0],
        a: Csc::zeros(0, 1),
        b: vec![],
        g: Csc::from_dense(1, 1, &[-1.0]),
        h: vec![0.0],
    };
    let c = both("curvature 1e-6", &flat, Status::Solved);
    assert!(relative_gap(c.ours.info.objective, -5e5) <= GAP_TOL);
    // minimize -1e-6 x1 + x2 over x >= 0: unbounded along x1 with a tiny
    // slope
    let tiny = SocpProblem {
        n: 2,
        m: 2,
        p: 0,
        l: 2,
        q: vec![],
        p_upper: None,
        c: vec![-1e-6, 1.0],
        a: Csc::zeros(0, 2),
        b: vec![],
        g: Csc::from_triplets(2, 2, &identity(2, -1.0)),
        h: vec![0.0, 0.0],
    };
    both("slope -1e-6", &tiny, Status::DualInfeasible);
}

// ---------------------------------------------------------------------------
// Rank-deficient and duplicated constraints

/// `minimize ||x||^2 / 2 + c'x` with equalities `a, a, 2a, a + b, b`
/// (rank 2) and the right-hand side `beta`.
fn rank_deficient(beta: [f64; 5]) -> SocpProblem {
    let a = [1.0, 1.0, 0.0, 0.0];
    let b = [0.0, 1.0, -1.0, 2.0];
    let mut rows = vec![];
    rows.extend(a);
    rows.extend(a);
    rows.extend(a.map(|v| 2.0 * v));
    rows.extend(a.iter().zip(&b).map(|(x, y)| x + y));
    rows.extend(b);
    let (g, h) = box_rows(4, -10.0, 10.0);
    SocpProblem {
        n: 4,
        m: 8,
        p: 5,
        l: 8,
        q: vec![],
        p_upper: Some(Csc::from_triplets(4, 4, &identity(4, 1.0))),
        c: vec![1.0, -1.0, 0.5, 0.0],
        a: Csc::from_dense(5, 4, &rows),
        b: beta.to_vec(),
        g: Csc::from_triplets(8, 4, &g),
        h,
    }
}

#[test]
fn rank_deficient_equalities() {
    // a'x = 1, b'x = 2: consistent
    both(
        "equalities of rank 2 in 5 rows",
        &rank_deficient([1.0, 1.0, 2.0, 3.0, 2.0]),
        Status::Solved,
    );
    // a'x = 1 and a'x = 1.5: inconsistent copies
    both(
        "inconsistent copies",
        &rank_deficient([1.0, 1.5, 2.0, 3.0, 2.0]),
        Status::PrimalInfeasible,
    );
}

#[test]
fn duplicated_constraints() {
    // minimize ||x - (2, 2)||^2 / 2 with x <= 1 written five times and
    // ||x|| <= 1.2 written three times: x = (0.6 sqrt 2)(1, 1)
    let n = 2;
    let mut g = vec![];
    let mut h = vec![];
    for k in 0..5 {
        for i in 0..n {
            g.push((k * n + i, i, 1.0));
            h.push(1.0);
        }
    }
    let l = h.len();
    for k in 0..3 {
        let r = l + 3 * k;
        g.push((r + 1, 0, -1.0));
        g.push((r + 2, 1, -1.0));
        h.extend([1.2, 0.0, 0.0]);
    }
    let problem = SocpProblem {
        n,
        m: h.len(),
        p: 2,
        l,
        q: vec![3; 3],
        p_upper: Some(Csc::from_triplets(n, n, &identity(n, 1.0))),
        c: vec![-2.0, -2.0],
        a: Csc::from_dense(2, 2, &[1.0, -1.0, 1.0, -1.0]),
        b: vec![0.0, 0.0],
        g: Csc::from_triplets(h.len(), n, &g),
        h,
    };
    let c = both("duplicated rows and cones", &problem, Status::Solved);
    let x = 1.2 / 2f64.sqrt();
    let optimum = 2.0 * (0.5 * x * x - 2.0 * x);
    assert!(relative_gap(c.ours.info.objective, optimum) <= GAP_TOL);
    assert!((c.ours.x[0] - x).abs() <= 1e-6 && (c.ours.x[1] - x).abs() <= 1e-6);
}

// ---------------------------------------------------------------------------
// Cones active at the tip

#[test]
fn cone_tip_forced_by_equalities() {
    // minimize t over (t, x) in Q^3 with x = 0: s = 0, the tip
    let problem = SocpProblem {
        n: 3,
        m: 3,
        p: 2,
        l: 0,
        q: vec![3],
        p_upper: None,
        c: vec![1.0, 0.0, 0.0],
        a: Csc::from_triplets(2, 3, &[(0, 1, 1.0), (1, 2, 1.0)]),
        b: vec![0.0, 0.0],
        g: Csc::from_triplets(3, 3, &identity(3, -1.0)),
        h: vec![0.0; 3],
    };
    let c = both("tip by equalities", &problem, Status::Solved);
    assert!(c.ours.info.objective.abs() <= 1e-7, "{}", c.summary());
}

#[test]
fn cone_tip_optimal_with_interior_dual() {
    // minimize t + c'x over ||x|| <= t with ||c|| < 1: the tip, with the
    // multiplier (1, -c) inside the dual cone
    let problem = SocpProblem {
        n: 3,
        m: 4,
        p: 0,
        l: 1,
        q: vec![3],
        p_upper: None,
        c: vec![1.0, 0.3, -0.4],
        a: Csc::zeros(0, 3),
        b: vec![],
        // t <= 10 keeps the box bounded
        g: Csc::from_triplets(
            4,
            3,
            &[(0, 0, 1.0), (1, 0, -1.0), (2, 1, -1.0), (3, 2, -1.0)],
        ),
        h: vec![10.0, 0.0, 0.0, 0.0],
    };
    let c = both("tip with interior dual", &problem, Status::Solved);
    assert!(c.ours.info.objective.abs() <= 1e-7, "{}", c.summary());
    assert!(
        c.ours.x.iter().all(|v| v.abs() <= 1e-6),
        "x = {:?}",
        c.ours.x
    );
}

#[test]
fn cone_tip_is_the_only_feasible_point() {
    // ||x - a|| <= 0: x = a, the only feasible point, at the tip
    let a = [0.5, -2.0, 3.0];
    let mut g = vec![];
    for i in 0..3 {
        g.push((i + 1, i, -1.0));
    }
    let mut h = vec![0.0];
    h.extend(a.map(|v| -v));
    let problem = SocpProblem {
        n: 3,
        m: 4,
        p: 0,
        l: 0,
        q: vec![4],
        p_upper: None,
        c: vec![1.0, 1.0, 1.0],
        a: Csc::zeros(0, 3),
        b: vec![],
        g: Csc::from_triplets(4, 3, &g),
        h,
    };
    let c = compare::solve_both(&problem).expect("valid structure");
    println!("tip as the only point: {}", c.summary());
    // a feasible set of one point has no interior: both solvers may stop
    // short of Solved; ours must agree with Clarabel's status, and a solved
    // answer must be the point
    assert_eq!(c.ours.info.status, c.theirs.status, "{}", c.summary());
    if c.ours.info.status.is_solved() {
        assert!(
            (c.ours.info.objective - 1.5).abs() <= 1e-4,
            "{}",
            c.summary()
        );
    }
}

// ---------------------------------------------------------------------------
// SCvx from a guess that violates every constraint

/// How far outside its bounds a guess starts.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Offset {
    /// Every state 1e3 beyond its upper bound or 1e3 below it, on
    /// alternating sides (node plus component even: above), controls 1e2
    /// below their lower bounds, dilation 1e3.
    Absurd,
    /// Every state twice as far from its center as its bounds (the center
    /// plus or minus twice the scale of the solver's variable scaling, on
    /// the same alternating sides), controls twice as far below the center,
    /// dilation twice its upper bound.
    Twice,
}

/// State `i` of node `k` of a guess `offset` outside the bounds.
fn outside_state(offset: Offset, lo: Option<f64>, hi: Option<f64>, k: usize, i: usize) -> f64 {
    let sign = if (k + i).is_multiple_of(2) { 1.0 } else { -1.0 };
    match offset {
        Offset::Absurd => hi.unwrap_or(0.0) + sign * 1e3,
        Offset::Twice => {
            let (scale, center) = reference::solver::scale_of(lo, hi);
            center + sign * 2.0 * scale
        }
    }
}

/// A control of a guess `offset` outside (below) its bounds.
fn outside_control(offset: Offset, lo: Option<f64>, hi: Option<f64>) -> f64 {
    match offset {
        Offset::Absurd => lo.unwrap_or(0.0) - 1e2,
        Offset::Twice => {
            let (scale, center) = reference::solver::scale_of(lo, hi);
            center - 2.0 * scale
        }
    }
}

/// States, controls and final time of crate `$krate`'s guess `$offset`
/// outside its bounds.
macro_rules! guess {
    ($krate:ident, $offset:expr) => {{
        use $krate::model;
        let offset: Offset = $offset;
        let mut x = [[0.0; model::NX]; model::NODES];
        let mut u = [[0.0; model::NU]; model::NODES];
        for (k, row) in x.iter_mut().enumerate() {
            for (i, v) in row.iter_mut().enumerate() {
                *v = outside_state(offset, model::STATE_LOWER[i], model::STATE_UPPER[i], k, i);
            }
        }
        for row in u.iter_mut() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = outside_control(offset, model::CONTROL_LOWER[j], model::CONTROL_UPPER[j]);
            }
        }
        let tf = match offset {
            Offset::Absurd => 1e3,
            Offset::Twice => 2.0 * model::DILATION_BOUNDS.1,
        };
        (x, u, tf)
    }};
}

/// Solves a generated SCvx problem from its own guess, and from a guess
/// that violates every bound ([`Offset`]) with both the generated solver
/// and the independent reference solver (`host_tests::reference`, Clarabel
/// subproblems, same description, the crate's RK4 discretization with its
/// substeps, as in the lockstep suite's independent runs: the adaptive
/// integrator linearizes a trajectory this far out differently, so its
/// loop solves another sequence of subproblems). From the guess both must
/// end with the same status; when both return an iterate (converged or at
/// the iteration limit), at the same final time to `tol` (relative), and a
/// converged one also at the cold start's. Returns (cold start, from the
/// guess, reference from the guess).
macro_rules! from_guess {
    ($krate:ident, $offset:expr, $tol:expr) => {{
        use $krate::{model, solver};
        let name = stringify!($krate);
        let offset: Offset = $offset;
        let tol: f64 = $tol;
        let mut cold = Box::new(solver::Solver::new());
        let r0 = cold.solve(&mut NoObserver);
        assert_eq!(r0.status, scvx::Status::Converged);
        let (x, u, tf) = guess!($krate, offset);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let r = s.solve(&mut NoObserver);
        let mut pb = reference::Problem::from_file(&source_path(name)).expect("problem file");
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        let start = reference::Trajectory {
            x: x.iter().flatten().copied().collect(),
            u: u.iter().flatten().copied().collect(),
            s: vec![tf; model::NODES - 1],
        };
        let rr = reference::solve(&pb, Some(start));
        println!(
            "{name}: own guess {:?} in {} it, tf {:.9}; {offset:?} guess {:?} in {} it, tf {:.9}; \
             reference from that guess {:?} in {} it, tf {:.9}",
            r0.status,
            r0.iterations,
            r0.final_time,
            r.status,
            r.iterations,
            r.final_time,
            rr.status,
            rr.iterations,
            rr.final_time
        );
        assert_eq!(
            r.status.as_str(),
            rr.status.as_str(),
            "{name}: status differs from the reference"
        );
        let mut against = vec![];
        if matches!(
            r.status,
            scvx::Status::Converged | scvx::Status::IterationLimit
        ) {
            against.push(("reference", rr.final_time));
        }
        if r.status == scvx::Status::Converged {
            against.push(("cold start", r0.final_time));
        }
        for (what, tf) in against {
            let gap = (r.final_time - tf).abs() / tf;
            assert!(
                gap <= tol,
                "{name}: final time {} vs the {what}'s {tf}",
                r.final_time
            );
        }
        (r0, r, rr)
    }};
}

/// [`from_guess!`] from the absurd guess; returns (cold start, from the
/// guess).
macro_rules! absurd_guess {
    ($krate:ident, $tol:expr) => {{
        let (r0, r, _) = from_guess!($krate, Offset::Absurd, $tol);
        (r0, r)
    }};
}

/// Runs `f` on a thread with room for the larger solvers (built on the
/// stack before they are boxed).
fn big_stack(f: impl FnOnce() + Send + 'static) {
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .expect("spawn");
    if let Err(e) = worker.join() {
        std::panic::resume_unwind(e);
    }
}

#[test]
fn scvx_absurd_guess_brachistochrone() {
    big_stack(|| {
        let (_, r) = absurd_guess!(brachistochrone, 1e-4);
        assert_eq!(r.status, scvx::Status::Converged);
    });
}

#[test]
fn scvx_absurd_guess_dubins_car() {
    big_stack(|| {
        let (_, r) = absurd_guess!(dubins_car, 1e-4);
        assert_eq!(r.status, scvx::Status::Converged);
    });
}

/// From this guess the first subproblem of the parking problem has no
/// feasible point: both solvers certify it (`SubproblemFailure
/// (PrimalInfeasible)` after one iteration), a property of the
/// subproblem's exact constraints, not of either conic solver.
#[test]
fn scvx_absurd_guess_parking() {
    big_stack(|| {
        absurd_guess!(parking, 1e-4);
    });
}

/// As for parking: both solvers find the first subproblem infeasible.
#[test]
fn scvx_absurd_guess_target_tracking() {
    big_stack(|| {
        absurd_guess!(target_tracking, 1e-4);
    });
}

/// The reference started from the generated solver's first iterate (the
/// absurd guess after one step) converges to the generated solver's final
/// time.
#[test]
fn scvx_absurd_guess_obstacle_avoidance_after_the_first_step() {
    use host_tests::reference::lockstep::Capture;
    big_stack(|| {
        use obstacle_avoidance::solver;
        let (x, u, tf) = guess!(obstacle_avoidance, Offset::Absurd);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let mut cap = Capture::default();
        let r = s.solve(&mut cap);
        assert_eq!(r.status, scvx::Status::Converged);
        let mut pb = reference::Problem::from_file(&source_path("obstacle_avoidance"))
            .expect("problem file");
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        let rr = reference::solve(&pb, Some(cap.snapshots[1].reference.clone()));
        println!(
            "generated {:?} in {} it, tf {:.9}; reference from its first iterate {:?} in {} it, tf {:.9}",
            r.status, r.iterations, r.final_time, rr.status, rr.iterations, rr.final_time
        );
        assert_eq!(rr.status, reference::Status::Converged);
        let gap = (rr.final_time - r.final_time).abs() / r.final_time;
        assert!(gap <= 1e-3, "{} vs {}", rr.final_time, r.final_time);
    });
}

/// From the absurd guess the generated obstacle-avoidance solver converges
/// (28 iterations, tf 3.994, a local solution 3.3x the cold start's 1.200)
/// to a flight that holds: through the description's interpreted dynamics
/// its nodes follow from each other (scaled defect 2.8e-5 by the adaptive
/// integrator at relative tolerance 1e-10, within the solver's defect
/// tolerance 1e-4), and its controls propagated with 4000 RK4 steps per
/// interval (not the crate's 40) stay out of the keep-out zones and inside
/// the boxes between the nodes and end at the final position.
#[test]
fn scvx_absurd_guess_obstacle_avoidance_flies() {
    big_stack(|| {
        use obstacle_avoidance::{model, solver};
        let (x, u, tf) = guess!(obstacle_avoidance, Offset::Absurd);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let r = s.solve(&mut NoObserver);
        assert_eq!(r.status, scvx::Status::Converged, "{r:?}");
        let pb = reference::Problem::from_file(&source_path("obstacle_avoidance"))
            .expect("problem file");
        let p = s.params;
        let zones = |x: &[f64]| {
            (0..3)
                .map(|z| {
                    let d: Vec<f64> = (0..3).map(|i| x[i] - p.centers[z][i]).collect();
                    let mut q = 0.0;
                    for i in 0..3 {
                        for j in 0..3 {
                            q += d[i] * p.shapes[z][i][j] * d[j];
                        }
                    }
                    1.0 - q
                })
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let user = pb.ctcs.iter().copied().min().unwrap_or(pb.nx);
        let prop = host_tests::scvx_check::propagate_with_ctcs(
            &host_tests::scvx_check::Trajectory {
                nx: pb.nx,
                nu: pb.nu,
                x: s.states(),
                u: s.controls(),
                s: s.dilations(),
                foh: s.settings.hold == scvx::Hold::Foh,
            },
            4000,
            &pb.ctcs,
            |x, u, sd, f| f.copy_from_slice(&pb.f(x, u, sd)),
            |x, u| {
                let xs = host_tests::scvx_check::box_violation(
                    x,
                    &pb.state_lower,
                    &pb.state_upper,
                    0..user,
                );
                let us = host_tests::scvx_check::box_violation(
                    u,
                    &pb.control_lower,
                    &pb.control_upper,
                    0..pb.nu,
                );
                zones(x).max(xs).max(us)
            },
        );
        // the nodal defects, scaled as the solver scales its variables,
        // through the adaptive integrator (relative tolerance 1e-10)
        let traj = reference::Trajectory {
            x: s.states().to_vec(),
            u: s.controls().to_vec(),
            s: s.dilations().to_vec(),
        };
        let lin = reference::solver::linearize(&pb, &traj).expect("integration");
        let inf = reference::solver::infeasibility(&pb, &lin, &traj);
        println!("from the absurd guess: {r:?}; propagated {prop:?}; adaptive {inf:?}");
        let sc = reference::solver::Scaling::of(&pb);
        let tol = pb.settings.tol_defect;
        assert!(inf.defect_max <= tol, "{inf:?}");
        // absolute, over states whose scales reach 200: the scaled test is
        // the one above (measured 5.6e-4 absolute)
        assert!(prop.max_defect <= 1e-3, "{prop:?}");
        let eps = s.settings.ctcs_tolerance;
        assert!(prop.max_ctcs_increment < 3.0 * eps, "{prop:?}");
        assert!(prop.max_path_violation <= 1e-3, "{prop:?}");
        let last = (model::NODES - 1) * model::NX;
        for i in 0..model::NX {
            if let Some(v) = model::INITIAL_STATE[i] {
                assert!((s.states()[i] - v).abs() <= 1e-6, "x0[{i}]");
            }
            if let Some(v) = model::FINAL_STATE[i] {
                assert!((s.states()[last + i] - v).abs() <= 1e-6, "xN[{i}]");
                let e = (prop.final_state[i] - v).abs() / sc.x[i].0;
                assert!(e <= tol, "propagated xN[{i}] {e:.3e} scaled");
            }
        }
        assert!((1.2 - 1e-9..=4.0 + 1e-9).contains(&r.final_time), "{r:?}");
    });
}

/// From twice outside every bound neither solver converges within its 200
/// iterations. Both first subproblems carry virtual controls of 3e6 with
/// `|b|` up to 1e7; the generated conic solver solves its own (after the
/// recovery with scaled right-hand sides, 200 + 19 iterations) to the
/// 1e-8 gap, as Clarabel does the reference's, but at that gap the step
/// is fixed only to about 0.2 in scaled units (measured 0.17 apart; the
/// virtual controls, which enter the cost linearly, 7e4 apart), so the two
/// paths separate at the first step and reach the limit at other final
/// times (measured 2.1039 and 2.3227). The reference started from the
/// generated solver's first iterate, with one iteration fewer, returns its
/// final time (measured 2.103926 and 2.103870, 2.6e-5 apart).
#[test]
fn scvx_twice_outside_obstacle_avoidance() {
    use host_tests::reference::lockstep::Capture;
    big_stack(|| {
        use obstacle_avoidance::solver;
        let (x, u, tf) = guess!(obstacle_avoidance, Offset::Twice);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let mut cap = Capture::default();
        let r = s.solve(&mut cap);
        assert_eq!(r.status, scvx::Status::IterationLimit);
        let mut pb = reference::Problem::from_file(&source_path("obstacle_avoidance"))
            .expect("problem file");
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        let start = reference::Trajectory {
            x: x.iter().flatten().copied().collect(),
            u: u.iter().flatten().copied().collect(),
            s: vec![tf; obstacle_avoidance::model::NODES - 1],
        };
        let from_guess = reference::solve(&pb, Some(start));
        assert_eq!(from_guess.status, reference::Status::IterationLimit);
        pb.settings.max_iterations -= 1;
        let rr = reference::solve(&pb, Some(cap.snapshots[1].reference.clone()));
        println!(
            "generated {:?} in {} it, tf {:.9}; reference from the guess {:?} in {} it, tf {:.9}; \
             from the generated first iterate {:?} in {} it, tf {:.9}",
            r.status,
            r.iterations,
            r.final_time,
            from_guess.status,
            from_guess.iterations,
            from_guess.final_time,
            rr.status,
            rr.iterations,
            rr.final_time
        );
        assert_eq!(rr.status, reference::Status::IterationLimit);
        let gap = (rr.final_time - r.final_time).abs() / r.final_time;
        assert!(gap <= 1e-3, "{} vs {}", rr.final_time, r.final_time);
    });
}

/// From the absurd guess three_link_arm's path is chaotic: its first step
/// is 4e7, and a change of 1e-9 in an early subproblem solution (the bound
/// rows eliminated from the KKT system or kept: 5e-9 apart after four
/// iterations) decides where it ends. The generated solver (rows
/// eliminated) ends at its iteration limit in a locally infeasible point:
/// the final node's joints at their limits, the `reach` buffer about 2.2
/// (tolerance 1e-4) while the step falls below 1e-7. The independent
/// reference (with the crate's RK4 discretization) started from that point
/// cannot leave it either: it ends at its iteration limit with the buffer
/// where it was. (With every row kept the generated solver converges in 51
/// iterations, the reference from the absurd guess in 58, tf fixed at 3;
/// with the adaptive integrator the reference reaches its limit from the
/// absurd guess: there the RK4 linearization, `|A|` up to 4e52, is nowhere
/// near the exact flow's.)
#[test]
fn scvx_absurd_guess_three_link_arm_ends_where_the_reference_is_stuck() {
    #[derive(Default)]
    struct Last(f64);
    impl scvx::Observer<f64> for Last {
        fn on_iteration(&mut self, r: &scvx::IterationRecord<f64>) {
            self.0 = r.virtual_buffer;
        }
    }
    big_stack(|| {
        use three_link_arm::{model, solver};
        let (x, u, tf) = guess!(three_link_arm, Offset::Absurd);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let mut last = Last::default();
        let r = s.solve(&mut last);
        let mut pb =
            reference::Problem::from_file(&source_path("three_link_arm")).expect("problem file");
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        let start = reference::Trajectory {
            x: s.states().to_vec(),
            u: s.controls().to_vec(),
            s: s.dilations().to_vec(),
        };
        assert_eq!(start.s.len(), model::NODES - 1);
        let rr = reference::solve(&pb, Some(start));
        let rb = rr.records.last().map_or(0.0, |l| l.virtual_buffer);
        println!(
            "generated {:?} in {} it, buffer {:.4}, violation {:.3e}; reference from its end \
             {:?} in {} it, buffer {rb:.4}",
            r.status, r.iterations, last.0, r.max_violation, rr.status, rr.iterations
        );
        assert_eq!(r.status, scvx::Status::IterationLimit);
        assert!(last.0 > 1.0, "generated buffer {}", last.0);
        assert_eq!(rr.status, reference::Status::IterationLimit);
        assert!((rb - last.0).abs() <= 1e-3 * last.0, "{rb} vs {}", last.0);
    });
}

/// Both converge (31 and 33 iterations) from twice outside every bound.
#[test]
fn scvx_twice_outside_three_link_arm() {
    big_stack(|| {
        let (_, r, _) = from_guess!(three_link_arm, Offset::Twice, 1e-3);
        assert_eq!(r.status, scvx::Status::Converged);
    });
}

/// The first subproblem about the absurd guess of obstacle avoidance (see
/// [`scvx_absurd_guess_obstacle_avoidance`]) is feasible: the generated
/// solver's first step, placed in the reference's columns with the virtual
/// control of every dynamics row set to what the row leaves over,
/// satisfies the reference's subproblem (equalities to 1.1e-15 of `|b|`, no
/// inequality violated). Clarabel at the tight and at the default
/// tolerances reports it `PrimalInfeasible` after 3 and 2 iterations with
/// certificates that do not hold on the data (`max|A'y| / max|y|` 6.7e-4
/// and 2.9e-2 where its own test asks for 1e-8 `|b'y|`, 7.3e-5 and 4.0e-5);
/// without equilibration, the reference's retry, it solves it in 24
/// iterations to the generated step's objective (2.48485038e8, 3e-9
/// apart: the generated conic solver's recovery, see
/// `conic_obstacle_subproblem.rs`).
#[test]
fn absurd_guess_obstacle_avoidance_first_subproblem_is_feasible() {
    use clarabel::solver::{DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
    use host_tests::reference::lockstep::Capture;
    use host_tests::reference::solver::{self as rs, Columns, Scaling};
    big_stack(|| {
        use obstacle_avoidance::solver;
        let (x, u, tf) = guess!(obstacle_avoidance, Offset::Absurd);
        let mut s = Box::new(solver::Solver::new());
        s.set_guess(&x, &u, tf);
        let mut cap = Capture::default();
        s.solve(&mut cap);
        assert!(cap.snapshots.len() > 1);
        let mut pb = reference::Problem::from_file(&source_path("obstacle_avoidance"))
            .expect("problem file");
        pb.settings.integrator = Integrator::Rk4 {
            substeps: pb.settings.substeps,
        };
        // the generated solver's own reference (its dilations clamped)
        let start = cap.snapshots[0].reference.clone();
        let lin = rs::linearize(&pb, &start).expect("integration");
        let sub = rs::assemble(
            &pb,
            &lin,
            &start,
            cap.snapshots[0].weight,
            cap.snapshots[0].cost_weight,
        );
        let inf = |v: &[f64]| v.iter().fold(0.0f64, |a, e| a.max(e.abs()));
        let bmax = inf(&sub.b);
        println!(
            "first subproblem: n {}, {} rows, max |A| {:.3e}, max |b| {bmax:.3e}",
            sub.q.len(),
            sub.b.len(),
            inf(&sub.a.nzval)
        );
        // the generated step in the reference's columns
        let next = &cap.snapshots[1].reference;
        let (sc, cols) = (Scaling::of(&pb), Columns::of(&pb));
        let (nx, nu, nn) = (pb.nx, pb.nu, pb.nodes);
        let mut z = vec![0.0; sub.q.len()];
        for k in 0..nn {
            for i in 0..nx {
                z[cols.x(k, i)] = (next.x[k * nx + i] - sc.x[i].1) / sc.x[i].0;
            }
            for j in 0..nu {
                z[cols.u(k, j)] = (next.u[k * nu + j] - sc.u[j].1) / sc.u[j].0;
            }
        }
        for k in 0..nn - 1 {
            z[cols.s(k)] = (next.s[k] - sc.s.1) / sc.s.0;
        }
        let times = |z: &[f64]| {
            let a = &sub.a;
            let mut az = vec![0.0; sub.b.len()];
            for (c, zc) in z.iter().enumerate() {
                for t in a.colptr[c]..a.colptr[c + 1] {
                    az[a.rowval[t]] += a.nzval[t] * zc;
                }
            }
            az
        };
        // the dynamics rows come first, interval by interval: row
        // `k nx + i` holds `- nu+ + nu-` of state i
        let az = times(&z);
        for k in 0..nn - 1 {
            for i in 0..nx {
                let left = sub.b[k * nx + i] - az[k * nx + i];
                z[cols.v(k, i, true)] = left.max(0.0);
                z[cols.v(k, i, false)] = (-left).max(0.0);
            }
        }
        let az = times(&z);
        let slack: Vec<f64> = sub.b.iter().zip(&az).map(|(b, a)| b - a).collect();
        let (mut eq, mut ineq, mut row) = (0.0f64, 0.0f64, 0);
        for cone in &sub.cones {
            match *cone {
                SupportedConeT::ZeroConeT(k) => {
                    eq = eq.max(inf(&slack[row..row + k]));
                    row += k;
                }
                SupportedConeT::NonnegativeConeT(k) => {
                    let worst = slack[row..row + k].iter().fold(0.0f64, |a, e| a.max(-e));
                    ineq = ineq.max(worst);
                    row += k;
                }
                SupportedConeT::SecondOrderConeT(k) => {
                    let t = slack[row + 1..row + k]
                        .iter()
                        .map(|v| v * v)
                        .sum::<f64>()
                        .sqrt();
                    ineq = ineq.max(t - slack[row]);
                    row += k;
                }
                _ => unreachable!("the subproblem has no other cones"),
            }
        }
        println!("generated step: equality residual {eq:.3e}, inequality violation {ineq:.3e}");
        assert!(eq <= 1e-14 * bmax, "equality residual {eq:.3e}");
        assert!(ineq <= 1e-9, "inequality violation {ineq:.3e}");
        let obj: f64 = (0..z.len())
            .map(|c| 0.5 * sub.p.nzval[c] * z[c] * z[c] + sub.q[c] * z[c])
            .sum();
        println!("generated step objective {obj:.9e}");
        let variants = [
            ("tight", rs::clarabel_settings()),
            ("default", rs::clarabel_fallback()),
            ("unequilibrated", rs::clarabel_unequilibrated()),
        ];
        let mut status = vec![];
        for (what, st) in variants {
            let mut c = DefaultSolver::new(&sub.p, &sub.q, &sub.a, &sub.b, &sub.cones, st)
                .expect("valid data");
            c.solve();
            let y = &c.solution.z;
            let a = &sub.a;
            let aty: Vec<f64> = (0..a.n)
                .map(|c| {
                    (a.colptr[c]..a.colptr[c + 1])
                        .map(|t| a.nzval[t] * y[a.rowval[t]])
                        .sum()
                })
                .collect();
            let by: f64 = sub.b.iter().zip(y).map(|(b, y)| b * y).sum();
            let zaty: f64 = z.iter().zip(&aty).map(|(a, b)| a * b).sum();
            println!(
                "Clarabel {what}: {:?} in {} iterations, objective {:.9e}; |A'z| {:.3e}, |z| {:.3e}, b'z {by:.3e}, step'A'z {zaty:.3e}",
                c.solution.status,
                c.solution.iterations,
                c.solution.obj_val,
                inf(&aty),
                inf(y)
            );
            status.push((
                c.solution.status,
                rs::certifies_infeasibility(&sub, y),
                c.solution.obj_val,
            ));
        }
        // the reference's first two attempts report infeasibility that does
        // not hold on the data; its retry without equilibration solves it,
        // below the generated step's objective
        for &(st, certified, _) in &status[..2] {
            assert_eq!(st, SolverStatus::PrimalInfeasible);
            assert!(!certified);
        }
        assert_eq!(status[2].0, SolverStatus::Solved);
        assert!(status[2].2 <= obj, "{} vs {obj}", status[2].2);
    });
}

// ---------------------------------------------------------------------------
// Known weaknesses (solver-core), kept as failing tests

/// `minimize -x` over `0 <= x <= 1e10`: either the optimum -1e10 to the
/// tolerance or a status that is not a solution (with the dual residual
/// relative to |x| this ended `Solved` 1.9e-4 away; now, like Clarabel, it
/// reaches the iteration limit).
#[test]
fn far_bound_1e10_is_not_solved_wrongly() {
    let far = SocpProblem {
        n: 1,
        m: 2,
        p: 0,
        l: 2,
        q: vec![],
        p_upper: None,
        c: vec![-1.0],
        a: Csc::zeros(0, 1),
        b: vec![],
        g: Csc::from_dense(2, 1, &[1.0, -1.0]),
        h: vec![1e10, 0.0],
    };
    let c = compare::solve_both(&far).expect("valid structure");
    println!("far bound 1e10: {}", c.summary());
    assert!(
        !c.ours.info.status.is_solved() || relative_gap(c.ours.info.objective, -1e10) <= 1e-6,
        "{:?} {:.2e} from the optimum: {}",
        c.ours.info.status,
        relative_gap(c.ours.info.objective, -1e10),
        c.summary()
    );
}

/// Both converge from the absurd guess, to different local solutions: the
/// generated solver in 28 iterations to tf 3.994, the reference in 39 to
/// tf 3.865 (the cold start's optimum is 1.200). The two part at the first
/// step. Its subproblem (|A| up to 1.7e7, |b| up to 4.6e7, discretizations
/// equal to 3e-16) is feasible, and both solve it to the 1e-8 gap
/// ([`absurd_guess_obstacle_avoidance_first_subproblem_is_feasible`]; the
/// generated conic solver after its recovery, objectives 3e-9 apart), but
/// with an objective of 2.5e8 that gap fixes the step only to about 1 in
/// scaled units (trust-region weight 2): measured 0.023 apart in states,
/// controls and dilations, 1.5e5 in the virtual controls, which enter the
/// cost linearly; Clarabel's own answers at the gaps 1e-8 and 1e-10 differ
/// by up to 15. From the generated solver's first step the reference follows it
/// to the same solution
/// ([`scvx_absurd_guess_obstacle_avoidance_after_the_first_step`]).
#[test]
#[ignore = "both converge from the absurd guess but to different local solutions (generated: 28 \
            iterations, tf 3.994; reference: 39, tf 3.865): both solve the first subproblem to \
            the 1e-8 gap, which fixes its step only to about 1 in scaled units (0.023 apart)"]
fn scvx_absurd_guess_obstacle_avoidance() {
    big_stack(|| {
        absurd_guess!(obstacle_avoidance, 1e-3);
    });
}
