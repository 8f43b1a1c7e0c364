//! The Newton step of the interior-point method as an unconstrained
//! linear-quadratic problem, solved by a Riccati recursion.
//!
//! ```text
//! minimize   sum_k 1/2 dx_k'(Q_k + D^x_k) dx_k + gx_k'dx_k + 1/2 du_k'(R + D^u_k) du_k + gu_k'du_k
//! subject to dx_{k+1} = A dx_k + B du_k + e_k,   dx_0 = 0
//! ```
//!
//! Factor (backward, once per barrier diagonal): with `P = P_{k+1}`,
//! `Quu = R + D^u_k + B'PB = L L'`, `Z' = L^{-1} B'P`,
//! `P_k = Q_k + D^x_k + A'(P - Z Z')A`; `P_{k+1}` is kept per stage.
//! [`Riccati::set_residual`] forms `P_{k+1} e_k` for the dynamics
//! residuals. Solve (per right-hand side): backward `t = P e_k + p_{k+1}`,
//! `w_k = L^{-1}(gu_k + B't)`, `p_k = gx_k + A'(t - Z w_k)`; forward
//! `du_k = -L'^{-1}(Z'A dx_k + w_k)`, `dx_{k+1} = A dx_k + B du_k + e_k`;
//! costates `dl_k = (Q_k + D^x_k) dx_k + gx_k + A' dl_{k+1}`. Every product
//! with `A` or `B` goes through [`Dynamics`].

use super::dynamics::Dynamics;
use super::{Model, axpy, dot, mul_rows};
use crate::float::Float;

/// The factor of one Newton system.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Riccati<T, const NX: usize, const NU: usize, const H: usize> {
    /// Cholesky factors `L_k` (lower triangle, row-major) of `Quu_k`.
    chol: [[[T; NU]; NU]; H],
    /// `1 / L_k[i][i]`.
    inv_diag: [[T; NU]; H],
    /// `Z_k' = L_k^{-1} B'P_{k+1}` (rows: the columns of `Z_k`).
    zt: [[[T; NX]; NU]; H],
    /// `P_{k+1}` of stage `k`.
    p: [[[T; NX]; NX]; H],
    /// `P_{k+1} e_k`.
    pe: [[T; NX]; H],
    /// `w_k` of the last solve.
    w: [[T; NU]; H],
}

/// Whether the weights are diagonal, for `Q_k x`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct WeightShape {
    q_diagonal: bool,
    q_terminal_diagonal: bool,
}

fn is_diagonal<T: Float, const N: usize>(m: &[[T; N]; N]) -> bool {
    m.iter()
        .enumerate()
        .all(|(i, row)| row.iter().enumerate().all(|(j, v)| i == j || *v == T::ZERO))
}

impl WeightShape {
    pub const DENSE: Self = WeightShape {
        q_diagonal: false,
        q_terminal_diagonal: false,
    };

    pub fn of<T: Float, const NX: usize, const NU: usize>(model: &Model<T, NX, NU>) -> Self {
        WeightShape {
            q_diagonal: is_diagonal(&model.q),
            q_terminal_diagonal: is_diagonal(&model.q_terminal),
        }
    }

