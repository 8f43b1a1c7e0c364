//! Numeric `L D L'` factorization and triangular solves over a static
//! pattern (up-looking, row by row).
//!
//! Row `k` of `L` solves `L(0:k,0:k) D l = K(0:k, k)`; the nonzeros of that
//! row and their slots in `L` are listed in the pattern, so the numeric loop
//! does no symbolic work at all. Entries of column `j` above row `k` are
//! exactly those stored before the slot of `(k, j)`, because rows are sorted.
//!
//! Columns of one fundamental supernode (`KktPattern::l_snode`) share their
//! rows below the supernode; the factorization walks them four columns at a
//! time, so every shared row is loaded and stored once per block instead of
//! once per column. Each entry still receives its updates one by one in
//! column order, so the result is bit for bit that of the column kernel.

use super::pattern::KktPattern;
use crate::float::Float;

/// Outcome of a numeric factorization.
pub(crate) struct FactorStats {
    /// Pivots replaced by dynamic regularization.
    pub regularized: usize,
}

/// Factors the permuted KKT matrix whose upper-triangle values are `kval`.
///
/// `positive(k)` tells the expected pivot sign of permuted position `k`
/// (quasi-definite: positive for primal variables, negative for multipliers).
/// A pivot with the wrong sign or magnitude below `eps` is replaced by
/// `+-delta`. Returns `None` when a pivot is not finite.
#[allow(clippy::too_many_arguments)]
pub(crate) fn factor<F: Float>(
    pat: &KktPattern<'_>,
    kval: &[F],
    positive: impl Fn(usize) -> bool,
    lx: &mut [F],
    d: &mut [F],
    dinv: &mut [F],
    y: &mut [F],
    eps: F,
    delta: F,
) -> Option<FactorStats> {
    let nk = pat.dims.kkt_dim();
    let mut regularized = 0usize;
    for v in y.iter_mut() {
        *v = F::ZERO;
    }
    for k in 0..nk {
        let c0 = *pat.kkt_colptr.get(k)?;
        let c1 = *pat.kkt_colptr.get(k + 1)?;
        // the column ends with its diagonal (checked with the pattern)
        let last = c1.checked_sub(1)?;
        let mut dk = *kval.get(last)?;
        for (r, v) in pat
            .kkt_rowval
            .get(c0..last)?
            .iter()
            .zip(kval.get(c0..last)?)
        {
            if let Some(yr) = y.get_mut(*r) {
                *yr = *v;
            }
        }
        let r0 = *pat.lrow_ptr.get(k)?;
        let r1 = *pat.lrow_ptr.get(k + 1)?;
        let cols = pat.lrow_col.get(r0..r1)?;
        let poss = pat.lrow_pos.get(r0..r1)?;
        if pat.l_snode.is_empty() {
            for (&j, &pos) in cols.iter().zip(poss) {
                dk -= eliminate_column(pat, j, pos, lx, dinv, y)?;
            }
        } else {
            let mut skip = 0usize;
            for (t, (&j, &pos)) in cols.iter().zip(poss).enumerate() {
                if skip > 0 {
                    skip -= 1;
                    continue;
                }
                // row k holds every column of j's supernode up to itself
                let end = pat.l_snode.get(j).map_or(0, |&e| e.min(k));
                if end > j + 1 {
                    let run = poss.get(t..t + (end - j))?;
                    eliminate_supernode(pat, j, run, lx, dinv, y, &mut dk)?;
                    skip = end - j - 1;
                } else {
                    dk -= eliminate_column(pat, j, pos, lx, dinv, y)?;
                }
            }
        }
        if !dk.is_finite() {
            return None;
        }
        let pos = positive(k);
        if (pos && dk <= eps) || (!pos && dk >= -eps) {
            dk = if pos { delta } else { -delta };
            regularized += 1;
        }
        *d.get_mut(k)? = dk;
        *dinv.get_mut(k)? = F::ONE / dk;
    }
    Some(FactorStats { regularized })
}

