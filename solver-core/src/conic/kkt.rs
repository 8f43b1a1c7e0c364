//! The quasi-definite KKT system: assembly into the static pattern,
//! regularized factorization and refined solves.

use super::cones::{Cones, HessEntry};
use super::ldl;
use super::linalg::{copy, larger, norm_inf};
use super::pattern::KktPattern;
use crate::float::Float;

/// Borrowed storage of the KKT system.
pub(crate) struct Kkt<'p, 'w, F> {
    pub pat: &'p KktPattern<'p>,
    /// Regularized KKT values (what is factored).
    pub kval: &'w mut [F],
    /// Unregularized diagonal, by permuted position (for refinement).
    pub diag_true: &'w mut [F],
    pub lx: &'w mut [F],
    pub d: &'w mut [F],
    pub dinv: &'w mut [F],
    pub work: &'w mut [F],
    /// Permuted right-hand side(s), `2 nk` (two interleaved for pair solves).
    pub bperm: &'w mut [F],
    /// Permuted solution(s), `2 nk`.
    pub xperm: &'w mut [F],
    /// Refinement residual(s), `2 nk`.
    pub res: &'w mut [F],
    /// Refinement candidate(s), `2 nk`.
    pub corr: &'w mut [F],
    /// `G` value of each eliminated bound row (scaled data).
    pub bound_g: &'w mut [F],
    /// Scaling `h = w^2` of each eliminated bound row.
    pub bound_h: &'w mut [F],
    /// Unregularized diagonal of `P`, by variable.
    pub pdiag: &'w mut [F],
    /// Static regularization in force.
    pub eps: F,
}

/// Refinement settings.
#[derive(Clone, Copy)]
pub(crate) struct Refine<F> {
    pub enable: bool,
    pub reltol: F,
    pub abstol: F,
    pub max_iter: usize,
    pub stop_ratio: F,
}

impl<'p, 'w, F: Float> Kkt<'p, 'w, F> {
    fn set_diag(&mut self, natural: usize, true_value: F, reg: F) {
        if let (Some(&slot), Some(&k)) =
            (self.pat.diag_map.get(natural), self.pat.iperm.get(natural))
        {
            if let Some(v) = self.kval.get_mut(slot) {
                *v = true_value + reg;
            }
            if let Some(v) = self.diag_true.get_mut(k) {
                *v = true_value;
            }
        }
    }

