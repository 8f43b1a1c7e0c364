//! Ruiz equilibration of the KKT data.
//!
//! Finds diagonal `D` (variables), `E` (constraint rows) and a cost scale
//! `c` so that the scaled data `c D P D`, `c D q`, `E [A; G] D`, `E [b; h]`
//! have columns and rows of comparable infinity norm. Within a second-order
//! cone `E` is constant, so the cone is preserved.

use super::cones::Cones;
use super::linalg::larger;
use super::pattern::CscRef;
use crate::float::Float;

/// Scaled data and the scalings (all borrowed).
pub(crate) struct Scaled<'w, F> {
    pub p: &'w mut [F],
    pub a: &'w mut [F],
    pub g: &'w mut [F],
    pub q: &'w mut [F],
    /// `[b; h]`.
    pub bh: &'w mut [F],
    pub d: &'w mut [F],
    pub e: &'w mut [F],
    pub c: F,
}

/// Structure of the matrices.
pub(crate) struct Structure<'a, F> {
    pub p: Option<CscRef<'a, F>>,
    pub a: CscRef<'a, F>,
    pub g: CscRef<'a, F>,
}

fn for_each_entry<F>(m: &CscRef<'_, F>, mut f: impl FnMut(usize, usize, usize)) {
    for (j, w) in m.colptr.windows(2).enumerate() {
        for t in w[0]..w[1] {
            if let Some(&r) = m.rowval.get(t) {
                f(t, r, j);
            }
        }
    }
}

/// `1/sqrt(norm)`, with zero (or non-finite) norms left unscaled, clipped so
/// that the cumulative scaling `current * result` stays within `[lo, hi]`.
fn ruiz_factor<F: Float>(norm: F, current: F, lo: F, hi: F) -> F {
    let f = if norm > F::ZERO && norm.is_finite() {
        F::ONE / norm.sqrt()
    } else {
        F::ONE
    };
    f.max(lo / current).min(hi / current)
}

fn column_norms<F: Float>(
    st: &Structure<'_, F>,
    sc: &Scaled<'_, F>,
    p_rows: usize,
    dwork: &mut [F],
    ework: &mut [F],
) {
    for v in dwork.iter_mut() {
        *v = F::ZERO;
    }
    for v in ework.iter_mut() {
        *v = F::ZERO;
    }
    if let Some(p) = &st.p {
        for_each_entry(p, |t, r, j| {
            let v = sc.p.get(t).copied().unwrap_or(F::ZERO).abs();
            if let Some(x) = dwork.get_mut(j) {
                *x = larger(*x, v);
            }
            if let Some(x) = dwork.get_mut(r) {
                *x = larger(*x, v);
            }
        });
    }
    for_each_entry(&st.a, |t, r, j| {
        let v = sc.a.get(t).copied().unwrap_or(F::ZERO).abs();
        if let Some(x) = dwork.get_mut(j) {
            *x = larger(*x, v);
        }
        if let Some(x) = ework.get_mut(r) {
            *x = larger(*x, v);
        }
    });
    for_each_entry(&st.g, |t, r, j| {
        let v = sc.g.get(t).copied().unwrap_or(F::ZERO).abs();
        if let Some(x) = dwork.get_mut(j) {
            *x = larger(*x, v);
        }
        if let Some(x) = ework.get_mut(p_rows + r) {
            *x = larger(*x, v);
        }
    });
}

/// Mean infinity norm of the columns of the (scaled, symmetric) `P`.
fn mean_col_norm_p<F: Float>(st: &Structure<'_, F>, sc: &Scaled<'_, F>, dwork: &mut [F]) -> F {
    let Some(p) = &st.p else {
        return F::ZERO;
    };
    for v in dwork.iter_mut() {
        *v = F::ZERO;
    }
    for_each_entry(p, |t, r, j| {
        let v = sc.p.get(t).copied().unwrap_or(F::ZERO).abs();
        if let Some(x) = dwork.get_mut(j) {
            *x = larger(*x, v);
        }
        if let Some(x) = dwork.get_mut(r) {
            *x = larger(*x, v);
        }
    });
    let mut sum = F::ZERO;
    for v in dwork.iter() {
        sum += *v;
    }
    sum / F::from_usize(dwork.len().max(1))
}