/// Applies column `j` to the row being factored (`y`), stores `L(k, j)` at
/// `pos` and returns its contribution `L(k, j) y_j` to the pivot.
#[inline(always)]
fn eliminate_column<F: Float>(
    pat: &KktPattern<'_>,
    j: usize,
    pos: usize,
    lx: &mut [F],
    dinv: &[F],
    y: &mut [F],
) -> Option<F> {
    let yj = core::mem::replace(y.get_mut(j)?, F::ZERO);
    let start = *pat.l_colptr.get(j)?;
    let rows = pat.l_rowval.get(start..pos)?;
    let vals = lx.get(start..pos)?;
    for (r, l) in rows.iter().zip(vals) {
        if let Some(yr) = y.get_mut(*r) {
            *yr -= *l * yj;
        }
    }
    let lkj = yj * *dinv.get(j)?;
    *lx.get_mut(pos)? = lkj;
    Some(lkj * yj)
}

/// Applies the run of supernode columns `j..j + run.len()` to the row being
/// factored, `run` holding the slots of `L(k, j..)`: the unit lower
/// triangle on the run's own entries of `y`, then the rows the run's columns
/// share above `k` (those of its last column stored before
/// `L(k, j + w - 1)`), in blocks of four columns. Subtracts the run's
/// contributions from the pivot `dk`.
///
/// Column `j + q` of a supernode stores rows `j + q + 1 .. j + w` first
/// (its part of the triangle), then the shared rows.
#[inline(never)]
fn eliminate_supernode<F: Float>(
    pat: &KktPattern<'_>,
    j: usize,
    run: &[usize],
    lx: &mut [F],
    dinv: &[F],
    y: &mut [F],
    dk: &mut F,
) -> Option<()> {
    let w = run.len();
    let cp = pat.l_colptr.get(j..j + w)?;
    let c_last = *cp.last()?;
    let p_last = *run.last()?;
    let m = p_last.checked_sub(c_last)?;
    let rows = pat.l_rowval.get(c_last..p_last)?;
    let mut q = 0;
    while q < w {
        let b = (w - q).min(BLOCK);
        let mut v = [F::ZERO; BLOCK];
        let mut tri: [&[F]; BLOCK] = [&[]; BLOCK];
        let mut shared: [&[F]; BLOCK] = [&[]; BLOCK];
        let ys = y.get_mut(j + q..j + w)?;
        // the block's own small triangle, then its columns' two segments
        for a in 0..b {
            let c = *cp.get(q + a)?;
            let own = lx.get(c..c + (b - 1 - a))?;
            let va = *ys.get(a)?;
            for (t, l) in ys.get_mut(a + 1..b)?.iter_mut().zip(own) {
                *t -= *l * va;
            }
            *v.get_mut(a)? = va;
            let start = c + (b - 1 - a);
            let (below, rest) = lx.get(start..)?.split_at_checked(w - q - b)?;
            *tri.get_mut(a)? = below;
            *shared.get_mut(a)? = rest.get(..m)?;
        }
        // the triangle rows below the block, then the shared rows
        let ys = ys.get_mut(b..)?;
        match b {
            4 => {
                let it = ys
                    .iter_mut()
                    .zip(tri[0])
                    .zip(tri[1])
                    .zip(tri[2])
                    .zip(tri[3]);
                for ((((t, &l0), &l1), &l2), &l3) in it {
                    *t = *t - l0 * v[0] - l1 * v[1] - l2 * v[2] - l3 * v[3];
                }
                let it = rows.iter().zip(shared[0]).zip(shared[1]).zip(shared[2]);
                for ((((&r, &l0), &l1), &l2), &l3) in it.zip(shared[3]) {
                    if let Some(t) = y.get_mut(r) {
                        *t = *t - l0 * v[0] - l1 * v[1] - l2 * v[2] - l3 * v[3];
                    }
                }
            }
            3 => {
                let it = ys.iter_mut().zip(tri[0]).zip(tri[1]).zip(tri[2]);
                for (((t, &l0), &l1), &l2) in it {
                    *t = *t - l0 * v[0] - l1 * v[1] - l2 * v[2];
                }
                let it = rows.iter().zip(shared[0]).zip(shared[1]).zip(shared[2]);
                for (((&r, &l0), &l1), &l2) in it {
                    if let Some(t) = y.get_mut(r) {
                        *t = *t - l0 * v[0] - l1 * v[1] - l2 * v[2];
                    }
                }
            }
            2 => {
                for ((t, &l0), &l1) in ys.iter_mut().zip(tri[0]).zip(tri[1]) {
                    *t = *t - l0 * v[0] - l1 * v[1];
                }
                for ((&r, &l0), &l1) in rows.iter().zip(shared[0]).zip(shared[1]) {
                    if let Some(t) = y.get_mut(r) {
                        *t = *t - l0 * v[0] - l1 * v[1];
                    }
                }
            }
            _ => {
                for (t, &l0) in ys.iter_mut().zip(tri[0]) {
                    *t -= l0 * v[0];
                }
                for (&r, &l0) in rows.iter().zip(shared[0]) {
                    if let Some(t) = y.get_mut(r) {
                        *t -= l0 * v[0];
                    }
                }
            }
        }
        q += b;
    }
    for (q, &pos) in run.iter().enumerate() {
        let yi = core::mem::replace(y.get_mut(j + q)?, F::ZERO);
        let lki = yi * *dinv.get(j + q)?;
        *lx.get_mut(pos)? = lki;
        *dk -= lki * yi;
    }
    Some(())
}

