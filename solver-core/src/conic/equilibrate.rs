//! Ruiz equilibration of the KKT data.
//!
//! Finds diagonal `D` (variables), `E` (constraint rows) and a cost scale
//! `c` so that the scaled data `c D P D`, `c D q`, `E [A; G] D`, `E [b; h]`
//! have columns and rows of comparable infinity norm. Within a second-order
//! cone `E` is constant, so the cone is preserved.

use super::cones::Cones;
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

fn clamp_scale<F: Float>(norm: F, lo: F, hi: F) -> F {
    if !(norm > F::ZERO) || !norm.is_finite() {
        return F::ONE;
    }
    (F::ONE / norm.sqrt()).max(lo).min(hi)
}

/// Runs Ruiz passes in place on `sc` (which starts as a copy of the data,
/// `D = E = 1`, `c = 1`). `dwork` (n) and `ework` (p + m) are scratch.
#[allow(clippy::too_many_arguments)]
pub(crate) fn equilibrate<F: Float>(
    st: &Structure<'_, F>,
    cones: &Cones<'_>,
    p_rows: usize,
    sc: &mut Scaled<'_, F>,
    dwork: &mut [F],
    ework: &mut [F],
    passes: usize,
    min_scaling: F,
    max_scaling: F,
) {
    let lo = min_scaling;
    let hi = max_scaling;
    for _ in 0..passes {
        for v in dwork.iter_mut() {
            *v = F::ZERO;
        }
        for v in ework.iter_mut() {
            *v = F::ZERO;
        }
        // column norms over [P; A; G] and row norms over [A; G]
        if let Some(p) = &st.p {
            for_each_entry(p, |t, r, j| {
                let v = sc.p.get(t).copied().unwrap_or(F::ZERO).abs();
                if let Some(x) = dwork.get_mut(j) {
                    *x = x.max(v);
                }
                if let Some(x) = dwork.get_mut(r) {
                    *x = x.max(v);
                }
            });
        }
        for_each_entry(&st.a, |t, r, j| {
            let v = sc.a.get(t).copied().unwrap_or(F::ZERO).abs();
            if let Some(x) = dwork.get_mut(j) {
                *x = x.max(v);
            }
            if let Some(x) = ework.get_mut(r) {
                *x = x.max(v);
            }
        });
        for_each_entry(&st.g, |t, r, j| {
            let v = sc.g.get(t).copied().unwrap_or(F::ZERO).abs();
            if let Some(x) = dwork.get_mut(j) {
                *x = x.max(v);
            }
            if let Some(x) = ework.get_mut(p_rows + r) {
                *x = x.max(v);
            }
        });
        for v in dwork.iter_mut() {
            *v = clamp_scale(*v, lo, hi);
        }
        for v in ework.iter_mut() {
            *v = clamp_scale(*v, lo, hi);
        }
        // one scaling per second-order cone: the mean over the block
        let mut off = p_rows + cones.l;
        for &q in cones.soc {
            if let Some(blk) = ework.get_mut(off..off + q) {
                let mut mean = F::ZERO;
                for v in blk.iter() {
                    mean += *v;
                }
                mean /= F::from_usize(q.max(1));
                for v in blk.iter_mut() {
                    *v = mean;
                }
            }
            off += q;
        }
        apply(st, p_rows, sc, dwork, ework);
    }
    // cost scaling
    let n = sc.q.len();
    let mut pnorm = F::ZERO;
    if let Some(p) = &st.p {
        for v in dwork.iter_mut() {
            *v = F::ZERO;
        }
        for_each_entry(p, |t, r, j| {
            let v = sc.p.get(t).copied().unwrap_or(F::ZERO).abs();
            if let Some(x) = dwork.get_mut(j) {
                *x = x.max(v);
            }
            if let Some(x) = dwork.get_mut(r) {
                *x = x.max(v);
            }
        });
        for v in dwork.iter() {
            pnorm += *v;
        }
        pnorm /= F::from_usize(n.max(1));
    }
    let qnorm = super::linalg::norm_inf(sc.q);
    let scale = pnorm.max(qnorm);
    let ctmp = if scale > F::ZERO && scale.is_finite() {
        (F::ONE / scale).max(lo).min(hi)
    } else {
        F::ONE
    };
    for v in sc.p.iter_mut() {
        *v *= ctmp;
    }
    for v in sc.q.iter_mut() {
        *v *= ctmp;
    }
    sc.c = ctmp;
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
