//! Static analysis of the KKT system: fill-reducing ordering, permuted
//! upper triangle, elimination tree, factor pattern and the data maps.
//!
//! The KKT matrix in natural ordering `[x (n); y (p); z (m)]` is stored as
//! its upper triangle, column by column:
//! * column `j < n`: the strictly upper entries of column `j` of `P`, then
//!   the diagonal;
//! * column `n + i`: the entries of row `i` of `A` (rows in the `x` range),
//!   then the diagonal;
//! * column `n + p + i`: the entries of row `i` of `G`, then for a cone row
//!   the strictly upper entries of its cone's dense `W'W` block, then the
//!   diagonal.
//!
//! The diagonal is always stored (it carries the regularization). The
//! symbolic factorization is the classic one (Davis, *Direct Methods for
//! Sparse Linear Systems*, ch. 4): Liu's elimination tree with path
//! compression, then the row subtrees give the pattern of each row of `L`.

// Index loops mirror the textbook sparse-matrix algorithms.
#![allow(clippy::needless_range_loop)]

use super::error::SocpError;
use super::problem::{Csc, SocpProblem};
use solver_core::conic::{
    ConicDims, KktPattern, NO_PARENT, blocks_pay, factor_multiply_adds, fundamental_supernodes,
};

/// How the KKT matrix is ordered before factorization.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum Ordering {
    /// Approximate minimum degree on the symmetric pattern (default).
    #[default]
    Amd,
    /// The natural ordering `[x; y; z]`.
    Natural,
    /// A given permutation: position `k` holds natural index `perm[k]`.
    Given(Vec<usize>),
}

/// The owned result of [`analyze`]: every array of a [`KktPattern`], plus
/// summary counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KktAnalysis {
    dims: ConicDims,
    soc: Vec<usize>,
    perm: Vec<usize>,
    iperm: Vec<usize>,
    etree: Vec<usize>,
    kkt_colptr: Vec<usize>,
    kkt_rowval: Vec<usize>,
    p_map: Vec<usize>,
    a_map: Vec<usize>,
    g_map: Vec<usize>,
    diag_map: Vec<usize>,
    soc_map: Vec<usize>,
    l_colptr: Vec<usize>,
    l_rowval: Vec<usize>,
    lrow_ptr: Vec<usize>,
    lrow_col: Vec<usize>,
    lrow_pos: Vec<usize>,
    l_snode: Vec<usize>,
    bound_row: Vec<usize>,
    bound_col: Vec<usize>,
    bound_nz: Vec<usize>,
}

/// Analyzes the KKT structure of `problem` with the AMD ordering, the bound
/// rows eliminated ([`AnalysisOptions::default`]).
///
/// # Errors
/// [`SocpError::Field`] when the problem structure is invalid (see
/// [`SocpProblem::check_structure`]); [`SocpError::Ordering`] or
/// [`SocpError::Pattern`] on an internal failure.
pub fn analyze(problem: &SocpProblem) -> Result<KktAnalysis, SocpError> {
    analyze_with_options(problem, &AnalysisOptions::default())
}

/// Row-wise index of a CSC matrix: for each row, the columns (ascending)
/// and the position of the entry in the CSC arrays.
struct RowIndex {
    ptr: Vec<usize>,
    col: Vec<usize>,
    src: Vec<usize>,
}

fn row_index(a: &Csc) -> RowIndex {
    let mut ptr = vec![0usize; a.nrows + 1];
    for &r in &a.rowval {
        ptr[r + 1] += 1;
    }
    for i in 0..a.nrows {
        ptr[i + 1] += ptr[i];
    }
    let mut next = ptr.clone();
    let mut col = vec![0usize; a.nnz()];
    let mut src = vec![0usize; a.nnz()];
    for j in 0..a.ncols {
        for t in a.colptr[j]..a.colptr[j + 1] {
            let r = a.rowval[t];
            col[next[r]] = j;
            src[next[r]] = t;
            next[r] += 1;
        }
    }
    RowIndex { ptr, col, src }
}

/// Options of [`analyze_with_options`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AnalysisOptions {
    /// Fill-reducing ordering.
    pub ordering: Ordering,
    /// Eliminate orthant rows of `G` with at most one entry (variable
    /// bounds) from the factored system.
    pub eliminate_bounds: bool,
}