/// Columns per block of the supernodal kernel.
const BLOCK: usize = 4;

/// Solves `L D L' x = b` in place (permuted ordering).
pub(crate) fn solve_in_place<F: Float>(pat: &KktPattern<'_>, lx: &[F], dinv: &[F], x: &mut [F]) {
    let nk = pat.dims.kkt_dim();
    let (Some(colptr), Some(x)) = (pat.l_colptr.get(..=nk), x.get_mut(..nk)) else {
        return;
    };
    for (j, w) in colptr.windows(2).enumerate() {
        let xj = x.get(j).copied().unwrap_or(F::ZERO);
        if xj == F::ZERO {
            continue;
        }
        let (Some(rows), Some(vals)) = (pat.l_rowval.get(w[0]..w[1]), lx.get(w[0]..w[1])) else {
            return;
        };
        for (r, l) in rows.iter().zip(vals) {
            if let Some(xr) = x.get_mut(*r) {
                *xr -= *l * xj;
            }
        }
    }
    // diagonal and backward substitution in one sweep
    for (j, w) in colptr.windows(2).enumerate().rev() {
        let (Some(rows), Some(vals)) = (pat.l_rowval.get(w[0]..w[1]), lx.get(w[0]..w[1])) else {
            return;
        };
        let mut acc =
            x.get(j).copied().unwrap_or(F::ZERO) * dinv.get(j).copied().unwrap_or(F::ZERO);
        for (r, l) in rows.iter().zip(vals) {
            acc -= *l * x.get(*r).copied().unwrap_or(F::ZERO);
        }
        if let Some(xj) = x.get_mut(j) {
            *xj = acc;
        }
    }
}

