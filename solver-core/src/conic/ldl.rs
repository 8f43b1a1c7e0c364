//! Numeric `L D L'` factorization and triangular solves over a static
//! pattern (up-looking, row by row).
//!
//! Row `k` of `L` solves `L(0:k,0:k) D l = K(0:k, k)`; the nonzeros of that
//! row and their slots in `L` are listed in the pattern, so the numeric loop
//! does no symbolic work at all. Entries of column `j` above row `k` are
//! exactly those stored before the slot of `(k, j)`, because rows are sorted.
//!
//! Columns of one fundamental supernode (`KktPattern::l_snode`) share their
//! rows below the supernode; the factorization and the forward sweep of the
//! paired solve walk them in blocks of up to [`BLOCK`] columns, so every
//! shared row is loaded and stored once per block instead of once per
//! column. Each entry still receives its updates one by one in column
//! order, so the results are those of the column kernels.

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
    let kkt_cols = pat.kkt_colptr.get(..=nk)?.windows(2);
    let l_rows = pat.lrow_ptr.get(..=nk)?.windows(2);
    let d = d.get_mut(..nk)?;
    for (k, ((kw, lw), dk_out)) in kkt_cols.zip(l_rows).zip(d.iter_mut()).enumerate() {
        // the column ends with its diagonal (checked with the pattern)
        let last = kw[1].checked_sub(1)?;
        let mut dk = *kval.get(last)?;
        let rows = pat.kkt_rowval.get(kw[0]..last)?;
        for (r, v) in rows.iter().zip(kval.get(kw[0]..last)?) {
            if let Some(yr) = y.get_mut(*r) {
                *yr = *v;
            }
        }
        let cols = pat.lrow_col.get(lw[0]..lw[1])?;
        let poss = pat.lrow_pos.get(lw[0]..lw[1])?;
        // the pivots before k, and k's own
        let (dinv_done, dinv_k) = dinv.split_at_mut_checked(k)?;
        let dinv = &*dinv_done;
        if pat.l_snode.is_empty() {
            for (&j, &pos) in cols.iter().zip(poss) {
                dk -= eliminate_column(pat, j, pos, lx, dinv, y)?;
            }
        } else {
            let mut t = 0;
            while let (Some(&j), Some(&pos)) = (cols.get(t), poss.get(t)) {
                // row k holds every column of j's supernode up to itself
                let end = pat.l_snode.get(j).map_or(0, |&e| e.min(k));
                if end > j + 1 {
                    let run = poss.get(t..t + (end - j))?;
                    eliminate_supernode(pat, j, run, lx, dinv, y, &mut dk)?;
                    t += end - j;
                } else {
                    dk -= eliminate_column(pat, j, pos, lx, dinv, y)?;
                    t += 1;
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
        *dk_out = dk;
        *dinv_k.first_mut()? = F::ONE / dk;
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
/// factored, `run` holding the slots of `L(k, j..)`, in blocks of up to
/// [`BLOCK`] columns: the block's own unit lower triangle on its entries of
/// `y`, then every row its columns hold above `k` (the rest of the run's
/// triangle and the rows the supernode shares below it). Stores the block's
/// entries of row `k` and subtracts their contributions from the pivot `dk`.
///
/// Column `c` of a supernode ending at `e` stores rows `c + 1 .. e` first,
/// then the shared rows, so the rows a block's columns hold above `k`, past
/// the block, are those its last column stores before `L(k, c)`.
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
    let rowval = pat.l_rowval;
    let mut q = 0;
    while q < w {
        let b = (w - q).min(BLOCK);
        let (cp, run) = (cp.get(q..q + b)?, run.get(q..q + b)?);
        let jq = j + q;
        match b {
            8 => eliminate_block::<F, 8>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            7 => eliminate_block::<F, 7>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            6 => eliminate_block::<F, 6>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            5 => eliminate_block::<F, 5>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            4 => eliminate_block::<F, 4>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            3 => eliminate_block::<F, 3>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            2 => eliminate_block::<F, 2>(rowval, jq, cp, run, lx, dinv, y, dk)?,
            _ => eliminate_block::<F, 1>(rowval, jq, cp, run, lx, dinv, y, dk)?,
        }
        q += b;
    }
    Some(())
}

/// One block of [`eliminate_supernode`]: columns `j..j + B`, their column
/// pointers `cp` and row-`k` slots `run` (`B` entries each), with the
/// factor's row indices `l_rowval`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn eliminate_block<F: Float, const B: usize>(
    l_rowval: &[usize],
    j: usize,
    cp: &[usize],
    run: &[usize],
    lx: &mut [F],
    dinv: &[F],
    y: &mut [F],
    dk: &mut F,
) -> Option<()> {
    let cp: &[usize; B] = cp.try_into().ok()?;
    let run: &[usize; B] = run.try_into().ok()?;
    let c_last = cp[B - 1];
    let p_last = run[B - 1];
    let n = p_last.checked_sub(c_last)?;
    let rows = l_rowval.get(c_last..p_last)?;
    let mut v = [F::ZERO; B];
    let mut seg: [&[F]; B] = [&[]; B];
    {
        // column j + a holds the block's own triangle (rows j + a + 1 ..
        // j + B) and then the rows of the block's last column
        let ys: &mut [F; B] = y.get_mut(j..j + B)?.try_into().ok()?;
        for a in 0..B {
            let c = cp[a];
            let col = lx.get(c..c + (B - 1 - a) + n)?;
            let (own, s) = col.split_at_checked(B - 1 - a)?;
            seg[a] = s;
            let va = ys[a];
            for (t, l) in ys[a + 1..].iter_mut().zip(own) {
                *t -= *l * va;
            }
            v[a] = va;
        }
    }
    // two independent rows at a time, each receiving the columns in order
    let (pairs, odd) = rows.as_chunks::<2>();
    let mut seg2: [&[[F; 2]]; B] = [&[]; B];
    for (s2, s) in seg2.iter_mut().zip(&seg) {
        *s2 = s.as_chunks::<2>().0;
    }
    for (i, &[r0, r1]) in pairs.iter().enumerate() {
        let (Some(&t0), Some(&t1)) = (y.get(r0), y.get(r1)) else {
            return None;
        };
        let mut acc = [t0, t1];
        for (s, &va) in seg2.iter().zip(&v) {
            let l = s.get(i).copied().unwrap_or([F::ZERO; 2]);
            acc[0] -= l[0] * va;
            acc[1] -= l[1] * va;
        }
        *y.get_mut(r0)? = acc[0];
        *y.get_mut(r1)? = acc[1];
    }
    if let Some(t) = odd.first().and_then(|&r| y.get_mut(r)) {
        let mut acc = *t;
        for (s, &va) in seg.iter().zip(&v) {
            acc -= s.last().copied().unwrap_or(F::ZERO) * va;
        }
        *t = acc;
    }
    let ys: &mut [F; B] = y.get_mut(j..j + B)?.try_into().ok()?;
    let dv: &[F; B] = dinv.get(j..j + B)?.try_into().ok()?;
    for (((t, &va), &di), &pos) in ys.iter_mut().zip(&v).zip(dv).zip(run) {
        *t = F::ZERO;
        let lki = va * di;
        *lx.get_mut(pos)? = lki;
        *dk -= lki * va;
    }
    Some(())
}

/// Columns per block of the supernodal kernel.
const BLOCK: usize = 8;

/// Column `j` of `L` as (row indices, values), consuming the columns from
/// the front of `rows`/`vals`; the pattern's column pointers start at zero
/// and are monotone ([`KktPattern::check`]), so columns are contiguous.
#[inline(always)]
fn next_column<'a, F>(
    rows: &mut &'a [usize],
    vals: &mut &'a [F],
    len: usize,
) -> Option<(&'a [usize], &'a [F])> {
    let (r, rr) = rows.split_at_checked(len)?;
    let (v, vr) = vals.split_at_checked(len)?;
    *rows = rr;
    *vals = vr;
    Some((r, v))
}

/// As [`next_column`], consuming the columns from the back.
#[inline(always)]
fn prev_column<'a, F>(
    rows: &mut &'a [usize],
    vals: &mut &'a [F],
    len: usize,
) -> Option<(&'a [usize], &'a [F])> {
    let (rr, r) = rows.split_at_checked(rows.len().checked_sub(len)?)?;
    let (vr, v) = vals.split_at_checked(vals.len().checked_sub(len)?)?;
    *rows = rr;
    *vals = vr;
    Some((r, v))
}