/// Runs Ruiz passes in place on `sc` (which starts as a copy of the data,
/// `D = E = 1`, `c = 1`); each pass also rescales the cost. Afterwards the
/// row scaling is made constant over each second-order cone (its mean), so
/// the cone is preserved. `dwork` (n) and `ework` (p + m) are scratch.
#[allow(clippy::too_many_arguments)]
pub(crate) fn equilibrate<F: Float>(
    st: &Structure<'_, F>,
    cones: &Cones<'_>,
    p_rows: usize,
    sc: &mut Scaled<'_, F>,
    dwork: &mut [F],
    ework: &mut [F],
    passes: usize,
    lo: F,
    hi: F,
) {
    for _ in 0..passes {
        column_norms(st, sc, p_rows, dwork, ework);
        for (v, d) in dwork.iter_mut().zip(sc.d.iter()) {
            *v = ruiz_factor(*v, *d, lo, hi);
        }
        for (v, e) in ework.iter_mut().zip(sc.e.iter()) {
            *v = ruiz_factor(*v, *e, lo, hi);
        }
        apply(st, p_rows, sc, dwork, ework);
        let pnorm = mean_col_norm_p(st, sc, dwork);
        let qnorm = super::linalg::norm_inf(sc.q);
        if pnorm > F::ZERO && qnorm > F::ZERO && pnorm.is_finite() && qnorm.is_finite() {
            let ctmp = (F::ONE / pnorm.max(qnorm)).max(lo / sc.c).min(hi / sc.c);
            for v in sc.p.iter_mut() {
                *v *= ctmp;
            }
            for v in sc.q.iter_mut() {
                *v *= ctmp;
            }
            sc.c *= ctmp;
        }
    }
    // rectify: one row scaling per second-order cone
    let mut changed = false;
    for v in dwork.iter_mut() {
        *v = F::ONE;
    }
    for v in ework.iter_mut() {
        *v = F::ONE;
    }
    let mut off = p_rows + cones.l;
    for &q in cones.soc {
        if let (Some(blk), Some(cur)) = (ework.get_mut(off..off + q), sc.e.get(off..off + q)) {
            let mut mean = F::ZERO;
            for v in cur.iter() {
                mean += *v;
            }
            mean /= F::from_usize(q.max(1));
            for (v, c) in blk.iter_mut().zip(cur) {
                *v = mean / *c;
            }
            changed = true;
        }
        off += q;
    }
    if changed {
        apply(st, p_rows, sc, dwork, ework);
    }
}

/// Scales the data by `delta` (columns) and `eps` (rows) and accumulates
/// them into `D` and `E`.
fn apply<F: Float>(
    st: &Structure<'_, F>,
    p_rows: usize,
    sc: &mut Scaled<'_, F>,
    delta: &[F],
    eps: &[F],
) {
    if let Some(p) = &st.p {
        for_each_entry(p, |t, r, j| {
            let s =
                delta.get(r).copied().unwrap_or(F::ONE) * delta.get(j).copied().unwrap_or(F::ONE);
            if let Some(v) = sc.p.get_mut(t) {
                *v *= s;
            }
        });
    }
    for_each_entry(&st.a, |t, r, j| {
        let s = eps.get(r).copied().unwrap_or(F::ONE) * delta.get(j).copied().unwrap_or(F::ONE);
        if let Some(v) = sc.a.get_mut(t) {
            *v *= s;
        }
    });
    for_each_entry(&st.g, |t, r, j| {
        let s = eps.get(p_rows + r).copied().unwrap_or(F::ONE)
            * delta.get(j).copied().unwrap_or(F::ONE);
        if let Some(v) = sc.g.get_mut(t) {
            *v *= s;
        }
    });
    for ((q, d), dl) in sc.q.iter_mut().zip(sc.d.iter_mut()).zip(delta) {
        *q *= *dl;
        *d *= *dl;
    }
    for ((b, e), el) in sc.bh.iter_mut().zip(sc.e.iter_mut()).zip(eps) {
        *b *= *el;
        *e *= *el;
    }
}