/// Solves `L D L' X = B` in place for two right-hand sides stored
/// interleaved (`xx[2i]` is the first, `xx[2i + 1]` the second), so every
/// factor entry and index is loaded once for both.
pub(crate) fn solve_pair_in_place<F: Float>(
    pat: &KktPattern<'_>,
    lx: &[F],
    dinv: &[F],
    xx: &mut [F],
) {
    let nk = pat.dims.kkt_dim();
    let Some(xx) = xx.get_mut(..2 * nk) else {
        return;
    };
    let Some(colptr) = pat.l_colptr.get(..=nk) else {
        return;
    };
    for (j, w) in colptr.windows(2).enumerate() {
        let (a, b) = match xx.get(2 * j..2 * j + 2) {
            Some(p) => (p[0], p[1]),
            None => return,
        };
        if a == F::ZERO && b == F::ZERO {
            continue;
        }
        let (Some(rows), Some(vals)) = (pat.l_rowval.get(w[0]..w[1]), lx.get(w[0]..w[1])) else {
            return;
        };
        for (r, l) in rows.iter().zip(vals) {
            if let Some(p) = xx.get_mut(2 * *r..2 * *r + 2) {
                p[0] -= *l * a;
                p[1] -= *l * b;
            }
        }
    }
    for (j, w) in colptr.windows(2).enumerate().rev() {
        let (Some(rows), Some(vals)) = (pat.l_rowval.get(w[0]..w[1]), lx.get(w[0]..w[1])) else {
            return;
        };
        let d = dinv.get(j).copied().unwrap_or(F::ZERO);
        let (mut a, mut b) = match xx.get(2 * j..2 * j + 2) {
            Some(p) => (p[0] * d, p[1] * d),
            None => return,
        };
        for (r, l) in rows.iter().zip(vals) {
            if let Some(p) = xx.get(2 * *r..2 * *r + 2) {
                a -= *l * p[0];
                b -= *l * p[1];
            }
        }
        if let Some(p) = xx.get_mut(2 * j..2 * j + 2) {
            p[0] = a;
            p[1] = b;
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::conic::pattern::{ConicDims, fundamental_supernodes};
    use std::vec;
    use std::vec::Vec;

    /// The pattern of a symmetric `nk x nk` matrix with the given
    /// off-diagonal entries (`(r, c)`, `r < c`) and of its factor, by dense
    /// symbolic elimination.
    struct Symbolic {
        nk: usize,
        kkt_colptr: Vec<usize>,
        kkt_rowval: Vec<usize>,
        l_colptr: Vec<usize>,
        l_rowval: Vec<usize>,
        lrow_ptr: Vec<usize>,
        lrow_col: Vec<usize>,
        lrow_pos: Vec<usize>,
    }

    impl Symbolic {
        fn new(nk: usize, entries: &[(usize, usize)]) -> Self {
            let mut a = vec![vec![false; nk]; nk];
            for &(r, c) in entries {
                a[r][c] = true;
                a[c][r] = true;
            }
            let (mut kkt_colptr, mut kkt_rowval) = (vec![0], Vec::new());
            for (k, row) in a.iter().enumerate() {
                // symmetric: row k holds column k
                kkt_rowval.extend((0..k).filter(|&r| row[r]));
                kkt_rowval.push(k);
                kkt_colptr.push(kkt_rowval.len());
            }
            // fill: eliminating j connects every pair of its later neighbours
            for j in 0..nk {
                let later: Vec<usize> = (j + 1..nk).filter(|&i| a[i][j]).collect();
                for &r in &later {
                    for &c in &later {
                        a[r][c] = true;
                    }
                }
            }
            let (mut l_colptr, mut l_rowval) = (vec![0], Vec::new());
            for (j, row) in a.iter().enumerate() {
                l_rowval.extend((j + 1..nk).filter(|&i| row[i]));
                l_colptr.push(l_rowval.len());
            }
            let (mut lrow_ptr, mut lrow_col, mut lrow_pos) = (vec![0], Vec::new(), Vec::new());
            for k in 0..nk {
                for j in 0..k {
                    let col = &l_rowval[l_colptr[j]..l_colptr[j + 1]];
                    if let Some(at) = col.iter().position(|&r| r == k) {
                        lrow_col.push(j);
                        lrow_pos.push(l_colptr[j] + at);
                    }
                }
                lrow_ptr.push(lrow_col.len());
            }
            Symbolic {
                nk,
                kkt_colptr,
                kkt_rowval,
                l_colptr,
                l_rowval,
                lrow_ptr,
                lrow_col,
                lrow_pos,
            }
        }

        fn pattern<'a>(&'a self, l_snode: &'a [usize]) -> KktPattern<'a> {
            let nk = self.nk;
            KktPattern {
                dims: ConicDims {
                    n: nk,
                    p: 0,
                    m: 0,
                    l: 0,
                    num_soc: 0,
                    nnz_p: 0,
                    nnz_a: 0,
                    nnz_g: 0,
                    nnz_kkt: self.kkt_rowval.len(),
                    nnz_l: self.l_rowval.len(),
                    nb: 0,
                },
                soc: &[],
                perm: &[],
                iperm: &[],
                etree: &[],
                kkt_colptr: &self.kkt_colptr,
                kkt_rowval: &self.kkt_rowval,
                p_map: &[],
                a_map: &[],
                g_map: &[],
                diag_map: &[],
                soc_map: &[],
                l_colptr: &self.l_colptr,
                l_rowval: &self.l_rowval,
                lrow_ptr: &self.lrow_ptr,
                lrow_col: &self.lrow_col,
                lrow_pos: &self.lrow_pos,
                l_snode,
                bound_row: &[],
                bound_col: &[],
                bound_nz: &[],
            }
        }
    }

    fn factor_with(d: &Symbolic, snode: &[usize], kval: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let nk = d.nk;
        let (mut lx, mut dd, mut dinv, mut y) = (
            vec![0.0; d.l_rowval.len()],
            vec![0.0; nk],
            vec![0.0; nk],
            vec![0.0; nk],
        );
        factor(
            &d.pattern(snode),
            kval,
            |_| true,
            &mut lx,
            &mut dd,
            &mut dinv,
            &mut y,
            1e-14,
            1e-7,
        )
        .expect("finite pivots");
        (lx, dd)
    }

    /// Deterministic pseudo-random numbers in `[0, 1)`.
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn supernodal_factor_is_bit_identical_to_the_column_kernel() {
        let mut state = 7u64;
        let mut widest = 0;
        let mut shared = 0;
        for case in 0..60 {
            let nk = 4 + case % 23;
            let density = [0.08, 0.15, 0.3, 0.6, 1.0][case % 5];
            let mut entries = Vec::new();
            for c in 0..nk {
                for r in 0..c {
                    if lcg(&mut state) < density {
                        entries.push((r, c));
                    }
                }
            }
            let d = Symbolic::new(nk, &entries);
            let mut snode = vec![0; nk];
            fundamental_supernodes(&d.l_colptr, &d.l_rowval, &mut snode);
            widest = widest.max((0..nk).map(|j| snode[j] - j).max().unwrap_or(0));
            // supernodes with rows below them (the shared-row kernel)
            shared += (0..nk)
                .filter(|&j| {
                    snode[j] > j + 1
                        && snode[j] < nk
                        && d.l_colptr[snode[j]] > d.l_colptr[snode[j] - 1]
                })
                .count();
            let singles: Vec<usize> = (1..=nk).collect();
            // diagonally dominant, entries of both signs
            let mut kval = Vec::new();
            for k in 0..nk {
                for &r in &d.kkt_rowval[d.kkt_colptr[k]..d.kkt_colptr[k + 1]] {
                    kval.push(if r == k {
                        nk as f64 + lcg(&mut state)
                    } else {
                        2.0 * lcg(&mut state) - 1.0
                    });
                }
            }
            let blocked = factor_with(&d, &snode, &kval);
            // the column kernel (no map) and a map of single columns
            let column = factor_with(&d, &[], &kval);
            let single = factor_with(&d, &singles, &kval);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&blocked.0), bits(&column.0), "L, case {case}");
            assert_eq!(bits(&blocked.1), bits(&column.1), "D, case {case}");
            assert_eq!(
                bits(&single.0),
                bits(&column.0),
                "L by single columns, case {case}"
            );
            assert_eq!(
                bits(&single.1),
                bits(&column.1),
                "D by single columns, case {case}"
            );
        }
        assert!(
            widest >= 8 && shared >= 20,
            "coverage: widest {widest}, shared {shared}"
        );
    }
}