impl Default for AnalysisOptions {
    /// AMD, bound rows eliminated: each is folded into its variable's pivot
    /// as the factorization of the full system would after pivoting on it
    /// first, and the solves refine against the full system, so the
    /// multipliers of active bounds keep their accuracy.
    fn default() -> Self {
        Self {
            ordering: Ordering::Amd,
            eliminate_bounds: true,
        }
    }
}

/// Analyzes the KKT structure of `problem` with the given ordering (every
/// row kept).
///
/// # Errors
/// As [`analyze`]; a [`Ordering::Given`] that is not a permutation of the
/// factored natural indices gives [`SocpError::Ordering`].
pub fn analyze_with(problem: &SocpProblem, ordering: &Ordering) -> Result<KktAnalysis, SocpError> {
    analyze_with_options(
        problem,
        &AnalysisOptions {
            ordering: ordering.clone(),
            eliminate_bounds: false,
        },
    )
}

/// Analyzes the KKT structure of `problem` with the given options.
///
/// The factored system keeps `x`, `y` and the conic rows that are not
/// eliminated; its natural indices are numbered compactly while building,
/// and translated back to `[x; y; z]` numbering in the pattern.
///
/// # Errors
/// As [`analyze_with`].
pub fn analyze_with_options(
    problem: &SocpProblem,
    options: &AnalysisOptions,
) -> Result<KktAnalysis, SocpError> {
    problem.check_structure()?;
    let (n, p, m, l) = (problem.n, problem.p, problem.m, problem.l);
    let nn = n + p + m;
    let gt = row_index(&problem.g);

    // Bound rows and the compact numbering of the factored indices.
    let mut bound_row = Vec::new();
    let mut bound_col = Vec::new();
    let mut bound_nz = Vec::new();
    let mut to_compact = vec![NO_PARENT; nn];
    let mut to_full = Vec::with_capacity(nn);
    for (nat, c) in to_compact.iter_mut().enumerate() {
        if nat >= n + p && options.eliminate_bounds {
            let i = nat - n - p;
            let count = gt.ptr[i + 1] - gt.ptr[i];
            if i < l && count <= 1 {
                bound_row.push(i);
                if count == 1 {
                    bound_col.push(gt.col[gt.ptr[i]]);
                    bound_nz.push(gt.src[gt.ptr[i]]);
                } else {
                    bound_col.push(NO_PARENT);
                    bound_nz.push(NO_PARENT);
                }
                continue;
            }
        }
        *c = to_full.len();
        to_full.push(nat);
    }
    let nk = to_full.len();

    // Natural upper triangle, with the natural slot of every data entry.
    let nnz_p = problem.p_upper.as_ref().map_or(0, Csc::nnz);
    let mut colptr = Vec::with_capacity(nk + 1);
    let mut rowval = Vec::new();
    let mut p_map = vec![0usize; nnz_p];
    let mut a_map = vec![0usize; problem.a.nnz()];
    let mut g_map = vec![NO_PARENT; problem.g.nnz()];
    let mut diag_map = vec![0usize; nk];
    let mut soc_map = Vec::new();
    colptr.push(0);
    for j in 0..n {
        let mut diag_entry = None;
        if let Some(pu) = &problem.p_upper {
            for t in pu.colptr[j]..pu.colptr[j + 1] {
                let r = pu.rowval[t];
                if r < j {
                    p_map[t] = rowval.len();
                    rowval.push(r);
                } else {
                    diag_entry = Some(t);
                }
            }
        }
        if let Some(t) = diag_entry {
            p_map[t] = rowval.len();
        }
        diag_map[j] = rowval.len();
        rowval.push(j);
        colptr.push(rowval.len());
    }
    let at = row_index(&problem.a);
    for i in 0..p {
        for t in at.ptr[i]..at.ptr[i + 1] {
            a_map[at.src[t]] = rowval.len();
            rowval.push(at.col[t]);
        }
        diag_map[n + i] = rowval.len();
        rowval.push(n + i);
        colptr.push(rowval.len());
    }
    // first row of the cone that each conic row belongs to (orthant rows: themselves)
    let mut cone_start = (0..m).collect::<Vec<_>>();
    let mut off = l;
    for &q in &problem.q {
        for r in off..off + q {
            cone_start[r] = off;
        }
        off += q;
    }
    for i in 0..m {
        let c = to_compact[n + p + i];
        if c == NO_PARENT {
            continue;
        }
        for t in gt.ptr[i]..gt.ptr[i + 1] {
            g_map[gt.src[t]] = rowval.len();
            rowval.push(gt.col[t]);
        }
        // column i of each cone block, rows above the diagonal: this is the
        // documented order of `soc_map` (column outer, row inner)
        for r in cone_start[i]..i {
            soc_map.push(rowval.len());
            rowval.push(to_compact[n + p + r]);
        }
        diag_map[c] = rowval.len();
        rowval.push(c);
        colptr.push(rowval.len());
    }
    let nnz_kkt = rowval.len();

    // Ordering.
    let perm = match &options.ordering {
        Ordering::Natural => (0..nk).collect::<Vec<_>>(),
        Ordering::Given(perm) => perm
            .iter()
            .map(|&i| to_compact.get(i).copied().unwrap_or(NO_PARENT))
            .collect(),
        Ordering::Amd => {
            let control = amd::Control::default();
            let (perm, _, _) = amd::order(nk, &colptr, &rowval, &control)
                .map_err(|s| SocpError::Ordering(format!("AMD returned {s:?}")))?;
            perm
        }
    };
    let iperm = inverse_permutation(&perm, nk)?;

    // Permuted upper triangle: first bucket every entry by its smaller
    // permuted index, then transpose, which sorts the rows of each column.
    let mut lo_ptr = vec![0usize; nk + 1];
    let mut entry_lo = vec![0usize; nnz_kkt];
    let mut entry_hi = vec![0usize; nnz_kkt];
    for c in 0..nk {
        for s in colptr[c]..colptr[c + 1] {
            let (a, b) = (iperm[rowval[s]], iperm[c]);
            let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
            entry_lo[s] = lo;
            entry_hi[s] = hi;
            lo_ptr[lo + 1] += 1;
        }
    }
    for k in 0..nk {
        lo_ptr[k + 1] += lo_ptr[k];
    }
    let mut next = lo_ptr.clone();
    let mut by_lo = vec![0usize; nnz_kkt];
    for s in 0..nnz_kkt {
        let lo = entry_lo[s];
        by_lo[next[lo]] = s;
        next[lo] += 1;
    }
    let mut kkt_colptr = vec![0usize; nk + 1];
    for &hi in &entry_hi {
        kkt_colptr[hi + 1] += 1;
    }
    for k in 0..nk {
        kkt_colptr[k + 1] += kkt_colptr[k];
    }
    let mut next = kkt_colptr.clone();
    let mut kkt_rowval = vec![0usize; nnz_kkt];
    let mut slot = vec![0usize; nnz_kkt];
    for &s in &by_lo {
        let hi = entry_hi[s];
        kkt_rowval[next[hi]] = entry_lo[s];
        slot[s] = next[hi];
        next[hi] += 1;
    }
    for map in [
        &mut p_map,
        &mut a_map,
        &mut g_map,
        &mut diag_map,
        &mut soc_map,
    ] {
        for t in map.iter_mut().filter(|t| **t != NO_PARENT) {
            *t = slot[*t];
        }
    }

    let etree = elimination_tree(&kkt_colptr, &kkt_rowval);
    let (l_colptr, l_rowval) = factor_pattern(&kkt_colptr, &kkt_rowval, &etree);
    let nnz_l = l_rowval.len();

    // Row-wise index of L.
    let mut lrow_ptr = vec![0usize; nk + 1];
    for &r in &l_rowval {
        lrow_ptr[r + 1] += 1;
    }
    for k in 0..nk {
        lrow_ptr[k + 1] += lrow_ptr[k];
    }
    let mut next = lrow_ptr.clone();
    let mut lrow_col = vec![0usize; nnz_l];
    let mut lrow_pos = vec![0usize; nnz_l];
    for j in 0..nk {
        for pos in l_colptr[j]..l_colptr[j + 1] {
            let r = l_rowval[pos];
            lrow_col[next[r]] = j;
            lrow_pos[next[r]] = pos;
            next[r] += 1;
        }
    }
    let mut l_snode = vec![0usize; nk];
    fundamental_supernodes(&l_colptr, &l_rowval, &mut l_snode);
    if !blocks_pay(&l_colptr) {
        l_snode.clear();
    }

    // Back to `[x; y; z]` numbering.
    let perm = perm.iter().map(|&c| to_full[c]).collect::<Vec<_>>();
    let iperm = to_compact
        .iter()
        .map(|&c| if c == NO_PARENT { NO_PARENT } else { iperm[c] })
        .collect::<Vec<_>>();
    let diag_map = to_compact
        .iter()
        .map(|&c| {
            if c == NO_PARENT {
                NO_PARENT
            } else {
                diag_map[c]
            }
        })
        .collect::<Vec<_>>();

    let dims = ConicDims {
        n,
        p,
        m,
        l,
        num_soc: problem.q.len(),
        nnz_p,
        nnz_a: problem.a.nnz(),
        nnz_g: problem.g.nnz(),
        nnz_kkt,
        nnz_l,
        nb: bound_row.len(),
    };
    let analysis = KktAnalysis {
        dims,
        soc: problem.q.clone(),
        perm,
        iperm,
        etree,
        kkt_colptr,
        kkt_rowval,
        p_map,
        a_map,
        g_map,
        diag_map,
        soc_map,
        l_colptr,
        l_rowval,
        lrow_ptr,
        lrow_col,
        lrow_pos,
        l_snode,
        bound_row,
        bound_col,
        bound_nz,
    };
    analysis.pattern().check().map_err(SocpError::Pattern)?;
    Ok(analysis)
}

