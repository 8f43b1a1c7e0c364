//! Property tests: random feasible QPs, SOCPs and LPs with a known optimum
//! (built around a chosen primal-dual solution, see
//! `host_tests::families::random`), solved by our solver and by Clarabel.
//!
//! Six problem classes (QP, SOCP with cones of size 1 to 50, LP,
//! rank-deficient equalities, rows and columns scaled by 1e-4..1e4, larger
//! sparse problems) are each checked at two levels:
//!
//! * `strict_*`: cones of every size from 1; we must reach `Solved`
//!   whenever Clarabel does, with a relative objective gap of at most 1e-6
//!   to Clarabel and to the known optimum, and residuals within 1e-6 of the
//!   data scale;
//! * `*_agrees_with_clarabel`: cones of size 2 and more; an `AlmostSolved`
//!   answer is accepted with the reduced tolerances (gap and residuals
//!   1e-3), everything else as in the strict level.
//!
//! Runs are reproducible (fixed proptest seed; `PROPTEST_RNG_SEED` picks
//! another).

use host_tests::compare;
use host_tests::conic_checks::relative_gap;
use host_tests::families::random::{RandomSpec, feasible};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use solver_core::conic::Status;

/// Relative objective gap of a `Solved` answer, to Clarabel and to the
/// known optimum.
const GAP_TOL: f64 = 1e-6;
/// Residual tolerance of a `Solved` answer, relative to the data scale.
const RESIDUAL_TOL: f64 = 1e-6;
/// Gap and residual tolerance of an `AlmostSolved` answer.
const ALMOST_TOL: f64 = 1e-3;

/// Runs every check on one random problem. We must solve it, match the
/// known optimum and pass the residual checks; when Clarabel solves it, its
/// objective must match the known optimum and ours. A problem Clarabel
/// fails on is still checked against the known optimum. `strict` demands
/// `Solved` whenever Clarabel reaches it.
fn check(spec: &RandomSpec, strict: bool) -> Result<(), TestCaseError> {
    let known = feasible(spec);
    let c = compare::solve_both(&known.problem).map_err(TestCaseError::fail)?;
    let context = || {
        format!(
            "{} (known optimum {:.12e})\nspec: {spec:?}",
            c.summary(),
            known.objective
        )
    };
    let ours = c.ours.info.status;
    prop_assert!(ours.is_solved(), "we did not solve: {}", context());
    let tol = |full: f64| {
        if ours == Status::Solved {
            full
        } else {
            ALMOST_TOL
        }
    };
    if let Err(e) = c.residuals.check(tol(RESIDUAL_TOL)) {
        return Err(TestCaseError::fail(format!(
            "residuals: {e}; {}",
            context()
        )));
    }
    let our_gap = relative_gap(c.ours.info.objective, known.objective);
    prop_assert!(
        our_gap <= tol(GAP_TOL),
        "gap to the known optimum {our_gap:.2e}: {}",
        context()
    );
    if c.theirs.status == Status::Solved {
        if strict {
            prop_assert!(ours == Status::Solved, "not Solved: {}", context());
        }
        prop_assert!(
            c.gap <= tol(GAP_TOL),
            "gap to Clarabel {:.2e}: {}",
            c.gap,
            context()
        );
        let clarabel_gap = relative_gap(c.theirs.objective, known.objective);
        prop_assert!(
            clarabel_gap <= GAP_TOL,
            "Clarabel off the known optimum: {}",
            context()
        );
    }
    Ok(())
}

/// `cases` cases from a fixed seed, no regression files.
fn config(cases: u32) -> ProptestConfig {
    let mut config = ProptestConfig::with_cases(cases);
    if config.rng_seed == RngSeed::Random {
        config.rng_seed = RngSeed::Fixed(0x5eed_c0de);
    }
    config.failure_persistence = None;
    config
}

/// Up to `max` cone sizes: mostly `min..=3`, sometimes 4-8.
fn small_cones(min: usize, max: usize) -> impl Strategy<Value = Vec<usize>> {
    prop::collection::vec(prop_oneof![4 => min..=3usize, 1 => 4usize..=8], 0..=max)
}

prop_compose! {
    /// A QP with orthant rows and small cones, full-rank or singular `P`.
    fn qp_spec(min_cone: usize)(
        seed in any::<u64>(), n in 1usize..=30, p_frac in 0.0f64..0.7, l_frac in 0.0f64..2.0,
        q in small_cones(min_cone, 3), rank_frac in 0.2f64..=1.0, density in 0.2f64..=1.0,
    ) -> RandomSpec {
        let p_rank = ((rank_frac * n as f64).ceil() as usize).max(1);
        let l = (l_frac * n as f64) as usize;
        // A singular P needs as many orthant rows as variables for a
        // bounded optimal set.
        RandomSpec {
            seed, n, p: (p_frac * n as f64) as usize, dependent_rows: 0,
            l: if p_rank < n { l.max(n) } else { l }, q, lp: false, p_rank, density,
            scaling: 0.0,
        }
    }
}

