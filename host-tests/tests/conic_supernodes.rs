//! The supernode map of the static KKT pattern: it is present exactly for
//! the factors large enough for blocks to pay, then matches its definition,
//! a corrupted map is refused by the pattern check, and the blocked
//! factorization agrees with Clarabel on the instances that use it.

use codegen::socp::analyze;
use host_tests::compare;
use host_tests::families;
use solver_core::conic::{KktPattern, MIN_BLOCKED_MULTIPLY_ADDS, PatternError};

/// `l_snode` recomputed from the definition: column `j` joins column `j + 1`
/// exactly when it is row `j + 1` followed by the rows of column `j + 1`.
fn supernodes_by_definition(pat: &KktPattern<'_>) -> Vec<usize> {
    let nk = pat.l_colptr.len() - 1;
    let col = |j: usize| &pat.l_rowval[pat.l_colptr[j]..pat.l_colptr[j + 1]];
    let mut end = vec![0; nk];
    let mut e = nk;
    for j in (0..nk).rev() {
        let joins = j + 1 < nk && col(j).first() == Some(&(j + 1)) && col(j)[1..] == *col(j + 1);
        if !joins {
            e = j + 1;
        }
        end[j] = e;
    }
    end
}

fn widest(snode: &[usize]) -> usize {
    (0..snode.len()).map(|j| snode[j] - j).max().unwrap_or(0)
}

#[test]
fn the_supernode_map_matches_its_definition_on_every_family() {
    let (mut blocked, mut column, mut widest_seen) = (0, 0, 0);
    for (name, problem) in families::all() {
        let analysis = analyze(&problem).unwrap();
        let pat = analysis.pattern();
        pat.check().unwrap();
        if analysis.factor_multiply_adds() < MIN_BLOCKED_MULTIPLY_ADDS {
            assert!(
                pat.l_snode.is_empty(),
                "{name}: a small factor goes by columns"
            );
            column += 1;
            continue;
        }
        assert_eq!(pat.l_snode, supernodes_by_definition(&pat), "{name}");
        widest_seen = widest_seen.max(widest(pat.l_snode));
        blocked += 1;
    }
    assert!(
        blocked >= 2 && column >= 2,
        "{blocked} blocked, {column} by columns"
    );
    assert!(
        widest_seen >= 16,
        "the families exercise wide supernodes ({widest_seen})"
    );
}

/// The first family instance whose factor goes by supernodes.
fn blocked_instance() -> codegen::socp::SocpProblem {
    families::all()
        .into_iter()
        .map(|(_, p)| p)
        .find(|p| !analyze(p).unwrap().pattern().l_snode.is_empty())
        .expect("a blocked instance")
}

#[test]
fn a_corrupted_supernode_map_is_refused() {
    let problem = blocked_instance();
    let analysis = analyze(&problem).unwrap();
    let pat = analysis.pattern();
    let good = pat.l_snode.to_vec();
    let nk = good.len();
    // a column that does not join its successor claimed as one supernode
    let j = (0..nk - 1)
        .find(|&j| good[j] == j + 1)
        .expect("a supernode boundary");
    let mut merged = good.clone();
    merged[j] = good[j + 1];
    // an end at or before its own column, and one past the matrix
    let mut empty = good.clone();
    empty[j] = j;
    let mut past = good.clone();
    past[nk - 1] = nk + 1;
    for bad in [merged, empty, past] {
        let corrupted = KktPattern {
            l_snode: &bad,
            ..pat
        };
        assert_eq!(corrupted.check(), Err(PatternError::Mismatch));
    }
    let short = &good[..nk - 1];
    let corrupted = KktPattern {
        l_snode: short,
        ..pat
    };
    assert_eq!(corrupted.check(), Err(PatternError::Length));
}

#[test]
fn instances_factored_by_supernodes_agree_with_clarabel() {
    let mut checked = 0;
    for (name, problem) in families::all() {
        let analysis = analyze(&problem).unwrap();
        if widest(analysis.pattern().l_snode) < 8 {
            continue;
        }
        compare::solve_and_compare(&problem, 1e-6, 1e-6).unwrap_or_else(|e| panic!("{name}: {e}"));
        checked += 1;
    }
    assert!(
        checked >= 2,
        "only {checked} instances are factored by supernodes"
    );
}
