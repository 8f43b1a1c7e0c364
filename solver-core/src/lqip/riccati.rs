//! The Newton step of the interior-point method as an unconstrained
//! linear-quadratic problem, solved by a Riccati recursion.
//!
//! ```text
//! minimize   sum_k 1/2 dx_k'(Q_k + D^x_k) dx_k + gx_k'dx_k + 1/2 du_k'(R + D^u_k) du_k + gu_k'du_k
//! subject to dx_{k+1} = A dx_k + B du_k + e_k,   dx_0 = 0
//! ```
//!
//! Factor (once per iteration, backward): with `P = P_{k+1}`,
//! `Quu = R + D^u_k + B'PB = L L'`, `Y_k = L^{-1} B'PA`,
//! `P_k = Q_k + D^x_k + A'PA - Y_k'Y_k`, and `P e_k` kept for the solves.
//! Solve (per right-hand side): backward `t = P e_k + p_{k+1}`,
//! `w_k = L^{-1}(gu_k + B't)`, `p_k = gx_k + A't - Y_k'w_k`; forward
//! `du_k = -L'^{-1}(Y_k dx_k + w_k)`, `dx_{k+1} = A dx_k + B du_k + e_k`;
//! costates `dl_k = (Q_k + D^x_k) dx_k + gx_k + A' dl_{k+1}`.

use super::{Model, axpy, dot, mat_vec};
use crate::float::Float;

/// The factor of one Newton system and its scratch blocks.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Riccati<T, const NX: usize, const NU: usize, const H: usize> {
    /// Cholesky factors `L_k` (lower triangle, row-major) of `Quu_k`.
    chol: [[[T; NU]; NU]; H],
    /// `Y_k = L_k^{-1} B'P_{k+1}A`.
    y: [[[T; NX]; NU]; H],
    /// `P_{k+1} e_k`.
    pe: [[T; NX]; H],
    /// `w_k` of the last solve.
    w: [[T; NU]; H],
    /// Cost-to-go matrix of the recursion.
    p: [[T; NX]; NX],
    /// `A'P`, then `PA`.
    scratch: [[T; NX]; NX],
    scratch_t: [[T; NX]; NX],
}

/// `A'` and `B'` of the model, kept beside it for row-oriented products.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Transposed<T, const NX: usize, const NU: usize> {
    pub at: [[T; NX]; NX],
    pub bt: [[T; NX]; NU],
}

impl<T: Float, const NX: usize, const NU: usize> Transposed<T, NX, NU> {
    pub const ZERO: Self = Transposed {
        at: [[T::ZERO; NX]; NX],
        bt: [[T::ZERO; NX]; NU],
    };

    pub fn set(&mut self, model: &Model<T, NX, NU>) {
        self.at = super::transpose(&model.a);
        self.bt = super::transpose(&model.b);
    }
}

/// `out = A' M` with `at = A'`, skipping exact zeros of `A'`.
#[inline(always)]
fn at_times<T: Float, const NX: usize>(
    at: &[[T; NX]; NX],
    m: &[[T; NX]; NX],
    out: &mut [[T; NX]; NX],
) {
    for (out_row, at_row) in out.iter_mut().zip(at) {
        *out_row = [T::ZERO; NX];
        for (a, m_row) in at_row.iter().zip(m) {
            if *a != T::ZERO {
                axpy(out_row, *a, m_row);
            }
        }
    }
}

/// `v' = A'v` with `at = A'`, skipping exact zeros.
#[inline(always)]
fn at_vec<T: Float, const NX: usize>(at: &[[T; NX]; NX], v: &[T; NX]) -> [T; NX] {
    mat_vec(at, v)
}

/// Solves `L y = b` in place (`L` lower triangular, row-major).
#[inline(always)]
fn forward_sub<T: Float, const NU: usize>(l: &[[T; NU]; NU], b: &mut [T; NU]) {
    for i in 0..NU {
        let mut s = b[i];
        for j in 0..i {
            s -= l[i][j] * b[j];
        }
        b[i] = s / l[i][i];
    }
}