/// The factor's column pointers, row indices and values, of one length each.
fn factor_slices<'a, F>(
    pat: &KktPattern<'a>,
    lx: &'a [F],
) -> Option<(&'a [usize], &'a [usize], &'a [F])> {
    let nk = pat.dims.kkt_dim();
    let colptr = pat.l_colptr.get(..=nk)?;
    let nnz = *colptr.last()?;
    (colptr.first() == Some(&0)).then_some(())?;
    Some((colptr, pat.l_rowval.get(..nnz)?, lx.get(..nnz)?))
}

/// Solves `L D L' x = b` in place (permuted ordering).
#[inline(never)]
pub(crate) fn solve_in_place<F: Float>(pat: &KktPattern<'_>, lx: &[F], dinv: &[F], x: &mut [F]) {
    let nk = pat.dims.kkt_dim();
    let (Some((colptr, rowval, lxs)), Some(x), Some(dinv)) =
        (factor_slices(pat, lx), x.get_mut(..nk), dinv.get(..nk))
    else {
        return;
    };
    let (mut rows_left, mut vals_left) = (rowval, lxs);
    for (j, w) in colptr.windows(2).enumerate() {
        let Some((rows, vals)) =
            next_column(&mut rows_left, &mut vals_left, w[1].wrapping_sub(w[0]))
        else {
            return;
        };
        let xj = x.get(j).copied().unwrap_or(F::ZERO);
        if xj == F::ZERO {
            continue;
        }
        for (r, l) in rows.iter().zip(vals) {
            if let Some(xr) = x.get_mut(*r) {
                *xr -= *l * xj;
            }
        }
    }
    // diagonal and backward substitution in one sweep
    let (mut rows_left, mut vals_left) = (rowval, lxs);
    for (j, (w, &dj)) in colptr.windows(2).zip(dinv).enumerate().rev() {
        let Some((rows, vals)) =
            prev_column(&mut rows_left, &mut vals_left, w[1].wrapping_sub(w[0]))
        else {
            return;
        };
        let mut acc = x.get(j).copied().unwrap_or(F::ZERO) * dj;
        for (r, l) in rows.iter().zip(vals) {
            if let Some(&xr) = x.get(*r) {
                acc -= *l * xr;
            }
        }
        if let Some(xj) = x.get_mut(j) {
            *xj = acc;
        }
    }
}

