//! Dense vector kernels and sparse matrix-vector products on slices.
//!
//! Indices that come from a pattern are read through `get`, so a corrupted
//! pattern cannot cause an out-of-bounds panic (patterns are validated
//! before use, so the fallback branches are never taken in practice).

use super::pattern::CscRef;
use crate::float::Float;

/// `x'y`.
#[inline]
pub(crate) fn dot<F: Float>(x: &[F], y: &[F]) -> F {
    let mut acc = F::ZERO;
    for (a, b) in x.iter().zip(y) {
        acc += *a * *b;
    }
    acc
}

/// `Float::max` up to ties (`a` on a NaN, as there): one compare and
/// select, which maps to a single max instruction instead of a branch.
#[inline(always)]
pub(crate) fn larger<F: Float>(m: F, a: F) -> F {
    if m > a { m } else { a }
}

/// `||x||_inf`.
#[inline]
pub(crate) fn norm_inf<F: Float>(x: &[F]) -> F {
    x.iter().fold(F::ZERO, |m, v| larger(m, v.abs()))
}

/// `||diag(d) x||_inf`.
#[inline]
pub(crate) fn norm_inf_scaled<F: Float>(x: &[F], d: &[F]) -> F {
    x.iter()
        .zip(d)
        .fold(F::ZERO, |m, (v, s)| larger(m, (*v * *s).abs()))
}

/// `||x / d||_inf` elementwise.
#[inline]
pub(crate) fn norm_inf_unscaled<F: Float>(x: &[F], d: &[F]) -> F {
    x.iter()
        .zip(d)
        .fold(F::ZERO, |m, (v, s)| larger(m, (*v / *s).abs()))
}

/// `y = a x + y`.
#[inline]
pub(crate) fn axpy<F: Float>(a: F, x: &[F], y: &mut [F]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * *xi;
    }
}

/// `y = x + a v`, in one pass (the values of a copy and an [`axpy`]).
#[inline]
pub(crate) fn sum_scaled<F: Float>(x: &[F], a: F, v: &[F], y: &mut [F]) {
    for ((yi, xi), vi) in y.iter_mut().zip(x).zip(v) {
        *yi = *xi + a * *vi;
    }
}

/// `y = x`.
#[inline]
pub(crate) fn copy<F: Float>(x: &[F], y: &mut [F]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi = *xi;
    }
}

/// `y = a`.
#[inline]
pub(crate) fn fill<F: Float>(y: &mut [F], a: F) {
    for yi in y.iter_mut() {
        *yi = a;
    }
}

/// `y = a x`.
#[inline]
pub(crate) fn scale_into<F: Float>(a: F, x: &[F], y: &mut [F]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi = a * *xi;
    }
}

/// True when every entry is finite.
#[inline]
pub(crate) fn all_finite<F: Float>(x: &[F]) -> bool {
    x.iter().all(|v| v.is_finite())
}

/// `y += M v` for a matrix with the structure of `m` and values `vals`.
pub(crate) fn csc_gaxpy<F: Float>(m: &CscRef<'_, F>, vals: &[F], v: &[F], y: &mut [F]) {
    for (j, w) in m.colptr.windows(2).enumerate() {
        let vj = match v.get(j) {
            Some(x) => *x,
            None => return,
        };
        if vj == F::ZERO {
            continue;
        }
        let (Some(rows), Some(vs)) = (m.rowval.get(w[0]..w[1]), vals.get(w[0]..w[1])) else {
            return;
        };
        for (r, a) in rows.iter().zip(vs) {
            if let Some(yr) = y.get_mut(*r) {
                *yr += *a * vj;
            }
        }
    }
}

/// `y += M' v` for a matrix with the structure of `m` and values `vals`.
pub(crate) fn csc_gatxpy<F: Float>(m: &CscRef<'_, F>, vals: &[F], v: &[F], y: &mut [F]) {
    for (w, yj) in m.colptr.windows(2).zip(y.iter_mut()) {
        let (Some(rows), Some(vs)) = (m.rowval.get(w[0]..w[1]), vals.get(w[0]..w[1])) else {
            return;
        };
        let mut acc = F::ZERO;
        for (r, a) in rows.iter().zip(vs) {
            acc += *a * v.get(*r).copied().unwrap_or(F::ZERO);
        }
        *yj += acc;
    }
}

/// `y += M v` for a symmetric `M` given by its upper triangle.
pub(crate) fn sym_gaxpy<F: Float>(m: &CscRef<'_, F>, vals: &[F], v: &[F], y: &mut [F]) {
    for (j, w) in m.colptr.windows(2).enumerate() {
        let vj = v.get(j).copied().unwrap_or(F::ZERO);
        let (Some(rows), Some(vs)) = (m.rowval.get(w[0]..w[1]), vals.get(w[0]..w[1])) else {
            return;
        };
        let mut acc = F::ZERO;
        for (r, a) in rows.iter().zip(vs) {
            let i = *r;
            if i == j {
                acc += *a * vj;
            } else {
                if let Some(yi) = y.get_mut(i) {
                    *yi += *a * vj;
                }
                acc += *a * v.get(i).copied().unwrap_or(F::ZERO);
            }
        }
        if let Some(yj) = y.get_mut(j) {
            *yj += acc;
        }
    }
}
