//! The normalized polynomial basis of one segment.
//!
//! A segment is `p(tau) = sum_k c_k tau^k`, `tau in [0, 1]`, `COEFFS`
//! coefficients, `D = COEFFS / 2` endpoint derivatives (orders `0..D`) at
//! each end. In normalized time the map from coefficients to the endpoint
//! derivatives, `dt = A c` with `dt = [p^(0..D)(0); p^(0..D)(1)]`, and the
//! cost `int_0^1 (p^(D))^2 dtau = c' Q c` do not depend on the duration. In
//! physical time, with `S = diag(T^e)` (`e` the derivative order of each
//! slot), the endpoint derivatives are `d = S^-1 dt` and the cost is
//! `T^(1 - 2D) d' S H S d` with `H = A^-T Q A^-1`.

// Dense small-matrix loops index several arrays at once, as in the
// textbook algorithms.
#![allow(clippy::needless_range_loop)]

use crate::float::Float;

use super::PolyError;

/// `k! / (k - j)!` (zero when `j > k`).
pub(crate) fn falling<F: Float>(k: usize, j: usize) -> F {
    if j > k {
        return F::ZERO;
    }
    let mut v = F::ONE;
    for i in 0..j {
        v *= F::from_usize(k - i);
    }
    v
}

/// `x^k` by repeated multiplication (`k` is small).
pub(crate) fn powi<F: Float>(x: F, k: usize) -> F {
    let mut v = F::ONE;
    for _ in 0..k {
        v *= x;
    }
    v
}

/// Constant matrices of the normalized basis for `COEFFS` coefficients.
#[derive(Clone, Copy, Debug)]
pub struct Basis<F, const COEFFS: usize> {
    /// `A^-1`: coefficients from normalized endpoint derivatives.
    pub a_inv: [[F; COEFFS]; COEFFS],
    /// `Q`: cost of the squared `D`-th derivative over `tau in [0, 1]`.
    pub q: [[F; COEFFS]; COEFFS],
    /// `H = A^-T Q A^-1`: the cost in normalized endpoint derivatives.
    pub h: [[F; COEFFS]; COEFFS],
}

impl<F: Float, const COEFFS: usize> Basis<F, COEFFS> {
    /// Number of endpoint derivatives per end, also the order of the
    /// minimized derivative.
    pub const DERIVS: usize = COEFFS / 2;

    /// Builds the matrices.
    ///
    /// # Errors
    /// [`PolyError::Order`] when `COEFFS` is odd or below 2;
    /// [`PolyError::Singular`] if the endpoint map cannot be inverted (it
    /// can be for every valid `COEFFS`; rounding aside).
    pub fn new() -> Result<Self, PolyError> {
        if COEFFS < 2 || !COEFFS.is_multiple_of(2) {
            return Err(PolyError::Order);
        }
        let d = Self::DERIVS;
        // the high half of A at tau = 1: rows j < D, columns D..COEFFS
        let mut hi = [[F::ZERO; COEFFS]; COEFFS];
        for (j, row) in hi.iter_mut().enumerate().take(d) {
            for (k, v) in row.iter_mut().enumerate().take(d) {
                *v = falling(d + k, j);
            }
        }
        let lu = Lu::<F, COEFFS>::factor(hi, d)?;
        let mut a_inv = [[F::ZERO; COEFFS]; COEFFS];
        for s in 0..COEFFS {
            // column s of A^-1: the coefficients for the unit derivative vector e_s
            let mut c = [F::ZERO; COEFFS];
            if let Some(v) = c.get_mut(s).filter(|_| s < d) {
                *v = F::ONE / falling::<F>(s, s);
            }
            let mut rhs = [F::ZERO; COEFFS];
            for (j, r) in rhs.iter_mut().enumerate().take(d) {
                let unit = if s == d + j { F::ONE } else { F::ZERO };
                let mut low = F::ZERO;
                for (k, &ck) in c.iter().enumerate().take(d) {
                    low += falling::<F>(k, j) * ck;
                }
                *r = unit - low;
            }
            let x = lu.solve(rhs);
            for (k, &v) in x.iter().enumerate().take(d) {
                if let Some(t) = c.get_mut(d + k) {
                    *t = v;
                }
            }
            for (row, &ck) in a_inv.iter_mut().zip(c.iter()) {
                if let Some(t) = row.get_mut(s) {
                    *t = ck;
                }
            }
        }
        let mut q = [[F::ZERO; COEFFS]; COEFFS];
        for (j, row) in q.iter_mut().enumerate().skip(d) {
            for (k, v) in row.iter_mut().enumerate().skip(d) {
                *v = falling::<F>(j, d) * falling::<F>(k, d) / F::from_usize(j + k + 1 - 2 * d);
            }
        }
        // H = A^-T Q A^-1
        let mut qa = [[F::ZERO; COEFFS]; COEFFS];
        for (i, row) in qa.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let mut acc = F::ZERO;
                for k in 0..COEFFS {
                    acc += q[i][k] * a_inv[k][j];
                }
                *v = acc;
            }
        }
        let mut h = [[F::ZERO; COEFFS]; COEFFS];
        for (i, row) in h.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let mut acc = F::ZERO;
                for k in 0..COEFFS {
                    acc += a_inv[k][i] * qa[k][j];
                }
                *v = acc;
            }
        }
        // exact symmetry
        for i in 0..COEFFS {
            for j in 0..i {
                let s = (h[i][j] + h[j][i]) * F::from_f64(0.5);
                h[i][j] = s;
                h[j][i] = s;
            }
        }
        Ok(Basis { a_inv, q, h })
    }

    /// Derivative order of endpoint slot `a` (`a mod D`).
    pub const fn slot_order(a: usize) -> usize {
        a % Self::DERIVS
    }
}

/// LU factorization with partial pivoting of the leading `n x n` block.
pub(crate) struct Lu<F, const N: usize> {
    lu: [[F; N]; N],
    piv: [usize; N],
    n: usize,
}

impl<F: Float, const N: usize> Lu<F, N> {
    pub(crate) fn factor(mut a: [[F; N]; N], n: usize) -> Result<Self, PolyError> {
        if n > N {
            return Err(PolyError::Dimension);
        }
        let mut piv = [0usize; N];
        for (i, p) in piv.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..n {
            let mut best = k;
            let mut big = F::ZERO;
            for (i, row) in a.iter().enumerate().take(n).skip(k) {
                if row[k].abs() > big {
                    big = row[k].abs();
                    best = i;
                }
            }
            if !(big > F::ZERO) || !big.is_finite() {
                return Err(PolyError::Singular);
            }
            a.swap(k, best);
            piv.swap(k, best);
            let pivot = a[k][k];
            for i in k + 1..n {
                let f = a[i][k] / pivot;
                a[i][k] = f;
                for j in k + 1..n {
                    let t = a[k][j];
                    a[i][j] -= f * t;
                }
            }
        }
        Ok(Lu { lu: a, piv, n })
    }

    pub(crate) fn solve(&self, b: [F; N]) -> [F; N] {
        let n = self.n;
        let mut x = [F::ZERO; N];
        for (xi, &p) in x.iter_mut().zip(self.piv.iter()).take(n) {
            *xi = b.get(p).copied().unwrap_or(F::ZERO);
        }
        for i in 0..n {
            for j in 0..i {
                let t = self.lu[i][j] * x[j];
                x[i] -= t;
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                let t = self.lu[i][j] * x[j];
                x[i] -= t;
            }
            x[i] /= self.lu[i][i];
        }
        x
    }
}