fn inverse_permutation(perm: &[usize], nk: usize) -> Result<Vec<usize>, SocpError> {
    if perm.len() != nk {
        return Err(SocpError::Ordering(format!(
            "permutation has {} entries, expected {nk}",
            perm.len()
        )));
    }
    let mut iperm = vec![usize::MAX; nk];
    for (k, &i) in perm.iter().enumerate() {
        match iperm.get_mut(i) {
            Some(slot) if *slot == usize::MAX => *slot = k,
            _ => {
                return Err(SocpError::Ordering(format!(
                    "entry {k} of the permutation ({i}) is out of range or repeated"
                )));
            }
        }
    }
    Ok(iperm)
}

/// Elimination tree of a symmetric matrix given by its upper triangle
/// (CSC, any row order), by Liu's algorithm with path compression.
pub fn elimination_tree(colptr: &[usize], rowval: &[usize]) -> Vec<usize> {
    let nk = colptr.len().saturating_sub(1);
    let mut parent = vec![NO_PARENT; nk];
    let mut ancestor = vec![NO_PARENT; nk];
    for k in 0..nk {
        for &r in &rowval[colptr[k]..colptr[k + 1]] {
            let mut i = r;
            while i != NO_PARENT && i < k {
                let next = ancestor[i];
                ancestor[i] = k;
                if next == NO_PARENT {
                    parent[i] = k;
                }
                i = next;
            }
        }
    }
    parent
}

