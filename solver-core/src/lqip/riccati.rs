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

use super::{Model, axpy, dot, mul_rows};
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

/// Derived model data: `A'`, `B'` for row-oriented products, and whether
/// the weights are diagonal.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Transposed<T, const NX: usize, const NU: usize> {
    pub at: [[T; NX]; NX],
    pub bt: [[T; NX]; NU],
    q_diagonal: bool,
    q_terminal_diagonal: bool,
}

fn is_diagonal<T: Float, const N: usize>(m: &[[T; N]; N]) -> bool {
    m.iter()
        .enumerate()
        .all(|(i, row)| row.iter().enumerate().all(|(j, v)| i == j || *v == T::ZERO))
}

impl<T: Float, const NX: usize, const NU: usize> Transposed<T, NX, NU> {
    pub const ZERO: Self = Transposed {
        at: [[T::ZERO; NX]; NX],
        bt: [[T::ZERO; NX]; NU],
        q_diagonal: false,
        q_terminal_diagonal: false,
    };

    pub fn set(&mut self, model: &Model<T, NX, NU>) {
        self.at = super::transpose(&model.a);
        self.bt = super::transpose(&model.b);
        self.q_diagonal = is_diagonal(&model.q);
        self.q_terminal_diagonal = is_diagonal(&model.q_terminal);
    }

    /// `Q_k x` (`Q_terminal x` when `terminal`).
    #[inline(always)]
    pub fn q_times(&self, model: &Model<T, NX, NU>, terminal: bool, x: &[T; NX]) -> [T; NX] {
        let (q, diagonal) = if terminal {
            (&model.q_terminal, self.q_terminal_diagonal)
        } else {
            (&model.q, self.q_diagonal)
        };
        if diagonal {
            let mut out = [T::ZERO; NX];
            for (i, (o, xi)) in out.iter_mut().zip(x).enumerate() {
                *o = q[i][i] * *xi;
            }
            out
        } else {
            mul_rows(q, x)
        }
    }
}

/// `out = A' M` with `at = A'`, skipping exact zeros of `A'`.
#[inline(always)]
fn at_times<T: Float, const NX: usize, const C: usize>(
    at: &[[T; NX]; NX],
    m: &[[T; C]; NX],
    out: &mut [[T; C]; NX],
) {
    for (out_row, at_row) in out.iter_mut().zip(at) {
        *out_row = [T::ZERO; C];
        for (a, m_row) in at_row.iter().zip(m) {
            if *a != T::ZERO {
                axpy(out_row, *a, m_row);
            }
        }
    }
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
            self.pe[k] = if e[k].iter().all(|v| *v == T::ZERO) {
                [T::ZERO; NX]
            } else {
                mul_rows(&self.p, &e[k])
            };
            // PB (rows of P times B)
            let mut pb = [[T::ZERO; NU]; NX];
            for (pb_row, p_row) in pb.iter_mut().zip(&self.p) {
                *pb_row = mul_rows(&model.b, p_row);
            }
            // Quu = R + D^u + B'PB
            let mut quu = model.r;
            for (c, (q_row, bt_row)) in quu.iter_mut().zip(&tr.bt).enumerate() {
                for (b, pb_row) in bt_row.iter().zip(&pb) {
                    axpy(q_row, *b, pb_row);
                }
                q_row[c] += du[k][c];
            }
            if !cholesky(&mut quu) {
                return false;
            }
            // Qux' = A'PB, then Y' = Qux' L'^{-1} (each row solves L y = qux)
            let mut yt = [[T::ZERO; NU]; NX];
            at_times(&tr.at, &pb, &mut yt);
            let mut y = [[T::ZERO; NX]; NU];
            for (r, yt_row) in yt.iter_mut().enumerate() {
                forward_sub(&quu, yt_row);
                for (c, v) in yt_row.iter().enumerate() {
                    y[c][r] = *v;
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
            for (p_row, yt_row) in self.p.iter_mut().zip(&yt) {
                for (v, y_row) in yt_row.iter().zip(&y) {
                    axpy(p_row, -*v, y_row);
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
            let mut w = mul_rows(&model.b, &t);
            for (wi, gi) in w.iter_mut().zip(&gu[k]) {
                *wi += *gi;
            }
            forward_sub(&self.chol[k], &mut w);
            self.w[k] = w;
            if k > 0 {
                let at_t = mul_rows(&model.a, &t);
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
            let mut next = mul_rows(&tr.at, &prev);
            let bv = mul_rows(&tr.bt, &v);
            for (ni, b) in next.iter_mut().zip(&bv) {
                *ni += *b;
            }
            for (ni, ei) in next.iter_mut().zip(&e[k]) {
                *ni += *ei;
            }
            sx[k] = next;
            prev = next;
        }
        let mut after = [T::ZERO; NX];
        for k in (0..H).rev() {
            let mut l = tr.q_times(model, k + 1 == H, &sx[k]);
            for (((li, di), xi), gi) in l.iter_mut().zip(&dx[k]).zip(&sx[k]).zip(&gx[k]) {
                *li += *di * *xi + *gi;
            }
            let at_after = mul_rows(&model.a, &after);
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