prop_compose! {
    /// An SOCP dominated by cones, with one large cone (20-50) in a third
    /// of the cases; a quarter are LPs (then with at least `n` orthant
    /// rows, so the optimal set stays bounded).
    fn socp_spec(min_cone: usize)(
        seed in any::<u64>(), n in 2usize..=40, p_frac in 0.0f64..0.5, l in 0usize..=6,
        small in small_cones(min_cone, 6), large in prop::option::weighted(0.35, 20usize..=50),
        lp in prop::bool::weighted(0.25), density in 0.2f64..=1.0,
    ) -> RandomSpec {
        let mut q = small;
        q.extend(large);
        if q.is_empty() {
            q.push(3);
        }
        RandomSpec {
            seed, n, p: (p_frac * n as f64) as usize, dependent_rows: 0,
            l: if lp { l.max(n) } else { l }, q, lp, p_rank: n, density, scaling: 0.0,
        }
    }
}

prop_compose! {
    /// An LP (no `P`) with at least as many orthant rows as variables and
    /// sometimes cones.
    fn lp_spec(min_cone: usize)(
        seed in any::<u64>(), n in 1usize..=40, p_frac in 0.0f64..0.6, l_frac in 1.0f64..3.0,
        q in prop::collection::vec(min_cone..=4usize, 0..=2), density in 0.2f64..=1.0,
    ) -> RandomSpec {
        RandomSpec {
            seed, n, p: (p_frac * n as f64) as usize, dependent_rows: 0,
            l: ((l_frac * n as f64) as usize).max(1), q, lp: true, p_rank: 0, density,
            scaling: 0.0,
        }
    }
}

prop_compose! {
    /// Rank-deficient equalities (duplicated rows and combinations of
    /// rows, consistent right-hand side) and a low-rank `P`, with at least
    /// as many orthant rows as variables so the optimal set stays bounded.
    fn degenerate_spec(min_cone: usize)(
        seed in any::<u64>(), n in 3usize..=30, p_frac in 0.1f64..0.6, dependent in 1usize..=4,
        l_frac in 1.0f64..2.0, q in small_cones(min_cone, 3), rank in 1usize..=3,
        lp in prop::bool::weighted(0.2), density in 0.3f64..=1.0,
    ) -> RandomSpec {
        RandomSpec {
            seed, n, p: ((p_frac * n as f64) as usize).max(1), dependent_rows: dependent,
            l: (l_frac * n as f64) as usize, q, lp, p_rank: rank, density, scaling: 0.0,
        }
    }
}

prop_compose! {
    /// Rows (cones blockwise) and columns scaled by factors between 1e-4
    /// and 1e4.
    fn scaled_spec(min_cone: usize)(
        seed in any::<u64>(), n in 2usize..=25, p_frac in 0.0f64..0.5, l_frac in 0.0f64..1.5,
        q in small_cones(min_cone, 3), lp in prop::bool::weighted(0.2), density in 0.3f64..=1.0,
    ) -> RandomSpec {
        let l = (l_frac * n as f64) as usize;
        RandomSpec {
            seed, n, p: (p_frac * n as f64) as usize, dependent_rows: 0,
            l: if lp { l.max(n) } else { l }, q, lp, p_rank: n, density, scaling: 4.0,
        }
    }
}

prop_compose! {
    /// Larger sparse problems (60-200 variables) with a mix of cones and a
    /// half-rank `P`.
    fn large_spec(min_cone: usize)(
        seed in any::<u64>(), n in 60usize..=200, p_frac in 0.0f64..0.4, l_frac in 1.0f64..1.5,
        small in small_cones(min_cone, 10), large in prop::option::of(20usize..=50),
        lp in prop::bool::weighted(0.2),
    ) -> RandomSpec {
        let mut q = small;
        q.extend(large);
        RandomSpec {
            seed, n, p: (p_frac * n as f64) as usize, dependent_rows: 0,
            l: (l_frac * n as f64) as usize, q, lp, p_rank: n / 2 + 1, density: 0.05,
            scaling: 0.0,
        }
    }
}