/// Solves `L' y = b` in place.
#[inline(always)]
fn backward_sub<T: Float, const NU: usize>(l: &[[T; NU]; NU], b: &mut [T; NU]) {
    for i in (0..NU).rev() {
        let mut s = b[i];
        for j in i + 1..NU {
            s -= l[j][i] * b[j];
        }
        b[i] = s / l[i][i];
    }
}

/// In-place Cholesky `M = L L'` of a symmetric matrix (lower triangle
/// read, `L` written there, upper triangle zeroed). False when a pivot is
/// not positive or not finite.
#[inline(always)]
fn cholesky<T: Float, const NU: usize>(m: &mut [[T; NU]; NU]) -> bool {
    for j in 0..NU {
        let mut d = m[j][j];
        for k in 0..j {
            d -= m[j][k] * m[j][k];
        }
        if !(d > T::ZERO) || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        m[j][j] = d;
        for i in j + 1..NU {
            let mut s = m[i][j];
            for k in 0..j {
                s -= m[i][k] * m[j][k];
            }
            m[i][j] = s / d;
        }
        for k in j + 1..NU {
            m[j][k] = T::ZERO;
        }
    }
    true
}

impl<T: Float, const NX: usize, const NU: usize, const H: usize> Riccati<T, NX, NU, H> {
    pub const ZERO: Self = Riccati {
        chol: [[[T::ZERO; NU]; NU]; H],
        y: [[[T::ZERO; NX]; NU]; H],
        pe: [[T::ZERO; NX]; H],
        w: [[T::ZERO; NU]; H],
        p: [[T::ZERO; NX]; NX],
        scratch: [[T::ZERO; NX]; NX],
        scratch_t: [[T::ZERO; NX]; NX],
    };