/// Solves `L D L' X = B` in place for two right-hand sides stored
/// interleaved (`xx[2i]` is the first, `xx[2i + 1]` the second), so every
/// factor entry and index is loaded once for both.
#[inline(never)]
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
    // one pair per position
    let xx = xx.as_chunks_mut::<2>().0;
    let Some(colptr) = pat.l_colptr.get(..=nk) else {
        return;
    };
    let mut j = 0;
    while j < nk {
        let e = pat.l_snode.get(j).map_or(j + 1, |&e| e.clamp(j + 1, nk));
        if e == j + 1 {
            forward_column_pair(pat, colptr, lx, xx, j);
            j = e;
            continue;
        }
        let mut q = j;
        while q < e {
            let b = (e - q).min(BLOCK);
            let done = match b {
                8 => forward_block_pair::<F, 8>(pat, colptr, lx, xx, q),
                7 => forward_block_pair::<F, 7>(pat, colptr, lx, xx, q),
                6 => forward_block_pair::<F, 6>(pat, colptr, lx, xx, q),
                5 => forward_block_pair::<F, 5>(pat, colptr, lx, xx, q),
                4 => forward_block_pair::<F, 4>(pat, colptr, lx, xx, q),
                3 => forward_block_pair::<F, 3>(pat, colptr, lx, xx, q),
                2 => forward_block_pair::<F, 2>(pat, colptr, lx, xx, q),
                _ => forward_block_pair::<F, 1>(pat, colptr, lx, xx, q),
            };
            if done.is_none() {
                return;
            }
            q += b;
        }
        j = e;
    }
    for (j, w) in colptr.windows(2).enumerate().rev() {
        let (Some(rows), Some(vals)) = (pat.l_rowval.get(w[0]..w[1]), lx.get(w[0]..w[1])) else {
            return;
        };
        let d = dinv.get(j).copied().unwrap_or(F::ZERO);
        let Some(&[a0, b0]) = xx.get(j) else {
            return;
        };
        let (mut a, mut b) = (a0 * d, b0 * d);
        for (r, l) in rows.iter().zip(vals) {
            if let Some(p) = xx.get(*r) {
                a -= *l * p[0];
                b -= *l * p[1];
            }
        }
        if let Some(p) = xx.get_mut(j) {
            *p = [a, b];
        }
    }
}