/// Pattern of the strictly lower factor `L` (CSC, sorted rows) of a
/// symmetric matrix given by its upper triangle, from its elimination tree.
///
/// Row `k` of `L` is the set of nodes on the tree paths from each `i` with
/// `A(i, k) != 0`, `i < k`, up to (excluding) `k`.
pub fn factor_pattern(
    colptr: &[usize],
    rowval: &[usize],
    etree: &[usize],
) -> (Vec<usize>, Vec<usize>) {
    let nk = colptr.len().saturating_sub(1);
    let mut mark = vec![NO_PARENT; nk];
    let mut count = vec![0usize; nk];
    let mut walk_row = |k: usize, visit: &mut dyn FnMut(usize)| {
        mark[k] = k;
        for &r in &rowval[colptr[k]..colptr[k + 1]] {
            let mut i = r;
            while i < k && mark[i] != k {
                mark[i] = k;
                visit(i);
                i = etree[i];
            }
        }
    };
    for k in 0..nk {
        walk_row(k, &mut |j| count[j] += 1);
    }
    let mut l_colptr = vec![0usize; nk + 1];
    for j in 0..nk {
        l_colptr[j + 1] = l_colptr[j] + count[j];
    }
    let mut next = l_colptr.clone();
    let mut l_rowval = vec![0usize; l_colptr[nk]];
    mark.fill(NO_PARENT);
    let mut walk_row = |k: usize, visit: &mut dyn FnMut(usize)| {
        mark[k] = k;
        for &r in &rowval[colptr[k]..colptr[k + 1]] {
            let mut i = r;
            while i < k && mark[i] != k {
                mark[i] = k;
                visit(i);
                i = etree[i];
            }
        }
    };
    for k in 0..nk {
        walk_row(k, &mut |j| {
            l_rowval[next[j]] = k;
            next[j] += 1;
        });
    }
    (l_colptr, l_rowval)
}