    /// Writes the data blocks (`P`, `A'`, `G'`) and the constant diagonals.
    /// The static regularization is `eps_const + eps_prop * max |P_jj|`.
    pub fn assemble(
        &mut self,
        p_vals: &[F],
        a_vals: &[F],
        g_vals: &[F],
        eps_const: F,
        eps_prop: F,
    ) {
        let dims = self.pat.dims;
        for v in self.kval.iter_mut() {
            *v = F::ZERO;
        }
        for (slot, v) in self.pat.p_map.iter().zip(p_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k += *v;
            }
        }
        for (slot, v) in self.pat.a_map.iter().zip(a_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k = *v;
            }
        }
        for (slot, v) in self.pat.g_map.iter().zip(g_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k = *v;
            }
        }
        let mut dmax = F::ZERO;
        for i in 0..dims.n {
            if let Some(v) = self.pat.diag_map.get(i).and_then(|s| self.kval.get(*s)) {
                dmax = dmax.max(v.abs());
            }
        }
        self.eps = eps_const + eps_prop * dmax;
        let eps = self.eps;
        for i in 0..dims.n {
            let v = self
                .pat
                .diag_map
                .get(i)
                .and_then(|s| self.kval.get(*s))
                .copied()
                .unwrap_or(F::ZERO);
            if let Some(d) = self.pdiag.get_mut(i) {
                *d = v;
            }
            self.set_diag(i, v, eps);
        }
        for i in dims.n..dims.natural_dim() {
            self.set_diag(i, F::ZERO, -eps);
        }
        for (g, &t) in self.bound_g.iter_mut().zip(self.pat.bound_nz) {
            *g = g_vals.get(t).copied().unwrap_or(F::ZERO);
        }
    }

    /// Writes the eliminated bound rows into the diagonal of their
    /// variables: `P_jj + sum g^2 / h` (plus the static regularization in
    /// the factored values).
    fn apply_bounds(&mut self) {
        let eps = self.eps;
        for &j in self.pat.bound_col {
            let v = self.pdiag.get(j).copied().unwrap_or(F::ZERO);
            self.set_diag(j, v, eps);
        }
        for ((&j, g), h) in self
            .pat
            .bound_col
            .iter()
            .zip(self.bound_g.iter())
            .zip(self.bound_h.iter())
        {
            let add = *g * *g / *h;
            if let (Some(&slot), Some(&k)) = (self.pat.diag_map.get(j), self.pat.iperm.get(j)) {
                if let Some(v) = self.kval.get_mut(slot) {
                    *v += add;
                }
                if let Some(v) = self.diag_true.get_mut(k) {
                    *v += add;
                }
            }
        }
    }

    /// Writes `-W'W` (the Nesterov-Todd scaling of the current iterate) into
    /// the conic block.
    pub fn update_cones(&mut self, cones: &Cones<'_>, w: &[F], eta: &[F]) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let eps = self.eps;
        let pat = self.pat;
        let kval = &mut *self.kval;
        let diag_true = &mut *self.diag_true;
        cones.hessian_blocks(w, eta, |entry, h| match entry {
            HessEntry::Diag(i) => {
                let natural = base + i;
                if let (Some(&slot), Some(&k)) = (pat.diag_map.get(natural), pat.iperm.get(natural))
                {
                    if let Some(v) = kval.get_mut(slot) {
                        *v = -h - eps;
                    }
                    if let Some(v) = diag_true.get_mut(k) {
                        *v = -h;
                    }
                }
            }
            HessEntry::Off(t) => {
                if let Some(v) = pat.soc_map.get(t).and_then(|s| kval.get_mut(*s)) {
                    *v = -h;
                }
            }
        });
        for (h, &row) in self.bound_h.iter_mut().zip(pat.bound_row) {
            let wi = w.get(row).copied().unwrap_or(F::ONE);
            *h = wi * wi;
        }
        self.apply_bounds();
    }

    /// Sets the conic block to `-I` (initial point).
    pub fn identity_cones(&mut self) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let eps = self.eps;
        for i in 0..self.pat.dims.m {
            self.set_diag(base + i, -F::ONE, -eps);
        }
        for slot in self.pat.soc_map {
            if let Some(v) = self.kval.get_mut(*slot) {
                *v = F::ZERO;
            }
        }
        for h in self.bound_h.iter_mut() {
            *h = F::ONE;
        }
        self.apply_bounds();
    }

    /// Adds the eliminated rows' share to the permuted right-hand side:
    /// `b_j += g r_i / h` for the bound row `i` on variable `j`
    /// (`stride` 1, or 2 for interleaved pairs, `col` selecting one).
    fn reduce_rhs(&mut self, rhs: &[F], stride: usize, col: usize) {
        let base = self.pat.dims.n + self.pat.dims.p;
        for (((&row, &j), g), h) in self
            .pat
            .bound_row
            .iter()
            .zip(self.pat.bound_col)
            .zip(self.bound_g.iter())
            .zip(self.bound_h.iter())
        {
            let r = rhs.get(base + row).copied().unwrap_or(F::ZERO);
            if let Some(b) = self
                .pat
                .iperm
                .get(j)
                .and_then(|&k| self.bperm.get_mut(stride * k + col))
            {
                *b += *g * r / *h;
            }
        }
    }

    /// Recovers the eliminated multipliers, `z_i = (g x_j - r_i) / h`.
    fn recover_bounds(&self, rhs: &[F], sol: &mut [F]) {
        let base = self.pat.dims.n + self.pat.dims.p;
        for (((&row, &j), g), h) in self
            .pat
            .bound_row
            .iter()
            .zip(self.pat.bound_col)
            .zip(self.bound_g.iter())
            .zip(self.bound_h.iter())
        {
            let r = rhs.get(base + row).copied().unwrap_or(F::ZERO);
            let xj = sol.get(j).copied().unwrap_or(F::ZERO);
            if let Some(z) = sol.get_mut(base + row) {
                *z = (*g * xj - r) / *h;
            }
        }
    }

    /// Sets the static regularization to `eps` on every diagonal entry
    /// (`+eps` on the primal rows, `-eps` on the others), keeping the
    /// unregularized values that refinement works against.
    pub fn set_static_regularization(&mut self, eps: F) {
        let n = self.pat.dims.n;
        self.eps = eps;
        for ((w, &i), t) in self
            .pat
            .kkt_colptr
            .windows(2)
            .zip(self.pat.perm)
            .zip(self.diag_true.iter())
        {
            // the column ends with its diagonal
            if let Some(v) = w[1].checked_sub(1).and_then(|s| self.kval.get_mut(s)) {
                *v = if i < n { *t + eps } else { *t - eps };
            }
        }
    }

    /// Factors; `None` on a non-finite pivot.
    pub fn factor(&mut self, dyn_eps: F, dyn_delta: F) -> Option<usize> {
        let n = self.pat.dims.n;
        let perm = self.pat.perm;
        let stats = ldl::factor(
            self.pat,
            self.kval,
            |k| perm.get(k).is_some_and(|&i| i < n),
            self.lx,
            self.d,
            self.dinv,
            self.work,
            dyn_eps,
            dyn_delta,
        )?;
        Some(stats.regularized)
    }

    /// `res = b - K_true x` in permuted ordering. Every column of the upper
    /// triangle ends with its diagonal, whose true value is in `diag_true`;
    /// column `j` only touches rows `r < j`, so `res[j]` is set from `b[j]`
    /// when column `j` is reached and later columns subtract from it.
    fn residual(
        pat: &KktPattern<'_>,
        kval: &[F],
        diag_true: &[F],
        x: &[F],
        b: &[F],
        res: &mut [F],
    ) {
        for (j, w) in pat.kkt_colptr.windows(2).enumerate() {
            let xj = x.get(j).copied().unwrap_or(F::ZERO);
            let off = w[1].saturating_sub(1).max(w[0]);
            let (Some(rows), Some(vals)) = (pat.kkt_rowval.get(w[0]..off), kval.get(w[0]..off))
            else {
                return;
            };
            let mut acc = diag_true.get(j).copied().unwrap_or(F::ZERO) * xj;
            for (r, v) in rows.iter().zip(vals) {
                if let Some(ri) = res.get_mut(*r) {
                    *ri -= *v * xj;
                }
                acc += *v * x.get(*r).copied().unwrap_or(F::ZERO);
            }
            if let Some(rj) = res.get_mut(j) {
                *rj = b.get(j).copied().unwrap_or(F::ZERO) - acc;
            }
        }
    }

    /// `res = b - K_true x` for two interleaved vectors (permuted ordering),
    /// in one sweep as [`Kkt::residual`].
    fn residual_pair(
        pat: &KktPattern<'_>,
        kval: &[F],
        diag_true: &[F],
        x: &[F],
        b: &[F],
        res: &mut [F],
    ) {
        for (j, w) in pat.kkt_colptr.windows(2).enumerate() {
            let (xa, xb) = match x.get(2 * j..2 * j + 2) {
                Some(p) => (p[0], p[1]),
                None => return,
            };
            let off = w[1].saturating_sub(1).max(w[0]);
            let (Some(rows), Some(vals)) = (pat.kkt_rowval.get(w[0]..off), kval.get(w[0]..off))
            else {
                return;
            };
            let d = diag_true.get(j).copied().unwrap_or(F::ZERO);
            let mut acc_a = d * xa;
            let mut acc_b = d * xb;
            for (r, v) in rows.iter().zip(vals) {
                let i = *r;
                if let Some(p) = res.get_mut(2 * i..2 * i + 2) {
                    p[0] -= *v * xa;
                    p[1] -= *v * xb;
                }
                if let Some(p) = x.get(2 * i..2 * i + 2) {
                    acc_a += *v * p[0];
                    acc_b += *v * p[1];
                }
            }
            if let (Some(p), Some(q)) = (res.get_mut(2 * j..2 * j + 2), b.get(2 * j..2 * j + 2)) {
                p[0] = q[0] - acc_a;
                p[1] = q[1] - acc_b;
            }
        }
    }

    /// Solves `K sol1 = rhs1` and `K sol2 = rhs2` (natural ordering) in one
    /// pass over the factor per triangular solve, each refined as in
    /// [`Kkt::solve`].
    pub fn solve_pair(
        &mut self,
        rhs1: &[F],
        rhs2: &[F],
        sol1: &mut [F],
        sol2: &mut [F],
        refine: &Refine<F>,
    ) {
        let pat = self.pat;
        for ((b, x), &i) in self
            .bperm
            .chunks_exact_mut(2)
            .zip(self.xperm.chunks_exact_mut(2))
            .zip(pat.perm)
        {
            b[0] = rhs1.get(i).copied().unwrap_or(F::ZERO);
            b[1] = rhs2.get(i).copied().unwrap_or(F::ZERO);
            x[0] = b[0];
            x[1] = b[1];
        }
        if !pat.bound_row.is_empty() {
            self.reduce_rhs(rhs1, 2, 0);
            self.reduce_rhs(rhs2, 2, 1);
            copy(self.bperm, self.xperm);
        }
        ldl::solve_pair_in_place(pat, self.lx, self.dinv, self.xperm);
        // the accepted solutions and the candidates trade buffers when both
        // candidates are taken
        let mut xcur = &mut *self.xperm;
        let mut xcand = &mut *self.corr;
        if refine.enable {
            let norms = |v: &[F]| {
                let mut n = [F::ZERO; 2];
                for p in v.chunks_exact(2) {
                    n[0] = larger(n[0], p[0].abs());
                    n[1] = larger(n[1], p[1].abs());
                }
                n
            };
            let nb = norms(self.bperm);
            let tol = [
                refine.abstol + refine.reltol * nb[0],
                refine.abstol + refine.reltol * nb[1],
            ];
            Self::residual_pair(pat, self.kval, self.diag_true, xcur, self.bperm, self.res);
            let mut ne = norms(self.res);
            let mut active = [ne[0] > tol[0], ne[1] > tol[1]];
            for _ in 0..refine.max_iter {
                if !active[0] && !active[1] {
                    break;
                }
                // corrections in place of the residuals, candidates x + dx
                ldl::solve_pair_in_place(pat, self.lx, self.dinv, self.res);
                for ((c, x), d) in xcand.iter_mut().zip(xcur.iter()).zip(self.res.iter()) {
                    *c = *x + *d;
                }
                Self::residual_pair(pat, self.kval, self.diag_true, xcand, self.bperm, self.res);
                let new = norms(self.res);
                let mut accept = [false; 2];
                for col in 0..2 {
                    if !active[col] {
                        continue;
                    }
                    let ratio = ne[col] / new[col];
                    accept[col] = if ratio >= refine.stop_ratio {
                        true
                    } else {
                        active[col] = false;
                        ratio > F::ONE
                    };
                    if accept[col] {
                        ne[col] = new[col];
                        if !(ne[col] > tol[col]) {
                            active[col] = false;
                        }
                    }
                }
                if accept[0] && accept[1] {
                    core::mem::swap(&mut xcur, &mut xcand);
                } else {
                    for col in (0..2).filter(|&c| accept[c]) {
                        for (x, c) in xcur.chunks_exact_mut(2).zip(xcand.chunks_exact(2)) {
                            x[col] = c[col];
                        }
                    }
                }
            }
        }
        for (x, &i) in xcur.chunks_exact(2).zip(pat.perm) {
            if let Some(s) = sol1.get_mut(i) {
                *s = x[0];
            }
            if let Some(s) = sol2.get_mut(i) {
                *s = x[1];
            }
        }
        self.recover_bounds(rhs1, sol1);
        self.recover_bounds(rhs2, sol2);
    }

    /// Solves `K sol = rhs` (natural ordering) with iterative refinement
    /// against the unregularized matrix.
    pub fn solve(&mut self, rhs: &[F], sol: &mut [F], refine: &Refine<F>) {
        let pat = self.pat;
        let nk = pat.dims.kkt_dim();
        for ((b, x), &i) in self
            .bperm
            .iter_mut()
            .zip(self.xperm.iter_mut())
            .zip(pat.perm)
        {
            *b = rhs.get(i).copied().unwrap_or(F::ZERO);
            *x = *b;
        }
        if !pat.bound_row.is_empty() {
            self.reduce_rhs(rhs, 1, 0);
            copy(self.bperm, self.xperm);
        }
        let (Some(bperm), Some(xperm), Some(res), Some(corr)) = (
            self.bperm.get_mut(..nk),
            self.xperm.get_mut(..nk),
            self.res.get_mut(..nk),
            self.corr.get_mut(..nk),
        ) else {
            return;
        };
        ldl::solve_in_place(pat, self.lx, self.dinv, xperm);
        // the accepted solution and the candidate trade buffers, no copies
        let mut xcur = xperm;
        let mut xcand = corr;
        if refine.enable {
            let normb = norm_inf(bperm);
            let tol = refine.abstol + refine.reltol * normb;
            Self::residual(pat, self.kval, self.diag_true, xcur, bperm, res);
            let mut norme = norm_inf(res);
            for _ in 0..refine.max_iter {
                if !(norme > tol) {
                    break;
                }
                let last = norme;
                // correction in place of the residual, candidate x + dx
                ldl::solve_in_place(pat, self.lx, self.dinv, res);
                for ((c, x), d) in xcand.iter_mut().zip(xcur.iter()).zip(res.iter()) {
                    *c = *x + *d;
                }
                Self::residual(pat, self.kval, self.diag_true, xcand, bperm, res);
                norme = norm_inf(res);
                let ratio = last / norme;
                if !(ratio >= refine.stop_ratio) {
                    if ratio > F::ONE {
                        core::mem::swap(&mut xcur, &mut xcand);
                    }
                    break;
                }
                core::mem::swap(&mut xcur, &mut xcand);
            }
        }
        let xperm = xcur;
        for (x, &i) in xperm.iter().zip(pat.perm) {
            if let Some(s) = sol.get_mut(i) {
                *s = *x;
            }
        }
        self.recover_bounds(rhs, sol);
    }
}