/// Forward substitution with column `j` of `L` for two interleaved
/// right-hand sides, skipped when both entries of `x_j` are zero.
#[inline(always)]
fn forward_column_pair<F: Float>(
    pat: &KktPattern<'_>,
    colptr: &[usize],
    lx: &[F],
    xx: &mut [[F; 2]],
    j: usize,
) {
    let Some(&[a, b]) = xx.get(j) else {
        return;
    };
    if a == F::ZERO && b == F::ZERO {
        return;
    }
    let (Some(&c0), Some(&c1)) = (colptr.get(j), colptr.get(j + 1)) else {
        return;
    };
    let (Some(rows), Some(vals)) = (pat.l_rowval.get(c0..c1), lx.get(c0..c1)) else {
        return;
    };
    for (r, l) in rows.iter().zip(vals) {
        if let Some(p) = xx.get_mut(*r) {
            p[0] -= *l * a;
            p[1] -= *l * b;
        }
    }
}

/// Forward substitution with the supernode columns `j..j + B` (all of one
/// supernode) for two interleaved right-hand sides: their own unit
/// triangle, then the rows of the block's last column, which every column
/// of the block holds after its part of the triangle. Each entry receives
/// the columns in order, as from [`forward_column_pair`]; a block whose
/// entries of `xx` are all zero is skipped.
#[inline(always)]
fn forward_block_pair<F: Float, const B: usize>(
    pat: &KktPattern<'_>,
    colptr: &[usize],
    lx: &[F],
    xx: &mut [[F; 2]],
    j: usize,
) -> Option<()> {
    let cp = colptr.get(j..=j + B)?;
    let mut v = [[F::ZERO; 2]; B];
    {
        let xs = xx.get_mut(j..j + B)?;
        for a in 0..B {
            let c = *cp.get(a)?;
            let own = lx.get(c..c + (B - 1 - a))?;
            let (head, tail) = xs.split_at_mut_checked(a + 1)?;
            let va = *head.get(a)?;
            if va != [F::ZERO; 2] {
                for (t, l) in tail.iter_mut().zip(own) {
                    t[0] -= *l * va[0];
                    t[1] -= *l * va[1];
                }
            }
            *v.get_mut(a)? = va;
        }
    }
    if v.iter().all(|va| *va == [F::ZERO; 2]) {
        return Some(());
    }
    let c_last = *cp.get(B - 1)?;
    let n = cp.get(B)?.checked_sub(c_last)?;
    let rows = pat.l_rowval.get(c_last..c_last + n)?;
    let mut seg: [&[F]; B] = [&[]; B];
    for (a, s) in seg.iter_mut().enumerate() {
        let start = cp.get(a)? + (B - 1 - a);
        *s = lx.get(start..start + n)?;
    }
    for (i, &r) in rows.iter().enumerate() {
        if let Some(p) = xx.get_mut(r) {
            let (mut t0, mut t1) = (p[0], p[1]);
            for (s, va) in seg.iter().zip(&v) {
                let l = s.get(i).copied().unwrap_or(F::ZERO);
                t0 -= l * va[0];
                t1 -= l * va[1];
            }
            *p = [t0, t1];
        }
    }
    Some(())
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

    fn factor_with<F: Float>(d: &Symbolic, snode: &[usize], kval: &[F]) -> (Vec<F>, Vec<F>) {
        let nk = d.nk;
        let (mut lx, mut dd, mut dinv, mut y) = (
            vec![F::ZERO; d.l_rowval.len()],
            vec![F::ZERO; nk],
            vec![F::ZERO; nk],
            vec![F::ZERO; nk],
        );
        factor(
            &d.pattern(snode),
            kval,
            |_| true,
            &mut lx,
            &mut dd,
            &mut dinv,
            &mut y,
            F::from_f64(1e-14),
            F::from_f64(1e-7),
        )
        .expect("finite pivots");
        (lx, dd)
    }

    /// Blocks of the supernodal factorization whose rows above the row
    /// being factored are odd in number (the single-row tail of the
    /// two-row loop), following [`factor`]'s walk.
    fn odd_shared_blocks(d: &Symbolic, snode: &[usize]) -> usize {
        let mut odd = 0;
        for k in 0..d.nk {
            let cols = &d.lrow_col[d.lrow_ptr[k]..d.lrow_ptr[k + 1]];
            let poss = &d.lrow_pos[d.lrow_ptr[k]..d.lrow_ptr[k + 1]];
            let mut t = 0;
            while t < cols.len() {
                let j = cols[t];
                let end = snode[j].min(k);
                if end <= j + 1 {
                    t += 1;
                    continue;
                }
                let mut q = j;
                while q < end {
                    let last = (q + BLOCK).min(end) - 1;
                    let n = poss[t + (last - j)] - d.l_colptr[last];
                    odd += n % 2;
                    q = last + 1;
                }
                t += end - j;
            }
        }
        odd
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
        let mut odd = 0;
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
            odd += odd_shared_blocks(&d, &snode);
            let blocked = factor_with(&d, &snode, &kval);
            // the column kernel (no map) and a map of single columns
            let column = factor_with(&d, &[], &kval);
            let single = factor_with(&d, &singles, &kval);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            // the same in single precision
            let kval32: Vec<f32> = kval.iter().map(|&v| v as f32).collect();
            let blocked32 = factor_with(&d, &snode, &kval32);
            let column32 = factor_with(&d, &[], &kval32);
            let bits32 = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits32(&blocked32.0),
                bits32(&column32.0),
                "f32 L, case {case}"
            );
            assert_eq!(
                bits32(&blocked32.1),
                bits32(&column32.1),
                "f32 D, case {case}"
            );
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
            widest >= 8 && shared >= 20 && odd >= 20,
            "coverage: widest {widest}, shared {shared}, odd row counts {odd}"
        );
    }

    /// A random symmetric pattern of `4 + case % 23` rows and values of a
    /// diagonally dominant matrix on it.
    fn random_case(case: usize, state: &mut u64) -> (Symbolic, Vec<f64>) {
        let nk = 4 + case % 23;
        let density = [0.08, 0.15, 0.3, 0.6, 1.0][case % 5];
        let mut entries = Vec::new();
        for c in 0..nk {
            for r in 0..c {
                if lcg(state) < density {
                    entries.push((r, c));
                }
            }
        }
        let d = Symbolic::new(nk, &entries);
        let mut kval = Vec::new();
        for k in 0..nk {
            for &r in &d.kkt_rowval[d.kkt_colptr[k]..d.kkt_colptr[k + 1]] {
                kval.push(if r == k {
                    nk as f64 + lcg(state)
                } else {
                    2.0 * lcg(state) - 1.0
                });
            }
        }
        (d, kval)
    }

    #[test]
    fn supernodal_pair_solve_matches_the_column_sweeps() {
        let mut state = 11u64;
        let mut blocked = 0;
        for case in 0..60 {
            let (d, kval) = random_case(case, &mut state);
            let nk = d.nk;
            let mut snode = vec![0; nk];
            fundamental_supernodes(&d.l_colptr, &d.l_rowval, &mut snode);
            blocked += (0..nk).filter(|&j| snode[j] > j + 1).count();
            let (lx, dd) = factor_with(&d, &snode, &kval);
            let dinv: Vec<f64> = dd.iter().map(|v| 1.0 / v).collect();
            // right-hand sides with zero entries and a zero stretch
            let mut rhs = vec![0.0; 2 * nk];
            for (i, v) in rhs.iter_mut().enumerate() {
                let zero = i % 5 == 1 || (case % 3 == 0 && i / 2 >= nk / 3 && i / 2 < nk / 2);
                if !zero {
                    *v = 2.0 * lcg(&mut state) - 1.0;
                }
            }
            let mut by_blocks = rhs.clone();
            solve_pair_in_place(&d.pattern(&snode), &lx, &dinv, &mut by_blocks);
            let mut by_columns = rhs.clone();
            solve_pair_in_place(&d.pattern(&[]), &lx, &dinv, &mut by_columns);
            for (col, (a, b)) in by_blocks.iter().zip(&by_columns).enumerate() {
                // equal values, equal bits unless zero (a zero's sign may differ)
                assert!(
                    a == b && (*a == 0.0 || a.to_bits() == b.to_bits()),
                    "case {case}, entry {col}: {a:e} vs {b:e}"
                );
            }
            // each right-hand side alone, by the single solve
            for side in 0..2 {
                let mut x: Vec<f64> = rhs.iter().skip(side).step_by(2).copied().collect();
                solve_in_place(&d.pattern(&snode), &lx, &dinv, &mut x);
                for (i, v) in x.iter().enumerate() {
                    assert_eq!(*v, by_columns[2 * i + side], "case {case}, side {side}");
                }
            }
        }
        assert!(blocked >= 100, "coverage: {blocked} supernode columns");
    }
}