impl KktAnalysis {
    /// The borrowed pattern handed to the runtime.
    pub fn pattern(&self) -> KktPattern<'_> {
        KktPattern {
            dims: self.dims,
            soc: &self.soc,
            perm: &self.perm,
            iperm: &self.iperm,
            etree: &self.etree,
            kkt_colptr: &self.kkt_colptr,
            kkt_rowval: &self.kkt_rowval,
            p_map: &self.p_map,
            a_map: &self.a_map,
            g_map: &self.g_map,
            diag_map: &self.diag_map,
            soc_map: &self.soc_map,
            l_colptr: &self.l_colptr,
            l_rowval: &self.l_rowval,
            lrow_ptr: &self.lrow_ptr,
            lrow_col: &self.lrow_col,
            lrow_pos: &self.lrow_pos,
            l_snode: &self.l_snode,
            bound_row: &self.bound_row,
            bound_col: &self.bound_col,
            bound_nz: &self.bound_nz,
        }
    }

    /// Dimensions and nonzero counts.
    pub fn dims(&self) -> ConicDims {
        self.dims
    }

    /// Multiply-add pairs of one numeric `L D L'` factorization,
    /// `sum_j c_j (c_j + 1) / 2` over the column counts `c_j` of `L`.
    pub fn factor_multiply_adds(&self) -> usize {
        factor_multiply_adds(&self.l_colptr)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Small deterministic generator (xorshift) for test patterns.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn below(&mut self, k: usize) -> usize {
            (self.next() % k as u64) as usize
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }
    }

    fn random_csc(rng: &mut Rng, nrows: usize, ncols: usize, density: f64, upper: bool) -> Csc {
        let mut t = Vec::new();
        for j in 0..ncols {
            for i in 0..nrows {
                if upper && i > j {
                    continue;
                }
                if (rng.unit() + 1.0) / 2.0 < density {
                    t.push((i, j, rng.unit()));
                }
            }
        }
        Csc::from_triplets(nrows, ncols, &t)
    }

    /// A random problem; `scale` multiplies the sizes (1 gives KKT
    /// dimensions up to about 30).
    fn random_problem(rng: &mut Rng, scale: usize) -> SocpProblem {
        let n = 1 + rng.below(12 * scale);
        let p = rng.below(4 * scale);
        let l = rng.below(5 * scale);
        let mut q = Vec::new();
        for _ in 0..rng.below(3 * scale) {
            q.push(1 + rng.below(4 + scale));
        }
        let m = l + q.iter().sum::<usize>();
        let density = 0.1 + 0.4 * (rng.unit() + 1.0) / 2.0;
        let p_upper = if rng.below(3) == 0 {
            None
        } else {
            Some(random_csc(rng, n, n, density, true))
        };
        SocpProblem {
            n,
            m,
            p,
            l,
            q,
            p_upper,
            c: vec![1.0; n],
            a: random_csc(rng, p, n, density, false),
            b: vec![0.0; p],
            g: random_csc(rng, m, n, density, false),
            h: vec![1.0; m],
        }
    }

    /// Dense natural KKT with random values: position (r, c) of every
    /// structural entry, values quasi-definite (dominant diagonal, positive
    /// on `x`, negative on `y, z`).
    fn dense_natural(prob: &SocpProblem, rng: &mut Rng) -> Vec<Vec<f64>> {
        let (n, p) = (prob.n, prob.p);
        let nk = n + p + prob.m;
        let mut k = vec![vec![0.0; nk]; nk];
        let mut set = |r: usize, c: usize, v: f64| {
            k[r][c] = v;
            k[c][r] = v;
        };
        if let Some(pu) = &prob.p_upper {
            for j in 0..n {
                for t in pu.colptr[j]..pu.colptr[j + 1] {
                    set(pu.rowval[t], j, rng.unit());
                }
            }
        }
        for j in 0..n {
            for t in prob.a.colptr[j]..prob.a.colptr[j + 1] {
                set(n + prob.a.rowval[t], j, rng.unit());
            }
            for t in prob.g.colptr[j]..prob.g.colptr[j + 1] {
                set(n + p + prob.g.rowval[t], j, rng.unit());
            }
        }
        let mut off = n + p + prob.l;
        for &q in &prob.q {
            for a in off..off + q {
                for b in off..a {
                    set(b, a, 0.1 * rng.unit());
                }
            }
            off += q;
        }
        for i in 0..nk {
            let d = 2.0 * nk as f64 + rng.unit();
            k[i][i] = if i < n { d } else { -d };
        }
        k
    }

    /// Dense L D L' (no pivoting) of a symmetric matrix; returns L.
    fn dense_ldl(k: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let nk = k.len();
        let mut a = k.to_vec();
        let mut l = vec![vec![0.0; nk]; nk];
        for j in 0..nk {
            let d = a[j][j];
            for i in j + 1..nk {
                l[i][j] = a[i][j] / d;
            }
            for i in j + 1..nk {
                for c in j + 1..=i {
                    a[i][c] -= l[i][j] * d * l[c][j];
                    a[c][i] = a[i][c];
                }
            }
        }
        l
    }

    #[test]
    fn random_patterns_match_dense_factorization() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut eliminated = 0;
        for case in 0..330 {
            // the last cases are larger (KKT dimensions up to about 150)
            let prob = random_problem(&mut rng, if case < 300 { 1 } else { 5 });
            // half the cases keep every row, half eliminate the bound rows
            let eliminate_bounds = case % 2 == 0;
            let ordering = match case % 3 {
                0 => Ordering::Amd,
                1 => Ordering::Natural,
                _ => {
                    let kept = analyze_with_options(
                        &prob,
                        &AnalysisOptions {
                            ordering: Ordering::Natural,
                            eliminate_bounds,
                        },
                    )
                    .unwrap();
                    let mut perm = kept.perm.clone();
                    for i in (1..perm.len()).rev() {
                        perm.swap(i, rng.below(i + 1));
                    }
                    Ordering::Given(perm)
                }
            };
            let an = analyze_with_options(
                &prob,
                &AnalysisOptions {
                    ordering,
                    eliminate_bounds,
                },
            )
            .unwrap();
            eliminated += an.dims().nb;
            let pat = an.pattern();
            pat.check().unwrap();
            let nk = pat.dims.kkt_dim();
            let nat = dense_natural(&prob, &mut rng);
            // permuted dense matrix
            let kp: Vec<Vec<f64>> = (0..nk)
                .map(|r| (0..nk).map(|c| nat[pat.perm[r]][pat.perm[c]]).collect())
                .collect();
            // the stored upper triangle is exactly the structural upper triangle
            // (plus the always-stored diagonal)
            for c in 0..nk {
                let col = &pat.kkt_rowval[pat.kkt_colptr[c]..pat.kkt_colptr[c + 1]];
                let expect: Vec<usize> = (0..=c).filter(|&r| r == c || kp[r][c] != 0.0).collect();
                assert_eq!(col, &expect[..], "case {case}, column {c}");
            }
            // numeric L pattern equals the symbolic one
            let l = dense_ldl(&kp);
            for j in 0..nk {
                let col = &pat.l_rowval[pat.l_colptr[j]..pat.l_colptr[j + 1]];
                let expect: Vec<usize> = (j + 1..nk).filter(|&i| l[i][j] != 0.0).collect();
                assert_eq!(col, &expect[..], "case {case}, L column {j}");
            }
            // etree: parent of j is the smallest i > j with L(i, j) != 0
            for j in 0..nk {
                let parent = (j + 1..nk).find(|&i| l[i][j] != 0.0).unwrap_or(NO_PARENT);
                assert_eq!(pat.etree[j], parent, "case {case}, etree node {j}");
            }
            // row-wise index lists row k of L in ascending column order
            for k in 0..nk {
                let cols = &pat.lrow_col[pat.lrow_ptr[k]..pat.lrow_ptr[k + 1]];
                let expect: Vec<usize> = (0..k).filter(|&j| l[k][j] != 0.0).collect();
                assert_eq!(cols, &expect[..]);
            }
            check_maps(&prob, &an);
        }
        assert!(
            eliminated > 100,
            "only {eliminated} bound rows in the random cases"
        );
    }

    /// Every map slot holds the right (row, col) of the permuted upper triangle.
    fn check_maps(prob: &SocpProblem, an: &KktAnalysis) {
        let pat = an.pattern();
        let (n, p) = (prob.n, prob.p);
        let slot_of = |r: usize, c: usize| {
            let (a, b) = (pat.iperm[r], pat.iperm[c]);
            let (lo, hi) = (a.min(b), a.max(b));
            pat.kkt_colptr[hi]
                + pat.kkt_rowval[pat.kkt_colptr[hi]..pat.kkt_colptr[hi + 1]]
                    .iter()
                    .position(|&x| x == lo)
                    .unwrap()
        };
        if let Some(pu) = &prob.p_upper {
            for j in 0..n {
                for t in pu.colptr[j]..pu.colptr[j + 1] {
                    assert_eq!(pat.p_map[t], slot_of(pu.rowval[t], j));
                }
            }
        }
        for j in 0..n {
            for t in prob.a.colptr[j]..prob.a.colptr[j + 1] {
                assert_eq!(pat.a_map[t], slot_of(n + prob.a.rowval[t], j));
            }
            for t in prob.g.colptr[j]..prob.g.colptr[j + 1] {
                let row = prob.g.rowval[t];
                if let Some(b) = pat.bound_row.iter().position(|&r| r == row) {
                    assert_eq!(pat.g_map[t], NO_PARENT);
                    assert_eq!((pat.bound_col[b], pat.bound_nz[b]), (j, t));
                } else {
                    assert_eq!(pat.g_map[t], slot_of(n + p + row, j));
                }
            }
        }
        for i in 0..pat.dims.natural_dim() {
            if pat.iperm[i] == NO_PARENT {
                assert_eq!(pat.diag_map[i], NO_PARENT);
            } else {
                assert_eq!(pat.diag_map[i], slot_of(i, i));
            }
        }
        let mut t = 0;
        let mut off = n + p + prob.l;
        for &q in &prob.q {
            for j in 0..q {
                for i in 0..j {
                    assert_eq!(pat.soc_map[t], slot_of(off + i, off + j));
                    t += 1;
                }
            }
            off += q;
        }
        assert_eq!(t, pat.soc_map.len());
    }

    #[test]
    fn rejects_bad_permutation() {
        let mut rng = Rng(7);
        let prob = random_problem(&mut rng, 1);
        let nk = prob.n + prob.p + prob.m;
        let bad = Ordering::Given(vec![0; nk]);
        assert!(matches!(
            analyze_with(&prob, &bad),
            Err(SocpError::Ordering(_))
        ));
    }

    /// A staged problem of 3000 variables (double-integrator-like chain with
    /// per-stage cones): the analysis must accept it and the factor of the
    /// AMD ordering must be far sparser than the natural one's.
    #[test]
    fn staged_problem_of_3000_variables() {
        let (stages, nx, nu) = (300, 6, 4);
        let n = stages * (nx + nu);
        let mut a = Vec::new();
        let mut g = Vec::new();
        let mut rng = Rng(42);
        let mut row_a = 0;
        for k in 0..stages - 1 {
            let base = k * (nx + nu);
            let next = (k + 1) * (nx + nu);
            for i in 0..nx {
                for j in 0..nx + nu {
                    a.push((row_a + i, base + j, rng.unit()));
                }
                a.push((row_a + i, next + i, -1.0));
            }
            row_a += nx;
        }
        let mut row_g = 0;
        for k in 0..stages {
            let base = k * (nx + nu) + nx;
            // cone of size nu + 1: t >= ||u||
            g.push((row_g, base, -1.0));
            for j in 0..nu {
                g.push((row_g + 1 + j, base + j, -1.0));
            }
            row_g += nu + 1;
        }
        let prob = SocpProblem {
            n,
            m: row_g,
            p: row_a,
            l: 0,
            q: vec![nu + 1; stages],
            p_upper: Some(Csc::from_triplets(
                n,
                n,
                &(0..n).map(|i| (i, i, 1.0)).collect::<Vec<_>>(),
            )),
            c: vec![0.0; n],
            a: Csc::from_triplets(row_a, n, &a),
            b: vec![0.0; row_a],
            g: Csc::from_triplets(row_g, n, &g),
            h: vec![0.0; row_g],
        };
        let start = std::time::Instant::now();
        let an = analyze(&prob).unwrap();
        let elapsed = start.elapsed();
        let nat = analyze_with(&prob, &Ordering::Natural).unwrap();
        let d = an.dims();
        println!(
            "n = {n}, KKT dim = {}, nnz(KKT) = {}, nnz(L) = {} (natural {}), analysis {:.1} ms",
            d.kkt_dim(),
            d.nnz_kkt,
            d.nnz_l,
            nat.dims().nnz_l,
            elapsed.as_secs_f64() * 1e3
        );
        assert!(d.nnz_l * 4 < nat.dims().nnz_l);
    }
}
