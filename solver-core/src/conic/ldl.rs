//! Numeric `L D L'` factorization and triangular solves over a static
//! pattern (up-looking, row by row).
//!
//! Row `k` of `L` solves `L(0:k,0:k) D l = K(0:k, k)`; the nonzeros of that
//! row and their slots in `L` are listed in the pattern, so the numeric loop
//! does no symbolic work at all. Entries of column `j` above row `k` are
//! exactly those stored before the slot of `(k, j)`, because rows are sorted.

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
        for (&j, &pos) in cols.iter().zip(poss) {
            let yj = match y.get_mut(j) {
                Some(v) => core::mem::replace(v, F::ZERO),
                None => return None,
            };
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
            dk -= lkj * yj;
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