    /// Backward recursion for the barrier diagonals `dx` (of `x_1..x_H`),
    /// `du` (of `u_0..u_{H-1}`) and the dynamics residuals `e`. False when
    /// an input block is not positive definite.
    pub fn factor(
        &mut self,
        model: &Model<T, NX, NU>,
        tr: &Transposed<T, NX, NU>,
        dx: &[[T; NX]; H],
        du: &[[T; NU]; H],
        e: &[[T; NX]; H],
    ) -> bool {
        self.p = model.q_terminal;
        if let Some(d) = dx.last() {
            add_diag(&mut self.p, d);
        }
        for k in (0..H).rev() {
            // P = P_{k+1}
            self.pe[k] = mat_vec(&self.p, &e[k]);
            // Y0 = B'P (rows of P are its columns: P is symmetric)
            let mut y0 = [[T::ZERO; NX]; NU];
            for (y_row, bt_row) in y0.iter_mut().zip(&tr.bt) {
                for (b, p_row) in bt_row.iter().zip(&self.p) {
                    axpy(y_row, *b, p_row);
                }
            }
            // Quu = R + D^u + B'PB
            let mut quu = model.r;
            for (c, (q_row, y_row)) in quu.iter_mut().zip(&y0).enumerate() {
                for (qd, bt_row) in q_row.iter_mut().zip(&tr.bt) {
                    *qd += dot(y_row, bt_row);
                }
                q_row[c] += du[k][c];
            }
            if !cholesky(&mut quu) {
                return false;
            }
            // Qux = B'PA = Y0 A, then Y = L^{-1} Qux
            let mut y = [[T::ZERO; NX]; NU];
            for (y_row, y0_row) in y.iter_mut().zip(&y0) {
                for (v, a_row) in y0_row.iter().zip(&model.a) {
                    axpy(y_row, *v, a_row);
                }
            }
            for i in 0..NU {
                for j in 0..i {
                    let l = quu[i][j];
                    let (done, rest) = y.split_at_mut(i);
                    axpy(&mut rest[0], -l, &done[j]);
                }
                let inv = T::ONE / quu[i][i];
                for v in y[i].iter_mut() {
                    *v *= inv;
                }
            }
            self.chol[k] = quu;
            self.y[k] = y;
            if k == 0 {
                break;
            }
            // P_k = Q + D^x_k + A'PA - Y'Y
            at_times(&tr.at, &self.p, &mut self.scratch);
            for (i, row) in self.scratch.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    self.scratch_t[j][i] = *v;
                }
            }
            at_times(&tr.at, &self.scratch_t, &mut self.p);
            for (p_row, q_row) in self.p.iter_mut().zip(&model.q) {
                for (p, q) in p_row.iter_mut().zip(q_row) {
                    *p += *q;
                }
            }
            add_diag(&mut self.p, &dx[k - 1]);
            for (r, p_row) in self.p.iter_mut().enumerate() {
                for y_row in &y {
                    axpy(p_row, -y_row[r], y_row);
                }
            }
        }
        true
    }

    /// Solves the factored system for the linear terms `gx`, `gu` and the
    /// factor's `e`: steps `sx`, `su` and costate steps `sl` (`sl[k]`
    /// belongs to the dynamics row of stage `k`).
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        model: &Model<T, NX, NU>,
        tr: &Transposed<T, NX, NU>,
        dx: &[[T; NX]; H],
        e: &[[T; NX]; H],
        gx: &[[T; NX]; H],
        gu: &[[T; NU]; H],
        sx: &mut [[T; NX]; H],
        su: &mut [[T; NU]; H],
        sl: &mut [[T; NX]; H],
    ) {
        let Some(last) = gx.last() else { return };
        let mut p = *last;
        for k in (0..H).rev() {
            let mut t = self.pe[k];
            for (ti, pi) in t.iter_mut().zip(&p) {
                *ti += *pi;
            }
            let mut w = gu[k];
            for (wi, bt_row) in w.iter_mut().zip(&tr.bt) {
                *wi += dot(bt_row, &t);
            }
            forward_sub(&self.chol[k], &mut w);
            self.w[k] = w;
            if k > 0 {
                let at_t = at_vec(&tr.at, &t);
                p = gx[k - 1];
                for (pi, v) in p.iter_mut().zip(&at_t) {
                    *pi += *v;
                }
                for (y_row, wc) in self.y[k].iter().zip(&w) {
                    axpy(&mut p, -*wc, y_row);
                }
            }
        }
        let mut prev = [T::ZERO; NX];
        for k in 0..H {
            let mut v = self.w[k];
            for (vi, y_row) in v.iter_mut().zip(&self.y[k]) {
                *vi += dot(y_row, &prev);
            }
            backward_sub(&self.chol[k], &mut v);
            for vi in v.iter_mut() {
                *vi = -*vi;
            }
            su[k] = v;
            let mut next = mat_vec(&model.a, &prev);
            for (ni, b_row) in next.iter_mut().zip(&model.b) {
                *ni += dot(b_row, &v);
            }
            for (ni, ei) in next.iter_mut().zip(&e[k]) {
                *ni += *ei;
            }
            sx[k] = next;
            prev = next;
        }
        let mut after = [T::ZERO; NX];
        for k in (0..H).rev() {
            let q = if k + 1 == H {
                &model.q_terminal
            } else {
                &model.q
            };
            let mut l = mat_vec(q, &sx[k]);
            for (((li, di), xi), gi) in l.iter_mut().zip(&dx[k]).zip(&sx[k]).zip(&gx[k]) {
                *li += *di * *xi + *gi;
            }
            let at_after = at_vec(&tr.at, &after);
            for (li, v) in l.iter_mut().zip(&at_after) {
                *li += *v;
            }
            sl[k] = l;
            after = l;
        }
    }
}

/// `M += diag(d)`.
#[inline(always)]
fn add_diag<T: Float, const N: usize>(m: &mut [[T; N]; N], d: &[T; N]) {
    for (i, (row, di)) in m.iter_mut().zip(d).enumerate() {
        row[i] += *di;
    }
}