/// Cases per class: 120 + 120 + 80 + 80 + 80 + 20 = 500 per level.
macro_rules! suite {
    ($($name:ident, $(#[$strict_attr:meta])* $strict:ident, $spec:ident, $cases:expr;)*) => {
        $(
            proptest! {
                #![proptest_config(config($cases))]
                #[test]
                fn $name(spec in $spec(2)) {
                    check(&spec, false)?;
                }
            }
            proptest! {
                #![proptest_config(config($cases))]
                #[test]
                $(#[$strict_attr])*
                fn $strict(spec in $spec(1)) {
                    check(&spec, true)?;
                }
            }
        )*
    };
}

suite! {
    random_qp_agrees_with_clarabel, strict_random_qp, qp_spec, 120;
    random_socp_agrees_with_clarabel,
        strict_random_socp, socp_spec, 120;
    random_lp_agrees_with_clarabel,
        strict_random_lp, lp_spec, 80;
    rank_deficient_equalities_agree_with_clarabel, strict_rank_deficient_equalities, degenerate_spec, 80;
    badly_scaled_problems_agree_with_clarabel, strict_badly_scaled_problems, scaled_spec, 80;
    larger_sparse_problems_agree_with_clarabel,
        strict_larger_sparse_problems, large_spec, 20;
}

/// Strict cases from other seeds (2, 4, 5, 7) that broke down before:
/// dense LPs whose last primal pivots cancel near the optimum (dynamic
/// regularization made the factor garbage, or a pivot overflowed at the
/// initial point, where Clarabel ends `NumericalError`), a two-variable
/// SOCP with the cone scalings at 1e15, a scaled SOCP at 6e6, a cone of
/// size 32 whose tau denominator came out negative.
#[test]
fn former_breakdowns_near_the_optimum() {
    // seed, n, p, l, q, lp, rank of P, density, scaling
    #[rustfmt::skip]
    type Case = (u64, usize, usize, usize, &'static [usize], bool, usize, f64, f64);
    #[rustfmt::skip]
    const CASES: [Case; 5] = [
        (17727681579831678453, 9, 4, 11, &[4, 3, 6], false, 9, 0.5418653964547953, 4.0),
        (6369841589093277924, 25, 3, 25, &[3], true, 25, 0.9822228151856542, 0.0),
        (5807106118662765519, 2, 0, 0, &[2, 3, 3], false, 2, 0.7762885114545968, 4.0),
        (15565871759695386544, 22, 8, 22, &[1], true, 22, 0.9779322001265918, 0.0),
        (8977804830993395260, 19, 7, 1, &[32], false, 19, 0.6141174443081645, 0.0),
    ];
    for (seed, n, p, l, q, lp, p_rank, density, scaling) in CASES {
        let spec = RandomSpec {
            seed,
            n,
            p,
            dependent_rows: 0,
            l,
            q: q.to_vec(),
            lp,
            p_rank,
            density,
            scaling,
        };
        if let Err(e) = check(&spec, true) {
            panic!("{e}");
        }
    }
}

/// `minimize 1/2 ||x||^2 + c'x` with each `x_i` in its own cone of size 1
/// (the half line `x_i >= 0`): `x_i = max(0, -c_i)`.
#[test]
fn cones_of_size_one_are_half_lines() {
    use codegen::socp::{Csc, SocpProblem};
    let c = [1.0, -2.0, 0.5, -0.25];
    let n = c.len();
    let identity: Vec<(usize, usize, f64)> = (0..n).map(|i| (i, i, 1.0)).collect();
    let minus_identity: Vec<(usize, usize, f64)> = (0..n).map(|i| (i, i, -1.0)).collect();
    let problem = SocpProblem {
        n,
        m: n,
        p: 0,
        l: 0,
        q: vec![1; n],
        p_upper: Some(Csc::from_triplets(n, n, &identity)),
        c: c.to_vec(),
        a: Csc::zeros(0, n),
        b: vec![],
        g: Csc::from_triplets(n, n, &minus_identity),
        h: vec![0.0; n],
    };
    let expected: Vec<f64> = c.iter().map(|v| (-v).max(0.0)).collect();
    let objective: f64 = expected
        .iter()
        .zip(&c)
        .map(|(x, ci)| 0.5 * x * x + ci * x)
        .sum();
    let result = compare::solve_both(&problem).expect("valid structure");
    for (name, x) in [("Clarabel", &result.theirs.x), ("ours", &result.ours.x)] {
        for (xi, ei) in x.iter().zip(&expected) {
            assert!(
                (xi - ei).abs() < 1e-6,
                "{name}: x = {x:?}, expected {expected:?}"
            );
        }
    }
    result.check(GAP_TOL, RESIDUAL_TOL).expect("agreement");
    assert!(relative_gap(result.ours.info.objective, objective) < GAP_TOL);
}