    /// `Q_k x` (`Q_terminal x` when `terminal`).
    #[inline(always)]
    pub fn q_times<T: Float, const NX: usize, const NU: usize>(
        &self,
        model: &Model<T, NX, NU>,
        terminal: bool,
        x: &[T; NX],
    ) -> [T; NX] {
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

/// In-place Cholesky `M = L L'` of a symmetric matrix (lower triangle
/// read, `L` written there, upper triangle zeroed); `inv` gets the
/// reciprocal pivots. False when a pivot is not positive or not finite.
#[inline(always)]
pub(crate) fn cholesky<T: Float, const NU: usize>(
    m: &mut [[T; NU]; NU],
    inv: &mut [T; NU],
) -> bool {
    for j in 0..NU {
        let mut d = m[j][j];
        for k in 0..j {
            d -= m[j][k] * m[j][k];
        }
        if !(d > T::ZERO) || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        let id = T::ONE / d;
        m[j][j] = d;
        inv[j] = id;
        for i in j + 1..NU {
            let mut s = m[i][j];
            for k in 0..j {
                s -= m[i][k] * m[j][k];
            }
            m[i][j] = s * id;
        }
        for k in j + 1..NU {
            m[j][k] = T::ZERO;
        }
    }
    true
}

/// Solves `L y = b` in place (`L` lower triangular, row-major, `inv` its
/// reciprocal diagonal).
#[inline(always)]
pub(crate) fn forward_sub<T: Float, const NU: usize>(
    l: &[[T; NU]; NU],
    inv: &[T; NU],
    b: &mut [T; NU],
) {
    for i in 0..NU {
        let mut s = b[i];
        for j in 0..i {
            s -= l[i][j] * b[j];
        }
        b[i] = s * inv[i];
    }
}

/// Solves `L' y = b` in place.
#[inline(always)]
pub(crate) fn backward_sub<T: Float, const NU: usize>(
    l: &[[T; NU]; NU],
    inv: &[T; NU],
    b: &mut [T; NU],
) {
    for i in (0..NU).rev() {
        let mut s = b[i];
        for j in i + 1..NU {
            s -= l[j][i] * b[j];
        }
        b[i] = s * inv[i];
    }
}

impl<T: Float, const NX: usize, const NU: usize, const H: usize> Riccati<T, NX, NU, H> {
    pub const ZERO: Self = Riccati {
        chol: [[[T::ZERO; NU]; NU]; H],
        inv_diag: [[T::ZERO; NU]; H],
        zt: [[[T::ZERO; NX]; NU]; H],
        p: [[[T::ZERO; NX]; NX]; H],
        pe: [[T::ZERO; NX]; H],
        w: [[T::ZERO; NU]; H],
    };

    /// Backward recursion for the barrier diagonals `dx` (of `x_1..x_H`)
    /// and `du` (of `u_0..u_{H-1}`). False when an input block is not
    /// positive definite.
    pub fn factor<D: Dynamics<T, NX, NU>>(
        &mut self,
        model: &Model<T, NX, NU>,
        dynamics: &D,
        dx: &[[T; NX]; H],
        du: &[[T; NU]; H],
    ) -> bool {
        let Some(last) = self.p.last_mut() else {
            return true;
        };
        *last = model.q_terminal;
        if let Some(d) = dx.last() {
            add_diag(last, d);
        }
        self.factor_stages(model, dynamics, dx, du, H - 1)
    }

    /// As [`Riccati::factor`] after a change of the diagonals `dx` at
    /// indices up to `changed_x` and `du` up to `changed_u` only (`None`:
    /// unchanged): the stages above keep their factor.
    pub fn refactor<D: Dynamics<T, NX, NU>>(
        &mut self,
        model: &Model<T, NX, NU>,
        dynamics: &D,
        dx: &[[T; NX]; H],
        du: &[[T; NU]; H],
        changed_x: Option<usize>,
        changed_u: Option<usize>,
    ) -> bool {
        // dx[j] enters P_{j+1}, formed by stage j + 1; du[j] enters stage j
        let top = match (changed_x.map(|a| a + 1), changed_u) {
            (None, None) => return true,
            (a, b) => a.max(b).unwrap_or(0),
        };
        if top >= H {
            return self.factor(model, dynamics, dx, du);
        }
        self.factor_stages(model, dynamics, dx, du, top)
    }

    /// The backward recursion from stage `top` (whose `P_{top+1}` is
    /// current) down to stage 0.
    fn factor_stages<D: Dynamics<T, NX, NU>>(
        &mut self,
        model: &Model<T, NX, NU>,
        dynamics: &D,
        dx: &[[T; NX]; H],
        du: &[[T; NU]; H],
        top: usize,
    ) -> bool {
        let top = top.min(H.saturating_sub(1));
        for k in (0..=top).rev() {
            let p = &self.p[k];
            // B'P, then Quu = R + D^u + (B'P)B = L L'
            let mut bp = dynamics.bt_m(p);
            let mut quu = dynamics.m_b(&bp);
            for (c, (q_row, r_row)) in quu.iter_mut().zip(&model.r).enumerate() {
                for (q, r) in q_row.iter_mut().zip(r_row) {
                    *q += *r;
                }
                q_row[c] += du[k][c];
            }
            let mut inv = [T::ZERO; NU];
            if !cholesky(&mut quu, &mut inv) {
                return false;
            }
            // Z' = L^{-1} B'P, by rows
            for i in 0..NU {
                for j in 0..i {
                    let (done, rest) = bp.split_at_mut(i);
                    axpy(&mut rest[0], -quu[i][j], &done[j]);
                }
                for v in bp[i].iter_mut() {
                    *v *= inv[i];
                }
            }
            self.chol[k] = quu;
            self.inv_diag[k] = inv;
            self.zt[k] = bp;
            if k == 0 {
                break;
            }
            // P_k = Q + D^x_k + A'(P - Z Z')A
            let mut pbar = *p;
            for (i, row) in pbar.iter_mut().enumerate() {
                for zc in &bp {
                    axpy(row, -zc[i], zc);
                }
            }
            let (before, _) = self.p.split_at_mut(k);
            let Some(next) = before.last_mut() else {
                return false;
            };
            dynamics.at_s_a(&pbar, next);
            for (p_row, q_row) in next.iter_mut().zip(&model.q) {
                for (p, q) in p_row.iter_mut().zip(q_row) {
                    *p += *q;
                }
            }
            add_diag(next, &dx[k - 1]);
        }
        true
    }

    /// `R + B'P_{k+1}B` of stage `k` (the Hessian of the cost-to-go in
    /// `u_k` at fixed `x_k`) from the last factor `L L'` of it plus the
    /// diagonal `du` of `u_k`.
    pub fn input_hessian(&self, k: usize, du: &[T; NU]) -> [[T; NU]; NU] {
        let mut m = [[T::ZERO; NU]; NU];
        if let Some(l) = self.chol.get(k) {
            for i in 0..NU {
                for j in 0..=i {
                    let v = dot(&l[i], &l[j]);
                    m[i][j] = v;
                    m[j][i] = v;
                }
                m[i][i] -= du[i];
            }
        }
        m
    }

    /// `-(L L')^{-1} g` for the factor `L L'` of stage `k`: the
    /// minimizer of `g'd + 1/2 d'Quu d`.
    pub fn input_step(&self, k: usize, g: &[T; NU]) -> [T; NU] {
        let (Some(l), Some(inv)) = (self.chol.get(k), self.inv_diag.get(k)) else {
            return [T::ZERO; NU];
        };
        let mut d = *g;
        forward_sub(l, inv, &mut d);
        backward_sub(l, inv, &mut d);
        for v in d.iter_mut() {
            *v = -*v;
        }
        d
    }

    /// `A'(v - Z L^{-1} B'v)` of stage `k`: a change `v` of the
    /// cost-to-go gradient at `x_{k+1}` carried to `x_k` through the
    /// stage's optimal input (the closed loop `A - B L'^{-1} Z'A`).
    pub fn closed_loop_back<D: Dynamics<T, NX, NU>>(
        &self,
        dynamics: &D,
        k: usize,
        v: &[T; NX],
    ) -> [T; NX] {
        let (Some(l), Some(inv), Some(zt)) =
            (self.chol.get(k), self.inv_diag.get(k), self.zt.get(k))
        else {
            return [T::ZERO; NX];
        };
        let mut y = dynamics.bt_x(v);
        forward_sub(l, inv, &mut y);
        let mut t = *v;
        for (zc, yc) in zt.iter().zip(&y) {
            axpy(&mut t, -*yc, zc);
        }
        dynamics.at_x(&t)
    }

    /// `A'Z L' d` of stage `k`: the gradient at `x_k` of the cost of
    /// holding the stage's input `d` away from its optimum `u_k(x_k)`.
    pub fn held_input_gradient<D: Dynamics<T, NX, NU>>(
        &self,
        dynamics: &D,
        k: usize,
        d: &[T; NU],
    ) -> [T; NX] {
        let (Some(l), Some(zt)) = (self.chol.get(k), self.zt.get(k)) else {
            return [T::ZERO; NX];
        };
        let mut t = [T::ZERO; NX];
        for (j, zc) in zt.iter().enumerate() {
            let mut w = T::ZERO;
            for i in j..NU {
                w += l[i][j] * d[i];
            }
            axpy(&mut t, w, zc);
        }
        dynamics.at_x(&t)
    }

    /// `B'P_{k+1}A v = L Z'A v` of stage `k` from the last factor.
    pub fn cross_term<D: Dynamics<T, NX, NU>>(
        &self,
        dynamics: &D,
        k: usize,
        v: &[T; NX],
    ) -> [T; NU] {
        let (Some(l), Some(zt)) = (self.chol.get(k), self.zt.get(k)) else {
            return [T::ZERO; NU];
        };
        let av = dynamics.a_x(v);
        let mut w = [T::ZERO; NU];
        for (wi, zc) in w.iter_mut().zip(zt) {
            *wi = dot(zc, &av);
        }
        let mut out = [T::ZERO; NU];
        for (i, o) in out.iter_mut().enumerate() {
            for j in 0..=i {
                *o += l[i][j] * w[j];
            }
        }
        out
    }

    /// Forms `P_{k+1} e_k` for the dynamics residuals `e` of the next
    /// solves (zero blocks skipped).
    pub fn set_residual(&mut self, e: &[[T; NX]; H]) {
        for ((pe, p), ek) in self.pe.iter_mut().zip(&self.p).zip(e) {
            *pe = if ek.iter().all(|v| *v == T::ZERO) {
                [T::ZERO; NX]
            } else {
                mul_rows(p, ek)
            };
        }
    }

    /// Solves the factored system for the linear terms `gx`, `gu` and the
    /// residuals `e` of the last [`Riccati::set_residual`]: steps `sx`,
    /// `su` and costate steps `sl` (`sl[k]` belongs to the dynamics row of
    /// stage `k`).
    #[allow(clippy::too_many_arguments)]
    pub fn solve<D: Dynamics<T, NX, NU>>(
        &mut self,
        model: &Model<T, NX, NU>,
        dynamics: &D,
        weights: &WeightShape,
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
            let mut w = dynamics.bt_x(&t);
            for (wi, gi) in w.iter_mut().zip(&gu[k]) {
                *wi += *gi;
            }
            forward_sub(&self.chol[k], &self.inv_diag[k], &mut w);
            self.w[k] = w;
            if k > 0 {
                for (zc, wc) in self.zt[k].iter().zip(&w) {
                    axpy(&mut t, -*wc, zc);
                }
                p = dynamics.at_x(&t);
                for (pi, g) in p.iter_mut().zip(&gx[k - 1]) {
                    *pi += *g;
                }
            }
        }
        let mut prev = [T::ZERO; NX];
        for k in 0..H {
            let ax = dynamics.a_x(&prev);
            let mut v = self.w[k];
            for (vi, zc) in v.iter_mut().zip(&self.zt[k]) {
                *vi += dot(zc, &ax);
            }
            backward_sub(&self.chol[k], &self.inv_diag[k], &mut v);
            for vi in v.iter_mut() {
                *vi = -*vi;
            }
            su[k] = v;
            let bv = dynamics.b_u(&v);
            let mut next = ax;
            for ((ni, b), ei) in next.iter_mut().zip(&bv).zip(&e[k]) {
                *ni += *b + *ei;
            }
            sx[k] = next;
            prev = next;
        }
        let mut after = [T::ZERO; NX];
        for k in (0..H).rev() {
            let mut l = weights.q_times(model, k + 1 == H, &sx[k]);
            let at_after = dynamics.at_x(&after);
            for ((((li, di), xi), gi), v) in l
                .iter_mut()
                .zip(&dx[k])
                .zip(&sx[k])
                .zip(&gx[k])
                .zip(&at_after)
            {
                *li += *di * *xi + *gi + *v;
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
